// Kernel names, and the per-thread tier counters.

#include <stdexcept>
#include <string>

#include "predicates/detail/exact_eval.h"
#include "predicates/kernel.h"

namespace circumspect::predicates {

namespace detail {
constinit thread_local TierCounts tier_counters{};
}  // namespace detail

TierCounts& tier_counts() { return detail::tier_counters; }

KernelId parse_kernel(std::string_view name) {
  if (name == Naive::name) return KernelId::naive;
  if (name == Robust::name) return KernelId::robust;
  if (name == Exact::name) return KernelId::exact;
  throw std::invalid_argument("unknown kernel '" + std::string(name) +
                              "' (choose naive, robust or exact)");
}

std::string_view kernel_name(KernelId id) {
  switch (id) {
    case KernelId::naive: return Naive::name;
    case KernelId::exact: return Exact::name;
    case KernelId::robust: break;
  }
  return Robust::name;
}

}  // namespace circumspect::predicates
