// knots= and weights= are judged by the curve library's own rules
// (checkKnots, checkWeights): what the parser accepts, the library accepts.
#include <gtest/gtest.h>

#include <cstdio>

#include "swept/curve/bspline.h"
#include "swept/curve/knot_vector.h"
#include "swept/curve/nurbs.h"
#include "swept/scene/build.h"
#include "swp_test_helpers.h"

namespace swept::test {
namespace {

/// "%.17g" reads back as the same double.
std::string exactText(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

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
        std::string text = "bspline2 c 4 " + std::to_string(p) + " " + std::to_string(n);
        for (std::size_t i = 0; i < n; ++i) text += " [" + std::to_string(i) + " " + std::to_string(i % 2) + "]";
        text += " knots=";
        for (std::size_t i = 0; i < U.size(); ++i) text += (i ? "," : "") + exactText(U[i]);
        SCOPED_TRACE(text);
        const ParseResult r = parseSwp(text, "random.swp");
        const bool libraryAccepts = validateKnots(p, U, n) == BSplineError::None;
        EXPECT_EQ(r.model.has_value(), libraryAccepts) << describe(r.errors);
        if (!r.model) {
            ++rejected;
            // At the knots (or, with too few points, at COUNT).
            const int knotsColumn = static_cast<int>(text.find("knots=")) + 7;
            for (const Diagnostic& e : r.errors)
                EXPECT_TRUE(e.loc.column == knotsColumn || e.loc.column == 16) << e.message;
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
        {"1,1e-300,1", ""},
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
        EXPECT_EQ(r.model.has_value(), checkWeights(w, 3).error == NurbsError::None);
        if (*c.message == '\0') {
            EXPECT_TRUE(r.model.has_value()) << describe(r.errors);
        } else {
            ASSERT_EQ(r.errors.size(), 1u) << describe(r.errors);
            EXPECT_EQ(r.errors[0].loc.column, 42);
            EXPECT_EQ(r.errors[0].message, c.message);
        }
    }
}

}  // namespace
}  // namespace swept::test
