// Number syntax and shortest round-trip formatting (core/number.cpp, core/detail/number.h).

#include "core/detail/number.h"

#include <cmath>
#include <limits>

#include "core/io.h"
#include "core/tests/test_support.h"

using namespace circumspect;
using namespace circumspect::detail;
using circumspect::test::bits;

namespace {

double number(std::string_view token) {
  double value = -12345;
  INFO("token: " << token);
  REQUIRE(parse_number(token, value) == NumberStatus::ok);
  return value;
}

NumberStatus status(std::string_view token) {
  double ignored = 0;
  return parse_number(token, ignored);
}

}  // namespace

TEST_CASE("decimal numbers, with optional sign", "[number]") {
  CHECK(number("1") == 1.0);
  CHECK(number("+1") == 1.0);
  CHECK(number("-2.5") == -2.5);
  CHECK(number(".5") == 0.5);
  CHECK(number("1.") == 1.0);
  CHECK(number("1e3") == 1000.0);
  CHECK(number("1E+3") == 1000.0);
  CHECK(number("+1.5e-3") == 1.5e-3);
  CHECK(number("0.1") == 0.1);
  CHECK(number("4.9406564584124654e-324") == std::numeric_limits<double>::denorm_min());
  CHECK(number("1.7976931348623157e308") == std::numeric_limits<double>::max());
  CHECK(number("0e999999999999999999999") == 0.0);  // zero is never out of range
}

TEST_CASE("the sign of zero is kept", "[number]") {
  CHECK(bits(number("-0")) == bits(-0.0));
  CHECK(bits(number("-0.0e5")) == bits(-0.0));
  CHECK(bits(number("-0x0p0")) == bits(-0.0));
  CHECK(bits(number("+0")) == bits(0.0));
}

TEST_CASE("hexadecimal floats, with optional sign", "[number]") {
  CHECK(number("0x1.8p3") == 12.0);
  CHECK(number("+0x1.8p3") == 12.0);
  CHECK(number("-0x1.8p3") == -12.0);
  CHECK(number("0X1P-1") == 0.5);
  CHECK(number("0x10") == 16.0);
  CHECK(number("0x.8p1") == 1.0);
  CHECK(number("0x1p-1074") == std::numeric_limits<double>::denorm_min());
  CHECK(number("0x1.fffffffffffffp1023") == std::numeric_limits<double>::max());
}

TEST_CASE("tokens that are not numbers", "[number]") {
  for (const char* token :
       {"",     "+",     "-",     "abc", "1e", "1.5x", "1,5",  "+-1", "--1", "++1",  "0x",  "0x-1",
        "0x+1", "0xinf", "0xnan", "0xg", "e5", ".",    "1..2", " 1",  "1 ",  "\x01", "\xff"}) {
    INFO("token: " << quote_token(token));
    CHECK(status(token) == NumberStatus::not_a_number);
  }
  CHECK(status(std::string_view("1\0", 2)) == NumberStatus::not_a_number);
}

TEST_CASE("NaN and infinities are non-finite", "[number]") {
  for (const char* token : {"nan", "NaN", "-nan", "+nan", "nan(123)", "inf", "-inf", "+Inf",
                            "infinity", "-Infinity", "INF"}) {
    INFO("token: " << token);
    CHECK(status(token) == NumberStatus::non_finite);
  }
}

TEST_CASE("out-of-range magnitudes overflow or underflow", "[number]") {
  CHECK(status("1e400") == NumberStatus::overflow);
  CHECK(status("-1e400") == NumberStatus::overflow);
  CHECK(status("1.8e308") == NumberStatus::overflow);
  CHECK(status("0x1p1024") == NumberStatus::overflow);
  CHECK(status("0.000001e315") == NumberStatus::overflow);
  CHECK(status(std::string(400, '9')) == NumberStatus::overflow);
  CHECK(status("1e-400") == NumberStatus::underflow);
  CHECK(status("-2e-324") == NumberStatus::underflow);
  CHECK(status("0x1p-1080") == NumberStatus::underflow);
  CHECK(status("100000e-330") == NumberStatus::underflow);
  CHECK(status("0." + std::string(400, '0') + "1") == NumberStatus::underflow);
}

TEST_CASE("coordinate problems are short and name the token", "[number]") {
  double value = 0;
  CHECK(coordinate_problem("nan", value) == "non-finite coordinate 'nan'");
  CHECK(coordinate_problem("-inf", value) == "non-finite coordinate '-inf'");
  CHECK(coordinate_problem("1e400", value) == "non-finite coordinate '1e400' (out of range)");
  CHECK(coordinate_problem("1e-400", value) ==
        "coordinate '1e-400' out of range (too small for a double)");
  CHECK(coordinate_problem("x", value) == "not a number 'x'");
  CHECK_FALSE(coordinate_problem("0x1.8p3", value));
  CHECK(value == 12.0);
}

TEST_CASE("quoted escapes bytes and cuts long tokens", "[number]") {
  CHECK(quote_token("abc") == "'abc'");
  CHECK(quote_token(std::string_view("a\0\xff", 3)) == "'a\\x00\\xff'");
  CHECK(quote_token("it's") == "'it\\x27s'");
  CHECK(quote_token(std::string(100, '7')) == "'" + std::string(40, '7') + "...'");
  CHECK(unexpected_character(0x00) == "unexpected character 0x00");
  CHECK(unexpected_character(0xff) == "unexpected character 0xff");
}

TEST_CASE("integers are decimal digits with an optional sign", "[number]") {
  std::int64_t value = 0;
  CHECK(parse_integer("42", value) == IntegerStatus::ok);
  CHECK(value == 42);
  CHECK(parse_integer("+7", value) == IntegerStatus::ok);
  CHECK(value == 7);
  CHECK(parse_integer("-3", value) == IntegerStatus::ok);
  CHECK(value == -3);
  CHECK(parse_integer("9223372036854775807", value) == IntegerStatus::ok);
  CHECK(parse_integer("9223372036854775808", value) == IntegerStatus::out_of_range);
  CHECK(parse_integer("-99999999999999999999", value) == IntegerStatus::out_of_range);
  for (const char* token : {"", "+", "-", "1.0", "1e3", "0x10", "1.5", "+-1", "a", "1a",
                            "99999999999999999999x", " 1"}) {
    INFO("token: " << token);
    CHECK(parse_integer(token, value) == IntegerStatus::not_an_integer);
  }
}

TEST_CASE("format_double writes the shortest round-trip text", "[number][format]") {
  CHECK(format_double(0.1) == "0.1");
  CHECK(format_double(1.0) == "1");
  CHECK(format_double(-0.0) == "-0");
  CHECK(format_double(1e300) == "1e+300");
  CHECK(format_double(std::numeric_limits<double>::denorm_min()) == "5e-324");
  CHECK(format_double(std::numeric_limits<double>::max()) == "1.7976931348623157e+308");
  CHECK(format_double(-std::numeric_limits<double>::min()) == "-2.2250738585072014e-308");
}

TEST_CASE("format_double then parse_number is the identity on finite doubles", "[number][format]") {
  std::mt19937_64 random(20240611);
  for (int k = 0; k < 100000; ++k) {
    const double value = std::bit_cast<double>(random());
    if (!std::isfinite(value)) continue;
    double back = 0;
    REQUIRE(parse_number(format_double(value), back) == NumberStatus::ok);
    REQUIRE(bits(back) == bits(value));
  }
}
