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

void add_triangulate(CLI::App& app, cli::TriangulateArgs& args) {
  auto* cmd = app.add_subcommand("triangulate", "Triangulate INPUT with one implementation, "
                                                "writing OUTBASE.node/.ele (and .poly)");
  cmd->add_option("--impl", args.impl, "implementation (see `circumspect impls`)")
      ->capture_default_str();
  static const std::map<std::string, Kernel> kernels = {
      {"robust", Kernel::robust}, {"naive", Kernel::naive}, {"exact", Kernel::exact}};
  cmd->add_option("--kernel", args.options.kernel, "predicates: robust, naive or exact")
      ->transform(CLI::CheckedTransformer(kernels, CLI::ignore_case))
      ->default_str("robust");
  cmd->add_option("--min-angle", args.options.min_angle_deg, "refinement: smallest angle (degrees)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--max-area", args.options.max_area, "refinement: largest triangle area")
      ->check(CLI::NonNegativeNumber);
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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end here too, with status 0; every real parse error is status 2.
    return app.exit(e) == 0 ? cli::ok : cli::usage;
  }
  if (app.got_subcommand("impls")) return cli::run_impls();
  if (app.got_subcommand("triangulate")) return cli::run_triangulate(triangulate);
  if (app.got_subcommand("gen")) return cli::run_gen(gen);
  return cli::run_check(check);
}
