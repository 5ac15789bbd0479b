#pragma once
// Exact comparison of an angle of a triangle with a bound given in degrees.
//
// Method. An angle φ at apex a between the rays to b and c satisfies tan φ = |u × v| / (u · v)
// (u = b − a, v = c − a), a ratio of two integers once the doubles are scaled to a common
// exponent (oracle/dyadic.h), so the triangle side is exact. The bound's tangent tan(θ°) is in
// general irrational; it is enclosed in a certified interval [lo, hi]·2^-P (P = 384) computed in
// fixed-point interval arithmetic from series with proven remainders: π by Machin's formula
// (alternating series, each term floored), then sin and cos of x = θ·π/180 by Taylor series
// (alternating, terms decreasing), using that sin increases and cos decreases on (0, π/2). The
// interval is at most 2^-300 wide. A ratio outside the interval is decided exactly; one inside
// it is `undecided` (the angle is within 2^-300 of the bound in tangent). Exact equality is only
// possible when tan(θ°) is rational, i.e. (by Niven's theorem) θ ∈ {45, 90, 135} on (0, 180):
// those bounds are handled with their exact tangents and can answer `equal`.

#include <boost/multiprecision/cpp_int.hpp>

#include "core/types.h"

namespace circumspect::oracle {

class AngleBound {
 public:
  enum class Order { below, equal, above, undecided };

  // 0 < degrees < 180 and finite; std::invalid_argument otherwise.
  explicit AngleBound(double degrees);

  // The angle at `apex` of the triangle (apex, b, c) against the bound. A degenerate angle
  // (b or c equal to apex) is `below`: it has no size.
  Order compare(const Point& apex, const Point& b, const Point& c) const;

  double degrees() const { return degrees_; }

 private:
  using cpp_int = boost::multiprecision::cpp_int;
  double degrees_;
  bool right_ = false;       // θ = 90: decided by the sign of the dot product alone
  bool obtuse_ = false;      // θ > 90: compare the supplement, tan(180° − θ)
  bool exact_ = false;       // tan is exactly 1 (θ = 45 or 135)
  cpp_int tan_lo_, tan_hi_;  // tan of θ (or of 180° − θ), times 2^P
};

}  // namespace circumspect::oracle
