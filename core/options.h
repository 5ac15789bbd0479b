#pragma once
// What a caller may ask of an implementation (DESIGN.md: an implementation is a name, what it
// can do, and a function Mesh(const Input&, const Options&)). Each implementation reads the
// fields that apply to it and ignores the rest.

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace circumspect {

// Which predicates/ kernel an implementation computes with (peers have their own and ignore it).
enum class Kernel { naive, robust, exact };

// "naive", "robust", "exact": as `--kernel` spells them.
constexpr std::string_view kernel_name(Kernel kernel) {
  return kernel == Kernel::naive ? "naive" : kernel == Kernel::exact ? "exact" : "robust";
}

struct Options {
  Kernel kernel = Kernel::robust;
  double min_angle_deg = 20;   // refinement: the smallest angle wanted
  double max_area = 0;         // refinement: the largest triangle area wanted; 0 = unbounded
  std::size_t max_steiner = 1'000'000;  // refinement: stop cleanly past this many Steiner points
  bool keep_convex_hull = false;        // constrained: keep the exterior instead of removing it
  // constrained: crossing segments meet at a Steiner point (the rounded intersection); false
  // makes a crossing an InputError (core/error.h) that names both segments.
  bool allow_steiner = true;
  // Where an implementation says what it changed in a valid input (a dropped duplicate segment,
  // a Steiner point at a crossing); null: say nothing. Never a failure: failures throw.
  std::function<void(const std::string&)> warn;
};


}  // namespace circumspect
