#include "swept/scene/swp_parse.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

namespace swept {

// ---------------------------------------------------------------------------
// Model helpers

std::string formatDiagnostic(const Diagnostic& d) {
    const char* severity = d.severity == Diagnostic::Severity::Error     ? "error"
                           : d.severity == Diagnostic::Severity::Warning ? "warning"
                                                                         : "note";
    return d.file + ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) + ": " +
           severity + ": " + d.message;
}

std::string_view keywordOf(ObjectKind kind) noexcept {
    switch (kind) {
        case ObjectKind::Bez2: return "bez2";
        case ObjectKind::Bez3: return "bez3";
        case ObjectKind::Bsp2: return "bsp2";
        case ObjectKind::Bsp3: return "bsp3";
        case ObjectKind::Circ: return "circ";
        case ObjectKind::Srev: return "srev";
        case ObjectKind::Gcyl: return "gcyl";
    }
    return "?";
}

std::string_view nameOf(FrameMode mode) noexcept {
    switch (mode) {
        case FrameMode::Rmf: return "rmf";
        case FrameMode::Mit: return "mit";
        case FrameMode::Frenet: return "frenet";
    }
    return "?";
}

std::optional<FrameMode> parseFrameMode(std::string_view text) noexcept {
    if (text == "rmf") return FrameMode::Rmf;
    if (text == "mit") return FrameMode::Mit;
    if (text == "frenet") return FrameMode::Frenet;
    return std::nullopt;
}

bool isCurve(ObjectKind kind) noexcept { return kind != ObjectKind::Srev && kind != ObjectKind::Gcyl; }

bool isPlanarCurve(ObjectKind kind) noexcept {
    return kind == ObjectKind::Bez2 || kind == ObjectKind::Bsp2 || kind == ObjectKind::Circ;
}

std::optional<std::size_t> SwpModel::find(std::string_view name) const noexcept {
    if (name == ".") return std::nullopt;
    for (std::size_t i = 0; i < objects.size(); ++i)
        if (objects[i].name == name) return i;
    return std::nullopt;
}

namespace {

constexpr std::array<ObjectKind, 7> kKinds = {ObjectKind::Bez2, ObjectKind::Bez3, ObjectKind::Bsp2,
                                              ObjectKind::Bsp3, ObjectKind::Circ, ObjectKind::Srev,
                                              ObjectKind::Gcyl};

constexpr std::uint32_t kMaxSteps = 0x7fffffffu;

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

bool startsNumber(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.'; }

std::string lowercase(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return out;
}

std::optional<ObjectKind> kindOfKeyword(std::string_view word) {
    const std::string lower = lowercase(word);
    for (ObjectKind k : kKinds)
        if (keywordOf(k) == lower) return k;
    return std::nullopt;
}

/// Levenshtein distance, for "did you mean" hints on short words.
std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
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

/// Shows a piece of input in a message: 'abc', or "end of file".
std::string quoted(std::string_view text) {
    constexpr std::size_t kMax = 24;
    std::string s;
    for (char c : text.substr(0, kMax)) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f) {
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

/// Reads the text the way the course's C++ `>>` extraction does (blanks
/// separate tokens, numbers end at the first character that cannot continue
/// them), plus '#' comments that run to the end of the line.
class Scanner {
public:
    explicit Scanner(std::string_view text) : text_(text) {}

    [[nodiscard]] SourceLoc loc() const { return {line_, column_}; }
    [[nodiscard]] std::size_t offset() const { return pos_; }
    [[nodiscard]] bool sawComment() const { return sawComment_; }

    /// Skips blanks and comments; true if anything is left.
    bool skipBlanks() {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (isBlank(c)) {
                advance(1);
            } else if (c == '#') {
                sawComment_ = true;
                while (pos_ < text_.size() && text_[pos_] != '\n') advance(1);
            } else {
                return true;
            }
        }
        return false;
    }

    [[nodiscard]] char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }

    /// The run of non-blank characters at the current position (after skipBlanks).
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

    /// Length of the longest prefix at the current position that has the
    /// form of a decimal number, [+-]? (d+ (. d*)? | . d+) ([eE] [+-]? d+)?.
    [[nodiscard]] std::size_t numberLength() const {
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
        if (digits == 0) return 0;
        if (i < n && (text_[i] == 'e' || text_[i] == 'E')) {
            std::size_t k = i + 1;
            if (k < n && (text_[k] == '+' || text_[k] == '-')) ++k;
            if (digit(k)) {
                while (digit(k)) ++k;
                i = k;
            }
        }
        return i - pos_;
    }

    [[nodiscard]] std::string_view rest(std::size_t length) const { return text_.substr(pos_, length); }

    void advance(std::size_t count) {
        for (std::size_t k = 0; k < count && pos_ < text_.size(); ++k, ++pos_) {
            if (text_[pos_] == '\n') {
                ++line_;
                column_ = 1;
            } else {
                ++column_;
            }
        }
    }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int column_ = 1;
    bool sawComment_ = false;
};

/// Raised inside one object's parse to abandon it; caught per object.
struct ObjectAbandoned {};

class Parser {
public:
    Parser(std::string_view text, std::string_view fileName) : in_(text), file_(fileName) {}

