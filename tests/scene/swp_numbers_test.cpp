// The numbers, ratios and names the SWP parser accepts (docs/swp-format.md,
// "Numbers swept accepts"), and what it does at the edges: every case of a
// number that used to give NaN, a crash or a hang is a located error here,
// and models at the very edges of the range build into finite meshes.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <future>
#include <string>
#include <vector>

#include "scene/swp_scanner.h"  // nameProblem
#include "swept/curve/chain_analysis.h"
#include "swept/mesh/check.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"

namespace swept {
namespace {

/// The errors of a model, each "line:column: message".
std::vector<std::string> errorsOf(const std::string& text) {
    const ParseResult r = parseSwp(text, "m.swp");
    std::vector<std::string> out;
    for (const Diagnostic& d : r.errors)
        out.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) + ": " + d.message);
    return out;
}

/// One error, at line:column, whose message holds `needle`.
void expectOneError(const std::string& text, int line, int column, const std::string& needle) {
    const std::vector<std::string> errors = errorsOf(text);
    ASSERT_EQ(errors.size(), 1u) << text << (errors.empty() ? "" : "\n" + errors.front());
    const std::string at = std::to_string(line) + ":" + std::to_string(column) + ": ";
    EXPECT_EQ(errors[0].rfind(at, 0), 0u) << errors[0];
    EXPECT_NE(errors[0].find(needle), std::string::npos) << errors[0];
}

TEST(SwpNumbers, BeyondTheRangeIsALocatedErrorNamingTheNumber) {
    // Each of these wrote NaN or infinity into an OBJ, with exit 0.
    expectOneError("bez2 p 8 4 [0 0] [1 0] [1 1] [3.5e38 1]\nsrev s 8 p\n", 1, 31, "'3.5e38' is out of range");
    expectOneError("bez2 p 8 4 [0 0] [1 0] [1 1] [1e300 1]\nsrev s 8 p\n", 1, 31, "'1e300' is out of range");
    expectOneError("circ p 8 1 center=1e308,1e308\nsrev s 8 p\n", 1, 19, "'1e308' is out of range");
    expectOneError("circ c 8 0.1\nbez3 w 8 4 [0 0 0] [1e-170 0 0] [1e-170 1e-170 0] [0 1e-170 1e-170]\ngcyl g c w\n", 2,
                   21, "'1e-170' is out of range");
    expectOneError("circ c 8 1e-200\nbez3 w 8 4 [0 0 0] [1 0 0] [1 1 0] [0 1 1]\ngcyl g c w\n", 1, 10,
                   "'1e-200' is out of range");
    expectOneError("nurbs2 n 8 2 3 [1 0] [1 1] [0 1] weights=1,1e-320,1\nsrev s 8 n\n", 1, 42,
                   "'1e-320' is out of range");
    expectOneError(
        "circ c 8 0.1\nbez3 w 8 4 [0 0 0] [1e160 0 0] [1e160 1e160 0] [0 1e160 1e160]\ngcyl g c w frames=mit\n", 2, 21,
        "'1e160' is out of range");
    // The speeds that made the arc length recurse without end.
    expectOneError("bez2 c 8 4 [0 0] [1e300 0] [1 1] [0 1]\n", 1, 19, "'1e300' is out of range");
    expectOneError("circ c 8 1e200\n", 1, 10, "'1e200' is out of range");
    expectOneError("bspline2 b 8 3 4 [0 0] [1 0] [1 1] [0 1] knots=0,0,0,0,1e-300,1e-300,1e-300,1e-300\n", 1, 48,
                   "'1e-300' is out of range");
    expectOneError("bez2 c 8 4 [0 0] [1 6e47] [1 1] [0 1]\n", 1, 21, "'6e47' is out of range");
    // Overflow and underflow of the text itself.
    expectOneError("circ c 8 1e400\n", 1, 10, "'1e400' is out of range");
    expectOneError("circ c 8 1e-400\n", 1, 10, "'1e-400' is out of range");
    expectOneError("circ c 8 1 tolerance=1e-31\n", 1, 22, "'1e-31' is out of range");
    expectOneError("bez3 c 8 4 [0 0 0] [1 0 0] [1 1 0] [0 1 1] up=1e31,0,0\n", 1, 47, "'1e31' is out of range");
}

