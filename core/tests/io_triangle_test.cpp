// Triangle's .node, .poly and .ele readers (core/io_triangle.cpp): what they accept, and the line
// and reason of every rejection.

#include <chrono>
#include <limits>

#include "core/detail/triangle_format.h"
#include "core/io.h"
#include "core/tests/test_support.h"

using namespace circumspect;
using namespace std::string_literals;
using circumspect::test::bits;
using circumspect::test::require_error;

namespace {

Input node(std::string_view text) { return parse_node_text(text, "t.node"); }
Input poly(std::string_view text, const Input* sibling = nullptr) {
  return parse_poly_text(text, "t.poly", sibling);
}

void node_error(std::string_view text, std::size_t line, std::string_view reason) {
  require_error([&] { node(text); }, line, reason);
}
void poly_error(std::string_view text, std::size_t line, std::string_view reason) {
  require_error([&] { poly(text); }, line, reason);
}
void ele_error(std::string_view text, std::size_t line, std::string_view reason,
               std::size_t vertex_count = 4, unsigned base = 1) {
  require_error([&] { parse_ele_text(text, "t.ele", vertex_count, base); }, line, reason);
}

const std::vector<Point> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

}  // namespace

// --- .node: accepted ---------------------------------------------------------------------------

TEST_CASE(".node: 1-based with comments, blank lines, attributes and markers", "[triangle][node]") {
  const Input input = node(
      "# a square\n"
      "\n"
      "4 2 1 1   # count dim attributes markers\n"
      "1 0 0 7.5 1\n"
      "   # indented comment\n"
      "2\t1 0 -3 0\n"
      "3 1 1 0x1p3 1 # trailing comment\n"
      "4 0 1\n");  // attributes and marker may be missing
  CHECK(input.points == square);
  CHECK(input.segments.empty());
  CHECK(input.holes.empty());
}

TEST_CASE(".node: 0-based, and the first index decides the base", "[triangle][node]") {
  CHECK(node("4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n").points == square);
  CHECK(detail::parse_node("2 2 0 0\n0 0 0\n1 1 0\n", "t.node").base == 0u);
  CHECK(detail::parse_node("2 2 0 0\n1 0 0\n2 1 0\n", "t.node").base == 1u);
}

TEST_CASE(".node: header with defaults, zero vertices, no final newline", "[triangle][node]") {
  CHECK(node("2\n1 0 0\n2 1 0").points.size() == 2);
  CHECK(node("2 2\n1 0 0\n2 1 0\n").points.size() == 2);
  CHECK(node("0 2 0 0\n").points.empty());
  CHECK(node("0").points.empty());
}

TEST_CASE(".node: CRLF line ends", "[triangle][node][crlf]") {
  const Input input = node("# crlf\r\n4 2 0 1\r\n1 0 0 1\r\n2 1 0 1\r\n3 1 1 0\r\n\r\n4 0 1 0\r\n");
  CHECK(input.points == square);
}

TEST_CASE(".node: hex floats, signs and exponents", "[triangle][node][hex]") {
  const Input input = node("3 2 0 0\n1 0x1.8p3 -0x1p-1074\n2 +1.5 -0\n3 1e-300 +0X1P+2\n");
  REQUIRE(input.points.size() == 3);
  CHECK(input.points[0].x == 12.0);
  CHECK(input.points[0].y == -std::numeric_limits<double>::denorm_min());
  CHECK(input.points[1].x == 1.5);
  CHECK(bits(input.points[1].y) == bits(-0.0));
  CHECK(input.points[2].x == 1e-300);
  CHECK(input.points[2].y == 4.0);
}

TEST_CASE(".node: binary bytes inside comments are ignored", "[triangle][node]") {
  CHECK(node("1 2 0 0 #\x00\xff\x01\n1 0 0\n"s).points.size() == 1);
}

// --- .node: rejected ---------------------------------------------------------------------------