    ParseResult run() {
        while (result_.errors.size() < kMaxParseErrors && in_.skipBlanks()) {
            try {
                parseObject();
            } catch (const ObjectAbandoned&) {
                // Later references to a broken object would only repeat its error.
                if (!pendingName_.empty()) broken_.push_back(pendingName_);
                resync();
            }
            pendingName_.clear();
        }
        if (in_.skipBlanks() && result_.errors.size() >= kMaxParseErrors)
            error(in_.loc(), "too many errors; stopping here");
        if (in_.sawComment())
            extension({1, 1}, "the model uses '#' comments, which the course's program rejects");
        resolveReferences();
        if (result_.errors.empty()) result_.model = std::move(model_);
        return std::move(result_);
    }

private:
    // --- diagnostics --------------------------------------------------------
    void report(std::vector<Diagnostic>& list, Diagnostic::Severity s, SourceLoc loc, std::string message) {
        list.push_back({s, std::string(file_), loc, std::move(message)});
    }
    void error(SourceLoc loc, std::string message) {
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

    /// What stands at the current position, for "found ..." in messages.
    std::string found() {
        if (!in_.skipBlanks()) return "end of file";
        return quoted(in_.peekWord());
    }

    /// Skips to the next word that is an object keyword.
    void resync() {
        while (in_.skipBlanks()) {
            if (kindOfKeyword(in_.peekWord())) return;
            in_.readWord();
        }
    }

    /// True if a keyword word starts at the current position.
    bool atKeyword() { return in_.skipBlanks() && kindOfKeyword(in_.peekWord()).has_value(); }

    // --- fields -------------------------------------------------------------
    std::string_view expectWord(const std::string& what) {
        if (!in_.skipBlanks()) fail(in_.loc(), "expected " + what + ", found end of file");
        return in_.readWord();
    }

    /// A whole number in [lo, hi], as `>> unsigned` would read it but checked.
    std::uint32_t expectCount(const std::string& what, std::uint32_t lo, std::uint32_t hi, SourceLoc& at) {
        if (!in_.skipBlanks()) fail(in_.loc(), "expected " + what + ", found end of file");
        at = in_.loc();
        const std::size_t len = in_.numberLength();
        if (len == 0) fail(at, "expected " + what + " (a whole number), found " + found());
        const std::string_view lexeme = in_.rest(len);
        if (lexeme.find_first_of(".eE") != std::string_view::npos)
            fail(at, what + " must be a whole number, found " + quoted(lexeme));
        if (lexeme[0] == '-' && lexeme.find_first_not_of("-0") != std::string_view::npos)
            fail(at, what + " must be at least " + std::to_string(lo) + ", found " + quoted(lexeme));
        std::uint64_t value = 0;
        for (char c : lexeme) {
            if (c < '0' || c > '9') continue;
            value = value * 10 + static_cast<std::uint64_t>(c - '0');
            if (value > hi) fail(at, what + " is too large: " + quoted(lexeme) + " (at most " + std::to_string(hi) + ")");
        }
        if (value < lo)
            fail(at, what + " must be at least " + std::to_string(lo) + ", found " + quoted(lexeme));
        in_.advance(len);
        return static_cast<std::uint32_t>(value);
    }

    double expectNumber(const std::string& what) {
        if (!in_.skipBlanks()) fail(in_.loc(), "unexpected end of file: expected " + what);
        const SourceLoc at = in_.loc();
        const std::size_t len = in_.numberLength();
        if (len == 0) {
            const std::string_view word = in_.peekWord();
            std::string hint;
            if (!word.empty() && word[0] == ',')
                hint = " (numbers are separated by blanks, not commas)";
            else if (kindOfKeyword(word))
                hint = " (the object before it has fewer numbers than it should)";
            fail(at, "expected " + what + ", found " + quoted(word) + hint);
        }
        const std::string lexeme(in_.rest(len));
        errno = 0;
        char* end = nullptr;
        const double value = std::strtod(lexeme.c_str(), &end);
        if (errno == ERANGE && std::abs(value) > 1.0)
            fail(at, "number " + quoted(lexeme) + " is out of range (" + what + ")");
        if (!std::isfinite(value)) fail(at, "number " + quoted(lexeme) + " is not finite (" + what + ")");
        in_.advance(len);
        return value;
    }

    /// One control point: a delimiter, 2 or 3 numbers, a delimiter (§6.3).
    Point3 expectPoint(const SwpObject& obj, std::size_t index, std::size_t count, int dims) {
        const std::string which = "control point " + std::to_string(index + 1) + " of " +
                                  std::to_string(count) + " of " + std::string(keywordOf(obj.kind)) + " '" +
                                  obj.name + "'";
        if (!in_.skipBlanks())
            fail(in_.loc(), "unexpected end of file: expected " + which + " (only " + std::to_string(index) +
                                " of " + std::to_string(count) + " given)");
        const SourceLoc openLoc = in_.loc();
        if (kindOfKeyword(in_.peekWord()))
            fail(openLoc, std::string(keywordOf(obj.kind)) + " '" + obj.name + "' declares " +
                              std::to_string(count) + " control points but only " + std::to_string(index) +
                              " are given before " + quoted(in_.peekWord()));
        in_.advance(1);  // the opening delimiter, whatever it is
        static const char* axes[] = {"x", "y", "z"};
        Point3 p{0.0};
        for (int k = 0; k < dims; ++k)
            p[k] = expectNumber(std::string(axes[k]) + " coordinate of " + which);
        if (!in_.skipBlanks())
            fail(in_.loc(), "unexpected end of file: expected the closing delimiter of " + which);
        const SourceLoc closeLoc = in_.loc();
        const char close = in_.peek();
        if (startsNumber(close))
            fail(closeLoc, "expected the closing delimiter of " + which + " after its " + std::to_string(dims) +
                               " coordinates, found " + quoted(in_.peekWord()) + " (a " +
                               std::string(keywordOf(obj.kind)) + " point has " + std::to_string(dims) +
                               " coordinates)");
        if (close == ',')
            fail(closeLoc, "expected the closing delimiter of " + which + ", found ',' (numbers are separated by blanks, not commas)");
        if (kindOfKeyword(in_.peekWord()))
            fail(closeLoc, which + " has no closing delimiter before " + quoted(in_.peekWord()));
        if (close == '[' || close == '(' || close == '{' || close == '<')
            warning(closeLoc, which + " (opened at " + std::to_string(openLoc.line) + ":" +
                                  std::to_string(openLoc.column) + ") has no closing delimiter; '" +
                                  std::string(1, close) +
                                  "' is taken as its end, as the course's program does (add the missing one)");
        in_.advance(1);
        return p;
    }

    NameRef expectRef(const std::string& what) {
        if (!in_.skipBlanks()) fail(in_.loc(), "expected " + what + ", found end of file");
        NameRef r;
        r.loc = in_.loc();
        r.name = std::string(in_.readWord());
        return r;
    }

    // --- objects ------------------------------------------------------------
    void parseObject() {
        SwpObject obj;
        obj.loc = in_.loc();
        const std::string_view word = in_.readWord();
        const auto kind = kindOfKeyword(word);
        if (!kind) {
            std::string message = "unknown object type " + quoted(word) +
                                  "; expected bez2, bez3, bsp2, bsp3, circ, srev or gcyl";
            std::size_t best = 3;
            std::string_view suggestion;
            for (ObjectKind k : kKinds) {
                const std::size_t d = editDistance(lowercase(word), keywordOf(k));
                if (d < best) best = d, suggestion = keywordOf(k);
            }
            if (!suggestion.empty() && word.size() <= 8) message += " (did you mean '" + std::string(suggestion) + "'?)";
            // The next word is most likely the object's name: surfaces that
            // use it should not report it again as undefined.
            if (in_.skipBlanks() && !kindOfKeyword(in_.peekWord())) pendingName_ = std::string(in_.peekWord());
            fail(obj.loc, message);
        }
        obj.kind = *kind;
        if (word != keywordOf(obj.kind))
            extension(obj.loc, "keyword " + quoted(word) + " is not lowercase; the course's program rejects it");
        const std::string kw(keywordOf(obj.kind));

        if (!in_.skipBlanks()) fail(in_.loc(), "expected a name after '" + kw + "', found end of file");
        obj.nameLoc = in_.loc();
        obj.name = std::string(in_.readWord());
        pendingName_ = obj.name;
        const std::string label = kw + " '" + obj.name + "'";
        const bool nameLooksNumeric = startsNumber(obj.name[0]) && obj.name != ".";
        const std::string nameHint = nameLooksNumeric ? " (is the name missing? found " + quoted(obj.name) + " where the name goes)" : "";

        SourceLoc countLoc;
        switch (obj.kind) {
            case ObjectKind::Bez2:
            case ObjectKind::Bez3:
            case ObjectKind::Bsp2:
            case ObjectKind::Bsp3: {
                SourceLoc stepsLoc;
                obj.steps = expectCountOrHint("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                const std::uint32_t count = expectCountOrHint("the number of control points of " + label, 0,
                                                              0xffffffffu, countLoc, nameHint);
                const int dims = (obj.kind == ObjectKind::Bez2 || obj.kind == ObjectKind::Bsp2) ? 2 : 3;
                obj.points.reserve(std::min<std::size_t>(count, 1u << 16));
                for (std::size_t i = 0; i < count; ++i) obj.points.push_back(expectPoint(obj, i, count, dims));
                const bool bezier = obj.kind == ObjectKind::Bez2 || obj.kind == ObjectKind::Bez3;
                if (bezier && (count < 4 || (count - 1) % 3 != 0)) {
                    const std::uint32_t k = count < 4 ? 1 : (count - 1) / 3;
                    const std::uint32_t below = 3 * k + 1, above = 3 * (k + 1) + 1;
                    std::string fix = count < 4 ? "add " + std::to_string(4 - count)
                                                : "remove " + std::to_string(count - below) + " or add " +
                                                      std::to_string(above - count);
                    error(countLoc, label + " has " + std::to_string(count) +
                                        " control points; a piecewise cubic Bezier needs 3k+1 (4, 7, 10, ...): " + fix);
                } else if (!bezier && count < 4) {
                    error(countLoc, label + " has " + std::to_string(count) +
                                        " control points; a cubic B-spline needs at least 4");
                }
                break;
            }
            case ObjectKind::Circ: {
                SourceLoc stepsLoc;
                obj.steps = expectCountOrHint("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                obj.radius = expectNumber("the radius of " + label);
                break;
            }
            case ObjectKind::Srev: {
                SourceLoc stepsLoc;
                obj.steps = expectCountOrHint("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                if (obj.steps < 3)
                    warning(stepsLoc, label + " has " + std::to_string(obj.steps) +
                                          " steps; a surface of revolution needs at least 3 to enclose anything");
                obj.profile = expectRef("the profile curve of " + label);
                break;
            }
            case ObjectKind::Gcyl:
                obj.profile = expectRef("the profile curve of " + label);
                obj.sweep = expectRef("the sweep curve of " + label);
                break;
        }
        parseOptions(obj, label);
        declare(std::move(obj));
    }

    std::uint32_t expectCountOrHint(const std::string& what, std::uint32_t lo, std::uint32_t hi, SourceLoc& at,
                                    const std::string& hint) {
        const std::size_t before = result_.errors.size();
        try {
            return expectCount(what, lo, hi, at);
        } catch (const ObjectAbandoned&) {
            if (!hint.empty() && result_.errors.size() > before) result_.errors.back().message += hint;
            throw;
        }
    }

    /// key=value options after the fields (docs/swp-format.md).
    void parseOptions(SwpObject& obj, const std::string& label) {
        std::vector<std::string> seen;
        while (in_.skipBlanks()) {
            const std::string_view word = in_.peekWord();
            const std::size_t eq = word.find('=');
            if (eq == std::string_view::npos || kindOfKeyword(word)) return;
            const SourceLoc at = in_.loc();
            in_.readWord();
            const std::string key = lowercase(word.substr(0, eq));
            const std::string value = lowercase(word.substr(eq + 1));
            const SourceLoc valueLoc{at.line, at.column + static_cast<int>(eq) + 1};
            extension(at, "option " + quoted(word) + " is a swept extension; the course's program rejects it");
            if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
                error(at, "option '" + key + "' is given twice for " + label);
                continue;
            }
            seen.push_back(key);
            const bool curve = isCurve(obj.kind);
            if (key == "frames" && (curve || obj.kind == ObjectKind::Gcyl)) {
                if (const auto mode = parseFrameMode(value)) obj.frames = mode;
                else error(valueLoc, "frames= must be rmf, mit or frenet, found " + quoted(value));
            } else if (key == "up" && (curve || obj.kind == ObjectKind::Gcyl)) {
                const auto v = parseVector(value, 3);
                if (!v) error(valueLoc, "up= must be three numbers separated by commas, like up=0,1,0; found " + quoted(value));
                else if (!(glm::length(*v) > 0.0)) error(valueLoc, "up= must not be the zero vector");
                else obj.up = *v;
            } else if (key == "axis" && obj.kind == ObjectKind::Srev) {
                if (value == "x") obj.axis = Axis::X;
                else if (value == "y") obj.axis = Axis::Y;
                else if (value == "z") obj.axis = Axis::Z;
                else error(valueLoc, "axis= must be x, y or z, found " + quoted(value));
            } else if (key == "center" && obj.kind == ObjectKind::Circ) {
                const auto v = parseVector(value, 2);
                if (!v) error(valueLoc, "center= must be two numbers separated by a comma, like center=-2,0; found " + quoted(value));
                else obj.center = {v->x, v->y};
            } else {
                std::string valid;
                if (curve) valid = obj.kind == ObjectKind::Circ ? "frames=, up= or center=" : "frames= or up=";
                if (obj.kind == ObjectKind::Gcyl) valid = "frames= or up=";
                if (obj.kind == ObjectKind::Srev) valid = "axis=";
                error(at, "unknown option '" + key + "' for " + label + "; it takes " + valid);
            }
        }
    }

    static std::optional<Vec3> parseVector(const std::string& text, int dims) {
        Vec3 v{0.0};
        std::size_t pos = 0;
        for (int k = 0; k < dims; ++k) {
            const std::size_t end = k + 1 < dims ? text.find(',', pos) : text.size();
            if (end == std::string::npos) return std::nullopt;
            const std::string part = text.substr(pos, end - pos);
            if (part.empty()) return std::nullopt;
            char* stop = nullptr;
            errno = 0;
            const double x = std::strtod(part.c_str(), &stop);
            if (stop != part.c_str() + part.size() || errno == ERANGE || !std::isfinite(x)) return std::nullopt;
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
                                       std::string(keywordOf(first.kind)) + " at " + std::to_string(first.nameLoc.line) +
                                       ":" + std::to_string(first.nameLoc.column));
            } else {
                names_.emplace(obj.name, model_.objects.size());
            }
        }
        model_.objects.push_back(std::move(obj));
    }

