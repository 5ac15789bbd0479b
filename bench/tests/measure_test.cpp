// bench/measure.h and bench/heap.h at tiny sizes. No assertion is about time: only that a time
// was taken, that runs are counted and repeated as asked, that the heap is counted, and that the
// verdict is the exact check's (a wrong or throwing implementation must not look good).
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/heap.h"
#include "bench/measure.h"
#include "fuzz/generators.h"
#include "registry/registry.h"

using namespace circumspect;

namespace {

Input uniform(std::size_t n) { return fuzz::find_family("uniform")->generate(n, 1); }

const Implementation& named(const char* name) {
  const Implementation* impl = find_implementation(name);
  REQUIRE(impl != nullptr);
  return *impl;
}

// The number of '|' that separate cells of a Markdown table line ("\|" inside a cell is none).
std::size_t separators(const std::string& line) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < line.size(); ++i)
    if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) ++count;
  return count;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace

TEST_CASE("the heap counter sees an allocation and its release", "[bench]") {
  if (!bench::heap_counted()) {  // AddressSanitizer's allocator: the wrappers are left out
    CHECK(bench::heap_peak() == 0);
    return;
  }
  const long long before = bench::heap_in_use();
  bench::reset_heap_peak();
  {
    auto block = std::make_unique<char[]>(1 << 20);
    block[0] = 1;
    CHECK(bench::heap_in_use() - before >= (1 << 20));
  }
  CHECK(bench::heap_peak() - before >= (1 << 20));
  CHECK(bench::heap_in_use() - before < (1 << 20));
  bench::reset_heap_peak();
  CHECK(bench::heap_peak() == bench::heap_in_use());
}

TEST_CASE("measure: a correct implementation is timed, counted and certified", "[bench]") {
  const Input input = uniform(200);
  bench::RunLimits limits;
  limits.repeat = 3;
  limits.seconds = 1e9;
  const Implementation& dnc = named("dnc");
  const bench::Measurement m =
      bench::measure(dnc, input, {}, bench::expectation_for(dnc, {}), limits);
  CHECK(m.failure.empty());
  CHECK(m.runs == 3);
  CHECK(m.seconds > 0);
  CHECK(m.wall_seconds > 0);
  CHECK(m.certified());
  CHECK(m.verdict() == "certified");
  CHECK(m.triangles == m.mesh.triangles.size());
  CHECK(m.triangles > 300);  // 2n − b − 2 with a small hull
  CHECK(m.steiner == 0);
  if (bench::heap_counted()) {
    // At least the output mesh: its vertices and its triangles.
    const auto mesh_bytes = static_cast<long long>(m.mesh.vertices.size() * sizeof(Point) +
                                                   m.mesh.triangles.size() * 12);
    CHECK(m.peak_bytes >= mesh_bytes);
  } else {
    CHECK(m.peak_bytes == -1);
  }
}

TEST_CASE("measure: the time budget stops the repeats after the first run", "[bench]") {
  bench::RunLimits limits;
  limits.repeat = 5;
  limits.seconds = 0;
  const Implementation& cgal = named("cgal");
  const bench::Measurement m =
      bench::measure(cgal, uniform(50), {}, bench::expectation_for(cgal, {}), limits);
  CHECK(m.runs == 1);
  CHECK(m.certified());
}

TEST_CASE("measure: a fast wrong mesh is flagged, a throw is reported", "[bench]") {
  const Input input = uniform(100);
  const Implementation& cgal = named("cgal");
  Implementation wrong = cgal;
  wrong.name = "wrong";
  wrong.triangulate = [&cgal](const Input& in, const Options& o) {
    Mesh mesh = cgal.triangulate(in, o);
    mesh.triangles.pop_back();  // a hole in the mesh: `valid` must see it
    return mesh;
  };
  const bench::Measurement flagged =
      bench::measure(wrong, input, {}, bench::expectation_for(wrong, {}), {});
  CHECK(flagged.failure.empty());
  CHECK_FALSE(flagged.certified());
  CHECK(flagged.verdict().rfind("FLAGGED: ", 0) == 0);

  Implementation thrower = cgal;
  thrower.name = "thrower";
  thrower.triangulate = [](const Input&, const Options&) -> Mesh {
    throw std::runtime_error("budget|exhausted");
  };
  const bench::Measurement threw =
      bench::measure(thrower, input, {}, bench::expectation_for(thrower, {}), {});
  CHECK_FALSE(threw.certified());
  CHECK(threw.runs == 0);
  CHECK(threw.verdict() == "threw: budget|exhausted");

  // In a table the '|' of the message stays inside its cell.
  bench::Table table;
  table.expect = "dt";
  table.baseline = "cgal";
  bench::Row row;
  row.family = "uniform";
  row.points = input.points.size();
  row.measurement = threw;
  table.rows.push_back(row);
  const auto text = lines(bench::markdown(table));
  REQUIRE(text.size() == 3);
  CHECK(separators(text[2]) == separators(text[0]));
  CHECK(text[2].find("budget\\|exhausted") != std::string::npos);
}

