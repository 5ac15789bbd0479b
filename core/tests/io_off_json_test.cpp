// OFF and JSON readers (core/io_off.cpp, core/io_json.cpp).

#include <limits>

#include "core/io.h"
#include "core/tests/test_support.h"

using namespace circumspect;
using namespace std::string_literals;
using circumspect::test::bits;
using circumspect::test::require_error;

namespace {

void off_error(std::string_view text, std::size_t line, std::string_view reason) {
  require_error([&] { parse_off_text(text, "t.off"); }, line, reason);
}
void json_error(std::string_view text, std::size_t line, std::string_view reason) {
  require_error([&] { parse_json_text(text, "t.json"); }, line, reason);
}
Input json(std::string_view text) { return parse_json_text(text, "t.json"); }

const std::vector<Point> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

}  // namespace

// --- OFF ---------------------------------------------------------------------------------------

TEST_CASE("OFF: vertices read, z and faces ignored", "[off]") {
  const Input input = parse_off_text(
      "OFF\n# a square\n4 2 0\n0 0 0\n1 0 0.5\n1 1 -7\n\n0 1   # no z\n3 0 1 2\n3 0 2 3\n",
      "t.off");
  CHECK(input.points == square);
  CHECK(input.segments.empty());
}

TEST_CASE("OFF: counts on the header line, two counts, CRLF, hex", "[off][crlf][hex]") {
  CHECK(parse_off_text("OFF 4 0 0\n0 0\n1 0\n1 1\n0 1\n", "t.off").points == square);
  CHECK(parse_off_text("OFF\r\n4 0\r\n0 0\r\n1 0\r\n1 1\r\n0 1\r\n", "t.off").points == square);
  const Input hex = parse_off_text("OFF\n1 0 0\n0x1.8p3 -0x1p-2 +0\n", "t.off");
  CHECK(hex.points == std::vector<Point>{{12, -0.25}});
  CHECK(parse_off_text("OFF\n0 0 0\n", "t.off").points.empty());
}

TEST_CASE("OFF: rejected", "[off][error]") {
  off_error("", 0, "empty file");
  off_error("# only\n", 0, "empty file (only comments and blank lines)");
  off_error("PLY\n1 0 0\n0 0\n", 1, "expected 'OFF' header, found 'PLY'");
  off_error("OFF\n", 1, "file ended before 'nv nf ne'");
  off_error("OFF\n4\n", 2, "expected 'nv nf ne' (2 or 3 counts), found 1 fields");
  off_error("OFF\n1 0 0 0\n0 0\n", 2, "expected 'nv nf ne' (2 or 3 counts), found 4 fields");
  off_error("OFF\n-1 0 0\n", 2, "negative vertex count -1");
  off_error("OFF\n1 -2 0\n0 0\n", 2, "negative face or edge count");
  off_error("OFF\n1.5 0 0\n0 0\n", 2, "vertex count: expected an integer, found '1.5'");
  off_error("OFF\n1000000000000 0 0\n0 0\n", 2,
            "header claims 1000000000000 vertices; the file can hold at most 2");
  off_error("OFF\n2 0 0\n0 0\n1 nan\n", 4, "vertex 1: non-finite coordinate 'nan'");
  off_error("OFF\n1 0 0\n0 0 inf\n", 3, "vertex 0: non-finite coordinate 'inf'");
  off_error("OFF\n1 0 0\n0 # one coordinate\n", 3, "vertex 0: expected 2 coordinates, found 1");
  off_error("OFF\n1 0 0\n0 0 0 0\n", 3, "vertex 0: expected 2 or 3 coordinates, found 4");
  off_error("OFF\n3 0 0\n0.0 0.0\n1.0 0.0\n", 4, "file ended after 2 of 3 vertices");
  off_error("OFF\n1 0 0\n0 \x00 0\n"s, 3, "unexpected character 0x00");
}

// --- JSON --------------------------------------------------------------------------------------

TEST_CASE("JSON: object with points, segments and holes", "[json]") {
  const Input input = json(
      "{\n  \"points\": [[0, 0], [1, 0], [1, 1], [0, 1]],\n"
      "  \"segments\": [[0, 1], [1, 2], [2, 3], [3, 0]],\n"
      "  \"holes\": [[0.5, 0.5]]\n}\n");
  CHECK(input.points == square);
  CHECK(input.segments == std::vector<Segment>{{0, 1}, {1, 2}, {2, 3}, {3, 0}});
  CHECK(input.holes == std::vector<Point>{{0.5, 0.5}});
}

