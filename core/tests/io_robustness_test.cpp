// Every reader, on any bytes, returns a value or throws InputError: never another exception, a
// crash or a huge allocation. A deterministic stand-in for the fuzz targets (run it under
// CIRCUMSPECT_SANITIZE to catch undefined behaviour too).

#include <cmath>

#include "core/io.h"
#include "core/tests/test_support.h"

using namespace circumspect;
using namespace std::string_literals;

namespace {

const std::vector<std::string> seeds = {
    "4 2 1 1\n1 0 0 7 1\n2 1 0 -3 0\n3 1 1 2 1\n4 0 1 0 0\n",
    "4 2 0 1\n1 0 0 1\n2 1 0 1\n3 1 1 1\n4 0 1 1\n4 1\n1 1 2 5\n2 2 3 5\n3 3 4 0\n4 4 1 5\n"
    "1\n1 0.5 0.5\n1\n1 0.25 0.25 7 0.01\n",
    "0 2 0 0\n2 0\n1 1 3\n2 2 4\n1\n1 0.5 0.5\n",
    "2 3 0\n1 1 2 3\n2 1 3 4\n",
    "OFF\n# c\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n",
    "{\"points\":[[0,0],[1,0],[1,1],[0,1]],\"segments\":[[0,1],[2,3]],\"holes\":[[0.5,0.5]]}",
    "[[0x1.8p3,-0],[1e-300,+5e-324]]",
};

// Bytes a mutation inserts: structure characters of every format, signs, digits and junk.
const std::string alphabet = "0123456789 \n\r\t#.,:[]{}\"+-eEpPxXnaif\x00\xff\x01"s;

std::string mutate(std::string text, std::mt19937_64& random) {
  const int edits = 1 + static_cast<int>(random() % 4);
  for (int k = 0; k < edits; ++k) {
    const std::size_t at = text.empty() ? 0 : random() % text.size();
    switch (random() % 5) {
      case 0:
        if (!text.empty()) text.erase(at, 1 + random() % 3);
        break;
      case 1:
        text.insert(at, 1, alphabet[random() % alphabet.size()]);
        break;
      case 2:
        if (!text.empty()) text[at] = alphabet[random() % alphabet.size()];
        break;
      case 3:
        text.insert(at, std::to_string(random() % 2 ? random() : random() % 10));
        break;
      case 4:
        text.resize(at);
        break;  // truncate
    }
  }
  return text;
}

// A value a reader returned must still be what the readers promise: finite coordinates and
// segments that index the points.
void check_promises(const Input& input) {
  for (const Point& p : input.points) REQUIRE((std::isfinite(p.x) && std::isfinite(p.y)));
  for (const Point& p : input.holes) REQUIRE((std::isfinite(p.x) && std::isfinite(p.y)));
  for (const Segment& s : input.segments) {
    REQUIRE(s[0] < input.points.size());
    REQUIRE(s[1] < input.points.size());
  }
}

template <class Read>
void survive(Read&& read) {
  try {
    read();
  } catch (const InputError& error) {
    REQUIRE_FALSE(error.reason().empty());
  }
}

}  // namespace

TEST_CASE("readers survive mutated input", "[io][robustness]") {
  std::mt19937_64 random(7);
  Input sibling;
  sibling.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int iteration = 0; iteration < 20000; ++iteration) {
    const std::string text = mutate(seeds[random() % seeds.size()], random);
    INFO("input: " << text);
    survive([&] { check_promises(parse_node_text(text, "f.node")); });
    survive([&] { check_promises(parse_poly_text(text, "f.poly", &sibling)); });
    survive([&] { check_promises(parse_poly_text(text, "f.poly")); });
    survive([&] { check_promises(parse_off_text(text, "f.off")); });
    survive([&] { check_promises(parse_json_text(text, "f.json")); });
    survive([&] {
      for (const Triangle& t : parse_ele_text(text, "f.ele", 4, 1)) {
        REQUIRE((t[0] < 4 && t[1] < 4 && t[2] < 4));
      }
    });
  }
}
