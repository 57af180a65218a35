#include "cli_paths.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace plbcli {

namespace fs = std::filesystem;

namespace {

// The folder of the running program (the link /proc/self/exe resolves symbolic links on the way).
fs::path program_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

void make_folder(const fs::path& dir, const std::string& what, const std::string& path) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot write " + what + " '" + path + "': cannot create the folder '" + dir.string() +
                                   "': " + ec.message());
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error("cannot write " + what + " '" + path + "': '" + dir.string() + "' is not a folder");
}

void check_writable(const fs::path& p, const std::string& what, const std::string& path) {
  if (access(p.c_str(), W_OK) != 0)
    throw std::runtime_error("cannot write " + what + " '" + path + "': " + std::strerror(errno));
}

}  // namespace

std::string bundled_scenes_dir() {
  std::vector<fs::path> candidates;
  const fs::path rel(PLB_SCENES_FROM_BIN);  // from the build: bin to share/plumbago/scenes
  if (rel.is_absolute()) candidates.push_back(rel);
  else if (!program_dir().empty()) candidates.push_back(program_dir() / rel);
#ifdef PLB_SCENES_BUILD_DIR
  candidates.push_back(PLB_SCENES_BUILD_DIR);
#endif
  for (const fs::path& c : candidates) {
    std::error_code ec;
    if (fs::is_directory(c, ec)) return c.lexically_normal().string();
  }
  return "";
}

std::vector<std::string> bundled_scene_names() {
  std::vector<std::string> names;
  const std::string dir = bundled_scenes_dir();
  if (dir.empty()) return names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_scene(const std::string& arg, const std::string& option) {
  std::error_code ec;
  if (arg.empty() || fs::exists(arg, ec)) return arg;
  if (arg.find('/') != std::string::npos) throw UsageError(option, "'" + arg + "': no such file");
  const std::string dir = bundled_scenes_dir();
  if (!dir.empty())
    for (const std::string& name : {arg, arg + ".json"})
      if (fs::is_regular_file(dir + "/" + name, ec)) return dir + "/" + name;
  std::string list;
  for (const std::string& n : bundled_scene_names()) list += (list.empty() ? "" : ", ") + n;
  throw UsageError(option, "'" + arg + "' is neither a file nor a bundled scene (" +
                           (dir.empty() ? std::string("no bundled scenes were found beside the program")
                                        : "bundled, in " + dir + ": " + list) +
                           ")");
}

void prepare_output(const std::string& path, const std::string& what) {
  if (path.empty() || path == "-") return;
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec)) throw std::runtime_error("cannot write " + what + " '" + path + "': it is a folder");
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  make_folder(dir, what, path);
  check_writable(fs::exists(p, ec) ? p : dir, what, path);
}

void prepare_folder(const std::string& dir, const std::string& what) {
  make_folder(dir, what, dir);
  check_writable(dir, what, dir);
}

}  // namespace plbcli
