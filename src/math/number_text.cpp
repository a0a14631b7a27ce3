#include "swept/math/number_text.h"

#include <charconv>

namespace swept {

namespace {

/// Longer than the longest shortest form of a double, "-2.2250738585072014e-308" (24).
constexpr int kBufferSize = 32;

}  // namespace

void appendShortest(std::string& out, double v) {
    char buf[kBufferSize];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

std::string shortestText(double v) {
    std::string out;
    appendShortest(out, v);
    return out;
}

}  // namespace swept
