// Small helpers shared by the tests: building water by hand, scratch folders, running
// commands and the real command line (runCli).
#pragma once

#include "sim/params.h"
#include "sim/particles.h"

#include <sys/inotify.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <sstream>
#include <string>

namespace wp::test {

struct P {
  double x, y;
  RegionId region;
};

inline Particles makeWater(std::initializer_list<P> list) {
  Particles w;
  for (const P& p : list) w.add(Vec2(p.x, p.y), p.region);
  return w;
}

// Random water in a box: `n` particles, each in a region of its own or in a few shared ones.
inline Particles randomWater(std::size_t n, double width, double height, unsigned seed,
                             RegionId regions = 0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0, width), uy(0, height);
  Particles w;
  for (std::size_t i = 0; i < n; ++i) {
    const RegionId r = regions ? static_cast<RegionId>(rng() % regions) : static_cast<RegionId>(i);
    w.add(Vec2(ux(rng), uy(rng)), r);
  }
  return w;
}

// One of three inks (a blue, a yellow, a red) or clear water, by `k` mod 4.
inline Pigment someInk(std::uint64_t k) {
  switch (k % 4) {
    case 0: return Pigment(2.08, 0.98, 0.29);  // blue
    case 1: return Pigment(0.06, 0.20, 2.08);  // yellow
    case 2: return Pigment(0.15, 2.3, 1.9);    // red
  }
  return Pigment::Zero();
}

