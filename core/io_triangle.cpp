// Readers for Triangle's .node, .poly and .ele files.
//
// Layout (https://www.cs.cmu.edu/~quake/triangle.html, "File formats"):
//   .node  <#vertices> [<dimension = 2> [<#attributes> [<#boundary markers: 0 or 1>]]]
//          then per vertex: <index> <x> <y> [attributes...] [marker]
//   .poly  a .node section (possibly with zero vertices), then
//          <#segments> [<#boundary markers>]  per segment: <index> <a> <b> [marker]
//          <#holes>                           per hole:    <index> <x> <y>
//          [<#regions>                        per region:  <index> <x> <y> <attribute> [<max
//          area>]]
//   .ele   <#triangles> [<nodes per triangle: 3 or 6> [<#attributes>]]
//          then per triangle: <index> <n1> <n2> <n3> [<three midpoint nodes>] [attributes...]
//
// Numbering: the first vertex index of a file (0 or 1) is the base of every vertex reference to
// it (segment endpoints, triangle corners). The records of each section are numbered
// consecutively from 0 or 1, decided by the section's first record, so a duplicate or a gap is an
// error. Trailing attributes and markers may be missing (Triangle reads them as zero) but a
// record may not have more fields than its header declares.

#include <algorithm>
#include <optional>

#include "core/detail/line_reader.h"
#include "core/detail/number.h"
#include "core/detail/triangle_format.h"
#include "core/io.h"

namespace circumspect {
namespace detail {
namespace {

std::string str(std::uint64_t n) { return std::to_string(n); }

// The record numbers of one section. Invariant: the k-th accepted record had number start + k,
// and lines_[k] is the line it was on (to point a duplicate at its original).
class IdSequence {
 public:
  explicit IdSequence(std::string_view noun) : noun_(noun) {}

  std::int64_t check(const LineReader& reader, std::size_t line, std::string_view token) {
    const std::int64_t id = read_integer(reader, line, token, noun_ + " index");
    if (!start_) {
      if (id != 0 && id != 1) {
        reader.fail(line, "first " + noun_ + " index must be 0 or 1, found " + std::to_string(id));
      }
      start_ = static_cast<unsigned>(id);
    }
    const std::int64_t expected = static_cast<std::int64_t>(*start_ + lines_.size());
    if (id < expected && id >= static_cast<std::int64_t>(*start_)) {
      reader.fail(line, "duplicate " + noun_ + " index " + std::to_string(id) + " (first at line " +
                            str(lines_[static_cast<std::size_t>(id - *start_)]) + ")");
    }
    if (id > expected) {
      reader.fail(line, noun_ + " index gap: expected " + std::to_string(expected) + ", found " +
                            std::to_string(id));
    }
    if (id != expected) {
      reader.fail(line, noun_ + " index " + std::to_string(id) + " out of sequence: expected " +
                            std::to_string(expected));
    }
    lines_.push_back(line);
    return id;
  }

  std::optional<unsigned> start() const { return start_; }

