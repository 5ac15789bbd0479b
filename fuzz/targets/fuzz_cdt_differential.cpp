// fuzz_cdt_differential: any bytes → a PSLG of at most 48 points and 32 segments → the
// constrained triangulator CIRCUMSPECT_FUZZ_IMPL (`cdt`) and the `cgal-cdt` peer. Our mesh must
// pass the exact `cdt` check; when CGAL's passes too, both must have the same subdivision (a
// constrained Delaunay triangulation is unique up to cocircular points) unless a triangulator's
// own policy decided part of it, where the meshes are certified, not compared:
//   - a crossing at a point that is no pair of doubles (properties::crossing_rounded): each
//     rounds or snaps it its own way;
//   - a crossing at a representable point that is no vertex of a mesh: that triangulator took
//     it at a vertex a few ulps away (cdt.h's snapping; ours bent one segment through an end of
//     the other where CGAL bent the other: fuzz-f67119a13025cb43.poly in the corpus);
//   - other Steiner points than ours (CGAL constructs even representable crossings inexactly),
//     or a hole seed on a segment or point (properties::seed_on_constraint).
// An exception of ours is a finding; CGAL's exception, or a CGAL mesh the checkers flag, skips
// the comparison: this target is about ours (`circumspect run --impl cgal-cdt` examines the
// peer).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "fuzz/decode.h"
#include "oracle/exact.h"
#include "properties/check.h"
#include "fuzz/targets/target_support.h"
#include "registry/registry.h"

#ifndef CIRCUMSPECT_FUZZ_IMPL
#error "CIRCUMSPECT_FUZZ_IMPL names the implementation under test (fuzz/CMakeLists.txt)"
#endif

namespace {

using namespace circumspect;

constexpr std::size_t kMaxPoints = fuzz::kCdtTargetMaxPoints;
constexpr std::size_t kMaxSegments = fuzz::kCdtTargetMaxSegments;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Implementation& ours = fuzz::registered_or_abort("fuzz_cdt_differential", CIRCUMSPECT_FUZZ_IMPL);
  static const Implementation& cgal = fuzz::registered_or_abort("fuzz_cdt_differential", "cgal-cdt");
  Input input = fuzz::decode_pslg(data, size, kMaxPoints, kMaxSegments);
  const Mesh mesh = fuzz::certified_cdt(ours, input);
  Options options;
  options.kernel = Kernel::robust;
  std::optional<Mesh> reference;
  try {
    reference = cgal.triangulate(input, options);
  } catch (const std::exception&) {
    return 0;
  }
  properties::Expect expect;
  expect.kind = properties::Expectation::cdt;
  if (properties::crossing_rounded(input) || properties::seed_on_constraint(input) ||
      !properties::check(input, *reference, expect).ok() ||
      reference->vertices.size() != mesh.vertices.size() ||
      !properties::crossings_are_vertices(input, mesh) ||
      !properties::crossings_are_vertices(input, *reference))
    return 0;
  std::vector<properties::Violation> differences;
  try {
    differences = properties::same_subdivision(input, mesh, *reference);
  } catch (const std::exception& e) {
    fuzz::report_pslg_finding("same_subdivision(" + ours.name + ", cgal-cdt) threw: " + e.what(),
                              input);
  }
  if (!differences.empty())
    fuzz::report_pslg_finding(ours.name + " and cgal-cdt differ: " + fuzz::describe_violations(differences), input);
  return 0;
}
