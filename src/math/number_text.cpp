#include "swept/math/number_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace swept {

namespace {

/// Longer than the longest shortest form of a double, "-2.2250738585072014e-308" (24).
constexpr int kBufferSize = 32;

}  // namespace

std::string threeDigits(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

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

DecimalPrefix decimalPrefix(std::string_view text) noexcept {
    const std::size_t n = text.size();
    auto digit = [&](std::size_t k) { return k < n && text[k] >= '0' && text[k] <= '9'; };
    std::size_t i = 0;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t digits = 0;
    while (digit(i)) ++i, ++digits;
    if (i < n && text[i] == '.') {
        ++i;
        while (digit(i)) ++i, ++digits;
    }
    if (digits == 0) return {};
    if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t k = i + 1;
        if (k < n && (text[k] == '+' || text[k] == '-')) ++k;
        if (!digit(k)) return {k, true};
        while (digit(k)) ++k;
        i = k;
    }
    return {i, false};
}

std::optional<double> readDecimal(std::string_view text) {
    const DecimalPrefix prefix = decimalPrefix(text);
    if (prefix.length == 0 || prefix.malformed || prefix.length != text.size()) return std::nullopt;
    // from_chars takes no '+'; the sign is applied after.
    std::string_view body = text;
    const bool negative = body[0] == '-';
    if (body[0] == '+' || body[0] == '-') body.remove_prefix(1);
    double v = 0.0;
    const auto r = std::from_chars(body.data(), body.data() + body.size(), v, std::chars_format::general);
    if (r.ec != std::errc() || r.ptr != body.data() + body.size() || !std::isfinite(v)) return std::nullopt;
    // A value that lost its digits to underflow is not the number written.
    const bool zeroDigits =
        body.substr(0, body.find_first_of("eE")).find_first_of("123456789") == std::string_view::npos;
    if (!zeroDigits && std::abs(v) < std::numeric_limits<double>::min()) return std::nullopt;
    return negative ? -v : v;
}

}  // namespace swept
