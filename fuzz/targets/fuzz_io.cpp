// fuzz_io: any bytes → every reader returns an Input (or triangles) or throws InputError, never
// anything else; and whatever it read, written back and read again, is the same bit for bit.
//
// The first byte chooses the reader (node, poly, ele, off, json); the rest is the file's text.
#include <bit>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/io.h"
#include "fuzz/decode.h"

namespace {

using namespace circumspect;

bool same_bits(const std::vector<Point>& a, const std::vector<Point>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<uint64_t>(a[i].x) != std::bit_cast<uint64_t>(b[i].x) ||
        std::bit_cast<uint64_t>(a[i].y) != std::bit_cast<uint64_t>(b[i].y))
      return false;
  return true;
}

void check_round_trip(const Input& input) {
  for (const Point& p : input.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      fuzz::report_finding("a reader accepted a non-finite coordinate", input.points);
  Input again = parse_poly_text(poly_text(input), "round-trip.poly");
  if (!same_bits(input.points, again.points) || !same_bits(input.holes, again.holes) ||
      input.segments != again.segments)
    fuzz::report_finding("write then read changed the input", input.points);
}

void read_as(uint8_t format, std::string_view text) {
  switch (format % 5) {
    case 0: return check_round_trip(parse_node_text(text, "fuzz.node"));
    case 1: return check_round_trip(parse_poly_text(text, "fuzz.poly"));
    case 2: {
      // The vertex count and base come from the text's length, so both vary under mutation.
      auto triangles = parse_ele_text(text, "fuzz.ele", text.size() % 64, text.size() % 2);
      auto again = parse_ele_text(ele_text(triangles), "round-trip.ele", text.size() % 64, 1);
      if (again != triangles) fuzz::report_finding("ele write then read changed it", {});
      return;
    }
    case 3: return check_round_trip(parse_off_text(text, "fuzz.off"));
    default: return check_round_trip(parse_json_text(text, "fuzz.json"));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    read_as(data[0], text);
  } catch (const InputError& e) {
    // The typed error must say where: a file name and a reason, always.
    if (e.file().empty() || e.reason().empty())
      fuzz::report_finding(std::string("InputError without file or reason: ") + e.what(), {});
  } catch (const std::exception& e) {
    fuzz::report_finding(std::string("reader threw an untyped exception: ") + e.what(), {});
  }
  return 0;
}
