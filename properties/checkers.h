#pragma once
// Internal: one checker per property. Each reads the shared Context (context.h) and adds its
// violations, named by property, to `out`. check.cpp runs them in layers.

#include "properties/context.h"
#include "properties/violations.h"

namespace circumspect::properties::detail {

// valid.cpp: the three layers of check.h; fills ctx.level, ctx.topology, ctx.cycles.
void check_valid(Context& ctx, Violations& out);
// valid_structure.cpp: layer 2 of valid (orientation, edge use, fans); true when it all holds.
bool check_structure(const Context& ctx, Violations& out);

void check_vertices(Context& ctx, Violations& out);                           // vertices.cpp
void check_euler(Context& ctx, Violations& out);                              // euler.cpp
void check_hull(Context& ctx, Violations& out);                               // hull.cpp
void check_delaunay(Context& ctx, Violations& out, bool exempt_constraints);  // delaunay.cpp
void check_constraints(Context& ctx, Violations& out);                        // constraints.cpp
void check_domain(Context& ctx, Violations& out);                             // domain.cpp
// constrained_global.cpp: the brute-force witness of constrained-delaunay; level embedded.
void check_constrained_global(Context& ctx, Violations& out);
void check_min_angle(Context& ctx, Violations& out);                          // quality.cpp
void check_max_area(Context& ctx, Violations& out);                           // quality.cpp

}  // namespace circumspect::properties::detail
