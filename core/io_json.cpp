// Reader for the JSON input subset of CLI.md:
//   {"points":[[x,y],...], "segments":[[i,j],...], "holes":[[x,y],...]}   (segments, holes
//   optional)
//   [[x,y],...]                                                           (points only)
//
// This is not a general JSON parser: the structure is fixed, so the reader descends it directly
// and never recurses on input-controlled depth, and an unknown key is an error rather than a value
// to skip. Numbers use the shared number syntax (core/detail/number.h), a superset of JSON's: a
// '+' sign or a hex float is accepted, and NaN/Infinity (as Python's json module writes them) are
// reported as non-finite coordinates instead of as syntax errors. Segment indices are 0-based.

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>

#include "core/detail/number.h"
#include "core/error.h"
#include "core/io.h"

namespace circumspect {
namespace {

struct PendingSegment {
  std::array<std::int64_t, 2> ends{};
  std::size_t line = 0;
};

class JsonReader {
 public:
  JsonReader(std::string_view text, const std::string& name) : text_(text), name_(name) {
    const auto newlines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    last_line_ = newlines + ((!text.empty() && text.back() != '\n') ? 1 : 0);
  }

  Input parse();

 private:
  bool at_end() const { return position_ == text_.size(); }
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(name_, at_end() ? last_line_ : line_, reason);
  }
  std::string describe_next() const {
    return at_end() ? std::string("end of file") : detail::quote_token(text_.substr(position_, 1));
  }

  // Skips whitespace; afterwards the next byte, if any, is a printable ASCII character.
  void skip_space() {
    for (; !at_end(); ++position_) {
      const auto byte = static_cast<unsigned char>(text_[position_]);
      if (byte == '\n') {
        ++line_;
      } else if (byte != ' ' && byte != '\t' && byte != '\r') {
        if (byte < 0x20 || byte >= 0x7f) fail(detail::unexpected_character(byte));
        return;
      }
    }
  }
  // True (and consumed) if the next non-space character is c.
  bool accept(char c) {
    skip_space();
    if (at_end() || text_[position_] != c) return false;
    ++position_;
    return true;
  }
  void expect(char c, std::string_view where) {
    if (!accept(c)) {
      fail("expected '" + std::string(1, c) + "' " + std::string(where) + ", found " +
           describe_next());
    }
  }
  // After an element of a list closed by `close`: true if another element follows.
  bool more(char close, std::string_view what) {
    if (accept(',')) return true;
    if (accept(close)) return false;
    fail("expected ',' or '" + std::string(1, close) + "' after " + std::string(what) + ", found " +
         describe_next());
  }

  std::string_view scalar_token();
  std::string read_key();
  std::vector<Point> read_pairs(std::string_view noun);
  Point read_pair(std::string_view owner);
  std::vector<PendingSegment> read_segments();
  void read_object(Input& input);
  std::vector<Segment> resolve(const std::vector<PendingSegment>& pending, std::size_t count) const;