TEST_CASE(".node: NaN and infinite coordinates", "[triangle][node][error]") {
  node_error("3 2 0 0\n1 0 0\n2 nan 1\n3 1 1\n", 3, "vertex 2: non-finite coordinate 'nan'");
  node_error("2 2 0 0\n1 0 0\n2 1 -inf\n", 3, "vertex 2: non-finite coordinate '-inf'");
  node_error("2 2 0 0\n1 0 0\n2 1 Infinity\n", 3, "vertex 2: non-finite coordinate 'Infinity'");
  node_error("1 2 0 0\n1 1e400 0\n", 2, "vertex 1: non-finite coordinate '1e400' (out of range)");
  node_error("1 2 0 0\n1 0 1e-400\n", 2,
             "vertex 1: coordinate '1e-400' out of range (too small for a double)");
}

TEST_CASE(".node: missing and extra fields", "[triangle][node][error]") {
  // Records are padded with comments: the header's count must fit the bytes that follow.
  node_error("2 2 0 0\n1 0 0\n2 5 # y is missing\n", 3,
             "vertex 2: expected 2 coordinates, found 1");
  node_error("1 2 0 0\n1 # no coordinates\n", 2, "vertex 1: expected 2 coordinates, found 0");
  node_error("1 2 0 0\n1 0 0 7\n", 2, "vertex 1: expected 3 fields, found 4");
  node_error("1 2 1 1\n1 0 0 5 1 9\n", 2, "vertex 1: expected 5 fields, found 6");
  node_error("1 2 0 0\n1 0 0 junk\n", 2, "vertex 1: expected 3 fields, found 4");
  node_error("1 2 1 0\n1 0 0 zz\n", 2, "vertex 1: not a number 'zz'");
  node_error("1 2 0 0\n1 abc 0\n", 2, "vertex 1: not a number 'abc'");
  node_error("1 2 0 0 0\n1 0 0\n", 1, "vertex header: expected at most 4 fields, found 5");
}

TEST_CASE(".node: a count larger than the file can hold fails fast", "[triangle][node][error]") {
  const std::string header = "1000000000000 2 0 0\n";
  std::string text = header;
  for (int k = 1; text.size() < 1024; ++k) text += std::to_string(k) + " 0.5 0.25\n";
  const std::size_t room = (text.size() - header.size() + 1) / 2;
  const auto start = std::chrono::steady_clock::now();
  node_error(
      text, 1,
      "header claims 1000000000000 vertices; the file can hold at most " + std::to_string(room));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(1));
  node_error("4 2 0 0\n1 0 0\n", 1, "header claims 4 vertices; the file can hold at most 3");
  node_error("9223372036854775807\n", 1,
             "header claims 9223372036854775807 vertices; the file can hold at most 0");
}

TEST_CASE(".node: negative, non-integer and out-of-range counts", "[triangle][node][error]") {
  node_error("-3 2 0 0\n", 1, "negative vertex count -3");
  node_error("2.5 2 0 0\n", 1, "vertex count: expected an integer, found '2.5'");
  node_error("1e3 2 0 0\n", 1, "vertex count: expected an integer, found '1e3'");
  node_error("99999999999999999999 2 0 0\n", 1, "vertex count '99999999999999999999' out of range");
  node_error("1 2 -1 0\n1 0 0\n", 1, "negative attribute count -1");
  node_error("1 2 x 0\n1 0 0\n", 1, "attribute count: expected an integer, found 'x'");
  node_error("1 2 0 2\n1 0 0\n", 1, "boundary marker count must be 0 or 1, found 2");
}

TEST_CASE(".node: dimension other than 2", "[triangle][node][error]") {
  node_error("1 3 0 0\n1 0 0 0\n", 1, "dimension must be 2, found 3");
  node_error("1 1 0 0\n1 0.5\n", 1, "dimension must be 2, found 1");
  node_error("1 2.0 0 0\n1 0 0\n", 1, "dimension: expected an integer, found '2.0'");
}

TEST_CASE(".node: index numbering", "[triangle][node][error]") {
  node_error("3 2 0 0\n1 0 0\n2 1 0\n2 1 1\n", 4, "duplicate vertex index 2 (first at line 3)");
  node_error("3 2 0 0\n0 0 0\n# gap\n1 1 0\n0 1 1\n", 5,
             "duplicate vertex index 0 (first at line 2)");
  node_error("3 2 0 0\n1 0 0\n2 1 0\n5 1 1\n", 4, "vertex index gap: expected 3, found 5");
  node_error("2 2 0 0\n5 0 0\n6 1 0\n", 2, "first vertex index must be 0 or 1, found 5");
  node_error("2 2 0 0\n-1 0 0\n0 1 0\n", 2, "first vertex index must be 0 or 1, found -1");
  node_error("3 2 0 0\n1 0 0\n2 1 0\n0 1 1\n", 4, "vertex index 0 out of sequence: expected 3");
  node_error("1 2 0 0\n1.0 0 0\n", 2, "vertex index: expected an integer, found '1.0'");
}

