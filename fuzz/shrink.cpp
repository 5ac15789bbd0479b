// Delta debugging for failing inputs (fuzz/shrink.h).
//
// Beyond the header's order of work, two steps serve failures that depend on the position or
// the number of points rather than on their geometry alone (a seeded insertion order, a step
// budget that grows with n), which plain removal cannot shrink: a point that cannot go is also
// tried with the last point moved into its place, and duplicate points (which coordinate
// simplification produces for points whose position does not matter) are dropped all together,
// in a few orders. With more than a few points, each value simplification is tried on chunks of
// coordinates before coordinate by coordinate.
//
// Termination: every accepted step either removes something (points, segments or holes) or keeps
// the counts and strictly lowers the total coordinate cost below (coordinate steps are accepted
// only then). The pair (element count, total cost) decreases lexicographically over a finite set
// of states, so the fixed-point loop ends even without a budget.
//
// Budget: the first call of still_fails, which establishes that `failing` fails at all, is made
// whatever the budget; every later call counts against max_tests and max_seconds. A candidate is
// never handed to still_fails twice: the rejected ones are remembered.

#include "fuzz/shrink.h"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/io.h"
#include "properties/check.h"

namespace circumspect::fuzz {
namespace {

// --- How simple a coordinate reads ------------------------------------------------------------

// Significant bits of a finite nonzero double: its mantissa without trailing zeros (subnormals
// count only the bits they have).
int significant_bits(double v) {
  int exponent = 0;
  const double mantissa = std::frexp(std::fabs(v), &exponent);           // in [0.5, 1)
  const auto integer = static_cast<uint64_t>(std::ldexp(mantissa, 53));  // exact, below 2^53
  return 53 - std::countr_zero(integer);
}

// +0 < -0 < everything else, which is ordered by significant bits plus the width of the binary
// exponent: 1 < 2 = 0.5 < 3 < 0.75 < … < 0.1, and 2^-1040 costs more than 1.
int64_t cost(double v) {
  if (v == 0) return std::signbit(v) ? 1 : 0;
  const int exponent = std::ilogb(v);
  return 2 + significant_bits(v) + std::bit_width(static_cast<unsigned>(std::abs(exponent)));
}

int64_t total_cost(const Input& input) {
  int64_t sum = 0;
  for (const auto* points : {&input.points, &input.holes})
    for (const Point& p : *points) sum += cost(p.x) + cost(p.y);
  return sum;
}

bool same_bits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

bool same_bits(const std::vector<Point>& a, const std::vector<Point>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Point& p, const Point& q) {
    return same_bits(p.x, q.x) && same_bits(p.y, q.y);
  });
}

// Bit-for-bit equality: -0.0 and +0.0 are different candidates (a failure may hinge on the sign).
bool same_input(const Input& a, const Input& b) {
  return a.segments == b.segments && same_bits(a.points, b.points) && same_bits(a.holes, b.holes);
}

// A 64-bit digest of every bit of the input (sizes included, so the lists cannot run together).
uint64_t fingerprint(const Input& input) {
  uint64_t h = 0x9e3779b97f4a7c15;
  const auto mix = [&h](uint64_t v) {
    h ^= v + 0x9e3779b97f4a7c15 + (h << 6) + (h >> 2);
    h *= 0xbf58476d1ce4e5b9;
    h ^= h >> 31;
  };
  const auto mix_points = [&mix](const std::vector<Point>& points) {
    mix(points.size());
    for (const Point& p : points) {
      mix(std::bit_cast<uint64_t>(p.x));
      mix(std::bit_cast<uint64_t>(p.y));
    }
  };
  mix_points(input.points);
  mix(input.segments.size());
  for (const Segment& s : input.segments) mix(uint64_t{s[0]} << 32 | s[1]);
  mix_points(input.holes);
  return h;
}

// v rounded to nearest (ties to even) at `bits` significant bits; non-finite when it overflows.
double round_to_bits(double v, int bits) {
  int exponent = 0;
  const double mantissa = std::frexp(v, &exponent);
  return std::ldexp(std::nearbyint(std::ldexp(mantissa, bits)), exponent - bits);
}

// Coordinate k of an input: x and y of each point in turn, then of each hole.
std::size_t coordinate_count(const Input& input) {
  return 2 * (input.points.size() + input.holes.size());
}

double& coordinate(Input& input, std::size_t k) {
  const std::size_t i = k / 2;
  Point& p = i < input.points.size() ? input.points[i] : input.holes[i - input.points.size()];
  return k % 2 == 0 ? p.x : p.y;
}

