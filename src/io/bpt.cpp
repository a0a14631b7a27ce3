#include "swept/io/bpt.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <optional>
#include <string>

#include "swept/curve/bspline.h"
#include "swept/io/printable.h"
#include "swept/math/number_range.h"
#include "swept/math/number_text.h"

namespace swept {

namespace {

/// A token shown in a message as the SWP parser shows one: 'abc', unsafe
/// bytes as \xNN (printableText), long tokens cut after 24 bytes.
std::string quoted(std::string_view text) {
    constexpr std::size_t kMax = 24;
    return "'" + printableText(text.substr(0, kMax)) + (text.size() > kMax ? "...'" : "'");
}

/// The rule of math/number_range.h in the words of the SWP parser's messages.
std::string acceptedRange() {
    static_assert(kSmallestMagnitude == 1e-30 && kLargestMagnitude == 1e30, "the text below states the range");
    return "swept takes 0 or a magnitude from 1e-30 to 1e30 (docs/swp-format.md, Numbers swept accepts)";
}

constexpr bool isBlank(char c) noexcept {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/// The fewest bytes a patch can take: "1 1" and 4 points of 3 numbers, 14
/// numbers of one digit with a blank after each.
constexpr std::size_t kSmallestPatchText = 28;

/// "1 patch", "32 patches".
std::string patchCount(std::size_t n) { return std::to_string(n) + (n == 1 ? " patch" : " patches"); }

/// Reads blank-separated tokens and records the first error.
class Reader {
public:
    Reader(std::string_view text, std::string_view fileName) : text_(text), file_(fileName) {}

    [[nodiscard]] bool failed() const noexcept { return !errors_.empty(); }
    std::vector<Diagnostic> takeErrors() { return std::move(errors_); }
    [[nodiscard]] std::size_t remaining() const noexcept { return text_.size() - pos_; }

    /// Skips blanks; true if a token follows.
    bool skip() {
        while (pos_ < text_.size() && isBlank(text_[pos_])) advance(1);
        return pos_ < text_.size();
    }
    [[nodiscard]] std::string_view token() const {
        std::size_t end = pos_;
        while (end < text_.size() && !isBlank(text_[end])) ++end;
        return text_.substr(pos_, end - pos_);
    }
    [[nodiscard]] SourceLoc loc() const noexcept { return {line_, column_}; }

    void fail(SourceLoc loc, std::string message) {
        if (!failed()) errors_.push_back({Diagnostic::Severity::Error, std::string(file_), loc, std::move(message)});
    }
    void failAtEnd(const std::string& what) { fail(loc(), "unexpected end of file: expected " + what); }

    /// A whole number in [lo, hi] (the count, a degree).
    std::optional<std::uint32_t> whole(const std::string& what, std::uint32_t lo, std::uint32_t hi,
                                       const std::string& atEnd) {
        const std::optional<std::string_view> numeral = numberToken(what, atEnd);
        if (!numeral) return std::nullopt;
        const SourceLoc at = loc();
        const std::string_view t = *numeral;
        if (decimalPrefix(t).length != t.size()) {
            fail(at, "expected " + what + " (a whole number), found " + quoted(t));
            return std::nullopt;
        }
        if (t.find_first_of(".eE") != std::string_view::npos) {
            fail(at, what + " must be a whole number, found " + quoted(t));
            return std::nullopt;
        }
        const bool negative = t[0] == '-' && t.find_first_not_of("-0") != std::string_view::npos;
        std::uint64_t value = 0;
        for (const char c : t) {
            if (negative) break;
            if (c < '0' || c > '9') continue;
            value = value * 10 + static_cast<std::uint64_t>(c - '0');
            if (value > hi) {
                fail(at, what + " is too large: " + quoted(t) + " (at most " + std::to_string(hi) + ")");
                return std::nullopt;
            }
        }
        if (negative || value < lo) {
            fail(at, what + " must be at least " + std::to_string(lo) + ", found " + quoted(t));
            return std::nullopt;
        }
        advance(t.size());
        return static_cast<std::uint32_t>(value);
    }

    /// A decimal number in the range swept accepts.
    std::optional<double> number(const std::string& what, const std::string& atEnd) {
        const std::optional<std::string_view> numeral = numberToken(what, atEnd);
        if (!numeral) return std::nullopt;
        const SourceLoc at = loc();
        const std::string_view t = *numeral;
        if (decimalPrefix(t).length != t.size()) {
            std::string why;
            if (t.find(',') != std::string_view::npos)
                why = " (numbers are separated by blanks, not commas)";
            else if (t.find_first_of("iInN") != std::string_view::npos)
                why = " (swept takes finite decimal numbers only)";
            fail(at, "expected " + what + ", found " + quoted(t) + why);
            return std::nullopt;
        }
        const std::optional<double> value = readDecimal(t);
        if (!value || !isAcceptedNumber(*value)) {
            fail(at, "number " + quoted(t) + " is out of range (" + what + "): " + acceptedRange());
            return std::nullopt;
        }
        advance(t.size());
        return *value;
    }

private:
    /// The token where a number is expected, or nullopt after an error: at
    /// the end of the text, or a number whose exponent has no digits.
    std::optional<std::string_view> numberToken(const std::string& what, const std::string& atEnd) {
        if (!skip()) {
            failAtEnd(what + atEnd);
            return std::nullopt;
        }
        const std::string_view t = token();
        const DecimalPrefix prefix = decimalPrefix(t);
        if (prefix.length > 0 && prefix.malformed) {
            fail(loc(), "malformed number " + quoted(t) + ": an exponent needs digits (" + what + ")");
            return std::nullopt;
        }
        return t;
    }

    void advance(std::size_t n) {
        for (std::size_t k = 0; k < n && pos_ < text_.size(); ++k, ++pos_) {
            if (text_[pos_] == '\n') {
                ++line_;
                column_ = 1;
            } else {
                ++column_;
            }
        }
    }

    std::string_view text_;
    std::string_view file_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int column_ = 1;
    std::vector<Diagnostic> errors_;
};

/// One patch (k of total, 1-based) into `patch`; false after an error.
bool readPatch(Reader& in, std::uint32_t k, std::uint32_t total, BezierPatch& patch) {
    const std::string which = "patch " + std::to_string(k) + " of " + std::to_string(total);
    const std::string given = " (" + patchCount(total) + " declared, " + std::to_string(k - 1) + " given)";
    const auto kMax = static_cast<std::uint32_t>(kMaxBSplineDegree);
    const auto n = in.whole("degree n (rows - 1) of " + which, 1, kMax, given);
    if (!n) return false;
    const auto m = in.whole("degree m (points per row - 1) of " + which, 1, kMax, given);
    if (!m) return false;
    patch.degreeU = static_cast<int>(*n);
    patch.degreeV = static_cast<int>(*m);
    const std::size_t rows = *n + 1, columns = *m + 1;
    patch.points.assign(rows * columns, Point3(0.0));  // at most 16², whatever the text holds
    static const char* const axes[] = {"x", "y", "z"};
    for (std::size_t i = 0; i < rows; ++i)
        for (std::size_t j = 0; j < columns; ++j) {
            const std::size_t index = i * columns + j;
            const std::string point = "point " + std::to_string(index + 1) + " of " + std::to_string(rows * columns) +
                                      " (row " + std::to_string(i + 1) + ", column " + std::to_string(j + 1) + ") of " +
                                      which;
            const std::string atEnd = " (" + std::to_string(index) + " of its points given)";
            for (int c = 0; c < 3; ++c) {
                const auto x = in.number("the " + std::string(axes[c]) + " coordinate of " + point, atEnd);
                if (!x) return false;
                patch.points[index][c] = *x;
            }
        }
    return true;
}

}  // namespace

BptResult readBpt(std::string_view text, std::string_view fileName) {
    // A UTF-8 byte order mark, as some editors write it, is not text.
    const std::size_t bom = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
    Reader in(text.substr(bom), fileName);
    BptResult result;
    if (!in.skip()) {
        in.fail(in.loc(), "the file is empty: expected the count of patches");
        result.errors = in.takeErrors();
        return result;
    }
    const auto total = in.whole("the count of patches", 0, 0x7fffffffu, "");
    if (total) {
        // Room for the declared patches, but no more than the rest of the
        // text can hold: a count of 2e9 reserves nothing it cannot fill.
        result.patches.reserve(std::min<std::size_t>(*total, in.remaining() / kSmallestPatchText + 1));
        for (std::uint32_t k = 1; k <= *total && !in.failed(); ++k) {
            BezierPatch patch;
            if (readPatch(in, k, *total, patch)) result.patches.push_back(std::move(patch));
        }
        if (!in.failed() && in.skip())
            in.fail(in.loc(), "expected the end of the file after " + patchCount(*total) + ", found " +
                                  quoted(in.token()) + " (more numbers than the count and degrees declare)");
    }
    if (in.failed()) {
        result.patches.clear();
        result.errors = in.takeErrors();
    }
    return result;
}

bool writeBpt(std::ostream& out, Span<const BezierPatch> patches) {
    std::string text;
    text += std::to_string(patches.size());
    text += '\n';
    for (const BezierPatch& patch : patches) {
        assert(validate(patch).ok() && !patch.rational());
        text += std::to_string(patch.degreeU) + ' ' + std::to_string(patch.degreeV) + '\n';
        for (const Point3& p : patch.points) {
            appendShortest(text, p.x);
            text += ' ';
            appendShortest(text, p.y);
            text += ' ';
            appendShortest(text, p.z);
            text += '\n';
        }
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    return static_cast<bool>(out);
}

}  // namespace swept
