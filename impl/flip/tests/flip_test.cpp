// `flip` checked with its own exact checker (written here, sharing nothing with the algorithm):
// strictly counter-clockwise triangles, each directed edge once, a boundary that is the convex
// hull with every hull point on it, T = 2n - b - 2, every distinct point a vertex and only first
// copies used, every interior edge locally Delaunay (Exact::incircle <= 0). Run for every input
// family, each insertion order and both queue disciplines; plus the small special cases, the
// statistics, determinism, and the step budgets reached through adversarial kernels.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz/generators.h"
#include "impl/flip/flip.h"
#include "impl/flip/flip_impl.h"
#include "predicates/kernel.h"

using namespace circumspect;
using impl::FlipOrder;
using predicates::Exact;

namespace {

Input points(std::vector<Point> p) { return Input{std::move(p), {}, {}}; }

// rep[i]: the lowest index with the same coordinates as point i.
std::vector<uint32_t> first_copies(const std::vector<Point>& p) {
  std::vector<uint32_t> idx(p.size());
  for (uint32_t i = 0; i < p.size(); ++i) idx[i] = i;
  auto less = [&](uint32_t a, uint32_t b) {
    if (p[a].x != p[b].x) return p[a].x < p[b].x;
    if (p[a].y != p[b].y) return p[a].y < p[b].y;
    return a < b;
  };
  std::sort(idx.begin(), idx.end(), less);
  std::vector<uint32_t> rep(p.size());
  for (std::size_t i = 0; i < idx.size(); ++i)
    rep[idx[i]] = (i > 0 && p[idx[i]] == p[idx[i - 1]]) ? rep[idx[i - 1]] : idx[i];
  return rep;
}

bool all_collinear(const std::vector<Point>& p, const std::vector<uint32_t>& distinct) {
  if (distinct.size() < 3) return true;
  for (uint32_t k : distinct)
    if (Exact::orient2d(p[distinct[0]], p[distinct[1]], p[k]) != 0) return false;
  return true;
}

uint64_t key(uint32_t a, uint32_t b) { return (uint64_t{a} << 32) | b; }

// Returns an empty string when the mesh is an exact Delaunay triangulation of the input under
// DESIGN.md's rules, else the first problem found.
std::string problems(const Input& in, const Mesh& mesh) {
  const auto& p = in.points;
  if (!(mesh.vertices == p)) return "vertices are not the input points";
  if (!mesh.segments.empty()) return "segments not empty";
  const std::vector<uint32_t> rep = first_copies(p);
  std::vector<uint32_t> distinct;
  for (uint32_t i = 0; i < p.size(); ++i)
    if (rep[i] == i) distinct.push_back(i);
  if (all_collinear(p, distinct))
    return mesh.triangles.empty() ? "" : "triangles for fewer than 3 distinct or collinear points";

  struct Directed {
    uint64_t edge;
    uint32_t opposite;
  };
  std::vector<Directed> directed;
  std::vector<uint8_t> used(p.size(), 0);
  for (const Triangle& t : mesh.triangles) {
    for (uint32_t v : t) {
      if (v >= p.size()) return "index out of range";
      if (rep[v] != v) return "a triangle uses a duplicate that is not the first copy: " + std::to_string(v);
      used[v] = 1;
    }
    if (Exact::orient2d(p[t[0]], p[t[1]], p[t[2]]) <= 0) return "triangle not strictly counter-clockwise";
    for (int i = 0; i < 3; ++i) directed.push_back({key(t[i], t[(i + 1) % 3]), t[(i + 2) % 3]});
  }
  for (uint32_t v : distinct)
    if (!used[v]) return "distinct point " + std::to_string(v) + " is not a vertex";
  std::sort(directed.begin(), directed.end(), [](const Directed& a, const Directed& b) { return a.edge < b.edge; });
  for (std::size_t i = 1; i < directed.size(); ++i)
    if (directed[i].edge == directed[i - 1].edge) return "a directed edge appears twice";

  auto find = [&](uint64_t k) -> const Directed* {
    auto it = std::lower_bound(directed.begin(), directed.end(), k,
                               [](const Directed& d, uint64_t x) { return d.edge < x; });
    return it != directed.end() && it->edge == k ? &*it : nullptr;
  };
  std::size_t boundary = 0;
  for (const Directed& d : directed) {
    const uint32_t a = static_cast<uint32_t>(d.edge >> 32), b = static_cast<uint32_t>(d.edge);
    const Directed* twin = find(key(b, a));
    if (twin) {
      if (Exact::incircle(p[a], p[b], p[d.opposite], p[twin->opposite]) > 0)
        return "edge " + std::to_string(a) + "-" + std::to_string(b) + " is not locally Delaunay";
      continue;
    }
    // A boundary edge: every distinct point on its inner side, none strictly inside it.
    ++boundary;
    for (uint32_t v : distinct) {
      const int o = predicates::Robust::orient2d(p[a], p[b], p[v]);
      if (o < 0) return "a point lies outside boundary edge " + std::to_string(a) + "-" + std::to_string(b);
      if (o == 0 && v != a && v != b) {
        const bool inside_x = std::min(p[a].x, p[b].x) <= p[v].x && p[v].x <= std::max(p[a].x, p[b].x);
        const bool inside_y = std::min(p[a].y, p[b].y) <= p[v].y && p[v].y <= std::max(p[a].y, p[b].y);
        if (inside_x && inside_y) return "a hull point is not a vertex of the boundary edge it lies on";
      }
    }
  }
  const std::size_t n = distinct.size();
  if (mesh.triangles.size() + boundary + 2 != 2 * n)
    return "T = " + std::to_string(mesh.triangles.size()) + " but 2n - b - 2 = " +
           std::to_string(2 * n) + " - " + std::to_string(boundary) + " - 2";
  return "";
}

Mesh run(const Input& in, Kernel kernel, FlipOrder order, bool lifo, impl::FlipStats* stats = nullptr) {
  Options options;
  options.kernel = kernel;
  impl::FlipTuning tuning;
  tuning.order = order;
  tuning.lifo = lifo;
  return impl::flip(in, options, stats, tuning);
}

const char* order_name(FlipOrder o) {
  return o == FlipOrder::radial ? "radial" : o == FlipOrder::xy ? "xy" : "input";
}

}  // namespace

