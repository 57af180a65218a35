// The one way files are read and written (lib/core/safe_file.h): every reader refuses what is
// not a regular file, at once; every writer goes through an exclusive temporary, keeps the
// target's mode, leaves the old file whole when the disk is full, and leaves no temporary behind
// on failure or on a signal.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "core/disk_cache.h"
#include "core/errors.h"
#include "core/image_io.h"
#include "core/safe_file.h"
#include "model/paper_texture.h"
#include "scene/mesh.h"
#include "scene/scene_json.h"
#include "scene/spec.h"
#include "scene/tone_chart.h"
#include "strokes/svg.h"
#include "support.h"

using namespace plbtest;
namespace fs = std::filesystem;

namespace {

fs::path folder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("plumbago-test-files-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string contents(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// The names in a folder other than `keep` (temporaries left behind).
std::vector<std::string> others(const fs::path& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), n) == keep.end()) out.push_back(n);
  }
  return out;
}

struct Reader {
  const char* what;
  std::function<void(const std::string&)> read;
};

const std::vector<Reader>& readers() {
  static const std::vector<Reader> r = {
      {"model", [](const std::string& p) { plb::load_obj(p); }},
      {"scene", [](const std::string& p) { plb::load_scene_file(p); }},
      {"image", [](const std::string& p) { plb::read_luminance(p); }},
      {"image size", [](const std::string& p) { int w, h; plb::image_dimensions(p, w, h); }},
      {"paper scan", [](const std::string& p) { plb::image_heights(p, 8, 8); }},
      {"file (stroke files, plbReadFile)", [](const std::string& p) { plb::read_file(p, "stroke file", 1 << 20); }},
  };
  return r;
}

// A 256 x 256 image of noise: a PNG of about 64 KB that no format shrinks much.
std::vector<float> noise(size_t n) {
  Rng rng(7);
  std::vector<float> v(n);
  for (auto& x : v) x = float(rng.uniform());
  return v;
}

struct Writer {
  const char* name;  // the target's file name
  std::function<void(const std::string&)> write;
};

const std::vector<Writer>& writers() {
  static const std::vector<Writer> w = [] {
    std::vector<Writer> out;
    out.push_back({"grey.png", [](const std::string& p) { plb::write_grey(p, 256, 256, noise(256 * 256)); }});
    out.push_back({"grey.tif", [](const std::string& p) { plb::write_grey(p, 256, 256, noise(256 * 256)); }});
    out.push_back({"tinted.png", [](const std::string& p) {
                     PlbSaveOptions o = plb::default_save_options();
                     o.tint = 1;
                     plb::write_intensity(p, 256, 256, noise(256 * 256), o);
                   }});
    out.push_back({"fields.exr", [](const std::string& p) {
                     plb::write_exr_channels(p, 128, 128, {"height", "graphite"}, {noise(128 * 128), noise(128 * 128)});
                   }});
    out.push_back({"strokes.svg", [](const std::string& p) {
                     std::vector<PlbDab> dabs(4000);
                     for (size_t i = 0; i < dabs.size(); ++i) {
                       dabs[i] = PlbDab{};
                       dabs[i].x = float(i % 97), dabs[i].y = float(i / 97), dabs[i].pressure = 0.5f;
                       dabs[i].size = dabs[i].coefficients = 1, dabs[i].width = 0.5f;
                       std::memcpy(dabs[i].grade, "HB", 3);
                     }
                     std::vector<PlbStroke> strokes(40);
                     for (size_t s = 0; s < strokes.size(); ++s)
                       strokes[s] = PlbStroke{uint64_t(s * 100), 100, 0, -1, -1, -1, -1, 0};
                     PlbSvgOptions o{};
                     o.size = sizeof o;
                     plb::write_strokes_svg(p, plb::SvgPaper{128, 128, 150}, strokes.data(), strokes.size(),
                                            dabs.data(), dabs.size(), o);
                   }});
    out.push_back({"model.obj", [](const std::string& p) {
                     std::vector<plb::Vec3> v;
                     std::vector<std::vector<int>> f;
                     for (int i = 0; i < 3000; ++i) v.push_back({double(i), double(i % 7), double(i % 13)});
                     for (int i = 0; i + 2 < 3000; i += 3) f.push_back({i, i + 1, i + 2});
                     plb::write_obj(p, v, f, "test");
                   }});
    out.push_back({"text.json", [](const std::string& p) { plb::write_file(p, std::string(100000, 'x')); }});
    return out;
  }();
  return w;
}

