#include "core/text_file.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>

#include "core/errors.h"

namespace plb {

std::filesystem::path scratch_beside(const std::string& path, const std::string& verb, const std::string& name,
                                     const std::string& suffix) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    fail(PLB_ERROR_IO, "cannot " + verb + " '" + path + "': it is not a regular file");
  static std::atomic<unsigned> counter{0};
  return fs::path(path).parent_path() /
         ("." + name + ".plumbago-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + suffix);
}

void rename_over(const std::filesystem::path& scratch, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(scratch, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(scratch, ec);
    fail(PLB_ERROR_IO, "failed writing '" + path + "': " + why);
  }
}

void write_text_file(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  if (path.empty()) fail(PLB_ERROR_INVALID_ARGUMENT, "the path is empty");
  const fs::path tmp = scratch_beside(path, "write", fs::path(path).filename().string(), "");
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail(PLB_ERROR_IO, "cannot write '" + path + "': the folder cannot take a file");
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  // the check: the file holds every byte (a full disk may take fewer and say so only here)
  std::error_code ec;
  if (!wrote || !closed || fs::file_size(tmp, ec) != text.size() || ec) {
    fs::remove(tmp, ec);
    fail(PLB_ERROR_IO, "failed writing '" + path + "' (is the disk full?)");
  }
  rename_over(tmp, path);
}

}  // namespace plb
