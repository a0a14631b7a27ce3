// Nearest point on a curve (curve/nearest.h): a local minimum, not beaten by
// any point of a dense grid, zero on the curve, and closed forms.
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/bezier_curve.h"
#include "swept/curve/curve.h"
#include "swept/curve/nearest.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// Checks the result for q against a dense grid and perturbations of t.
template <class C>
void expectNearest(const C& c, const PointOf<C>& q, double tol, const char* what) {
    const Nearest n = nearestPoint(c, q, tol);
    const Interval d = domainOf(c);
    ASSERT_GE(n.t, d.lo);
    ASSERT_LE(n.t, d.hi);
    const double dist = std::sqrt(n.distanceSquared);
    EXPECT_NEAR(n.distanceSquared, lengthSquared(evalAt(c, n.t) - q), 1e-15 * (1.0 + n.distanceSquared));
    // A local minimum: moving t either way does not get closer.
    for (double dt : {1e-3, 1e-5, 1e-7}) {
        for (double t : {n.t - dt, n.t + dt}) {
            if (t < d.lo || t > d.hi) continue;
            EXPECT_GE(glm::length(evalAt(c, t) - q), dist - 1e-13) << what << ": t = " << n.t << " vs " << t;
        }
    }
    // Global: no grid point is closer, beyond tol.
    const int samples = 20000;
    for (int i = 0; i <= samples; ++i) {
        const double t = d.lo + (d.hi - d.lo) * i / samples;
        EXPECT_GE(glm::length(evalAt(c, t) - q), dist - tol) << what << ": grid t = " << t << " beats t = " << n.t;
    }
}

TEST(NearestPoint, LocalAndGlobalOnRandomBezierCurves) {
    Rng rng(501);
    for (int trial = 0; trial < 60; ++trial) {
        BezierCurve<Point2> c2;
        BezierCurve<Point3> c3;
        const int degree = rng.integer(1, 6);
        for (int i = 0; i <= degree; ++i) {
            c2.cp.push_back(randomPoint<Point2>(rng, -1, 1));
            c3.cp.push_back(randomPoint<Point3>(rng, -1, 1));
        }
        for (double spread : {0.3, 1.5, 10.0}) {
            expectNearest(c2, randomPoint<Point2>(rng, -spread, spread), 1e-9, "2D");
            expectNearest(c3, randomPoint<Point3>(rng, -spread, spread), 1e-9, "3D");
        }
    }
}

TEST(NearestPoint, LocalAndGlobalOnCubicsAndPiecewiseCurves) {
    Rng rng(502);
    for (int trial = 0; trial < 40; ++trial) {
        const CubicBezier<Point2> b{{randomPoint<Point2>(rng, -1, 1), randomPoint<Point2>(rng, -1, 1),
                                     randomPoint<Point2>(rng, -1, 1), randomPoint<Point2>(rng, -1, 1)}};
        std::vector<Point3> cp;
        for (int i = 0; i < 13; ++i) cp.push_back(rng.point(-1, 1));
        const PiecewiseCubic pc = *piecewiseBezier(cp);  // four pieces, corners at the joints
        for (int k = 0; k < 3; ++k) {
            expectNearest(b, randomPoint<Point2>(rng, -1.5, 1.5), 1e-9, "cubic");
            expectNearest(pc, rng.point(-1.5, 1.5), 1e-9, "piecewise");
        }
    }
}

TEST(NearestPoint, PointsOnTheCurveAreAtDistanceZero) {
    Rng rng(503);
    for (int trial = 0; trial < 200; ++trial) {
        BezierCurve<Point3> c;
        for (int i = 0, n = rng.integer(2, 7); i <= n; ++i) c.cp.push_back(rng.point(-1, 1));
        const double t = rng.uniform(0.0, 1.0);
        const Nearest n = nearestPoint(c, evalAt(c, t));
        EXPECT_LE(n.distanceSquared, 1e-26) << "t = " << t << ", found " << n.t;
    }
}

TEST(NearestPoint, ClosedForms) {
    // y = x^2 on [-1, 1] (x = 2t - 1). From (0, a), a < 1/2, the vertex is
    // nearest; from (0, 1) the two points x = ±1/sqrt(2), at distance^2 3/4.
    const QuadraticBezier<Point2> parabola{{Point2{-1.0, 1.0}, Point2{0.0, -1.0}, Point2{1.0, 1.0}}};
    for (double a : {-3.0, -0.2, 0.0, 0.3, 0.49}) {
        const Nearest n = nearestPoint(parabola, {0.0, a}, 1e-12);
        EXPECT_NEAR(n.t, 0.5, 1e-9) << "a = " << a;
        EXPECT_NEAR(n.distanceSquared, a * a, 1e-15) << "a = " << a;
    }
    const Nearest two = nearestPoint(parabola, {0.0, 1.0}, 1e-12);
    EXPECT_NEAR(two.distanceSquared, 0.75, 1e-15);
    EXPECT_NEAR(std::abs(2.0 * two.t - 1.0), std::sqrt(0.5), 1e-9);

    // Beyond the end of a straight cubic: the end point, exactly.
    const CubicBezier<Point3> line{{Point3(0.0), Point3(0.5, 0, 0), Point3(0.6, 0, 0), Point3(2.0, 0, 0)}};
    const Nearest end = nearestPoint(line, {3.0, 4.0, 0.0});
    EXPECT_EQ(end.t, 1.0);
    EXPECT_NEAR(end.distanceSquared, 1.0 + 16.0, 1e-14);
    const Nearest start = nearestPoint(line, {-1.0, 0.0, 1.0});
    EXPECT_EQ(start.t, 0.0);
    EXPECT_NEAR(start.distanceSquared, 2.0, 1e-15);
    // Beside it: the foot of the perpendicular, found on the uneven parametrisation.
    const Nearest foot = nearestPoint(line, {1.3, 0.0, -0.25}, 1e-12);
    EXPECT_NEAR(line.eval(foot.t).x, 1.3, 1e-12);
    EXPECT_NEAR(foot.distanceSquared, 0.0625, 1e-15);

    // A right-angle corner between two straight pieces: from outside the
    // angle the corner itself is nearest (no stationary point of the
    // distance there); from inside, the foot on the nearer leg.
    const std::vector<Point3> cp{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {3, 1, 0}, {3, 2, 0}, {3, 3, 0}};
    const PiecewiseCubic corner = *piecewiseBezier(cp);
    const Nearest outside = nearestPoint(corner, {4.0, -1.0, 0.0}, 1e-12);
    EXPECT_NEAR(outside.t, 1.0, 1e-9);
    EXPECT_NEAR(outside.distanceSquared, 2.0, 1e-12);
    const Nearest inside = nearestPoint(corner, {2.0, 0.5, 0.0}, 1e-12);
    EXPECT_NEAR(inside.distanceSquared, 0.25, 1e-15);
    EXPECT_NEAR(corner.eval(inside.t).x, 2.0, 1e-12);
}

}  // namespace
}  // namespace swept::test
