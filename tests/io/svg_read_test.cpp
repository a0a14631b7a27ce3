// The SVG reader (io/svg_read.h): every path command in both cases, number
// forms, implicit repeats and reflections against hand-written pieces; arcs
// on their ellipses; transforms and the viewBox against matrices worked out
// by hand; the shapes; fill rules; each error at its line, column and
// offset; random path data against a simple evaluation written here.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "swept/io/svg_read.h"
#include "test_support.h"

namespace swept::test {
namespace {

std::string svgOf(const std::string& body, const std::string& rootAttributes = "") {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\"" + rootAttributes + ">\n" + body + "\n</svg>\n";
}

SvgRead readBody(const std::string& body, const SvgReadOptions& options = {}) {
    return readSvg(svgOf(body), "t.svg", options);
}

/// The one figure of a drawing of one path, without errors.
Figure pathFigure(const std::string& d, const SvgReadOptions& options = {}) {
    const SvgRead r = readBody("<path d=\"" + d + "\"/>", options);
    EXPECT_TRUE(r.errors.empty()) << formatDiagnostic(r.errors.front());
    if (r.figures.size() != 1) {
        ADD_FAILURE() << "expected one figure, got " << r.figures.size();
        return {};
    }
    return r.figures.front();
}

/// A point of the page (y down) in the model: y flipped.
Point3 m(double x, double y) { return {x, -y, 0.0}; }

using Points = std::vector<Point3>;

/// The control points of each piece of the figure's paths, in order.
std::vector<Points> piecesOf(const Figure& f) {
    std::vector<Points> out;
    for (const FigurePath& p : f.paths)
        for (const BezierPiece& piece : p.chain.pieces) out.push_back(piece.cp);
    return out;
}

/// The first error of reading `text`, as formatDiagnostic shows it.
std::string firstError(const std::string& text) {
    const SvgRead r = readSvg(text, "t.svg");
    if (r.errors.empty()) return "no error";
    return formatDiagnostic(r.errors.front());
}

TEST(SvgRead, AbsoluteCommands) {
    const Figure f = pathFigure("M1 2 L3 4 H5 V6 C7 8 9 10 11 12 S13 14 15 16 Q17 18 19 20 T21 22 Z");
    const std::vector<Points> expected = {
        {m(1, 2), m(3, 4)},
        {m(3, 4), m(5, 4)},
        {m(5, 4), m(5, 6)},
        {m(5, 6), m(7, 8), m(9, 10), m(11, 12)},
        {m(11, 12), m(13, 14), m(13, 14), m(15, 16)},  // the reflection of (9, 10) about (11, 12)
        {m(15, 16), m(17, 18), m(19, 20)},
        {m(19, 20), m(21, 22), m(21, 22)},  // the reflection of (17, 18) about (19, 20)
        {m(21, 22), m(1, 2)},               // Z closes with a line
    };
    EXPECT_EQ(piecesOf(f), expected);
    ASSERT_EQ(f.paths.size(), 1u);
    EXPECT_TRUE(f.paths[0].closed);
    EXPECT_EQ(f.paths[0].chain.breaks, (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
}

TEST(SvgRead, RelativeCommandsMatchAbsolute) {
    const Figure a = pathFigure("M1 2 L3 4 H5 V6 C7 8 9 10 11 12 S13 14 15 16 Q17 18 19 20 T21 22 Z");
    const Figure r = pathFigure("m1 2 l2 2 h2 v2 c2 2 4 4 6 6 s2 2 4 4 q2 2 4 4 t2 2 z");
    EXPECT_EQ(piecesOf(a), piecesOf(r));
}

TEST(SvgRead, NumberForms) {
    // "-.5.5" is -0.5 then 0.5; signs and dots end a number; exponents in both cases.
    const Figure f = pathFigure("M-.5.5L1e-3+2 1.5E+2-3l.25-.25 -1e1,+2.e0");
    const std::vector<Points> expected = {
        {m(-0.5, 0.5), m(1e-3, 2)},
        {m(1e-3, 2), m(150, -3)},
        {m(150, -3), m(150.25, -3.25)},
        {m(150.25, -3.25), m(140.25, -1.25)},
    };
    EXPECT_EQ(piecesOf(f), expected);
}

TEST(SvgRead, ImplicitRepeats) {
    // Pairs after M are L, after m are l; other commands repeat themselves.
    EXPECT_EQ(piecesOf(pathFigure("M0 0 1 1 2 0")), piecesOf(pathFigure("M0 0 L1 1 L2 0")));
    EXPECT_EQ(piecesOf(pathFigure("m1 1 1 1 1 -1")), piecesOf(pathFigure("M1 1 L2 2 L3 1")));
    EXPECT_EQ(piecesOf(pathFigure("M0 0 C1 1 2 2 3 3 4 4 5 5 6 6")),
              piecesOf(pathFigure("M0 0 C1 1 2 2 3 3 C4 4 5 5 6 6")));
    EXPECT_EQ(piecesOf(pathFigure("M0 0 h1 2 v3")), piecesOf(pathFigure("M0 0 H1 H3 V3")));
    EXPECT_EQ(piecesOf(pathFigure("M0 0 a1 1 0 0 1 1 1 1 1 0 0 1 1 1")),
              piecesOf(pathFigure("M0 0 a1 1 0 0 1 1 1 a1 1 0 0 1 1 1")));
}

TEST(SvgRead, ReflectOnlyAfterTheirOwnKind) {
    // S after Q, and T after C, take the current point as their first control point.
    const Figure s = pathFigure("M0 0 Q1 1 2 0 S3 1 4 0");
    EXPECT_EQ(piecesOf(s)[1], (Points{m(2, 0), m(2, 0), m(3, 1), m(4, 0)}));
    const Figure t = pathFigure("M0 0 C1 1 2 1 3 0 T5 0");
    EXPECT_EQ(piecesOf(t)[1], (Points{m(3, 0), m(3, 0), m(5, 0)}));
    // T after T keeps reflecting: the control point of T1 is (3, -1), of T2 (5, 1).
    const Figure tt = pathFigure("M0 0 Q1 1 2 0 T4 0 T6 0");
    EXPECT_EQ(piecesOf(tt)[2], (Points{m(4, 0), m(5, 1), m(6, 0)}));
}

TEST(SvgRead, SubpathsAndClosing) {
    // After Z a relative command starts from the subpath's start; a Z at
    // the start adds no line; a lone moveto draws nothing.
    const Figure f = pathFigure("M1 1 L3 1 L3 3 Z l1 0 L1 1 z M7 7 M8 8 L9 9");
    ASSERT_EQ(f.paths.size(), 3u);
    EXPECT_TRUE(f.paths[0].closed);
    EXPECT_EQ(f.paths[0].chain.pieceCount(), 3u);
    EXPECT_TRUE(f.paths[1].closed);
    EXPECT_EQ(piecesOf(Figure{"", {f.paths[1]}, {}}), (std::vector<Points>{{m(1, 1), m(2, 1)}, {m(2, 1), m(1, 1)}}));
    EXPECT_FALSE(f.paths[2].closed);
    EXPECT_EQ(piecesOf(Figure{"", {f.paths[2]}, {}}), (std::vector<Points>{{m(8, 8), m(9, 9)}}));
}

/// Each piece of an arc mapped back to the unit circle by the ellipse's
/// inverse map: the largest ||q| - 1| over samples.
double ellipseError(const Figure& f, Point2 centre, double rx, double ry, double degrees) {
    const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
    double worst = 0;
    for (const FigurePath& p : f.paths)
        for (const BezierPiece& piece : p.chain.pieces)
            for (int i = 0; i <= 64; ++i) {
                const Point3 q = piece.eval(i / 64.0);
                const double x = q.x - centre.x, y = -q.y - centre.y;  // back to the page
                const double u = (c * x + s * y) / rx, v = (-s * x + c * y) / ry;
                worst = std::max(worst, std::abs(std::hypot(u, v) - 1));
            }
    return worst;
}

TEST(SvgRead, ArcsLieOnTheirEllipses) {
    // A rotated ellipse through chosen angles: E(θ) = c + R(φ)(rx cos θ, ry sin θ).
    Rng rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        const Point2 centre{rng.uniform(-5, 5), rng.uniform(-5, 5)};
        const double rx = rng.uniform(0.5, 4), ry = rng.uniform(0.5, 4), phi = rng.uniform(-180, 180);
        const double t0 = rng.uniform(0, 2 * M_PI), dt = rng.uniform(-1.95 * M_PI, 1.95 * M_PI);
        const auto at = [&](double t) {
            const double c = std::cos(phi * M_PI / 180), s = std::sin(phi * M_PI / 180);
            const double x = rx * std::cos(t), y = ry * std::sin(t);
            return Point2{centre.x + c * x - s * y, centre.y + s * x + c * y};
        };
        const Point2 p0 = at(t0), p1 = at(t0 + dt);
        const bool large = std::abs(dt) > M_PI, sweep = dt > 0;
        char d[512];
        std::snprintf(d, sizeof d, "M%.17g %.17g A%.17g %.17g %.17g %d %d %.17g %.17g", p0.x, p0.y, rx, ry, phi, large,
                      sweep, p1.x, p1.y);
        const Figure f = pathFigure(d);
        ASSERT_EQ(f.paths.size(), 1u);
        const std::vector<BezierPiece>& pieces = f.paths[0].chain.pieces;
        EXPECT_EQ(pieces.size(), static_cast<std::size_t>(std::ceil(std::abs(dt) / (M_PI / 2))));
        EXPECT_EQ(pieces.front().cp.front(), m(p0.x, p0.y));
        EXPECT_EQ(pieces.back().cp.back(), m(p1.x, p1.y));
        for (const BezierPiece& piece : pieces) {
            ASSERT_EQ(piece.weights.size(), 3u);
            EXPECT_NEAR(piece.weights[1], std::cos(std::abs(dt) / static_cast<double>(pieces.size()) / 2), 1e-9);
        }
        EXPECT_LT(ellipseError(f, centre, rx, ry, phi), 1e-12) << d;
    }
}

TEST(SvgRead, ArcFlagsPickOneOfFourArcs) {
    // From (0, 0) to (1, 1) with radius 1 the centre is (1, 0) or (0, 1).
    // On the page (y down) sweep 1 turns towards increasing angle.
    struct Case {
        const char* flags;
        Point2 centre;
        std::size_t pieces;
    };
    for (const Case& c :
         {Case{"0 1", {0, 1}, 1}, Case{"0 0", {1, 0}, 1}, Case{"1 1", {1, 0}, 3}, Case{"1 0", {0, 1}, 3}}) {
        const Figure f = pathFigure(std::string("M0 0 A1 1 0 ") + c.flags + " 1 1");
        EXPECT_EQ(f.paths[0].chain.pieceCount(), c.pieces) << c.flags;
        EXPECT_LT(ellipseError(f, c.centre, 1, 1, 0), 1e-12) << c.flags;
    }
}

TEST(SvgRead, ArcFlagsWithoutSeparators) {
    EXPECT_EQ(piecesOf(pathFigure("M0 0a1 1 0 00 1 1")), piecesOf(pathFigure("M0 0 a1,1 0 0,0 1,1")));
    EXPECT_EQ(piecesOf(pathFigure("M0 0a1 1 0 111 1")), piecesOf(pathFigure("M0 0 a1 1 0 1 1 1 1")));
}

TEST(SvgRead, RadiiTooSmallAreScaledUp) {
    // Radius 1 cannot span a chord of 4: scaled by sqrt(Λ) = 2, a half circle about (2, 0).
    const Figure f = pathFigure("M0 0 A1 1 0 0 1 4 0");
    EXPECT_EQ(f.paths[0].chain.pieceCount(), 2u);
    EXPECT_LT(ellipseError(f, {2, 0}, 2, 2, 0), 1e-12);
    EXPECT_EQ(f.paths[0].chain.pieces.back().cp.back(), m(4, 0));
}

TEST(SvgRead, ZeroRadiusIsALineWithAWarning) {
    const SvgRead r = readBody("<path d=\"M0 0 A0 1 0 0 1 4 0\"/>");
    ASSERT_EQ(r.figures.size(), 1u);
    EXPECT_EQ(piecesOf(r.figures[0]), (std::vector<Points>{{m(0, 0), m(4, 0)}}));
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(formatDiagnostic(r.warnings[0]),
              "t.svg:2:7: warning: path data at offset 6: an arc with a zero radius is drawn as a straight line "
              "(SVG 1.1 F.6.6)");
    // An arc to its own start is left out.
    EXPECT_EQ(piecesOf(pathFigure("M1 1 A1 1 0 0 1 1 1 L2 2")), (std::vector<Points>{{m(1, 1), m(2, 2)}}));
}

TEST(SvgRead, ArcsAsCubicsWithinTolerance) {
    for (const double tol : {1e-3, 1e-6, 1e-9}) {
        SvgReadOptions o;
        o.arcsAsCubics = true;
        o.arcTolerance = tol;
        const Figure f = pathFigure("M3 0 A3 2 30 1 1 -1 1", o);
        for (const BezierPiece& p : f.paths[0].chain.pieces) {
            EXPECT_EQ(p.degree(), 3);
            EXPECT_FALSE(p.rational());
        }
        const SvgRead circle = readBody("<circle cx=\"1\" cy=\"2\" r=\"5\"/>", o);
        EXPECT_LT(ellipseError(circle.figures[0], {1, 2}, 5, 5, 0), tol) << tol;
        EXPECT_GT(ellipseError(circle.figures[0], {1, 2}, 5, 5, 0), tol / 1000) << tol;
    }
    SvgReadOptions loose;
    loose.arcsAsCubics = true;
    loose.arcTolerance = 3e-4;  // above the 2.7257e-4 of a quarter
    EXPECT_EQ(readBody("<circle r=\"1\"/>", loose).figures[0].paths[0].chain.pieceCount(), 4u);
}

TEST(SvgRead, TransformsOfNestedGroups) {
    // (1, 1): scale(2 3) -> (2, 3); rotate(90) -> (-3, 2); translate(10 20) -> (7, 22).
    const SvgRead r = readBody(
        "<g transform=\"translate(10 20)\"><g transform=\"rotate(90)\">"
        "<path transform=\"scale(2 3)\" d=\"M1 1 L2 0\"/></g></g>");
    ASSERT_EQ(r.figures.size(), 1u);
    EXPECT_EQ(piecesOf(r.figures[0]), (std::vector<Points>{{m(7, 22), m(10, 24)}}));
}

TEST(SvgRead, TransformKinds) {
    const auto end = [](const std::string& transform) {
        const SvgRead r = readBody("<path transform=\"" + transform + "\" d=\"M2 1 L0 0\"/>");
        EXPECT_TRUE(r.errors.empty()) << transform;
        return r.figures.empty() ? Point3{} : r.figures[0].paths[0].chain.pieces[0].cp[0];
    };
    EXPECT_EQ(end("matrix(1 2 3 4 5 6)"), m(1 * 2 + 3 * 1 + 5, 2 * 2 + 4 * 1 + 6));
    EXPECT_EQ(end("translate(1)"), m(3, 1));
    EXPECT_EQ(end("scale(2)"), m(4, 2));
    EXPECT_EQ(end("rotate(90, 1, 1)"), m(1, 2));
    EXPECT_EQ(end("rotate(-90)"), m(1, -2));
    EXPECT_NEAR(end("skewX(45)").x, 3, 1e-15);
    EXPECT_NEAR(end("skewY(45)").y, -3, 1e-15);
    // A list applies right to left: translate(scale(p)).
    EXPECT_EQ(end("translate(1,2) scale(2)"), m(5, 4));
    EXPECT_EQ(end("translate(1,2),scale(2)"), m(5, 4));
}

TEST(SvgRead, ViewBox) {
    // Meet: scale min(200/10, 100/10) = 10, centred in x: (200 - 100) / 2 = 50.
    const std::string body = "<path d=\"M1 1 L2 3\"/>";
    SvgRead r = readSvg(svgOf(body, " width=\"200\" height=\"100\" viewBox=\"0 0 10 10\""), "t.svg");
    EXPECT_EQ(piecesOf(r.figures[0]), (std::vector<Points>{{m(60, 10), m(70, 30)}}));
    EXPECT_EQ(r.width, 200);
    EXPECT_EQ(r.height, 100);
    r = readSvg(svgOf(body, " width=\"200\" height=\"100\" viewBox=\"1 1 10 10\" preserveAspectRatio=\"none\""),
                "t.svg");
    EXPECT_EQ(piecesOf(r.figures[0]), (std::vector<Points>{{m(0, 0), m(20, 20)}}));
    r = readSvg(svgOf(body, " width=\"200\" height=\"100\" viewBox=\"0 0 10 10\" preserveAspectRatio=\"xMinYMin\""),
                "t.svg");
    EXPECT_EQ(piecesOf(r.figures[0]), (std::vector<Points>{{m(10, 10), m(20, 30)}}));
    // A viewBox alone: user units, and its size.
    r = readSvg(svgOf(body, " viewBox=\"0 0 10 20\""), "t.svg");
    EXPECT_EQ(piecesOf(r.figures[0]), (std::vector<Points>{{m(1, 1), m(2, 3)}}));
    EXPECT_EQ(r.width, 10);
    EXPECT_EQ(r.height, 20);
    r = readSvg(svgOf(body, " width=\"1in\" height=\"25.4mm\""), "t.svg");
    EXPECT_EQ(r.width, 96);
    EXPECT_DOUBLE_EQ(r.height, 96);
}

TEST(SvgRead, RoundedRect) {
    const SvgRead r = readBody("<rect id=\"box\" x=\"1\" y=\"2\" width=\"10\" height=\"6\" rx=\"2\"/>");
    ASSERT_EQ(r.figures.size(), 1u);
    const Figure& f = r.figures[0];
    EXPECT_EQ(f.name, "box");
    ASSERT_EQ(f.paths.size(), 1u);
    EXPECT_TRUE(f.paths[0].closed);
    const std::vector<BezierPiece>& p = f.paths[0].chain.pieces;
    ASSERT_EQ(p.size(), 8u);
    EXPECT_EQ(p[0].cp, (Points{m(3, 2), m(9, 2)}));
    // The corner after it: a quarter ellipse about (9, 4), rx = ry = 2.
    EXPECT_EQ(p[1].cp, (Points{m(9, 2), m(11, 2), m(11, 4)}));
    EXPECT_EQ(p[1].weights, (std::vector<double>{1, std::sqrt(0.5), 1}));
    EXPECT_LT(ellipseError(Figure{"", {FigurePath{{{p[1]}, {0, 1}}, false}}, {}}, {9, 4}, 2, 2, 0), 1e-14);
    for (std::size_t k = 0; k < p.size(); ++k) EXPECT_EQ(p[k].cp.back(), p[(k + 1) % p.size()].cp.front()) << k;
    // Radii clamped to half the side; ry alone sets rx.
    const SvgRead pill = readBody("<rect width=\"10\" height=\"4\" ry=\"2\"/>");
    EXPECT_EQ(pill.figures[0].paths[0].chain.pieceCount(), 6u);  // the short sides vanish
    const SvgRead plain = readBody("<rect width=\"10\" height=\"4\"/>");
    EXPECT_EQ(
        piecesOf(plain.figures[0]),
        (std::vector<Points>{{m(0, 0), m(10, 0)}, {m(10, 0), m(10, 4)}, {m(10, 4), m(0, 4)}, {m(0, 4), m(0, 0)}}));
}

TEST(SvgRead, CircleEllipseLinePolygonPolyline) {
    const SvgRead r = readBody(
        "<circle cx=\"1\" cy=\"2\" r=\"3\"/><ellipse cx=\"1\" cy=\"2\" rx=\"3\" ry=\"1\"/>"
        "<line x1=\"0\" y1=\"0\" x2=\"1\" y2=\"2\"/><polygon points=\"0,0 1,0 1,1\"/>"
        "<polyline points=\"0 0, 1 0, 1 1\"/>");
    ASSERT_EQ(r.figures.size(), 5u);
    const std::vector<BezierPiece>& c = r.figures[0].paths[0].chain.pieces;
    ASSERT_EQ(c.size(), 4u);
    EXPECT_EQ(c[0].cp, (Points{m(4, 2), m(4, 5), m(1, 5)}));  // from (cx + r, cy) towards +y on the page
    EXPECT_EQ(c[3].cp.back(), m(4, 2));
    EXPECT_TRUE(r.figures[0].paths[0].closed);
    EXPECT_LT(ellipseError(r.figures[1], {1, 2}, 3, 1, 0), 1e-15);
    EXPECT_EQ(piecesOf(r.figures[2]), (std::vector<Points>{{m(0, 0), m(1, 2)}}));
    EXPECT_FALSE(r.figures[2].paths[0].closed);
    EXPECT_EQ(piecesOf(r.figures[3]),
              (std::vector<Points>{{m(0, 0), m(1, 0)}, {m(1, 0), m(1, 1)}, {m(1, 1), m(0, 0)}}));
    EXPECT_TRUE(r.figures[3].paths[0].closed);
    EXPECT_EQ(piecesOf(r.figures[4]), (std::vector<Points>{{m(0, 0), m(1, 0)}, {m(1, 0), m(1, 1)}}));
    EXPECT_FALSE(r.figures[4].paths[0].closed);
}

TEST(SvgRead, FillRuleAndNames) {
    const SvgRead r = readBody(
        "<g fill-rule=\"evenodd\"><path id=\"a\" d=\"M0 0 L1 1\"/>"
        "<path id=\"b\" style=\"stroke: red; fill-rule : nonzero\" d=\"M0 0 L1 1\"/>"
        "<g style=\"fill-rule:nonzero\"><path d=\"M0 0 L1 1\" fill-rule=\"evenodd\"/></g></g>"
        "<path d=\"M0 0 L1 1\"/>");
    ASSERT_EQ(r.figures.size(), 4u);
    EXPECT_EQ(r.figures[0].name, "a");
    EXPECT_EQ(r.figures[0].rule, FillRule::EvenOdd);
    EXPECT_EQ(r.figures[1].name, "b");
    EXPECT_EQ(r.figures[1].rule, FillRule::NonZero);
    EXPECT_EQ(r.figures[2].name, "");
    EXPECT_EQ(r.figures[2].rule, FillRule::EvenOdd);
    EXPECT_EQ(r.figures[3].rule, FillRule::NonZero);
}

TEST(SvgRead, UseDrawsTheElementItNames) {
    const SvgRead r = readBody(
        "<defs><path id=\"p\" d=\"M0 0 L1 0\"/></defs>"
        "<use href=\"#p\" x=\"2\" y=\"3\"/><use id=\"u\" xlink:href=\"#p\" transform=\"scale(2)\"/>");
    EXPECT_TRUE(r.errors.empty());
    ASSERT_EQ(r.figures.size(), 2u);
    EXPECT_EQ(r.figures[0].name, "p");
    EXPECT_EQ(piecesOf(r.figures[0]), (std::vector<Points>{{m(2, 3), m(3, 3)}}));
    EXPECT_EQ(r.figures[1].name, "u");
    EXPECT_EQ(piecesOf(r.figures[1]), (std::vector<Points>{{m(0, 0), m(2, 0)}}));
    // A symbol's content is drawn as a group, each shape by its own id.
    const SvgRead s = readBody(
        "<symbol id=\"s\" transform=\"translate(1 0)\"><path id=\"q\" d=\"M0 0 L1 0\"/></symbol>"
        "<use href=\"#s\" y=\"1\"/>");
    ASSERT_EQ(s.figures.size(), 1u);
    EXPECT_EQ(s.figures[0].name, "q");
    EXPECT_EQ(piecesOf(s.figures[0]), (std::vector<Points>{{m(1, 1), m(2, 1)}}));
}

/// A drawing's body and the first error of reading it.
struct ErrorCase {
    const char* body;
    const char* expected;
};

TEST(SvgRead, PathDataErrorsAreLocated) {
    // The last: the second element on a line, its d after another attribute.
    const ErrorCase cases[] = {
        {"<path id=\"a\"\n      d=\"M0 0 L\"/>",
         "t.svg:3:7: error: path data at offset 6: expected a number after 'L', found the end of the data"},
        {"<path d=\"M0 0 X1\"/>", "t.svg:2:7: error: path data at offset 5: unknown path command 'X'"},
        {"<path d=\"L0 0\"/>",
         "t.svg:2:7: error: path data at offset 0: path data must begin with 'M' or 'm', found 'L'"},
        {"<path d=\"M0 0 A1 1 0 2 0 1 1\"/>",
         "t.svg:2:7: error: path data at offset 12: expected an arc flag (0 or 1) after 'A', found '2'"},
        {"<path d=\"M0 0 L1 #\"/>", "t.svg:2:7: error: path data at offset 8: expected a number after 'L', found '#'"},
        {"<path d=\"M0 0 L1e 2\"/>",
         "t.svg:2:7: error: path data at offset 6: the exponent of a number has no digits (after 'L')"},
        {"<path d=\"M0 0 L1 2 ?\"/>", "t.svg:2:7: error: path data at offset 10: expected a path command, found '?'"},
        {"<path d=\"M0 0\"/><path id=\"x\"   d=\"M0 0 L1\"/>",
         "t.svg:2:32: error: path data at offset 7: expected a number after 'L', found the end of the data"},
    };
    for (const ErrorCase& c : cases) EXPECT_EQ(firstError(svgOf(c.body)), c.expected) << c.body;
    // What came before the error is drawn.
    const SvgRead r = readBody("<path d=\"M0 0 L1 1 L2\"/>");
    ASSERT_EQ(r.figures.size(), 1u);
    EXPECT_EQ(piecesOf(r.figures[0]), (std::vector<Points>{{m(0, 0), m(1, 1)}}));
}

TEST(SvgRead, DocumentErrorsAreLocated) {
    const ErrorCase cases[] = {
        {"<use href=\"#nothing\"/>", "t.svg:2:6: error: href '#nothing' names no element of this document"},
        {"<rect width=\"3em\" height=\"1\"/>",
         "t.svg:2:7: error: width: unknown unit 'em' (swept reads px, mm, cm, in, pt, pc and plain numbers)"},
        {"<g>\n  <path transform=\"rotate(1 2)\" d=\"M0 0 L1 1\"/></g>",
         "t.svg:3:9: error: transform at offset 0: rotate takes 1 or 3 numbers, found 2"},
        {"<path transform=\"spin(1)\" d=\"M0 0 L1 1\"/>",
         "t.svg:2:7: error: transform at offset 0: unknown transform 'spin'"},
        {"<circle r=\"-1\"/>", "t.svg:2:9: error: r must not be negative, found -1"},
        {"<polygon points=\"0 0 1 x\"/>", "t.svg:2:10: error: points at offset 6: expected a number, found 'x'"},
        {"<use href=\"#a\" id=\"a\"/>", "t.svg:2:6: error: href '#a': <use> nested more than 32 deep (a cycle?)"},
    };
    for (const ErrorCase& c : cases) EXPECT_EQ(firstError(svgOf(c.body)), c.expected) << c.body;
    EXPECT_EQ(firstError("<svg>\n<path d=\"M0 0\">\n</svg>\n").rfind("t.svg:2:1: error: malformed XML: ", 0), 0u)
        << firstError("<svg>\n<path d=\"M0 0\">\n</svg>\n");
    EXPECT_EQ(firstError("<html/>"), "t.svg:1:1: error: the root element is <html>, not <svg>");
}

TEST(SvgRead, WarningsAreLocated) {
    const SvgRead r =
        readSvg(svgOf("<polyline points=\"0 0 1 1 2\"/>\n<path fill-rule=\"odd\" d=\"M0 0 L1 1\"/>", " width=\"100%\""),
                "t.svg");
    EXPECT_TRUE(r.errors.empty());
    std::vector<std::string> got;
    for (const Diagnostic& d : r.warnings) got.push_back(formatDiagnostic(d));
    EXPECT_EQ(got, (std::vector<std::string>{
                       "t.svg:1:41: warning: width in % is relative to a viewport swept does not have; read as absent",
                       "t.svg:2:11: warning: points: an odd count of numbers (5); the last is left out",
                       "t.svg:3:7: warning: unknown fill-rule 'odd'; the inherited one is kept",
                   }));
    ASSERT_EQ(r.figures.size(), 2u);
    EXPECT_EQ(r.figures[0].paths[0].chain.pieceCount(), 1u);
}

TEST(SvgRead, NeverThrowsAndLocatesEveryError) {
    const std::string good = svgOf(
        "<g transform=\"rotate(30 1 1) skewX(10)\"><path d=\"M0 0 L1 1 a2 3 4 1 0 5 6 Q1 2 3 4 T5 6 z\"/>"
        "<rect x=\"1\" width=\"4\" height=\"3\" rx=\"1\"/><polygon points=\"0 0 1 1 2 0\"/></g>");
    Rng rng(11);
    for (int trial = 0; trial < 2000; ++trial) {
        std::string text = good;
        const int edits = rng.integer(1, 4);
        for (int e = 0; e < edits; ++e) {
            const std::size_t at = static_cast<std::size_t>(rng.integer(0, static_cast<int>(text.size()) - 1));
            switch (rng.integer(0, 2)) {
                case 0:
                    text.erase(at, 1);
                    break;
                case 1:
                    text[at] = " <>\"=/-.eE0aAzZ#,"[rng.integer(0, 16)];
                    break;
                default:
                    text.resize(at);
                    break;
            }
            if (text.empty()) text = "x";
        }
        const SvgRead r = readSvg(text, "t.svg");
        for (const Diagnostic& d : r.errors) {
            EXPECT_GE(d.loc.line, 1);
            EXPECT_GE(d.loc.column, 1);
            EXPECT_EQ(d.file, "t.svg");
        }
    }
}

/// A random number of k/4 written in one of the forms the grammar allows.
std::string numberText(Rng& rng, double v) {
    char buf[64];
    switch (rng.integer(0, 3)) {
        case 0:
            std::snprintf(buf, sizeof buf, "%g", v);
            break;
        case 1:
            std::snprintf(buf, sizeof buf, "%gE-2", v * 100);
            break;
        case 2:
            std::snprintf(buf, sizeof buf, "%s%g", v >= 0 ? "+" : "", v);
            break;
        default:
            std::snprintf(buf, sizeof buf, "%.3e", v);
            break;
    }
    std::string s = buf;
    // "0.25" as ".25", "-0.5" as "-.5".
    if (s.rfind("0.", 0) == 0) s.erase(0, 1);
    if (s.rfind("-0.", 0) == 0) s.erase(1, 1);
    return s;
}

TEST(SvgRead, RandomPathDataAgainstASimpleEvaluation) {
    // Quarters add exactly, so the end points known here are the exact ones.
    Rng rng(2024);
    for (int trial = 0; trial < 300; ++trial) {
        std::string d;
        std::vector<Point3> ends;  // each segment's end point, in order
        Point2 cur{0, 0}, start{0, 0};
        const auto value = [&] { return rng.integer(-40, 40) / 4.0; };
        const auto sep = [&] { return std::string(rng.integer(0, 1) ? " " : ","); };
        const auto pair = [&](bool relative, Point2& p) {
            const double x = value(), y = value();
            p = relative ? cur + Point2{x, y} : Point2{x, y};
            return " " + numberText(rng, x) + sep() + numberText(rng, y);
        };
        Point2 p;
        d += "M" + pair(false, p);
        cur = start = p;
        const int n = rng.integer(1, 12);
        for (int k = 0; k < n; ++k) {
            const char cmd = "LHVCSQTAZM"[rng.integer(0, 9)];
            const bool relative = rng.integer(0, 1) == 1;
            d += " ";
            d += relative ? static_cast<char>(cmd | 0x20) : cmd;
            Point2 ignored;
            switch (cmd) {
                case 'L':
                case 'T':
                    d += pair(relative, p);
                    break;
                case 'H':
                case 'V': {
                    const double v = value();
                    d += " " + numberText(rng, v);
                    p = cur;
                    (cmd == 'H' ? p.x : p.y) = relative ? (cmd == 'H' ? cur.x : cur.y) + v : v;
                    break;
                }
                case 'C':
                    d += pair(relative, ignored) + pair(relative, ignored) + pair(relative, p);
                    break;
                case 'S':
                case 'Q':
                    d += pair(relative, ignored) + pair(relative, p);
                    break;
                case 'A':
                    d += " 2 1 30 " + std::to_string(rng.integer(0, 1)) + " " + std::to_string(rng.integer(0, 1));
                    d += pair(relative, p);
                    break;
                case 'M':
                    d += pair(relative, p);
                    break;
                default:
                    p = start;
                    break;  // Z
            }
            if (cmd == 'M') {
                start = p;
            } else if (cmd == 'A' && p == cur) {
            } else if (cmd != 'Z' || cur != start) {
                ends.push_back(m(p.x, p.y));
            }
            cur = p;
        }
        const SvgRead r = readBody("<path d=\"" + d + "\"/>");
        ASSERT_TRUE(r.errors.empty()) << d << ": " << formatDiagnostic(r.errors.front());
        // Each segment ends where the evaluation says; an arc may be up to 4 pieces.
        std::vector<BezierPiece> pieces;
        for (const Figure& f : r.figures)
            for (const FigurePath& fp : f.paths)
                pieces.insert(pieces.end(), fp.chain.pieces.begin(), fp.chain.pieces.end());
        std::size_t piece = 0;
        for (const Point3& end : ends) {
            std::size_t tries = 0;
            while (piece < pieces.size() && pieces[piece].cp.back() != end && pieces[piece].rational() && tries < 4) {
                ++piece;
                ++tries;
            }
            ASSERT_LT(piece, pieces.size()) << d;
            EXPECT_EQ(pieces[piece].cp.back(), end) << d;
            ++piece;
        }
        EXPECT_EQ(piece, pieces.size()) << d;
    }
}

}  // namespace
}  // namespace swept::test

namespace swept::test {
namespace {

/// The body of the first fenced block of `language` in `doc`.
std::string fencedBlock(const std::string& doc, const std::string& language) {
    const std::size_t open = doc.find("```" + language + "\n");
    if (open == std::string::npos) return "";
    const std::size_t body = open + 4 + language.size();
    return doc.substr(body, doc.find("```", body) - body);
}

TEST(SvgRead, DocExample) {
    // docs/svg-import.md: its SVG block read as doc.svg gives its text block's errors.
    const std::optional<std::string> doc = readFile(std::string(SWEPT_SOURCE_DIR) + "/docs/svg-import.md");
    ASSERT_TRUE(doc);
    const std::string svg = fencedBlock(*doc, "svg"), expected = fencedBlock(*doc, "text");
    ASSERT_FALSE(svg.empty());
    const SvgRead r = readSvg(svg, "doc.svg");
    std::string got;
    for (const Diagnostic& d : r.errors) got += formatDiagnostic(d) + "\n";
    EXPECT_EQ(got, expected);
    EXPECT_TRUE(r.warnings.empty());
    ASSERT_EQ(r.figures.size(), 1u);
    EXPECT_EQ(r.figures[0].name, "logo");
    EXPECT_EQ(r.figures[0].paths[0].chain.pieceCount(), 1u);
    EXPECT_EQ(r.width, 200);
    EXPECT_EQ(r.height, 100);
}

}  // namespace
}  // namespace swept::test
