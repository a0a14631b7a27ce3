#include "swept/scene/swp_parse.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

#include "swept/curve/bspline.h"
#include "swept/math/number_text.h"

namespace swept {

namespace {

constexpr std::array<ObjectKind, 19> kKinds = {
    ObjectKind::Bez2,     ObjectKind::Bez3,     ObjectKind::Bsp2,    ObjectKind::Bsp3,     ObjectKind::Circ,
    ObjectKind::Srev,     ObjectKind::Gcyl,     ObjectKind::Bezier2, ObjectKind::Bezier3,  ObjectKind::BSpline2,
    ObjectKind::BSpline3, ObjectKind::Nurbs2,   ObjectKind::Nurbs3,  ObjectKind::Hermite2, ObjectKind::Hermite3,
    ObjectKind::Catmull2, ObjectKind::Catmull3, ObjectKind::Interp2, ObjectKind::Interp3};

/// The longest keyword, "bspline2".
constexpr std::size_t kMaxKeywordLength = 8;

constexpr std::uint32_t kMaxSteps = 0x7fffffffu;

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

bool startsNumber(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.'; }

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

std::string lowercase(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = lower(c);
    return out;
}

std::optional<ObjectKind> kindOfKeyword(std::string_view word) {
    for (ObjectKind k : kKinds) {
        const std::string_view kw = keywordOf(k);
        if (kw.size() != word.size()) continue;
        bool same = true;
        for (std::size_t i = 0; i < kw.size() && same; ++i) same = lower(word[i]) == kw[i];
        if (same) return k;
    }
    return std::nullopt;
}

/// Levenshtein distance for "did you mean" hints, only between short words
/// of similar length (anything else is no useful hint and would cost
/// length² per pair).
std::optional<std::size_t> editDistance(std::string_view a, std::string_view b) {
    constexpr std::size_t kMaxLength = 32;
    if (a.size() > kMaxLength || b.size() > kMaxLength) return std::nullopt;
    if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > 2) return std::nullopt;
    std::array<std::size_t, kMaxLength + 1> row{};
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

/// A piece of input shown in a message: 'abc', control and non-ASCII bytes
/// escaped as \xNN, long words cut.
std::string quoted(std::string_view text) {
    constexpr std::size_t kMax = 24;
    std::string s;
    for (char c : text.substr(0, kMax)) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (u < 0x20 || u >= 0x7f) {
            static const char* hex = "0123456789abcdef";
            s += "\\x";
            s += hex[u >> 4];
            s += hex[u & 15];
        } else {
            s += c;
        }
    }
    if (text.size() > kMax) s += "...";
    return "'" + s + "'";
}

/// "1 control point", "3 control points".
std::string count(std::size_t n, const std::string& noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string at(SourceLoc loc) { return std::to_string(loc.line) + ":" + std::to_string(loc.column); }

/// Where '#' starts a comment. The course's program reads any non-blank
/// character as a point delimiter and any word as a name, so to keep course
/// files meaning what they mean there, '#' is a comment only where the
/// course could not read it: where an object keyword or a number is
/// expected, and at an opening delimiter unless a number follows it
/// ("#1 2#" is a point, "# text" and "#text" are comments).
enum class Comments {
    Allowed,       ///< keyword, option and number positions
    UnlessNumber,  ///< opening delimiter
    None,          ///< names and closing delimiters: '#' is an ordinary character
};

/// Reads the text the way the course's C++ `>>` extraction does: blanks
/// separate tokens, numbers end at the first character that cannot continue
/// them.
class Scanner {
public:
    explicit Scanner(std::string_view text) : text_(text) {}

    [[nodiscard]] SourceLoc loc() const { return {line_, column_}; }
    /// Byte offset of the current position in the text.
    [[nodiscard]] std::size_t offset() const { return pos_; }
    [[nodiscard]] bool atEnd() const { return pos_ >= text_.size(); }
    /// Where the first comment was, if any.
    [[nodiscard]] std::optional<SourceLoc> firstComment() const { return firstComment_; }

    /// Skips blanks (and comments where `comments` allows); true if a
    /// non-blank character follows.
    bool skip(Comments comments) {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (isBlank(c)) {
                advance(1);
            } else if (c == '#' && commentHere(comments)) {
                if (!firstComment_) firstComment_ = loc();
                while (pos_ < text_.size() && text_[pos_] != '\n') advance(1);
            } else {
                return true;
            }
        }
        return false;
    }

    [[nodiscard]] char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }

    /// The run of non-blank characters at the current position.
    [[nodiscard]] std::string_view peekWord() const {
        std::size_t end = pos_;
        while (end < text_.size() && !isBlank(text_[end])) ++end;
        return text_.substr(pos_, end - pos_);
    }

    std::string_view readWord() {
        const std::string_view w = peekWord();
        advance(w.size());
        return w;
    }

