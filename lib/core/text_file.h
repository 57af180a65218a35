// Files written whole: beside the target, checked, then renamed over it (text files here, images
// in image_io.cpp).
#pragma once
#include <filesystem>
#include <string>

namespace plb {

// Writes `text` to `path` through a temporary file beside it that is read back (its size) and
// renamed over the target, so a full disk or a failed write never leaves a broken file where a
// good one stood. Throws PLB_ERROR_IO (also for paths that are not regular files).
void write_text_file(const std::string& path, const std::string& text);

// A scratch path beside `path` to write it whole: ".<name>.plumbago-<pid>-<n><suffix>" in the
// target's folder. A device or pipe cannot be checked after the write (a full device takes
// nothing and the writer may not notice), so files go to regular files only: PLB_ERROR_IO
// "cannot <verb> '<path>': it is not a regular file" when the path names anything else.
std::filesystem::path scratch_beside(const std::string& path, const std::string& verb, const std::string& name,
                                     const std::string& suffix);
// Renames the checked scratch file over the target; PLB_ERROR_IO (the scratch file removed) when
// that fails.
void rename_over(const std::filesystem::path& scratch, const std::string& path);

}  // namespace plb
