#include "swept/io/svg.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "swept/curve/chain_analysis.h"
#include "swept/io/printable.h"
#include "swept/math/box.h"
#include "swept/math/number_text.h"
#include "swept/sampling/chain_sampling.h"
#include "swept/scene/object_kinds.h"

namespace swept {

namespace {

/// The shortest text of v that reads back within `within` of it (the
/// precision %.*g gives), or the shortest that reads back exactly when that
/// is no longer; never "-0".
void appendWithin(std::string& out, double v, double within) {
    if (v == 0.0) v = 0.0;  // no "-0" (shortestText keeps the sign)
    std::string exact = shortestText(v);
    if (!(within > 0.0) || !std::isfinite(v) || v == 0.0) {
        out += exact;
        return;
    }
    // %.*g with p digits is within half a unit of its last digit: start
    // one below the digits from the magnitude down to `within`.
    const int estimate = static_cast<int>(std::floor(std::log10(std::abs(v))) - std::floor(std::log10(within)));
    char buf[40];
    for (int p = std::max(1, estimate - 1); p <= 17; ++p) {
        const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, p);
        double back = 0.0;
        std::from_chars(buf, r.ptr, back);
        if (std::abs(back - v) <= within) {
            const std::size_t length = static_cast<std::size_t>(r.ptr - buf);
            if (length < exact.size()) {
                // A value that rounds to zero is written "0", not "-0".
                out += back == 0.0 ? std::string("0") : std::string(buf, length);
                return;
            }
            break;
        }
    }
    out += exact;
}

class SvgText {
public:
    /// Numbers written with within() of their value: coordinates, and the
    /// view box.
    explicit SvgText(double within = 0.0) : within_(within) {}