// True when the two arrays hold the same doubles, bit for bit.
template <class T>
bool sameBitsOf(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// True when every coordinate and every pigment is the same double, bit for bit, and so
// is the stain.
inline bool sameBits(const Particles& a, const Particles& b) {
  return sameBitsOf(a.position, b.position) && sameBitsOf(a.pigment, b.pigment) &&
         sameBitsOf(a.stain.position, b.stain.position) &&
         sameBitsOf(a.stain.pigment, b.stain.pigment);
}

// The same double, bit for bit (negative zero is not zero, NaN is itself).
inline bool sameDouble(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// Every parameter the same, the numbers bit for bit.
inline bool sameParams(const Params& a, const Params& b) {
  const double Params::*numbers[] = {&Params::firstActionDistance,
                                     &Params::secondActionDistance,
                                     &Params::firstRestDistance,
                                     &Params::secondRestDistance,
                                     &Params::stiffness,
                                     &Params::interval,
                                     &Params::particleRadius,
                                     &Params::bleed,
                                     &Params::drying,
                                     &Params::tilt,
                                     &Params::tiltDirection};
  for (auto m : numbers) {
    if (!sameDouble(a.*m, b.*m)) return false;
  }
  return a.cohesion == b.cohesion;
}

// A scratch folder, removed with everything in it when the test ends.
class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "waterpaint-test-XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ignored);
    std::filesystem::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A small file system of its own (tmpfs), to fill up, or read-only, as a real disk is.
// Mounting needs root (CI runs as root); elsewhere a read-only one is a folder without
// write permission, and ok() is false for a small one (the test is skipped: why()).
class SmallDisk {
 public:
  explicit SmallDisk(std::size_t bytes, bool readOnly = false) {
    const std::string options = "size=" + std::to_string(bytes);
    mounted_ = ::mount("tmpfs", dir_.path().c_str(), "tmpfs", readOnly ? MS_RDONLY : 0,
                       options.c_str()) == 0;
    if (!mounted_) why_ = std::string("cannot mount a tmpfs: ") + std::strerror(errno);
    if (!mounted_ && readOnly && ::chmod(dir_.path().c_str(), 0555) == 0 && ::geteuid() != 0)
      why_.clear();  // not root: a folder without write permission says no as well
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.path().c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  bool ok() const { return why_.empty(); }
  const std::string& why() const { return why_; }
  std::string file(const std::string& name) const { return dir_.file(name); }
  const std::filesystem::path& path() const { return dir_.path(); }

 private:
  TempDir dir_;
  bool mounted_ = false;
  std::string why_;
};

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Picture files of a few dozen bytes whose headers declare width x height pixels: a
// decompression bomb when those are many (30000x30000: 900 MB and more, decoded). PNG: the
// signature, IHDR (grey, 8 bits; the picture readers do not check CRCs) and an empty IEND.
// JPEG: SOI and a baseline frame header of three channels.
inline std::string pngDeclaring(std::uint32_t width, std::uint32_t height) {
  std::string png("\x89PNG\r\n\x1a\n", 8);
  auto be32 = [&png](std::uint32_t v) {
    for (int i = 3; i >= 0; --i) png += static_cast<char>((v >> (8 * i)) & 0xff);
  };
  be32(13);
  png += "IHDR";
  be32(width);
  be32(height);
  png += std::string("\x08\x00\x00\x00\x00", 5);  // depth 8, grey, deflate, no filter, no interlace
  be32(0);                                        // CRC
  be32(0);
  png += "IEND";
  be32(0);
  return png;
}

inline std::string jpegDeclaring(std::uint16_t width, std::uint16_t height) {
  std::string jpeg("\xff\xd8\xff\xc0\x00\x11\x08", 7);  // SOI, SOF0, length 17, 8 bits
  for (std::uint16_t v : {height, width}) {
    jpeg += static_cast<char>(v >> 8);
    jpeg += static_cast<char>(v & 0xff);
  }
  jpeg += std::string("\x03\x01\x11\x00\x02\x11\x01\x03\x11\x01", 10);  // Y, Cb, Cr
  jpeg += std::string("\xff\xd9", 2);                                   // EOI
  return jpeg;
}

// Counts the times a file is opened, by anyone, from now on (inotify's IN_OPEN): to show
// that a program did not open a file at all (not merely that it did not use it).
class OpenWatch {
 public:
  explicit OpenWatch(const std::string& path)
      : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)),
        watch_(fd_ >= 0 ? inotify_add_watch(fd_, path.c_str(), IN_OPEN) : -1) {}
  ~OpenWatch() {
    if (fd_ >= 0) ::close(fd_);
  }
  OpenWatch(const OpenWatch&) = delete;
  OpenWatch& operator=(const OpenWatch&) = delete;
  bool watching() const { return watch_ >= 0; }
  // The opens seen since the last call.
  int opens() {
    int n = 0;
    alignas(inotify_event) char buffer[4096];
    for (ssize_t got; (got = ::read(fd_, buffer, sizeof buffer)) > 0;) {
      for (char* p = buffer; p < buffer + got;) {
        const auto* e = reinterpret_cast<const inotify_event*>(p);
        n += (e->mask & IN_OPEN) != 0;
        p += sizeof(inotify_event) + e->len;
      }
    }
    return n;
  }

 private:
  int fd_;
  int watch_;
};

struct CommandResult {
  int exitCode = -1;
  std::string out, err;
};

// Runs a shell command line, capturing stdout and stderr.
inline CommandResult runCommand(const std::string& commandLine, const TempDir& scratch) {
  const std::string out = scratch.file(".stdout"), err = scratch.file(".stderr");
  const int status = std::system((commandLine + " >" + out + " 2>" + err + " </dev/null").c_str());
  CommandResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = readText(out);
  r.err = readText(err);
  return r;
}

#ifdef WATERPAINT_CLI
// The waterpaint-cli this build made (the test executables that run it define
// WATERPAINT_CLI: tests/CMakeLists.txt).
inline const std::string kCli = WATERPAINT_CLI;

// Runs `waterpaint-cli ARGS` (split as a shell splits them), capturing stdout and stderr.
inline CommandResult runCli(const std::string& args, const TempDir& scratch) {
  return runCommand(kCli + " " + args, scratch);
}
#endif

}  // namespace wp::test