  std::string_view text_;
  const std::string& name_;
  std::size_t position_ = 0;
  std::size_t line_ = 1;  // the line of text_[position_]
  std::size_t last_line_ = 0;
};

// A number or bare word: the longest run of characters the number syntax can use.
std::string_view JsonReader::scalar_token() {
  skip_space();
  const std::size_t start = position_;
  auto is_scalar_char = [](char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '+' ||
           c == '-' || c == '.' || c == '_';
  };
  while (!at_end() && is_scalar_char(text_[position_])) ++position_;
  if (position_ == start) fail("expected a number, found " + describe_next());
  return text_.substr(start, position_ - start);
}

// A key's raw text: escapes are kept as written, since every key we accept is plain ASCII.
std::string JsonReader::read_key() {
  expect('"', "before a key");
  const std::size_t start = position_;
  for (; !at_end() && text_[position_] != '"'; ++position_) {
    const auto byte = static_cast<unsigned char>(text_[position_]);
    if (byte < 0x20) fail(detail::unexpected_character(byte));
    if (byte == '\\' && position_ + 1 < text_.size()) ++position_;
  }
  if (at_end()) fail("unterminated string");
  const std::string key(text_.substr(start, position_ - start));
  ++position_;
  return key;
}

Point JsonReader::read_pair(std::string_view owner) {
  expect('[', "before " + std::string(owner));
  const std::size_t line = line_;
  const std::string who(owner);
  std::array<double, 2> xy{};
  std::size_t count = 0;
  if (!accept(']')) {
    do {
      double value = 0;
      const std::string_view token = scalar_token();
      if (auto problem = detail::coordinate_problem(token, value)) fail(who + ": " + *problem);
      if (count < 2) xy[count] = value;
      ++count;
    } while (more(']', "a coordinate"));
  }
  if (count != 2) {
    throw InputError(name_, line, who + ": expected 2 coordinates, found " + std::to_string(count));
  }
  return Point{xy[0], xy[1]};
}

std::vector<Point> JsonReader::read_pairs(std::string_view noun) {
  std::vector<Point> points;
  expect('[', "before the " + std::string(noun) + " list");
  if (accept(']')) return points;
  do {
    points.push_back(read_pair(std::string(noun) + " " + std::to_string(points.size())));
  } while (more(']', "a " + std::string(noun)));
  return points;
}

std::vector<PendingSegment> JsonReader::read_segments() {
  std::vector<PendingSegment> segments;
  expect('[', "before the segment list");
  if (accept(']')) return segments;
  do {
    const std::string owner = "segment " + std::to_string(segments.size());
    expect('[', "before " + owner);
    PendingSegment segment;
    segment.line = line_;
    std::size_t count = 0;
    if (!accept(']')) {
      do {
        const std::string_view token = scalar_token();
        std::int64_t index = 0;
        if (detail::parse_integer(token, index) != detail::IntegerStatus::ok) {
          fail(owner + ": expected an integer vertex index, found " + detail::quote_token(token));
        }
        if (count < 2) segment.ends[count] = index;
        ++count;
      } while (more(']', "a vertex index"));
    }
    if (count != 2) {
      throw InputError(name_, segment.line,
                       owner + ": expected 2 vertex indices, found " + std::to_string(count));
    }
    segments.push_back(segment);
  } while (more(']', "a segment"));
  return segments;
}

// Segments may precede the points in the object, so their ranges are checked once all is read.
std::vector<Segment> JsonReader::resolve(const std::vector<PendingSegment>& pending,
                                         std::size_t count) const {
  // Segment holds uint32 indices: no point beyond that is addressable.
  count = std::min<std::size_t>(count, std::size_t{UINT32_MAX} + 1);
  std::vector<Segment> segments;
  segments.reserve(pending.size());
  for (std::size_t k = 0; k < pending.size(); ++k) {
    Segment segment{};
    for (std::size_t end = 0; end < 2; ++end) {
      const std::int64_t index = pending[k].ends[end];
      if (index < 0 || static_cast<std::uint64_t>(index) >= count) {
        const std::string range =
            count == 0 ? "(there are no points)" : "[0, " + std::to_string(count - 1) + "]";
        throw InputError(name_, pending[k].line,
                         "segment " + std::to_string(k) + ": vertex index " +
                             std::to_string(index) + " out of range " + range);
      }
      segment[end] = static_cast<std::uint32_t>(index);
    }
    segments.push_back(segment);
  }
  return segments;
}

void JsonReader::read_object(Input& input) {
  expect('{', "at the start");
  std::optional<std::vector<PendingSegment>> segments;
  bool have_points = false, have_holes = false;
  if (!accept('}')) {
    do {
      const std::string key = read_key();
      const bool known = key == "points" || key == "segments" || key == "holes";
      if (!known) {
        fail("unknown key " + detail::quote_token(key) + "; expected points, segments or holes");
      }
      if ((key == "points" && have_points) || (key == "segments" && segments) ||
          (key == "holes" && have_holes)) {
        fail("duplicate key " + detail::quote_token(key));
      }
      expect(':', "after a key");
      if (key == "points") {
        input.points = read_pairs("point");
        have_points = true;
      } else if (key == "holes") {
        input.holes = read_pairs("hole");
        have_holes = true;
      } else {
        segments = read_segments();
      }
    } while (more('}', "a member"));
  }
  if (!have_points) fail("missing \"points\"");
  if (segments) input.segments = resolve(*segments, input.points.size());
}

Input JsonReader::parse() {
  skip_space();
  if (at_end())
    throw InputError(name_, 0, text_.empty() ? "empty file" : "empty file (only whitespace)");
  Input input;
  if (text_[position_] == '[') {
    input.points = read_pairs("point");
  } else if (text_[position_] == '{') {
    read_object(input);
  } else {
    fail("expected '{' or '[' at the start, found " + describe_next());
  }
  skip_space();
  if (!at_end()) fail("unexpected content after the JSON value: " + describe_next());
  return input;
}

}  // namespace

Input parse_json_text(std::string_view text, const std::string& name) {
  return JsonReader(text, name).parse();
}

}  // namespace circumspect