    /// Resolves srev/gcyl references to earlier curves (no forward references).
    void resolveReferences() {
        for (std::size_t i = 0; i < model_.objects.size(); ++i) {
            SwpObject& obj = model_.objects[i];
            const std::string label = std::string(keywordOf(obj.kind)) + " '" + obj.name + "'";
            if (obj.kind == ObjectKind::Srev || obj.kind == ObjectKind::Gcyl) {
                resolve(obj.profile, i, label, "profile", true);
                if (obj.kind == ObjectKind::Gcyl) resolve(obj.sweep, i, label, "sweep", false);
            }
        }
    }

    void resolve(NameRef& ref, std::size_t user, const std::string& label, const char* role, bool mustBePlanar) {
        if (ref.name == ".") {
            error(ref.loc, std::string("the ") + role + " of " + label +
                               " is '.', which is anonymous and cannot be referred to; give the curve a name");
            return;
        }
        const auto it = names_.find(ref.name);
        if (it == names_.end() && std::find(broken_.begin(), broken_.end(), ref.name) != broken_.end())
            return;  // already reported where that curve broke
        if (it == names_.end()) {
            std::string message = std::string("the ") + role + " of " + label + " refers to '" + ref.name +
                                  "', which is not defined";
            std::size_t best = 3;
            std::string suggestion;
            for (const auto& [name, index] : names_) {
                if (index >= user || !isCurve(model_.objects[index].kind)) continue;
                const std::size_t d = editDistance(ref.name, name);
                if (d < best) best = d, suggestion = name;
            }
            if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
            error(ref.loc, message);
            return;
        }
        const SwpObject& target = model_.objects[it->second];
        const std::string where = std::to_string(target.nameLoc.line) + ":" + std::to_string(target.nameLoc.column);
        if (it->second >= user) {
            error(ref.loc, std::string("the ") + role + " of " + label + " refers to '" + ref.name +
                               "', which is defined only later, at " + where +
                               "; curves must be defined before the surfaces that use them");
            return;
        }
        if (!isCurve(target.kind)) {
            error(ref.loc, std::string("the ") + role + " of " + label + " refers to '" + ref.name + "', the " +
                               std::string(keywordOf(target.kind)) + " at " + where + ", which is a surface, not a curve");
            return;
        }
        if (mustBePlanar && !isPlanarCurve(target.kind)) {
            std::string message = std::string("the profile of ") + label + " must be a 2D curve (bez2, bsp2 or circ), but '" +
                                  ref.name + "' at " + where + " is a " + std::string(keywordOf(target.kind));
            bool flat = !target.points.empty();
            for (const Point3& p : target.points) flat = flat && p.z == 0.0;
            if (flat) message += " (all its z are 0: write it as a " +
                                 std::string(target.kind == ObjectKind::Bez3 ? "bez2" : "bsp2") + ")";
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
    std::vector<std::string> broken_;  ///< names of objects abandoned on an error
};

}  // namespace

ParseResult parseSwp(std::string_view text, std::string_view fileName) { return Parser(text, fileName).run(); }

}  // namespace swept
