#pragma once
// Helpers shared by the core tests: asserting an InputError's line and reason, bitwise double
// comparison, and a private temporary directory.

#include <bit>
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/types.h"

namespace circumspect::test {

// Runs `read`, which must throw InputError at `line` with exactly `reason`.
template <class Read>
void require_error(Read&& read, std::size_t line, std::string_view reason) {
  try {
    read();
  } catch (const InputError& error) {
    INFO("message: " << error.what());
    CHECK(error.reason() == reason);
    CHECK(error.line() == line);
    return;
  }
  FAIL("no InputError; expected line " << line << ": " << reason);
}

// As require_error, for a reason that only has to contain `part` (it also names a path or errno).
template <class Read>
void require_error_containing(Read&& read, std::size_t line, std::string_view part) {
  try {
    read();
  } catch (const InputError& error) {
    INFO("message: " << error.what());
    CHECK_THAT(error.reason(), Catch::Contains(std::string(part)));
    CHECK(error.line() == line);
    return;
  }
  FAIL("no InputError; expected line " << line << ": ..." << part << "...");
}

inline std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

inline bool same_bits(const Point& a, const Point& b) {
  return bits(a.x) == bits(b.x) && bits(a.y) == bits(b.y);
}

// A fresh directory under the system's temporary directory, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::random_device seed;
    const auto base = std::filesystem::temp_directory_path();
    for (;;) {
      path_ = base / ("circumspect-core-test-" + std::to_string(seed()) + std::to_string(seed()));
      if (std::filesystem::create_directory(path_)) break;
    }
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace circumspect::test
