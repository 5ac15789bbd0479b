#pragma once
// The PSLG families of generators.h (points, segments and hole seeds), appended to the point
// families in families(). Each is marked `pslg`, so that subjects that ignore segments (dt) can
// skip them.

#include <vector>

#include "fuzz/generators.h"

namespace circumspect::fuzz::detail {

std::vector<Family> pslg_families();

}  // namespace circumspect::fuzz::detail
