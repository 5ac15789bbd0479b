// fuzz_differential: any bytes → at most 64 points → every registered `dt` implementation (Robust
// kernel) and the `cgal` peer. Every mesh must pass the exact `dt` check, and every one of ours
// must have the same Delaunay subdivision as CGAL's (cocircular points allow several
// triangulations but only one subdivision). Any violation, difference or exception is a finding
// that names the implementations involved.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "fuzz/decode.h"
#include "properties/check.h"
#include "fuzz/targets/target_support.h"
#include "registry/registry.h"

namespace {

using namespace circumspect;

constexpr std::size_t kMaxPoints = 64;

struct Subjects {
  std::vector<const Implementation*> ours;  // every `dt` implementation, in registry order
  const Implementation* cgal = nullptr;
};

const Subjects& subjects() {
  static const Subjects s = [] {
    Subjects out;
    for (const auto& impl : implementations())
      if (impl.kind == ImplKind::dt) out.ours.push_back(&impl);
    out.cgal = find_implementation("cgal");
    if (out.ours.empty() || out.cgal == nullptr) {
      // A build misconfiguration, not an input's fault: stop before any input runs.
      std::fprintf(stderr, "fuzz_differential: the registry lacks dt implementations or cgal\n");
      std::abort();
    }
    return out;
  }();
  return s;
}


// The mesh of one implementation, certified by the dt check; any failure is a finding.
Mesh certified_mesh(const Implementation& impl, const Input& input) {
  Options options;
  options.kernel = Kernel::robust;
  try {
    Mesh mesh = impl.triangulate(input, options);
    properties::Report report = properties::check(input, mesh, properties::Expect{});
    if (!report.ok())
      fuzz::report_finding(impl.name + " fails the dt check: " + fuzz::describe_violations(report.violations),
                           input.points);
    return mesh;
  } catch (const std::exception& e) {
    fuzz::report_finding(impl.name + " (or the dt check of its mesh) threw: " + e.what(),
                         input.points);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Subjects& s = subjects();
  Input input;
  input.points = fuzz::decode_points(data, size, kMaxPoints);
  Mesh reference = certified_mesh(*s.cgal, input);
  for (const Implementation* impl : s.ours) {
    Mesh mesh = certified_mesh(*impl, input);
    // Meshes without triangles are compared too: same_subdivision must accept two empty meshes
    // (it once read past a null bucket there, corpus/fuzz_differential/few-points.node).
    std::vector<properties::Violation> differences;
    try {
      differences = properties::same_subdivision(input, mesh, reference);
    } catch (const std::exception& e) {
      fuzz::report_finding("same_subdivision(" + impl->name + ", cgal) threw: " + e.what(),
                           input.points);
    }
    if (!differences.empty())
      fuzz::report_finding(impl->name + " and cgal differ: " + fuzz::describe_violations(differences),
                           input.points);
  }
  return 0;
}