// The simplifications that depend on the value alone, simplest first: 0, the nearest integer,
// the value at 1, 2, 4 … 52 mantissa bits.
constexpr std::array<int, 7> mantissa_bits{1, 2, 4, 8, 16, 32, 52};
constexpr std::size_t value_simplifications = 2 + mantissa_bits.size();

double simplified(double v, std::size_t which) {
  if (which == 0) return 0.0;
  if (which == 1) return std::round(v);
  return round_to_bits(v, mantissa_bits[which - 2]);
}

// --- Removal ----------------------------------------------------------------------------------

enum class Part { points, segments, holes };

std::size_t count(const Input& input, Part part) {
  switch (part) {
    case Part::points:
      return input.points.size();
    case Part::segments:
      return input.segments.size();
    case Part::holes:
      return input.holes.size();
  }
  return 0;
}

template <class T>
void erase_range(std::vector<T>& v, std::size_t begin, std::size_t end) {
  v.erase(v.begin() + static_cast<std::ptrdiff_t>(begin),
          v.begin() + static_cast<std::ptrdiff_t>(end));
}

// Points [begin, end) removed; a segment that loses an endpoint goes with it, the others are
// renumbered so that they name the same points as before.
Input without_points(const Input& input, std::size_t begin, std::size_t end) {
  Input out;
  out.points = input.points;
  erase_range(out.points, begin, end);
  out.holes = input.holes;
  const auto removed = static_cast<uint32_t>(end - begin);
  const auto renumber = [&](uint32_t i) { return i < begin ? i : i - removed; };
  for (const Segment& s : input.segments) {
    if ((s[0] >= begin && s[0] < end) || (s[1] >= begin && s[1] < end)) continue;
    out.segments.push_back({renumber(s[0]), renumber(s[1])});
  }
  return out;
}

// Point i removed by moving the last point into its place: every other point keeps its index,
// which a failure that hangs on per-index state (a random key drawn for each input position, as
// in a seeded insertion order) needs, and plain removal, which shifts every later index, breaks.
Input without_point_by_last(const Input& input, std::size_t i) {
  Input out = input;
  const auto last = static_cast<uint32_t>(out.points.size() - 1), gap = static_cast<uint32_t>(i);
  out.points[gap] = out.points[last];
  out.points.pop_back();
  out.segments.clear();
  for (Segment s : input.segments) {
    if (s[0] == gap || s[1] == gap) continue;
    for (uint32_t& end : s)
      if (end == last) end = gap;
    out.segments.push_back(s);
  }
  return out;
}

Input without(const Input& input, Part part, std::size_t begin, std::size_t end) {
  if (part == Part::points) return without_points(input, begin, end);
  Input out = input;
  if (part == Part::segments)
    erase_range(out.segments, begin, end);
  else
    erase_range(out.holes, begin, end);
  return out;
}

// --- Whole-set moves --------------------------------------------------------------------------

template <class F>
Input map_coordinates(const Input& input, F f) {
  Input out = input;
  for (auto* points : {&out.points, &out.holes})
    for (Point& p : *points) p = {f(p.x, 0), f(p.y, 1)};
  return out;
}

