// The text of a number: the shortest decimal that reads back as the same
// double.
#pragma once

#include <string>

namespace swept {

/// The shortest decimal text of v that std::from_chars (or strtod) reads
/// back as exactly v: std::to_chars without a format or precision, so
/// "0.1", "1e+100", "5e-324", "-0" for negative zero, "3" for 3.0, "inf" and
/// "nan" for the special values. Every writer of model numbers (the SWP
/// formatter, the editor's saves, SVG, CSV) prints through this.
[[nodiscard]] std::string shortestText(double v);

/// Appends shortestText(v) to `out`, without a temporary string.
void appendShortest(std::string& out, double v);

}  // namespace swept
