#pragma once
// The structure-aware mutator of the point targets (LLVMFuzzerCustomMutator): random byte flips
// almost never land on a degeneracy, so half of the mutations make one on purpose, on the
// decoded points, and encode the result back so that decode_points returns it exactly.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/types.h"

namespace circumspect::fuzz {

// Bytes that decode_points (decode.h) turns back into exactly `points` (bit for bit, -0.0
// included), given max_points ≥ points.size(). Non-finite coordinates are not representable
// (decode folds them to zero); callers never pass them.
std::vector<uint8_t> encode_points(const std::vector<Point>& points);

// The degeneracy-making mutations. Each takes the decoded points and returns a mutated copy; the
// choice of operation and operands is drawn from `seed`. Every result is finite and has at most
// max_points points.
enum class PointMutation {
  rectangle_corner,  // add the fourth corner of an axis-aligned rectangle on three points
  reflect,           // reflect a point through the vertical or horizontal line of another
  copy_coordinate,   // give a point another point's x or y
  duplicate,         // add a copy of a point
  scale,             // scale every point by 2^k (exact unless it under- or overflows)
  translate,         // translate every point by ±2^k in x and/or y
  nudge,             // move one coordinate by a few units in the last place
  midpoint,          // add the midpoint of two points (collinear when it rounds exactly)
  remove,            // delete a point
};
inline constexpr int kPointMutations = 9;

std::vector<Point> mutate_points(const std::vector<Point>& points, PointMutation op, uint64_t seed,
                                 std::size_t max_points);

// libFuzzer-facing: mutates data[0, size) in place (capacity max_size) and returns its new size.
// With `byte_mutate` (libFuzzer's LLVMFuzzerMutate) some mutations are plain byte mutations; the
// rest decode, apply one PointMutation and encode (when the encoding does not fit max_size, the
// byte mutation is used instead).
std::size_t mutate_bytes(uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed,
                         std::size_t max_points,
                         std::size_t (*byte_mutate)(uint8_t*, std::size_t, std::size_t));

}  // namespace circumspect::fuzz
