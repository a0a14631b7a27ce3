// knots= and weights= are judged by the curve library's own rules
// (checkKnots, checkWeights): what the parser accepts, the library accepts.
#include <gtest/gtest.h>

#include <algorithm>

#include "swept/curve/bspline.h"
#include "swept/curve/knot_vector.h"
#include "swept/curve/nurbs.h"
#include "swept/scene/build.h"
#include "swp_test_helpers.h"

namespace swept::test {
namespace {

TEST(SwpKnots, NearCoincidentKnotsCountAsOneAsTheLibrarySays) {
    // 0 and 1e-13 lie within 1e-12 of the knot range: three knots at 0, one
    // more than degree 1 allows. A curve built from them would not start at
    // its first control point.
    const char* text = "bspline2 c 4 1 3 [0 0] [1 1] [2 0] knots=0,0,1e-13,1,1";
    const std::vector<double> U = {0, 0, 1e-13, 1, 1};
    EXPECT_EQ(validateKnots(1, U, 3), BSplineError::MultiplicityTooHigh);
    const ParseResult r = parseSwp(text, "near.swp");
    ASSERT_FALSE(r.model.has_value());
    ASSERT_EQ(r.errors.size(), 1u) << describe(r.errors);
    EXPECT_EQ(formatDiagnostic(r.errors[0]),
              "near.swp:1:42: error: knot value 0 of bspline2 'c' is repeated 3 times (knots 1 to 3 differ by less "
              "than 1e-12 of the knot range, so they count as one); degree 1 allows at most 2");
}

TEST(SwpKnots, ParserAndLibraryAgreeOnRandomKnotVectors) {
    // Random degrees, point counts and knot vectors, many of them with
    // knots a hair apart (below, at and above the tolerance) and some with
    // the wrong count or a decrease: the parser accepts exactly the ones the
    // library does, and a curve it accepts starts at its first control point
    // wherever the knots are clamped.
    Rng rng(20261217);
    std::size_t accepted = 0, rejected = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const int p = rng.integer(1, 4);
        const std::size_t n = static_cast<std::size_t>(rng.integer(1, 7));
        std::size_t m = n + static_cast<std::size_t>(p) + 1;
        if (rng.integer(0, 9) == 0) m += static_cast<std::size_t>(rng.integer(0, 1)) * 2 - 1;
        const double scale = std::pow(10.0, rng.integer(-6, 6));
        std::vector<double> U;
        double u = 0.0;
        for (std::size_t i = 0; i < m; ++i) {
            switch (rng.integer(0, 5)) {
                case 0:  // the same knot again
                    break;
                case 1:  // a hair above: within the tolerance or just past it
                    u += scale * std::pow(10.0, rng.integer(-15, -10));
                    break;
                case 2:  // rarely, a decrease
                    if (rng.integer(0, 7) == 0) u -= scale * 0.5;
                    break;
                default:
                    u += scale * rng.uniform(0.1, 1.0);
                    break;
            }
            U.push_back(u);
        }
        // The model's text as the formatter writes it: numbers that read
        // back as the same doubles, the knots on the last line.
        SwpModel written;
        SwpObject& c = written.objects.emplace_back();
        c.kind = ObjectKind::BSpline2;
        c.name = "c";
        c.steps = 4;
        c.degree = static_cast<std::uint32_t>(p);
        for (std::size_t i = 0; i < n; ++i) c.points.push_back({double(i), double(i % 2), 0.0});
        c.knotMode = KnotMode::Explicit;
        c.knots = U;
        const std::string text = formatSwp(written);
        SCOPED_TRACE(text);
        const ParseResult r = parseSwp(text, "random.swp");
        const bool libraryAccepts = validateKnots(p, U, n) == BSplineError::None;
        EXPECT_EQ(r.model.has_value(), libraryAccepts) << describe(r.errors);
        if (!r.model) {
            ++rejected;
            // At the knots, or with too few points at COUNT (line 1, column 16).
            const std::size_t knots = text.find("knots=") + 6;
            const SourceLoc knotsLoc{static_cast<int>(std::count(text.begin(), text.begin() + knots, '\n')) + 1,
                                     static_cast<int>(knots - text.rfind('\n', knots))};
            for (const Diagnostic& e : r.errors) {
                const bool atKnots = e.loc.line == knotsLoc.line && e.loc.column == knotsLoc.column;
                EXPECT_TRUE(atKnots || (e.loc.line == 1 && e.loc.column == 16)) << formatDiagnostic(e);
            }
            continue;
        }
        ++accepted;
        const SwpObject& o = r.model->objects[0];
        ASSERT_EQ(o.knots, U);
        const bool clampedStart =
            knotMultiplicity(U, U[static_cast<std::size_t>(p)]) == static_cast<std::size_t>(p) + 1 &&
            knotRuns(U).front().multiplicity == static_cast<std::size_t>(p) + 1;
        if (clampedStart) {
            const std::vector<CurveSample> s = sampleObject(o);
            EXPECT_LT(glm::length(s.front().position - o.points.front()), 1e-9 * (1.0 + static_cast<double>(n)));
        }
    }
    // Both verdicts occur often enough to mean something.
    EXPECT_GT(accepted, 200u);
    EXPECT_GT(rejected, 200u);
}

TEST(SwpKnots, WeightsAreJudgedByTheLibrary) {
    const struct {
        const char* weights;
        const char* message;  ///< empty: accepted
    } cases[] = {
        {"1,0.5,1", ""},
        {"1,1e-15,1", ""},  // the largest spread swept accepts (docs/swp-format.md)
        {"1,0,1", "weight 2 of nurbs2 'n' must be positive (a NURBS needs weights > 0)"},
        {"1,1,-2", "weight 3 of nurbs2 'n' must be positive (a NURBS needs weights > 0)"},
        {"1,1", "nurbs2 'n' has 2 weights for 3 control points; give one weight per point"},
    };
    for (const auto& c : cases) {
        const std::string text = std::string("nurbs2 n 4 2 3 [0 0] [1 1] [2 0] weights=") + c.weights;
        SCOPED_TRACE(text);
        const ParseResult r = parseSwp(text, "w.swp");
        std::vector<double> w;
        for (std::size_t pos = 0, end = 0; end != std::string::npos; pos = end + 1) {
            end = std::string_view(c.weights).find(',', pos);
            w.push_back(std::stod(std::string(c.weights).substr(pos, end - pos)));
        }
        EXPECT_EQ(r.model.has_value(), checkWeights(w, 3).error == WeightError::None);
        if (*c.message == '\0') {
            EXPECT_TRUE(r.model.has_value()) << describe(r.errors);
        } else {
            expectOnlyError(r, {1, 42, c.message});
        }
    }
}

}  // namespace
}  // namespace swept::test
