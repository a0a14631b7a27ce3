#include "swept/io/svg_read.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include <tinyxml2.h>

#include "svg_path.h"

namespace swept {

namespace {

using svg::Scanner;

/// x' = a x + c y + e, y' = b x + d y + f: SVG's matrix(a b c d e f).
struct Affine {
    double a = 1.0, b = 0.0, c = 0.0, d = 1.0, e = 0.0, f = 0.0;

    [[nodiscard]] Point3 operator()(const Point3& p) const noexcept {
        return {a * p.x + c * p.y + e, b * p.x + d * p.y + f, 0.0};
    }
    /// (*this * m)(p) = (*this)(m(p)).
    [[nodiscard]] Affine operator*(const Affine& m) const noexcept {
        return {a * m.a + c * m.b, b * m.a + d * m.b,     a * m.c + c * m.d,
                b * m.c + d * m.d, a * m.e + c * m.f + e, b * m.e + d * m.f + f};
    }
};

Affine translation(double x, double y) { return {1.0, 0.0, 0.0, 1.0, x, y}; }

/// The element's name without a namespace prefix ("svg:path" is "path").
std::string_view localName(const tinyxml2::XMLElement& e) {
    const std::string_view name = e.Name();
    const std::size_t colon = name.find(':');
    return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

/// Where elements and their attributes start in the raw text: tinyxml2 gives
/// an element's line only, so its tag is found from there, in document order.
class Locator {
public:
    explicit Locator(std::string_view text) : text_(text) {
        lineStarts_.push_back(0);
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') lineStarts_.push_back(i + 1);
    }

    /// Records the start of every element below and including `e`, in document order.
    void index(const tinyxml2::XMLElement& e) {
        const std::size_t lineIndex = static_cast<std::size_t>(std::max(1, e.GetLineNum()) - 1);
        std::size_t from = std::max(cursor_, lineStarts_[std::min(lineIndex, lineStarts_.size() - 1)]);
        const std::string tag = std::string("<") + e.Name();
        std::size_t at = from;
        for (;; ++at) {
            at = text_.find(tag, at);
            if (at == std::string_view::npos) break;
            const std::size_t next = at + tag.size();
            if (next >= text_.size() || std::strchr(" \t\r\n/>", text_[next]) != nullptr) break;
        }
        if (at == std::string_view::npos) at = from;
        cursor_ = at + 1;
        starts_[&e] = at;
        for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
            index(*c);
    }

    /// The line and column of the attribute `name` of `e`, or of `e` without it.
    [[nodiscard]] SourceLoc attribute(const tinyxml2::XMLElement& e, std::string_view name) const {
        const auto found = starts_.find(&e);
        if (found == starts_.end()) return {std::max(1, e.GetLineNum()), 1};
        const std::size_t start = found->second;
        std::size_t i = start + 1 + std::strlen(e.Name());
        const auto blank = [&](std::size_t k) {
            return k < text_.size() && std::strchr(" \t\r\n", text_[k]) != nullptr;
        };
        while (i < text_.size()) {
            while (blank(i)) ++i;
            if (i >= text_.size() || text_[i] == '>' || text_[i] == '/') break;
            const std::size_t nameStart = i;
            while (i < text_.size() && !blank(i) && text_[i] != '=' && text_[i] != '>' && text_[i] != '/') ++i;
            if (text_.substr(nameStart, i - nameStart) == name) return at(nameStart);
            while (blank(i)) ++i;
            if (i >= text_.size() || text_[i] != '=') break;
            ++i;
            while (blank(i)) ++i;
            if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\'')) break;
            const std::size_t close = text_.find(text_[i], i + 1);
            if (close == std::string_view::npos) break;
            i = close + 1;
        }
        return at(start);
    }

private:
    [[nodiscard]] SourceLoc at(std::size_t offset) const {
        const auto line = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset) - 1;
        return {static_cast<int>(line - lineStarts_.begin()) + 1, static_cast<int>(offset - *line) + 1};
    }

