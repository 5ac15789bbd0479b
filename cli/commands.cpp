#include "cli/commands.h"

#include <cstdio>
#include <exception>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/io.h"
#include "fuzz/generators.h"
#include "properties/check.h"
#include "registry/registry.h"

namespace circumspect::cli {

int run_impls() {
  for (const auto& impl : implementations())
    std::cout << impl.name << '\t' << kind_name(impl.kind) << '\t' << impl.description << '\n';
  return ok;
}

int run_triangulate(const TriangulateArgs& args) {
  const Implementation* impl = find_implementation(args.impl);
  if (!impl) {
    std::cerr << "circumspect: no implementation named '" << args.impl
              << "' (see `circumspect impls`)\n";
    return usage;
  }
  Input input;
  try {
    input = read_input(args.input);
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return usage;
  }
  Mesh mesh;
  try {
    mesh = impl->triangulate(input, args.options);
  } catch (const std::exception& e) {
    std::cerr << "circumspect: " << impl->name << " failed on " << args.input << ": " << e.what()
              << '\n';
    return impl_failed;
  }
  try {
    write_mesh(args.outbase, mesh);
  } catch (const std::exception& e) {
    std::cerr << "circumspect: " << e.what() << '\n';
    return usage;
  }
  return ok;
}

namespace {

// Violation lists are 0-based (Mesh indices); the user's files number from `index_base`, which
// the reasons already use (Expect::index_base), so the lists are shown in it too.
std::vector<uint64_t> numbered(const std::vector<uint32_t>& ids, unsigned index_base) {
  std::vector<uint64_t> out(ids.begin(), ids.end());
  for (uint64_t& id : out) id += index_base;
  return out;
}

std::string describe(const properties::Violation& v, unsigned index_base) {
  std::string out = v.property + ":";
  auto list = [&](const char* what, const std::vector<uint32_t>& ids) {
    if (ids.empty()) return;
    out += std::string(" ") + what;
    const std::vector<uint64_t> shown = numbered(ids, index_base);
    for (std::size_t i = 0; i < shown.size(); ++i)
      out += (i ? "," : " ") + std::to_string(shown[i]);
  };
  list("triangles", v.triangles);
  list("vertices", v.vertices);
  return out + ": " + v.reason;
}

void print_json(const properties::Report& report, unsigned index_base) {
  nlohmann::json violations = nlohmann::json::array();
  for (const auto& v : report.violations)
    violations.push_back({{"property", v.property},
                          {"triangles", numbered(v.triangles, index_base)},
                          {"vertices", numbered(v.vertices, index_base)},
                          {"reason", v.reason}});
  nlohmann::json doc = {{"ok", report.ok()},
                        {"index_base", index_base},
                        {"checked", report.checked},
                        {"violations", violations}};
  std::cout << doc.dump(2) << '\n';
}

}  // namespace

int run_check(const CheckArgs& args) {
  Input input;
  Mesh mesh;
  unsigned index_base = 0;  // the mesh .node's: every index printed is in the user's numbering
  try {
    input = read_input(args.input);
    mesh = read_mesh(args.meshbase, &index_base);
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return usage;
  }
  properties::Expect expect;
  expect.kind = properties::parse_expectation(args.expect);
  expect.min_angle_deg = args.min_angle_deg;
  expect.max_area = args.max_area;
  expect.index_base = index_base;
  properties::Report report = properties::check(input, mesh, expect);
  if (args.json) {
    print_json(report, index_base);
  } else {
    for (const auto& v : report.violations) std::cout << describe(v, index_base) << '\n';
    if (report.ok())
      std::cout << "OK\n";
    else
      std::cout << "FAIL " << report.violations.size() << " violations\n";
  }
  return report.ok() ? ok : finding;
}

}  // namespace circumspect::cli

namespace circumspect::cli {

int run_gen(const GenArgs& args) {
  if (args.list) {
    for (const auto& f : fuzz::families()) std::cout << f.name << '\t' << f.description << '\n';
    return ok;
  }
  const fuzz::Family* family = fuzz::find_family(args.family);
  if (!family) {
    std::cerr << "circumspect: no family named '" << args.family
              << "' (see `circumspect gen --list`)\n";
    return usage;
  }
  if (args.output.empty()) {
    std::cerr << "circumspect: gen needs -o FILE (.node or .poly)\n";
    return usage;
  }
  try {
    write_input(args.output, family->generate(args.n, args.seed));
  } catch (const std::exception& e) {
    std::cerr << "circumspect: " << e.what() << '\n';
    return usage;
  }
  return ok;
}

}  // namespace circumspect::cli