    /// The object keyword standing at the current position as a whole word,
    /// if any; looks at no more than kMaxKeywordLength + 1 bytes.
    [[nodiscard]] std::optional<ObjectKind> keywordHere() const {
        std::size_t end = pos_;
        while (end < text_.size() && !isBlank(text_[end])) {
            if (++end - pos_ > kMaxKeywordLength) return std::nullopt;
        }
        return kindOfKeyword(text_.substr(pos_, end - pos_));
    }

    /// A number at the current position: the longest prefix of the form
    /// [+-]? (d+ (. d*)? | . d+) ([eE] [+-]? d+)?, as `>>` reads it.
    /// `malformed` when an exponent mark follows without digits ("2e"),
    /// where `>>` fails.
    struct NumberText {
        std::size_t length = 0;
        bool malformed = false;
    };
    [[nodiscard]] NumberText scanNumber() const {
        std::size_t i = pos_;
        const std::size_t n = text_.size();
        auto digit = [&](std::size_t k) { return k < n && text_[k] >= '0' && text_[k] <= '9'; };
        if (i < n && (text_[i] == '+' || text_[i] == '-')) ++i;
        std::size_t digits = 0;
        while (digit(i)) ++i, ++digits;
        if (i < n && text_[i] == '.') {
            ++i;
            while (digit(i)) ++i, ++digits;
        }
        if (digits == 0) return {};
        if (i < n && (text_[i] == 'e' || text_[i] == 'E')) {
            std::size_t k = i + 1;
            if (k < n && (text_[k] == '+' || text_[k] == '-')) ++k;
            if (!digit(k)) return {k - pos_, true};
            while (digit(k)) ++k;
            i = k;
        }
        return {i - pos_, false};
    }

    [[nodiscard]] std::string_view rest(std::size_t length) const { return text_.substr(pos_, length); }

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

private:
    [[nodiscard]] bool commentHere(Comments comments) const {
        switch (comments) {
            case Comments::Allowed:
                return true;
            case Comments::UnlessNumber:
                return pos_ + 1 >= text_.size() || !startsNumber(text_[pos_ + 1]);
            case Comments::None:
                return false;
        }
        return false;
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int column_ = 1;
    std::optional<SourceLoc> firstComment_;
};

/// Thrown inside one object's parse to abandon it; caught per object.
struct ObjectAbandoned {};

class Parser {
public:
    Parser(std::string_view text, std::string_view fileName) : in_(text), file_(fileName) {
        // A UTF-8 byte order mark, as some editors write it.
        if (text.substr(0, 3) == "\xEF\xBB\xBF") {
            in_.advance(3);
            extension({1, 1}, "the file starts with a UTF-8 byte order mark, which the course's program rejects");
        }
    }

    ParseResult run() {
        while (!capped_ && in_.skip(Comments::Allowed)) {
            try {
                parseObject();
            } catch (const ObjectAbandoned&) {
                // Later references to a broken object would only repeat its error.
                if (!pendingName_.empty()) broken_.push_back(pendingName_);
                resync();
            }
            pendingName_.clear();
        }
        resolveReferences();
        if (const auto c = in_.firstComment())
            extension(*c, "the model uses '#' comments, which the course's program rejects");
        if (result_.errors.empty()) result_.model = std::move(model_);
        return std::move(result_);
    }

private:
    // --- diagnostics --------------------------------------------------------
    void report(std::vector<Diagnostic>& list, Diagnostic::Severity s, SourceLoc loc, std::string message) {
        list.push_back({s, std::string(file_), loc, std::move(message)});
    }
    /// Records an error; past kMaxParseErrors, one last error says so and
    /// the parser stops.
    void error(SourceLoc loc, std::string message) {
        if (capped_) return;
        if (result_.errors.size() == kMaxParseErrors) {
            capped_ = true;
            report(result_.errors, Diagnostic::Severity::Error, loc,
                   "too many errors (" + std::to_string(kMaxParseErrors) + " reported); stopping here");
            return;
        }
        report(result_.errors, Diagnostic::Severity::Error, loc, std::move(message));
    }
    void warning(SourceLoc loc, std::string message) {
        report(result_.warnings, Diagnostic::Severity::Warning, loc, std::move(message));
    }
    void extension(SourceLoc loc, std::string message) {
        report(result_.extensions, Diagnostic::Severity::Note, loc, std::move(message));
    }
    [[noreturn]] void fail(SourceLoc loc, std::string message) {
        error(loc, std::move(message));
        throw ObjectAbandoned{};
    }
    [[noreturn]] void failAtEnd(const std::string& what) {
        fail(in_.loc(), "unexpected end of file: expected " + what);
    }

    /// Skips to the next object keyword (outside comments).
    void resync() {
        while (in_.skip(Comments::Allowed)) {
            if (in_.keywordHere()) return;
            in_.readWord();
        }
    }

