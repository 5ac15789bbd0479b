#pragma once
// Implementations timed side by side on the same input, in one process: the best of K runs, the
// heap high-water of a run, and the exact verdict on the mesh it made (a wrong but fast mesh must
// not look good). `circumspect bench` and the programs in bench/ measure with this and nothing
// else.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/options.h"
#include "core/types.h"
#include "properties/check.h"
#include "registry/registry.h"

namespace circumspect::bench {

struct RunLimits {
  int repeat = 3;        // runs at most; the best one counts
  // No further run starts once the runs so far took this long, wall time: it bounds how long a
  // caller waits (and keeps the repeats inside a child's wall-time limit, bench_refine).
  double seconds = 10;
};

struct Measurement {
  std::string impl;
  // The fastest run's process CPU time, and separately the fastest wall time. Every subject is
  // single-threaded, so on an idle machine the two agree; on a shared one the CPU time is the
  // one that stays comparable (system time, page faults included, is in both).
  double seconds = 0;
  double wall_seconds = 0;
  int runs = 0;
  // The highest heap high-water of a run above the heap in use when it started (bench/heap.h):
  // the implementation's working memory and its output mesh. -1 when the heap is not counted.
  long long peak_bytes = -1;
  std::string failure;            // what a run threw; then no times, report or mesh
  Mesh mesh;                      // the last run's
  std::size_t triangles = 0, steiner = 0;  // of `mesh` (Steiner: vertices past the input's)
  properties::Report report;      // the exact check of `mesh` (untimed)
  bool certified() const { return failure.empty() && report.ok(); }
  // "certified", "FLAGGED: PROPERTY: reason" or "threw: what", at most about 100 characters.
  std::string verdict() const;
};

// Runs `impl` on a fresh copy of `input` (copied untimed, so no run sees another's leftovers) up
// to limits.repeat times, then checks the last mesh with `expect`. Catches what a run throws.
Measurement measure(const Implementation& impl, const Input& input, const Options& options,
                    const properties::Expect& expect, const RunLimits& limits);

// The runs of measure() without the check: `report` stays empty, so certified() means only
// that nothing threw. For callers that check the mesh their own way, or not at all.
Measurement time_runs(const Implementation& impl, const Input& input, const Options& options,
                      const RunLimits& limits);

// What `impl`'s meshes are checked against with these options: its registry expectation, and for
// a refiner the bounds it was given.
properties::Expect expectation_for(const Implementation& impl, const Options& options);

// The peer an implementation's time is divided by: cgal, cgal-cdt or cgal-mesh, by what its
// meshes claim (Implementation::expect).
std::string baseline_for(const Implementation& impl);

// ---- a whole comparison: families × sizes × implementations ------------------------------

// A bad --impl or --family; the message names it and says where the valid names are.
struct BenchError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct Config {
  std::vector<std::string> impls;     // names; each one's baseline is added when missing
  std::vector<std::string> families;  // fuzz/generators.h names
  std::vector<std::size_t> sizes;     // points asked of each family
  uint64_t seed = 1;
  Options options;                    // given to every run (bounds for refiners, --convex-hull)
  RunLimits limits;
};

struct Row {
  std::string family;
  std::size_t points = 0, segments = 0;  // of the generated input (some families give fewer)
  Measurement measurement;
  double ratio = -1;   // seconds / the baseline's seconds on this input; -1 when either failed
  double growth = -1;  // seconds / this implementation's seconds at the previous size, or -1
};

// The rows of the implementations that share a baseline, in the order run: per family, per
// size, the baseline first, then the others in the order given.
struct Table {
  std::string expect;    // "dt", "cdt" or "quality"
  std::string baseline;  // "cgal", "cgal-cdt", "cgal-mesh"
  std::vector<Row> rows;
};

// Validates every name first (BenchError), then for each table's implementations, each family
// that applies to them (point families for dt, every family for cdt and quality) and each size:
// generates the input once, runs the baseline once untimed (the heap grows to its working size),
// then measures each implementation. `progress` (may be empty) gets a line after each one.
std::vector<Table> run(const Config& config,
                       const std::function<void(const std::string&)>& progress = {});

// A Markdown table: family, n, (segments,) implementation, ns/point, the ratio to the baseline,
// the growth from the previous size, peak heap bytes/point, (Steiner points,) runs, verdict.
std::string markdown(const Table& table);

// The same rows for a terminal: fixed-width columns, milliseconds CPU and wall.
std::string text(const Table& table);

// "a,b,,c" -> {"a", "b", "c"}.
std::vector<std::string> split_list(const std::string& list);

}  // namespace circumspect::bench