TEST(SwpNumbers, TheEdgesOfTheRangeAreAccepted) {
    EXPECT_TRUE(errorsOf("circ c 8 1e30\ncirc d 8 1e-30\ncirc e 8 -0 center=1e29,-1e-30\n").empty());
    EXPECT_TRUE(errorsOf("bez2 c 8 4 [0 0] [1e30 0] [1e30 1e30] [-1e30 1e30]\n").empty());
    EXPECT_TRUE(errorsOf("nurbs2 n 8 2 3 [1 0] [1 1] [0 1] weights=1e-15,1,1\n").empty());
}

TEST(SwpNumbers, HexadecimalInfinityAndNanAreErrorsInPointsAndOptionsAlike) {
    // Points never took them (the course's >> reads no hexadecimal); options
    // took hexadecimal through strtod. Now neither does.
    expectOneError("bez2 c 8 4 [0x1p3 0] [1 0] [1 1] [0 1]\n", 1, 14, "found 'x1p3'");
    expectOneError("circ c 8 1 tolerance=0x1p-3\n", 1, 22, "no hexadecimal");
    expectOneError("circ c 8 1 center=0x10,0\n", 1, 19, "no hexadecimal");
    expectOneError("circ c 8 1 tolerance=inf\n", 1, 22, "found 'inf'");
    expectOneError("circ c 8 1 tolerance=nan\n", 1, 22, "found 'nan'");
    expectOneError("nurbs2 n 8 2 3 [1 0] [1 1] [0 1] weights=1,nan,1\n", 1, 42, "found 'nan'");
    expectOneError("conic2 c 8 [1 0] [1 1] [0 1] w=infinity\n", 1, 32, "found 'infinity'");
    expectOneError("circ c 8 inf\n", 1, 10, "expected the radius");
}

TEST(SwpNumbers, WeightsWithinARatioOf1e15) {
    expectOneError("nurbs2 n 8 2 3 [1 0] [1 1] [0 1] weights=1e-10,1e10,1\n", 1, 42, "a ratio above 1e+15");
    expectOneError("conic2 c 8 [1 0] [1 1] [0 1] w=1e16\n", 1, 32, "a ratio above 1e+15");
}

TEST(SwpNumbers, ExtentsAndKnotRangesBelowDoublePrecisionAreErrors) {
    expectOneError("bez2 c 8 4 [1e10 0] [1e10 1e-8] [1e10 2e-8] [1e10 3e-8]\n", 1, 1, "below double precision");
    expectOneError("circ c 8 1e-20 center=1e10,0\n", 1, 1, "below double precision");
    expectOneError("bspline2 b 8 1 2 [0 0] [1 0] knots=1e10,1e10,10000000000.00001,10000000000.00001\n", 1, 36,
                   "below double precision");
    // A curve of extent 0 is a point, allowed: its surfaces say they collapse.
    EXPECT_TRUE(errorsOf("bez2 c 8 4 [1e10 0] [1e10 0] [1e10 0] [1e10 0]\n").empty());
}

TEST(SwpNumbers, KnotsMergedByTheToleranceAreALocatedErrorNotACrash) {
    // The range-relative tolerance (1e-12 of 1e12 is 1) merges 0 and 1: an
    // uncaught std::length_error in every model command, before.
    const std::string text = "bspline2 p 8 3 4 [1 0] [2 1] [1 2] [2 3] knots=0,0,0,0,1,1,1,1e12\n";
    const std::vector<std::string> errors = errorsOf(text);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].rfind("1:48: ", 0), 0u) << errors[0];
    EXPECT_NE(errors[0].find("count as one"), std::string::npos) << errors[0];
}

TEST(SwpNumbers, AChainOfKnotsWithinTheToleranceIsJudgedAsTheRunsFormIt) {
    // U_p and U_{m-p} differ by more than the tolerance, but through a knot
    // within the tolerance of each: one run, so an empty domain.
    const std::string text =
        "bspline2 b 8 2 4 [0 0] [1 0] [1 1] [0 1] knots=0,0,1,1.0000000000015,1.000000000003,2,2\n";
    const std::vector<std::string> errors = errorsOf(text);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("empty domain"), std::string::npos) << errors[0];
}

