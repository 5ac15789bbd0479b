#pragma once
// A picture of an input and (optionally) a mesh, as a standalone SVG document: points, triangles,
// input segments and holes, with chosen triangles, edges and vertices highlighted (a checker's
// violations, drawn by `circumspect render` and the campaign's HTML report).
//
// Drawing is the one place where coordinates are used inexactly, and only for the picture: a
// verdict never depends on it. Inputs whose points are a few ulps apart would draw as one dot, so
// the layout may instead place points by the rank of their coordinates (order kept, distances
// not); the picture's caption says which layout it used.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.h"

namespace circumspect {

struct SvgHighlight {
  std::vector<uint32_t> triangles;              // indices into mesh.triangles
  std::vector<uint32_t> vertices;               // indices into mesh.vertices (or input.points)
  std::vector<std::array<uint32_t, 2>> edges;   // vertex index pairs
  std::string label;                            // e.g. "delaunay: edge (3, 7) …"
};

enum class SvgLayout {
  automatic,  // exact coordinates, unless distinct points would be drawn within a pixel
  exact,      // coordinates as they are (scaled to fit)
  rank,       // x and y replaced by their rank among the distinct values
};

struct SvgOptions {
  std::string title;                // drawn at the top, and the document's <title>
  std::vector<std::string> notes;   // extra caption lines
  SvgLayout layout = SvgLayout::automatic;
  int width = 640;                  // pixels; the height follows the aspect ratio
  bool label_vertices = true;       // numbers beside points (only when there are few)
  unsigned index_base = 1;          // vertex labels in the user's numbering
};

// `mesh` may be null (input only). Indices out of range in a mesh or highlight are skipped, not
// fatal: broken meshes are exactly what gets drawn. Text is XML-escaped.
std::string render_svg(const Input& input, const Mesh* mesh,
                       const std::vector<SvgHighlight>& highlights, const SvgOptions& options);

// Text as XML character data or an attribute value: & < > " escaped, malformed UTF-8 replaced
// (U+FFFD), control characters (which XML 1.0 forbids even escaped) turned into spaces — except
// newlines and tabs when keep_newlines (for <pre> blocks and JUnit failure bodies).
std::string xml_escape(std::string_view text, bool keep_newlines = false);

}  // namespace circumspect