TEST_CASE("JSON: bare array, optional keys, any order, CRLF", "[json][crlf]") {
  CHECK(json("[[0,0],[1,0],[1,1],[0,1]]").points == square);
  CHECK(json("[]").points.empty());
  CHECK(json(" [ ] ").points.empty());
  CHECK(json("{\"points\":[]}").points.empty());
  const Input input = json("{\"segments\":[[1,0]],\r\n\"points\":[[0,0],[1,0]]}\r\n");
  CHECK(input.segments == std::vector<Segment>{{1, 0}});
  CHECK(input.points.size() == 2);
}

TEST_CASE("JSON: numbers as elsewhere: exponents, hex, '+', -0", "[json][hex]") {
  const Input input = json("[[1e-300, -0.0], [0x1.8p3, +2], [1.7976931348623157e308, 5e-324]]");
  REQUIRE(input.points.size() == 3);
  CHECK(input.points[0].x == 1e-300);
  CHECK(bits(input.points[0].y) == bits(-0.0));
  CHECK(input.points[1] == Point{12, 2});
  CHECK(input.points[2].x == std::numeric_limits<double>::max());
  CHECK(input.points[2].y == std::numeric_limits<double>::denorm_min());
}

TEST_CASE("JSON: non-finite and malformed points", "[json][error]") {
  json_error("[[0,0],\n[NaN, 1]]", 2, "point 1: non-finite coordinate 'NaN'");
  json_error("[[0,0],\n\n[1, -Infinity]]", 3, "point 1: non-finite coordinate '-Infinity'");
  json_error("[[1e400, 0]]", 1, "point 0: non-finite coordinate '1e400' (out of range)");
  json_error("[[0, 0, 0]]", 1, "point 0: expected 2 coordinates, found 3");
  json_error("[[0]]", 1, "point 0: expected 2 coordinates, found 1");
  json_error("[[]]", 1, "point 0: expected 2 coordinates, found 0");
  json_error("[[true, 0]]", 1, "point 0: not a number 'true'");
  json_error("[[\"1\", 0]]", 1, "expected a number, found '\"'");
  json_error("{\"points\":[[0,0]],\"holes\":[[0,null]]}", 1, "hole 0: not a number 'null'");
}

TEST_CASE("JSON: segments", "[json][error]") {
  json_error("{\"points\":[[0,0],[1,0]],\n\"segments\":[[0,1],\n[1,2]]}", 3,
             "segment 1: vertex index 2 out of range [0, 1]");
  json_error("{\"segments\":[[0,-1]]}", 1, "missing \"points\"");
  json_error("{\"segments\":[[0,1]],\"points\":[]}", 1,
             "segment 0: vertex index 0 out of range (there are no points)");
  json_error("{\"points\":[[0,0],[1,0]],\"segments\":[[0,-1]]}", 1,
             "segment 0: vertex index -1 out of range [0, 1]");
  json_error("{\"points\":[[0,0],[1,0]],\"segments\":[[0,1.0]]}", 1,
             "segment 0: expected an integer vertex index, found '1.0'");
  json_error("{\"points\":[[0,0],[1,0]],\"segments\":[[0,1,1]]}", 1,
             "segment 0: expected 2 vertex indices, found 3");
}

TEST_CASE("JSON: syntax errors carry the line of the offending token", "[json][error]") {
  json_error("[[1,2]\n [3,4]]", 2, "expected ',' or ']' after a point, found '['");
  json_error("[[1,2],\n", 1, "expected '[' before point 1, found end of file");
  json_error("[[1,2],\n\n", 2, "expected '[' before point 1, found end of file");
  json_error("[[1 2]]", 1, "expected ',' or ']' after a coordinate, found '2'");
  json_error("{\n\"points\": [[0,0]]\n\"holes\": []}", 3,
             "expected ',' or '}' after a member, found '\"'");
  json_error("{\"points\" [[0,0]]}", 1, "expected ':' after a key, found '['");
  json_error("{points: []}", 1, "expected '\"' before a key, found 'p'");
  json_error("{\"points\": [], \"colour\": 1}", 1,
             "unknown key 'colour'; expected points, segments or holes");
  json_error("{\"points\": [],\n \"points\": []}", 2, "duplicate key 'points'");
  json_error("{\"points\": [], \"hol", 1, "unterminated string");
  json_error("{}", 1, "missing \"points\"");
  json_error("[] []", 1, "unexpected content after the JSON value: '['");
  json_error("\n\nnull", 3, "expected '{' or '[' at the start, found 'n'");
  json_error("", 0, "empty file");
  json_error(" \r\n\t", 0, "empty file (only whitespace)");
}

TEST_CASE("JSON: binary junk", "[json][error]") {
  json_error("[[0,\x00 0]]"s, 1, "unexpected character 0x00");
  json_error("\n[\xff]", 2, "unexpected character 0xff");
  json_error("{\"po\x01ints\": []}", 1, "unexpected character 0x01");
}