TEST(SwpNumbers, InterpWithAllPointsEqualIsAnErrorAsCatmullIs) {
    // It built an empty mesh with exit 0 before, where catmull2 said why.
    expectOneError("interp2 i 8 3 [1 1] [1 1] [1 1]\nsrev s 8 i\n", 1, 13, "no two distinct points");
    expectOneError("catmull2 i 8 3 [1 1] [1 1] [1 1]\nsrev s 8 i\n", 1, 14, "no two distinct points");
    expectOneError("interp3 i 8 2 [1 1 1] [1 1 1]\n", 1, 13, "cubic spline through the points needs at least 2");
    EXPECT_TRUE(errorsOf("interp2 i 8 3 [1 1] [1 1] [2 1]\n").empty());
}

TEST(SwpNumbers, NamesMustBeUtf8WithoutControlCharacters) {
    expectOneError("bez2 c\xff 1 4 [0 0] [1 0] [1 1] [0 1]\n", 1, 7, "invalid UTF-8 (\\xff)");
    expectOneError(
        "bez2 d\x01"
        "e 1 4 [0 0] [1 0] [1 1] [0 1]\n",
        1, 7, "a control character (\\x01)");
    expectOneError(std::string("bez2 ab\0c 1 4 [0 0] [1 0] [1 1] [0 1]\n", 38), 1, 8, "a control character (\\x00)");
    expectOneError("bez2 \xc0\xaf 1 4 [0 0] [1 0] [1 1] [0 1]\n", 1, 6, "invalid UTF-8");       // overlong '/'
    expectOneError("bez2 \xed\xa0\x80 1 4 [0 0] [1 0] [1 1] [0 1]\n", 1, 6, "invalid UTF-8");   // a surrogate
    expectOneError("bez2 x\xc2\x85 1 4 [0 0] [1 0] [1 1] [0 1]\n", 1, 7, "control character");  // U+0085
    expectOneError("circ c 8 1\nsrev s 8 c\x7f\n", 2, 11, "a control character (\\x7f)");
    // Non-ASCII text is a fine name.
    EXPECT_TRUE(errorsOf("bez2 vase\xc3\xa9\xe2\x82\xac\xf0\x9f\x8f\xba 1 4 [0 0] [1 0] [1 1] [0 1]\n").empty());
}

TEST(SwpNumbers, NameProblemPointsAtTheFirstBadByte) {
    EXPECT_FALSE(swp::nameProblem("plain"));
    const auto cut = swp::nameProblem("ab\xe2\x82");
    ASSERT_TRUE(cut);
    EXPECT_EQ(cut->offset, 2u);
    const auto high = swp::nameProblem("\xf4\x90\x80\x80");  // U+110000
    ASSERT_TRUE(high);
    EXPECT_EQ(high->offset, 0u);
}

TEST(SwpNumbers, WarningsAreCappedPerFile) {
    // A revolution of 2 steps is a warning: 1000 of them.
    std::string text = "circ c 4 1\n";
    for (int i = 0; i < 1000; ++i) text += "srev s" + std::to_string(i) + " 2 c\n";
    const ParseResult r = parseSwp(text, "m.swp");
    EXPECT_TRUE(r.errors.empty());
    ASSERT_EQ(r.warnings.size(), kMaxParseWarnings + 1);
    EXPECT_EQ(r.warnings.back().message, "900 more warnings from here on, not shown (the first 100 are)");
    EXPECT_EQ(r.warnings.back().loc.line, 102);
}

TEST(SwpNumbers, ExtensionNotesAreCappedLikeWarnings) {
    std::string text;
    for (int i = 0; i < 500; ++i) text += "circ c" + std::to_string(i) + " 4 1 center=0,0\n";
    const ParseResult r = parseSwp(text, "m.swp");
    ASSERT_EQ(r.extensions.size(), kMaxParseWarnings + 1);
    EXPECT_EQ(r.extensions.back().message, "400 more uses of swept's extensions, not shown (the first 100 are)");
}

