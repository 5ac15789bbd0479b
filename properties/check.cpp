// check(): the layers of check.h, and the expectation → properties table.

#include "properties/check.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "properties/checkers.h"
#include "properties/input_points.h"

namespace circumspect::properties {
namespace {

using detail::Context;
using detail::Level;

struct Plan {
  bool hull = false, delaunay = false, constrained_delaunay = false, pslg_checks = false;
};

Plan plan_for(Expectation kind) {
  switch (kind) {
    case Expectation::dt:
      return {true, true, false, false};
    case Expectation::cdt:
      return {false, false, true, true};
    case Expectation::conforming:
      return {false, true, false, true};
    case Expectation::quality:
      return {false, false, true, true};
  }
  return {};
}

// Runs `name` if the mesh has reached `needed`; otherwise records why not.
template <class F>
void run(Report& report, Context& ctx, const std::string& name, Level needed, F&& checker) {
  if (ctx.level < needed) {
    const char* why = ctx.level == Level::broken    ? "the triangle list has invalid indices"
                      : ctx.level == Level::indexed ? "the mesh is not a manifold of CCW triangles"
                                                    : "the triangles overlap";
    report.skipped.push_back(name + ": skipped, " + why + " (see valid)");
    return;
  }
  checker();
  report.checked.push_back(name);
}

// check.h: small meshes get the brute-force witness of constrained-delaunay too.
void run_global_witness(Context& ctx, detail::Violations& out) {
  const uint64_t pairs = uint64_t(ctx.mesh.vertices.size()) * ctx.mesh.triangles.size();
  const std::string size = "V·T = " + std::to_string(pairs);
  if (pairs > kGlobalWitnessPairs) {
    ctx.notes.push_back("constrained-delaunay: local test only (" + size +
                        " > 2·10^5, too large for the global witness)");
  } else if (ctx.level < Level::embedded) {
    ctx.notes.push_back(
        "constrained-delaunay: local test only (the triangles overlap, see valid; the global "
        "witness needs an embedding)");
  } else {
    detail::check_constrained_global(ctx, out);
    ctx.notes.push_back("constrained-delaunay: local test and global witness (" + size +
                        " <= 2·10^5): no visible vertex may be strictly inside a circumcircle");
  }
}

// A refiner protects the domain's hull edges like segments (they are its boundary when the
// exterior is kept or there are no segments) and splits them at rounded points: for the
// conforming and quality kinds those hull edges are checked as segments too, numbered after
// the input's own (check.h).
std::optional<Input> with_hull_segments(const Input& input, const Expect& expect) {
  if (expect.kind != Expectation::quality && expect.kind != Expectation::conforming) return {};
  if (!expect.keep_convex_hull && !input.segments.empty()) return {};
  const detail::InputPoints info = detail::analyze_points(input.points);
  if (!info.finite || info.collinear) return {};
  const std::vector<uint32_t> hull = detail::convex_hull(input.points, info);
  Input augmented = input;
  for (std::size_t k = 0; k < hull.size(); ++k)
    augmented.segments.push_back({hull[k], hull[(k + 1) % hull.size()]});
  return augmented;
}

}  // namespace

Report check(const Input& original, const Mesh& mesh, const Expect& expect) {
  const std::optional<Input> augmented = with_hull_segments(original, expect);
  const Input& input = augmented ? *augmented : original;
  if (expect.min_angle_deg != 0 && !(expect.min_angle_deg > 0 && expect.min_angle_deg < 180))
    throw std::invalid_argument("min-angle bound must lie strictly between 0 and 180 degrees");
  if (!(expect.max_area >= 0) || !std::isfinite(expect.max_area))
    throw std::invalid_argument("max-area bound must be finite and positive (0 for none)");
  Report report;
  Context ctx(input, mesh, expect);
  detail::Violations out;
  if (!ctx.points.finite) {
    out.add("vertices", {}, {}, "the input has a non-finite coordinate (an input error)");
    report.violations = out.take();
    report.skipped.push_back("all: the input is not valid");
    return report;
  }
  const Plan plan = plan_for(expect.kind);
  detail::check_valid(ctx, out);
  report.checked.push_back("valid");
  detail::check_vertices(ctx, out);
  report.checked.push_back("vertices");
  run(report, ctx, "euler", Level::manifold, [&] { detail::check_euler(ctx, out); });
  if (plan.hull) run(report, ctx, "hull", Level::manifold, [&] { detail::check_hull(ctx, out); });
  if (plan.pslg_checks) {
    run(report, ctx, "constraints", Level::manifold, [&] { detail::check_constraints(ctx, out); });
    run(report, ctx, "domain", Level::embedded, [&] { detail::check_domain(ctx, out); });
  }
  if (plan.delaunay)
    run(report, ctx, "delaunay", Level::manifold, [&] { detail::check_delaunay(ctx, out, false); });
  if (plan.constrained_delaunay)
    run(report, ctx, "constrained-delaunay", Level::manifold, [&] {
      detail::check_delaunay(ctx, out, true);
      run_global_witness(ctx, out);
    });
  if (expect.min_angle_deg != 0)
    run(report, ctx, "min-angle", Level::indexed, [&] { detail::check_min_angle(ctx, out); });
  if (expect.max_area != 0)
    run(report, ctx, "max-area", Level::indexed, [&] { detail::check_max_area(ctx, out); });
  report.violations = out.take();
  report.notes = std::move(ctx.notes);
  return report;
}

Expectation parse_expectation(std::string_view text) {
  if (text == "dt") return Expectation::dt;
  if (text == "cdt") return Expectation::cdt;
  if (text == "conforming") return Expectation::conforming;
  if (text == "quality") return Expectation::quality;
  throw std::invalid_argument("unknown expectation '" + std::string(text) +
                              "' (expected dt, cdt, conforming or quality)");
}

std::string_view expectation_name(Expectation kind) {
  switch (kind) {
    case Expectation::dt:
      return "dt";
    case Expectation::cdt:
      return "cdt";
    case Expectation::conforming:
      return "conforming";
    case Expectation::quality:
      return "quality";
  }
  return "?";
}

}  // namespace circumspect::properties
