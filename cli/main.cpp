// circumspect: parsing and printing only; the work is done by the parts below (DESIGN.md).
#include <cstdio>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.h"

#ifndef CIRCUMSPECT_VERSION
#define CIRCUMSPECT_VERSION "unknown"
#endif

namespace {

using namespace circumspect;

const std::map<std::string, Kernel>& kernel_names();

void add_triangulate(CLI::App& app, cli::TriangulateArgs& args) {
  auto* cmd = app.add_subcommand("triangulate", "Triangulate INPUT with one implementation, "
                                                "writing OUTBASE.node/.ele (and .poly)");
  cmd->add_option("--impl", args.impl, "implementation (see `circumspect impls`), or "
                                       "'exec:PROGRAM ARG…' to run PROGRAM ARG… INPUT OUTBASE")
      ->capture_default_str();
  cmd->add_option("--kernel", args.options.kernel, "predicates: robust, naive or exact")
      ->transform(CLI::CheckedTransformer(kernel_names(), CLI::ignore_case))
      ->default_str("robust");
  cmd->add_option("--min-angle", args.options.min_angle_deg, "refinement: smallest angle (degrees)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--max-area", args.options.max_area, "refinement: largest triangle area")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-steiner", args.options.max_steiner,
                  "refinement: stop cleanly after adding this many points")
      ->capture_default_str();
  cmd->add_flag("--convex-hull", args.options.keep_convex_hull,
                "constrained: keep the exterior (the whole convex hull minus the holes)");
  cmd->add_flag("--no-steiner", args.no_steiner,
                "constrained: crossing segments are an error instead of meeting at a Steiner point");
  cmd->add_option("INPUT", args.input, "input file (.node .poly .off .json)")->required();
  cmd->add_option("OUTBASE", args.outbase, "output base name")->required();
}

void add_check(CLI::App& app, cli::CheckArgs& args) {
  auto* cmd = app.add_subcommand("check", "Certify the mesh MESHBASE.node/.ele(/.poly) against "
                                          "INPUT with exact arithmetic");
  cmd->add_option("--expect", args.expect, "what the mesh claims to be")
      ->check(CLI::IsMember({"dt", "cdt", "conforming", "quality"}))
      ->capture_default_str();
  cmd->add_option("--min-angle", args.min_angle_deg, "quality: smallest angle (degrees)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--max-area", args.max_area, "quality: largest triangle area")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--convex-hull", args.keep_convex_hull,
                "the domain keeps the exterior (as triangulate --convex-hull)");
  cmd->add_flag("--json", args.json, "print the report as JSON");
  cmd->add_option("INPUT", args.input, "input file (.node .poly .off .json)")->required();
  cmd->add_option("MESHBASE", args.meshbase, "mesh base name (or its .ele/.node)")->required();
}

void add_gen(CLI::App& app, cli::GenArgs& args) {
  auto* cmd = app.add_subcommand("gen", "Generate an input of a family (see --list)");
  cmd->add_flag("--list", args.list, "list the families");
  cmd->add_option("FAMILY", args.family, "family name");
  cmd->add_option("--n", args.n, "number of points")->capture_default_str()
      ->check(CLI::Range(std::size_t{0}, std::size_t{100'000'000}));
  cmd->add_option("--seed", args.seed, "random seed")->capture_default_str();
  cmd->add_option("-o", args.output, "output file (.node or .poly)");
}

const std::map<std::string, Kernel>& kernel_names() {
  static const std::map<std::string, Kernel> kernels = {
      {"robust", Kernel::robust}, {"naive", Kernel::naive}, {"exact", Kernel::exact}};
  return kernels;
}

