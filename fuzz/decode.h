#pragma once
// Structural decoding of fuzzer bytes into points.
//
// Random doubles almost never sit on a degeneracy, so most encodings name structure instead:
// ulp steps around Kettner et al.'s points, small integer lattices (collinear and cocircular
// quadruples are common), exactly cocircular lattice points of x²+y²=65², rounded points of the
// unit circle, lines of dyadic slope; then the whole set is scaled by 2^k and translated. Raw
// bit patterns are one family too. Any byte string decodes to some point set: missing bytes
// read as zero, so the fuzzer's every mutation stays meaningful.
//
// A buffer that starts with '#' is text instead: a Triangle .node file, so that regression inputs
// in corpus/ can be read and written by people.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"

namespace circumspect::fuzz {

class ByteReader {
 public:
  ByteReader(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
  int8_t i8() { return static_cast<int8_t>(u8()); }
  uint16_t u16() { return static_cast<uint16_t>(u8() | (u8() << 8)); }
  int16_t i16() { return static_cast<int16_t>(u16()); }
  uint64_t u64();
  bool exhausted() const { return pos_ >= size_; }

 private:
  const uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

// Up to max_points points (every coordinate finite). A text buffer yields its .node points, or
// none when it does not parse.
std::vector<Point> decode_points(const uint8_t* data, std::size_t size, std::size_t max_points);

// Exact text of a point list, for a finding's message: hexadecimal floats, which read back exactly.
std::string describe_points(const std::vector<Point>& points);

// Prints "FINDING: what" and the points, then aborts: how a target reports to libFuzzer and to
// the replay driver alike.
[[noreturn]] void report_finding(const std::string& what, const std::vector<Point>& points);

}  // namespace circumspect::fuzz