TEST_CASE(".node: truncated files report the line where the file ended",
          "[triangle][node][error]") {
  node_error("3 2 0 0\n1 0.0 0.0\n2 1.0 0.0\n", 3, "file ended after 2 of 3 vertices");
  node_error("3 2 0 0\n1 0.0 0.0\n2 1.0 0.0", 3, "file ended after 2 of 3 vertices");
  node_error("3 2 0 0\n1 0 0\n2 1 0\n# the end\n\n", 5, "file ended after 2 of 3 vertices");
  node_error("3 2 0 0\n1 0 0\n2 1 0\n", 3, "file ended after 2 of 3 vertices");
  // Too short to hold the records at all: caught by the header, before reading on.
  node_error("9 2 0 0\n1 0 0\n2 1 0\n", 1, "header claims 9 vertices; the file can hold at most 6");
  node_error("1 2 0 0\n", 1, "header claims 1 vertex; the file can hold at most 0");
}

TEST_CASE(".node: more records than declared", "[triangle][node][error]") {
  node_error("1 2 0 0\n1 0 0\n2 1 1\n", 3,
             "unexpected content after the last vertex (the header declares 1)");
}

TEST_CASE(".node: binary junk", "[triangle][node][error]") {
  node_error("2 2 0 0\n1 0 0\n2 \x00\x01 0\n"s, 3, "unexpected character 0x00");
  node_error("2 2 0 0\n1 0 0\n\xff\xfe\xfd\xfc\xfb\n", 3, "unexpected character 0xff");
  node_error(
      "\x7f"
      "ELF\x02\x01\x01",
      1, "unexpected character 0x7f");
  node_error("1 2 0 0\n1 0\x1b 0\n", 2, "unexpected character 0x1b");
  node_error("1 2 0 0\n1 0 \xc3\xa9\n", 2, "unexpected character 0xc3");
}

TEST_CASE(".node: empty files", "[triangle][node][error]") {
  node_error("", 0, "empty file");
  node_error("# nothing\n\n   \n", 0, "empty file (only comments and blank lines)");
  node_error("\r\n", 0, "empty file (only comments and blank lines)");
}

// --- .poly -------------------------------------------------------------------------------------

TEST_CASE(".poly: vertices, segments with markers, holes, regions", "[triangle][poly]") {
  const Input input = poly(
      "4 2 0 1\n1 0 0 1\n2 1 0 1\n3 1 1 1\n4 0 1 1\n"
      "4 1  # segments with markers\n1 1 2 5\n2 2 3 5\n3 3 4\n4 4 1 5\n"
      "1\n1 0.5 0.5\n"
      "1\n1 0.25 0.25 7 0.01\n");
  CHECK(input.points == square);
  CHECK(input.segments == std::vector<Segment>{{0, 1}, {1, 2}, {2, 3}, {3, 0}});
  CHECK(input.holes == std::vector<Point>{{0.5, 0.5}});
}

TEST_CASE(".poly: 0-based, regions optional, CRLF", "[triangle][poly][crlf]") {
  const Input input =
      poly("4 2 0 0\r\n0 0 0\r\n1 1 0\r\n2 1 1\r\n3 0 1\r\n2 0\r\n0 0 2\r\n1 1 3\r\n0\r\n");
  CHECK(input.points == square);
  CHECK(input.segments == std::vector<Segment>{{0, 2}, {1, 3}});
  CHECK(input.holes.empty());
}