TEST_CASE("flip: the test's own checker rejects wrong meshes", "[impl][flip]") {
  // Four points in convex position, not cocircular, and a second copy of the first one.
  Input in = points({{0, 0}, {4, 0}, {5, 3}, {0, 4}, {0, 0}});
  Mesh good = impl::flip(in, {});
  REQUIRE(problems(in, good) == "");
  REQUIRE(good.triangles.size() == 2);
  // The other diagonal is not locally Delaunay.
  Mesh other = good;
  const bool diag02 = [&] {
    for (const Triangle& t : good.triangles)
      if (std::count(t.begin(), t.end(), 0u) && std::count(t.begin(), t.end(), 2u)) return true;
    return false;
  }();
  other.triangles = diag02 ? std::vector<Triangle>{{0, 1, 3}, {1, 2, 3}} : std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}};
  CHECK(problems(in, other).find("not locally Delaunay") != std::string::npos);
  Mesh missing = good;
  missing.triangles.pop_back();
  CHECK(problems(in, missing) != "");
  Mesh clockwise = good;
  std::swap(clockwise.triangles[0][1], clockwise.triangles[0][2]);
  CHECK(problems(in, clockwise) != "");
  Mesh copy = good;
  for (auto& t : copy.triangles)
    for (auto& v : t)
      if (v == 0) v = 4;  // the second copy of point 0
  CHECK(problems(in, copy).find("first copy") != std::string::npos);
  Mesh none = good;
  none.triangles.clear();
  CHECK(problems(in, none) != "");
}

TEST_CASE("flip: the small special cases", "[impl][flip]") {
  const std::vector<std::pair<const char*, Input>> cases = {
      {"empty", points({})},
      {"one point", points({{0.5, 0.5}})},
      {"two points", points({{0, 0}, {1, 1}})},
      {"one point twice", points({{0, 0}, {-0.0, 0.0}})},
      {"triangle", points({{0, 0}, {1, 0}, {0, 1}})},
      {"clockwise triangle", points({{0, 0}, {0, 1}, {1, 0}})},
      {"three collinear", points({{0, 0}, {2, 2}, {1, 1}})},
      {"triangle with a duplicate", points({{0, 0}, {1, 0}, {0, 0}, {0, 1}})},
      {"square (cocircular)", points({{0, 0}, {1, 0}, {1, 1}, {0, 1}})},
      {"point inside a triangle", points({{0, 0}, {4, 0}, {0, 4}, {1, 1}})},
      {"point on an edge", points({{0, 0}, {4, 0}, {0, 4}, {2, 0}})},
      {"point on an interior edge", points({{0, 0}, {4, 0}, {0, 4}, {4, 4}, {2, 2}})},
      {"four collinear", points({{3, 3}, {0, 0}, {1, 1}, {2, 2}})},
      {"collinear run then apex", points({{0, 0}, {3, 0}, {1, 0}, {2, 0}, {1, 5}})},
      {"collinear run both sides", points({{0, 0}, {3, 0}, {1, 0}, {2, 0}, {1, 5}, {2, -5}, {5, 0}, {-4, 0}})},
      {"three collinear and one off", points({{0, 0}, {1, 0}, {2, 0}, {1, -1e-300}})},
      {"signed zeros", points({{-0.0, 0.0}, {0.0, -0.0}, {0x1p-1074, 0}, {0, 0x1p-1074}, {-0x1p-1074, 0}})},
      {"huge", points({{1e300, 1e300}, {-1e300, 1e300}, {0, -1e300}, {1e-300, 0}, {1.7e308, -1.7e308}})},
  };
  for (const auto& [what, in] : cases)
    for (FlipOrder order : {FlipOrder::radial, FlipOrder::xy, FlipOrder::input})
      for (Kernel k : {Kernel::robust, Kernel::exact}) {
        INFO(what << ", order " << order_name(order) << ", kernel " << (k == Kernel::exact ? "exact" : "robust"));
        CHECK(problems(in, run(in, k, order, false)) == "");
      }
  // The expected counts where they are forced.
  CHECK(impl::flip(points({{0, 0}, {1, 0}, {0, 1}}), {}).triangles.size() == 1);
  CHECK(impl::flip(points({{0, 0}, {4, 0}, {0, 4}, {2, 0}}), {}).triangles.size() == 2);
  CHECK(impl::flip(points({{0, 0}, {4, 0}, {0, 4}, {1, 1}}), {}).triangles.size() == 3);
  CHECK(impl::flip(points({{3, 3}, {0, 0}, {1, 1}, {2, 2}}), {}).triangles.empty());
  CHECK(impl::flip(points({{0, 0}, {-0.0, 0.0}, {0.0, -0.0}}), {}).triangles.empty());
}

