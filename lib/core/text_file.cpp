#include "core/text_file.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>

#include "core/errors.h"

namespace plb {

void write_text_file(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  if (path.empty()) fail(PLB_ERROR_INVALID_ARGUMENT, "the path is empty");
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    fail(PLB_ERROR_IO, "cannot write '" + path + "': it is not a regular file");
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".plumbago-" +
                                               std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail(PLB_ERROR_IO, "cannot write '" + path + "': the folder cannot take a file");
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  // the check: the file holds every byte (a full disk may take fewer and say so only here)
  if (!wrote || !closed || fs::file_size(tmp, ec) != text.size() || ec) {
    fs::remove(tmp, ec);
    fail(PLB_ERROR_IO, "failed writing '" + path + "' (is the disk full?)");
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    fail(PLB_ERROR_IO, "failed writing '" + path + "': " + ec.message());
  }
}

}  // namespace plb