TEST_CASE(".poly: zero vertices take the sibling's", "[triangle][poly]") {
  Input sibling;
  sibling.points = square;
  const Input one_based = poly("0 2 0 0\n1 0\n1 1 3\n0\n", &sibling);
  CHECK(one_based.points == square);
  CHECK(one_based.segments == std::vector<Segment>{{0, 2}});
  // Without a known base, the first segment number decides it.
  CHECK(poly("0 2 0 0\n1 0\n0 0 3\n0\n", &sibling).segments == std::vector<Segment>{{0, 3}});
  // With the sibling's base known (as read_input knows it), that base rules.
  const detail::SiblingNode zero_based{&square, 0u};
  CHECK(detail::parse_poly("0 2 0 0\n1 0\n1 0 3\n0\n", "t.poly", &zero_based).input.segments ==
        std::vector<Segment>{{0, 3}});
  require_error([&] { detail::parse_poly("0 2 0 0\n1 0\n1 1 4\n0\n", "t.poly", &zero_based); }, 3,
                "segment 1: vertex index 4 out of range [0, 3]");
  poly_error("# no points\n0 2 0 0\n0 0\n0\n", 2,
             "the .poly has no vertices and no sibling .node was given");
  CHECK(detail::poly_needs_sibling("# c\n0 2 0 0\n0 0\n0\n", "t.poly") ==
        std::optional<std::size_t>(2));
  CHECK(detail::poly_needs_sibling("1 2 0 0\n1 0 0\n0 0\n0\n", "t.poly") == std::nullopt);
}

TEST_CASE(".poly: segment indices out of range", "[triangle][poly][error]") {
  const std::string vertices = "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n";
  poly_error(vertices + "2 0\n1 1 2\n2 3 9\n0\n", 8,
             "segment 2: vertex index 9 out of range [1, 4]");
  poly_error(vertices + "1 0\n1 0 2\n0\n", 7, "segment 1: vertex index 0 out of range [1, 4]");
  poly_error(vertices + "1 0\n1 -1 2\n0\n", 7, "segment 1: vertex index -1 out of range [1, 4]");
  poly_error(vertices + "1 0\n1 1 2.0\n0\n", 7,
             "segment 1: expected an integer vertex index, found '2.0'");
  Input empty;
  require_error([&] { poly("0 2 0 0\n1 0\n1 1 2\n0\n", &empty); }, 3,
                "segment 1: vertex index 1 out of range (there are no vertices)");
}

TEST_CASE(".poly: malformed sections", "[triangle][poly][error]") {
  const std::string vertices = "2 2 0 0\n1 0 0\n2 1 0\n";
  poly_error(vertices, 3, "file ended before the segments section");
  poly_error(vertices + "1 0\n1 1 2\n# no holes\n", 6, "file ended before the holes section");
  poly_error(vertices + "2 0\n1 1 2 # one of two\n", 5, "file ended after 1 of 2 segments");
  poly_error(vertices + "1 0\n1 1\n0\n", 5, "segment 1: expected 2 vertex indices, found 1");
  poly_error(vertices + "1 0\n1 1 2 3\n0\n", 5, "segment 1: expected 3 fields, found 4");
  poly_error(vertices + "1 1\n1 1 2 3 4\n0\n", 5, "segment 1: expected 4 fields, found 5");
  poly_error(vertices + "1 1\n1 1 2 x\n0\n", 5, "segment 1: not a number 'x'");
  poly_error(vertices + "2 0\n1 1 2\n1 2 1\n0\n", 6, "duplicate segment index 1 (first at line 5)");
  poly_error(vertices + "-1 0\n0\n", 4, "negative segment count -1");
  poly_error(vertices + "1 0 0\n1 1 2\n0\n", 4,
             "segment header: expected at most 2 fields, found 3");
  poly_error(vertices + "0\n5000\n", 5, "header claims 5000 holes; the file can hold at most 0");
  poly_error(vertices + "0\n1\n1 nan 0\n", 6, "hole 1: non-finite coordinate 'nan'");
  poly_error(vertices + "0\n1\n1 0.5\n", 6, "hole 1: expected 2 coordinates, found 1");
  poly_error(vertices + "0\n1\n1 0.5 0.5 1\n", 6, "hole 1: expected 3 fields, found 4");
  poly_error(vertices + "0\n1 1\n", 5, "hole header: expected at most 1 field, found 2");
  poly_error(vertices + "0\n0\n1\n1 0.5 0.5\n", 7, "region 1: expected 4 or 5 fields, found 3");
  poly_error(vertices + "0\n0\n1\n1 inf 0 1\n", 7, "region 1: non-finite coordinate 'inf'");
  poly_error(vertices + "0\n0\n0\n7\n", 7, "unexpected content after the regions section");
}