TEST_CASE("flip: duplicates name their first copy", "[impl][flip]") {
  Input in = points({{1, 1}, {0, 0}, {2, 0}, {1, 1}, {-0.0, 0.0}, {1, 3}, {0.0, -0.0}, {2, 0}});
  for (FlipOrder order : {FlipOrder::radial, FlipOrder::xy, FlipOrder::input}) {
    Mesh m = run(in, Kernel::robust, order, false);
    INFO(order_name(order));
    CHECK(problems(in, m) == "");
    for (const Triangle& t : m.triangles)
      for (uint32_t v : t) CHECK((v == 0 || v == 1 || v == 2 || v == 5));
  }
}

TEST_CASE("flip: every family, every order, both queues", "[impl][flip]") {
  for (const auto& family : fuzz::families()) {
    if (family.pslg) continue;  // point sets only: segments are not read here
    for (std::size_t n : {3, 4, 10, 100, 1000, 4000}) {
      Input in = family.generate(n, 7);
      for (FlipOrder order : {FlipOrder::radial, FlipOrder::xy, FlipOrder::input}) {
        for (bool lifo : {false, true}) {
          if (lifo && order != FlipOrder::radial) continue;
          for (Kernel k : {Kernel::robust, Kernel::exact}) {
            if (k == Kernel::exact && n > 1000) continue;
            INFO(family.name << ", n = " << n << ", order " << order_name(order) << (lifo ? ", lifo" : "")
                             << ", kernel " << (k == Kernel::exact ? "exact" : "robust"));
            impl::FlipStats stats;
            Mesh m = run(in, k, order, lifo, &stats);
            REQUIRE(problems(in, m) == "");
            if (!m.triangles.empty()) CHECK(stats.outside_inserts + stats.located_inserts == stats.points);
            if (order == FlipOrder::xy) CHECK(stats.located_inserts == 0);
          }
        }
      }
    }
  }
}

TEST_CASE("flip: larger inputs with the default settings", "[impl][flip]") {
  for (const char* family : {"uniform", "grid", "grid-rotated", "rounded-circle", "lattice-circle", "clusters",
                             "mixture", "collinear-hull", "kettner", "mixed-magnitudes"}) {
    Input in = fuzz::find_family(family)->generate(30000, 3);
    INFO(family);
    CHECK(problems(in, impl::flip(in, {})) == "");
  }
}

// The radial keys are doubles; on these families they order the points well enough that
// (nearly) every point is outside the hull of the earlier ones. A regression in the keys would
// not be wrong, only slow (each such point is located by a walk): this catches it.
TEST_CASE("flip: the radial order rarely needs point location", "[impl][flip]") {
  for (const char* family : {"uniform", "grid", "rounded-circle", "collinear-hull", "kettner",
                             "mixed-magnitudes", "huge", "tiny", "large-offset"}) {
    Input in = fuzz::find_family(family)->generate(20000, 4);
    impl::FlipStats stats;
    Mesh m = run(in, Kernel::robust, FlipOrder::radial, true, &stats);
    INFO(family << ": " << stats.located_inserts << " of " << stats.points << " located");
    CHECK(problems(in, m) == "");
    CHECK(stats.located_inserts * 100 <= stats.points);
  }
}

