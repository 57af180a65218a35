#include "core/disk_cache.h"

#include <dirent.h>
#include <elf.h>
#include <fcntl.h>
#include <link.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/budget.h"
#include "core/safe_file.h"

namespace plb {

namespace {

constexpr char kMagic[8] = {'P', 'L', 'B', 'C', 'A', 'C', 'H', '1'};
constexpr const char* kPrefix = "plb-";
constexpr const char* kSuffix = ".cache";
constexpr uint64_t kMaxEntryBytes = uint64_t(64) << 20;

uint64_t fnv1a(const char* p, size_t n, uint64_t h) {
  for (size_t i = 0; i < n; ++i) h = (h ^ uint8_t(p[i])) * 1099511628211ull;
  return h;
}
uint64_t fnv1a(const std::string& s, uint64_t h = 1469598103934665603ull) { return fnv1a(s.data(), s.size(), h); }

std::string hex(const unsigned char* p, size_t n) {
  static const char digits[] = "0123456789abcdef";
  std::string s;
  for (size_t i = 0; i < n; ++i) s += digits[p[i] >> 4], s += digits[p[i] & 15];
  return s;
}
std::string hex64(uint64_t v) {
  unsigned char b[8];
  for (int i = 0; i < 8; ++i) b[i] = uint8_t(v >> (56 - 8 * i));
  return hex(b, 8);
}

// The GNU build ID of the loaded object that holds `addr` (this library, or the program it is
// linked into), from its PT_NOTE segments.
struct FindBuildId {
  uintptr_t addr;
  std::string id;
};
int find_build_id(dl_phdr_info* info, size_t, void* data) {
  auto* f = static_cast<FindBuildId*>(data);
  bool holds = false;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    const uintptr_t lo = info->dlpi_addr + ph.p_vaddr;
    if (ph.p_type == PT_LOAD && f->addr >= lo && f->addr - lo < ph.p_memsz) holds = true;
  }
  if (!holds) return 0;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const char* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
    const size_t align = ph.p_align == 8 ? 8 : 4;
    const auto up = [&](size_t n) { return (n + align - 1) / align * align; };
    for (size_t off = 0; off + sizeof(ElfW(Nhdr)) <= ph.p_memsz;) {
      ElfW(Nhdr) nh;
      std::memcpy(&nh, p + off, sizeof nh);
      const size_t name_at = off + sizeof nh, desc_at = name_at + up(nh.n_namesz), next = desc_at + up(nh.n_descsz);
      if (next > ph.p_memsz || next <= off) break;
      if (nh.n_type == NT_GNU_BUILD_ID && nh.n_namesz == 4 && std::memcmp(p + name_at, "GNU", 4) == 0 && nh.n_descsz > 0) {
        f->id = hex(reinterpret_cast<const unsigned char*>(p + desc_at), nh.n_descsz);
        return 1;
      }
      off = next;
    }
  }
  return 1;  // the object holds no build ID
}

std::string folder() {
  if (build_identity().empty()) return "";
  if (const char* e = std::getenv("PLUMBAGO_CACHE_DIR")) return (!*e || std::strcmp(e, "off") == 0) ? "" : e;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x == '/') return std::string(x) + "/plumbago";
  if (const char* h = std::getenv("HOME"); h && *h == '/') return std::string(h) + "/.cache/plumbago";
  return "";
}

uint64_t limit_bytes() { return std::min<uint64_t>(env_number("PLUMBAGO_CACHE_MB", 256), uint64_t(1) << 40) << 20; }

std::string full_key(const std::string& key) { return build_identity() + '|' + key; }

std::string entry_path(const std::string& dir, const std::string& full) {
  return dir + '/' + kPrefix + hex64(fnv1a(full)) + hex64(fnv1a(full, 0x84222325cbf29ce4ull)) + kSuffix;
}

void put_u64(std::string& s, uint64_t v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); }