void add_run(CLI::App& app, cli::RunArgs& args) {
  auto* cmd = app.add_subcommand(
      "run", "The campaign: every implementation on the corpus and every input family, each case "
             "in a child process, certified with exact arithmetic and cross-checked with CGAL; "
             "failures shrunk and saved");
  cmd->add_option("--impl", args.impls,
                  "implementations, comma-separated, or 'all' (default: every one of ours); "
                  "an item 'exec:PROGRAM ARG…' runs PROGRAM ARG… INPUT OUTBASE and takes the "
                  "rest of the list");
  cmd->add_option("--expect", args.expect, "what the exec: program's meshes claim (default dt)")
      ->check(CLI::IsMember({"dt", "cdt", "conforming", "quality"}));
  cmd->add_option("--kernel", args.kernel, "predicates of ours: robust, naive or exact")
      ->transform(CLI::CheckedTransformer(kernel_names(), CLI::ignore_case))
      ->default_str("robust");
  cmd->add_option("--corpus", args.corpus, "corpus directories or files (default: the bundled "
                                           "corpus)");
  cmd->add_flag("--no-corpus", args.no_corpus, "run the families only");
  cmd->add_option("--families", args.families, "families, comma-separated, or 'all'");
  cmd->add_option("--sizes", args.sizes, "point counts, comma-separated (default 3 … 100000)");
  cmd->add_option("--seconds", args.seconds, "time budget of the whole run, shrinking included")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--case-seconds", args.case_seconds, "time limit per case (a hang is a finding)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--memory-mb", args.memory_mb, "address-space limit per case")
      ->capture_default_str()->check(CLI::Range(std::size_t{64}, std::size_t{1} << 22));
  cmd->add_option("--jobs", args.jobs, "cases at once (default: one per core)");
  cmd->add_option("--shard", args.shard, "run shard I of N (1-based), to split across CI jobs");
  cmd->add_option("--json", args.json, "write the results as JSON to FILE");
  cmd->add_option("--junit", args.junit, "write the results as JUnit XML to FILE");
  cmd->add_option("--report", args.report, "write an HTML report with pictures to DIR");
  cmd->add_option("--save", args.save, "save shrunk findings in DIR (default: CORPUS/findings)");
  cmd->add_flag("--no-save", args.no_save, "do not save findings");
  cmd->add_flag("--no-shrink", args.no_shrink, "report failing cases as they are");
  cmd->add_flag("--quiet", args.quiet, "no progress on stderr");
}

void add_shrink(CLI::App& app, cli::ShrinkArgs& args) {
  auto* cmd = app.add_subcommand("shrink", "Shrink a failing INPUT to a small input that fails "
                                           "the same way (same property, or same crash)");
  cmd->add_option("INPUT", args.input, "failing input (.node .poly .off .json)")->required();
  cmd->add_option("--impl", args.impl, "implementation (see `circumspect impls`), or "
                                      "'exec:PROGRAM ARG…'")->required();
  cmd->add_option("--expect", args.expect, "what its meshes claim to be (default: its kind's)")
      ->check(CLI::IsMember({"dt", "cdt", "conforming", "quality"}));
  cmd->add_option("--kernel", args.kernel, "predicates of ours: robust, naive or exact")
      ->transform(CLI::CheckedTransformer(kernel_names(), CLI::ignore_case))
      ->default_str("robust");
  cmd->add_option("-o", args.output, "write the shrunk input to OUT (.node or .poly)");
  cmd->add_option("--seconds", args.seconds, "time budget")->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--case-seconds", args.case_seconds, "time limit per candidate")
      ->capture_default_str()->check(CLI::PositiveNumber);
}

void add_render(CLI::App& app, cli::RenderArgs& args) {
  auto* cmd = app.add_subcommand("render", "Draw INPUT (and the mesh MESHBASE, its violations "
                                           "highlighted) as SVG");
  cmd->add_option("INPUT", args.input, "input file (.node .poly .off .json)")->required();
  cmd->add_option("MESHBASE", args.meshbase, "mesh base name (or its .ele/.node)");
  cmd->add_option("-o", args.output, "output .svg file")->required();
  cmd->add_option("--expect", args.expect, "what the mesh claims to be")
      ->check(CLI::IsMember({"dt", "cdt", "conforming", "quality"}))->capture_default_str();
  cmd->add_option("--min-angle", args.min_angle_deg, "quality: smallest angle (degrees)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--max-area", args.max_area, "quality: largest triangle area")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--layout", args.layout, "auto, exact, or rank (order of coordinates kept, "
                                           "distances not)")
      ->check(CLI::IsMember({"auto", "exact", "rank"}))->capture_default_str();
}

