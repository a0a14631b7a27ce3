// The curve toolkit commands as a user runs them: swept info, flatten, svg
// and ease, and --tolerance on build.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "font_support.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"
#include "test_support.h"

namespace swept::test {
namespace {

// The exact circle of radius 1 about (0, 2) as a NURBS, a bent line of
// length 5 + 4 (a corner at (3, 4)), a 3D cubic B-spline and a closed
// Catmull-Rom section, with a surface each way.
const char* kToolkit =
    "nurbs2 ring 8 2 9 [1 2] [1 3] [0 3] [-1 3] [-1 2] [-1 1] [0 1] [1 1] [1 2]\n"
    "  knots=0,0,0,1,1,2,2,3,3,4,4,4\n"
    "  weights=1,0.7071067811865476,1,0.7071067811865476,1,0.7071067811865476,1,0.7071067811865476,1\n"
    "bezier2 seg 4 1 3 [0 0] [3 4] [3 8]\n"
    "bspline3 spine 8 3 5 [0 0 0] [1 0 1] [1 1 0] [0 1 1] [0 0 2]\n"
    "catmull2 section 6 4 [0.2 0] [0 0.1] [-0.2 0] [0 -0.1] closed=yes\n"
    "srev torus 16 ring axis=x\n"
    "gcyl tube section spine\n";

std::vector<std::string> linesOf(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

/// `swept info` output split into one block per curve (a line that starts
/// without indentation opens a block).
std::vector<std::string> blocksOf(const std::string& out) {
    std::vector<std::string> blocks;
    for (const std::string& line : linesOf(out)) {
        if (!line.empty() && line[0] != ' ') blocks.emplace_back();
        if (!blocks.empty()) blocks.back() += line + "\n";
    }
    return blocks;
}

/// The number after `key` in text; NaN if absent.
double numberAfter(const std::string& text, const std::string& key) {
    const std::size_t at = text.find(key);
    if (at == std::string::npos) return NAN;
    return std::strtod(text.c_str() + at + key.size(), nullptr);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ToolkitCli, InfoDescribesEveryCurve) {
    const std::string dir = makeTempDir();
    const RunResult r = runSwept({"info", writeFile(dir, "t.swp", kToolkit)});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<std::string> b = blocksOf(r.out);
    ASSERT_EQ(b.size(), 4u) << r.out;

    EXPECT_EQ(b[0].rfind("nurbs2 'ring' (line 1)", 0), 0u) << b[0];
    EXPECT_TRUE(contains(b[0], "degree 2 (rational), 4 pieces")) << b[0];
    EXPECT_TRUE(contains(b[0], "joints: 4, 4 G2")) << b[0];  // three inside, and the closing one
    EXPECT_TRUE(contains(b[0], "(closing)")) << b[0];
    EXPECT_NEAR(numberAfter(b[0], "arc length "), 2 * M_PI, 5e-10) << b[0];  // 10 digits
    EXPECT_TRUE(contains(b[0], "bounding box (-1, 1) to (1, 3)")) << b[0];
    EXPECT_NEAR(numberAfter(b[0], "largest curvature "), 1.0, 1e-9) << b[0];

    EXPECT_EQ(b[1].rfind("bezier2 'seg' (line 4)", 0), 0u) << b[1];
    EXPECT_TRUE(contains(b[1], "degree 1, 2 pieces")) << b[1];
    EXPECT_TRUE(contains(b[1], "joints: 1, 1 C0")) << b[1];
    EXPECT_NEAR(numberAfter(b[1], "arc length "), 9.0, 1e-9) << b[1];
    EXPECT_TRUE(contains(b[1], "bounding box (0, 0) to (3, 8)")) << b[1];

    EXPECT_EQ(b[2].rfind("bspline3 'spine' (line 5)", 0), 0u) << b[2];
    EXPECT_TRUE(contains(b[2], "degree 3, 2 pieces")) << b[2];
    EXPECT_TRUE(contains(b[2], "joints: 1, 1 C2")) << b[2];
    EXPECT_TRUE(contains(b[2], ", 17 samples")) << b[2];          // 2 pieces of STEPS 8
    EXPECT_GT(numberAfter(b[2], "arc length "), std::sqrt(4.0));  // longer than its chord

    EXPECT_EQ(b[3].rfind("catmull2 'section' (line 6)", 0), 0u) << b[3];
    EXPECT_TRUE(contains(b[3], "degree 3, 4 pieces")) << b[3];
    EXPECT_TRUE(contains(b[3], "joints: 4")) << b[3];
    EXPECT_TRUE(contains(b[3], "(closing)")) << b[3];
}

TEST(ToolkitCli, InfoAndSvgDescribeAndDrawFigures) {
    // The name plate's text: its font, glyphs and contours, its segments by
    // degree (TrueType: lines and quadratics only); the logo's SVG element.
    SWEPT_REQUIRE_DEJAVU();
    const RunResult r = runSwept({"info", SWEPT_SOURCE_DIR "/examples/nameplate.swp", "--curve", "name"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("text 'name' (line 2): text outlined in a font\n", 0), 0u) << r.out;
    EXPECT_TRUE(contains(r.out, "DejaVuSans-Bold.ttf, 5 glyphs at size 2\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "  7 contours (7 closed), fill rule nonzero\n")) << r.out;
    EXPECT_TRUE(contains(r.out, " quadratics, 0 cubics; ")) << r.out;
    const RunResult logo = runSwept({"info", SWEPT_SOURCE_DIR "/examples/coin.swp", "--curve", "star"});
    ASSERT_EQ(logo.status, 0) << logo.err;
    EXPECT_TRUE(contains(logo.out, "  file logo.svg, element 'star'\n")) << logo.out;
    EXPECT_TRUE(contains(logo.out, "  2 paths (2 closed), fill rule evenodd\n")) << logo.out;
    EXPECT_TRUE(contains(logo.out, "(4 rational: arcs of conics)")) << logo.out;
    // svg draws each contour as a path of its own, exactly: name-1 ... name-7.
    const RunResult svg = runSwept({"svg", SWEPT_SOURCE_DIR "/examples/nameplate.swp", "--curve", "name", "-o", "-"});
    ASSERT_EQ(svg.status, 0) << svg.err;
    EXPECT_TRUE(contains(svg.out, "id=\"name-1\"")) << svg.out;
    EXPECT_TRUE(contains(svg.out, "id=\"name-7\"")) << svg.out;
    EXPECT_FALSE(contains(svg.out, "id=\"name-8\"")) << svg.out;
    EXPECT_TRUE(contains(svg.out, " Q ")) << svg.out;
}

TEST(ToolkitCli, InfoListsEveryCurveOfTheExample) {
    const std::string path = SWEPT_SOURCE_DIR "/examples/curve-kinds.swp";
    const RunResult r = runSwept({"info", path});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto text = readFile(path);
    ASSERT_TRUE(text);
    const ParseResult parsed = parseSwp(*text, "curve-kinds.swp");
    ASSERT_TRUE(parsed.model);
    std::vector<std::string> blocks = blocksOf(r.out);
    std::size_t curves = 0;
    for (const SwpObject& o : parsed.model->objects) {
        if (!isCurve(o.kind)) continue;
        ASSERT_LT(curves, blocks.size()) << r.out;
        const std::string& b = blocks[curves++];
        SCOPED_TRACE(b);
        EXPECT_EQ(b.rfind(labelOf(o) + " (line " + std::to_string(o.loc.line) + ")", 0), 0u);
        const BezierChain chain = chainOfObject(o);
        const std::size_t n = chain.pieceCount();
        EXPECT_TRUE(contains(b, "degree " + std::to_string(chain.degree())));
        EXPECT_TRUE(contains(b, ", " + std::to_string(n) + (n == 1 ? " piece," : " pieces,")));
        EXPECT_TRUE(contains(b, "  joints: "));
        EXPECT_GT(numberAfter(b, "arc length "), 0.0);
        EXPECT_TRUE(contains(b, "  bounding box ("));
        EXPECT_TRUE(contains(b, "  largest curvature"));
    }
    EXPECT_EQ(curves, blocks.size());
    EXPECT_GE(curves, 5u);
}

TEST(ToolkitCli, InfoOnOneCurveAndOnAnUnknownOne) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "t.swp", kToolkit);
    RunResult r = runSwept({"info", model, "--curve", "ring"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::vector<std::string> b = blocksOf(r.out);
    ASSERT_EQ(b.size(), 1u) << r.out;
    EXPECT_EQ(b[0].rfind("nurbs2 'ring'", 0), 0u);
    r = runSwept({"info", model, "--curve", "@4"});  // the N-th object
    ASSERT_EQ(r.status, 0) << r.err;
    b = blocksOf(r.out);
    ASSERT_EQ(b.size(), 1u) << r.out;
    EXPECT_EQ(b[0].rfind("catmull2 'section'", 0), 0u);

    for (const char* bad : {"nosuch", "torus", "@99"}) {  // a surface is no curve
        SCOPED_TRACE(bad);
        r = runSwept({"info", model, "--curve", bad});
        EXPECT_EQ(r.status, 2);
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_TRUE(contains(r.err, std::string("no curve '") + bad + "'")) << r.err;
        EXPECT_TRUE(contains(r.err, "ring seg spine section")) << r.err;
    }
}

struct CsvRow {
    double u = 0, x = 0, y = 0, z = 0;
};

std::vector<CsvRow> parseFlattenCsv(const std::string& out) {
    const std::vector<std::string> lines = linesOf(out);
    EXPECT_FALSE(lines.empty());
    if (lines.empty()) return {};
    EXPECT_EQ(lines[0], "i,u,x,y,z");
    std::vector<CsvRow> rows;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        std::istringstream in(lines[i]);
        std::string field;
        std::vector<double> v;
        while (std::getline(in, field, ',')) v.push_back(std::strtod(field.c_str(), nullptr));
        EXPECT_EQ(v.size(), 5u) << lines[i];
        if (v.size() != 5) continue;
        EXPECT_EQ(v[0], double(i - 1)) << lines[i];
        rows.push_back({v[1], v[2], v[3], v[4]});
    }
    return rows;
}

TEST(ToolkitCli, FlattenPutsThePolylineWithinTheTolerance) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "t.swp", kToolkit);
    const RunResult r = runSwept({"flatten", model, "--curve", "ring", "--tolerance", "1e-3"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<CsvRow> rows = parseFlattenCsv(r.out);
    ASSERT_GE(rows.size(), 10u);
    // Every vertex is on the circle; every chord of angle θ sags
    // 1 - cos(θ/2) <= 1e-3; together they go once around, counter-clockwise.
    double total = 0.0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double dx = rows[i].x, dy = rows[i].y - 2.0;
        EXPECT_NEAR(std::hypot(dx, dy), 1.0, 1e-12) << i;
        EXPECT_EQ(rows[i].z, 0.0);
        if (i == 0) continue;
        EXPECT_LT(rows[i - 1].u, rows[i].u) << i;
        const double px = rows[i - 1].x, py = rows[i - 1].y - 2.0;
        const double theta = std::atan2(px * dy - py * dx, px * dx + py * dy);
        EXPECT_GT(theta, 0.0) << i;
        EXPECT_LE(1.0 - std::cos(0.5 * theta), 1e-3 * (1 + 1e-9)) << i;
        total += theta;
    }
    EXPECT_NEAR(total, 2 * M_PI, 1e-12);
    EXPECT_EQ(rows.front().u, 0.0);
    EXPECT_EQ(rows.back().u, 4.0);
    // 1 - cos(π/n) <= 1e-3 needs n >= 71 equal chords; adaptive chords are
    // not fewer, and a polyline of ten times that is no flattening.
    EXPECT_GE(rows.size(), 71u);
    EXPECT_LE(rows.size(), 710u);

    // Straight pieces get no vertices in between.
    const RunResult seg = runSwept({"flatten", model, "--curve", "seg", "--tolerance", "1e-6", "-q"});
    ASSERT_EQ(seg.status, 0) << seg.err;
    EXPECT_EQ(seg.out, "i,u,x,y,z\n0,0,0,0,0\n1,1,3,4,0\n2,2,3,8,0\n");
    EXPECT_TRUE(seg.err.empty()) << seg.err;

    // The tolerance is required; so is the curve.
    EXPECT_EQ(runSwept({"flatten", model, "--curve", "ring"}).status, 2);
    EXPECT_EQ(runSwept({"flatten", model, "--tolerance", "1e-3"}).status, 2);
    EXPECT_EQ(runSwept({"flatten", model, "--curve", "ring", "--tolerance", "0"}).status, 2);
    EXPECT_EQ(runSwept({"flatten", model, "--curve", "nosuch", "--tolerance", "1e-3"}).status, 2);
}

TEST(ToolkitCli, FlattenWritesAFile) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "t.swp", kToolkit);
    const RunResult r = runSwept({"flatten", model, "--curve", "seg", "--tolerance", "1e-3", "-o", dir + "/f.csv"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "wrote " + dir + "/f.csv")) << r.out;
    EXPECT_EQ(readFile(dir + "/f.csv").value_or(""), "i,u,x,y,z\n0,0,0,0,0\n1,1,3,4,0\n2,2,3,8,0\n");
}

std::size_t countOf(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

TEST(ToolkitCli, SvgDrawsEveryPlanarCurve) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "t.swp", kToolkit);
    const std::string out = dir + "/t.svg";
    RunResult r = runSwept({"svg", model, "-o", out});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "wrote " + out)) << r.out;
    const auto svg = readFile(out);
    ASSERT_TRUE(svg);
    EXPECT_EQ(svg->rfind("<?xml", 0), 0u);
    EXPECT_EQ(countOf(*svg, "<path "), 3u);  // ring, seg, section; not the 3D spine
    EXPECT_TRUE(contains(*svg, "id=\"ring\""));
    EXPECT_TRUE(contains(*svg, "id=\"seg\""));
    EXPECT_TRUE(contains(*svg, "id=\"section\""));
    EXPECT_FALSE(contains(*svg, "id=\"spine\""));
    EXPECT_TRUE(contains(*svg, "d=\"M 0 0 L 3 -4 L 3 -8\"")) << *svg;  // exact, y flipped
    EXPECT_EQ(countOf(*svg, "<circle "), 0u);

    // Chosen curves, with their control points and samples.
    r = runSwept({"svg", model, "-o", out, "--curve", "seg", "--controls", "--samples"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto one = readFile(out);
    ASSERT_TRUE(one);
    EXPECT_EQ(countOf(*one, "<path "), 1u);
    EXPECT_EQ(countOf(*one, "<polyline "), 1u);
    EXPECT_EQ(countOf(*one, "class=\"control\""), 1u + 3u);  // the polygon and its three points
    EXPECT_EQ(countOf(*one, "class=\"sample\""), 2u * 4u + 1u);
}

TEST(ToolkitCli, SvgControlPolygonsAreThePointsTheModelGives) {
    // A Hermite spline's polygon joins its points, not its tangents; a
    // circle has none.
    const std::string dir = makeTempDir();
    const std::string model =
        writeFile(dir, "h.swp", "hermite2 h 4 6 [0 0] [1 0] [2 1] [0 5] [4 0] [1 -1]\ncirc c 8 0.5 center=2,0\n");
    const RunResult r = runSwept({"svg", model, "-o", dir + "/h.svg", "--controls"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto svg = readFile(dir + "/h.svg");
    ASSERT_TRUE(svg);
    EXPECT_EQ(countOf(*svg, "<path "), 2u);
    EXPECT_EQ(countOf(*svg, "<polyline "), 1u);
    EXPECT_TRUE(contains(*svg, "points=\"0 0 2 -1 4 0\"")) << *svg;
    EXPECT_EQ(countOf(*svg, "class=\"control\""), 1u + 3u);
}

TEST(ToolkitCli, SvgOfTheExampleHasAPathPerPlanarCurve) {
    const std::string path = SWEPT_SOURCE_DIR "/examples/curve-kinds.swp";
    const std::string dir = makeTempDir();
    const RunResult r = runSwept({"svg", path, "-o", dir + "/k.svg"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto svg = readFile(dir + "/k.svg");
    ASSERT_TRUE(svg);
    const ParseResult parsed = parseSwp(readFile(path).value_or(""), "k.swp");
    ASSERT_TRUE(parsed.model);
    std::size_t planar = 0;
    for (const SwpObject& o : parsed.model->objects)
        if (isPlanarCurve(o.kind)) {
            ++planar;
            EXPECT_TRUE(contains(*svg, "id=\"" + o.name + "\"")) << o.name;
        }
    EXPECT_EQ(countOf(*svg, "<path "), planar);
}

TEST(ToolkitCli, SvgRefusesA3DCurveAndKeepsOldFilesOnErrors) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "t.swp", kToolkit);
    RunResult r = runSwept({"svg", model, "-o", dir + "/s.svg", "--curve", "spine"});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "3D")) << r.err;
    EXPECT_FALSE(fileExists(dir + "/s.svg"));
    r = runSwept({"svg", model, "-o", dir + "/s.svg", "--curve", "ring", "--curve", "spine"});
    EXPECT_EQ(r.status, 2);
    EXPECT_FALSE(fileExists(dir + "/s.svg"));

    const std::string old = writeFile(dir, "old.svg", "old contents\n");
    const std::string broken = writeFile(dir, "b.swp", "bezier2 a 4 2 4 [0 0] [1 1] [2 0] [3 3]\n");  // 4 != 2k + 1
    r = runSwept({"svg", broken, "-o", old});
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(contains(r.err, "b.swp:1:")) << r.err;
    EXPECT_EQ(readFile(old).value_or(""), "old contents\n");
    // A model with only 3D curves has nothing to draw.
    const std::string only3d =
        writeFile(dir, "c.swp", "bspline3 spine 8 3 5 [0 0 0] [1 0 1] [1 1 0] [0 1 1] [0 0 2]\n");
    r = runSwept({"svg", only3d, "-o", old});
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(readFile(old).value_or(""), "old contents\n");
    EXPECT_EQ(runSwept({"svg", model}).status, 2);  // -o is required
}

/// y of cubic-bezier(x1, y1, x2, y2) at x, by bisection on x(t), which is
/// non-decreasing for x1, x2 in [0, 1].
double easeByBisection(double x1, double y1, double x2, double y2, double x) {
    auto bez = [](double a, double b, double t) {
        const double s = 1 - t;
        return 3 * a * t * s * s + 3 * b * t * t * s + t * t * t;
    };
    if (x <= 0.0 || x >= 1.0) return x <= 0.0 ? 0.0 : 1.0;  // the end points (x(t) may be flat there)
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (bez(x1, x2, mid) < x ? lo : hi) = mid;
    }
    return bez(y1, y2, 0.5 * (lo + hi));
}

