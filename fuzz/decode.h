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
//
// PSLGs (decode_pslg) wrap the same point encoding: a header of counts, the point block, then the
// segments as pairs of indices (taken modulo the number of points, so every index is valid) and
// the hole seeds (raw bit patterns, or the centroid of three of the points). Text is a .poly.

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

// The binary PSLG layout (mutator.h's encode_pslg writes it):
//   u8 segment count (at most max_segments are read), u8 hole count (modulo kMaxHoles + 1),
//   u16 length L of the point block, L bytes decoded by decode_points,
//   per segment two u16 endpoint indices (modulo the number of points; none without points),
//   per hole a u8 kind: even, the raw bits of x and y (non-finite folds to zero); odd, three u8
//   point indices whose centroid is the seed ((0, 0) without points).
inline constexpr std::size_t kPslgHeaderBytes = 4;
inline constexpr std::size_t kMaxHoles = 8;

// Up to max_points points, max_segments segments with valid indices and kMaxHoles finite hole
// seeds. A '#' text buffer is read as a .poly (or, failing that, a .node); points past
// max_points are dropped with the segments that use them. Text that parses as neither gives an
// empty input.
// What the constrained fuzz targets decode a unit to (their mutator, the campaign's reading of
// their corpus and `corpus readable --pslg` use the same bounds).
inline constexpr std::size_t kCdtTargetMaxPoints = 48, kCdtTargetMaxSegments = 32;

Input decode_pslg(const uint8_t* data, std::size_t size, std::size_t max_points,
                  std::size_t max_segments);

// Exact text of a point list, for a finding's message: hexadecimal floats, which read back exactly.
std::string describe_points(const std::vector<Point>& points);

// Prints "FINDING: what" and the points, then aborts: how a target reports to libFuzzer and to
// the replay driver alike.
[[noreturn]] void report_finding(const std::string& what, const std::vector<Point>& points);
// The same for a PSLG, printed as a .poly file (shortest round-trip doubles: it reads back exactly).
[[noreturn]] void report_pslg_finding(const std::string& what, const Input& input);

}  // namespace circumspect::fuzz