// Caps the size of files this process writes (a full disk, as the writer sees it: EFBIG, and
// SIGXFSZ ignored) for the scope.
struct FileSizeCap {
  rlimit old{};
  void (*old_handler)(int) = nullptr;
  explicit FileSizeCap(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old);
    old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit cap = old;
    cap.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &cap);
  }
  ~FileSizeCap() {
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, old_handler);
  }
};

}  // namespace

TEST_CASE("every reader refuses a FIFO, a device, a folder and /proc files at once", "[files]") {
  const fs::path dir = folder("readers");
  const std::string fifo = (dir / "pipe.obj").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // were a reader to block in open() on the FIFO, this opens its other end after 10 s so that
  // the test fails instead of hanging
  std::atomic<bool> done{false};
  std::thread watchdog([&] {
    for (int i = 0; i < 1000 && !done; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!done) {
      const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd >= 0) ::close(fd);
    }
  });
  const char* proc_files[] = {"/proc/self/status", "/proc/self/maps", "/proc/version"};
  for (const Reader& r : readers()) {
    std::vector<std::string> hostile = {fifo, "/dev/zero", "/dev/null", dir.string()};
    for (const char* p : proc_files)
      if (fs::exists(p)) hostile.push_back(p);
    if (fs::exists("/sys/kernel/mm/transparent_hugepage/enabled")) hostile.push_back("/sys/kernel/mm/transparent_hugepage/enabled");
    for (const std::string& p : hostile) {
      INFO(r.what << " reading " << p);
      std::string message;
      const auto t0 = std::chrono::steady_clock::now();
      const PlbError e = error_of([&] { r.read(p); }, &message);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      INFO(message << " (" << seconds << " s)");
      CHECK(e == PLB_ERROR_IO);
      CHECK(message.find("not a regular file") != std::string::npos);
      // the bound for a loaded machine; the figure itself is in the notes (~0.1 ms)
      CHECK(seconds < 2.0);
    }
  }
  done = true;
  watchdog.join();
}