std::vector<std::pair<double, double>> parseEase(const RunResult& r) {
    const std::vector<std::string> lines = linesOf(r.out);
    EXPECT_FALSE(lines.empty());
    if (lines.empty()) return {};
    EXPECT_EQ(lines[0], "x,y");
    std::vector<std::pair<double, double>> xy;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const std::size_t comma = lines[i].find(',');
        EXPECT_NE(comma, std::string::npos) << lines[i];
        if (comma == std::string::npos) continue;
        xy.push_back({std::strtod(lines[i].c_str(), nullptr), std::strtod(lines[i].c_str() + comma + 1, nullptr)});
    }
    return xy;
}

TEST(ToolkitCli, EaseEvaluatesPresetsAndCubicBeziers) {
    struct Case {
        std::vector<std::string> spec;
        double x1, y1, x2, y2;
    };
    const std::vector<Case> cases = {
        {{"ease"}, 0.25, 0.1, 0.25, 1.0},
        {{"ease-in"}, 0.42, 0.0, 1.0, 1.0},
        {{"ease-out"}, 0.0, 0.0, 0.58, 1.0},
        {{"ease-in-out"}, 0.42, 0.0, 0.58, 1.0},
        {{"linear"}, 0.0, 0.0, 1.0, 1.0},
        {{"0.1", "0.7", "0.9", "0.2"}, 0.1, 0.7, 0.9, 0.2},
        {{"0.3", "-0.5", "0.6", "1.6"}, 0.3, -0.5, 0.6, 1.6},  // overshoot both ways
        {{"0", "1", "1", "0"}, 0.0, 1.0, 1.0, 0.0},
    };
    const std::vector<double> xs = {0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.spec.front());
        std::vector<std::string> args = {"ease"};
        args.insert(args.end(), c.spec.begin(), c.spec.end());
        for (double x : {0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0}) args.push_back(std::to_string(x));
        const RunResult r = runSwept(args);
        ASSERT_EQ(r.status, 0) << r.err;
        const auto xy = parseEase(r);
        ASSERT_EQ(xy.size(), xs.size()) << r.out;
        for (std::size_t i = 0; i < xs.size(); ++i) {
            EXPECT_EQ(xy[i].first, xs[i]);
            EXPECT_NEAR(xy[i].second, easeByBisection(c.x1, c.y1, c.x2, c.y2, xs[i]), 1e-12) << xs[i];
        }
        EXPECT_EQ(xy.front().second, 0.0);
        EXPECT_EQ(xy.back().second, 1.0);
    }
}

