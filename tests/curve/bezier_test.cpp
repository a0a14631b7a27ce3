// Properties of the Bézier segments (curve/bezier.h) and of their power form
// (curve/cubic_polynomial.h), checked against the Bernstein closed form
// written out here, finite differences and the control polygon.
#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>

#include <gtest/gtest.h>

#include "swept/curve/bezier.h"
#include "swept/curve/cubic_polynomial.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/sampling/uniform_sampling.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

CubicBezier<Point3> randomCubic(Rng& rng, double lo = -1.0, double hi = 1.0) {
    return {{rng.point(lo, hi), rng.point(lo, hi), rng.point(lo, hi), rng.point(lo, hi)}};
}

/// B''' = 6(P3 - 3P2 + 3P1 - P0), constant.
Vec3 bernsteinThird(const CubicBezier<Point3>& b) { return 6.0 * (b.cp[3] - 3.0 * b.cp[2] + 3.0 * b.cp[1] - b.cp[0]); }

double controlExtent(const CubicBezier<Point3>& b) {
    double m = 0.0;
    for (const Point3& p : b.cp) m = std::max(m, maxAbs(p));
    return m;
}

TEST(CubicBezier, EvalMatchesBernsteinForm) {
    Rng rng(201);
    for (int trial = 0; trial < 2000; ++trial) {
        const auto b = randomCubic(rng);
        for (int k = 0; k <= 20; ++k) {
            const double t = k == 20 ? rng.uniform(0.0, 1.0) : k / 19.0;
            EXPECT_LE(maxAbs(b.eval(t) - bernstein(b, t)), 16.0 * kEps * controlExtent(b));
        }
    }
}

TEST(CubicBezier, DeCasteljauInterpolatesEndPoints) {
    // t = 0: every lerp returns its first operand exactly. t = 1: each lerp
    // a + (b - a) rounds once, so three levels stay within a few ulps.
    Rng rng(202);
    for (int trial = 0; trial < 5000; ++trial) {
        const double scale = std::pow(10.0, rng.uniform(-3.0, 3.0));
        const auto b = randomCubic(rng, -scale, scale);
        EXPECT_EQ(b.eval(0.0), b.cp[0]);
        EXPECT_LE(maxAbs(b.eval(1.0) - b.cp[3]), 8.0 * kEps * controlExtent(b));
    }
}

TEST(CubicBezier, SamplingTableInterpolatesEndPointsExactly) {
    // The Bernstein table has weights (1, 0, 0, 0) and (0, 0, 0, 1) at the
    // ends, so every piece of a sampled curve starts and ends bitwise on its
    // end control points (uniform_sampling.h).
    Rng rng(203);
    for (int trial = 0; trial < 500; ++trial) {
        const int pieces = rng.integer(1, 6);
        const std::uint32_t steps = static_cast<std::uint32_t>(rng.integer(1, 40));
        std::vector<Point3> cp;
        for (int i = 0; i < 3 * pieces + 1; ++i) cp.push_back(rng.point(-10.0, 10.0));
        const auto curve = piecewiseBezier(cp);
        ASSERT_TRUE(curve);
        const auto samples = sampleUniform(*curve, steps);
        for (int j = 0; j <= pieces; ++j) {
            const CurveSample& s = samples[static_cast<std::size_t>(j) * steps];
            EXPECT_EQ(s.position, cp[static_cast<std::size_t>(3 * j)]) << "joint " << j;
        }
    }
}

TEST(CubicBezier, ConvexHullBoundsTheCurve) {
    // pbrt's Spline.BezierBounds: every point lies in the bounding box of
    // the control points (the curve lies in their convex hull). De Casteljau
    // interpolates with weights in [0, 1]; allow one rounding per level.
    Rng rng(204);
    for (int trial = 0; trial < 1000; ++trial) {
        const double scale = std::pow(10.0, rng.uniform(-2.0, 2.0));
        const Point3 offset = rng.point(-5.0 * scale, 5.0 * scale);
        auto b = randomCubic(rng, -scale, scale);
        for (Point3& p : b.cp) p += offset;
        Point3 lo = b.cp[0], hi = b.cp[0];
        for (const Point3& p : b.cp) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        const double slack = 4.0 * kEps * controlExtent(b);
        for (int k = 0; k <= 64; ++k) {
            const double t = k == 64 ? rng.uniform(0.0, 1.0) : k / 63.0;
            const Point3 p = b.eval(t);
            for (int c = 0; c < 3; ++c) {
                EXPECT_GE(p[c], lo[c] - slack) << "t = " << t;
                EXPECT_LE(p[c], hi[c] + slack) << "t = " << t;
            }
        }
        // The hodograph lies in the hull of its own control points.
        const auto d = b.derivative();
        Point3 dlo = d.cp[0], dhi = d.cp[0];
        for (const Point3& p : d.cp) {
            dlo = glm::min(dlo, p);
            dhi = glm::max(dhi, p);
        }
        for (int k = 0; k <= 16; ++k) {
            const Vec3 v = d.eval(k / 16.0);
            for (int c = 0; c < 3; ++c) {
                EXPECT_GE(v[c], dlo[c] - slack);
                EXPECT_LE(v[c], dhi[c] + slack);
            }
        }
    }
}

