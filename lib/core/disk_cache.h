// A cache of computed results on disk (tone value charts), kept between processes as PoCL keeps
// its built kernels (docs/architecture.md, "The chart cache"). Each entry is one file named by a
// hash of its key; the file holds the whole key, its payload and a checksum, and is used only
// when all three read back exactly, so a hash collision, a truncated or tampered file, or a file
// of another build is a miss, never a wrong result. Every key a caller gives is prefixed with
// the build's identity (the library's GNU build ID), so a rebuilt library never reads an older
// build's results.
//
//   PLUMBAGO_CACHE_DIR  the folder; unset: $XDG_CACHE_HOME/plumbago, else ~/.cache/plumbago;
//                       "off" (or empty): no disk cache
//   PLUMBAGO_CACHE_MB   the bound on the folder's entries, least recently used removed first
//                       (default 256)
//
// The cache is an optimisation: a folder that cannot be made or written leaves results
// uncached, never an error.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace plb {

struct DiskCacheInfo {
  std::string folder;  // empty when the cache is off
  uint64_t files = 0, bytes = 0, limit_bytes = 0;
};

// The folder (empty when off) and what its entries hold.
DiskCacheInfo disk_cache_info();
// The payload stored under key, if a valid entry holds it (the entry is marked used).
std::optional<std::string> disk_cache_read(const std::string& key);
// Stores payload under key, then removes the least recently used entries past the bound.
void disk_cache_write(const std::string& key, const std::string& payload);
// Removes every entry; returns how many.
uint64_t disk_cache_clear();

// The library build's identity ("" when the object has no GNU build ID: the cache is then off).
const std::string& build_identity();

}  // namespace plb
