#include "predicates/detail/expansion.h"

#include <algorithm>

namespace circumspect::predicates::detail {

int expansion_sum(int elen, const double* e, int flen, const double* f, double* h) {
  int ei = 0, fi = 0, hn = 0;
  // The next component in merge order: the smaller-magnitude head of e and f.
  auto take = [&]() {
    if (fi == flen || (ei < elen && ((f[fi] > e[ei]) == (f[fi] > -e[ei])))) return e[ei++];
    return f[fi++];
  };
  double q = take();
  double qnew, hh;
  if (ei < elen && fi < flen) {
    // Shewchuk's proof licenses FastTwoSum here only: the second-smallest component cannot be
    // smaller than the first.
    fast_two_sum(take(), q, qnew, hh);
    q = qnew;
    if (hh != 0) h[hn++] = hh;
  }
  while (ei < elen || fi < flen) {
    two_sum(q, take(), qnew, hh);
    q = qnew;
    if (hh != 0) h[hn++] = hh;
  }
  if (q != 0 || hn == 0) h[hn++] = q;
  return hn;
}

int scale_expansion(int elen, const double* e, double b, double* h) {
  int hn = 0;
  double q, hh;
  two_product(e[0], b, q, hh);
  if (hh != 0) h[hn++] = hh;
  for (int i = 1; i < elen; ++i) {
    double p1, p0, sum;
    two_product(e[i], b, p1, p0);
    two_sum(q, p0, sum, hh);
    if (hh != 0) h[hn++] = hh;
    fast_two_sum(p1, sum, q, hh);
    if (hh != 0) h[hn++] = hh;
  }
  if (q != 0 || hn == 0) h[hn++] = q;
  return hn;
}

int compress(int elen, const double* e, double* h) {
  // Pass 1, largest to smallest: h[bottom..elen) collects the large parts. bottom > i always,
  // so h may alias e.
  int bottom = elen - 1;
  double q = e[bottom];
  for (int i = elen - 2; i >= 0; --i) {
    double qnew, lo;
    fast_two_sum(q, e[i], qnew, lo);
    if (lo != 0) {
      h[bottom--] = qnew;
      q = lo;
    } else {
      q = qnew;
    }
  }
  // Pass 2, smallest to largest: top < i always.
  int top = 0;
  for (int i = bottom + 1; i < elen; ++i) {
    double qnew, lo;
    fast_two_sum(h[i], q, qnew, lo);
    if (lo != 0) h[top++] = lo;
    q = qnew;
  }
  h[top++] = q;
  return top;
}

int multiply_expansions(int elen, const double* e, int flen, const double* f, double* h,
                        double* scratch) {
  // Sum over the components of f of e scaled by that component. Each scaled copy is nonadjacent
  // because e is, so every partial sum is strongly nonoverlapping, as expansion_sum requires.
  double* term = scratch;
  double* acc = h;
  double* other = scratch + 2 * elen;
  int n = scale_expansion(elen, e, f[0], acc);
  for (int j = 1; j < flen; ++j) {
    const int tn = scale_expansion(elen, e, f[j], term);
    n = expansion_sum(n, acc, tn, term, other);
    std::swap(acc, other);
  }
  if (acc != h) std::copy(acc, acc + n, h);
  return n;
}

}  // namespace circumspect::predicates::detail