TEST_CASE("measure: every run gets a fresh copy of the input", "[bench]") {
  const Input input = uniform(20);
  const Implementation& cgal = named("cgal");
  auto untouched = std::make_shared<int>(0);
  Implementation spoiler = cgal;
  spoiler.name = "spoiler";
  // Sees the input as given, then spoils the copy it was handed (it is not const underneath).
  spoiler.triangulate = [&cgal, &input, untouched](const Input& in, const Options& o) {
    if (in.points.size() == input.points.size() && in.points[0].x == input.points[0].x)
      ++*untouched;
    Mesh mesh = cgal.triangulate(in, o);
    const_cast<Input&>(in).points[0].x += 1;
    return mesh;
  };
  bench::RunLimits limits;
  limits.repeat = 3;
  limits.seconds = 1e9;
  const bench::Measurement m =
      bench::measure(spoiler, input, {}, bench::expectation_for(spoiler, {}), limits);
  CHECK(m.runs == 3);
  CHECK(*untouched == 3);
  CHECK(m.certified());  // checked against the original input
}

TEST_CASE("run: tables by baseline, the baseline first, ratios and growth", "[bench]") {
  bench::Config config;
  config.impls = {"dnc", "cdt"};
  config.families = {"uniform", "pslg-star-polygon"};
  config.sizes = {60, 120};
  config.limits.repeat = 2;
  const std::vector<bench::Table> tables = bench::run(config);
  REQUIRE(tables.size() == 2);

  const bench::Table& dt = tables[0];
  CHECK(dt.baseline == "cgal");
  CHECK(dt.expect == "dt");
  // uniform only (a dt implementation ignores segments), two sizes, cgal and dnc.
  REQUIRE(dt.rows.size() == 4);
  CHECK(dt.rows[0].measurement.impl == "cgal");
  CHECK(dt.rows[1].measurement.impl == "dnc");
  CHECK(dt.rows[0].ratio == 1.0);
  CHECK(dt.rows[0].growth == -1);  // the first size
  CHECK(dt.rows[2].growth > 0);
  for (const bench::Row& row : dt.rows) {
    CHECK(row.family == "uniform");
    CHECK(row.measurement.certified());
    CHECK(row.measurement.runs == 2);
    CHECK(row.ratio > 0);
    CHECK(row.measurement.mesh.triangles.empty());  // not kept by run()
  }

  const bench::Table& cdt = tables[1];
  CHECK(cdt.baseline == "cgal-cdt");
  CHECK(cdt.expect == "cdt");
  REQUIRE(cdt.rows.size() == 8);  // both families, both sizes, cgal-cdt and cdt
  CHECK(cdt.rows[4].family == "pslg-star-polygon");
  CHECK(cdt.rows[4].segments > 0);
  for (const bench::Row& row : cdt.rows) CHECK(row.measurement.certified());

  for (const bench::Table& table : tables) {
    const auto text = lines(bench::markdown(table));
    REQUIRE(text.size() == table.rows.size() + 2);
    for (const std::string& line : text) CHECK(separators(line) == separators(text[0]));
    CHECK(text[0].find("/ " + table.baseline) != std::string::npos);
    CHECK((text[0].find("segments") != std::string::npos) == (table.expect != "dt"));
  }
}

TEST_CASE("run: unknown names are errors that name them", "[bench]") {
  bench::Config config;
  config.impls = {"dnc", "no-such-impl"};
  config.families = {"uniform"};
  config.sizes = {10};
  CHECK_THROWS_WITH(bench::run(config), Catch::Contains("no-such-impl"));
  config.impls = {"dnc"};
  config.families = {"uniform", "no-such-family"};
  CHECK_THROWS_WITH(bench::run(config), Catch::Contains("no-such-family"));
  config.families = {"pslg-star-polygon"};  // applies to no dt implementation
  CHECK_THROWS_AS(bench::run(config), bench::BenchError);
}