/// A model at the edges of the accepted range in every way at once, for
/// every frame mode: every mesh is finite.
TEST(SwpNumbers, ModelsAtTheEdgesOfTheRangeBuildFiniteMeshes) {
    const std::vector<std::string> scales = {"1e30", "1e-30", "1e-15", "1e25"};
    for (const std::string& s : scales) {
        const std::string model = "circ ring 16 " + s +
                                  "\n"
                                  "bezier3 path 16 15 16 [0 0 0] [" +
                                  s + " 0 0] [" + s + " " + s + " 0] [0 " + s + " " + s + "] [0 0 0] [" + s +
                                  " 0 0] [" + s + " " + s + " 0] [0 " + s + " " + s + "] [0 0 0] [" + s + " 0 0] [" +
                                  s + " " + s + " 0] [0 " + s + " " + s + "] [0 0 0] [" + s + " 0 0] [" + s + " " + s +
                                  " 0] [0 " + s + " " + s +
                                  "]\n"
                                  "nurbs3 heavy 16 2 3 [0 0 0] [" +
                                  s + " 0 " + s + "] [" + s + " " + s +
                                  " 0] weights=1,1e15,1\n"
                                  "bspline2 squeezed 16 3 5 [0 0] [" +
                                  s + " 0] [" + s + " " + s + "] [0 " + s +
                                  "] [0 0] "
                                  "knots=0,0,0,0,1e-30,2e-30,2e-30,2e-30,2e-30\n"
                                  "gcyl a ring path\ngcyl b ring heavy\nsrev c 16 squeezed\ngcyl d squeezed heavy\n";
        const ParseResult r = parseSwp(model, "edge.swp");
        ASSERT_TRUE(r.model) << s << ": " << (r.errors.empty() ? "" : formatDiagnostic(r.errors.front()));
        for (FrameMode mode : {FrameMode::Rmf, FrameMode::Mit, FrameMode::Frenet}) {
            BuildOptions options;
            options.frames = mode;
            for (std::size_t i = 0; i < r.model->objects.size(); ++i) {
                const SwpObject& o = r.model->objects[i];
                if (isCurve(o.kind)) {
                    const SampledCurve c = sampleCurve(*r.model, i, options);
                    for (const Frame& f : c.frames)
                        for (const Vec3* v : {&f.origin, &f.tangent, &f.normal, &f.binormal})
                            ASSERT_TRUE(std::isfinite(v->x) && std::isfinite(v->y) && std::isfinite(v->z))
                                << s << " " << o.name << " " << nameOf(mode);
                    const BezierChain chain = chainOfObject(o);
                    const ArcLengthEstimate length = chainArcLengthEstimate(chain, 1e-10 * std::stod(s));
                    EXPECT_TRUE(std::isfinite(length.length)) << s << " " << o.name;
                    EXPECT_TRUE(std::isfinite(chainMaxCurvature(chain).curvature)) << s << " " << o.name;
                    continue;
                }
                const SurfaceMesh<float> mesh = buildSurface<float>(*r.model, i, options);
                EXPECT_EQ(checkMesh(mesh.mesh).nonFinite, 0u) << s << " " << o.name << " " << nameOf(mode);
            }
        }
    }
}

TEST(SwpNumbers, AHundredThousandObjectsParseInLinearTime) {
    // `swept info` on 100 k objects took minutes. The parse and the
    // references of 50 k curves and 50 k surfaces, each naming its curve:
    // a lookup per reference, no scan of all objects.
    std::string text;
    for (int i = 0; i < 50000; ++i) {
        const std::string n = std::to_string(i);
        text += "bez2 c" + n + " 1 4 [0 0] [1 0] [1 1] [0 1]\nsrev s" + n + " 3 c" + n + "\n";
    }
    auto run = std::async(std::launch::async, [&] {
        const ParseResult r = parseSwp(text, "big.swp");
        std::size_t found = 0;
        if (r.model)
            for (int i = 0; i < 50000; i += 997) found += r.model->find("c" + std::to_string(i)).has_value();
        return r.model ? r.model->objects.size() + found : 0;
    });
    if (run.wait_for(std::chrono::seconds(60)) != std::future_status::ready) {
        ADD_FAILURE() << "parsing 100 k objects took over 60 s: a hang";
        std::_Exit(1);  // the future would wait for it
    }
    EXPECT_EQ(run.get(), 100000u + 51u);
}

}  // namespace
}  // namespace swept
