// Properties of piecewise cubic curves (curve/piecewise_cubic.h): piece
// lookup, piecewise Bézier chains, and the uniform cubic B-spline written as
// Bézier pieces, checked against the uniform B-spline basis written here.
#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/piecewise_cubic.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::vector<Point3> randomPoints(Rng& rng, std::size_t n, double lo = -1.0, double hi = 1.0) {
    std::vector<Point3> p(n);
    for (Point3& q : p) q = rng.point(lo, hi);
    return p;
}

double extentOf(const std::vector<Point3>& p) {
    double m = 0.0;
    for (const Point3& q : p) m = std::max(m, maxAbs(q));
    return m;
}

/// The uniform cubic B-spline basis on t in [0, 1] (Farin §7.6), and its
/// first and second derivatives, written out term by term.
std::array<double, 4> basis(double t) {
    const double s = 1.0 - t;
    return {s * s * s / 6.0, (3.0 * t * t * t - 6.0 * t * t + 4.0) / 6.0,
            (-3.0 * t * t * t + 3.0 * t * t + 3.0 * t + 1.0) / 6.0, t * t * t / 6.0};
}
std::array<double, 4> basisD1(double t) {
    const double s = 1.0 - t;
    return {-s * s / 2.0, (9.0 * t * t - 12.0 * t) / 6.0, (-9.0 * t * t + 6.0 * t + 3.0) / 6.0, t * t / 2.0};
}
std::array<double, 4> basisD2(double t) { return {1.0 - t, 3.0 * t - 2.0, -3.0 * t + 1.0, t}; }

Vec3 combine(const std::array<double, 4>& w, const std::vector<Point3>& p, std::size_t j) {
    return w[0] * p[j] + w[1] * p[j + 1] + w[2] * p[j + 2] + w[3] * p[j + 3];
}

TEST(PiecewiseCubic, LocateChoosesTheFollowingPieceAtJoints) {
    PiecewiseCubic c;
    c.pieces.resize(5);
    EXPECT_EQ(c.domain().lo, 0.0);
    EXPECT_EQ(c.domain().hi, 5.0);
    for (std::size_t k = 0; k < 5; ++k) {
        const PieceParam p = c.locate(static_cast<double>(k));
        EXPECT_EQ(p.piece, k);
        EXPECT_EQ(p.t, 0.0);
    }
    const PieceParam end = c.locate(5.0);
    EXPECT_EQ(end.piece, 4u);
    EXPECT_EQ(end.t, 1.0);
    // Clamped outside the domain, NaN to the start.
    EXPECT_EQ(c.locate(-3.0).piece, 0u);
    EXPECT_EQ(c.locate(-3.0).t, 0.0);
    EXPECT_EQ(c.locate(9.0).piece, 4u);
    EXPECT_EQ(c.locate(9.0).t, 1.0);
    EXPECT_EQ(c.locate(std::nan("")).piece, 0u);
    EXPECT_EQ(c.locate(std::nan("")).t, 0.0);
    Rng rng(301);
    for (int trial = 0; trial < 1000; ++trial) {
        const double u = rng.uniform(0.0, 5.0);
        const PieceParam p = c.locate(u);
        EXPECT_EQ(static_cast<double>(p.piece), std::floor(u));
        EXPECT_NEAR(static_cast<double>(p.piece) + p.t, u, 4.0 * kEps);
        EXPECT_GE(p.t, 0.0);
        EXPECT_LT(p.t, 1.0);
    }
}

TEST(PiecewiseCubic, PiecewiseBezierSharesEndPoints) {
    Rng rng(302);
    for (std::size_t n = 0; n < 30; ++n) {
        const auto cp = randomPoints(rng, n);
        const auto curve = piecewiseBezier(cp);
        if (n < 4 || (n - 1) % 3 != 0) {
            EXPECT_FALSE(curve) << n << " points";
            continue;
        }
        ASSERT_TRUE(curve) << n << " points";
        ASSERT_EQ(curve->pieceCount(), (n - 1) / 3);
        for (std::size_t j = 0; j < curve->pieceCount(); ++j)
            for (std::size_t i = 0; i < 4; ++i) {
                EXPECT_EQ(curve->pieces[j].cp[i], cp[3 * j + i]);
            }
        // C(u) at u = j is the shared point, from either side within rounding.
        for (std::size_t j = 0; j <= curve->pieceCount(); ++j) {
            EXPECT_LE(maxAbs(curve->eval(static_cast<double>(j)) - cp[3 * j]), 8.0 * kEps);
        }
    }
}