TEST(ToolkitCli, EaseChecksItsArgumentsAndSamples) {
    EXPECT_EQ(runSwept({"ease", "1.5", "0", "0.5", "1", "0.5"}).status, 2);  // x1 outside [0, 1]
    EXPECT_EQ(runSwept({"ease", "0.5", "0", "-0.1", "1", "0.5"}).status, 2);
    EXPECT_EQ(runSwept({"ease", "bouncy", "0.5"}).status, 2);
    EXPECT_EQ(runSwept({"ease", "0.5", "0", "0.5"}).status, 2);  // three numbers
    EXPECT_EQ(runSwept({"ease", "ease", "half"}).status, 2);
    EXPECT_EQ(runSwept({"ease", "ease", "--samples", "1"}).status, 2);
    EXPECT_EQ(runSwept({"ease"}).status, 2);
    const RunResult bad = runSwept({"ease", "1.5", "0", "0.5", "1", "0.5"});
    EXPECT_TRUE(bad.out.empty()) << bad.out;
    EXPECT_TRUE(contains(bad.err, "[0, 1]")) << bad.err;

    const RunResult r = runSwept({"ease", "ease-in-out", "--samples", "5"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto xy = parseEase(r);
    ASSERT_EQ(linesOf(r.out).size(), 6u) << r.out;
    ASSERT_EQ(xy.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(xy[i].first, double(i) / 4.0);
        EXPECT_NEAR(xy[i].second, easeByBisection(0.42, 0, 0.58, 1, double(i) / 4.0), 1e-12);
    }
    EXPECT_NEAR(xy[2].second, 0.5, 1e-15);  // symmetric about the middle
}

std::size_t vertexCountOf(const std::string& objPath) {
    const auto text = readFile(objPath);
    if (!text) return 0;
    std::size_t n = 0;
    for (const std::string& line : linesOf(*text))
        if (line.rfind("v ", 0) == 0) ++n;
    return n;
}

TEST(ToolkitCli, ToleranceOnBuildChangesTheSampling) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "t.swp", kToolkit);
    ASSERT_EQ(runSwept({"build", model, "-q", "-o", dir + "/steps.obj"}).status, 0);
    const RunResult fine = runSwept({"build", model, "-q", "-o", dir + "/fine.obj", "--tolerance", "1e-4"});
    ASSERT_EQ(fine.status, 0) << fine.err;
    const RunResult coarse = runSwept({"build", model, "-q", "-o", dir + "/coarse.obj", "--tolerance", "0.5"});
    ASSERT_EQ(coarse.status, 0) << coarse.err;
    const std::size_t steps = vertexCountOf(dir + "/steps.obj"), f = vertexCountOf(dir + "/fine.obj"),
                      c = vertexCountOf(dir + "/coarse.obj");
    EXPECT_GT(steps, 0u);
    EXPECT_GT(f, steps);
    // STEPS stays a minimum: a loose tolerance changes nothing.
    EXPECT_EQ(c, steps);
    EXPECT_EQ(runSwept({"build", model, "-o", dir + "/x.obj", "--tolerance", "-1"}).status, 2);
    EXPECT_EQ(runSwept({"build", model, "-o", dir + "/x.obj", "--tolerance", "lots"}).status, 2);
    EXPECT_FALSE(fileExists(dir + "/x.obj"));
}

}  // namespace
}  // namespace swept::test
