// The one way files are opened for reading and written in the library (docs/architecture.md,
// "Files"). Every reader (model, scene, stroke file, image, paper scan) goes through
// InputFile; every writer (images, fields, SVG, JSON, OBJ, reports) through write_file.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "plumbago/plumbago.h"

namespace plb {

// Size caps per kind of file read (bytes).
constexpr uint64_t kMaxSceneBytes = PLB_MAX_JSON_FILE_BYTES;  // a scene or stroke file's JSON
constexpr uint64_t kMaxImageBytes = uint64_t(2) << 30;    // an image file (compressed)

// A file opened for reading, checked on the opened descriptor (not on the path, which may change
// between a check and the open): a regular file, not one of the kernel's (/proc, /sys: regular
// by their type, but sized 0 or endless), at most max_bytes. Opened without blocking, so a FIFO
// is refused at once instead of waiting for a writer. PLB_ERROR_IO "cannot read <what> '<path>':
// ..." otherwise (PLB_ERROR_OUT_OF_RANGE for a file over the cap).
class InputFile {
 public:
  InputFile(const std::string& path, const std::string& what, uint64_t max_bytes);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  int descriptor() const { return fd_; }
  uint64_t size() const { return size_; }
  // A name that opens this very file again (/proc/self/fd/N), for readers that take a name
  // (OpenImageIO); the path itself where /proc is not mounted.
  const std::string& name() const { return name_; }
  // The whole file (at most the cap, even if it grows while it is read).
  std::string read_all() const;

 private:
  int fd_ = -1;
  uint64_t size_ = 0, max_ = 0;
  std::string path_, what_, name_;
};

// Reads a whole file: InputFile(path, what, max_bytes).read_all().
std::string read_file(const std::string& path, const std::string& what, uint64_t max_bytes);

// Writes `path` whole, never in place:
//   1. the target, if it exists, must be a regular file (PLB_ERROR_IO otherwise);
//   2. a temporary ".<name>.XXXXXX<suffix>" is created exclusively (O_EXCL: a link planted at its
//      name is never followed) in the target's folder, its name random;
//   3. write(scratch_name, fd) fills it (by the descriptor, or by the name for writers that take
//      a name), then check(scratch_name), if given, reads it back and throws if it is wrong;
//   4. the temporary must still be the file created in 2 (same inode), is given the target's
//      mode (a new file: 0666 less the umask), flushed to the disk (fsync) and renamed over the
//      target.
// Any failure removes the temporary and leaves the old file as it was. A SIGINT, SIGTERM, SIGHUP
// or SIGQUIT that ends the process during the write removes the temporary first. `verb` words
// the messages ("write", "save").
using FileWriter = std::function<void(const std::string& scratch_name, int fd)>;
using FileCheck = std::function<void(const std::string& scratch_name)>;
void write_file(const std::string& path, const std::string& verb, const std::string& suffix, const FileWriter& write,
                const FileCheck& check = nullptr);

// write_file with the bytes given, checked by the file's size.
void write_file(const std::string& path, const std::string& bytes);

}  // namespace plb
