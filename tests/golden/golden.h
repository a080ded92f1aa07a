// Golden hashes: the renderer's and the seeder's output for fixed inputs, compared against
// hashes checked in to tests/golden/hashes.txt, so that a change to a picture or to the
// seeded particles fails a test even when it is the same in every run of one process.
//
// The file holds `name hash` lines (FNV-1a 64 in hex) and '#' comments. With
// WATERPAINT_UPDATE_GOLDEN=1 the tests write their hashes into it instead of comparing
// (WATERPAINT_GOLDEN_FILE names another file to write or read); scripts/update-golden does
// that for every golden test, one process after the other (each test rewrites the whole
// file, so parallel writers, as under ctest -j, would lose lines), and prints what changed.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace wp::golden {

// FNV-1a, 64 bits, over bytes; numbers go in as their little-endian bytes.
class Fnv1a64 {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      const unsigned char b = static_cast<unsigned char>(v >> (8 * i));
      bytes(&b, 1);
    }
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }  // the bits, -0 and NaNs apart
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

inline std::string hex(std::uint64_t v) {
  char text[19];
  std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(v));
  return text;
}

inline bool updating() {
  const char* v = std::getenv("WATERPAINT_UPDATE_GOLDEN");
  return v && std::strcmp(v, "1") == 0;
}

inline std::string goldenFile() {
  const char* v = std::getenv("WATERPAINT_GOLDEN_FILE");
  return v && *v ? std::string(v) : std::string(WATERPAINT_TESTS) + "/golden/hashes.txt";
}

// name -> hash text; empty when the file is missing.
inline std::map<std::string, std::string> readHashes(const std::string& path) {
  std::map<std::string, std::string> hashes;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string name, hash;
    if (words >> name >> hash) hashes[name] = hash;
  }
  return hashes;
}

inline void writeHashes(const std::string& path, const std::map<std::string, std::string>& hashes) {
  const std::string temporary = path + ".new";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << "# Golden hashes (FNV-1a 64) of the renderer's and the seeder's output for fixed\n"
           "# inputs (tests/test_golden_render.cpp, tests/test_golden_seed.cpp).\n"
           "# Written by scripts/update-golden, not by hand.\n";
    for (const auto& [name, hash] : hashes) out << name << ' ' << hash << '\n';
    ASSERT_TRUE(out.good()) << "cannot write " << temporary;
  }
  std::filesystem::rename(temporary, path);
}

// Compares `hash` with the file's hash for `name`; while updating, writes it there instead.
inline void expectHash(const std::string& name, std::uint64_t hash) {
  const std::string path = goldenFile(), actual = hex(hash);
  std::map<std::string, std::string> hashes = readHashes(path);
  if (updating()) {
    hashes[name] = actual;
    writeHashes(path, hashes);
    return;
  }
  const auto it = hashes.find(name);
  const std::string how =
      "If the change is intended, run scripts/update-golden (it rebuilds every golden hash "
      "and prints what changed) and commit tests/golden/hashes.txt; if not, it is a "
      "regression.";
  if (it == hashes.end()) {
    ADD_FAILURE() << "No golden hash for " << name << " in " << path << " (this run gives "
                  << actual << "). " << how;
  } else if (it->second != actual) {
    ADD_FAILURE() << "The output of " << name << " changed: its hash is " << actual << ", " << path
                  << " has " << it->second << ". " << how;
  }
}

}  // namespace wp::golden
