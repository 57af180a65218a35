// Shared by the fuzz targets: a scratch folder of the process's own for the inputs that the
// library reads from files, and a reader that turns the input's bytes into choices.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace plbfuzz {

// A folder made once under $TMPDIR (or /tmp) and removed when the process exits normally.
inline const std::string& scratch_dir() {
  static const std::string dir = [] {
    const char* t = std::getenv("TMPDIR");
    std::string tmpl = std::string(t && *t ? t : "/tmp") + "/plumbago-fuzz-XXXXXX";
    if (!mkdtemp(tmpl.data())) std::abort();
    static struct Remove {
      std::string d;
      ~Remove() {
        std::error_code ec;
        std::filesystem::remove_all(d, ec);
      }
    } remove{tmpl};
    return tmpl;
  }();
  return dir;
}

// Writes the bytes to scratch_dir()/name and returns the path.
inline std::string write_file(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = scratch_dir() + "/" + name;
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  f.close();
  if (!f) std::abort();  // the harness itself failed, not the library
  return path;
}

// Reads choices from the input; past its end every read is 0, so any input is a whole program.
class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : p_(data), n_(size) {}
  bool done() const { return n_ == 0; }
  size_t left() const { return n_; }
  uint8_t byte() {
    if (!n_) return 0;
    --n_;
    return *p_++;
  }
  uint32_t u32() {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = v << 8 | byte();
    return v;
  }
  // One of `count` choices.
  size_t pick(size_t count) { return count ? byte() % count : 0; }
  template <class T, size_t N>
  const T& pick(const T (&table)[N]) { return table[pick(N)]; }
  // A float: mostly ordinary values, sometimes the ones validation must refuse (NaN, infinities,
  // huge) or raw bit patterns.
  float number() {
    switch (byte() % 8) {
      case 0: return float(byte()) / 255.f;                   // [0, 1]
      case 1: return float(int8_t(byte()));                    // small integers
      case 2: return (float(byte()) - 64.f) * 0.75f;          // positions around a small paper
      case 3: {
        static const float special[] = {0.f, -0.f, 1.f, -1.f, 0.5f, 1e-30f, -1e-30f, 1e30f, -1e30f,
                                        3.4e38f, -3.4e38f, __builtin_nanf(""), __builtin_inff(),
                                        -__builtin_inff(), 75.f, 75.0001f, 8.f, 8.0001f, 4800.f,
                                        1e7f, 2147483648.f};
        return pick(special);
      }
      case 4: {
        uint32_t bits = u32();
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
      }
      default: return float(byte()) / 16.f;                   // [0, 16)
    }
  }
  // A string of up to `max` bytes taken from the input.
  std::string text(size_t max) {
    size_t len = std::min<size_t>(byte(), max);
    std::string s;
    while (len-- && n_) s += char(byte());
    return s;
  }

 private:
  const uint8_t* p_;
  size_t n_;
};

}  // namespace plbfuzz
