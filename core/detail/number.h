#pragma once
// Number syntax shared by every reader (private to core/).
//
// A number is one whole token: an optional sign ('+' or '-'), then either a decimal float
// ("1", "-0.5", "1e-300", ".5") or a hexadecimal float ("0x1.8p3", "-0X1P-1074"). Parsing goes
// through std::from_chars, so it is locale-independent and correctly rounded. "nan", "inf",
// "infinity" (any case) are recognised only to be reported as non-finite.
//
// An integer is an optional sign and decimal digits only: "1.0", "1e3" and "0x10" are not
// integers (Triangle's strtol would take "0x10" as 16 and "010" as 8; we refuse to guess).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace circumspect::detail {

enum class NumberStatus {
  ok,            // value is finite
  not_a_number,  // the token is not in the number syntax at all
  non_finite,    // the token spells NaN or an infinity
  overflow,      // the magnitude is beyond the largest double
  underflow,     // non-zero, but too small for even the smallest subnormal (rounds to zero)
};

// Parses the whole token; `value` is set only when the status is ok.
NumberStatus parse_number(std::string_view token, double& value);

// A finite double, or the reason it is not one, e.g. "non-finite coordinate 'nan'",
// "not a number 'abc'", "non-finite coordinate '1e400' (out of range)".
std::optional<std::string> coordinate_problem(std::string_view token, double& value);

// True if the token is in the number syntax (finite or not): the check applied to attributes and
// markers, which are read only to be discarded.
bool is_number(std::string_view token);

enum class IntegerStatus { ok, not_an_integer, out_of_range };

// Parses the whole token as a signed 64-bit decimal integer.
IntegerStatus parse_integer(std::string_view token, std::int64_t& value);

// The token in single quotes for an error message: bytes outside printable ASCII are written as
// \xNN and long tokens are cut, so a message stays one short line whatever the input was.
std::string quote_token(std::string_view token);

// The reason for a byte that may not appear outside comments, e.g. "unexpected character 0x00".
std::string unexpected_character(unsigned char byte);

}  // namespace circumspect::detail
