// vertices: every distinct input location is a mesh vertex exactly once, at its first copy's
// index (DESIGN.md: duplicates merged onto the first copy; the mesh's first vertices are the
// input points in input order); Steiner points (indices past the input's) only where the
// expectation allows them, each used and at a location of its own; for cdt only at crossings of
// input segments, within the tolerance of oracle/exact_extra.h.

#include <algorithm>
#include <cmath>
#include <optional>

#include "oracle/exact.h"
#include "oracle/exact_extra.h"
#include "properties/boundary.h"
#include "properties/checkers.h"
#include "properties/segment_index.h"

namespace circumspect::properties::detail {
namespace {

const std::string kVertices = "vertices";

// A triangle using v, for the report (kNone when there is none or no adjacency).
uint32_t some_triangle(const Context& ctx, uint32_t v) {
  if (!ctx.topology || ctx.local->local_of[v] == kNone) return kNone;
  return ctx.tid(Topology::triangle_of(ctx.topology->first_out(ctx.local->local_of[v])));
}

// PSLGs: an input point inside a hole is legitimately used by no triangle. It is uncovered
// exactly when the boundary cycles wind around it zero times (valid.cpp, step 4b) and it is on
// none of them; `domain` certifies that every uncovered region is a hole.
bool uncovered(const Context& ctx, const Point& p) {
  if (!ctx.pslg || ctx.level != Level::embedded) return false;
  int d = 0;
  for (const Cycle& c : ctx.cycles) {
    bool on = false;
    d += winding(ctx.lpoints(), c, p, on);
    if (on) return false;
  }
  return d == 0;
}

void check_input_points(const Context& ctx, Violations& out) {
  const auto& in = ctx.input.points;
  const std::size_t n = std::min(in.size(), ctx.mesh.vertices.size());
  for (uint32_t i = 0; i < n; ++i)
    if (!(ctx.mesh.vertices[i] == in[i]))
      out.add(kVertices, {}, {i},
              "mesh vertex " + ctx.num(i) + " is not at input point " + ctx.num(i));
  const bool expect_triangles = ctx.points.expects_triangles();
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t first = ctx.points.rep[i];
    if (first != i) {
      if (ctx.used[i]) {
        uint32_t t = some_triangle(ctx, i);
        out.add(kVertices, t == kNone ? std::vector<uint32_t>{} : std::vector<uint32_t>{t},
                {i, first},
                "vertex " + ctx.num(i) + " is a duplicate of input point " + ctx.num(first) +
                    " but is used (the first copy must be)");
      }
    } else if (!ctx.used[i] && expect_triangles && !uncovered(ctx, in[i])) {
      out.add(kVertices, {}, {i},
              "input point " + ctx.num(i) + " is not a vertex of any triangle");
    }
  }
}

// cdt: whether p is within tolerance of two input segments that are not on one line (two
// segments on one line overlap or merge; no crossing of theirs makes a Steiner point). Any two
// count, not only two that cross exactly: the Steiner point of a near-crossing that a rounded
// piece bends across sits on segments that need not meet at all.
bool at_crossing(const Context& ctx, const SegmentIndex& index, const Point& p) {
  const auto& pts = ctx.input.points;
  const Segment* first = nullptr;
  for (uint32_t s : index.within(p)) {
    const Segment& seg = ctx.input.segments[s];
    const Point &a = pts[seg[0]], &b = pts[seg[1]];
    if (!first) {
      first = &seg;
      continue;
    }
    // On one line with the first: then with every earlier one too, so comparing with the first
    // decides whether any pair is not on one line.
    const Point &c = pts[(*first)[0]], &d = pts[(*first)[1]];
    if (oracle::orient2d(c, d, a) != 0 || oracle::orient2d(c, d, b) != 0) return true;
  }
  return false;
}

// Steiner points: none for dt; for cdt only at crossings of input segments (used, or in a hole
// as an input point may be: a crossing inside a hole is removed with it); for conforming and
// quality anywhere, used, or unused at a crossing in a hole. Wherever allowed, not at an
// existing location.
void check_steiner_points(Context& ctx, Violations& out) {
  const std::size_t n = ctx.input.points.size(), V = ctx.mesh.vertices.size();
  const bool allowed = ctx.steiner_allowed || ctx.steiner_at_crossings;
  std::vector<uint32_t> located;  // input locations and allowed Steiner points: all distinct
  for (uint32_t i = 0; i < std::min(n, V); ++i)
    if (ctx.points.rep[i] == i) located.push_back(i);
  std::optional<SegmentIndex> index;
  std::size_t crossings = 0;
  for (uint32_t v = n; v < V; ++v) {
    const Point& p = ctx.mesh.vertices[v];
    if (!allowed) {
      out.add(kVertices, {}, {v},
              "extra vertex " + ctx.num(v) + " (a Steiner point; " +
                  std::string(expectation_name(ctx.expect.kind)) + " allows none)");
      continue;
    }
    // Unused only where a crossing's point may be: uncovered, at a crossing (a refiner starts
    // from the CDT, whose crossings inside holes are removed with them).
    auto hidden = [&] {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !uncovered(ctx, p)) return false;
      if (ctx.steiner_at_crossings) return true;  // at_crossing is checked below
      if (!index) index.emplace(ctx.input, ctx.points.rep);
      return at_crossing(ctx, *index, p);
    };
    if (!ctx.used[v] && !hidden()) {
      out.add(kVertices, {}, {v}, "Steiner vertex " + ctx.num(v) + " is used by no triangle");
      continue;
    }
    if (ctx.steiner_at_crossings) {
      if (!index) index.emplace(ctx.input, ctx.points.rep);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !at_crossing(ctx, *index, p)) {
        uint32_t t = some_triangle(ctx, v);
        out.add(kVertices, t == kNone ? std::vector<uint32_t>{} : std::vector<uint32_t>{t}, {v},
                "extra vertex " + ctx.num(v) +
                    " is not at a crossing of input segments (within T of fewer than two not "
                    "on one line; " + std::string(oracle::kToleranceText) + ")");
        continue;
      }
      ++crossings;
    }
    located.push_back(v);
  }
  if (!allowed) return;
  const auto& pts = ctx.mesh.vertices;
  std::sort(located.begin(), located.end(), [&](uint32_t a, uint32_t b) {
    return lex_less(pts[a], pts[b]) || (pts[a] == pts[b] && a < b);
  });
  for (std::size_t k = 1; k < located.size(); ++k)
    if (pts[located[k]] == pts[located[k - 1]])
      out.add(kVertices, {}, {located[k - 1], located[k]},
              "vertices " + ctx.num(located[k - 1]) + " and " + ctx.num(located[k]) +
                  " are at the same location");
  if (crossings > 0)
    ctx.notes.push_back("vertices: " + std::to_string(crossings) +
                        " Steiner points accepted at crossings of input segments, each within "
                        "T of two segments not on one line (" +
                        std::string(oracle::kToleranceText) + ")");
}

}  // namespace

void check_vertices(Context& ctx, Violations& out) {
  const std::size_t n = ctx.input.points.size(), V = ctx.mesh.vertices.size();
  if (V < n)
    out.add(kVertices, {}, {},
            "the mesh has " + std::to_string(V) + " vertices, fewer than the input's " +
                std::to_string(n) + " points");
  if (ctx.used.size() != V) ctx.used.assign(V, 0);  // valid did not run: nothing is known used
  if (!ctx.points.expects_triangles() && !ctx.mesh.triangles.empty())
    out.add(kVertices, {}, {},
            "the input's distinct points are fewer than 3 or collinear, so a correct mesh has no "
            "triangles; this one has " +
                std::to_string(ctx.mesh.triangles.size()));
  check_input_points(ctx, out);
  check_steiner_points(ctx, out);
}

}  // namespace circumspect::properties::detail
