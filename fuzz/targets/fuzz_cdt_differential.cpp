// fuzz_cdt_differential: any bytes → a PSLG of at most 48 points and 32 segments → the
// constrained triangulator CIRCUMSPECT_FUZZ_IMPL (`cdt`) and the `cgal-cdt` peer. Our mesh must
// pass the exact `cdt` check; when CGAL's passes too and no two segments cross, both must have
// the same subdivision (a constrained Delaunay triangulation is unique up to cocircular
// points). Crossings at rounded points are split where each implementation rounds or snaps the crossing,
// a policy of its own (properties::crossing_rounded), so those meshes are certified, not
// compared. An exception of ours is a finding; CGAL's exception, or a CGAL mesh the checkers
// flag, skips the comparison: this target is about ours (`circumspect run --impl cgal-cdt`
// examines the peer).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "fuzz/decode.h"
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
  // CGAL constructs even representable crossings inexactly (Epick): when it made other Steiner
  // points than ours, the meshes are certified, not compared.
  if (properties::crossing_rounded(input) || properties::seed_on_constraint(input) ||
      !properties::check(input, *reference, expect).ok() ||
      reference->vertices.size() != mesh.vertices.size())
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
