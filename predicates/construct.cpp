// The one construction: where two lines meet (kernel.h). Crossing constraints are rare next to
// the predicates' millions of calls, so Robust does not filter: it and Exact both take the exact
// rational and round it once, which no filter could do more cheaply and still round correctly.

#include <stdexcept>

#include "predicates/detail/exact_eval.h"
#include "predicates/kernel.h"

namespace circumspect::predicates {

Point Naive::intersection(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double oa = (d.x - c.x) * (a.y - c.y) - (d.y - c.y) * (a.x - c.x);
  const double ob = (d.x - c.x) * (b.y - c.y) - (d.y - c.y) * (b.x - c.x);
  const double den = oa - ob;
  if (den == 0) throw std::domain_error("intersection: the lines are parallel (naive)");
  return {(oa * b.x - ob * a.x) / den, (oa * b.y - ob * a.y) / den};
}

Point Robust::intersection(const Point& a, const Point& b, const Point& c, const Point& d) {
  return detail::intersection_bigint(a, b, c, d);
}

Point Exact::intersection(const Point& a, const Point& b, const Point& c, const Point& d) {
  return detail::intersection_bigint(a, b, c, d);
}

}  // namespace circumspect::predicates
