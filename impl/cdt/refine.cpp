// refine: the kernel dispatch; the algorithm and its invariants are in refine_impl.h.

#include "impl/cdt/refine.h"

#include "impl/cdt/refine_impl.h"
#include "predicates/kernel.h"

namespace circumspect::impl {

Mesh refine(const Input& input, const Options& options, RefineStats* stats) {
  RefineStats local;
  RefineStats& s = stats ? *stats : local;
  s = RefineStats{};
  return predicates::with_kernel(options.kernel, [&](auto k) {
    return cdt_detail::Refiner<decltype(k)>(input, options, s).run();
  });
}

Mesh refine(const Input& input, const Options& options) { return refine(input, options, nullptr); }

}  // namespace circumspect::impl