    // --- fields -------------------------------------------------------------
    /// A whole number in [lo, hi], where `>> unsigned` would read one.
    std::uint32_t expectWhole(const std::string& what, std::uint32_t lo, std::uint32_t hi, SourceLoc& loc,
                              const std::string& hint = {}) {
        if (!in_.skip(Comments::Allowed)) failAtEnd(what);
        loc = in_.loc();
        const Scanner::NumberText number = in_.scanNumber();
        if (number.length == 0)
            fail(loc, "expected " + what + " (a whole number), found " + quoted(in_.peekWord()) + hint);
        const std::string_view lexeme = in_.rest(number.length);
        if (number.malformed || lexeme.find_first_of(".eE") != std::string_view::npos)
            fail(loc, what + " must be a whole number, found " + quoted(lexeme) + hint);
        if (lexeme[0] == '-' && lexeme.find_first_not_of("-0") != std::string_view::npos)
            fail(loc, what + (lo == 0 ? " must not be negative" : " must be at least " + std::to_string(lo)) +
                          ", found " + quoted(lexeme));
        std::uint64_t value = 0;
        for (char c : lexeme) {
            if (c < '0' || c > '9') continue;
            value = value * 10 + static_cast<std::uint64_t>(c - '0');
            if (value > hi)
                fail(loc, what + " is too large: " + quoted(lexeme) + " (at most " + std::to_string(hi) + ")");
        }
        if (value < lo) fail(loc, what + " must be at least " + std::to_string(lo) + ", found " + quoted(lexeme));
        in_.advance(number.length);
        return static_cast<std::uint32_t>(value);
    }

    /// A finite decimal number. `hint` is added when something else stands there;
    /// `span` (if given) receives where the number's text is.
    double expectNumber(const std::string& what, const std::string& hint = {}, TextSpan* span = nullptr) {
        if (!in_.skip(Comments::Allowed)) failAtEnd(what);
        const SourceLoc loc = in_.loc();
        const Scanner::NumberText number = in_.scanNumber();
        if (number.length == 0) {
            const std::string_view word = in_.peekWord();
            std::string why = hint;
            if (!word.empty() && word[0] == ',')
                why = " (numbers are separated by blanks, not commas)";
            else if (in_.keywordHere())
                why = " (a number is missing before the next object)";
            fail(loc, "expected " + what + ", found " + quoted(word) + why);
        }
        const std::string lexeme(in_.rest(number.length));
        if (number.malformed)
            fail(loc, "malformed number " + quoted(lexeme) + ": an exponent needs digits (" + what + ")");
        errno = 0;
        const double value = std::strtod(lexeme.c_str(), nullptr);
        // strtod reports underflow as ERANGE too; tiny values are fine.
        if ((errno == ERANGE && std::abs(value) > 1.0) || !std::isfinite(value))
            fail(loc, "number " + quoted(lexeme) + " is out of range (" + what + ")");
        if (span) *span = {in_.offset(), number.length};
        in_.advance(number.length);
        return value;
    }

    /// One control point: a delimiter, 2 or 3 numbers, a delimiter (§6.3).
    /// `text` receives where its coordinates are written.
    Point3 expectPoint(const SwpObject& obj, const std::string& label, std::size_t index, std::size_t total, int dims,
                       PointSpan& text) {
        const std::string which =
            "control point " + std::to_string(index + 1) + " of " + std::to_string(total) + " of " + label;
        if (!in_.skip(Comments::UnlessNumber))
            failAtEnd(which + " (" + count(total, "control point") + " declared, " + std::to_string(index) + " given)");
        const SourceLoc openLoc = in_.loc();
        if (in_.keywordHere())
            fail(openLoc, label + " declares " + count(total, "control point") + " but only " + std::to_string(index) +
                              " come before " + quoted(in_.peekWord()));
        in_.advance(1);  // the opening delimiter, whatever it is
        static const char* axes[] = {"x", "y", "z"};
        const std::string coordinates =
            " (a " + std::string(keywordOf(obj.kind)) + " point has " + std::to_string(dims) + " coordinates)";
        Point3 p{0.0};
        text.dims = dims;
        for (int k = 0; k < dims; ++k)
            p[k] = expectNumber(std::string(axes[k]) + " coordinate of " + which, k > 0 ? coordinates : "",
                                &text.coords[static_cast<std::size_t>(k)]);
        if (!in_.skip(Comments::None)) failAtEnd("the closing delimiter of " + which);
        const SourceLoc closeLoc = in_.loc();
        const char close = in_.peek();
        if (startsNumber(close))
            fail(closeLoc, "expected the closing delimiter of " + which + " after its " + std::to_string(dims) +
                               " coordinates, found " + quoted(in_.peekWord()) + coordinates);
        if (close == ',')
            fail(closeLoc, "expected the closing delimiter of " + which +
                               ", found ',' (numbers are separated by blanks, not commas)");
        if (in_.keywordHere()) fail(closeLoc, which + " has no closing delimiter before " + quoted(in_.peekWord()));
        if (close == '[' || close == '(' || close == '{' || close == '<')
            warning(closeLoc, which + " (opened at " + at(openLoc) + ") has no closing delimiter; '" +
                                  std::string(1, close) +
                                  "' is taken as its end, as the course's program does (add the missing one)");
        in_.advance(1);
        return p;
    }