TEST(CubicBezier, SplitReproducesTheCurve) {
    // kurbo's subsegment test: left(s) = B(s·t0), right(s) = B(t0 + s(1 - t0)).
    Rng rng(205);
    for (int trial = 0; trial < 1000; ++trial) {
        const auto b = randomCubic(rng);
        const double t0 = rng.uniform(0.0, 1.0);
        const auto [left, right] = b.splitAt(t0);
        EXPECT_EQ(left.cp[0], b.cp[0]);
        EXPECT_EQ(right.cp[3], b.cp[3]);
        EXPECT_EQ(left.cp[3], right.cp[0]);
        const double tol = 32.0 * kEps * controlExtent(b);
        EXPECT_LE(maxAbs(left.cp[3] - bernstein(b, t0)), tol);
        for (int k = 0; k <= 16; ++k) {
            const double s = k / 16.0;
            EXPECT_LE(maxAbs(left.eval(s) - bernstein(b, s * t0)), tol) << "t0 = " << t0 << ", s = " << s;
            EXPECT_LE(maxAbs(right.eval(s) - bernstein(b, t0 + s * (1.0 - t0))), tol) << "t0 = " << t0 << ", s = " << s;
        }
        // Derivatives scale by the length of the sub-interval (chain rule).
        for (int k = 0; k <= 4; ++k) {
            const double s = k / 4.0;
            EXPECT_LE(maxAbs(left.derivative().eval(s) - t0 * bernsteinD1(b, s * t0)), 64.0 * tol);
            EXPECT_LE(maxAbs(right.derivative().eval(s) - (1.0 - t0) * bernsteinD1(b, t0 + s * (1.0 - t0))),
                      64.0 * tol);
        }
    }
}

TEST(CubicBezier, HodographMatchesCentralDifferences) {
    // For a cubic, (B(t+h) - B(t-h))/(2h) = B'(t) + (h^2/6) B''' exactly, so the
    // error is at most (h^2/6)|B'''| plus rounding of order eps·|P|/h.
    Rng rng(206);
    const double h = 1e-4;
    for (int trial = 0; trial < 2000; ++trial) {
        const auto b = randomCubic(rng);
        const double bound = h * h / 6.0 * maxAbs(bernsteinThird(b)) + 8.0 * kEps * controlExtent(b) / h;
        const auto d = b.derivative();
        const auto dd = d.derivative();
        for (int k = 0; k < 8; ++k) {
            const double t = rng.uniform(h, 1.0 - h);
            const Vec3 fd = (b.eval(t + h) - b.eval(t - h)) / (2.0 * h);
            EXPECT_LE(maxAbs(d.eval(t) - fd), bound) << "t = " << t;
            // The same for the second derivative from the first (a quadratic:
            // central differences are exact up to rounding).
            const Vec3 fd2 = (d.eval(t + h) - d.eval(t - h)) / (2.0 * h);
            EXPECT_LE(maxAbs(dd.eval(t) - fd2), 64.0 * kEps * controlExtent(b) / h);
            // And against the closed forms.
            EXPECT_LE(maxAbs(d.eval(t) - bernsteinD1(b, t)), 64.0 * kEps * controlExtent(b));
            EXPECT_LE(maxAbs(dd.eval(t) - bernsteinD2(b, t)), 256.0 * kEps * controlExtent(b));
        }
        EXPECT_LE(maxAbs(dd.derivative() - bernsteinThird(b)), 256.0 * kEps * controlExtent(b));
    }
}

