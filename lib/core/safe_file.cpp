#include "core/safe_file.h"

#include <fcntl.h>
#include <linux/magic.h>
#include <sys/stat.h>
#include <sys/statfs.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>

#include "core/errors.h"

namespace plb {

namespace {

std::string errno_text(int e) { return std::strerror(e); }

// What a descriptor is, in words, when it is not a regular file.
std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a pipe (FIFO)";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

// ---- reading ------------------------------------------------------------------------------

InputFile::InputFile(const std::string& path, const std::string& what, uint64_t max_bytes)
    : max_(max_bytes), path_(path), what_(what) {
  const std::string head = "cannot read " + what + " '" + path + "': ";
  if (path.empty()) fail(PLB_ERROR_INVALID_ARGUMENT, "cannot read " + what + ": the path is empty");
  // O_NONBLOCK: opening a FIFO with no writer returns at once (it would block else), and the
  // descriptor's type refuses it below; a regular file ignores the flag.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) fail(PLB_ERROR_IO, head + errno_text(errno));
  struct stat st{};
  struct statfs fs{};
  std::string why;
  if (::fstat(fd_, &st) != 0) why = errno_text(errno);
  else if (!S_ISREG(st.st_mode)) why = "it is " + kind_of(st.st_mode) + ", not a regular file";
  else if (::fstatfs(fd_, &fs) == 0 && (fs.f_type == PROC_SUPER_MAGIC || fs.f_type == SYSFS_MAGIC))
    why = "it is a file of the kernel (/proc or /sys), not a regular file";
  if (!why.empty()) {
    ::close(fd_);
    fail(PLB_ERROR_IO, head + why);
  }
  size_ = uint64_t(st.st_size);
  if (size_ > max_bytes) {
    ::close(fd_);
    fail(PLB_ERROR_OUT_OF_RANGE, head + "it is " + std::to_string(size_) + " bytes; a " + what + " may have at most " +
                                     std::to_string(max_bytes) + " (docs/scenes.md, limits)");
  }
  // back to blocking reads (a regular file never blocks, but the flag is not ours to leave)
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
  const std::string self = "/proc/self/fd/" + std::to_string(fd_);
  struct stat again{};
  name_ = ::stat(self.c_str(), &again) == 0 && again.st_ino == st.st_ino && again.st_dev == st.st_dev ? self : path;
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::string InputFile::read_all() const {
  std::string out;
  out.resize(size_t(size_));
  size_t got = 0;
  for (;;) {
    if (got == out.size()) {
      // the file may have grown since fstat: read on, up to the cap
      if (out.size() >= max_) {
        char probe;
        const ssize_t more = ::pread(fd_, &probe, 1, off_t(got));
        if (more > 0)
          fail(PLB_ERROR_OUT_OF_RANGE, "cannot read " + what_ + " '" + path_ + "': it grew past " +
                                           std::to_string(max_) + " bytes while it was read");
        break;
      }
      out.resize(size_t(std::min<uint64_t>(max_, uint64_t(out.size()) * 2 + 4096)));
    }
    const ssize_t n = ::pread(fd_, &out[got], out.size() - got, off_t(got));
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(PLB_ERROR_IO, "cannot read " + what_ + " '" + path_ + "': " + errno_text(errno));
    }
    if (n == 0) break;
    got += size_t(n);
  }
  out.resize(got);
  return out;
}

std::string read_file(const std::string& path, const std::string& what, uint64_t max_bytes) {
  return InputFile(path, what, max_bytes).read_all();
}

// ---- writing ------------------------------------------------------------------------------

namespace {

// The temporaries being written, for the signal handler: fixed slots of fixed size, written
// before they are marked live, so that the handler reads only finished names (and calls only
// unlink, which is async-signal-safe).
constexpr int kScratchSlots = 64;
struct ScratchSlot {
  std::atomic<int> live{0};
  char name[4096] = {};
};
ScratchSlot g_scratch[kScratchSlots];
struct sigaction g_previous[4];
constexpr int kSignals[4] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

void on_signal(int sig, siginfo_t* info, void* context) {
  int k = 0;
  while (k < 4 && kSignals[k] != sig) ++k;
  const struct sigaction& old = g_previous[k < 4 ? k : 0];
  if (old.sa_flags & SA_SIGINFO) {
    if (old.sa_sigaction) old.sa_sigaction(sig, info, context);  // the program handles it: it goes on
    return;
  }
  if (old.sa_handler == SIG_IGN) return;
  if (old.sa_handler != SIG_DFL) {
    old.sa_handler(sig);
    return;
  }
  // the default ends the process: the temporaries go first
  for (auto& s : g_scratch)
    if (s.live.load(std::memory_order_acquire) == 2) ::unlink(s.name);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int k = 0; k < 4; ++k) {
      struct sigaction sa{};
      sa.sa_sigaction = on_signal;
      sa.sa_flags = SA_SIGINFO | SA_RESTART;
      sigemptyset(&sa.sa_mask);
      ::sigaction(kSignals[k], &sa, &g_previous[k]);
    }
  });
}