TEST_CASE("readers cap the size they read; a link to a regular file is read", "[files]") {
  const fs::path dir = folder("caps");
  const std::string big = (dir / "big.json").string();
  write_text(big, std::string(2000, ' ') + "{}");
  std::string message;
  CHECK(error_of([&] { plb::read_file(big, "stroke file", 1000); }, &message) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(message.find("2002 bytes") != std::string::npos);
  CHECK(plb::read_file(big, "stroke file", 2002).size() == 2002);
  // a symbolic link to a regular file is that file (the check is on what was opened)
  const fs::path link = dir / "link.json";
  fs::create_symlink(big, link);
  CHECK(plb::read_file(link.string(), "stroke file", 4096).size() == 2002);
  // a link to a device is the device
  const fs::path to_dev = dir / "zero.obj";
  fs::create_symlink("/dev/zero", to_dev);
  CHECK(error_of([&] { plb::load_obj(to_dev.string()); }, &message) == PLB_ERROR_IO);
  CHECK(message.find("a device") != std::string::npos);
  // an image read by its descriptor's name keeps working under a misleading extension
  const std::string png = (dir / "real.png").string(), named_tif = (dir / "real_png.tif").string();
  plb::write_grey(png, 4, 3, std::vector<float>(12, 0.25f));
  fs::copy_file(png, named_tif);
  const plb::GreyImage a = plb::read_luminance(png), b = plb::read_luminance(named_tif);
  CHECK(a.width == 4);
  CHECK(b.height == 3);
  CHECK(a.pixels == b.pixels);
}

TEST_CASE("every writer keeps the target's mode, and a new file gets 0666 less the umask", "[files]") {
  const fs::path dir = folder("modes");
  for (const Writer& w : writers()) {
    INFO(w.name);
    const fs::path target = dir / w.name;
    w.write(target.string());
    const mode_t umask_now = ::umask(022);
    ::umask(umask_now);
    CHECK((fs::status(target).permissions() & fs::perms::all) == fs::perms(0666 & ~umask_now));
    fs::permissions(target, fs::perms(0600));
    w.write(target.string());
    CHECK((fs::status(target).permissions() & fs::perms::all) == fs::perms(0600));
    fs::permissions(target, fs::perms(0640));
    w.write(target.string());
    CHECK((fs::status(target).permissions() & fs::perms::all) == fs::perms(0640));
  }
  CHECK(others(dir, [] {
          std::vector<std::string> n;
          for (const Writer& w : writers()) n.push_back(w.name);
          return n;
        }()).empty());
}

TEST_CASE("a full disk leaves every writer's old file whole, and no temporary", "[files]") {
  const fs::path dir = folder("full");
  for (const Writer& w : writers()) {
    INFO(w.name);
    // the size the writer writes, then a cap at half of it
    const fs::path probe = dir / ("probe-" + std::string(w.name));
    w.write(probe.string());
    const auto size = fs::file_size(probe);
    fs::remove(probe);
    REQUIRE(size > 2048);
    const fs::path target = dir / w.name;
    const std::string old = "the old file\n";
    write_text(target.string(), old);
    std::string message;
    PlbError e;
    {
      FileSizeCap cap(size / 2);
      e = error_of([&] { w.write(target.string()); }, &message);
    }
    INFO(message);
    CHECK(e == PLB_ERROR_IO);
    CHECK(contents(target) == old);
    CHECK(others(dir, {w.name}) == std::vector<std::string>{});
    fs::remove(target);
  }
}

TEST_CASE("writers refuse targets that are not regular files and never follow a planted link", "[files]") {
  const fs::path dir = folder("targets");
  const std::string fifo = (dir / "pipe.png").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::string message;
  for (const std::string& target : {fifo, std::string("/dev/null"), dir.string() + "/"}) {
    INFO(target);
    CHECK(error_of([&] { plb::write_file(target, "x"); }, &message) != PLB_ERROR_NONE);
  }
  CHECK(error_of([&] { plb::write_grey(fifo, 2, 2, std::vector<float>(4, 0.5f)); }, &message) == PLB_ERROR_IO);
  CHECK(message.find("a pipe (FIFO), not a regular file") != std::string::npos);
  // links planted at the names of the old scheme's temporaries (".<name>.plumbago-<pid>-<n>")
  // point at a victim file, which every writer must leave alone
  const fs::path victim = dir / "victim.txt";
  write_text(victim.string(), "victim\n");
  for (const Writer& w : writers()) {
    const std::string stem = fs::path(w.name).stem().string(), ext = fs::path(w.name).extension().string();
    for (int n = 0; n < 64; ++n)
      for (const std::string& name : {"." + stem + ".plumbago-" + std::to_string(::getpid()) + "-" + std::to_string(n) + ext,
                                      "." + std::string(w.name) + ".plumbago-" + std::to_string(::getpid()) + "-" + std::to_string(n)}) {
        std::error_code ec;
        fs::create_symlink(victim, dir / name, ec);
      }
    w.write((dir / w.name).string());
  }
  CHECK(contents(victim) == "victim\n");
}

TEST_CASE("a signal that ends the process during a write leaves no temporary", "[files]") {
  // SIGHUP: Catch2 handles SIGTERM and SIGINT itself (the library's handler then leaves the
  // ending to it); SIGHUP's default ends the process, as SIGTERM's does outside a test runner
  const fs::path dir = folder("signal");
  const fs::path target = dir / "out.txt";
  write_text(target.string(), "old\n");
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    try {
      plb::write_file(target.string(), "save", "", [](const std::string&, int fd) {
        if (::write(fd, "partial", 7) != 7) ::_exit(3);
        ::kill(::getpid(), SIGHUP);
        ::_exit(4);  // not reached: the signal ends the process
      });
    } catch (...) {
    }
    ::_exit(5);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFSIGNALED(status));
  CHECK((WIFSIGNALED(status) && WTERMSIG(status) == SIGHUP));
  CHECK(contents(target) == "old\n");
  CHECK(others(dir, {"out.txt"}) == std::vector<std::string>{});
}

namespace {

// PLUMBAGO_CACHE_DIR (and PLUMBAGO_CACHE_MB) for one test, restored after it.
struct CacheFolder {
  std::string before;
  bool had;
  explicit CacheFolder(const std::string& dir) {
    const char* b = std::getenv("PLUMBAGO_CACHE_DIR");
    had = b != nullptr, before = b ? b : "";
    ::setenv("PLUMBAGO_CACHE_DIR", dir.c_str(), 1);
  }
  ~CacheFolder() {
    if (had) ::setenv("PLUMBAGO_CACHE_DIR", before.c_str(), 1);
    else ::unsetenv("PLUMBAGO_CACHE_DIR");
    ::unsetenv("PLUMBAGO_CACHE_MB");
  }
};

std::vector<fs::path> cache_entries(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".cache") out.push_back(e.path());
  return out;
}