    /// COUNT control points into obj.points, with where their numbers are.
    void expectPoints(SwpObject& obj, const std::string& label, std::uint32_t total, int dims) {
        obj.points.reserve(std::min<std::size_t>(total, 1u << 16));
        obj.pointText.reserve(obj.points.capacity());
        for (std::size_t i = 0; i < total; ++i) {
            PointSpan text;
            obj.points.push_back(expectPoint(obj, label, i, total, dims, text));
            obj.pointText.push_back(text);
        }
    }

    NameRef expectRef(const std::string& what) {
        if (!in_.skip(Comments::None)) failAtEnd(what);
        NameRef r;
        r.loc = in_.loc();
        r.name = std::string(in_.readWord());
        return r;
    }

    // --- objects ------------------------------------------------------------
    [[noreturn]] void unknownKeyword(SourceLoc loc, std::string_view word) {
        std::string message = "unknown object type " + quoted(word) +
                              "; expected bez2, bez3, bsp2, bsp3, circ, srev or gcyl, or one of swept's "
                              "bezier, bspline, nurbs, hermite, catmull or interp (each with 2 or 3)";
        const std::string lowered = lowercase(word);
        if (lowered.rfind("cmr", 0) == 0) {
            message += " (swept writes Catmull-Rom splines as catmull2 and catmull3)";
        } else {
            std::size_t best = 3;
            std::string_view suggestion;
            for (ObjectKind k : kKinds) {
                const auto d = editDistance(lowered, keywordOf(k));
                if (d && *d < best) best = *d, suggestion = keywordOf(k);
            }
            if (!suggestion.empty()) message += " (did you mean '" + std::string(suggestion) + "'?)";
        }
        // The next word is most likely the object's name: surfaces that use
        // it should not report it again as undefined.
        if (in_.skip(Comments::None) && !in_.keywordHere()) pendingName_ = std::string(in_.peekWord());
        fail(loc, message);
    }

    void parseObject() {
        SwpObject obj;
        obj.loc = in_.loc();
        const std::string_view word = in_.readWord();
        const auto kind = kindOfKeyword(word);
        if (!kind) unknownKeyword(obj.loc, word);
        obj.kind = *kind;
        if (word != keywordOf(obj.kind))
            extension(obj.loc, "keyword " + quoted(word) + " is not lowercase; the course's program rejects it");
        const std::string kw(keywordOf(obj.kind));

        if (!in_.skip(Comments::None)) failAtEnd("a name after '" + kw + "'");
        obj.nameLoc = in_.loc();
        obj.name = std::string(in_.readWord());
        pendingName_ = obj.name;
        const std::string label = labelOf(obj);
        // "bez2 20 4 ..." forgets the name: say so where it shows.
        const std::string nameHint = (startsNumber(obj.name[0]) && obj.name != ".")
                                         ? " (is the name missing? " + quoted(obj.name) + " stands where the name goes)"
                                         : "";

        switch (obj.kind) {
            case ObjectKind::Bez2:
            case ObjectKind::Bez3:
            case ObjectKind::Bsp2:
            case ObjectKind::Bsp3: {
                SourceLoc stepsLoc, countLoc;
                obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                const std::uint32_t total =
                    expectWhole("the number of control points of " + label, 0, 0xffffffffu, countLoc, nameHint);
                const int dims = (obj.kind == ObjectKind::Bez2 || obj.kind == ObjectKind::Bsp2) ? 2 : 3;
                expectPoints(obj, label, total, dims);
                checkPointCount(obj, label, total, countLoc);
                break;
            }
            case ObjectKind::Circ: {
                SourceLoc stepsLoc;
                obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                obj.radius = expectNumber("the radius of " + label);
                break;
            }
            case ObjectKind::Srev: {
                SourceLoc stepsLoc;
                obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                if (obj.steps < 3)
                    warning(stepsLoc, label + " has " + count(obj.steps, "step") +
                                          "; a surface of revolution needs at least 3 to enclose anything");
                obj.profile = expectRef("the profile curve of " + label);
                break;
            }
            case ObjectKind::Gcyl:
                obj.profile = expectRef("the profile curve of " + label);
                obj.sweep = expectRef("the sweep curve of " + label);
                break;
            default: {  // swept's curve kinds
                extension(obj.loc, "'" + kw + "' is a swept curve type; the course's program rejects it");
                SourceLoc stepsLoc, degreeLoc, countLoc;
                obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                if (hasDegree(obj.kind))
                    obj.degree = expectWhole("the DEGREE of " + label, 1, static_cast<std::uint32_t>(kMaxBSplineDegree),
                                             degreeLoc, nameHint);
                const std::uint32_t total =
                    expectWhole("the number of control points of " + label, 0, 0xffffffffu, countLoc, nameHint);
                const int dims = isPlanarCurve(obj.kind) ? 2 : 3;
                expectPoints(obj, label, total, dims);
                checkSweptPointCount(obj, label, total, countLoc);
                break;
            }
        }
        parseOptions(obj, label);
        declare(std::move(obj));
    }

