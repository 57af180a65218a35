// Large fields in fresh memory: most of what a big paper's first commit costs is the system
// handing out and zeroing pages, not the arithmetic.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>
#include <vector>

namespace plb {

// Asks the system to back [p, p + bytes) with 2 MiB pages where it is large (8 MiB or more):
// its first touch then takes a fault per 2 MiB instead of per 4 KiB. Only advice (Linux).
void advise_huge_pages(void* p, size_t bytes);

// An allocator of memory that comes zeroed from the system (calloc, advised onto large pages),
// whose elements a vector's growth leaves as they are (default-initialised): a fresh vector
// resized to n holds n zeros that cost nothing until written. A resize into capacity already
// used would leave old values, so size only fresh vectors with it (a swap with an empty one).
template <class T>
struct ZeroedAllocator {
  using value_type = T;
  ZeroedAllocator() = default;
  template <class U>
  ZeroedAllocator(const ZeroedAllocator<U>&) noexcept {}
  T* allocate(size_t n) {
    if (n > (SIZE_MAX - kAlign) / sizeof(T)) throw std::bad_alloc();
    if (!kOver) {
      void* p = std::calloc(n, sizeof(T));
      if (!p) throw std::bad_alloc();
      advise_huge_pages(p, n * sizeof(T));
      return static_cast<T*>(p);
    }
    // over-aligned: the block rounded up, the pointer calloc gave just before it (calloc's
    // alignment leaves at least that much room)
    char* raw = static_cast<char*>(std::calloc(n * sizeof(T) + kAlign, 1));
    if (!raw) throw std::bad_alloc();
    char* p = raw + (kAlign - reinterpret_cast<uintptr_t>(raw) % kAlign);
    std::memcpy(p - sizeof(char*), &raw, sizeof(char*));
    advise_huge_pages(p, n * sizeof(T));
    return reinterpret_cast<T*>(p);
  }
  void deallocate(T* p, size_t) noexcept {
    if (!kOver) return std::free(p);
    char* raw;
    std::memcpy(&raw, reinterpret_cast<char*>(p) - sizeof(char*), sizeof(char*));
    std::free(raw);
  }
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
  template <class U>
  bool operator==(const ZeroedAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const ZeroedAllocator<U>&) const noexcept { return false; }

 private:
  static constexpr size_t kAlign = alignof(T);
  static constexpr bool kOver = kAlign > alignof(std::max_align_t);
  static_assert(!kOver || alignof(std::max_align_t) >= sizeof(char*), "room for the block's pointer");
};
template <class T>
using ZeroedVector = std::vector<T, ZeroedAllocator<T>>;

}  // namespace plb