    std::string_view text_;
    std::vector<std::size_t> lineStarts_;
    std::size_t cursor_ = 0;
    std::map<const tinyxml2::XMLElement*, std::size_t> starts_;
};

/// What an element inherits: the map of its user space to the model, its fill rule.
struct Context {
    Affine toModel;
    FillRule rule = FillRule::NonZero;
};

/// tan of an angle in degrees.
double tanDegrees(double degrees) {
    const Point2 cs = svg::cosSinDegrees(degrees);
    return cs.y / cs.x;
}

/// Parses a transform list (SVG 1.1 §7.6): matrix, translate, scale, rotate,
/// skewX, skewY, separated by blanks or commas; the product in their order.
std::optional<Affine> parseTransform(std::string_view text, std::string& error) {
    Scanner s(text);
    Affine m;
    const auto fail = [&](std::size_t at, const std::string& message) {
        error = "transform at offset " + std::to_string(at) + ": " + message;
        return std::nullopt;
    };
    s.skipBlanks();
    while (!s.atEnd()) {
        const std::size_t nameStart = s.pos();
        std::string name;
        while ((s.peek() >= 'a' && s.peek() <= 'z') || (s.peek() >= 'A' && s.peek() <= 'Z')) {
            name += s.peek();
            s.advance();
        }
        static const std::map<std::string, std::pair<int, int>> kCounts = {{"matrix", {6, 6}}, {"translate", {1, 2}},
                                                                           {"scale", {1, 2}},  {"rotate", {1, 3}},
                                                                           {"skewX", {1, 1}},  {"skewY", {1, 1}}};
        const auto kind = kCounts.find(name);
        if (kind == kCounts.end())
            return fail(nameStart,
                        name.empty() ? "expected a transform, found " + s.found() : "unknown transform '" + name + "'");
        s.skipBlanks();
        if (s.peek() != '(') return fail(s.pos(), "expected '(' after '" + name + "', found " + s.found());
        s.advance();
        std::vector<double> v;
        s.skipBlanks();
        while (s.peek() != ')') {
            if (!v.empty()) s.skipCommaBlanks();
            std::string why;
            const std::size_t at = s.pos();
            const std::optional<double> x = s.number(why);
            if (!x) return fail(at, "expected a number or ')' in '" + name + "(', found " + s.found());
            v.push_back(*x);
            s.skipBlanks();
        }
        s.advance();
        const auto [lo, hi] = kind->second;
        const int n = static_cast<int>(v.size());
        if (n < lo || n > hi || (name == "rotate" && n == 2))
            return fail(nameStart, name + " takes " +
                                       (name == "rotate" ? std::string("1 or 3")
                                        : lo == hi       ? std::to_string(lo)
                                                         : std::to_string(lo) + " or " + std::to_string(hi)) +
                                       " numbers, found " + std::to_string(n));
        Affine t;
        if (name == "matrix") {
            t = {v[0], v[1], v[2], v[3], v[4], v[5]};
        } else if (name == "translate") {
            t = translation(v[0], n == 2 ? v[1] : 0.0);
        } else if (name == "scale") {
            t = {v[0], 0.0, 0.0, n == 2 ? v[1] : v[0], 0.0, 0.0};
        } else if (name == "rotate") {
            const Point2 cs = svg::cosSinDegrees(v[0]);
            t = {cs.x, cs.y, -cs.y, cs.x, 0.0, 0.0};
            if (n == 3) t = translation(v[1], v[2]) * t * translation(-v[1], -v[2]);
        } else if (name == "skewX") {
            t.c = tanDegrees(v[0]);
        } else {
            t.b = tanDegrees(v[0]);
        }
        m = m * t;
        s.skipCommaBlanks();
    }
    return m;
}