    /// COUNT rules of swept's curve kinds (docs/swp-format.md).
    void checkSweptPointCount(const SwpObject& obj, const std::string& label, std::uint32_t total, SourceLoc loc) {
        const std::uint32_t p = obj.degree;
        switch (obj.kind) {
            case ObjectKind::Bezier2:
            case ObjectKind::Bezier3:
                if (total < p + 1 || (total - 1) % p != 0) {
                    const std::string d = std::to_string(p);
                    error(loc, label + " has " + count(total, "control point") + "; a piecewise Bezier of degree " + d +
                                   " needs " + d + "k+1 (" + std::to_string(p + 1) + ", " + std::to_string(2 * p + 1) +
                                   ", " + std::to_string(3 * p + 1) + ", ...)");
                }
                break;
            case ObjectKind::BSpline2:
            case ObjectKind::BSpline3:
            case ObjectKind::Nurbs2:
            case ObjectKind::Nurbs3:
                if (total < p + 1)
                    error(loc, label + " has " + count(total, "control point") + "; a B-spline of degree " +
                                   std::to_string(p) + " needs at least " + std::to_string(p + 1));
                break;
            case ObjectKind::Hermite2:
            case ObjectKind::Hermite3:
                if (total < 4 || total % 2 != 0)
                    error(loc, label + " has " + std::to_string(total) +
                                   " points and tangents; a Hermite spline takes them in pairs (a point, then its "
                                   "tangent), at least 2 pairs: an even COUNT of 4 or more");
                break;
            default: {  // catmull, interp
                if (total < 2) {
                    error(loc, label + " has " + count(total, "point") + "; a spline through points needs at least 2");
                    break;
                }
                // Catmull-Rom skips repeated points (a closed one also a last
                // point equal to the first): what remains must still be a curve.
                const bool catmull = obj.kind == ObjectKind::Catmull2 || obj.kind == ObjectKind::Catmull3;
                std::size_t distinct = 1;
                for (std::size_t i = 1; i < obj.points.size(); ++i) distinct += obj.points[i] != obj.points[i - 1];
                if (catmull && obj.points.size() > 1 && obj.points.back() == obj.points.front()) --distinct;
                if (catmull && distinct < 2)
                    error(loc, label + " has no two distinct points; a Catmull-Rom spline needs at least 2");
                break;
            }
        }
    }

    void checkPointCount(const SwpObject& obj, const std::string& label, std::uint32_t total, SourceLoc loc) {
        const bool bezier = obj.kind == ObjectKind::Bez2 || obj.kind == ObjectKind::Bez3;
        if (bezier && (total < 4 || (total - 1) % 3 != 0)) {
            const std::uint32_t below = total < 4 ? 1 : 3 * ((total - 1) / 3) + 1;
            const std::uint32_t above = below + 3 > 4 ? below + 3 : 4;
            const std::string fix =
                total < 4 ? "add " + std::to_string(4 - total)
                          : "remove " + std::to_string(total - below) + " or add " + std::to_string(above - total);
            error(loc, label + " has " + count(total, "control point") +
                           "; a piecewise cubic Bezier needs 3k+1 (4, 7, 10, ...): " + fix);
        } else if (!bezier && total < 4) {
            error(loc, label + " has " + count(total, "control point") + "; a cubic B-spline needs at least 4");
        }
    }

    /// The options an object of this kind takes, in the order messages list them.
    static std::vector<std::string_view> optionsOf(ObjectKind kind) {
        switch (kind) {
            case ObjectKind::Srev:
                return {"axis"};
            case ObjectKind::Gcyl:
                return {"frames", "up"};
            case ObjectKind::Circ:
                return {"frames", "up", "center", "tolerance"};
            case ObjectKind::BSpline2:
            case ObjectKind::BSpline3:
                return {"frames", "up", "tolerance", "knots"};
            case ObjectKind::Nurbs2:
            case ObjectKind::Nurbs3:
                return {"frames", "up", "tolerance", "knots", "weights"};
            case ObjectKind::Catmull2:
            case ObjectKind::Catmull3:
                return {"frames", "up", "tolerance", "param", "closed"};
            case ObjectKind::Interp2:
            case ObjectKind::Interp3:
                return {"frames", "up", "tolerance", "closed"};
            default:
                return {"frames", "up", "tolerance"};
        }
    }

    /// "frames=, up= or tolerance=".
    static std::string listOptions(const std::vector<std::string_view>& keys) {
        std::string out;
        for (std::size_t i = 0; i < keys.size(); ++i) {
            if (i > 0) out += i + 1 == keys.size() ? " or " : ", ";
            out += std::string(keys[i]) + "=";
        }
        return out;
    }

