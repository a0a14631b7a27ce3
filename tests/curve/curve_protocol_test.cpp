// The curve protocol adaptor (curve/curve.h): any type with the members gets
// domainOf, evalAt, derivativeAt and secondDerivativeAt, with the parameter
// clamped to its domain, and so every generic algorithm.
#include <cmath>
#include <type_traits>

#include <gtest/gtest.h>

#include "swept/curve/arc_length.h"
#include "swept/curve/bezier.h"
#include "swept/curve/bspline.h"
#include "swept/curve/curve.h"
#include "swept/curve/hermite.h"
#include "swept/curve/nearest.h"
#include "swept/curve/nurbs.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// y = x^2 on x in [-1, 2], written only with the members of the protocol.
struct Parabola {
    [[nodiscard]] Interval domain() const noexcept { return {-1.0, 2.0}; }
    [[nodiscard]] Point2 eval(double x) const noexcept { return {x, x * x}; }
    [[nodiscard]] Vec2 derivative(double x) const noexcept { return {1.0, 2.0 * x}; }
    [[nodiscard]] Vec2 secondDerivative(double) const noexcept { return {0.0, 2.0}; }
};

TEST(CurveProtocol, ATypeWithTheMembersFollowsIt) {
    static_assert(isMemberCurve<Parabola>);
    static_assert(std::is_same_v<PointOf<Parabola>, Point2>);
    const Parabola c;
    EXPECT_EQ(domainOf(c).lo, -1.0);
    EXPECT_EQ(domainOf(c).hi, 2.0);
    EXPECT_EQ(evalAt(c, 0.5), Point2(0.5, 0.25));
    // Clamped to the domain, NaN to its start.
    EXPECT_EQ(evalAt(c, -3.0), Point2(-1.0, 1.0));
    EXPECT_EQ(derivativeAt(c, 5.0), Vec2(1.0, 4.0));
    EXPECT_EQ(evalAt(c, std::nan("")), Point2(-1.0, 1.0));
    EXPECT_EQ(secondDerivativeAt(c, 0.0), Vec2(0.0, 2.0));
    // The generic algorithms take it: arc length of y = x^2 in closed form,
    // L(x) = (x sqrt(1 + 4x^2) + asinh(2x) / 2) / 2, and the nearest point.
    const auto L = [](double x) { return 0.5 * (x * std::sqrt(1.0 + 4.0 * x * x) + 0.5 * std::asinh(2.0 * x)); };
    EXPECT_NEAR(arcLength(c), L(2.0) - L(-1.0), 1e-9);
    EXPECT_NEAR(nearestPoint(c, Point2(0.0, -1.0)).t, 0.0, 1e-9);
}

TEST(CurveProtocol, SegmentsWithoutADomainLiveOnTheUnitInterval) {
    const CubicHermite<Point3> h{Point3(0.0), Vec3(1.0, 2.0, 0.0), Point3(1.0, 0.0, 0.0), Vec3(0.0, -1.0, 0.0)};
    EXPECT_EQ(domainOf(h).lo, 0.0);
    EXPECT_EQ(domainOf(h).hi, 1.0);
    EXPECT_EQ(evalAt(h, 2.0), h.p1);
    EXPECT_EQ(derivativeAt(h, -1.0), h.m0);
    EXPECT_EQ(secondDerivativeAt(h, 0.25), h.secondDerivative(0.25));
    // A line's hodograph is its constant direction, and it has no curvature.
    const LinearBezier<Point2> line{{Point2(1.0, 1.0), Point2(3.0, 2.0)}};
    EXPECT_EQ(derivativeAt(line, 0.3), Vec2(2.0, 1.0));
    EXPECT_EQ(secondDerivativeAt(line, 0.3), Vec2(0.0));
    // A quadratic: its hodograph's slope, 2(P2 - 2 P1 + P0).
    const QuadraticBezier<Point2> q{{Point2(0.0), Point2(1.0, 2.0), Point2(2.0, 0.0)}};
    EXPECT_EQ(secondDerivativeAt(q, 0.7), Vec2(0.0, -8.0));
}

TEST(CurveProtocol, SplinesFollowItThroughTheirMembers) {
    BSpline b;
    b.degree = 2;
    b.points = {Point3(0.0), Point3(1.0, 1.0, 0.0), Point3(2.0, 0.0, 0.0), Point3(3.0, 1.0, 0.0)};
    b.knots = {0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0};
    ASSERT_EQ(validate(b), BSplineError::None);
    EXPECT_EQ(evalAt(b, -1.0), b.points.front());
    EXPECT_EQ(evalAt(b, 2.0), b.points.back());
    const Nurbs n = toNurbs(b);
    for (int k = 0; k <= 10; ++k) {
        const double u = k / 10.0;
        EXPECT_LE(maxAbs(evalAt(n, u) - evalAt(b, u)), 1e-15);
        EXPECT_LE(maxAbs(derivativeAt(n, u) - derivativeAt(b, u)), 1e-13);
        EXPECT_LE(maxAbs(secondDerivativeAt(n, u) - secondDerivativeAt(b, u)), 1e-12);
    }
}

}  // namespace
}  // namespace swept::test
