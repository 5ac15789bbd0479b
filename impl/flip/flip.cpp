// flip: the kernel dispatch; the algorithm and its invariants are in flip_impl.h.

#include "impl/flip/flip.h"

#include "impl/flip/flip_impl.h"
#include "predicates/kernel.h"

namespace circumspect::impl {

Mesh flip(const Input& input, const Options& options, FlipStats* stats, const FlipTuning& tuning) {
  FlipStats local;
  FlipStats& s = stats ? *stats : local;
  s = FlipStats{};
  return predicates::with_kernel(options.kernel, [&](auto k) { return flip_detail::run<decltype(k)>(input, s, tuning); });
}

Mesh flip(const Input& input, const Options& options, FlipStats* stats) {
  return flip(input, options, stats, FlipTuning{});
}

Mesh flip(const Input& input, const Options& options) { return flip(input, options, nullptr, FlipTuning{}); }

}  // namespace circumspect::impl