TEST(PiecewiseCubic, DerivativesAreThoseOfThePiece) {
    // C'(u) = dC/du with unit parameter length per piece: the piece's hodograph.
    Rng rng(303);
    for (int trial = 0; trial < 300; ++trial) {
        const auto cp = randomPoints(rng, 3 * static_cast<std::size_t>(rng.integer(1, 5)) + 1);
        const auto curve = *piecewiseBezier(cp);
        const double h = 1e-5, hq = 1e-3;
        for (int k = 0; k < 20; ++k) {
            const double u = rng.uniform(0.0, static_cast<double>(curve.pieceCount()));
            const double t = u - std::floor(u);
            if (t < 2 * hq || t > 1 - 2 * hq) continue;  // keep the stencils inside one piece
            const Vec3 fd1 = (curve.eval(u + h) - curve.eval(u - h)) / (2.0 * h);
            // C' is quadratic and C'' linear: their central differences are
            // exact up to rounding, eps·|C'|/h.
            const Vec3 fd2 = (curve.derivative(u + hq) - curve.derivative(u - hq)) / (2.0 * hq);
            const Vec3 fd3 = (curve.secondDerivative(u + hq) - curve.secondDerivative(u - hq)) / (2.0 * hq);
            // (h^2/6)|C'''| <= (h^2/6)·48 for |P| <= 1, and rounding ~ eps/h.
            EXPECT_LE(maxAbs(curve.derivative(u) - fd1), 8.0 * h * h + 1e-10);
            EXPECT_LE(maxAbs(curve.secondDerivative(u) - fd2), 1e-9);
            EXPECT_LE(maxAbs(curve.thirdDerivative(u) - fd3), 1e-9);
        }
    }
}

TEST(UniformCubicBSpline, PiecesMeetWithC2Continuity) {
    Rng rng(304);
    for (int trial = 0; trial < 1000; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(4, 12));
        const auto cp = randomPoints(rng, n, -10.0, 10.0);
        const auto curve = uniformCubicBSpline(cp);
        ASSERT_TRUE(curve);
        ASSERT_EQ(curve->pieceCount(), n - 3);
        const double tol = 64.0 * kEps * extentOf(cp);
        for (std::size_t k = 0; k + 1 < curve->pieceCount(); ++k) {
            const auto& a = curve->pieces[k];
            const auto& b = curve->pieces[k + 1];
            EXPECT_LE(maxAbs(a.eval(1.0) - b.eval(0.0)), tol) << "C0 at joint " << k + 1;
            EXPECT_LE(maxAbs(a.derivative().eval(1.0) - b.derivative().eval(0.0)), tol) << "C1 at joint " << k + 1;
            EXPECT_LE(maxAbs(a.derivative().derivative().eval(1.0) - b.derivative().derivative().eval(0.0)), tol)
                << "C2 at joint " << k + 1;
            // The third derivative jumps by the fourth difference of the
            // control points, Δ^4 P_k = P_k - 4P_{k+1} + 6P_{k+2} - 4P_{k+3} + P_{k+4}.
            const Vec3 jump = b.derivative().derivative().derivative() - a.derivative().derivative().derivative();
            const Vec3 delta4 = cp[k] - 4.0 * cp[k + 1] + 6.0 * cp[k + 2] - 4.0 * cp[k + 3] + cp[k + 4];
            EXPECT_LE(maxAbs(jump - delta4), tol);
        }
    }
    EXPECT_FALSE(uniformCubicBSpline(randomPoints(rng, 3)));
    EXPECT_FALSE(uniformCubicBSpline(std::vector<Point3>{}));
}