// Marks a temporary for the handler; -1 when every slot is taken (the write goes on unmarked).
int mark_scratch(const std::string& name) {
  if (name.size() >= sizeof(g_scratch[0].name)) return -1;
  for (int k = 0; k < kScratchSlots; ++k) {
    int free = 0;
    if (g_scratch[k].live.compare_exchange_strong(free, 1)) {
      std::memcpy(g_scratch[k].name, name.c_str(), name.size() + 1);
      g_scratch[k].live.store(2, std::memory_order_release);
      return k;
    }
  }
  return -1;
}

void unmark_scratch(int k) {
  if (k >= 0) g_scratch[k].live.store(0, std::memory_order_release);
}

// The mode a new file gets: 0666 less the umask (read from /proc, since umask() cannot be read
// without setting it, which would race with other threads).
mode_t new_file_mode() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("Umask:", 0) == 0) return mode_t(0666) & ~mode_t(std::stoul(line.substr(6), nullptr, 8));
  return 0644;
}

// Flushes a folder's entries (the rename) to the disk; a folder that cannot be opened is left.
void sync_folder(const std::string& folder) {
  const int d = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (d < 0) return;
  ::fsync(d);
  ::close(d);
}

}  // namespace

void write_file(const std::string& path, const std::string& verb, const std::string& suffix, const FileWriter& write,
                const FileCheck& check) {
  if (path.empty()) fail(PLB_ERROR_INVALID_ARGUMENT, "cannot " + verb + ": the path is empty");
  struct stat target{};
  const bool exists = ::stat(path.c_str(), &target) == 0;
  if (exists && !S_ISREG(target.st_mode))
    fail(PLB_ERROR_IO, "cannot " + verb + " '" + path + "': it is " + kind_of(target.st_mode) + ", not a regular file");
  const size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  if (base.empty()) fail(PLB_ERROR_INVALID_ARGUMENT, "cannot " + verb + " '" + path + "': it names a folder");
  // the name: the target's, shortened so that the whole stays within NAME_MAX
  std::string scratch = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) + "." +
                        base.substr(0, std::min<size_t>(base.size(), 180)) + ".XXXXXX" + suffix;
  install_handlers();
  const int fd = ::mkostemps(&scratch[0], int(suffix.size()), O_CLOEXEC);
  if (fd < 0) fail(PLB_ERROR_IO, "cannot " + verb + " '" + path + "': the folder cannot take a file (" + errno_text(errno) + ")");
  const int slot = mark_scratch(scratch);
  struct stat made{};
  ::fstat(fd, &made);
  const auto discard = [&] {
    ::unlink(scratch.c_str());
    ::close(fd);
    unmark_scratch(slot);
  };
  try {
    write(scratch, fd);
    if (check) check(scratch);
    // still ours: the name was not replaced by something else while a writer held it by name
    struct stat now{};
    if (::lstat(scratch.c_str(), &now) != 0 || now.st_ino != made.st_ino || now.st_dev != made.st_dev)
      fail(PLB_ERROR_IO, "failed writing '" + path + "': its temporary file was replaced while it was written");
    if (::fchmod(fd, exists ? target.st_mode & 07777 : new_file_mode()) != 0 || ::fsync(fd) != 0)
      fail(PLB_ERROR_IO, "failed writing '" + path + "': " + errno_text(errno) + " (is the disk full?)");
    if (::rename(scratch.c_str(), path.c_str()) != 0) fail(PLB_ERROR_IO, "failed writing '" + path + "': " + errno_text(errno));
  } catch (...) {
    discard();
    throw;
  }
  ::close(fd);
  unmark_scratch(slot);
  sync_folder(folder);
}

void write_file(const std::string& path, const std::string& bytes) {
  write_file(path, "write", "", [&](const std::string&, int fd) {
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail(PLB_ERROR_IO, "failed writing '" + path + "': " + errno_text(n < 0 ? errno : ENOSPC) + " (is the disk full?)");
      done += size_t(n);
    }
    struct stat st{};
    if (::fstat(fd, &st) != 0 || uint64_t(st.st_size) != bytes.size())
      fail(PLB_ERROR_IO, "failed writing '" + path + "': the file holds fewer bytes than were written (is the disk full?)");
  });
}

}  // namespace plb