bool all_finite(const Input& input) {
  for (const auto* points : {&input.points, &input.holes})
    for (const Point& p : *points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  return true;
}

// --- The search -------------------------------------------------------------------------------

class Shrinker {
 public:
  Shrinker(const StillFails& still_fails, const ShrinkOptions& options)
      : still_fails_(still_fails), options_(options), start_(std::chrono::steady_clock::now()) {}

  ShrinkResult run(const Input& failing) {
    ++tests_;
    if (!still_fails_(failing))
      throw std::invalid_argument("shrink: the input does not fail; there is nothing to shrink");
    current_ = failing;
    // Removal first (cheap wins), then simplification, which can make more points removable;
    // when simplification finds nothing the state is a fixed point of every step.
    for (;;) {
      remove_chunks(Part::points);
      remove_chunks(Part::segments);
      remove_chunks(Part::holes);
      if (budget_out_) break;
      if (drop_duplicates()) continue;
      if (!options_.simplify_coordinates || !simplify_coordinates()) break;
    }
    return {std::move(current_), tests_, budget_out_};
  }

 private:
  static constexpr std::size_t max_other_values = 8;  // per coordinate, the cheapest distinct ones
  static constexpr int duplicate_orders = 32;         // orders tried for the distinct points
  // Above this many points, each value simplification is first tried on chunks of coordinates:
  // one coordinate at a time costs a test per coordinate and candidate, too many for a failure
  // that removal could not cut down.
  static constexpr std::size_t chunked_above = 8;

  bool exhausted() {
    if (budget_out_) return true;
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
    if (tests_ >= options_.max_tests || elapsed.count() >= options_.max_seconds) budget_out_ = true;
    return budget_out_;
  }

  // Runs still_fails unless the answer is known: the current input fails, and every candidate
  // rejected so far is remembered by fingerprint. A fingerprint collision could only skip a
  // candidate, never accept one that passes, so the result stays a failing input either way.
  bool fails(const Input& candidate) {
    if (same_input(candidate, current_)) return true;
    const uint64_t key = fingerprint(candidate);
    if (rejected_.contains(key)) return false;
    if (exhausted()) return false;
    ++tests_;
    if (still_fails_(candidate)) return true;
    rejected_.insert(key);
    return false;
  }

  // Makes `candidate` current when it still fails and differs from current_.
  bool accept_if_fails(Input candidate) {
    if (same_input(candidate, current_) || !fails(candidate)) return false;
    current_ = std::move(candidate);
    if (options_.progress) options_.progress(current_, tests_);
    return true;
  }

  // A coordinate change is accepted only when it makes the input strictly simpler (see the top
  // of the file: that is what makes the search terminate).
  bool accept_if_simpler(Input candidate) {
    if (!all_finite(candidate) || total_cost(candidate) >= total_cost(current_)) return false;
    return accept_if_fails(std::move(candidate));
  }

  // ddmin's complement step at granularities n/2, n/4, … 1, each pass from the end backwards so
  // that the ranges still to try keep their indices whether or not the last one was removed.
  // Then single elements again until none can go (a removal can enable another); a single point
  // that cannot go is also tried with the last point moved into its place.
  void remove_chunks(Part part) {
    const std::size_t n = count(current_, part);
    if (n == 0) return;
    for (std::size_t chunk = std::bit_floor(n); chunk > 1 && !exhausted(); chunk /= 2)
      remove_pass(part, chunk);
    while (!exhausted() && remove_pass(part, 1)) {
    }
  }

  bool remove_pass(Part part, std::size_t chunk) {
    bool removed = false;
    for (std::size_t end = count(current_, part); end > 0 && !exhausted();) {
      const std::size_t begin = end > chunk ? end - chunk : 0;
      bool accepted = accept_if_fails(without(current_, part, begin, end));
      if (!accepted && chunk == 1 && part == Part::points && end < count(current_, part))
        accepted = accept_if_fails(without_point_by_last(current_, begin));
      removed |= accepted;
      end = begin;
    }
    return removed;
  }

  // Points equal to an earlier one. An implementation merges them, but they still count and
  // shift the others' positions, which an order-dependent failure can hinge on (an insertion
  // order drawn with a fixed seed, a step budget that grows with n): then no single one can be
  // removed. So all of them go at once, the distinct points kept in their order and then in a
  // few fixed pseudo-random orders. Segments follow their endpoints' first copies.
  bool drop_duplicates() {
    const std::size_t n = current_.points.size();
    std::map<std::pair<uint64_t, uint64_t>, uint32_t> seen;  // by value: -0.0 is a copy of +0.0
    std::vector<uint32_t> first(n);
    std::vector<Point> distinct;
    for (std::size_t i = 0; i < n; ++i) {
      const Point& p = current_.points[i];
      const auto key =
          std::pair{std::bit_cast<uint64_t>(p.x + 0.0), std::bit_cast<uint64_t>(p.y + 0.0)};
      const auto [at, inserted] = seen.try_emplace(key, static_cast<uint32_t>(distinct.size()));
      if (inserted) distinct.push_back(p);
      first[i] = at->second;
    }
    if (distinct.size() == n) return false;
    for (const Segment& s : current_.segments)
      if (s[0] >= n || s[1] >= n) return false;  // not an index of this input: nothing to follow

    std::vector<uint32_t> order(distinct.size()), position(distinct.size());
    std::iota(order.begin(), order.end(), 0u);
    std::mt19937_64 rng(1);  // shuffled by hand: std::shuffle's algorithm is unspecified
    for (int attempt = 0; attempt <= duplicate_orders && !exhausted(); ++attempt) {
      if (attempt > 0)
        for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
      Input candidate;
      candidate.holes = current_.holes;
      for (std::size_t k = 0; k < order.size(); ++k) {
        candidate.points.push_back(distinct[order[k]]);
        position[order[k]] = static_cast<uint32_t>(k);
      }
      for (const Segment& s : current_.segments)
        candidate.segments.push_back({position[first[s[0]]], position[first[s[1]]]});
      if (accept_if_fails(std::move(candidate))) return true;
    }
    return false;
  }

  bool simplify_coordinates() {
    bool changed = translate_to_a_point();
    changed |= scale_towards_one();
    if (current_.points.size() > chunked_above)
      for (std::size_t which = 0; which < value_simplifications; ++which)
        changed |= simplify_in_chunks(which);
    for (std::size_t k = 0; k < coordinate_count(current_) && !exhausted(); ++k)
      changed |= simplify_coordinate(k);
    return changed;
  }

  // The whole set (holes included) moved so that one point sits at the origin; the first such
  // move that is simpler and still fails wins. Subtraction rounds, so the geometry can change:
  // the predicate decides whether the failure survives it.
  bool translate_to_a_point() {
    for (std::size_t i = 0; i < current_.points.size() && !exhausted(); ++i) {
      const Point origin = current_.points[i];
      if (origin.x == 0 && origin.y == 0) continue;
      Input moved = map_coordinates(
          current_, [&](double v, int axis) { return v - (axis == 0 ? origin.x : origin.y); });
      if (accept_if_simpler(std::move(moved))) return true;
    }
    return false;
  }

  // Scaling by 2^k so that the largest magnitude lands in [1, 2); if that no longer fails, half
  // the way, a quarter … (2^k is exact unless it underflows).
  bool scale_towards_one() {
    double largest = 0;
    for (const auto* points : {&current_.points, &current_.holes})
      for (const Point& p : *points) largest = std::max({largest, std::fabs(p.x), std::fabs(p.y)});
    if (largest == 0) return false;
    for (int k = -std::ilogb(largest); k != 0 && !exhausted(); k /= 2) {
      if (accept_if_simpler(
              map_coordinates(current_, [k](double v, int) { return std::ldexp(v, k); })))
        return true;
    }
    return false;
  }

  // One value simplification applied to chunks of coordinates at once, ddmin's way (halves,
  // quarters … down to pairs; single coordinates are simplify_coordinate's). A coordinate that
  // it would not make simpler keeps its value.
  bool simplify_in_chunks(std::size_t which) {
    bool changed = false;
    const std::size_t n = coordinate_count(current_);
    for (std::size_t chunk = std::bit_floor(n); chunk > 1 && !exhausted(); chunk /= 2) {
      for (std::size_t begin = 0; begin < n && !exhausted(); begin += chunk) {
        Input candidate = current_;
        std::size_t simpler = 0;
        for (std::size_t k = begin; k < std::min(n, begin + chunk); ++k) {
          double& v = coordinate(candidate, k);
          const double s = simplified(v, which);
          if (std::isfinite(s) && cost(s) < cost(v)) {
            v = s;
            ++simpler;
          }
        }
        if (simpler > 1) changed |= accept_if_fails(std::move(candidate));
      }
    }
    return changed;
  }

  // Candidates for coordinate k, simplest first: 0, the nearest integers, other points' values
  // on that axis, the value at fewer mantissa bits. The first simpler one that still fails wins.
  bool simplify_coordinate(std::size_t k) {
    const int axis = static_cast<int>(k % 2);
    const double value = coordinate(current_, k);
    const int64_t value_cost = cost(value);
    if (value_cost == 0) return false;

    std::vector<double> candidates{simplified(value, 0), simplified(value, 1), std::floor(value),
                                   std::ceil(value)};
    std::vector<double> others;
    for (std::size_t j = 0; j < current_.points.size(); ++j)
      if (j != k / 2) others.push_back(axis == 0 ? current_.points[j].x : current_.points[j].y);
    // By cost, and equal values together so that each is offered once.
    std::sort(others.begin(), others.end(), [](double a, double b) {
      return std::pair{cost(a), std::bit_cast<uint64_t>(a)} <
             std::pair{cost(b), std::bit_cast<uint64_t>(b)};
    });
    std::size_t taken = 0;
    for (std::size_t j = 0; j < others.size() && taken < max_other_values; ++j) {
      if (cost(others[j]) >= value_cost) break;
      if (j > 0 && same_bits(others[j], others[j - 1])) continue;
      candidates.push_back(others[j]);
      ++taken;
    }
    for (std::size_t which = 2; which < value_simplifications; ++which)
      candidates.push_back(simplified(value, which));

    for (std::size_t c = 0; c < candidates.size() && !exhausted(); ++c) {
      const double v = candidates[c];
      if (!std::isfinite(v) || cost(v) >= value_cost) continue;
      if (std::any_of(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(c),
                      [v](double earlier) { return same_bits(earlier, v); }))
        continue;  // tried already for this coordinate
      Input candidate = current_;
      coordinate(candidate, k) = v;
      if (accept_if_fails(std::move(candidate))) return true;
    }
    return false;
  }

  const StillFails& still_fails_;
  const ShrinkOptions& options_;
  const std::chrono::steady_clock::time_point start_;
  Input current_;
  std::size_t tests_ = 0;
  bool budget_out_ = false;
  std::unordered_set<uint64_t> rejected_;  // fingerprints of candidates that passed
};

// --- The Catch2 snippet -----------------------------------------------------------------------

// The contents of a C++ string literal: quotes and backslashes escaped, control characters as
// three-digit octal escapes (unlike \x, an octal escape cannot swallow a following digit).
std::string escape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      out += '\\';
      out += static_cast<char>('0' + ((u >> 6) & 7));
      out += static_cast<char>('0' + ((u >> 3) & 7));
      out += static_cast<char>('0' + (u & 7));
    } else {
      out += c;
    }
  }
  return out;
}

