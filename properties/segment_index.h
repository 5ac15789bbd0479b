#pragma once
// Internal: which input segments lie near a point, for the tolerance tests of Steiner vertices
// (oracle::within_tolerance). Only the segments whose widened bounding box holds the point are
// tested exactly, so 10^5 points against 10^4 segments stay fast.

#include <cstdint>
#include <vector>

#include "core/types.h"
#include "properties/flat_vector.h"

namespace circumspect::properties::detail {

// A bound W >= T on how far, in each coordinate, a point within tolerance T of a segment (or a
// point) whose coordinates are at most `m` in magnitude can lie from its bounding box, computed
// in floating point so that lo - W and hi + W, rounded, still enclose every such point:
//   T = 2^-40·M + 2^-1060 with M = max(m, |p|) and |p| <= m + T, so T·(1 - 2^-40) <= 2^-40·m +
//   2^-1060, i.e. T <= 2^-39·m + 2^-1059. W = 2^-38·m + 2^-1058 exceeds that by more than the
//   rounding of W itself (relative 2^-53, and below 2^-1074 absolute for ldexp's underflow) and
//   of lo - W or hi + W (2^-53 of a value at most m + W in magnitude).
double tolerance_reach(double m);

// Whether p lies in the box [lo, hi] widened by tolerance_reach(m) on every side.
bool in_widened_box(const Point& lo, const Point& hi, double m, const Point& p);

// A bounding-volume hierarchy over the input's segments, each with its box widened as above.
// Segments with an index out of range or both ends at one location are left out (the
// constraints check reports the former; the latter are points). A query visits the nodes whose
// box holds the point: O(log G + hits) when the segments' boxes overlap little.
class SegmentIndex {
 public:
  // `rep` maps each input point to its first copy (input_points.h).
  SegmentIndex(const Input& input, const FlatVector<uint32_t>& rep);

  // The segments whose widened box holds p, in increasing segment order: a superset of those
  // within tolerance of p.
  std::vector<uint32_t> near(const Point& p) const;

  // The segments within tolerance of p (oracle::within_tolerance, exact), in increasing order.
  std::vector<uint32_t> within(const Point& p) const;

 private:
  struct Box {
    Point lo, hi;
  };
  struct Node {
    Box box;
    uint32_t begin, end;        // a range of items_ (leaves) ...
    uint32_t left = UINT32_MAX;  // ... or two children
    uint32_t right = UINT32_MAX;
  };
  uint32_t build(uint32_t begin, uint32_t end);

  const Input* input_;           // the index is used while its input lives (a check's Context)
  std::vector<uint32_t> items_;  // segment indices, in tree order
  std::vector<Box> boxes_;       // per segment (widened), empty boxes for those left out
  std::vector<Node> nodes_;
};

}  // namespace circumspect::properties::detail
