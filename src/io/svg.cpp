#include "swept/io/svg.h"

#include <algorithm>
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

class SvgText {
public:
    void number(double v) {
        if (v == 0.0) v = 0.0;  // no "-0" in coordinates (shortestText keeps the sign)
        appendShortest(text_, v);
    }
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
};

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

void pathOf(const SvgCurve& curve, double tolerance, SvgText& out) {
    const BezierChain& chain = curve.chain;
    out << "M ";
    out.point(chain.pieces.front().cp.front());
    const std::vector<std::vector<double>> flat = chain.rational() || chain.degree() > 3
                                                      ? flattenParams(chain, 1, tolerance)
                                                      : std::vector<std::vector<double>>(chain.pieceCount());
    for (std::size_t k = 0; k < chain.pieceCount(); ++k) {
        const BezierPiece& piece = chain.pieces[k];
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

void dot(SvgText& out, const char* cls, const char* fill, const char* strokeWidth, const Point3& p, double r) {
    out << "  <circle class=\"" << cls << "\" fill=\"" << fill << "\"";
    if (strokeWidth) out << " stroke=\"#555555\" stroke-width=\"" << strokeWidth << "\"";
    out << " cx=\"";
    out.number(p.x);
    out << "\" cy=\"";
    out.number(-p.y);
    out << "\" r=\"";
    out.number(r);
    out << "\"/>\n";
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
    const double vx = bounds.lo.x - margin, vy = -bounds.hi.y - margin, vw = w + 2 * margin, vh = h + 2 * margin;
    const double radius = 3.0 * vw / options.widthPixels;  // dots six pixels across

    SvgText doc;
    doc << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
    doc.number(std::round(options.widthPixels));
    doc << "\" height=\"";
    doc.number(std::round(options.widthPixels * vh / vw));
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
    const double pixel = vw / options.widthPixels;
    const std::string line = shortestText(2.0 * pixel), thin = shortestText(pixel),
                      dash = shortestText(4.0 * pixel) + " " + shortestText(3.0 * pixel);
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
            for (const Point3& p : c.samples) dot(doc, "sample", colour, nullptr, p, 0.6 * radius);
    }
    doc << "</svg>\n";
    return doc.take();
}

double svgDefaultTolerance(const std::vector<BezierChain>& chains, const SvgOptions& options) {
    double size = 0.0;
    for (const BezierChain& chain : chains) size = std::max(size, maxAbs(chainBoundingBox(chain).extent()));
    return size > 0.0 ? size / (5.0 * options.widthPixels) : options.tolerance;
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