/// CSS px in one unit (CSS absolute units, 96 px to the inch); nullopt for other units.
std::optional<double> unitPixels(std::string_view unit) {
    if (unit.empty() || unit == "px") return 1.0;
    if (unit == "mm") return 96.0 / 25.4;
    if (unit == "cm") return 96.0 / 2.54;
    if (unit == "in") return 96.0;
    if (unit == "pt") return 96.0 / 72.0;
    if (unit == "pc") return 16.0;
    return std::nullopt;
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && std::strchr(" \t\r\n", s.front()) != nullptr) s.remove_prefix(1);
    while (!s.empty() && std::strchr(" \t\r\n", s.back()) != nullptr) s.remove_suffix(1);
    return s;
}

/// The value of a style property in a style attribute ("a: b; c: d"), or nullopt.
std::optional<std::string> styleProperty(const char* style, std::string_view property) {
    if (style == nullptr) return std::nullopt;
    std::string_view rest = style;
    while (!rest.empty()) {
        const std::size_t semicolon = rest.find(';');
        const std::string_view declaration = rest.substr(0, semicolon);
        rest = semicolon == std::string_view::npos ? std::string_view() : rest.substr(semicolon + 1);
        const std::size_t colon = declaration.find(':');
        if (colon != std::string_view::npos && trimmed(declaration.substr(0, colon)) == property)
            return std::string(trimmed(declaration.substr(colon + 1)));
    }
    return std::nullopt;
}

class SvgReader {
public:
    SvgReader(std::string_view text, std::string_view fileName, const SvgReadOptions& options)
        : text_(text), file_(fileName), options_(options), locator_(text) {}

    SvgRead read() {
        tinyxml2::XMLDocument doc;
        if (doc.Parse(text_.data(), text_.size()) != tinyxml2::XML_SUCCESS) {
            error({std::max(1, doc.ErrorLineNum()), 1}, std::string("malformed XML: ") + doc.ErrorStr());
            return std::move(out_);
        }
        const tinyxml2::XMLElement* root = doc.RootElement();
        if (root == nullptr || localName(*root) != "svg") {
            error({root ? root->GetLineNum() : 1, 1},
                  std::string("the root element is <") + (root ? root->Name() : "") + ">, not <svg>");
            return std::move(out_);
        }
        locator_.index(*root);
        collectIds(*root);
        Context context;
        context.toModel = Affine{1.0, 0.0, 0.0, -1.0, 0.0, 0.0} * viewBoxMap(*root);
        if (!enter(*root, context)) return std::move(out_);
        children(*root, context, 0);
        return std::move(out_);
    }

private:
    void error(SourceLoc loc, std::string message) {
        out_.errors.push_back({Diagnostic::Severity::Error, std::string(file_), loc, std::move(message)});
    }
    void warning(SourceLoc loc, std::string message) {
        out_.warnings.push_back({Diagnostic::Severity::Warning, std::string(file_), loc, std::move(message)});
    }
    void error(const tinyxml2::XMLElement& e, std::string_view attribute, std::string message) {
        error(locator_.attribute(e, attribute), std::move(message));
    }

    void collectIds(const tinyxml2::XMLElement& e) {
        if (const char* id = e.Attribute("id")) ids_.emplace(id, &e);
        for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
            collectIds(*c);
    }

    /// A length attribute in user units (px), `fallback` when absent;
    /// nullopt after an error.
    std::optional<double> length(const tinyxml2::XMLElement& e, const char* name, double fallback = 0.0) {
        const char* value = e.Attribute(name);
        if (value == nullptr) return fallback;
        Scanner s(value);
        s.skipBlanks();
        std::string why;
        const std::optional<double> x = s.number(why);
        if (!x) {
            error(e, name, std::string(name) + ": " + why + ", found '" + value + "'");
            return std::nullopt;
        }
        const std::string_view unit = trimmed(std::string_view(value).substr(s.pos()));
        const std::optional<double> perUnit = unitPixels(unit);
        if (!perUnit) {
            error(e, name,
                  std::string(name) + ": unknown unit '" + std::string(unit) +
                      "' (swept reads px, mm, cm, in, pt, pc and plain numbers)");
            return std::nullopt;
        }
        return *x * *perUnit;
    }

