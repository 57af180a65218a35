// Text files written whole: beside the target, checked, then renamed over it.
#pragma once
#include <string>

namespace plb {

// Writes `text` to `path` through a temporary file beside it that is read back (its size) and
// renamed over the target, so a full disk or a failed write never leaves a broken file where a
// good one stood. Throws PLB_ERROR_IO (also for paths that are not regular files).
void write_text_file(const std::string& path, const std::string& text);

}  // namespace plb
