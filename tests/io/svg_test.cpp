// writeSvg: path commands for lines, quadratics and cubics, vertices on the
// curve for the other pieces, numbers as short as the drawing allows, a view
// box that holds everything drawn, a size in a unit, escaped names, and the
// optional control polygons and samples.
#include "swept/io/svg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "swept/math/number_text.h"
#include "test_support.h"

namespace swept {
namespace {

using test::bernsteinPoint;
using test::Rng;

/// Every tag of the document that starts with `start` ("<path ", ...).
std::vector<std::string> tagsOf(const std::string& doc, const std::string& start) {
    std::vector<std::string> tags;
    for (std::size_t at = doc.find(start); at != std::string::npos; at = doc.find(start, at + 1)) {
        const std::size_t end = doc.find('>', at);
        if (end == std::string::npos) break;
        tags.push_back(doc.substr(at, end - at + 1));
    }
    return tags;
}

/// The value of attribute `name` in a tag; empty if absent.
std::string attribute(const std::string& tag, const std::string& name) {
    const std::string key = " " + name + "=\"";
    const std::size_t at = tag.find(key);
    if (at == std::string::npos) return {};
    const std::size_t from = at + key.size();
    return tag.substr(from, tag.find('"', from) - from);
}

std::vector<std::string> words(const std::string& text) {
    std::vector<std::string> out;
    std::string w;
    for (char c : text) {
        if (c == ' ' || c == ',') {
            if (!w.empty()) out.push_back(w);
            w.clear();
        } else {
            w += c;
        }
    }
    if (!w.empty()) out.push_back(w);
    return out;
}

/// A number written by writeSvg; the whole word must be the number.
double numberOf(const std::string& word) {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    EXPECT_EQ(end, word.c_str() + word.size()) << "'" << word << "' is not a number";
    return v;
}

/// One command of a path: its letter and its points, y flipped back to the model's.
struct PathCommand {
    char letter = 0;
    std::vector<Point3> points;
};

std::vector<PathCommand> parsePath(const std::string& d) {
    std::vector<PathCommand> commands;
    std::vector<double> numbers;
    auto flush = [&] {
        if (commands.empty()) return;
        EXPECT_EQ(numbers.size() % 2, 0u) << d;
        for (std::size_t i = 0; i + 1 < numbers.size(); i += 2)
            commands.back().points.push_back({numbers[i], -numbers[i + 1], 0.0});
        numbers.clear();
    };
    for (const std::string& w : words(d)) {
        if (w.size() == 1 && std::isalpha(static_cast<unsigned char>(w[0]))) {
            flush();
            commands.push_back({w[0], {}});
        } else {
            EXPECT_FALSE(commands.empty()) << "a number before the first command: " << d;
            EXPECT_NE(w, "-0") << d;
            numbers.push_back(numberOf(w));
        }
    }
    flush();
    return commands;
}

struct ViewBox {
    double x = 0, y = 0, w = 0, h = 0;
    /// Whether the model point (y up) lies strictly inside.
    [[nodiscard]] bool holds(const Point3& p) const { return p.x > x && p.x < x + w && -p.y > y && -p.y < y + h; }
};

ViewBox viewBoxOf(const std::string& doc) {
    const std::vector<std::string> svg = tagsOf(doc, "<svg ");
    EXPECT_EQ(svg.size(), 1u);
    if (svg.empty()) return {};
    const std::vector<std::string> v = words(attribute(svg.front(), "viewBox"));
    EXPECT_EQ(v.size(), 4u);
    if (v.size() != 4) return {};
    return {numberOf(v[0]), numberOf(v[1]), numberOf(v[2]), numberOf(v[3])};
}

/// Distance from p to the piece: a fine grid, then golden-section search
/// beside the nearest grid point.
double distanceToPiece(const BezierPiece& piece, const Point3& p) {
    return test::minimumOnGrid([&](double t) { return glm::length(bernsteinPoint(piece, t) - p); }, 0.0, 1.0, 2000, 60);
}

SvgCurve curveOf(const std::string& name, std::vector<BezierPiece> pieces) {
    SvgCurve c;
    c.name = name;
    c.chain.pieces = std::move(pieces);
    for (std::size_t k = 0; k <= c.chain.pieces.size(); ++k) c.chain.breaks.push_back(static_cast<double>(k));
    return c;
}

TEST(Svg, LinesQuadraticsAndCubicsAreWrittenWithinATwentiethOfTheTolerance) {
    // Numbers that need all their digits to read back exactly (0.1, 1/3)
    // and a y of 0.
    const SvgCurve c = curveOf("mixed", {{{{0.1, 0, 0}, {1.0 / 3, 0.5, 0}}, {}},
                                         {{{1.0 / 3, 0.5, 0}, {2, 1.5, 0}, {3, 0.25, 0}}, {}},
                                         {{{3, 0.25, 0}, {3.5, -1, 0}, {4.25, 2.0 / 3, 0}, {5, 0.1, 0}}, {}},
                                         {{{5, 0.1, 0}, {6, -7e-5, 0}}, {}}});
    const SvgOptions options;  // tolerance 1e-3, finer than half a pixel here
    const double within = options.tolerance / 20;
    const std::string doc = writeSvg({c}, options);
    const std::vector<std::string> paths = tagsOf(doc, "<path ");
    ASSERT_EQ(paths.size(), 1u);
    const std::string d = attribute(paths[0], "d");
    const std::vector<PathCommand> cmds = parsePath(d);
    ASSERT_EQ(cmds.size(), 5u) << d;
    const char letters[] = {'M', 'L', 'Q', 'C', 'L'};
    for (std::size_t i = 0; i < cmds.size(); ++i) EXPECT_EQ(cmds[i].letter, letters[i]) << i;
    ASSERT_EQ(cmds[0].points.size(), 1u);
    EXPECT_EQ(cmds[0].points[0], c.chain.pieces[0].cp[0]);
    for (std::size_t k = 0; k < 4; ++k) {
        const std::vector<Point3>& cp = c.chain.pieces[k].cp;
        ASSERT_EQ(cmds[k + 1].points.size(), cp.size() - 1) << k;
        for (std::size_t i = 1; i < cp.size(); ++i) {
            EXPECT_LE(std::abs(cmds[k + 1].points[i - 1].x - cp[i].x), within) << k << " " << i;
            EXPECT_LE(std::abs(cmds[k + 1].points[i - 1].y - cp[i].y), within) << k << " " << i;
        }
    }
    // 1/3 and 2/3 in four digits; 7e-5 is more than 5e-5 from 0, so it stays.
    EXPECT_NE(d.find("0.3333 -0.5"), std::string::npos) << d;
    EXPECT_NE(d.find("4.25 -0.6667"), std::string::npos) << d;
    EXPECT_NE(d.find("6 7e-05"), std::string::npos) << d;
}

/// The significant digits of a number's text: "0.00166" has 3, "1.5e-05" 2.
std::size_t significantDigits(const std::string& text) {
    std::string mantissa = text.substr(0, text.find_first_of("eE"));
    std::string digits;
    for (char ch : mantissa)
        if (ch >= '0' && ch <= '9') digits += ch;
    const std::size_t first = digits.find_first_not_of('0');
    if (first == std::string::npos) return 1;
    digits = digits.substr(first);
    // Trailing zeros of an integer count as written; %g writes none after a point.
    return digits.size();
}

TEST(Svg, WidthsAndDotsAreShortAndWithinAHundredthOfAPixel) {
    // The width of a drawing of a 1.26-wide curve gave a line width of
    // 0.0016562500000000002 view-box units.
    Rng rng(6837);
    for (int i = 0; i < 60; ++i) {
        const double scale = std::pow(10.0, rng.uniform(-6, 6));
        SvgCurve c = curveOf(
            "c",
            {{{scale * rng.point(-1, 1), scale * rng.point(-1, 1), scale * rng.point(-1, 1), scale * rng.point(-1, 1)},
              {}}});
        for (Point3& p : c.chain.pieces[0].cp) p.z = 0.0;
        c.controlPolygon = c.chain.pieces[0].cp;
        c.samples = {c.chain.pieces[0].cp[0]};
        SvgOptions options;
        options.controls = options.samples = true;
        options.tolerance = svgDefaultTolerance({c.chain}, options);
        const std::string doc = writeSvg({c}, options);
        const ViewBox box = viewBoxOf(doc);
        const double pixel = box.w / options.widthPixels;
        const std::string path = tagsOf(doc, "<path ").front();
        // Within a hundredth of a pixel of 2, 3 or 4 pixels takes at most
        // four significant digits (three where the leading digit allows).
        const std::string width = attribute(path, "stroke-width");
        EXPECT_LE(significantDigits(width), 4u) << width;
        EXPECT_NEAR(numberOf(width), 2 * pixel, 0.011 * pixel) << width;
        for (const std::string& circle : tagsOf(doc, "<circle ")) {
            const std::string r = attribute(circle, "r");
            EXPECT_LE(significantDigits(r), 4u) << r;
            EXPECT_TRUE(std::abs(numberOf(r) - 3 * pixel) <= 0.011 * pixel ||
                        std::abs(numberOf(r) - 1.8 * pixel) <= 0.011 * pixel)
                << r;
        }
        const std::string polyline = tagsOf(doc, "<polyline ").front();
        const std::vector<std::string> dash = words(attribute(polyline, "stroke-dasharray"));
        ASSERT_EQ(dash.size(), 2u);
        EXPECT_NEAR(numberOf(dash[0]), 4 * pixel, 0.011 * pixel) << dash[0];
        EXPECT_NEAR(numberOf(dash[1]), 3 * pixel, 0.011 * pixel) << dash[1];
        for (const std::string& w : dash) EXPECT_LE(significantDigits(w), 4u) << w;
    }
}

TEST(Svg, CoordinatesAreNeverLongerThanTheirExactText) {
    // Random cubics at random magnitudes and tolerances: each coordinate
    // within a twentieth of the tolerance (or of half a pixel) and never
    // longer than the shortest text that reads back exactly.
    Rng rng(2026);
    for (int i = 0; i < 200; ++i) {
        const double scale = std::pow(10.0, rng.uniform(-8, 8));
        BezierPiece cubic;
        for (int k = 0; k < 4; ++k) cubic.cp.push_back(scale * rng.point(-1, 1));
        for (Point3& p : cubic.cp) p.z = 0.0;
        SvgOptions options;
        options.tolerance = scale * std::pow(10.0, rng.uniform(-12, 0));
        const std::string doc = writeSvg({curveOf("c", {cubic})}, options);
        const ViewBox box = viewBoxOf(doc);
        const double within = std::min(options.tolerance, 0.5 * box.w / options.widthPixels) / 20;
        const std::vector<std::string> d = words(attribute(tagsOf(doc, "<path ").front(), "d"));
        // M x y C x y x y x y
        ASSERT_EQ(d.size(), 10u);
        const std::size_t at[] = {1, 4, 6, 8};
        for (std::size_t k = 0; k < 4; ++k) {
            for (int axis = 0; axis < 2; ++axis) {
                const double exact = axis == 0 ? cubic.cp[k].x : -cubic.cp[k].y;
                const std::string& text = d[at[k] + static_cast<std::size_t>(axis)];
                EXPECT_LE(std::abs(numberOf(text) - exact), within) << text << " for " << shortestText(exact);
                EXPECT_LE(text.size(), shortestText(exact == 0.0 ? 0.0 : exact).size()) << text;
            }
        }
    }
}

TEST(Svg, WithoutAUnitTheDrawingIs800PixelsWide) {
    const std::string doc = writeSvg({curveOf("l", {{{{0, 0, 0}, {4, 1, 0}}, {}}})}, SvgOptions{});
    const std::string svg = tagsOf(doc, "<svg ").front();
    EXPECT_EQ(attribute(svg, "width"), "800px");
    const ViewBox box = viewBoxOf(doc);
    EXPECT_EQ(attribute(svg, "height"), shortestText(std::round(800 * box.h / box.w)) + "px");
}

/// A length attribute "12.5mm": its number, after checking its unit.
double lengthIn(const std::string& text, const std::string& unit) {
    EXPECT_GE(text.size(), unit.size()) << text;
    if (text.size() < unit.size()) return 0.0;
    EXPECT_EQ(text.substr(text.size() - unit.size()), unit) << text;
    return numberOf(text.substr(0, text.size() - unit.size()));
}

TEST(Svg, AUnitGivesTheViewBoxItsSizeTimesTheScale) {
    const SvgCurve c = curveOf("c", {{{{-1, 0, 0}, {0, 2, 0}, {2, 2, 0}, {3, 0.5, 0}}, {}}});
    const struct {
        SvgUnit unit;
        const char* name;
        double pixels;  // CSS px in one unit
    } units[] = {{SvgUnit::Mm, "mm", 96 / 25.4},
                 {SvgUnit::Cm, "cm", 96 / 2.54},
                 {SvgUnit::In, "in", 96},
                 {SvgUnit::Px, "px", 1}};
    for (const auto& u : units) {
        for (double scale : {1.0, 2.5, 1e-3, 40.0}) {
            SCOPED_TRACE(std::string(u.name) + " scale " + std::to_string(scale));
            EXPECT_EQ(pixelsPerUnit(u.unit), u.pixels);
            EXPECT_STREQ(unitName(u.unit), u.name);
            SvgOptions options;
            options.unit = u.unit;
            options.scale = scale;
            options.tolerance = svgDefaultTolerance({c.chain}, options);
            // A fifth of a pixel, in model units.
            EXPECT_DOUBLE_EQ(options.tolerance, 1 / (5 * scale * u.pixels));
            const std::string doc = writeSvg({c}, options);
            const std::string svg = tagsOf(doc, "<svg ").front();
            const ViewBox box = viewBoxOf(doc);
            // The view box in model units: the curve's box, 4 by 2, and a margin.
            EXPECT_NEAR(box.w, 4 * 1.1, 1e-9);
            EXPECT_NEAR(box.h, 2 + 0.4, 1e-9);
            const double hundredthPixel = 0.01 / u.pixels;
            EXPECT_NEAR(lengthIn(attribute(svg, "width"), u.name), box.w * scale, hundredthPixel);
            EXPECT_NEAR(lengthIn(attribute(svg, "height"), u.name), box.h * scale, hundredthPixel);
            // Lines two CSS pixels wide whatever the unit: 2 px in model units.
            const double pixel = 1 / (scale * u.pixels);
            EXPECT_NEAR(numberOf(attribute(tagsOf(doc, "<path ").front(), "stroke-width")), 2 * pixel, 0.01 * pixel);
        }
    }
}

TEST(Svg, HigherDegreesAndHyperbolicPiecesBecomePolylinesOnTheCurve) {
    const BezierPiece quartic{{{0, 0, 0}, {1, 2, 0}, {2, -2, 0}, {3, 3, 0}, {4, 0, 0}}, {}};
    // A hyperbolic arc (middle weight above the ends'): SVG has no command for it.
    const BezierPiece hyperbolic{{{4, 0, 0}, {6, 0, 0}, {6, 2, 0}}, {1.0, 2.0, 1.0}};
    const BezierPiece cubic{{{6, 2, 0}, {6, 3, 0}, {7, 3, 0}, {7, 4, 0}}, {}};
    const SvgCurve c = curveOf("bent", {quartic, hyperbolic, cubic});
    std::size_t previousVertices = 0;
    for (double tol : {1e-2, 1e-3, 1e-4}) {
        SCOPED_TRACE("tolerance " + std::to_string(tol));
        SvgOptions options;
        options.tolerance = tol;
        const std::string doc = writeSvg({c}, options);
        const std::vector<std::string> paths = tagsOf(doc, "<path ");
        ASSERT_EQ(paths.size(), 1u);
        const std::vector<PathCommand> cmds = parsePath(attribute(paths[0], "d"));
        ASSERT_EQ(cmds.size(), 4u);
        EXPECT_EQ(cmds[0].letter, 'M');
        EXPECT_EQ(cmds[1].letter, 'L');
        EXPECT_EQ(cmds[2].letter, 'L');
        EXPECT_EQ(cmds[3].letter, 'C');
        // Each polyline ends exactly at its piece's end and has vertices on it.
        ASSERT_GE(cmds[1].points.size(), 2u);
        ASSERT_GE(cmds[2].points.size(), 2u);
        // Every vertex within a twentieth of the tolerance in x and y.
        const double within = std::sqrt(2.0) * tol / 20;
        EXPECT_EQ(cmds[1].points.back(), quartic.cp.back());
        EXPECT_LE(maxAbs(cmds[2].points.back() - hyperbolic.cp.back()), tol / 20);
        for (const Point3& v : cmds[1].points) EXPECT_LE(distanceToPiece(quartic, v), within);
        for (const Point3& v : cmds[2].points) EXPECT_LE(distanceToPiece(hyperbolic, v), within);
        // The chords are within the tolerance: their midpoints.
        Point3 from = cmds[0].points[0];
        for (const Point3& v : cmds[1].points) {
            EXPECT_LE(distanceToPiece(quartic, 0.5 * (from + v)), tol * (1 + 1e-9));
            from = v;
        }
        for (const Point3& v : cmds[2].points) {
            EXPECT_LE(distanceToPiece(hyperbolic, 0.5 * (from + v)), tol * (1 + 1e-9));
            from = v;
        }
        // The cubic stays exact whatever the tolerance.
        ASSERT_EQ(cmds[3].points.size(), 3u);
        for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(cmds[3].points[i], cubic.cp[i + 1]);
        const std::size_t vertices = cmds[1].points.size() + cmds[2].points.size();
        EXPECT_GT(vertices, previousVertices);
        previousVertices = vertices;
    }
}

/// The numbers after each A of path data `d`.
std::vector<std::vector<double>> arcsOf(const std::string& d) {
    std::vector<std::vector<double>> arcs;
    bool inArc = false;
    for (const std::string& w : words(d)) {
        if (w.size() == 1 && std::isalpha(static_cast<unsigned char>(w[0]))) {
            inArc = w == "A";
            if (inArc) arcs.emplace_back();
        } else if (inArc) {
            arcs.back().push_back(numberOf(w));
        }
    }
    return arcs;
}

TEST(Svg, ArcsOfCirclesAndEllipsesAreWrittenExactlyAsArcCommands) {
    // The quarter circle of radius 2 about (4, 2), from (4, 0) to (6, 2),
    // counter-clockwise in the model: clockwise in SVG's y-down frame.
    const BezierPiece quarter{{{4, 0, 0}, {6, 0, 0}, {6, 2, 0}}, {1.0, std::sqrt(0.5), 1.0}};
    // The same quarter of the ellipse x²/9 + y² = 1 turned by 30°, its end
    // weights not 1 (the same curve as 1, w/√(w0 w2), 1).
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    const auto turned = [&](double x, double y) { return Point3{c * x - s * y, s * x + c * y, 0.0}; };
    const BezierPiece elliptic{{turned(3, 0), turned(3, 1), turned(0, 1)}, {2.0, 2.0 * std::sqrt(0.5), 2.0}};
    const std::string doc = writeSvg({curveOf("round", {quarter}), curveOf("oval", {elliptic})}, {});
    const std::vector<std::string> paths = tagsOf(doc, "<path ");
    ASSERT_EQ(paths.size(), 2u);
    const std::vector<std::vector<double>> round = arcsOf(attribute(paths[0], "d"));
    ASSERT_EQ(round.size(), 1u);
    ASSERT_EQ(round[0].size(), 7u);
    EXPECT_EQ(round[0][0], 2.0);  // rx
    EXPECT_EQ(round[0][1], 2.0);  // ry
    EXPECT_EQ(round[0][2], 0.0);  // a circle has no axis to turn
    EXPECT_EQ(round[0][3], 0.0);  // large-arc
    EXPECT_EQ(round[0][4], 0.0);  // sweep: clockwise in SVG's frame is the negative direction
    EXPECT_EQ(round[0][5], 6.0);
    EXPECT_EQ(round[0][6], -2.0);
    const std::vector<std::vector<double>> oval = arcsOf(attribute(paths[1], "d"));
    ASSERT_EQ(oval.size(), 1u);
    ASSERT_EQ(oval[0].size(), 7u);
    const double within = 1e-3 / 20 * 2;  // the default tolerance's rounding, and some
    EXPECT_NEAR(oval[0][0], 3.0, within);
    EXPECT_NEAR(oval[0][1], 1.0, within);
    // Turned by -30° in SVG's frame (y down), or by 150°: the same axis.
    EXPECT_NEAR(std::remainder(oval[0][2] + 30.0, 180.0), 0.0, 1e-3);
    EXPECT_EQ(oval[0][4], 0.0);
}

TEST(Svg, ViewBoxHoldsEveryControlPointAndWhatIsDrawn) {
    Rng rng(5101);
    for (int i = 0; i < 40; ++i) {
        std::vector<SvgCurve> curves;
        const int count = rng.integer(1, 3);
        const double scale = std::pow(10.0, rng.uniform(-3, 3));
        for (int j = 0; j < count; ++j) {
            std::vector<BezierPiece> pieces;
            Point3 start = scale * rng.point(-1, 1);
            for (int k = rng.integer(1, 3); k > 0; --k) {
                BezierPiece piece;
                piece.cp.push_back(start);
                for (int n = rng.integer(1, 5); n > 0; --n) piece.cp.push_back(scale * rng.point(-1, 1));
                for (Point3& p : piece.cp) p.z = 0.0;
                if (j == 1) piece.weights.assign(piece.cp.size(), 2.0);
                start = piece.cp.back();
                pieces.push_back(piece);
            }
            curves.push_back(curveOf("c" + std::to_string(j), pieces));
        }
        // A control polygon and samples that reach outside the curves.
        curves[0].controlPolygon = {{-5 * scale, 0, 0}, {0, 0, 0}};
        curves[0].samples = {{0, 6 * scale, 0}};
        SvgOptions options;
        options.tolerance = 1e-2 * scale;
        ViewBox box = viewBoxOf(writeSvg(curves, options));
        for (const SvgCurve& c : curves)
            for (const BezierPiece& piece : c.chain.pieces)
                for (const Point3& p : piece.cp) EXPECT_TRUE(box.holds(p)) << i;
        // The margin is 5 % of the larger side: tight, not loose.
        EXPECT_FALSE(box.holds({-5 * scale, 0, 0}) && box.holds({0, 6 * scale, 0}));
        options.controls = true;
        options.samples = true;
        box = viewBoxOf(writeSvg(curves, options));
        EXPECT_TRUE(box.holds({-5 * scale, 0, 0})) << i;
        EXPECT_TRUE(box.holds({0, 6 * scale, 0})) << i;
    }
}

TEST(Svg, NamesAreEscaped) {
    SvgCurve c = curveOf("a<b>&\"c\"", {{{{0, 0, 0}, {1, 1, 0}}, {}}});
    const std::string doc = writeSvg({c}, SvgOptions{});
    // The id an XML name, the name itself in data-name with entities.
    EXPECT_NE(doc.find("id=\"a_3Cb_3E_26_22c_22\""), std::string::npos) << doc;
    EXPECT_NE(doc.find("data-name=\"a&lt;b&gt;&amp;&quot;c&quot;\""), std::string::npos) << doc;
    EXPECT_EQ(doc.find("<b>"), std::string::npos);
    EXPECT_EQ(doc.find("\"c\""), std::string::npos);
}

TEST(Svg, ControlsAndSamplesAddPolylinesAndDots) {
    SvgCurve c = curveOf("s", {{{{0, 0, 0}, {1, 2, 0}, {3, 2, 0}, {4, 0, 0}}, {}}});
    c.controlPolygon = c.chain.pieces[0].cp;
    c.samples = {{0, 0, 0}, {2, 1.5, 0}, {4, 0, 0}};
    SvgCurve line = curveOf("l", {{{{0, -1, 0}, {4, -1, 0}}, {}}});

    std::string doc = writeSvg({c, line}, SvgOptions{});
    EXPECT_TRUE(tagsOf(doc, "<polyline ").empty());
    EXPECT_TRUE(tagsOf(doc, "<circle ").empty());

    SvgOptions options;
    options.controls = true;
    doc = writeSvg({c, line}, options);
    std::vector<std::string> polylines = tagsOf(doc, "<polyline ");
    ASSERT_EQ(polylines.size(), 1u);  // the line has no control polygon
    const std::vector<std::string> p = words(attribute(polylines[0], "points"));
    ASSERT_EQ(p.size(), 2 * c.controlPolygon.size());
    for (std::size_t i = 0; i < c.controlPolygon.size(); ++i) {
        EXPECT_EQ(numberOf(p[2 * i]), c.controlPolygon[i].x);
        EXPECT_EQ(-numberOf(p[2 * i + 1]), c.controlPolygon[i].y);
    }
    std::vector<std::string> circles = tagsOf(doc, "<circle ");
    ASSERT_EQ(circles.size(), c.controlPolygon.size());
    for (std::size_t i = 0; i < circles.size(); ++i) {
        EXPECT_EQ(attribute(circles[i], "class"), "control");
        EXPECT_EQ(numberOf(attribute(circles[i], "cx")), c.controlPolygon[i].x);
        EXPECT_EQ(-numberOf(attribute(circles[i], "cy")), c.controlPolygon[i].y);
        EXPECT_GT(numberOf(attribute(circles[i], "r")), 0.0);
    }

    options.controls = false;
    options.samples = true;
    doc = writeSvg({c, line}, options);
    EXPECT_TRUE(tagsOf(doc, "<polyline ").empty());
    circles = tagsOf(doc, "<circle ");
    ASSERT_EQ(circles.size(), c.samples.size());
    for (std::size_t i = 0; i < circles.size(); ++i) {
        EXPECT_EQ(attribute(circles[i], "class"), "sample");
        EXPECT_EQ(numberOf(attribute(circles[i], "cx")), c.samples[i].x);
        EXPECT_EQ(-numberOf(attribute(circles[i], "cy")), c.samples[i].y);
    }
}

TEST(Svg, DocumentIsWellFormed) {
    const SvgCurve a = curveOf("first", {{{{0, 0, 0}, {1, 1, 0}, {2, 0, 0}}, {}}});
    const SvgCurve b = curveOf("second", {{{{0, 1, 0}, {1, 2, 0}, {2, 2, 0}, {2, 3, 0}, {1, 3, 0}}, {}}});
    SvgOptions options;
    options.controls = options.samples = true;
    options.widthPixels = 640;
    const std::string doc = writeSvg({a, b}, options);
    EXPECT_EQ(doc.rfind("<?xml", 0), 0u);
    EXPECT_EQ(tagsOf(doc, "<svg").size(), 1u);
    EXPECT_EQ(tagsOf(doc, "</svg>").size(), 1u);
    ASSERT_GE(doc.size(), 7u);
    EXPECT_EQ(doc.substr(doc.size() - 7), "</svg>\n");
    const std::vector<std::string> paths = tagsOf(doc, "<path ");
    ASSERT_EQ(paths.size(), 2u);
    EXPECT_EQ(attribute(paths[0], "id"), "first");
    EXPECT_EQ(attribute(paths[1], "id"), "second");
    // Every element but the root closes itself; brackets and quotes balance.
    for (const char* tag : {"<path ", "<circle ", "<polyline "})
        for (const std::string& t : tagsOf(doc, tag)) {
            EXPECT_EQ(t.substr(t.size() - 2), "/>") << t;
            EXPECT_EQ(std::count(t.begin(), t.end(), '"') % 2, 0) << t;
        }
    EXPECT_EQ(std::count(doc.begin(), doc.end(), '<'), std::count(doc.begin(), doc.end(), '>'));
    // The size follows the width and the view box's aspect.
    const std::string svg = tagsOf(doc, "<svg ").front();
    const ViewBox box = viewBoxOf(doc);
    EXPECT_EQ(attribute(svg, "width"), "640px");
    EXPECT_EQ(attribute(svg, "height"), shortestText(std::round(640.0 * box.h / box.w)) + "px");
    EXPECT_EQ(attribute(svg, "xmlns"), "http://www.w3.org/2000/svg");
}

}  // namespace
}  // namespace swept
