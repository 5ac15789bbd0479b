// Reader for OFF (Object File Format), vertices only.
//
//   OFF                      the first record; the counts may follow on the same line
//   <nv> <nf> [<ne>]
//   nv lines: x y [z]        z is ignored but must be finite
//   nf face lines            ignored: a point set has no faces, and nf may be anything
//
// '#' comments and blank lines are skipped everywhere (core/detail/line_reader.h).

#include "core/detail/line_reader.h"
#include "core/detail/number.h"
#include "core/io.h"

namespace circumspect {
namespace {

using detail::Fields;
using detail::LineReader;
using detail::Record;

// The vertex count from "nv nf [ne]"; nf and ne must be counts too, though nothing is sized by
// them.
std::uint64_t read_off_counts(const LineReader& reader, std::size_t line, Fields& fields) {
  if (fields.remaining() < 2 || fields.remaining() > 3) {
    reader.fail(line, "expected 'nv nf ne' (2 or 3 counts), found " +
                          std::to_string(fields.remaining()) + " fields");
  }
  // Each vertex line holds at least two fields ("x y").
  const std::uint64_t vertices =
      detail::read_count(reader, line, fields.next(), "vertex", "vertices");
  while (!fields.empty()) {
    if (detail::read_integer(reader, line, fields.next(), "face or edge count") < 0) {
      reader.fail(line, "negative face or edge count");
    }
  }
  return vertices;
}

Point read_off_vertex(const LineReader& reader, const Record& record, std::uint64_t k) {
  Fields fields(record.text);
  const std::string owner = "vertex " + std::to_string(k);
  if (fields.count() < 2) {
    reader.fail(record.line,
                owner + ": expected 2 coordinates, found " + std::to_string(fields.count()));
  }
  if (fields.count() > 3) {
    reader.fail(record.line,
                owner + ": expected 2 or 3 coordinates, found " + std::to_string(fields.count()));
  }
  Point point;
  point.x = detail::read_coordinate(reader, record.line, fields.next(), owner);
  point.y = detail::read_coordinate(reader, record.line, fields.next(), owner);
  if (!fields.empty()) detail::read_coordinate(reader, record.line, fields.next(), owner);
  return point;
}

}  // namespace

Input parse_off_text(std::string_view text, const std::string& name) {
  LineReader reader(text, name);
  Record record;
  if (text.empty()) reader.fail(0, "empty file");
  if (!reader.next(record)) reader.fail(0, "empty file (only comments and blank lines)");
  Fields fields(record.text);
  if (const std::string_view magic = fields.next(); magic != "OFF") {
    reader.fail(record.line, "expected 'OFF' header, found " + detail::quote_token(magic));
  }
  if (fields.empty()) {
    if (!reader.next(record)) reader.fail(reader.last_line(), "file ended before 'nv nf ne'");
    fields = Fields(record.text);
  }
  const std::uint64_t count = read_off_counts(reader, record.line, fields);
  Input input;
  input.points.reserve(count);  // bounded by the text's size (read_count)
  detail::read_records(reader, count, "vertices", [&](const Record& line, std::uint64_t k) {
    input.points.push_back(read_off_vertex(reader, line, k));
  });
  return input;
}

}  // namespace circumspect