    /// V of readSvg: the root's viewBox onto its width and height.
    Affine viewBoxMap(const tinyxml2::XMLElement& root) {
        std::optional<double> w, h;
        for (const char* name : {"width", "height"}) {
            const char* value = root.Attribute(name);
            if (value == nullptr) continue;
            if (std::string_view(value).find('%') != std::string_view::npos) {
                warning(locator_.attribute(root, name),
                        std::string(name) + " in % is relative to a viewport swept does not have; read as absent");
                continue;
            }
            (name[0] == 'w' ? w : h) = length(root, name);
        }
        out_.width = w.value_or(0.0);
        out_.height = h.value_or(0.0);
        const char* viewBox = root.Attribute("viewBox");
        if (viewBox == nullptr) return {};
        Scanner s(viewBox);
        double vb[4] = {};
        s.skipBlanks();
        for (int i = 0; i < 4; ++i) {
            if (i > 0) s.skipCommaBlanks();
            std::string why;
            const std::size_t at = s.pos();
            const std::optional<double> x = s.number(why);
            if (!x) {
                error(root, "viewBox",
                      "viewBox at offset " + std::to_string(at) + ": expected 4 numbers, found " + s.found());
                return {};
            }
            vb[i] = *x;
        }
        if (!(vb[2] > 0.0 && vb[3] > 0.0)) {
            error(root, "viewBox", "viewBox: the width and height must be positive");
            return {};
        }
        out_.width = vb[2];
        out_.height = vb[3];
        if (!w || !h) return {};
        out_.width = *w;
        out_.height = *h;
        // preserveAspectRatio: [defer] <align> [meet | slice] (SVG 1.1 §7.8).
        std::string align = "xMidYMid";
        bool slice = false;
        if (const char* par = root.Attribute("preserveAspectRatio")) {
            std::string word;
            std::vector<std::string> words;
            for (const char c : std::string_view(par)) {
                if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
                    if (!word.empty()) words.push_back(std::move(word));
                    word.clear();
                } else {
                    word += c;
                }
            }
            if (!word.empty()) words.push_back(word);
            if (!words.empty() && words.front() == "defer") words.erase(words.begin());
            if (!words.empty()) align = words[0];
            if (words.size() > 1) slice = words[1] == "slice";
        }
        const double sx = *w / vb[2], sy = *h / vb[3];
        if (align == "none") return {sx, 0.0, 0.0, sy, -vb[0] * sx, -vb[1] * sy};
        const double scale = slice ? std::max(sx, sy) : std::min(sx, sy);
        const auto place = [&](std::string_view part, double room) {
            return part == "Min" ? 0.0 : part == "Max" ? room : 0.5 * room;
        };
        const double tx = align.size() == 8 ? place(std::string_view(align).substr(1, 3), *w - vb[2] * scale)
                                            : 0.5 * (*w - vb[2] * scale);
        const double ty = align.size() == 8 ? place(std::string_view(align).substr(5, 3), *h - vb[3] * scale)
                                            : 0.5 * (*h - vb[3] * scale);
        return {scale, 0.0, 0.0, scale, tx - vb[0] * scale, ty - vb[1] * scale};
    }

    /// Applies the element's transform and fill-rule to `context`; false
    /// (after an error) if the element is not drawn.
    bool enter(const tinyxml2::XMLElement& e, Context& context) {
        if (const char* transform = e.Attribute("transform")) {
            std::string why;
            const std::optional<Affine> m = parseTransform(transform, why);
            if (!m) {
                error(e, "transform", why);
                return false;
            }
            context.toModel = context.toModel * *m;
        }
        std::optional<std::string> rule = styleProperty(e.Attribute("style"), "fill-rule");
        const char* where = "style";
        if (!rule && e.Attribute("fill-rule")) {
            rule = e.Attribute("fill-rule");
            where = "fill-rule";
        }
        if (rule) {
            const std::string_view r = trimmed(*rule);
            if (r == "evenodd")
                context.rule = FillRule::EvenOdd;
            else if (r == "nonzero")
                context.rule = FillRule::NonZero;
            else if (r != "inherit")
                warning(locator_.attribute(e, where), "unknown fill-rule '" + *rule + "'; the inherited one is kept");
        }
        return true;
    }

    void children(const tinyxml2::XMLElement& parent, const Context& context, int depth) {
        for (const tinyxml2::XMLElement* c = parent.FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
            element(*c, context, depth, nullptr);
    }

    /// Draws `e` (and what it holds) in the parent's context; `useName`,
    /// when a <use> draws it, names its figures.
    void element(const tinyxml2::XMLElement& e, Context context, int depth, const char* useName) {
        static const char* const kNotDrawn[] = {
            "defs",   "symbol",         "clipPath",       "mask",   "pattern",  "marker", "style",
            "script", "linearGradient", "radialGradient", "filter", "metadata", "title",  "desc"};
        const std::string_view name = localName(e);
        for (const char* skip : kNotDrawn)
            if (name == skip) return;
        if (!enter(e, context)) return;
        if (name == "g" || name == "svg" || name == "a" || name == "switch") {
            children(e, context, depth);
        } else if (name == "use") {
            use(e, context, depth);
        } else {
            std::optional<std::vector<FigurePath>> paths = shape(e, name, context);
            if (!paths) return;
            Figure figure;
            const char* id = useName ? useName : e.Attribute("id");
            figure.name = id ? id : "";
            figure.paths = std::move(*paths);
            figure.rule = context.rule;
            out_.figures.push_back(std::move(figure));
        }
    }

    void use(const tinyxml2::XMLElement& e, Context context, int depth) {
        const char* attribute = e.Attribute("href") ? "href" : "xlink:href";
        const char* href = e.Attribute(attribute);
        if (href == nullptr) {
            error(e, "use", "<use> without href");
            return;
        }
        const auto target = href[0] == '#' ? ids_.find(href + 1) : ids_.end();
        if (target == ids_.end()) {
            error(e, attribute, std::string(attribute) + " '" + href + "' names no element of this document");
            return;
        }
        constexpr int kMaxUseDepth = 32;
        if (depth >= kMaxUseDepth) {
            error(e, attribute, std::string(attribute) + " '" + href + "': <use> nested more than 32 deep (a cycle?)");
            return;
        }
        const std::optional<double> x = length(e, "x"), y = length(e, "y");
        if (!x || !y) return;
        context.toModel = context.toModel * translation(*x, *y);
        const tinyxml2::XMLElement& drawn = *target->second;
        if (localName(drawn) == "symbol") {  // its content, as a group (its viewBox is not read)
            if (enter(drawn, context)) children(drawn, context, depth + 1);
            return;
        }
        const char* id = e.Attribute("id");
        element(drawn, context, depth + 1, id ? id : drawn.Attribute("id"));
    }

    /// The pieces of a path in user space, mapped to the model, as a FigurePath.
    static FigurePath figurePath(std::vector<BezierPiece> pieces, bool closed, const Affine& m) {
        FigurePath path;
        path.closed = closed;
        for (BezierPiece& piece : pieces)
            for (Point3& p : piece.cp) p = m(p);
        path.chain.pieces = std::move(pieces);
        for (std::size_t k = 0; k <= path.chain.pieces.size(); ++k) path.chain.breaks.push_back(static_cast<double>(k));
        return path;
    }

    static BezierPiece line(Point2 a, Point2 b) { return {{lift(a), lift(b)}, {}}; }

    /// A closed polygon's pieces, or an open polyline's.
    static std::vector<BezierPiece> polyline(const std::vector<Point2>& p, bool closed) {
        std::vector<BezierPiece> pieces;
        for (std::size_t i = 1; i < p.size(); ++i) pieces.push_back(line(p[i - 1], p[i]));
        if (closed && p.size() > 1 && p.back() != p.front()) pieces.push_back(line(p.back(), p.front()));
        return pieces;
    }

    /// The element's paths; nullopt if it draws nothing (or is not a shape).
    std::optional<std::vector<FigurePath>> shape(const tinyxml2::XMLElement& e, std::string_view name,
                                                 const Context& context) {
        const Affine& m = context.toModel;
        std::vector<FigurePath> paths;
        if (name == "path") {
            return pathElement(e, m);
        } else if (name == "line") {
            const std::optional<double> x1 = length(e, "x1"), y1 = length(e, "y1"), x2 = length(e, "x2"),
                                        y2 = length(e, "y2");
            if (!x1 || !y1 || !x2 || !y2) return std::nullopt;
            paths.push_back(figurePath({line({*x1, *y1}, {*x2, *y2})}, false, m));
        } else if (name == "polyline" || name == "polygon") {
            const std::vector<Point2> points = pointList(e);
            if (points.size() < 2) return std::nullopt;
            paths.push_back(figurePath(polyline(points, name == "polygon"), name == "polygon", m));
        } else if (name == "circle" || name == "ellipse") {
            const std::optional<double> cx = length(e, "cx"), cy = length(e, "cy");
            std::optional<double> rx, ry;
            if (name == "circle") {
                rx = ry = length(e, "r");
            } else {
                rx = length(e, "rx");
                ry = length(e, "ry");
            }
            if (!cx || !cy || !rx || !ry) return std::nullopt;
            if (!nonNegative(e, name == "circle" ? "r" : "rx", *rx) || !nonNegative(e, "ry", *ry)) return std::nullopt;
            if (*rx == 0.0 || *ry == 0.0) return std::nullopt;
            // From (cx + rx, cy) towards +y, as SVG 2 §10.3 draws a circle.
            svg::CenterArc arc{{*cx, *cy}, *rx, *ry, 0.0, 0.0, 360.0};
            std::vector<BezierPiece> pieces;
            const Point2 start{*cx + *rx, *cy};
            svg::appendArcPieces(arc, start, start, options_, pieces);
            paths.push_back(figurePath(std::move(pieces), true, m));
        } else if (name == "rect") {
            std::optional<std::vector<BezierPiece>> pieces = rect(e);
            if (!pieces) return std::nullopt;
            paths.push_back(figurePath(std::move(*pieces), true, m));
        } else {
            return std::nullopt;
        }
        return paths;
    }

    bool nonNegative(const tinyxml2::XMLElement& e, const char* name, double v) {
        if (v >= 0.0) return true;
        error(e, name, std::string(name) + " must not be negative, found " + e.Attribute(name));
        return false;
    }

    /// A rect (SVG 2 §10.2): corners rounded by quarter ellipses of radii
    /// rx, ry (one given: both; each at most half the side), clockwise on
    /// the page from (x + rx, y).
    std::optional<std::vector<BezierPiece>> rect(const tinyxml2::XMLElement& e) {
        const std::optional<double> x = length(e, "x"), y = length(e, "y"), w = length(e, "width"),
                                    h = length(e, "height");
        if (!x || !y || !w || !h) return std::nullopt;
        if (!nonNegative(e, "width", *w) || !nonNegative(e, "height", *h)) return std::nullopt;
        std::optional<double> rx = length(e, "rx", -1.0), ry = length(e, "ry", -1.0);
        if (!rx || !ry) return std::nullopt;
        if (*w == 0.0 || *h == 0.0) return std::nullopt;
        if (*rx < 0.0 && e.Attribute("rx") && !nonNegative(e, "rx", *rx)) return std::nullopt;
        if (*ry < 0.0 && e.Attribute("ry") && !nonNegative(e, "ry", *ry)) return std::nullopt;
        if (*rx < 0.0) rx = std::max(0.0, *ry);
        if (*ry < 0.0) ry = *rx;
        const double r1 = std::min(*rx, 0.5 * *w), r2 = std::min(*ry, 0.5 * *h);
        const double x0 = *x, y0 = *y, x1 = *x + *w, y1 = *y + *h;
        if (r1 == 0.0 || r2 == 0.0) return polyline({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, true);
        std::vector<BezierPiece> pieces;
        // Each side, then the corner after it: centre and the angle it starts at.
        const Point2 sides[4][2] = {{{x0 + r1, y0}, {x1 - r1, y0}},
                                    {{x1, y0 + r2}, {x1, y1 - r2}},
                                    {{x1 - r1, y1}, {x0 + r1, y1}},
                                    {{x0, y1 - r2}, {x0, y0 + r2}}};
        const Point2 centres[4] = {{x1 - r1, y0 + r2}, {x1 - r1, y1 - r2}, {x0 + r1, y1 - r2}, {x0 + r1, y0 + r2}};
        for (int i = 0; i < 4; ++i) {
            if (sides[i][0] != sides[i][1]) pieces.push_back(line(sides[i][0], sides[i][1]));
            const svg::CenterArc corner{centres[i], r1, r2, 0.0, 270.0 + 90.0 * i, 90.0};
            svg::appendArcPieces(corner, sides[i][1], sides[(i + 1) % 4][0], options_, pieces);
        }
        return pieces;
    }

    std::vector<Point2> pointList(const tinyxml2::XMLElement& e) {
        const char* value = e.Attribute("points");
        std::vector<double> numbers;
        if (value == nullptr) return {};
        Scanner s(value);
        s.skipBlanks();
        while (!s.atEnd()) {
            std::string why;
            const std::size_t at = s.pos();
            const std::optional<double> x = s.number(why);
            if (!x) {
                error(e, "points", "points at offset " + std::to_string(at) + ": " + why + ", found " + s.found());
                break;
            }
            numbers.push_back(*x);
            s.skipCommaBlanks();
        }
        if (numbers.size() % 2 != 0)
            warning(locator_.attribute(e, "points"),
                    "points: an odd count of numbers (" + std::to_string(numbers.size()) + "); the last is left out");
        std::vector<Point2> points;
        for (std::size_t i = 0; i + 1 < numbers.size(); i += 2) points.push_back({numbers[i], numbers[i + 1]});
        return points;
    }

    std::optional<std::vector<FigurePath>> pathElement(const tinyxml2::XMLElement& e, const Affine& m) {
        const char* d = e.Attribute("d");
        if (d == nullptr) return std::nullopt;
        const svg::PathData data = svg::parsePathData(d);
        const auto at = [](std::size_t offset) { return "path data at offset " + std::to_string(offset) + ": "; };
        if (data.error) error(e, "d", at(data.error->offset) + data.error->message);
        for (const svg::PathMessage& w : data.warnings) warning(locator_.attribute(e, "d"), at(w.offset) + w.message);
        std::vector<FigurePath> paths;
        for (const svg::Subpath& sub : data.subpaths) {
            std::vector<BezierPiece> pieces;
            for (const svg::PathSegment& seg : sub.segments) {
                using Kind = svg::PathSegment::Kind;
                if (seg.kind == Kind::Arc) {
                    const svg::CenterArc arc = svg::centerArc(seg.p[0], seg.p[1], seg.rx, seg.ry, seg.rotationDegrees,
                                                              seg.largeArc, seg.sweep);
                    svg::appendArcPieces(arc, seg.p[0], seg.p[1], options_, pieces);
                    continue;
                }
                const int degree = seg.kind == Kind::Line ? 1 : seg.kind == Kind::Quadratic ? 2 : 3;
                BezierPiece piece;
                for (int i = 0; i <= degree; ++i) piece.cp.push_back(lift(seg.p[static_cast<std::size_t>(i)]));
                pieces.push_back(std::move(piece));
            }
            if (!pieces.empty()) paths.push_back(figurePath(std::move(pieces), sub.closed, m));
        }
        if (paths.empty()) return std::nullopt;
        return paths;
    }

    std::string_view text_;
    std::string_view file_;
    SvgReadOptions options_;
    Locator locator_;
    std::map<std::string, const tinyxml2::XMLElement*, std::less<>> ids_;
    SvgRead out_;
};

}  // namespace

SvgRead readSvg(std::string_view text, std::string_view fileName, const SvgReadOptions& options) {
    return SvgReader(text, fileName, options).read();
}

}  // namespace swept
