#include "swept/io/svg.h"

#include <algorithm>
#include <cmath>

#include "swept/math/box.h"
#include "swept/math/number_text.h"
#include "swept/sampling/chain_sampling.h"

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

/// Text safe inside an XML attribute.
std::string escaped(const std::string& s) {
    std::string out;
    for (char c : s) {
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
            default:
                out += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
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
    for (const SvgCurve& c : curves) {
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
        doc << "  <path id=\"" << escaped(c.name) << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\""
            << line << "\" stroke-linejoin=\"round\" d=\"";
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

}  // namespace swept