 private:
  std::string noun_;
  std::optional<unsigned> start_;
  std::vector<std::size_t> lines_;
};

// A reference to one of `count` vertices numbered from `base`, returned 0-based.
std::uint32_t read_vertex_reference(const LineReader& reader, std::size_t line,
                                    std::string_view token, const std::string& owner, unsigned base,
                                    std::size_t count) {
  std::int64_t index = 0;
  if (parse_integer(token, index) != IntegerStatus::ok) {
    reader.fail(line, owner + ": expected an integer vertex index, found " + quote_token(token));
  }
  // Triangle and Segment hold uint32 indices: no vertex beyond that is addressable.
  count = std::min<std::size_t>(count, std::size_t{UINT32_MAX} + 1);
  if (count == 0) {
    reader.fail(line, owner + ": vertex index " + std::to_string(index) +
                          " out of range (there are no vertices)");
  }
  if (index < static_cast<std::int64_t>(base) ||
      static_cast<std::uint64_t>(index) - base >= count) {
    reader.fail(line, owner + ": vertex index " + std::to_string(index) + " out of range [" +
                          str(base) + ", " + str(base + count - 1) + "]");
  }
  // In range: below count, which read_vertices keeps within uint32.
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(index) - base);
}

// Fields a record is read only to discard (attributes, markers) must still be numbers.
void skip_numbers(const LineReader& reader, std::size_t line, Fields& fields,
                  const std::string& owner) {
  while (!fields.empty()) {
    const std::string_view token = fields.next();
    if (!is_number(token)) reader.fail(line, owner + ": not a number " + quote_token(token));
  }
}

void check_field_count(const LineReader& reader, const Record& record, const Fields& fields,
                       std::string_view what, std::uint64_t at_most) {
  if (fields.count() > at_most) {
    reader.fail(record.line, std::string(what) + ": expected at most " + str(at_most) +
                                 (at_most == 1 ? " field" : " fields") + ", found " +
                                 str(fields.count()));
  }
}

// A header flag that Triangle reads as a count but that only means "present or not".
bool read_marker_flag(const LineReader& reader, std::size_t line, std::string_view token) {
  const std::int64_t markers = read_integer(reader, line, token, "boundary marker count");
  if (markers != 0 && markers != 1) {
    reader.fail(line, "boundary marker count must be 0 or 1, found " + std::to_string(markers));
  }
  return markers == 1;
}

struct VertexHeader {
  std::uint64_t count = 0;
  std::uint64_t fields = 3;  // index, x, y, attributes, marker: the most a vertex line may have
};

VertexHeader read_vertex_header(const LineReader& reader, const Record& record) {
  Fields fields(record.text);
  check_field_count(reader, record, fields, "vertex header", 4);
  VertexHeader header;
  header.count = read_count(reader, record.line, fields.next(), "vertex", "vertices");
  if (header.count > UINT32_MAX) {
    reader.fail(record.line, "header claims " + str(header.count) +
                                 " vertices; at most 4294967295 are supported");
  }
  if (!fields.empty()) {
    const std::int64_t dimension = read_integer(reader, record.line, fields.next(), "dimension");
    if (dimension != 2) {
      reader.fail(record.line, "dimension must be 2, found " + std::to_string(dimension));
    }
  }
  if (!fields.empty()) {
    const std::int64_t attributes =
        read_integer(reader, record.line, fields.next(), "attribute count");
    if (attributes < 0) {
      reader.fail(record.line, "negative attribute count " + std::to_string(attributes));
    }
    header.fields += static_cast<std::uint64_t>(attributes);
  }
  if (!fields.empty() && read_marker_flag(reader, record.line, fields.next())) ++header.fields;
  return header;
}

Point read_vertex(const LineReader& reader, const Record& record, IdSequence& ids,
                  const VertexHeader& header) {
  Fields fields(record.text);
  const std::string owner =
      "vertex " + std::to_string(ids.check(reader, record.line, fields.next()));
  if (fields.count() < 3) {
    reader.fail(record.line, owner + ": expected 2 coordinates, found " + str(fields.count() - 1));
  }
  if (fields.count() > header.fields) {
    reader.fail(record.line, owner + ": expected " + str(header.fields) + " fields, found " +
                                 str(fields.count()));
  }
  Point point;
  point.x = read_coordinate(reader, record.line, fields.next(), owner);
  point.y = read_coordinate(reader, record.line, fields.next(), owner);
  skip_numbers(reader, record.line, fields, owner);
  return point;
}

// Reads the vertex section whose header is `record`; the first vertex index sets `base`.
std::vector<Point> read_vertices(LineReader& reader, const Record& record, unsigned& base) {
  const VertexHeader header = read_vertex_header(reader, record);
  std::vector<Point> points;
  points.reserve(header.count);  // bounded by the text's size (read_count)
  IdSequence ids("vertex");
  read_records(reader, header.count, "vertices", [&](const Record& line, std::uint64_t) {
    points.push_back(read_vertex(reader, line, ids, header));
  });
  base = ids.start().value_or(1);
  return points;
}

Record read_header(LineReader& reader, std::string_view section) {
  Record record;
  if (!reader.next(record)) {
    reader.fail(reader.last_line(), "file ended before the " + std::string(section) + " section");
  }
  return record;
}

Record read_first_record(LineReader& reader) {
  Record record;
  if (reader.text_is_empty()) reader.fail(0, "empty file");
  if (!reader.next(record)) reader.fail(0, "empty file (only comments and blank lines)");
  return record;
}

void expect_end(LineReader& reader, const std::string& after) {
  Record record;
  if (reader.next(record)) reader.fail(record.line, "unexpected content after " + after);
}

// The segment section; a zero-vertex .poly with no known base takes the segments' own start.
std::vector<Segment> read_segments(LineReader& reader, std::size_t vertex_count,
                                   std::optional<unsigned>& base) {
  const Record record = read_header(reader, "segments");
  Fields header(record.text);
  check_field_count(reader, record, header, "segment header", 2);
  const std::uint64_t count =
      read_count(reader, record.line, header.next(), "segment", "segments");
  const bool markers = !header.empty() && read_marker_flag(reader, record.line, header.next());
  std::vector<Segment> segments;
  segments.reserve(count);
  IdSequence ids("segment");
  read_records(reader, count, "segments", [&](const Record& line, std::uint64_t) {
    Fields fields(line.text);
    const std::string owner =
        "segment " + std::to_string(ids.check(reader, line.line, fields.next()));
    if (!base) base = ids.start();
    if (fields.count() < 3) {
      reader.fail(line.line,
                  owner + ": expected 2 vertex indices, found " + str(fields.count() - 1));
    }
    if (fields.count() > 3u + markers) {
      reader.fail(line.line, owner + ": expected " + str(3u + markers) + " fields, found " +
                                 str(fields.count()));
    }
    Segment segment{};
    for (auto& end : segment) {
      end = read_vertex_reference(reader, line.line, fields.next(), owner, *base, vertex_count);
    }
    skip_numbers(reader, line.line, fields, owner);
    segments.push_back(segment);
  });
  return segments;
}

std::vector<Point> read_holes(LineReader& reader) {
  const Record record = read_header(reader, "holes");
  Fields header(record.text);
  check_field_count(reader, record, header, "hole header", 1);
  const std::uint64_t count = read_count(reader, record.line, header.next(), "hole", "holes");
  std::vector<Point> holes;
  holes.reserve(count);
  IdSequence ids("hole");
  read_records(reader, count, "holes", [&](const Record& line, std::uint64_t) {
    Fields fields(line.text);
    const std::string owner = "hole " + std::to_string(ids.check(reader, line.line, fields.next()));
    if (fields.count() != 3) {
      reader.fail(line.line,
                  fields.count() < 3
                      ? owner + ": expected 2 coordinates, found " + str(fields.count() - 1)
                      : owner + ": expected 3 fields, found " + str(fields.count()));
    }
    Point hole;
    hole.x = read_coordinate(reader, line.line, fields.next(), owner);
    hole.y = read_coordinate(reader, line.line, fields.next(), owner);
    holes.push_back(hole);
  });
  return holes;
}

// The optional regional attributes section: read, checked and discarded.
void skip_regions(LineReader& reader) {
  Record record;
  if (!reader.next(record)) return;
  Fields header(record.text);
  check_field_count(reader, record, header, "region header", 1);
  const std::uint64_t count =
      read_count(reader, record.line, header.next(), "region", "regions");
  IdSequence ids("region");
  read_records(reader, count, "regions", [&](const Record& line, std::uint64_t) {
    Fields fields(line.text);
    const std::string owner =
        "region " + std::to_string(ids.check(reader, line.line, fields.next()));
    if (fields.count() < 4 || fields.count() > 5) {
      reader.fail(line.line, owner + ": expected 4 or 5 fields, found " + str(fields.count()));
    }
    read_coordinate(reader, line.line, fields.next(), owner);
    read_coordinate(reader, line.line, fields.next(), owner);
    skip_numbers(reader, line.line, fields, owner);
  });
  expect_end(reader, "the regions section");
}

// One .ele record: all corners (midpoint nodes too) must be in range; the first three are kept.
Triangle read_triangle(const LineReader& reader, const Record& line, IdSequence& ids,
                       std::size_t corners, std::uint64_t fields_at_most, std::size_t vertex_count,
                       unsigned base) {
  Fields fields(line.text);
  const std::string owner =
      "triangle " + std::to_string(ids.check(reader, line.line, fields.next()));
  if (fields.count() < 1 + corners) {
    reader.fail(line.line, owner + ": expected " + str(corners) + " vertex indices, found " +
                               str(fields.count() - 1));
  }
  if (fields.count() > fields_at_most) {
    reader.fail(line.line, owner + ": expected " + str(fields_at_most) + " fields, found " +
                               str(fields.count()));
  }
  Triangle triangle{};
  for (std::size_t k = 0; k < corners; ++k) {
    const std::uint32_t vertex =
        read_vertex_reference(reader, line.line, fields.next(), owner, base, vertex_count);
    if (k < 3) triangle[k] = vertex;
  }
  skip_numbers(reader, line.line, fields, owner);
  return triangle;
}

}  // namespace

NumberedPoints parse_node(std::string_view text, const std::string& name) {
  LineReader reader(text, name);
  NumberedPoints result;
  result.points = read_vertices(reader, read_first_record(reader), result.base);
  expect_end(reader, "the last vertex (the header declares " + str(result.points.size()) + ")");
  return result;
}

PolyFile parse_poly(std::string_view text, const std::string& name, const SiblingNode* sibling) {
  LineReader reader(text, name);
  const Record vertex_header = read_first_record(reader);
  PolyFile result;
  result.vertex_header_line = vertex_header.line;
  result.input.points = read_vertices(reader, vertex_header, result.base);
  std::optional<unsigned> base = result.base;
  result.inline_vertices = !result.input.points.empty();
  if (!result.inline_vertices) {
    if (sibling == nullptr || sibling->points == nullptr) {
      reader.fail(vertex_header.line, "the .poly has no vertices and no sibling .node was given");
    }
    result.input.points = *sibling->points;
    base = sibling->base;
  }
  result.input.segments = read_segments(reader, result.input.points.size(), base);
  result.base = base.value_or(1);
  result.input.holes = read_holes(reader);
  skip_regions(reader);
  return result;
}

std::optional<std::size_t> poly_needs_sibling(std::string_view text, const std::string& name) {
  LineReader reader(text, name);
  Record record;
  std::int64_t count = 0;
  if (!reader.next(record)) return std::nullopt;
  Fields fields(record.text);
  if (parse_integer(fields.next(), count) != IntegerStatus::ok || count != 0) return std::nullopt;
  return record.line;
}

std::vector<Triangle> parse_ele(std::string_view text, const std::string& name,
                                std::size_t vertex_count, unsigned base) {
  LineReader reader(text, name);
  const Record record = read_first_record(reader);
  Fields header(record.text);
  check_field_count(reader, record, header, "triangle header", 3);
  const std::string_view count_token = header.next();
  std::int64_t corners = 3;
  if (!header.empty())
    corners = read_integer(reader, record.line, header.next(), "nodes per triangle");
  if (corners != 3 && corners != 6) {
    reader.fail(record.line, "nodes per triangle must be 3 or 6, found " + std::to_string(corners));
  }
  std::uint64_t fields_at_most = 1 + static_cast<std::uint64_t>(corners);
  if (!header.empty()) {
    const std::int64_t attributes =
        read_integer(reader, record.line, header.next(), "attribute count");
    if (attributes < 0) {
      reader.fail(record.line, "negative attribute count " + std::to_string(attributes));
    }
    fields_at_most += static_cast<std::uint64_t>(attributes);
  }
  const std::uint64_t count = read_count(reader, record.line, count_token, "triangle", "triangles");
  std::vector<Triangle> triangles;
  triangles.reserve(count);
  IdSequence ids("triangle");
  read_records(reader, count, "triangles", [&](const Record& line, std::uint64_t) {
    triangles.push_back(read_triangle(reader, line, ids, static_cast<std::size_t>(corners),
                                      fields_at_most, vertex_count, base));
  });
  expect_end(reader, "the last triangle (the header declares " + str(count) + ")");
  return triangles;
}

}  // namespace detail

Input parse_node_text(std::string_view text, const std::string& name) {
  Input input;
  input.points = detail::parse_node(text, name).points;
  return input;
}

Input parse_poly_text(std::string_view text, const std::string& name, const Input* sibling_node) {
  if (sibling_node == nullptr) return detail::parse_poly(text, name, nullptr).input;
  const detail::SiblingNode sibling{&sibling_node->points, std::nullopt};
  return detail::parse_poly(text, name, &sibling).input;
}

std::vector<Triangle> parse_ele_text(std::string_view text, const std::string& name,
                                     std::size_t vertex_count, unsigned base) {
  return detail::parse_ele(text, name, vertex_count, base);
}

}  // namespace circumspect
