// Robust: the semi-static filter (detail/filter.h), then the exact stages when it cannot certify.

#include "predicates/detail/exact_eval.h"
#include "predicates/detail/filter.h"
#include "predicates/kernel.h"

namespace circumspect::predicates {

int Robust::orient2d(const Point& a, const Point& b, const Point& c) {
  const auto f = detail::orient2d_filter(a, b, c);
  if (f.certified) [[likely]] {
    ++detail::tier_counters.filter;
    return f.sign;
  }
  return detail::exact_orient2d(a, b, c);
}

int Robust::incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
  const auto f = detail::incircle_filter(a, b, c, d);
  if (f.certified) [[likely]] {
    ++detail::tier_counters.filter;
    return f.sign;
  }
  return detail::exact_incircle(a, b, c, d);
}

// The same polynomial as incircle (see Exact::orient3d_lifted).
int Robust::orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d) {
  return incircle(a, b, c, d);
}

}  // namespace circumspect::predicates