void add_corpus(CLI::App& app, cli::CorpusArgs& args) {
  auto* cmd = app.add_subcommand("corpus", "Corpus tools");
  auto* readable = cmd->add_subcommand(
      "readable", "Turn libFuzzer units of a point target into readable .node files (same points, "
                  "exact doubles); text units are kept as they are");
  readable->add_option("UNIT", args.units, "unit files or directories")->required();
  readable->add_option("-o", args.output, "output directory")->required();
  readable->add_option("--max-points", args.max_points, "as the target decodes (64; 16 for "
                                                        "fuzz_predicates)")
      ->capture_default_str();
  readable->add_flag("--pslg", args.pslg,
                     "units of the constrained targets (fuzz_cdt*): .poly files; --max-points "
                     "is then ignored (48 points, 32 segments, as the targets decode)");
  cmd->require_subcommand(1);
}

void add_bench(CLI::App& app, cli::BenchArgs& args) {
  auto* cmd = app.add_subcommand(
      "bench", "Time implementations side by side on the same points in one process: ns/point, "
               "peak heap, the ratio to the CGAL peer of their kind, and the exact check's verdict");
  cmd->add_option("--impl", args.impls, "implementations, comma-separated, or 'all' (default: "
                                        "every dt implementation and peer); each is compared "
                                        "with cgal, cgal-cdt or cgal-mesh by its kind");
  cmd->add_option("--n", args.sizes, "point counts, comma-separated")->capture_default_str();
  cmd->add_option("--family", args.families, "families, comma-separated (`gen --list`)")
      ->capture_default_str();
  cmd->add_option("--seed", args.seed, "random seed of the families")->capture_default_str();
  cmd->add_option("--repeat", args.repeat, "runs of each, the best counts")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->add_option("--seconds", args.seconds, "no further run once the runs of one "
                                             "implementation on one input took this long (wall)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--min-angle", args.options.min_angle_deg, "refiners: smallest angle (degrees)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--max-area", args.options.max_area, "refiners: largest triangle area")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--convex-hull", args.options.keep_convex_hull,
                "constrained: keep the exterior (the whole convex hull minus the holes)");
  cmd->add_flag("--markdown", args.markdown, "print Markdown tables (as in the README)");
  cmd->add_flag("--quiet", args.quiet, "no progress on stderr");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"circumspect: verifies 2D Delaunay triangulations with exact arithmetic.\n"
               "Exit status: 0 ok, 1 a property or cross-check failed, 2 bad usage or "
               "unreadable input, 3 an implementation crashed, hung or threw."};
  app.set_version_flag("--version", std::string("circumspect ") + CIRCUMSPECT_VERSION);
  app.require_subcommand(1);

  app.add_subcommand("impls", "List implementations: NAME<TAB>KIND<TAB>description");
  cli::TriangulateArgs triangulate;
  add_triangulate(app, triangulate);
  cli::CheckArgs check;
  add_check(app, check);
  cli::GenArgs gen;
  add_gen(app, gen);
  cli::RunArgs run;
  add_run(app, run);
  cli::ShrinkArgs shrink;
  add_shrink(app, shrink);
  cli::RenderArgs render;
  add_render(app, render);
  cli::CorpusArgs corpus;
  add_corpus(app, corpus);
  cli::BenchArgs bench;
  add_bench(app, bench);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end here too, with status 0; every real parse error is status 2.
    return app.exit(e) == 0 ? cli::ok : cli::usage;
  }
  if (app.got_subcommand("impls")) return cli::run_impls();
  if (app.got_subcommand("triangulate")) return cli::run_triangulate(triangulate);
  if (app.got_subcommand("gen")) return cli::run_gen(gen);
  if (app.got_subcommand("run")) return cli::run_run(run);
  if (app.got_subcommand("shrink")) return cli::run_shrink(shrink);
  if (app.got_subcommand("render")) return cli::run_render(render);
  if (app.got_subcommand("corpus")) return cli::run_corpus_readable(corpus);
  if (app.got_subcommand("bench")) return cli::run_bench(bench);
  return cli::run_check(check);
}
