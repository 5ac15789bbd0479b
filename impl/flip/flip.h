#pragma once
// `flip`: Lawson's algorithm: a valid triangulation built without incircle tests (a sorted sweep that fans
// each new point to the visible hull edges; by default sorted by distance from the median point,
// so the front is round), then every locally non-Delaunay edge flipped from a queue until none is left
// (the LOP). Half-edge arrays (origin, next; twins in pairs) with the hull as the outer face.
//
// DESIGN.md's rules hold: duplicates merged (the mesh names the first copy), fewer than three
// distinct points or all collinear give no triangles, cocircular points any Delaunay
// triangulation; options.kernel chooses the predicates/ kernel, the only arithmetic it uses.
// Throws std::runtime_error when a step budget runs out (a finding, never a hang).

#include <cstdint>

#include "core/options.h"
#include "core/types.h"

namespace circumspect::impl {

Mesh flip(const Input& input, const Options& options);

// What one run did, for the benchmark and the tests: how the flip count grows with n is the
// interesting number of Lawson's algorithm.
struct FlipStats {
  uint64_t points = 0;            // distinct points
  uint64_t first_interior_edges = 0;  // interior edges of the first (incircle-free) triangulation
  uint64_t outside_inserts = 0;   // points fanned to the hull edges they see (the sweep's rule)
  uint64_t located_inserts = 0;   // points not strictly outside the hull of the earlier ones,
                                  // inserted by locating them (see FlipOrder)
  uint64_t incircle_tests = 0;    // edges popped from the flip queue
  uint64_t flips = 0;             // Lawson flips performed
  double sweep_seconds = 0;       // sort and first triangulation
  double flip_seconds = 0;        // the flip loop
};

// The order in which the first triangulation takes the points. It changes the first
// triangulation, the flip count and the speed, never the correctness: every point is decided
// with orient2d, and a point that is not strictly outside the hull of the earlier ones is
// located and inserted into the triangle (or edge) that holds it.
enum class FlipOrder {
  radial,  // by distance from the coordinate-wise median (default): a round front, few flips
  xy,      // by (x, y): the textbook sweep; every point is outside the hull, long thin fans
  input,   // input order: nearly every point is located (exercises the location path)
};

struct FlipTuning {
  FlipOrder order = FlipOrder::radial;
  // The flip queue as a stack (default) or first-in first-out. Both start from every interior
  // edge; the stack follows each cascade of flips where it is, which measured about 2.5x faster
  // in the flip loop at 10^6 uniform points (fewer cache misses) with 2% more flips and 40% more
  // incircle tests.
  bool lifo = true;
};

Mesh flip(const Input& input, const Options& options, FlipStats* stats);
Mesh flip(const Input& input, const Options& options, FlipStats* stats, const FlipTuning& tuning);

}  // namespace circumspect::impl
