#pragma once
// The structure-aware mutator of the PSLG targets (fuzz_cdt, fuzz_cdt_differential): as
// mutator.h does for points, half of the mutations are libFuzzer's byte mutations and the rest
// decode the PSLG (decode_pslg), make a constraint degeneracy on purpose, and encode the result,
// which decodes back exactly.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/types.h"

namespace circumspect::fuzz {

// Bytes that decode_pslg (decode.h) turns back into exactly `input` (bit for bit, -0.0
// included), given max_points ≥ its points and max_segments ≥ its segments. Preconditions, as
// the layout holds them: finite coordinates, valid segment indices, at most 255 segments,
// kMaxHoles holes and 4095 points.
std::vector<uint8_t> encode_pslg(const Input& input);

enum class PslgMutation {
  point,              // one of mutator.h's point mutations (other than removal): indices stay
  remove_point,       // delete a point and the segments that use it, renumbering the rest
  add_segment,        // a segment between two points
  remove_segment,     // delete a segment
  through_point,      // a segment from p to the mirror image of p through q: q is its midpoint
  collinear_overlap,  // from the midpoint of a segment to the mirror of its start through its end
  crossing,           // a segment across the midpoint of another, perpendicular to it
  ulp_ending,         // a segment ending a few ulps from the midpoint of another, either side
  move_hole,          // move a seed: a centroid or midpoint of points, or a few ulps
  add_hole,           // a new seed, placed as move_hole places one
};
inline constexpr int kPslgMutations = 10;

// Applies `op` with operands drawn from `seed`. The result has finite coordinates, at most
// max_points points, max_segments segments with valid indices and kMaxHoles holes; a hole seed
// placed by a mutation is on no segment and no point (an exact test), since where a seed on a
// segment puts the hole is a matter of convention, not of correctness.
Input mutate_pslg(const Input& input, PslgMutation op, uint64_t seed, std::size_t max_points,
                  std::size_t max_segments);

// libFuzzer-facing, as mutate_bytes (mutator.h).
std::size_t mutate_pslg_bytes(uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed,
                              std::size_t max_points, std::size_t max_segments,
                              std::size_t (*byte_mutate)(uint8_t*, std::size_t, std::size_t));

}  // namespace circumspect::fuzz
