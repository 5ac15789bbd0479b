// dnc: the kernel dispatch; the algorithm is in dnc_impl.h.

#include "impl/dnc/dnc.h"

#include "impl/dnc/dnc_impl.h"
#include "predicates/kernel.h"

namespace circumspect::impl {

Mesh dnc(const Input& input, const Options& options) {
  return predicates::with_kernel(options.kernel,
                                 [&](auto k) { return dnc_detail::run<decltype(k)>(input); });
}

}  // namespace circumspect::impl
