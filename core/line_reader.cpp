// Line-oriented reading shared by the Triangle and OFF readers (core/detail/line_reader.h).

#include "core/detail/line_reader.h"

#include <algorithm>

#include "core/detail/number.h"
#include "core/error.h"

namespace circumspect::detail {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view skip_spaces(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size() && is_space(text[i])) ++i;
  return text.substr(i);
}

}  // namespace

LineReader::LineReader(std::string_view text, const std::string& name) : text_(text), name_(name) {
  const auto newlines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  last_line_ = newlines + ((!text.empty() && text.back() != '\n') ? 1 : 0);
}

bool LineReader::next(Record& record) {
  while (position_ < text_.size()) {
    ++line_;
    const std::size_t newline = text_.find('\n', position_);
    const std::size_t end = newline == std::string_view::npos ? text_.size() : newline;
    std::string_view content = text_.substr(position_, end - position_);
    position_ = newline == std::string_view::npos ? text_.size() : newline + 1;
    content = content.substr(0, content.find('#'));  // npos keeps the whole line
    bool has_field = false;
    for (const char c : content) {
      const auto byte = static_cast<unsigned char>(c);
      if (is_space(c)) continue;
      if (byte < 0x20 || byte >= 0x7f) fail(line_, unexpected_character(byte));
      has_field = true;
    }
    if (has_field) {
      record = Record{line_, content};
      return true;
    }
  }
  return false;
}

void LineReader::fail(std::size_t line, std::string reason) const {
  throw InputError(name_, line, std::move(reason));
}

Fields::Fields(std::string_view text) : rest_(skip_spaces(text)) {
  for (std::string_view scan = rest_; !scan.empty(); ++count_) {
    std::size_t i = 0;
    while (i < scan.size() && !is_space(scan[i])) ++i;
    scan = skip_spaces(scan.substr(i));
  }
  remaining_ = count_;
}

std::string_view Fields::next() {
  std::size_t i = 0;
  while (i < rest_.size() && !is_space(rest_[i])) ++i;
  const std::string_view field = rest_.substr(0, i);
  rest_ = skip_spaces(rest_.substr(i));
  --remaining_;
  return field;
}

std::int64_t read_integer(const LineReader& reader, std::size_t line, std::string_view token,
                          std::string_view what) {
  std::int64_t value = 0;
  switch (parse_integer(token, value)) {
    case IntegerStatus::ok:
      return value;
    case IntegerStatus::out_of_range:
      reader.fail(line, std::string(what) + " " + quote_token(token) + " out of range");
    case IntegerStatus::not_an_integer:
      break;
  }
  reader.fail(line, std::string(what) + ": expected an integer, found " + quote_token(token));
}

std::uint64_t read_count(const LineReader& reader, std::size_t line, std::string_view token,
                         std::string_view singular, std::string_view plural) {
  const std::int64_t count = read_integer(reader, line, token, std::string(singular) + " count");
  if (count < 0) {
    reader.fail(line, "negative " + std::string(singular) + " count " + std::to_string(count));
  }
  const auto claimed = static_cast<std::uint64_t>(count);
  if (const std::uint64_t room = reader.capacity(); claimed > room) {
    const std::string_view noun = claimed == 1 ? singular : plural;
    reader.fail(line, "header claims " + std::to_string(claimed) + " " + std::string(noun) +
                          "; the file can hold at most " + std::to_string(room));
  }
  return claimed;
}

double read_coordinate(const LineReader& reader, std::size_t line, std::string_view token,
                       std::string_view owner) {
  double value = 0;
  if (auto problem = coordinate_problem(token, value)) {
    reader.fail(line, std::string(owner) + ": " + *problem);
  }
  return value;
}

}  // namespace circumspect::detail
