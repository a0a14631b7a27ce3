// The text of a number: the shortest decimal that reads back as the same
// double.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace swept {

/// The shortest decimal text of v that std::from_chars (or strtod) reads
/// back as exactly v: std::to_chars without a format or precision, so
/// "0.1", "1e+100", "5e-324", "-0" for negative zero, "3" for 3.0, "inf" and
/// "nan" for the special values. Every writer of model numbers (the SWP
/// formatter, the editor's saves, SVG, CSV) prints through this.
[[nodiscard]] std::string shortestText(double v);

/// Appends shortestText(v) to `out`, without a temporary string.
void appendShortest(std::string& out, double v);

/// v to three significant digits, as printf's %.3g writes it ("0.312",
/// "1e-06"): the numbers of messages, which need not read back exactly.
[[nodiscard]] std::string threeDigits(double v);

/// The whole of `text` read as a decimal number, the form both the SWP
/// format and the command line take:
///   [+-]? (d+ (. d*)? | . d+) ([eE] [+-]? d+)?
/// nullopt for anything else: no hexadecimal ("0x1p3"), "inf", "nan",
/// blanks or trailing characters, and no number that rounds to infinity
/// or to a subnormal or zero while its digits are not all zero ("1e-400").
[[nodiscard]] std::optional<double> readDecimal(std::string_view text);

/// The length of the longest prefix of `text` of the decimal form above,
/// 0 if none; `malformed` when an exponent mark follows the digits without
/// digits of its own ("2e", "2e+").
struct DecimalPrefix {
    std::size_t length = 0;
    bool malformed = false;
};
[[nodiscard]] DecimalPrefix decimalPrefix(std::string_view text) noexcept;

}  // namespace swept
