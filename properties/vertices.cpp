// vertices: every distinct input location is a mesh vertex exactly once, at its first copy's
// index (DESIGN.md: duplicates merged onto the first copy; the mesh's first vertices are the
// input points in input order); Steiner points (indices past the input's) only where the
// expectation allows them, each used and at a location of its own.

#include <algorithm>

#include "properties/boundary.h"
#include "properties/checkers.h"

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

// Steiner points: forbidden for dt and cdt; otherwise used, and not at an existing location.
void check_steiner_points(const Context& ctx, Violations& out) {
  const std::size_t n = ctx.input.points.size(), V = ctx.mesh.vertices.size();
  std::vector<uint32_t> located;  // input locations and used Steiner points: all distinct
  for (uint32_t i = 0; i < std::min(n, V); ++i)
    if (ctx.points.rep[i] == i) located.push_back(i);
  for (uint32_t v = n; v < V; ++v) {
    if (!ctx.steiner_allowed) {
      out.add(kVertices, {}, {v},
              "extra vertex " + ctx.num(v) + " (a Steiner point; " +
                  std::string(expectation_name(ctx.expect.kind)) + " allows none)");
    } else if (!ctx.used[v]) {
      out.add(kVertices, {}, {v},
              "Steiner vertex " + ctx.num(v) + " is used by no triangle");
    } else {
      located.push_back(v);
    }
  }
  if (!ctx.steiner_allowed) return;
  const auto& pts = ctx.mesh.vertices;
  std::sort(located.begin(), located.end(), [&](uint32_t a, uint32_t b) {
    return lex_less(pts[a], pts[b]) || (pts[a] == pts[b] && a < b);
  });
  for (std::size_t k = 1; k < located.size(); ++k)
    if (pts[located[k]] == pts[located[k - 1]])
      out.add(kVertices, {}, {located[k - 1], located[k]},
              "vertices " + ctx.num(located[k - 1]) + " and " + ctx.num(located[k]) +
                  " are at the same location");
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