    void number(double v) { appendWithin(text_, v, within_); }
    /// x and y of a model point, y flipped.
    void point(const Point3& p) {
        number(p.x);
        text_ += ' ';
        number(-p.y);
    }
    SvgText& operator<<(const std::string& s) {
        text_ += s;
        return *this;
    }
    SvgText& operator<<(const char* s) {
        text_ += s;
        return *this;
    }
    [[nodiscard]] std::string take() { return std::move(text_); }

private:
    std::string text_;
    double within_;
};

/// `v` as the shortest text within `within`.
std::string textWithin(double v, double within) {
    std::string out;
    appendWithin(out, v, within);
    return out;
}

/// The largest extent of the chains' bounding boxes.
double sizeOf(const std::vector<BezierChain>& chains) {
    double size = 0.0;
    for (const BezierChain& chain : chains) size = std::max(size, maxAbs(chainBoundingBox(chain).extent()));
    return size;
}

/// Text safe inside an XML attribute: valid UTF-8 without control
/// characters (printableText), with the markup characters as entities.
std::string escaped(const std::string& text) {
    std::string out;
    for (char c : printableText(text)) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

bool idStart(unsigned char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool idPart(unsigned char c) { return idStart(c) || (c >= '0' && c <= '9') || c == '.' || c == '-'; }

bool isIdAsItIs(const std::string& name) {
    if (name.empty() || !idStart(static_cast<unsigned char>(name[0]))) return false;
    return std::all_of(name.begin(), name.end(), [](char c) { return idPart(static_cast<unsigned char>(c)); });
}

std::string escapedId(const std::string& name) {
    static const char kHex[] = "0123456789ABCDEF";
    std::string out;
    for (std::size_t i = 0; i < name.size(); ++i) {
        const auto c = static_cast<unsigned char>(name[i]);
        if (i == 0 ? idStart(c) : idPart(c)) {
            out += static_cast<char>(c);
        } else {
            out += '_';
            out += kHex[c >> 4];
            out += kHex[c & 0xF];
        }
    }
    return out;
}

/// A rational quadratic piece that is an arc of an ellipse (its middle
/// weight below the geometric mean of the end ones), as SVG's arc command
/// draws it: radii, the x axis's rotation in degrees and the sweep flag, in
/// SVG's coordinates (y down). An arc of one piece spans less than half a
/// turn, so the large-arc flag is 0.
struct EllipticArc {
    double rx = 0.0, ry = 0.0, rotation = 0.0;
    bool sweep = false;
};

std::optional<EllipticArc> ellipticArcOf(const BezierPiece& piece) {
    if (!piece.rational() || piece.degree() != 2) return std::nullopt;
    // In SVG's coordinates, weights in standard form (1, w, 1).
    const auto svg = [](const Point3& p) { return Point2(p.x, -p.y); };
    const Point2 p0 = svg(piece.cp[0]), p1 = svg(piece.cp[1]), p2 = svg(piece.cp[2]);
    const double w = piece.weights[1] / std::sqrt(piece.weights[0] * piece.weights[2]);
    const double turn = (p1.x - p0.x) * (p2.y - p1.y) - (p1.y - p0.y) * (p2.x - p1.x);
    const double scale = glm::length(p1 - p0) * glm::length(p2 - p1);
    if (!(w > 0.0 && w < 1.0 - 1e-12) || !(std::abs(turn) > 1e-12 * scale)) return std::nullopt;
    // The centre lies on the line from the chord's middle M through P1:
    // C = (M - w² P1) / (1 - w²); the shoulder S (t = 1/2) and C span one
    // semi-diameter e1, and the chord's half, over sin of the half angle,
    // the conjugate one e2.
    const Point2 m = 0.5 * (p0 + p2);
    const Point2 c = (m - w * w * p1) / (1.0 - w * w);
    const Vec2 e1 = (m + w * p1) / (1.0 + w) - c;
    const double cosHalf = glm::dot(m - c, e1) / glm::dot(e1, e1);
    const double sinHalf = std::sqrt(std::max(0.0, 1.0 - cosHalf * cosHalf));
    if (!(sinHalf > 1e-12)) return std::nullopt;
    const Vec2 e2 = (p2 - m) / sinHalf;
    // The principal axes: the eigenvectors of [e1 e2][e1 e2]^T.
    const double a = e1.x * e1.x + e2.x * e2.x, b = e1.x * e1.y + e2.x * e2.y, d = e1.y * e1.y + e2.y * e2.y;
    const double mean = 0.5 * (a + d), spread = std::hypot(0.5 * (a - d), b);
    EllipticArc arc;
    arc.rx = std::sqrt(mean + spread);
    arc.ry = std::sqrt(std::max(0.0, mean - spread));
    // A circle has no axis of its own: rotation 0 rather than rounding's.
    arc.rotation = spread <= 1e-12 * mean ? 0.0 : 0.5 * std::atan2(2.0 * b, a - d) * 57.295779513082320876798154814105;
    arc.sweep = turn > 0.0;
    if (!(arc.ry > 1e-12 * arc.rx) || !std::isfinite(arc.rx)) return std::nullopt;
    return arc;
}

void pathOf(const SvgCurve& curve, double tolerance, SvgText& out) {
    const BezierChain& chain = curve.chain;
    out << "M ";
    out.point(chain.pieces.front().cp.front());
    // Within 0.9 of the tolerance: the vertices' rounding takes up to
    // 1/20 of it in x and y, so sqrt(2)/20 < 0.1 of it in the plane.
    const std::vector<std::vector<double>> flat = chain.rational() || chain.degree() > 3
                                                      ? flattenParams(chain, 1, 0.9 * tolerance)
                                                      : std::vector<std::vector<double>>(chain.pieceCount());
    for (std::size_t k = 0; k < chain.pieceCount(); ++k) {
        const BezierPiece& piece = chain.pieces[k];
        if (const std::optional<EllipticArc> arc = ellipticArcOf(piece)) {
            // An arc of a circle or an ellipse: exact, as SVG's A.
            out << " A ";
            out.number(arc->rx);
            out << " ";
            out.number(arc->ry);
            out << " ";
            out.number(arc->rotation);
            out << (arc->sweep ? " 0 1 " : " 0 0 ");
            out.point(piece.cp[2]);
            continue;
        }
        if (!piece.rational() && piece.degree() <= 3) {
            out << (piece.degree() == 1 ? " L " : piece.degree() == 2 ? " Q " : " C ");
            for (std::size_t i = 1; i < piece.cp.size(); ++i) {
                if (i > 1) out << " ";
                out.point(piece.cp[i]);
            }
            continue;
        }
        out << " L";
        for (std::size_t i = 1; i < flat[k].size(); ++i) {
            out << " ";
            out.point(pieceJet(chain, k, flat[k][i]).position);
        }
        out << " ";
        out.point(pieceJet(chain, k, 1.0).position);
    }
}

void dot(SvgText& out, const char* cls, const char* fill, const char* strokeWidth, const Point3& p,
         const std::string& r) {
    out << "  <circle class=\"" << cls << "\" fill=\"" << fill << "\"";
    if (strokeWidth) out << " stroke=\"#555555\" stroke-width=\"" << strokeWidth << "\"";
    out << " cx=\"";
    out.number(p.x);
    out << "\" cy=\"";
    out.number(-p.y);
    out << "\" r=\"" << r << "\"/>\n";
}

}  // namespace

std::vector<std::string> svgIds(const std::vector<SvgCurve>& curves) {
    std::vector<std::string> ids(curves.size());
    std::set<std::string> taken;
    for (std::size_t i = 0; i < curves.size(); ++i)
        if (isIdAsItIs(curves[i].name) && taken.insert(curves[i].name).second) ids[i] = curves[i].name;
    for (std::size_t i = 0; i < curves.size(); ++i) {
        if (!ids[i].empty()) continue;
        const SvgCurve& c = curves[i];
        const std::string base =
            c.name.empty() ? "curve-" + std::to_string(c.number ? c.number : i + 1) : escapedId(c.name);
        std::string id = base;
        for (std::size_t k = 2; !taken.insert(id).second; ++k) id = base + "-" + std::to_string(k);
        ids[i] = id;
    }
    return ids;
}

std::string writeSvg(const std::vector<SvgCurve>& curves, const SvgOptions& options) {
    // The view box: the control points hold every piece (convex hull), and
    // the drawn polygons and samples must fit too.
    Box2 bounds;
    for (const SvgCurve& c : curves) {
        for (const BezierPiece& piece : c.chain.pieces)
            for (const Point3& p : piece.cp) bounds.include(Point2(p));
        if (options.controls)
            for (const Point3& p : c.controlPolygon) bounds.include(Point2(p));
        if (options.samples)
            for (const Point3& p : c.samples) bounds.include(Point2(p));
    }
    if (bounds.empty()) bounds = {Point2(-1.0), Point2(1.0)};
    const Vec2 extent = bounds.extent();
    const double size = std::max({extent.x, extent.y, 1e-300});
    const double w = std::max(extent.x, 1e-3 * size);
    const double h = std::max(extent.y, 1e-3 * size);
    const double margin = 0.05 * std::max(w, h);
    // Model units per CSS pixel.
    const double pixel =
        options.unit ? 1.0 / (options.scale * pixelsPerUnit(*options.unit)) : (w + 2 * margin) / options.widthPixels;
    // Coordinates within a twentieth of the tolerance or of half a pixel,
    // whichever is finer; the view box too, so its numbers are as short
    // (its margin is a twentieth of its size). A drawing only a few pixels
    // across (a tiny --scale) still keeps a thousandth of its size, so it
    // keeps its shape when a reader zooms in.
    const double within = std::min({options.tolerance, 0.5 * pixel, 1e-3 * size}) / 20.0;
    const auto rounded = [&](double v) { return readDecimal(textWithin(v, within)).value_or(v); };
    const double vx = rounded(bounds.lo.x - margin), vy = rounded(-bounds.hi.y - margin), vw = rounded(w + 2 * margin),
                 vh = rounded(h + 2 * margin);
    const SvgUnit unit = options.unit.value_or(SvgUnit::Px);
    const double perUnit = pixelsPerUnit(unit) * pixel;  // model units per unit of the size
    const double hundredth = 0.01 * pixel;               // line widths and dots within a hundredth of a pixel

    SvgText doc(within);
    doc << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
    if (options.unit) {
        doc << textWithin(vw / perUnit, 0.01 / pixelsPerUnit(unit)) << unitName(unit) << "\" height=\""
            << textWithin(vh / perUnit, 0.01 / pixelsPerUnit(unit)) << unitName(unit);
    } else {
        doc << shortestText(std::round(options.widthPixels)) << "px\" height=\""
            << shortestText(std::max(1.0, std::round(options.widthPixels * vh / vw))) << "px";
    }
    doc << "\" viewBox=\"";
    doc.number(vx);
    doc << " ";
    doc.number(vy);
    doc << " ";
    doc.number(vw);
    doc << " ";
    doc.number(vh);
    doc << "\">\n";
    // Presentation attributes, not CSS, so that every SVG reader (browsers,
    // librsvg, Inkscape) draws the same; widths in view-box units.
    const std::string line = textWithin(2.0 * pixel, hundredth), thin = textWithin(pixel, hundredth),
                      dash = textWithin(4.0 * pixel, hundredth) + " " + textWithin(3.0 * pixel, hundredth),
                      radius = textWithin(3.0 * pixel, hundredth),  // dots six pixels across
        sampleRadius = textWithin(1.8 * pixel, hundredth);
    static const char* kColours[] = {"#1f6fd1", "#d1451f", "#2e9e44", "#9b3fc4", "#c48a00", "#00899b"};
    std::size_t index = 0;
    const std::vector<std::string> ids = svgIds(curves);
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const SvgCurve& c = curves[n];
        if (c.chain.pieces.empty()) continue;
        const char* colour = kColours[index++ % (sizeof kColours / sizeof kColours[0])];
        if (options.controls && c.controlPolygon.size() > 1) {
            doc << "  <polyline class=\"control\" fill=\"none\" stroke=\"#888888\" stroke-width=\"" << thin
                << "\" stroke-dasharray=\"" << dash << "\" points=\"";
            for (std::size_t i = 0; i < c.controlPolygon.size(); ++i) {
                if (i > 0) doc << " ";
                doc.point(c.controlPolygon[i]);
            }
            doc << "\"/>\n";
        }
        doc << "  <path id=\"" << ids[n] << "\"";
        if (!c.name.empty() && ids[n] != c.name) doc << " data-name=\"" << escaped(c.name) << "\"";
        doc << " fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << line
            << "\" stroke-linejoin=\"round\" d=\"";
        pathOf(c, options.tolerance, doc);
        doc << "\"/>\n";
        if (options.controls)
            for (const Point3& p : c.controlPolygon) dot(doc, "control", "#ffffff", thin.c_str(), p, radius);
        if (options.samples)
            for (const Point3& p : c.samples) dot(doc, "sample", colour, nullptr, p, sampleRadius);
    }
    doc << "</svg>\n";
    return doc.take();
}

double pixelsPerUnit(SvgUnit unit) noexcept {
    switch (unit) {
        case SvgUnit::Mm:
            return 96.0 / 25.4;
        case SvgUnit::Cm:
            return 96.0 / 2.54;
        case SvgUnit::In:
            return 96.0;
        case SvgUnit::Px:
            break;
    }
    return 1.0;
}

const char* unitName(SvgUnit unit) noexcept {
    switch (unit) {
        case SvgUnit::Mm:
            return "mm";
        case SvgUnit::Cm:
            return "cm";
        case SvgUnit::In:
            return "in";
        case SvgUnit::Px:
            break;
    }
    return "px";
}

double svgModelUnitsPerPixel(const std::vector<BezierChain>& chains, const SvgOptions& options) {
    if (options.unit) return 1.0 / (options.scale * pixelsPerUnit(*options.unit));
    return sizeOf(chains) / options.widthPixels;
}

double svgDefaultTolerance(const std::vector<BezierChain>& chains, const SvgOptions& options) {
    const double pixel = svgModelUnitsPerPixel(chains, options);
    return pixel > 0.0 ? pixel / 5.0 : options.tolerance;
}

double svgSegmentBound(const std::vector<BezierChain>& chains, double tolerance) {
    double segments = 0.0;
    for (const BezierChain& chain : chains)
        if (chain.rational() || chain.degree() > 3)
            segments += static_cast<double>(flattenedSegmentBound(chain, 1, tolerance));
    return segments;
}

SvgCurve svgCurveOf(const SwpModel& model, std::size_t index, bool withSamples, const BuildOptions& options) {
    const SwpObject& o = model.objects[index];
    SvgCurve c;
    if (o.anonymous())
        c.number = index + 1;  // id curve-N, N as in @N
    else
        c.name = o.name;
    c.chain = chainOfObject(o);
    if (familyOf(o.kind) == KindFamily::Hermite) {
        for (std::size_t k = 0; k < o.points.size(); k += 2) c.controlPolygon.push_back(o.points[k]);
    } else if (familyOf(o.kind) != KindFamily::Circle) {
        c.controlPolygon = o.points;
    }
    if (withSamples)
        for (const CurveSample& s : sampleObject(o, options)) c.samples.push_back(s.position);
    return c;
}

}  // namespace swept
