// Arc length and its inverse (curve/arc_length.h) against closed forms and
// against composite Simpson references computed here, split at every kink
// of the speed so that the reference converges at its full order.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/arc_length.h"
#include "swept/curve/bezier_curve.h"
#include "swept/curve/curve.h"
#include "test_support.h"

namespace swept::test {
namespace {

const std::vector<double> kTolerances{1e-3, 1e-5, 1e-7, 1e-9, 1e-11, 1e-12};

/// ∫_a^b |C'(t)| dt by composite Simpson with n (even) intervals: error
/// (b-a) h^4 max|f''''| / 180, below 1e-15 here where |C'| is smooth on [a, b].
template <class C>
double simpsonLength(const C& c, double a, double b, int n = 20000) {
    const double h = (b - a) / n;
    double sum = glm::length(derivativeAt(c, a)) + glm::length(derivativeAt(c, b));
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * glm::length(derivativeAt(c, a + i * h));
    return sum * h / 3.0;
}

/// The cubic with P1 and P2 of the arch (0,0),(0,1),(1,1),(1,0) swapped: a
/// cusp at t = 1/2, where C'(t) = 3(1-2t) ((1-2t), 1) vanishes; |C'(t)| =
/// 3|u| sqrt(u^2 + 1) with u = 1 - 2t.
const BezierCurve<Point2> kCusp{{{0.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}, {1.0, 0.0}}};

/// ∫ |C'| dt from t = 1/2 to the t with 1 - 2t = ±u: (1/2)((1 + u^2)^{3/2} - 1).
double cuspHalfLength(double u) { return 0.5 * (std::pow(1.0 + u * u, 1.5) - 1.0); }

TEST(ArcLength, ParabolaClosedForm) {
    // y = x^2 for x in [-1, 1] (x = 2t - 1); F(x) = x/2 sqrt(1 + 4x^2) + asinh(2x)/4.
    const QuadraticBezier<Point2> parabola{{Point2{-1.0, 1.0}, Point2{0.0, -1.0}, Point2{1.0, 1.0}}};
    const auto F = [](double x) { return 0.5 * x * std::sqrt(1.0 + 4.0 * x * x) + 0.25 * std::asinh(2.0 * x); };
    const double exact = std::sqrt(5.0) + 0.5 * std::asinh(2.0);
    EXPECT_NEAR(F(1.0) - F(-1.0), exact, 1e-15);
    for (double tol : kTolerances) {
        EXPECT_NEAR(arcLength(parabola, tol), exact, tol) << "tol " << tol;
        for (auto [t0, t1] : {std::pair{0.0, 0.5}, {0.123, 0.877}, {0.9, 0.2}, {0.31, 0.31}}) {
            const double part = F(2.0 * t1 - 1.0) - F(2.0 * t0 - 1.0);
            EXPECT_NEAR(arcLength(parabola, t0, t1, tol), part, tol) << "tol " << tol << " on " << t0 << ".." << t1;
        }
    }
    EXPECT_NEAR(arcLength(parabola), exact, kDefaultArcLengthTolerance);
    // Parameters outside the domain clamp to it.
    EXPECT_EQ(arcLength(parabola, -1.0, 2.0, 1e-10), arcLength(parabola, 0.0, 1.0, 1e-10));
}

TEST(ArcLength, StraightLinesWithUnevenControlPoints) {
    const Vec3 dir = glm::normalize(Vec3(1.0, -2.0, 0.5));
    const Point3 o(0.3, 0.1, -0.7);
    // Monotone but uneven: the length is the chord, 3.
    const CubicBezier<Point3> even{{o, o + 0.3 * dir, o + 2.7 * dir, o + 3.0 * dir}};
    // Going back and forth along the line: x(t) has Bernstein coefficients
    // (0, 2, -1, 1), so the point stops (C' = 0) and turns round twice. The
    // length is the total variation of x, through the roots of x'.
    const double xs[4] = {0.0, 2.0, -1.0, 1.0};
    const CubicBezier<Point3> back{{o, o + xs[1] * dir, o + xs[2] * dir, o + xs[3] * dir}};
    const double a = xs[1] - xs[0], b = xs[2] - xs[1], c = xs[3] - xs[2];
    // x'/3 = a(1-t)^2 + 2b t(1-t) + c t^2 = (a - 2b + c) t^2 + 2(b - a) t + a.
    const double qa = a - 2.0 * b + c, qb = 2.0 * (b - a), qc = a;
    const double disc = std::sqrt(qb * qb - 4.0 * qa * qc);
    std::vector<double> ts{0.0, (-qb - disc) / (2.0 * qa), (-qb + disc) / (2.0 * qa), 1.0};
    std::sort(ts.begin(), ts.end());
    ASSERT_GT(ts[1], 0.0);
    ASSERT_LT(ts[2], 1.0);
    const auto x = [&](double t) { return glm::dot(back.eval(t) - o, dir); };
    double variation = 0.0;
    for (int k = 0; k < 3; ++k) variation += std::abs(x(ts[k + 1]) - x(ts[k]));
    for (double tol : kTolerances) {
        EXPECT_NEAR(arcLength(even, tol), 3.0, tol);
        EXPECT_NEAR(arcLength(back, tol), variation, tol) << "tol " << tol;
        // Along the monotone line, the point at arc length s is o + s dir.
        for (double s : {0.0, 0.4, 1.5, 2.99, 3.0}) {
            const Point3 p = evalAtArcLength(even, s, tol);
            EXPECT_NEAR(glm::length(p - (o + s * dir)), 0.0, tol) << "s = " << s << ", tol " << tol;
        }
    }
}

TEST(ArcLength, CircleOfFourCubicArcs) {
    // The usual four-arc circle of radius 2 with handle k = 4/3 tan(pi/8).
    const double r = 2.0, k = 4.0 / 3.0 * std::tan(M_PI / 8.0) * r;
    const std::vector<Point3> cp{{r, 0, 0},   {r, k, 0},   {k, r, 0},  {0, r, 0},  {-k, r, 0}, {-r, k, 0}, {-r, 0, 0},
                                 {-r, -k, 0}, {-k, -r, 0}, {0, -r, 0}, {k, -r, 0}, {r, -k, 0}, {r, 0, 0}};
    const PiecewiseCubic circle = *piecewiseBezier(cp);
    // The arcs meet with equal handles (C1), so |C'| is smooth across joints.
    double reference = 0.0;
    for (int piece = 0; piece < 4; ++piece) reference += simpsonLength(circle, piece, piece + 1.0);
    EXPECT_NEAR(reference, 2.0 * M_PI * r, 2e-3 * r);  // the curve is almost a circle
    for (double tol : kTolerances) EXPECT_NEAR(arcLength(circle, tol), reference, tol + 1e-13) << "tol " << tol;
    // A quarter, from the middle of one arc to the middle of the next.
    const double quarter = simpsonLength(circle, 0.5, 1.5);
    EXPECT_NEAR(arcLength(circle, 0.5, 1.5, 1e-12), quarter, 1e-12);
}

TEST(ArcLength, CuspedCubicClosedFormAndSplitReference) {
    const double exact = 2.0 * cuspHalfLength(1.0);  // 2^{3/2} - 1
    const auto [left, right] = splitAt(kCusp, 0.5);
    const double split = simpsonLength(left, 0.0, 1.0) + simpsonLength(right, 0.0, 1.0);
    EXPECT_NEAR(split, exact, 3e-14);
    // From t = 0.3 the cusp sits at a parameter no subdivision reaches exactly.
    const double fromPoint3 = cuspHalfLength(0.4) + cuspHalfLength(1.0);
    const double fromPoint3Split = simpsonLength(kCusp, 0.3, 0.5) + simpsonLength(kCusp, 0.5, 1.0);
    EXPECT_NEAR(fromPoint3Split, fromPoint3, 3e-14);
    const auto [unused, tail] = splitAt(kCusp, 0.3);  // cusp at local t = 2/7
    for (double tol : kTolerances) {
        EXPECT_NEAR(arcLength(kCusp, tol), exact, tol) << "tol " << tol;
        EXPECT_NEAR(arcLength(kCusp, 0.3, 1.0, tol), fromPoint3, tol) << "tol " << tol;
        EXPECT_NEAR(arcLength(tail, tol), fromPoint3, tol + 1e-14) << "tol " << tol;
    }
}

TEST(ArcLength, CuspsAtRandomParametersAgainstSplitReference) {
    // Affine images of the cusped cubic keep the cusp; cutting them at a
    // random t0 moves it to the random local parameter (1/2 - t0)/(1 - t0).
    Rng rng(401);
    for (int trial = 0; trial < 60; ++trial) {
        const double t0 = rng.uniform(0.0, 0.45);
        const Vec2 e0(rng.uniform(-2, 2), rng.uniform(-2, 2)), e1(rng.uniform(-2, 2), rng.uniform(-2, 2));
        if (std::abs(e0.x * e1.y - e0.y * e1.x) < 0.2) continue;  // keep the map well conditioned
        BezierCurve<Point2> c = splitAt(kCusp, t0).second;
        for (Point2& p : c.cp) p = p.x * e0 + p.y * e1;
        const double tc = (0.5 - t0) / (1.0 - t0);
        const double reference = simpsonLength(c, 0.0, tc) + simpsonLength(c, tc, 1.0);
        for (double tol : {1e-6, 1e-10}) EXPECT_NEAR(arcLength(c, tol), reference, tol + 1e-13) << "trial " << trial;
    }
}

TEST(ArcLength, LoopAgainstReference) {
    // A cubic that crosses itself: |C'| stays smooth, C turns fast in the loop.
    const CubicBezier<Point2> loop{{Point2{0.0, 0.0}, Point2{2.0, 1.5}, Point2{-1.0, 1.5}, Point2{1.0, 0.0}}};
    const double reference = simpsonLength(loop, 0.0, 1.0, 200000);
    for (double tol : kTolerances) EXPECT_NEAR(arcLength(loop, tol), reference, tol + 1e-13) << "tol " << tol;
}

TEST(ArcLength, AdditiveAndInvertedOnRandomCurves) {
    Rng rng(402);
    for (int trial = 0; trial < 100; ++trial) {
        BezierCurve<Point3> c;
        const int degree = rng.integer(1, 6);
        for (int i = 0; i <= degree; ++i) c.cp.push_back(rng.point(-1, 1));
        const double tol = 1e-10;
        const double total = arcLength(c, tol);
        const double t = rng.uniform(0.0, 1.0);
        EXPECT_NEAR(arcLength(c, 0.0, t, tol) + arcLength(c, t, 1.0, tol), total, 3.0 * tol);
        EXPECT_NEAR(arcLength(c, t, 0.0, tol), -arcLength(c, 0.0, t, tol), 2.0 * tol);
        // The inverse: s(0, t(s)) = s, and t(s) increases with s.
        double previous = 0.0;
        for (int k = 0; k <= 10; ++k) {
            const double s = total * k / 10.0;
            const double ts = paramAtArcLength(c, s, tol);
            EXPECT_GE(ts, previous);
            previous = ts;
            EXPECT_NEAR(arcLength(c, 0.0, ts, tol * 0.01), s, tol) << "trial " << trial << ", s = " << s;
            EXPECT_EQ(evalAtArcLength(c, s, tol), evalAt(c, ts));
        }
        EXPECT_EQ(paramAtArcLength(c, -1.0), 0.0);
        EXPECT_EQ(paramAtArcLength(c, total + 1.0), 1.0);
    }
    // Through a cusp, where the speed (Newton's slope) vanishes.
    const double total = arcLength(kCusp, 1e-12);
    for (int k = 1; k < 20; ++k) {
        const double s = total * k / 20.0;
        EXPECT_NEAR(arcLength(kCusp, 0.0, paramAtArcLength(kCusp, s, 1e-10), 1e-13), s, 1e-10);
    }
    EXPECT_NEAR(paramAtArcLength(kCusp, 0.5 * total, 1e-12), 0.5, 1e-6);  // |s - s(1/2)| ~ (t - 1/2)^2
}

}  // namespace
}  // namespace swept::test