TEST(CubicBezier, CentralDifferenceErrorShrinksLikeHSquared) {
    // The error term (h^2/6) B''' itself: halving h divides it by 4.
    Rng rng(207);
    for (int trial = 0; trial < 200; ++trial) {
        const auto b = randomCubic(rng);
        const double third = maxAbs(bernsteinThird(b));
        if (third < 0.5) continue;
        const double t = rng.uniform(0.2, 0.8);
        double previous = 0.0;
        for (double h : {0.1, 0.05, 0.025}) {
            const Vec3 fd = (b.eval(t + h) - b.eval(t - h)) / (2.0 * h);
            const double err = maxAbs(fd - b.derivative().eval(t));
            EXPECT_NEAR(err, h * h / 6.0 * third, 1e-9);
            if (previous > 0.0) {
                EXPECT_NEAR(previous / err, 4.0, 1e-5);
            }
            previous = err;
        }
    }
}

TEST(QuadraticBezier, HodographAndEval) {
    Rng rng(208);
    for (int trial = 0; trial < 1000; ++trial) {
        const QuadraticBezier<Point3> q{{rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1)}};
        for (int k = 0; k <= 8; ++k) {
            const double t = k / 8.0, s = 1.0 - t;
            const Point3 ref = s * s * q.cp[0] + 2.0 * t * s * q.cp[1] + t * t * q.cp[2];
            EXPECT_LE(maxAbs(q.eval(t) - ref), 1e-15);
            const Vec3 dref = 2.0 * s * (q.cp[1] - q.cp[0]) + 2.0 * t * (q.cp[2] - q.cp[1]);
            EXPECT_LE(maxAbs(q.derivative().eval(t) - dref), 1e-14);
        }
        const LinearBezier<Point3> l{{q.cp[0], q.cp[1]}};
        EXPECT_EQ(l.eval(0.0), q.cp[0]);
        EXPECT_EQ(l.derivative(), q.cp[1] - q.cp[0]);
    }
}

TEST(CubicPolynomial, AgreesWithDeCasteljau) {
    // Horner on the power form loses at most about 27 eps·max|P| (the sum of
    // the coefficient bounds 1 + 6 + 12 + 8); 1e-13 relative leaves margin.
    Rng rng(209);
    for (int trial = 0; trial < 2000; ++trial) {
        const double scale = std::pow(10.0, rng.uniform(-3.0, 3.0));
        const auto b = randomCubic(rng, -scale, scale);
        const CubicPolynomial poly = toPolynomial(b);
        const double m = controlExtent(b);
        EXPECT_EQ(poly.eval(0.0), b.cp[0]);
        for (int k = 0; k <= 16; ++k) {
            const double t = k == 16 ? rng.uniform(0.0, 1.0) : k / 15.0;
            EXPECT_LE(maxAbs(poly.eval(t) - b.eval(t)), 1e-13 * m) << "t = " << t;
            EXPECT_LE(maxAbs(poly.derivative(t) - b.derivative().eval(t)), 1e-13 * m);
            EXPECT_LE(maxAbs(poly.secondDerivative(t) - b.derivative().derivative().eval(t)), 1e-13 * m);
        }
        EXPECT_LE(maxAbs(poly.thirdDerivative() - bernsteinThird(b)), 1e-13 * m);
    }
}

TEST(CubicPolynomial, CoefficientsAreTheBernsteinToMonomialMatrix) {
    // Expand the Bernstein form by hand: c1 = 3(P1-P0), c2 = 3(P0-2P1+P2),
    // c3 = -P0+3P1-3P2+P3; check at a polynomial with integer coordinates, exactly.
    const CubicBezier<Point3> b{{Point3{1, 2, 3}, Point3{-4, 5, 0}, Point3{7, -1, 2}, Point3{0, 0, -6}}};
    const CubicPolynomial poly = toPolynomial(b);
    EXPECT_EQ(poly.c0, (Vec3{1, 2, 3}));
    EXPECT_EQ(poly.c1, (Vec3{-15, 9, -9}));
    EXPECT_EQ(poly.c2, (Vec3{48, -27, 15}));
    EXPECT_EQ(poly.c3, (Vec3{-34, 16, -15}));
    EXPECT_EQ(poly.eval(1.0), b.cp[3]);
}

}  // namespace
}  // namespace swept::test