// --- .ele --------------------------------------------------------------------------------------

TEST_CASE(".ele: triangles in the .node's base", "[triangle][ele]") {
  const std::vector<Triangle> expected = {{0, 1, 2}, {0, 2, 3}};
  CHECK(parse_ele_text("2 3 0\n1 1 2 3\n2 1 3 4\n", "t.ele", 4, 1) == expected);
  CHECK(parse_ele_text("2 3 0\n0 0 1 2\n1 0 2 3\n", "t.ele", 4, 0) == expected);
  // The .ele's own numbering may start at 0 or 1 independently of the vertex base.
  CHECK(parse_ele_text("2\n0 1 2 3\n1 1 3 4\n", "t.ele", 4, 1) == expected);
  CHECK(parse_ele_text("# c\r\n2 3 1\r\n1 1 2 3 0.5\r\n2 1 3 4\r\n", "t.ele", 4, 1) == expected);
  CHECK(parse_ele_text("0 3 0\n", "t.ele", 0, 1).empty());
}

TEST_CASE(".ele: six nodes per triangle keep the first three corners", "[triangle][ele]") {
  const auto triangles = parse_ele_text("1 6 0\n1 1 2 3 4 5 6\n", "t.ele", 6, 1);
  CHECK(triangles == std::vector<Triangle>{{0, 1, 2}});
  ele_error("1 6 0\n1 1 2 3 4 5 7\n", 2, "triangle 1: vertex index 7 out of range [1, 6]", 6);
  ele_error("1 6 0\n1 1 2 3 # 3 more\n", 2, "triangle 1: expected 6 vertex indices, found 3", 6);
}

TEST_CASE(".ele: rejected", "[triangle][ele][error]") {
  ele_error("2 3 0\n1 1 2 3\n2 1 3 9\n", 3, "triangle 2: vertex index 9 out of range [1, 4]");
  ele_error("1 3 0\n0 0 1 4\n", 2, "triangle 0: vertex index 4 out of range [0, 3]", 4, 0);
  ele_error("1 3 0\n1 0 1 2\n", 2, "triangle 1: vertex index 0 out of range [1, 4]");
  ele_error("1 3 0\n1 1 2 3\n", 2,
            "triangle 1: vertex index 1 out of range (there are no vertices)", 0);
  ele_error("1 3 0\n1 1 2 1.5\n", 2, "triangle 1: expected an integer vertex index, found '1.5'");
  ele_error("1 4 0\n1 1 2 3 4\n", 1, "nodes per triangle must be 3 or 6, found 4");
  ele_error("1 3 0\n1 1 2 # one short\n", 2, "triangle 1: expected 3 vertex indices, found 2");
  ele_error("1 3 0\n1 1 2 3 4\n", 2, "triangle 1: expected 4 fields, found 5");
  ele_error("1 3 1\n1 1 2 3 z\n", 2, "triangle 1: not a number 'z'");
  ele_error("1 3 -2\n1 1 2 3\n", 1, "negative attribute count -2");
  ele_error("1 3 0 0\n1 1 2 3\n", 1, "triangle header: expected at most 3 fields, found 4");
  ele_error("3 3 0\n1 1 2 3\n2 1 3 4\n# the file ends here\n", 4,
            "file ended after 2 of 3 triangles");
  ele_error("1 3 0\n1 1 2 3\n2 1 3 4\n", 3,
            "unexpected content after the last triangle (the header declares 1)");
  ele_error("2 3 0\n1 1 2 3\n1 1 3 4\n", 3, "duplicate triangle index 1 (first at line 2)");
  ele_error("2 3 0\n1 1 2 3\n3 1 3 4\n", 3, "triangle index gap: expected 2, found 3");
  ele_error("-1 3 0\n", 1, "negative triangle count -1");
  ele_error("1000000000000 3 0\n1 1 2 3\n", 1,
            "header claims 1000000000000 triangles; the file can hold at most 4");
  ele_error("", 0, "empty file");
  ele_error("1 3 0\n1 1 2 \x01\n", 2, "unexpected character 0x01");
}