// A floating literal that reads back as exactly `v`: the shortest round-trip text, made a
// floating literal when to_chars wrote an integer ("-0" would be the int 0, losing the sign;
// "123456789012345680000" would not fit any integer type).
std::string double_literal(double v) {
  std::string text = format_double(v);
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  return text;
}

void append_points(std::string& out, const char* field, const std::vector<Point>& points) {
  if (points.empty()) return;
  out += "  input.";
  out += field;
  out += " = {\n";
  for (const Point& p : points)
    out += "      {" + double_literal(p.x) + ", " + double_literal(p.y) + "},\n";
  out += "  };\n";
}

}  // namespace

ShrinkResult shrink(const Input& failing, const StillFails& still_fails,
                    const ShrinkOptions& options) {
  return Shrinker(still_fails, options).run(failing);
}

std::string catch2_snippet(const Input& input, std::string_view impl, std::string_view expect,
                           std::string_view what, Kernel kernel) {
  const properties::Expectation kind = properties::parse_expectation(expect);
  std::string out;
  out += "#include <catch2/catch.hpp>\n\n";
  // An external program is no registry entry: the test makes it from its spec (no limits).
  const bool external = impl.substr(0, 5) == "exec:";
  out += external ? "#include \"registry/exec.h\"\n" : "#include \"registry/registry.h\"\n";
  out += "#include \"properties/check.h\"\n\n";
  out += "TEST_CASE(\"" + escape(impl) + ": " + escape(what) + "\", \"[regression]\") {\n";
  out += "  circumspect::Input input;\n";
  append_points(out, "points", input.points);
  if (!input.segments.empty()) {
    out += "  input.segments = {\n";
    for (const Segment& s : input.segments)
      out += "      {" + std::to_string(s[0]) + ", " + std::to_string(s[1]) + "},\n";
    out += "  };\n";
  }
  append_points(out, "holes", input.holes);
  // The kernel is named only when it is not the default, so a Robust finding's test reads as
  // the plain call a user makes.
  std::string options = "{}";
  if (kernel != Kernel::robust) {
    out += "  circumspect::Options options;\n";
    out += std::string("  options.kernel = circumspect::Kernel::") +
           (kernel == Kernel::naive ? "naive" : "exact") + ";\n";
    options = "options";
  }
  out += "  const circumspect::Mesh mesh =\n";
  if (external)
    out += "      circumspect::exec_implementation(\"" + escape(impl) +
           "\", {}).triangulate(input, " + options + ");\n";
  else
    out += "      circumspect::find_implementation(\"" + escape(impl) + "\")->triangulate(input, " +
           options + ");\n";
  out += "  circumspect::properties::Expect expect;\n";
  out += "  expect.kind = circumspect::properties::Expectation::";
  out += properties::expectation_name(kind);
  out += ";\n";
  out += "  REQUIRE(circumspect::properties::check(input, mesh, expect).ok());\n";
  out += "}\n";
  return out;
}

}  // namespace circumspect::fuzz