    /// The kinds an option applies to, for messages.
    static const char* ownersOf(std::string_view key) {
        if (key == "axis") return "srev";
        if (key == "center") return "circ";
        if (key == "frames" || key == "up") return "curves and gcyl";
        if (key == "tolerance") return "curves";
        if (key == "knots") return "bspline and nurbs";
        if (key == "weights") return "nurbs";
        if (key == "param") return "catmull";
        return "catmull and interp";  // closed
    }

    /// key=value options after the fields (docs/swp-format.md).
    void parseOptions(SwpObject& obj, const std::string& label) {
        static const std::vector<std::string_view> kAll = {"frames", "up",      "axis",  "center", "tolerance",
                                                           "knots",  "weights", "param", "closed"};
        std::map<std::string, SourceLoc> seen;
        const std::vector<std::string_view> takes = optionsOf(obj.kind);
        while (!capped_ && in_.skip(Comments::Allowed)) {
            if (in_.keywordHere()) break;
            const std::string_view word = in_.peekWord();
            const std::size_t eq = word.find('=');
            if (eq == std::string_view::npos) break;
            const SourceLoc loc = in_.loc();
            in_.readWord();
            const std::string key = lowercase(word.substr(0, eq));
            const std::string value = lowercase(word.substr(eq + 1));
            const SourceLoc valueLoc{loc.line, loc.column + static_cast<int>(eq) + 1};
            extension(loc, "option " + quoted(word) + " is a swept extension; the course's program rejects it");
            if (const auto first = seen.find(key); first != seen.end()) {
                error(loc, "option " + key + "= is given twice for " + label + " (first at " + at(first->second) + ")");
                continue;
            }
            seen.emplace(key, loc);
            const bool known = std::find(kAll.begin(), kAll.end(), key) != kAll.end();
            const bool applies = std::find(takes.begin(), takes.end(), key) != takes.end();
            if (!known) {
                error(loc, "unknown option " + quoted(key) + " for " + label + "; it takes " + listOptions(takes));
            } else if (!applies) {
                error(loc, key + "= applies only to " + ownersOf(key) + "; " + label + " takes " + listOptions(takes));
            } else {
                applyOption(obj, label, key, value, valueLoc);
            }
        }
        checkKnotsAndWeights(obj, label);
    }

    void applyOption(SwpObject& obj, const std::string& label, const std::string& key, const std::string& value,
                     SourceLoc valueLoc) {
        if (key == "frames") {
            if (const auto mode = parseFrameMode(value))
                obj.frames = mode;
            else
                error(valueLoc, "frames= of " + label + " must be rmf, mit or frenet, found " + quoted(value));
        } else if (key == "axis") {
            if (value == "x")
                obj.axis = Axis::X;
            else if (value == "y")
                obj.axis = Axis::Y;
            else if (value == "z")
                obj.axis = Axis::Z;
            else
                error(valueLoc, "axis= of " + label + " must be x, y or z, found " + quoted(value));
        } else if (key == "tolerance") {
            std::string problem;
            const auto v = parseList(value, problem);
            if (!v || v->size() != 1 || !((*v)[0] > 0.0))
                error(valueLoc, "tolerance= of " + label + " must be one positive number (a distance in model units)" +
                                    ", found " + quoted(value));
            else
                obj.tolerance = (*v)[0];
        } else if (key == "param") {
            if (value == "uniform")
                obj.param = SplineParam::Uniform;
            else if (value == "chordal")
                obj.param = SplineParam::Chordal;
            else if (value == "centripetal")
                obj.param = SplineParam::Centripetal;
            else
                error(valueLoc,
                      "param= of " + label + " must be uniform, chordal or centripetal, found " + quoted(value));
        } else if (key == "closed") {
            closedLoc_ = valueLoc;
            if (value == "yes" || value == "true" || value == "1")
                obj.closed = true;
            else if (value == "no" || value == "false" || value == "0")
                obj.closed = false;
            else
                error(valueLoc, "closed= of " + label + " must be yes or no, found " + quoted(value));
        } else if (key == "knots") {
            if (value == "clamped") {
                obj.knotMode = KnotMode::Clamped;
            } else if (value == "uniform") {
                obj.knotMode = KnotMode::Uniform;
            } else if (value == "closed") {
                obj.knotMode = KnotMode::Closed;
            } else {
                std::string problem;
                const auto v = parseList(value, problem);
                if (!v) {
                    error(valueLoc, "knots= of " + label +
                                        " must be clamped, uniform, closed or a list of numbers separated by commas; " +
                                        problem);
                    return;
                }
                obj.knotMode = KnotMode::Explicit;
                obj.knots = *v;
                knotsLoc_ = valueLoc;
            }
        } else if (key == "weights") {
            std::string problem;
            const auto v = parseList(value, problem);
            if (!v) {
                error(valueLoc, "weights= of " + label + " must be numbers separated by commas; " + problem);
                return;
            }
            obj.weights = *v;
            weightsLoc_ = valueLoc;
        } else {
            const int dims = key == "up" ? 3 : 2;
            const char* example = key == "up" ? "up=0,1,0" : "center=-2,0";
            std::string problem;
            const auto v = parseVector(value, dims, problem);
            if (!v)
                error(valueLoc, key + "= of " + label + " must be " + (dims == 3 ? "three" : "two") +
                                    " numbers separated by commas, like " + example + "; " + problem);
            else if (key == "up" && !(glm::length(*v) > 0.0))
                error(valueLoc, "up= of " + label + " must not be the zero vector");
            else if (key == "up")
                obj.up = *v;
            else
                obj.center = {v->x, v->y};
        }
    }