struct Entry {
  std::string path;
  uint64_t bytes;
  timespec used;
};
// The folder's entries (files named as entry_path names them), oldest use first.
std::vector<Entry> entries(const std::string& dir) {
  std::vector<Entry> out;
  DIR* d = opendir(dir.c_str());
  if (!d) return out;
  while (const dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() != std::strlen(kPrefix) + 32 + std::strlen(kSuffix) || name.rfind(kPrefix, 0) != 0 ||
        name.compare(name.size() - std::strlen(kSuffix), std::string::npos, kSuffix) != 0)
      continue;
    struct stat st;
    const std::string path = dir + '/' + name;
    if (lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) out.push_back({path, uint64_t(st.st_size), st.st_mtim});
  }
  closedir(d);
  std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) {
    return a.used.tv_sec != b.used.tv_sec ? a.used.tv_sec < b.used.tv_sec : a.used.tv_nsec < b.used.tv_nsec;
  });
  return out;
}

}  // namespace

const std::string& build_identity() {
  static const std::string id = [] {
    FindBuildId f{reinterpret_cast<uintptr_t>(&find_build_id), ""};
    dl_iterate_phdr(find_build_id, &f);
    return f.id;
  }();
  return id;
}

DiskCacheInfo disk_cache_info() {
  DiskCacheInfo info;
  info.folder = folder();
  if (info.folder.empty()) return info;
  info.limit_bytes = limit_bytes();
  for (const Entry& e : entries(info.folder)) ++info.files, info.bytes += e.bytes;
  return info;
}

std::optional<std::string> disk_cache_read(const std::string& key) {
  const std::string dir = folder();
  if (dir.empty()) return std::nullopt;
  const std::string full = full_key(key), path = entry_path(dir, full);
  std::string bytes;
  try {
    if (access(path.c_str(), F_OK) != 0) return std::nullopt;
    bytes = read_file(path, "cache entry", kMaxEntryBytes);
  } catch (...) {
    return std::nullopt;
  }
  // magic, key length, key, payload length, payload, checksum of all before it
  const size_t head = sizeof kMagic + 8;
  if (bytes.size() < head + 16 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return std::nullopt;
  uint64_t key_len = 0, payload_len = 0, sum = 0;
  std::memcpy(&key_len, bytes.data() + sizeof kMagic, 8);
  if (key_len != full.size() || bytes.size() - head - 16 < key_len) return std::nullopt;
  std::memcpy(&payload_len, bytes.data() + head + key_len, 8);
  if (payload_len != bytes.size() - head - key_len - 16) return std::nullopt;
  std::memcpy(&sum, bytes.data() + bytes.size() - 8, 8);
  if (bytes.compare(head, key_len, full) != 0 || sum != fnv1a(bytes.data(), bytes.size() - 8, 1469598103934665603ull))
    return std::nullopt;
  utimensat(AT_FDCWD, path.c_str(), nullptr, 0);  // used now: the last to be removed
  return bytes.substr(head + key_len + 8, payload_len);
}

void disk_cache_write(const std::string& key, const std::string& payload) {
  const std::string dir = folder();
  if (dir.empty()) return;
  const uint64_t limit = limit_bytes();  // a bad PLUMBAGO_CACHE_MB is the caller's error
  try {
    const std::string full = full_key(key);
    std::string bytes(kMagic, sizeof kMagic);
    put_u64(bytes, full.size());
    bytes += full;
    put_u64(bytes, payload.size());
    bytes += payload;
    put_u64(bytes, fnv1a(bytes.data(), bytes.size(), 1469598103934665603ull));
    std::error_code made;
    std::filesystem::create_directories(dir, made);
    if (bytes.size() > std::min(limit, kMaxEntryBytes) || made) return;
    write_file(entry_path(dir, full), bytes);
    // the bound: the least recently used go first (another process may remove them too)
    std::vector<Entry> all = entries(dir);
    uint64_t total = 0;
    for (const Entry& e : all) total += e.bytes;
    for (size_t i = 0; i < all.size() && total > limit; ++i)
      if (unlink(all[i].path.c_str()) == 0 || errno == ENOENT) total -= all[i].bytes;
  } catch (...) {
    // a folder that cannot be written leaves the result uncached
  }
}

uint64_t disk_cache_clear() {
  const std::string dir = folder();
  if (dir.empty()) return 0;
  uint64_t n = 0;
  for (const Entry& e : entries(dir)) n += unlink(e.path.c_str()) == 0;
  return n;
}

}  // namespace plb