bool same_entries(const std::vector<plb::ToneEntry>& a, const std::vector<plb::ToneEntry>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const plb::ToneEntry &x = a[i], &y = b[i];
    // bit for bit: the doubles as stored (memcmp, so that even a NaN would have to match)
    if (std::memcmp(&x.vmin, &y.vmin, 8) || std::memcmp(&x.vmax, &y.vmax, 8) || std::memcmp(&x.av, &y.av, 8) ||
        std::memcmp(&x.pressure, &y.pressure, 8) || x.passes != y.passes || x.grade != y.grade ||
        x.scaled_av.size() != y.scaled_av.size() ||
        (!x.scaled_av.empty() && std::memcmp(x.scaled_av.data(), y.scaled_av.data(), 8 * x.scaled_av.size())))
      return false;
  }
  return true;
}
bool same_chart(const plb::ToneChart& a, const plb::ToneChart& b) {
  return a.swatch == b.swatch && same_entries(a.entries, b.entries) && same_entries(a.palette, b.palette) &&
         a.image.size() == b.image.size() && std::memcmp(a.image.data(), b.image.data(), 4 * a.image.size()) == 0;
}

plb::ShadingSpec cache_test_shading() {
  plb::StepSpec st;
  st.shading.method = plb::ShadingMethod::Mass;
  st.shading.chart.size = 3;  // small charts: the test simulates a dozen
  st.shading.chart.max_passes = 2;
  plb::apply_method_defaults(st);
  return st.shading;
}

}  // namespace

TEST_CASE("tone value charts are kept on disk: a new device reads them back bit for bit, a damaged entry is simulated again", "[files][cache]") {
  REQUIRE_FALSE(plb::build_identity().empty());  // Debian's toolchains link with a GNU build ID
  const fs::path dir = folder("chart-cache") / "made" / "as needed";
  CacheFolder env(dir.string());
  REQUIRE(plb::disk_cache_info().folder == dir.string());
  CHECK(plb::disk_cache_clear() == 0);
  plb::ParamSet paper("paper");
  paper.set_float("dpi", 100);
  const plb::ShadingSpec shading = cache_test_shading();
  plb::ChartSource from;
  const auto fresh = [] { return plb::Device::open("reference"); };  // an empty memory cache each
  const auto built = plb::tone_chart(fresh(), paper, shading, true, &from);
  CHECK(from == plb::ChartSource::Built);
  REQUIRE(cache_entries(dir).size() == 1);
  const plb::DiskCacheInfo info = plb::disk_cache_info();
  CHECK(info.files == 1);
  CHECK(info.bytes == fs::file_size(cache_entries(dir)[0]));
  CHECK(info.limit_bytes == (uint64_t(256) << 20));

  auto dev = fresh();
  const auto read = plb::tone_chart(dev, paper, shading, true, &from);
  CHECK(from == plb::ChartSource::Disk);
  CHECK(same_chart(*built, *read));
  plb::tone_chart(dev, paper, shading, true, &from);
  CHECK(from == plb::ChartSource::Memory);
  // what the key holds: another paper, or the chart without the pressure scales, is another entry
  paper.set_float("dpi", 101);
  plb::tone_chart(fresh(), paper, shading, true, &from);
  CHECK(from == plb::ChartSource::Built);
  paper.set_float("dpi", 100);
  plb::tone_chart(fresh(), paper, shading, false, &from);
  CHECK(from == plb::ChartSource::Built);
  CHECK(cache_entries(dir).size() == 3);
  REQUIRE(plb::disk_cache_clear() == 3);
  CHECK(cache_entries(dir).empty());

  // every entry damaged in turn: a byte changed, the file cut short, emptied, or not a regular
  // file; each is a miss, the chart is simulated again (the same chart) and the entry rewritten
  plb::tone_chart(fresh(), paper, shading, true, &from);
  REQUIRE(cache_entries(dir).size() == 1);
  const fs::path entry = cache_entries(dir)[0];
  const std::string good = contents(entry);
  const std::vector<std::pair<const char*, std::function<void()>>> damage = {
      {"a byte of the payload changed", [&] { std::string b = good; b[b.size() / 2] ^= 0x10; write_text(entry.string(), b); }},
      {"a byte of the key changed", [&] { std::string b = good; b[20] ^= 0x01; write_text(entry.string(), b); }},
      {"the checksum changed", [&] { std::string b = good; b.back() ^= 0x80; write_text(entry.string(), b); }},
      {"cut short", [&] { write_text(entry.string(), good.substr(0, good.size() / 3)); }},
      {"empty", [&] { write_text(entry.string(), ""); }},
      {"past the entry cap", [&] {
         std::ofstream f(entry, std::ios::binary | std::ios::trunc);
         f.seekp((std::streamoff(64) << 20) + 1);
         f.put('x');
       }},
  };
  for (const auto& [what, harm] : damage) {
    INFO(what);
    harm();
    const auto again = plb::tone_chart(fresh(), paper, shading, true, &from);
    CHECK(from == plb::ChartSource::Built);
    CHECK(same_chart(*built, *again));
    CHECK(contents(entry) == good);  // written again, whole
  }
  // a FIFO or a folder at the entry's name: read at once as a miss, left as it is (the chart is
  // not cached), never an error or a wait
  for (const char* kind : {"fifo", "folder"}) {
    INFO(kind);
    fs::remove(entry);
    if (std::string(kind) == "fifo") REQUIRE(::mkfifo(entry.c_str(), 0600) == 0);
    else fs::create_directory(entry);
    const auto t0 = std::chrono::steady_clock::now();
    const auto again = plb::tone_chart(fresh(), paper, shading, true, &from);
    CHECK(from == plb::ChartSource::Built);
    CHECK(same_chart(*built, *again));
    CHECK_FALSE(fs::is_regular_file(entry));
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30));  // not blocked in open()
    fs::remove(entry);
  }
}

