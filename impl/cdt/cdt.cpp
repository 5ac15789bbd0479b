// cdt: the kernel dispatch; the algorithm and its invariants are in cdt_impl.h.

#include "impl/cdt/cdt.h"

#include "impl/cdt/cdt_impl.h"
#include "predicates/kernel.h"

namespace circumspect::impl {

Mesh cdt(const Input& input, const Options& options, CdtStats* stats) {
  CdtStats local;
  CdtStats& s = stats ? *stats : local;
  s = CdtStats{};
  return predicates::with_kernel(options.kernel, [&](auto k) {
    return cdt_detail::Builder<decltype(k)>(input, options, s).run();
  });
}

Mesh cdt(const Input& input, const Options& options) { return cdt(input, options, nullptr); }

}  // namespace circumspect::impl