TEST(UniformCubicBSpline, BezierPiecesReproduceTheUniformBasis) {
    // C(j + t) = sum_i b_i(t) P_{j+i} with the uniform basis written above.
    Rng rng(305);
    for (int trial = 0; trial < 1000; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(4, 10));
        const auto cp = randomPoints(rng, n, -10.0, 10.0);
        const auto curve = *uniformCubicBSpline(cp);
        const double tol = 64.0 * kEps * extentOf(cp);
        for (std::size_t j = 0; j < curve.pieceCount(); ++j) {
            for (int k = 0; k <= 10; ++k) {
                const double t = k == 10 ? rng.uniform(0.0, 1.0) : k / 9.0;
                const auto& piece = curve.pieces[j];
                EXPECT_LE(maxAbs(piece.eval(t) - combine(basis(t), cp, j)), tol) << "piece " << j << ", t " << t;
                EXPECT_LE(maxAbs(piece.derivative().eval(t) - combine(basisD1(t), cp, j)), 4.0 * tol);
                EXPECT_LE(maxAbs(piece.derivative().derivative().eval(t) - combine(basisD2(t), cp, j)), 16.0 * tol);
            }
        }
    }
}

TEST(UniformCubicBSpline, SegmentMatchesFarinFormula) {
    // The Bézier points of the window are the ones in the header; check on
    // integer points where the arithmetic is exact.
    const Point3 q0{6, 0, 0}, q1{0, 6, 0}, q2{0, 0, 6}, q3{12, 12, 12};
    const auto b = uniformBSplineSegment(q0, q1, q2, q3);
    EXPECT_EQ(b.cp[0], (Point3{1, 4, 1}));
    EXPECT_EQ(b.cp[1], (Point3{0, 4, 2}));
    EXPECT_EQ(b.cp[2], (Point3{0, 2, 4}));
    EXPECT_EQ(b.cp[3], (Point3{2, 3, 6}));
}

TEST(UniformCubicBSpline, RepeatingFirstThreePointsClosesWithC2) {
    Rng rng(306);
    for (int trial = 0; trial < 1000; ++trial) {
        auto cp = randomPoints(rng, static_cast<std::size_t>(rng.integer(4, 10)), -5.0, 5.0);
        const std::vector<Point3> open = cp;
        cp.push_back(open[0]);
        cp.push_back(open[1]);
        cp.push_back(open[2]);
        const auto curve = *uniformCubicBSpline(cp);
        ASSERT_EQ(curve.pieceCount(), open.size());
        const auto& first = curve.pieces.front();
        const auto& last = curve.pieces.back();
        // The end point is computed from the same three points in the same
        // order as the start point, so the loop closes bitwise.
        EXPECT_EQ(last.cp[3], first.cp[0]);
        const double tol = 64.0 * kEps * extentOf(cp);
        EXPECT_LE(maxAbs(last.derivative().eval(1.0) - first.derivative().eval(0.0)), tol);
        EXPECT_LE(maxAbs(last.derivative().derivative().eval(1.0) - first.derivative().derivative().eval(0.0)), tol);
        // The closed-form values: C(0) = (P0 + 4P1 + P2)/6, C'(0) = (P2 - P0)/2,
        // C''(0) = P0 - 2P1 + P2.
        EXPECT_LE(maxAbs(first.cp[0] - (open[0] + 4.0 * open[1] + open[2]) / 6.0), tol);
        EXPECT_LE(maxAbs(first.derivative().eval(0.0) - (open[2] - open[0]) / 2.0), tol);
        EXPECT_LE(maxAbs(first.derivative().derivative().eval(0.0) - (open[0] - 2.0 * open[1] + open[2])), tol);
    }
}

TEST(UniformCubicBSpline, TriplingAnEndPointReachesIt) {
    Rng rng(307);
    for (int trial = 0; trial < 1000; ++trial) {
        auto cp = randomPoints(rng, static_cast<std::size_t>(rng.integer(2, 8)), -5.0, 5.0);
        const Point3 a = cp.front(), z = cp.back();
        cp.insert(cp.begin(), {a, a});
        cp.push_back(z);
        cp.push_back(z);
        const auto curve = *uniformCubicBSpline(cp);
        // (P + 4P + P)/6 = P up to two roundings.
        const double tol = 8.0 * kEps * extentOf(cp);
        EXPECT_LE(maxAbs(curve.eval(0.0) - a), tol);
        EXPECT_LE(maxAbs(curve.eval(static_cast<double>(curve.pieceCount())) - z), tol);
        // It arrives with zero first and second derivative (C = P + O(t^3)).
        EXPECT_LE(maxAbs(curve.derivative(0.0)), tol * 8.0);
        EXPECT_LE(maxAbs(curve.secondDerivative(0.0)), tol * 32.0);
    }
}

}  // namespace
}  // namespace swept::test
