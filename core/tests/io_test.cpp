// Files (core/io.cpp): dispatch by extension, mesh file sets, writers, and the read-write-read
// round trip that must reproduce every finite coordinate bit for bit.

#include "core/io.h"

#include <cmath>
#include <fstream>
#include <limits>

#include "core/tests/test_support.h"

using namespace circumspect;
using circumspect::test::bits;
using circumspect::test::require_error;
using circumspect::test::require_error_containing;
using circumspect::test::same_bits;
using circumspect::test::TempDir;

namespace {

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE(out.good());
}

const std::vector<Point> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

void require_same_bits(const std::vector<Point>& a, const std::vector<Point>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    INFO("point " << k << ": " << format_double(a[k].x) << " " << format_double(a[k].y));
    REQUIRE(same_bits(a[k], b[k]));
  }
}

// Doubles that a careless writer gets wrong: subnormals, signed zero, extremes, non-dyadics.
std::vector<Point> awkward_points() {
  using limits = std::numeric_limits<double>;
  const std::vector<double> values = {limits::denorm_min(),
                                      -limits::denorm_min(),
                                      2 * limits::denorm_min(),
                                      3 * limits::denorm_min(),
                                      limits::min() - limits::denorm_min(),  // largest subnormal
                                      limits::min() / 3,
                                      -limits::min(),
                                      0.0,
                                      -0.0,
                                      1e-300,
                                      -1e-300,
                                      1e300,
                                      limits::max(),
                                      -limits::max(),
                                      0.1,
                                      0.2,
                                      0.3,
                                      1.0 / 3,
                                      2.0 / 3,
                                      123456789.123456789,
                                      1 + limits::epsilon(),
                                      9007199254740993.0,
                                      5e-324,
                                      1e-310,
                                      std::nextafter(1.0, 0.0)};
  std::vector<Point> points;
  for (std::size_t k = 0; k < values.size(); ++k) {
    points.push_back({values[k], values[(k * 7 + 3) % values.size()]});
  }
  return points;
}

std::vector<Point> random_finite_points(std::size_t count) {
  std::mt19937_64 random(0xC1C5u);
  auto finite = [&] {
    for (;;) {
      const double value = std::bit_cast<double>(random());
      if (std::isfinite(value)) return value;
    }
  };
  std::vector<Point> points(count);
  for (auto& point : points) point = {finite(), finite()};
  return points;
}

}  // namespace

TEST_CASE("read_input dispatches on the extension", "[io][files]") {
  TempDir dir;
  write_file(dir / "a.node", "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n");
  write_file(dir / "b.poly", "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n1 0\n1 1 3\n0\n");
  write_file(dir / "c.off", "OFF\n4 0 0\n0 0\n1 0\n1 1\n0 1\n");
  write_file(dir / "d.json", "{\"points\":[[0,0],[1,0],[1,1],[0,1]],\"holes\":[[2,2]]}");
  write_file(dir / "E.NODE", "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n");
  CHECK(read_input(dir / "a.node").points == square);
  CHECK(read_input(dir / "b.poly").segments == std::vector<Segment>{{0, 2}});
  CHECK(read_input(dir / "c.off").points == square);
  CHECK(read_input(dir / "d.json").holes == std::vector<Point>{{2, 2}});
  CHECK(read_input(dir / "E.NODE").points == square);
  write_file(dir / "f.txt", "1 2\n");
  require_error([&] { read_input(dir / "f.txt"); }, 0,
                "unsupported extension '.txt'; supported: .node, .poly, .off, .json");
  require_error([&] { read_input(dir / "noextension"); }, 0,
                "unsupported extension ''; supported: .node, .poly, .off, .json");
}

TEST_CASE("read errors name the file", "[io][files][error]") {
  TempDir dir;
  require_error_containing([&] { read_input(dir / "missing.node"); }, 0, "cannot be opened");
  require_error_containing([&] { read_file_text(dir.path()); }, 0, "is a directory");
  write_file(dir / "bad.node", "2 2 0 0\n1 0 0\n2 nan 0\n");
  try {
    read_input(dir / "bad.node");
    FAIL("no error");
  } catch (const InputError& error) {
    CHECK(error.file() == (dir / "bad.node").string());
    CHECK(error.line() == 3);
    CHECK(std::string(error.what()) ==
          (dir / "bad.node").string() + ":3: vertex 2: non-finite coordinate 'nan'");
  }
}

