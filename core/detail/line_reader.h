#pragma once
// Line-oriented reading of whitespace-separated text, shared by the Triangle and OFF readers
// (private to core/).
//
// A record is one line with at least one field once its comment is cut: '#' starts a comment that
// runs to the end of the line, wherever it appears. Blank and comment-only lines are skipped.
// Fields are separated by spaces, tabs, '\r' (so CRLF files read like LF files), '\v' and '\f'.
// Any other byte below 0x20, and every byte from 0x7f up, is an error outside comments
// ("unexpected character 0x00"), so binary junk is rejected at the line where it occurs.
//
// The reader never copies the text: records and fields are views into it.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace circumspect::detail {

struct Record {
  std::size_t line = 0;   // 1-based
  std::string_view text;  // the line without comment and line end; holds at least one field
};

class LineReader {
 public:
  LineReader(std::string_view text, const std::string& name);

  // The next record, or false when only blank lines and comments remain.
  bool next(Record& record);

  // Bytes not yet read: what bounds the number of records a header may still claim.
  std::size_t remaining_bytes() const { return text_.size() - position_; }
  // The number of the text's last line: where a truncated file is reported to end.
  std::size_t last_line() const { return last_line_; }
  bool text_is_empty() const { return text_.empty(); }
  const std::string& name() const { return name_; }

  [[noreturn]] void fail(std::size_t line, std::string reason) const;

  // How many records the remaining bytes can hold: each needs two bytes (a field and a line
  // end), the last one a byte less because its line end may be missing. The bound counts
  // one-field records, not full ones: it exists to stop a header from sizing an allocation, and
  // a looser bound lets a short record be reported as what it is ("vertex 2: expected 2
  // coordinates, found 1") at its own line, and a truncated file where it ends.
  std::uint64_t capacity() const { return (remaining_bytes() + 1) / 2; }

 private:
  std::string_view text_;
  std::string name_;
  std::size_t position_ = 0;  // start of the next unread line
  std::size_t line_ = 0;      // number of the last line read
  std::size_t last_line_ = 0;
};

// Walks the fields of one record from left to right.
class Fields {
 public:
  explicit Fields(std::string_view text);
  std::size_t count() const { return count_; }          // all fields of the record
  std::size_t remaining() const { return remaining_; }  // those next() has not returned yet
  bool empty() const { return remaining_ == 0; }
  // The next field; precondition: !empty().
  std::string_view next();

 private:
  std::string_view rest_;  // starts at a field or is empty
  std::size_t count_ = 0;
  std::size_t remaining_ = 0;  // invariant: the number of fields in rest_
};

// --- Field readers that report errors through a LineReader ----------------------------------

// An integer: "WHAT: expected an integer, found '1.5'" or "WHAT '99...9' out of range".
std::int64_t read_integer(const LineReader& reader, std::size_t line, std::string_view token,
                          std::string_view what);

// A header's record count: an integer, not negative ("negative vertex count -3"), and no more than
// the remaining bytes can hold as records ("header claims 1000000000000 vertices; the file can
// hold at most 212"), so a caller may reserve that many.
std::uint64_t read_count(const LineReader& reader, std::size_t line, std::string_view token,
                         std::string_view singular, std::string_view plural);

// A finite coordinate; errors read "OWNER: non-finite coordinate 'nan'" and the like.
double read_coordinate(const LineReader& reader, std::size_t line, std::string_view token,
                       std::string_view owner);

// Calls per_record(record, k) for k = 0 .. count-1; a file that ends sooner is reported at its last
// line: "file ended after 2 of 3 vertices".
template <class PerRecord>
void read_records(LineReader& reader, std::uint64_t count, std::string_view plural,
                  PerRecord&& per_record) {
  Record record;
  for (std::uint64_t k = 0; k < count; ++k) {
    if (!reader.next(record)) {
      reader.fail(reader.last_line(), "file ended after " + std::to_string(k) + " of " +
                                          std::to_string(count) + " " + std::string(plural));
    }
    per_record(record, k);
  }
}

}  // namespace circumspect::detail
