#pragma once
// Comparing a kernel with the oracle over a family, reporting the first disagreement exactly
// (coordinates in hexadecimal floating point, so the query can be pasted back verbatim).

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

#include "oracle/exact.h"
#include "predicates/tests/families.h"

namespace circumspect::test {

inline std::string hex(const Point& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "{%a, %a}", p.x, p.y);
  return buf;
}

template <std::size_t N>
std::string describe(const char* what, const std::array<Point, N>& q, int got, int want) {
  std::string s = what;
  s += "(";
  for (std::size_t i = 0; i < N; ++i) s += (i ? ", " : "") + hex(q[i]);
  return s + ") = " + std::to_string(got) + ", oracle says " + std::to_string(want);
}

// Every orient2d and incircle (and, when lifted is set, orient3d_lifted) of K agrees with the
// oracle on f. Returns the number of disagreements, naming the first one through Catch.
template <class K>
std::size_t disagreements(const Family& f, bool lifted = false) {
  std::size_t wrong = 0;
  auto note = [&](const std::string& s) {
    if (wrong++ == 0) FAIL_CHECK(f.name << ": " << s);
  };
  for (const auto& t : f.triples) {
    const int want = oracle::orient2d(t[0], t[1], t[2]);
    const int got = K::orient2d(t[0], t[1], t[2]);
    if (got != want) note(describe("orient2d", t, got, want));
  }
  for (const auto& q : f.quads) {
    const int want = oracle::incircle(q[0], q[1], q[2], q[3]);
    const int got = K::incircle(q[0], q[1], q[2], q[3]);
    if (got != want) note(describe("incircle", q, got, want));
    if (!lifted) continue;
    const int want3 = oracle::orient3d_lifted(q[0], q[1], q[2], q[3]);
    const int got3 = K::orient3d_lifted(q[0], q[1], q[2], q[3]);
    if (got3 != want3) note(describe("orient3d_lifted", q, got3, want3));
  }
  return wrong;
}

// f with every query scaled by 2^k, keeping only the queries where that is exact.
inline Family scaled_family(const Family& f, int k) {
  Family out{f.name + " scaled by 2^" + std::to_string(k), {}, {}};
  for (const auto& t : f.triples) {
    Triple s;
    if (scale_exactly(t, k, s)) out.triples.push_back(s);
  }
  for (const auto& q : f.quads) {
    Quad s;
    if (scale_exactly(q, k, s)) out.quads.push_back(s);
  }
  return out;
}

}  // namespace circumspect::test
