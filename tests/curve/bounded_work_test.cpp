// Work that the data cannot make unbounded: the arc-length integrator on
// speeds that overflow, knot vectors whose tolerance merges knots (a crash
// before), each finishing in bounded time with an honest result.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <future>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/arc_length.h"
#include "swept/curve/bezier_chain.h"
#include "swept/curve/bezier_curve.h"
#include "swept/curve/bspline.h"
#include "swept/curve/chain_analysis.h"
#include "swept/curve/knot_vector.h"

namespace swept {
namespace {

/// Runs f on a thread; a failure, and the end of the program, when it does
/// not finish in `seconds` (the thread could not be joined).
template <class F>
auto finishesWithin(int seconds, F f) {
    auto run = std::async(std::launch::async, f);
    if (run.wait_for(std::chrono::seconds(seconds)) != std::future_status::ready) {
        ADD_FAILURE() << "did not finish within " << seconds << " s: a hang";
        std::_Exit(1);
    }
    return run.get();
}

TEST(BoundedWork, ArcLengthOfAnOverflowingSpeedStopsAndSaysSo) {
    // A rational piece with a control point at 1e300 and weights too far
    // apart for the exact path (measured as any curve): |C'| overflows to
    // infinity, the error estimate is NaN, and the integrator recursed to
    // depth 50 everywhere (2^50 steps) before.
    const BezierChain chain{
        {BezierPiece{{Point3(0.0), Point3(1e300, 0, 0), Point3(1, 1, 0), Point3(0, 1, 0)}, {1.0, 1e31, 1.0, 1.0}}},
        {0.0, 1.0}};
    const ArcLengthEstimate e = finishesWithin(60, [&] { return chainArcLengthEstimate(chain, 1e-10); });
    EXPECT_FALSE(e.converged);
}

TEST(BoundedWork, ArcLengthOfAPolynomialPieceAt1e300IsMeasured) {
    // The same control points without weights: a polynomial piece is
    // normalised by its size before its speed is formed, so nothing
    // overflows and the length is measured. x(t) = 3e300 t (1 - t)^2 + ...
    // peaks near 4/9 e300 at t = 1/3: the curve goes out and back, at least
    // twice that, and at most the control polygon.
    const BezierChain chain{{BezierPiece{{Point3(0.0), Point3(1e300, 0, 0), Point3(1, 1, 0), Point3(0, 1, 0)}, {}}},
                            {0.0, 1.0}};
    const ArcLengthEstimate e = finishesWithin(60, [&] { return chainArcLengthEstimate(chain, 1e290); });
    EXPECT_TRUE(e.converged);
    EXPECT_GE(e.length, 2 * (4.0 / 9.0) * 1e300 * (1 - 1e-12));
    EXPECT_LE(e.length, 2e300 * (1 + 1e-12));
}

TEST(BoundedWork, ArcLengthOfAHugeDegreeFifteenCurveIsBounded) {
    std::vector<Point3> cp(16, Point3(0.0));
    for (std::size_t i = 0; i < cp.size(); ++i) {
        const double x = static_cast<double>(i);
        cp[i] = Point3(std::cos(x), std::sin(3.0 * x), 0.5 * x);
    }
    cp[5].y = 6e47;
    const BezierChain chain{{BezierPiece{cp, {}}}, {0.0, 1.0}};
    const ArcLengthEstimate e = finishesWithin(60, [&] { return chainArcLengthEstimate(chain, 1e-10); });
    // The speed squared overflows: no length can be claimed to converge.
    EXPECT_FALSE(e.converged && std::isfinite(e.length) && e.length < 1.0);
}

TEST(BoundedWork, ArcLengthWithATolerancePastRoundingStillConverges) {
    // A tolerance far below the rounding level stops at the rounding floor,
    // converged, as before: the bound is set by precision, not by the data.
    const BezierChain chain{{BezierPiece{{Point3(0.0), Point3(1, 0, 0), Point3(1, 1, 0), Point3(0, 1, 0)}, {}}},
                            {0.0, 1.0}};
    const ArcLengthEstimate e = chainArcLengthEstimate(chain, 1e-300);
    EXPECT_TRUE(e.converged);
    EXPECT_NEAR(e.length, chainArcLength(chain, 1e-12), 1e-12);
}

TEST(BoundedWork, ValidKnotVectorsDecomposeWhateverTheToleranceMerges) {
    // Knot vectors with outliers that stretch the range-relative tolerance
    // until it merges knots of the domain: the decomposition threw
    // std::length_error (a size computed as a negative difference), or gave
    // a piece count that disagreed with the breakpoints.
    std::mt19937 rng(9);
    const double values[] = {0, 1, 2, 1e12, 1e-12, 0.5, 1 + 1e-12, 1e6, -1e12, 3};
    int valid = 0;
    for (int iteration = 0; iteration < 200000; ++iteration) {
        const int p = 1 + static_cast<int>(rng() % 4);
        const std::size_t n = static_cast<std::size_t>(p) + 1 + rng() % 4;
        std::vector<double> U(n + static_cast<std::size_t>(p) + 1);
        for (double& u : U) u = values[rng() % 10];
        std::sort(U.begin(), U.end());
        if (checkKnots(p, U, n).error != BSplineError::None) continue;
        ++valid;
        BSpline c;
        c.degree = p;
        c.knots = U;
        for (std::size_t i = 0; i < n; ++i) c.points.push_back(Point3(double(i), double(i * i), 0.0));
        const std::vector<std::vector<Point3>> pieces = decomposeToBezier(c);
        ASSERT_EQ(domainBreakpoints(p, snapKnots(U)).size(), pieces.size() + 1) << iteration;
        ASSERT_EQ(domainBreakpoints(p, U).size(), pieces.size() + 1) << iteration;
    }
    EXPECT_GT(valid, 1000);
}

TEST(BoundedWork, TheIssuesKnotVectorIsInvalidByItsRuns) {
    // 1e-12 of the range 1e12 is 1: knots 0 and 1 count as one, seven times.
    const std::vector<double> U = {0, 0, 0, 0, 1, 1, 1, 1e12};
    const KnotCheck check = checkKnots(3, U, 4);
    EXPECT_EQ(check.error, BSplineError::MultiplicityTooHigh);
    EXPECT_EQ(check.multiplicity, 7u);
}

TEST(BoundedWork, ADomainSpannedOnlyByAChainWithinTheToleranceIsEmpty) {
    // Each step is within the tolerance (1e-12 of the range 2), the whole
    // is not: the runs make it one knot, so the domain is empty.
    const std::vector<double> U = {0, 0, 1, 1.0000000000015, 1.000000000003, 2, 2};
    EXPECT_EQ(checkKnots(2, U, 4).error, BSplineError::EmptyDomain);
}

TEST(BoundedWork, SnappedKnotsAreEqualWithinARunAndKeepTheRuns) {
    const std::vector<double> U = {0, 0, 1, 1 + 1e-13, 2, 2};
    const std::vector<double> S = snapKnots(U);
    EXPECT_EQ(S, (std::vector<double>{0, 0, 1, 1, 2, 2}));
    EXPECT_EQ(knotRuns(S).size(), knotRuns(U).size());
}

}  // namespace
}  // namespace swept
