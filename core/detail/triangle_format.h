#pragma once
// Triangle's .node/.poly readers with the index base exposed (private to core/): read_input and
// read_mesh need the .node's base to read the .poly or .ele that refers to it.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.h"

namespace circumspect::detail {

// Vertices and the number their file gave the first one (0 or 1; 1 when there are none).
struct NumberedPoints {
  std::vector<Point> points;
  unsigned base = 1;
};

// Where a zero-vertex .poly takes its vertices from. Without a known base, the .poly's own first
// segment number decides (it is then the first index in that file).
struct SiblingNode {
  const std::vector<Point>* points = nullptr;
  std::optional<unsigned> base;
};

struct PolyFile {
  Input input;                         // segments are 0-based indices into input.points
  unsigned base = 1;                   // the base the segment endpoints were written in
  bool inline_vertices = false;        // false: input.points are the sibling's
  std::size_t vertex_header_line = 0;  // where the vertex count was read
};

NumberedPoints parse_node(std::string_view text, const std::string& name);
PolyFile parse_poly(std::string_view text, const std::string& name, const SiblingNode* sibling);

// The line of the .poly's vertex header when it declares zero vertices (so the sibling .node is
// needed); nullopt otherwise, including when the count is unreadable (parse_poly reports that).
// Binary junk on the header line throws the InputError parse_poly would throw.
std::optional<std::size_t> poly_needs_sibling(std::string_view text, const std::string& name);

}  // namespace circumspect::detail