TEST_CASE("the cache on disk keeps to its bound, least recently used first; off, or unwritable, it caches nothing", "[files][cache]") {
  const fs::path dir = folder("bounded-cache");
  CacheFolder env(dir.string());
  ::setenv("PLUMBAGO_CACHE_MB", "1", 1);
  const std::string payload(300 * 1024, 'p');  // three fit in 1 MiB, four do not
  for (int i = 0; i < 3; ++i) plb::disk_cache_write("key " + std::to_string(i), payload);
  CHECK(plb::disk_cache_info().files == 3);
  // key 0 used again: key 1 is now the least recently used
  for (const fs::path& e : cache_entries(dir)) {  // the order of use is by modification time
    const auto old = fs::file_time_type::clock::now() - std::chrono::hours(1);
    fs::last_write_time(e, old);
  }
  REQUIRE(plb::disk_cache_read("key 0") == payload);
  plb::disk_cache_write("key 3", payload);
  const plb::DiskCacheInfo info = plb::disk_cache_info();
  CHECK(info.files == 3);
  CHECK(info.bytes <= info.limit_bytes);
  CHECK(plb::disk_cache_read("key 0").has_value());
  CHECK(plb::disk_cache_read("key 3").has_value());
  CHECK(int(plb::disk_cache_read("key 1").has_value()) + int(plb::disk_cache_read("key 2").has_value()) == 1);
  // an entry larger than the whole bound is not kept (and removes nothing)
  plb::disk_cache_write("huge", std::string(2 << 20, 'h'));
  CHECK_FALSE(plb::disk_cache_read("huge").has_value());
  CHECK(plb::disk_cache_info().files == 3);
  // another build's entry (the key is prefixed with the build's identity) is never read: an
  // entry written under a key reads back under that key only
  CHECK_FALSE(plb::disk_cache_read("key").has_value());
  ::setenv("PLUMBAGO_CACHE_MB", "-5", 1);
  std::string msg;
  CHECK(error_of([] { plb::disk_cache_info(); }, &msg) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(msg.find("PLUMBAGO_CACHE_MB") != std::string::npos);
  ::unsetenv("PLUMBAGO_CACHE_MB");

  // off: nothing read or written
  ::setenv("PLUMBAGO_CACHE_DIR", "off", 1);
  CHECK(plb::disk_cache_info().folder.empty());
  plb::disk_cache_write("key 9", payload);
  CHECK_FALSE(plb::disk_cache_read("key 0").has_value());
  // a folder that cannot be made (inside a file): charts are simulated, uncached, no error
  write_text((dir / "a-file").string(), "x");
  ::setenv("PLUMBAGO_CACHE_DIR", (dir / "a-file" / "cache").c_str(), 1);
  plb::ParamSet paper("paper");
  plb::ChartSource from;
  CHECK_NOTHROW(plb::tone_chart(plb::Device::open("reference"), paper, cache_test_shading(), false, &from));
  CHECK(from == plb::ChartSource::Built);
  CHECK(plb::disk_cache_info().files == 0);
}