    /// The knot vector and weights of a bspline/nurbs against its points:
    /// The NURBS Book §2.2 (m + 1 = n + p + 2 non-decreasing knots, none
    /// repeated more than p + 1 times, a non-empty domain) and positive weights.
    void checkKnotsAndWeights(const SwpObject& obj, const std::string& label) {
        const std::size_t n = obj.points.size();
        if (obj.closed) {
            std::size_t distinct = 1;
            for (std::size_t i = 1; i < n; ++i) distinct += obj.points[i] != obj.points[i - 1];
            if (n > 1 && obj.points.back() == obj.points.front()) --distinct;
            if (n >= 2 && distinct < 3)
                error(closedLoc_, label + " is closed but has " + std::to_string(distinct) +
                                      " distinct points; a closed spline needs at least 3");
        }
        const std::size_t p = obj.degree;
        if (obj.knotMode == KnotMode::Explicit) {
            const std::vector<double>& U = obj.knots;
            if (U.size() != n + p + 1) {
                error(knotsLoc_, label + " has " + count(U.size(), "knot") + "; degree " + std::to_string(p) +
                                     " with " + count(n, "control point") + " needs " + std::to_string(n + p + 1) +
                                     " (points + degree + 1)");
            } else {
                const double range = U.back() - U.front();
                std::size_t run = 1;
                bool valid = true;
                for (std::size_t i = 1; i < U.size() && valid; ++i) {
                    valid = false;
                    if (U[i] < U[i - 1]) {
                        error(knotsLoc_, "knot " + std::to_string(i + 1) + " of " + label + " is smaller than knot " +
                                             std::to_string(i) + ": knots must not decrease");
                        break;
                    }
                    run = U[i] == U[i - 1] ? run + 1 : 1;
                    if (run > p + 1) {
                        error(knotsLoc_, "knot value " + shortestText(U[i]) + " of " + label + " is repeated " +
                                             std::to_string(run) + " times; degree " + std::to_string(p) +
                                             " allows at most " + std::to_string(p + 1));
                        break;
                    }
                    valid = true;
                }
                if (valid && n >= p + 1 && !(U[n] > U[p]))
                    error(knotsLoc_, label + " has an empty domain: knots " + std::to_string(p + 1) + " and " +
                                         std::to_string(n + 1) + " are equal" +
                                         (range > 0.0 ? "" : " (all knots are equal)"));
            }
        }
        if (!obj.weights.empty()) {
            if (obj.weights.size() != n) {
                error(weightsLoc_, label + " has " + count(obj.weights.size(), "weight") + " for " +
                                       count(n, "control point") + "; give one weight per point");
            } else {
                for (std::size_t i = 0; i < n; ++i) {
                    if (!(obj.weights[i] > 0.0)) {
                        error(weightsLoc_, "weight " + std::to_string(i + 1) + " of " + label +
                                               " must be positive (a NURBS needs weights > 0)");
                        break;
                    }
                }
            }
        }
    }

    /// Comma-separated finite numbers.
    static std::optional<std::vector<double>> parseList(const std::string& text, std::string& problem) {
        std::vector<double> out;
        std::size_t pos = 0;
        while (true) {
            const std::size_t end = std::min(text.find(',', pos), text.size());
            const std::string part = text.substr(pos, end - pos);
            char* stop = nullptr;
            errno = 0;
            const double x = std::strtod(part.c_str(), &stop);
            if (part.empty() || stop != part.c_str() + part.size()) {
                problem = "found " + quoted(part.empty() ? text : part);
                return std::nullopt;
            }
            if ((errno == ERANGE && std::abs(x) > 1.0) || !std::isfinite(x)) {
                problem = "number " + quoted(part) + " is out of range";
                return std::nullopt;
            }
            out.push_back(x);
            if (end == text.size()) break;
            pos = end + 1;
        }
        return out;
    }