TEST_CASE("a zero-vertex .poly takes the sibling .node's vertices and base", "[io][files][poly]") {
  TempDir dir;
  write_file(dir / "pslg.node", "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n");  // 0-based
  write_file(dir / "pslg.poly", "0 2 0 0\n2 0\n1 0 2\n2 1 3\n0\n");  // segments numbered from 1
  const Input input = read_input(dir / "pslg.poly");
  CHECK(input.points == square);
  CHECK(input.segments == std::vector<Segment>{{0, 2}, {1, 3}});
  write_file(dir / "lonely.poly", "# header on line 2\n0 2 0 0\n0 0\n0\n");
  require_error([&] { read_input(dir / "lonely.poly"); }, 2,
                "the .poly has no vertices and its sibling lonely.node does not exist");
  // An error in the sibling is reported against the sibling.
  write_file(dir / "broken.node", "1 2 0 0\n1 0 x\n");
  write_file(dir / "broken.poly", "0 2 0 0\n0 0\n0\n");
  try {
    read_input(dir / "broken.poly");
    FAIL("no error");
  } catch (const InputError& error) {
    CHECK(error.file() == (dir / "broken.node").string());
    CHECK(error.line() == 2);
  }
}

TEST_CASE("read_mesh reads BASE.node, BASE.ele and an optional BASE.poly", "[io][files][mesh]") {
  TempDir dir;
  write_file(dir / "m.1.node", "4 2 0 1\n0 0 0 1\n1 1 0 1\n2 1 1 1\n3 0 1 1\n");
  write_file(dir / "m.1.ele", "2 3 0\n1 0 1 2\n2 0 2 3\n");
  const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}};
  for (const char* given : {"m.1", "m.1.node", "m.1.ele", "m.1.poly"}) {
    INFO("given: " << given);
    const Mesh mesh = read_mesh(dir / given);
    CHECK(mesh.vertices == square);
    CHECK(mesh.triangles == triangles);
    CHECK(mesh.segments.empty());
  }
  write_file(dir / "m.1.poly", "0 2 0 0\n1 0\n1 0 2\n0\n");
  CHECK(read_mesh(dir / "m.1").segments == std::vector<Segment>{{0, 2}});
  // A .poly that repeats the .node's vertices is accepted; one with other vertices is not.
  write_file(dir / "m.1.poly", "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n1 0\n1 2 4\n0\n");
  CHECK(read_mesh(dir / "m.1").segments == std::vector<Segment>{{1, 3}});
  write_file(dir / "m.1.poly", "1 2 0 0\n1 5 5\n0 0\n0\n");
  require_error(
      [&] { read_mesh(dir / "m.1"); }, 1,
      "the .poly lists 1 vertices that differ from the .node's 4; a mesh .poly should list none");
  write_file(dir / "m.1.poly", "0 2 0 0\n1 0\n1 0 4\n0\n");
  require_error([&] { read_mesh(dir / "m.1"); }, 3,
                "segment 1: vertex index 4 out of range [0, 3]");
  // A corner beyond the .node's vertices is read as it is: `check` flags it under `valid`.
  std::filesystem::remove(dir / "m.1.poly");
  write_file(dir / "m.1.ele", "1 3 0\n1 0 1 4\n");
  CHECK(read_mesh(dir / "m.1").triangles == std::vector<Triangle>{{0, 1, 4}});
  write_file(dir / "m.1.ele", "1 3 0\n1 0 1 -1\n");
  require_error([&] { read_mesh(dir / "m.1"); }, 2,
                "triangle 1: vertex index -1 out of range [0, 4294967294]");
  require_error_containing([&] { read_mesh(dir / "absent"); }, 0, "cannot be opened");
}

