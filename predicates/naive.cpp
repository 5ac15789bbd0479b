// Naive: the determinants in plain doubles. Its sign is the filter's unchecked sign, so the
// certificate below is about exactly the value Naive returns.

#include "predicates/detail/filter.h"
#include "predicates/kernel.h"

namespace circumspect::predicates {

int Naive::orient2d(const Point& a, const Point& b, const Point& c) {
  return detail::orient2d_filter(a, b, c).sign;
}

int Naive::incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
  return detail::incircle_filter(a, b, c, d).sign;
}

// The same polynomial as incircle (see Exact::orient3d_lifted), evaluated the same way.
int Naive::orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d) {
  return detail::incircle_filter(a, b, c, d).sign;
}

Certified naive_orient2d_certified(const Point& a, const Point& b, const Point& c) {
  const auto f = detail::orient2d_filter(a, b, c);
  return {f.sign, f.certified};
}

Certified naive_incircle_certified(const Point& a, const Point& b, const Point& c,
                                   const Point& d) {
  const auto f = detail::incircle_filter(a, b, c, d);
  return {f.sign, f.certified};
}

}  // namespace circumspect::predicates