    static std::optional<Vec3> parseVector(const std::string& text, int dims, std::string& problem) {
        Vec3 v{0.0};
        std::size_t pos = 0;
        for (int k = 0; k < dims; ++k) {
            const std::size_t end = k + 1 < dims ? text.find(',', pos) : text.size();
            if (end == std::string::npos) {
                problem = "found " + quoted(text);
                return std::nullopt;
            }
            const std::string part = text.substr(pos, end - pos);
            char* stop = nullptr;
            errno = 0;
            const double x = std::strtod(part.c_str(), &stop);
            if (part.empty() || stop != part.c_str() + part.size()) {
                problem = "found " + quoted(text);
                return std::nullopt;
            }
            if ((errno == ERANGE && std::abs(x) > 1.0) || !std::isfinite(x)) {
                problem = "number " + quoted(part) + " is out of range";
                return std::nullopt;
            }
            v[k] = x;
            pos = end + 1;
        }
        return v;
    }

    void declare(SwpObject obj) {
        if (!obj.anonymous()) {
            const auto it = names_.find(obj.name);
            if (it != names_.end()) {
                const SwpObject& first = model_.objects[it->second];
                error(obj.nameLoc, "name '" + obj.name + "' is already used by the " +
                                       std::string(keywordOf(first.kind)) + " at " + at(first.nameLoc));
            } else {
                names_.emplace(obj.name, model_.objects.size());
            }
        }
        model_.objects.push_back(std::move(obj));
    }

    /// Resolves srev/gcyl references to earlier curves (no forward references).
    void resolveReferences() {
        for (std::size_t i = 0; i < model_.objects.size() && !capped_; ++i) {
            SwpObject& obj = model_.objects[i];
            const std::string label = labelOf(obj);
            if (obj.kind == ObjectKind::Srev || obj.kind == ObjectKind::Gcyl) {
                resolve(obj.profile, i, label, "profile", true);
                if (obj.kind == ObjectKind::Gcyl) resolve(obj.sweep, i, label, "sweep", false);
            }
        }
    }

    void resolve(NameRef& ref, std::size_t user, const std::string& label, const char* role, bool mustBePlanar) {
        const std::string what = std::string("the ") + role + " of " + label;
        if (ref.name == ".") {
            error(ref.loc, what + " is '.', which is anonymous and cannot be referred to; give the curve a name");
            return;
        }
        const auto it = names_.find(ref.name);
        if (it == names_.end()) {
            if (std::find(broken_.begin(), broken_.end(), ref.name) != broken_.end())
                return;  // already reported where that curve broke
            std::string message = what + " refers to '" + ref.name + "', which is not defined";
            std::size_t best = 3;
            std::string suggestion;
            for (const auto& [name, index] : names_) {
                if (index >= user || !isCurve(model_.objects[index].kind)) continue;
                const auto d = editDistance(ref.name, name);
                if (d && *d < best) best = *d, suggestion = name;
            }
            if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
            error(ref.loc, message);
            return;
        }
        const SwpObject& target = model_.objects[it->second];
        const std::string where = at(target.nameLoc);
        if (it->second == user) {
            error(ref.loc, what + " refers to itself; it must name a curve defined before it");
            return;
        }
        if (it->second > user) {
            error(ref.loc, what + " refers to '" + ref.name + "', which is defined only later, at " + where +
                               "; curves must be defined before the surfaces that use them");
            return;
        }
        if (!isCurve(target.kind)) {
            error(ref.loc, what + " refers to '" + ref.name + "', the " + std::string(keywordOf(target.kind)) + " at " +
                               where + ", which is a surface, not a curve");
            return;
        }
        if (mustBePlanar && !isPlanarCurve(target.kind)) {
            const std::string targetKeyword(keywordOf(target.kind));
            std::string message = "the profile of " + label + " must be a 2D curve (" +
                                  (isCourseKind(target.kind) ? "bez2, bsp2 or circ" : "circ or a kind ending in 2") +
                                  "), but '" + ref.name + "' at " + where + " is a " + targetKeyword;
            bool flat = !target.points.empty();
            for (const Point3& p : target.points) flat = flat && p.z == 0.0;
            if (flat)
                message +=
                    " (all its z are 0: write it as a " + targetKeyword.substr(0, targetKeyword.size() - 1) + "2)";
            error(ref.loc, message);
            return;
        }
        ref.object = it->second;
    }

    Scanner in_;
    std::string_view file_;
    ParseResult result_;
    SwpModel model_;
    std::map<std::string, std::size_t, std::less<>> names_;
    std::string pendingName_;          ///< name of the object being parsed
    SourceLoc knotsLoc_;               ///< of the value of the current object's knots= list
    SourceLoc weightsLoc_;             ///< of the value of the current object's weights=
    SourceLoc closedLoc_;              ///< of the value of the current object's closed=
    std::vector<std::string> broken_;  ///< names of objects abandoned on an error
    bool capped_ = false;              ///< kMaxParseErrors reached
};

}  // namespace

ParseResult parseSwp(std::string_view text, std::string_view fileName) { return Parser(text, fileName).run(); }

}  // namespace swept