TEST_CASE("read_mesh reports the index base of the mesh's .node", "[io][files][mesh]") {
  TempDir dir;
  unsigned base = 7;
  write_file(dir / "one.node", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n");
  write_file(dir / "one.ele", "1 3 0\n1 1 2 3\n");
  CHECK(read_mesh(dir / "one", &base).triangles == std::vector<Triangle>{{0, 1, 2}});
  CHECK(base == 1);
  write_file(dir / "zero.node", "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n");
  write_file(dir / "zero.ele", "1 3 0\n0 0 1 2\n");
  CHECK(read_mesh(dir / "zero", &base).triangles == std::vector<Triangle>{{0, 1, 2}});
  CHECK(base == 0);
  // An empty .node has no first index: Triangle's default, 1.
  write_file(dir / "empty.node", "0 2 0 0\n");
  write_file(dir / "empty.ele", "0 3 0\n");
  base = 7;
  CHECK(read_mesh(dir / "empty", &base).triangles.empty());
  CHECK(base == 1);
  CHECK(read_mesh(dir / "zero").vertices.size() == 3);  // the out-parameter is optional
}

TEST_CASE("writers number from 1 and use the shortest round-trip text", "[io][write]") {
  CHECK(node_text({{0.1, -0.0}, {1e300, 5e-324}}) == "2 2 0 0\n1 0.1 -0\n2 1e+300 5e-324\n");
  Input input;
  input.points = square;
  input.segments = {{0, 1}, {3, 2}};
  input.holes = {{0.5, 0.25}};
  CHECK(poly_text(input) ==
        "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n2 0\n1 1 2\n2 4 3\n1\n1 0.5 0.25\n");
  CHECK(ele_text({{0, 1, 2}, {0, 2, 3}}) == "2 3 0\n1 1 2 3\n2 1 3 4\n");
  CHECK(segments_poly_text({{0, 2}}) == "0 2 0 0\n1 0\n1 1 3\n0\n");
  CHECK(ele_text({}) == "0 3 0\n");
  CHECK(node_text({}) == "0 2 0 0\n");
}

TEST_CASE("writer output reads back", "[io][write]") {
  Input input;
  input.points = square;
  input.segments = {{0, 1}, {3, 2}};
  input.holes = {{0.5, 0.25}};
  const Input back = parse_poly_text(poly_text(input), "p.poly");
  CHECK(back.points == input.points);
  CHECK(back.segments == input.segments);
  CHECK(back.holes == input.holes);
  const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}};
  CHECK(parse_ele_text(ele_text(triangles), "t.ele", 4, 1) == triangles);
  CHECK(parse_poly_text(segments_poly_text(input.segments), "s.poly", &input).segments ==
        input.segments);
}

TEST_CASE("write_input and write_mesh", "[io][write][files]") {
  TempDir dir;
  Input input;
  input.points = square;
  write_input(dir / "p.node", input);
  CHECK(read_input(dir / "p.node").points == square);
  input.segments = {{0, 2}};
  input.holes = {{0.5, 0.5}};
  write_input(dir / "p.poly", input);
  const Input poly = read_input(dir / "p.poly");
  CHECK(poly.segments == input.segments);
  CHECK(poly.holes == input.holes);
  require_error([&] { write_input(dir / "q.node", input); }, 0,
                "a .node cannot hold segments or holes; write a .poly");
  require_error([&] { write_input(dir / "q.json", input); }, 0,
                "cannot write extension '.json'; supported: .node, .poly");
  require_error_containing([&] { write_input(dir / "no" / "such" / "dir.node", Input{}); }, 0,
                           "cannot be written");

  Mesh mesh{square, {{0, 1, 2}, {0, 2, 3}}, {{0, 2}}};
  write_mesh(dir / "m", mesh);
  CHECK(std::filesystem::exists(dir / "m.poly"));
  Mesh back = read_mesh(dir / "m");
  CHECK(back.vertices == mesh.vertices);
  CHECK(back.triangles == mesh.triangles);
  CHECK(back.segments == mesh.segments);
  // Without segments there is no .poly, and a stale one is removed.
  mesh.segments.clear();
  write_mesh(dir / "m", mesh);
  CHECK_FALSE(std::filesystem::exists(dir / "m.poly"));
  CHECK(read_mesh(dir / "m").segments.empty());
  require_error_containing([&] { write_mesh(dir / "no" / "m", mesh); }, 0, "cannot be written");
}

TEST_CASE("read-write-read keeps awkward coordinates bit for bit", "[io][roundtrip]") {
  const std::vector<Point> points = awkward_points();
  const Input first = parse_node_text(node_text(points), "first.node");
  require_same_bits(first.points, points);
  CHECK(std::signbit(first.points[8].x));  // -0.0 keeps its sign

  TempDir dir;
  write_input(dir / "a.node", first);
  const Input second = read_input(dir / "a.node");
  require_same_bits(second.points, points);

  Input pslg;
  pslg.points = points;
  pslg.holes = points;
  pslg.segments = {{0, 1}};
  write_input(dir / "a.poly", pslg);
  const Input third = read_input(dir / "a.poly");
  require_same_bits(third.points, points);
  require_same_bits(third.holes, points);

  write_mesh(dir / "m", Mesh{points, {{0, 1, 2}}, {{1, 2}}});
  require_same_bits(read_mesh(dir / "m").vertices, points);
}

TEST_CASE("read-write-read keeps 10000 random finite doubles bit for bit", "[io][roundtrip]") {
  const std::vector<Point> points = random_finite_points(10000);  // 20000 coordinates
  TempDir dir;
  Input input;
  input.points = points;
  write_input(dir / "r.node", input);
  const Input first = read_input(dir / "r.node");
  require_same_bits(first.points, points);
  write_input(dir / "s.node", first);
  require_same_bits(read_input(dir / "s.node").points, points);
  // Every writer goes through format_double, and every reader through the same number parser.
  write_mesh(dir / "m", Mesh{points, {}, {}});
  require_same_bits(read_mesh(dir / "m").vertices, points);
}