TEST_CASE("flip: statistics", "[impl][flip]") {
  Input in = fuzz::find_family("uniform")->generate(2000, 1);
  impl::FlipStats xy, radial, input;
  run(in, Kernel::robust, FlipOrder::xy, false, &xy);
  run(in, Kernel::robust, FlipOrder::radial, false, &radial);
  run(in, Kernel::robust, FlipOrder::input, false, &input);
  for (const impl::FlipStats* s : {&xy, &radial, &input}) {
    CHECK(s->points == 2000);
    CHECK(s->outside_inserts + s->located_inserts == 2000);
    CHECK(s->incircle_tests >= s->first_interior_edges + s->flips);  // each flip queues edges again
    CHECK(s->flips <= 2000ull * 1999 / 2);
  }
  CHECK(xy.located_inserts == 0);
  CHECK(input.located_inserts > 1000);  // random order: most points fall inside the hull
  // The round front of the radial order needs far fewer flips than the x sweep's thin fans.
  CHECK(radial.flips * 2 < xy.flips);
  // Three points: one triangle, no interior edge, nothing to test.
  impl::FlipStats three;
  impl::flip(points({{0, 0}, {1, 0}, {0, 1}}), {}, &three);
  CHECK(three.first_interior_edges == 0);
  CHECK(three.incircle_tests == 0);
  CHECK(three.flips == 0);
}

TEST_CASE("flip: deterministic", "[impl][flip]") {
  for (const char* family : {"uniform", "grid-duplicates", "mixture", "rounded-circle"}) {
    Input in = fuzz::find_family(family)->generate(20000, 5);
    INFO(family);
    CHECK(impl::flip(in, {}).triangles == impl::flip(in, {}).triangles);
  }
}

TEST_CASE("flip: the naive kernel never hangs or crashes", "[impl][flip]") {
  Options naive;
  naive.kernel = Kernel::naive;
  for (const char* family : {"kettner", "rounded-circle", "clusters", "grid-rotated", "mixture", "huge"}) {
    for (std::size_t n : {100, 1000, 10000}) {
      Input in = fuzz::find_family(family)->generate(n, 1);
      try {
        Mesh m = impl::flip(in, naive);
        for (const Triangle& t : m.triangles)
          for (uint32_t v : t) REQUIRE(v < in.points.size());
      } catch (const std::runtime_error& e) {
        CHECK(std::string(e.what()).rfind("flip: ", 0) == 0);
      }
    }
  }
}

// ---- step budgets, reached through kernels that lie ---------------------------------------------

namespace {

// incircle always says "inside": the flip loop would flip forever.
struct AlwaysInside {
  static int orient2d(const Point& a, const Point& b, const Point& c) { return Exact::orient2d(a, b, c); }
  static int incircle(const Point&, const Point&, const Point&, const Point&) { return 1; }
};

// orient2d always says "counter-clockwise": every point sees every hull edge.
struct AlwaysLeft {
  static int orient2d(const Point&, const Point&, const Point&) { return 1; }
  static int incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
    return Exact::incircle(a, b, c, d);
  }
};

// Random answers from a fixed seed: nothing may be trusted, but nothing may hang or crash.
struct Coin {
  static std::mt19937_64& rng() {
    static std::mt19937_64 r(12345);
    return r;
  }
  static int orient2d(const Point&, const Point&, const Point&) { return static_cast<int>(rng()() % 3) - 1; }
  static int incircle(const Point&, const Point&, const Point&, const Point&) {
    return static_cast<int>(rng()() % 3) - 1;
  }
};

template <class K>
std::string failure(const Input& in, FlipOrder order = FlipOrder::radial) {
  impl::FlipStats stats;
  impl::FlipTuning tuning;
  tuning.order = order;
  try {
    Mesh m = impl::flip_detail::run<K>(in, stats, tuning);
    for (const Triangle& t : m.triangles)
      for (uint32_t v : t)
        if (v >= in.points.size()) return "index out of range";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("flip: step budgets turn lying predicates into errors", "[impl][flip]") {
  Input in = fuzz::find_family("uniform")->generate(60, 2);
  const std::string flips = failure<AlwaysInside>(in);
  INFO(flips);
  CHECK((flips.find("flip loop ran out of its budget") != std::string::npos ||
         flips.find("same three vertices") != std::string::npos));
  const std::string hull = failure<AlwaysLeft>(in);
  INFO(hull);
  CHECK(hull.find("sees every hull edge") != std::string::npos);
  for (FlipOrder order : {FlipOrder::radial, FlipOrder::xy, FlipOrder::input}) {
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      Input r = fuzz::find_family("uniform")->generate(200, seed);
      const std::string what = failure<Coin>(r, order);
      INFO(what);
      CHECK((what.empty() || what.rfind("flip: ", 0) == 0));
    }
  }
}
