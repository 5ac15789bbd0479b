// Number syntax (core/detail/number.h) and the shortest round-trip writer (core/io.h).

#include "core/detail/number.h"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

#include "core/io.h"

namespace circumspect {

std::string format_double(double value) {
  // std::to_chars without a precision writes the shortest text that from_chars reads back to the
  // same double (sign of zero included); 32 bytes hold the longest such text
  // ("-2.2250738585072014e-308").
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

namespace detail {

namespace {

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool is_hex_digit(char c) { return (c >= '0' && c <= '9') || (lower(c) >= 'a' && lower(c) <= 'f'); }

// Decides, for a body that from_chars found out of range, whether it overflows (true) or
// underflows (false): the sign of (position of the leading non-zero digit + exponent), in digits
// of the body's radix. Counts saturate, so a megabyte of digits cannot overflow the arithmetic.
bool magnitude_above_one(std::string_view body, bool hex) {
  constexpr long long limit = 1LL << 40;
  long long order = 0;  // leading digit's power of the radix, relative to the radix point
  bool seen_nonzero = false, after_point = false;
  std::size_t i = 0;
  for (; i < body.size(); ++i) {
    const char c = lower(body[i]);
    if (c == '.') {
      after_point = true;
      continue;
    }
    if (c == (hex ? 'p' : 'e')) break;
    if (!after_point && (seen_nonzero || c != '0')) {
      if (seen_nonzero && order < limit) ++order;
      seen_nonzero = true;
    } else if (after_point && !seen_nonzero) {
      if (c != '0') seen_nonzero = true;
      if (order > -limit) --order;
    }
  }
  long long exponent = 0;
  bool negative = false;
  if (++i < body.size() && (body[i] == '-' || body[i] == '+')) negative = body[i++] == '-';
  for (; i < body.size() && exponent < limit; ++i) exponent = exponent * 10 + (body[i] - '0');
  // A hex digit is four bits; the exponent after 'p' counts bits.
  const long long total = (hex ? 4 * order : order) + (negative ? -exponent : exponent);
  return total > 0;
}

}  // namespace

NumberStatus parse_number(std::string_view token, double& value) {
  bool negative = false;
  if (!token.empty() && (token[0] == '+' || token[0] == '-')) {
    negative = token[0] == '-';
    token.remove_prefix(1);
  }
  const bool hex = token.size() >= 2 && token[0] == '0' && lower(token[1]) == 'x';
  if (hex) token.remove_prefix(2);
  // from_chars would accept a second sign ("+-1", "0x-1"), and in hex mode "inf"/"nan": the body
  // must begin with a digit or the radix point, except that a decimal body may spell inf/nan.
  if (token.empty()) return NumberStatus::not_a_number;
  const char first = token[0];
  const bool digit_start =
      first == '.' || (hex ? is_hex_digit(first) : (first >= '0' && first <= '9'));
  if (!digit_start && (hex || (lower(first) != 'i' && lower(first) != 'n')))
    return NumberStatus::not_a_number;
  double parsed = 0;
  const auto format = hex ? std::chars_format::hex : std::chars_format::general;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), parsed, format);
  // A valid prefix followed by anything ("1e", "1.5x") is not a number either.
  if (result.ec == std::errc::invalid_argument || result.ptr != token.data() + token.size())
    return NumberStatus::not_a_number;
  if (result.ec == std::errc::result_out_of_range)
    return magnitude_above_one(token, hex) ? NumberStatus::overflow : NumberStatus::underflow;
  if (!std::isfinite(parsed)) return NumberStatus::non_finite;
  value = negative ? -parsed : parsed;  // negation is exact, and keeps "-0" negative
  return NumberStatus::ok;
}

std::optional<std::string> coordinate_problem(std::string_view token, double& value) {
  switch (parse_number(token, value)) {
    case NumberStatus::ok:
      return std::nullopt;
    case NumberStatus::not_a_number:
      return "not a number " + quote_token(token);
    case NumberStatus::non_finite:
      return "non-finite coordinate " + quote_token(token);
    case NumberStatus::overflow:
      return "non-finite coordinate " + quote_token(token) + " (out of range)";
    case NumberStatus::underflow:
      return "coordinate " + quote_token(token) + " out of range (too small for a double)";
  }
  return "not a number " + quote_token(token);
}

bool is_number(std::string_view token) {
  double ignored = 0;
  return parse_number(token, ignored) != NumberStatus::not_a_number;
}

IntegerStatus parse_integer(std::string_view token, std::int64_t& value) {
  // from_chars accepts '-' but not '+'; a '+' is stripped here, and a second sign is refused
  // because the digits must then begin immediately.
  if (!token.empty() && token[0] == '+') {
    token.remove_prefix(1);
    if (!token.empty() && token[0] == '-') return IntegerStatus::not_an_integer;
  }
  const std::string_view digits = (!token.empty() && token[0] == '-') ? token.substr(1) : token;
  if (digits.empty() || digits[0] < '0' || digits[0] > '9') return IntegerStatus::not_an_integer;
  std::int64_t parsed = 0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), parsed, 10);
  if (result.ec == std::errc::result_out_of_range) {
    // Report junk ("99999999999999999999x") as not an integer rather than out of range.
    for (const char c : digits) {
      if (c < '0' || c > '9') return IntegerStatus::not_an_integer;
    }
    return IntegerStatus::out_of_range;
  }
  if (result.ec != std::errc() || result.ptr != token.data() + token.size())
    return IntegerStatus::not_an_integer;
  value = parsed;
  return IntegerStatus::ok;
}

std::string quote_token(std::string_view token) {
  constexpr std::size_t max_shown = 40;
  static constexpr char hex_digits[] = "0123456789abcdef";
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < max_shown; ++i) {
    const auto byte = static_cast<unsigned char>(token[i]);
    if (byte >= 0x20 && byte < 0x7f && byte != '\\' && byte != '\'') {
      out += static_cast<char>(byte);
    } else {
      out += "\\x";
      out += hex_digits[byte >> 4];
      out += hex_digits[byte & 0xf];
    }
  }
  if (token.size() > max_shown) out += "...";
  return out + "'";
}

std::string unexpected_character(unsigned char byte) {
  static constexpr char hex_digits[] = "0123456789abcdef";
  std::string out = "unexpected character 0x";
  out += hex_digits[byte >> 4];
  out += hex_digits[byte & 0xf];
  return out;
}

}  // namespace detail
}  // namespace circumspect
