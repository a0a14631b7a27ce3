// Properties of Hermite segments and splines (curve/hermite.h): end
// conditions, agreement with the Bézier forms (evaluated here by de
// Casteljau), exact reproduction of polynomials from their own jets, and
// finite differences.
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/hermite.h"
#include "swept/curve/piecewise_cubic.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// A polynomial c0 + c1 t + ... + c5 t^5 with its exact derivatives.
struct Quintic {
    std::array<Vec3, 6> c;
    [[nodiscard]] Point3 eval(double t) const {
        Vec3 r = c[5];
        for (int i = 4; i >= 0; --i) r = r * t + c[static_cast<std::size_t>(i)];
        return r;
    }
    [[nodiscard]] Vec3 d1(double t) const {
        Vec3 r = 5.0 * c[5];
        for (int i = 4; i >= 1; --i) r = r * t + static_cast<double>(i) * c[static_cast<std::size_t>(i)];
        return r;
    }
    [[nodiscard]] Vec3 d2(double t) const {
        Vec3 r = 20.0 * c[5];
        for (int i = 4; i >= 2; --i) r = r * t + static_cast<double>(i * (i - 1)) * c[static_cast<std::size_t>(i)];
        return r;
    }
};

Quintic randomQuintic(Rng& rng, int degree = 5) {
    Quintic q{};
    for (int i = 0; i <= degree; ++i) q.c[static_cast<std::size_t>(i)] = rng.point(-1.0, 1.0);
    return q;
}

/// de Casteljau on any number of control points.
template <class P, std::size_t N>
P deCasteljau(std::array<P, N> b, double t) {
    for (std::size_t level = N - 1; level > 0; --level)
        for (std::size_t i = 0; i < level; ++i) b[i] = b[i] + t * (b[i + 1] - b[i]);
    return b[0];
}

/// Strictly increasing knots with gaps in [0.2, 2], starting in [-1, 1].
std::vector<double> randomKnots(Rng& rng, std::size_t n) {
    std::vector<double> t(n);
    t[0] = rng.uniform(-1.0, 1.0);
    for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + rng.uniform(0.2, 2.0);
    return t;
}

TEST(CubicHermite, MatchesEndDataAndItsBezierForm) {
    Rng rng(1101);
    for (int trial = 0; trial < 1000; ++trial) {
        const CubicHermite<Point3> h{rng.point(-1, 1), rng.point(-3, 3), rng.point(-1, 1), rng.point(-3, 3)};
        const double tol = 64.0 * kEps * 4.0;
        EXPECT_EQ(h.eval(0.0), h.p0);
        EXPECT_LE(maxAbs(h.eval(1.0) - h.p1), tol);
        EXPECT_EQ(h.derivative(0.0), h.m0);
        EXPECT_LE(maxAbs(h.derivative(1.0) - h.m1), tol);
        // The Bézier form: b1 = p0 + m0/3, b2 = p1 - m1/3, and the same cubic.
        const CubicBezier<Point3> b = h.toBezier();
        EXPECT_EQ(b.cp[0], h.p0);
        EXPECT_EQ(b.cp[3], h.p1);
        EXPECT_LE(maxAbs(b.cp[1] - (h.p0 + h.m0 / 3.0)), tol);
        EXPECT_LE(maxAbs(b.cp[2] - (h.p1 - h.m1 / 3.0)), tol);
        for (int k = 0; k < 10; ++k) {
            const double t = rng.uniform(0.0, 1.0);
            EXPECT_LE(maxAbs(h.eval(t) - b.eval(t)), tol);
            EXPECT_LE(maxAbs(h.derivative(t) - b.derivative().eval(t)), 4.0 * tol);
            EXPECT_LE(maxAbs(h.secondDerivative(t) - b.derivative().derivative().eval(t)), 16.0 * tol);
        }
    }
}

TEST(CubicHermite, ProtocolClampsAndDerivativesMatchFiniteDifferences) {
    Rng rng(1102);
    for (int trial = 0; trial < 300; ++trial) {
        const CubicHermite<Point2> h{{rng.uniform(-1, 1), rng.uniform(-1, 1)},
                                     {rng.uniform(-3, 3), rng.uniform(-3, 3)},
                                     {rng.uniform(-1, 1), rng.uniform(-1, 1)},
                                     {rng.uniform(-3, 3), rng.uniform(-3, 3)}};
        EXPECT_EQ(domainOf(h).lo, 0.0);
        EXPECT_EQ(domainOf(h).hi, 1.0);
        EXPECT_EQ(evalAt(h, -2.0), h.eval(0.0));
        EXPECT_EQ(evalAt(h, 3.0), h.eval(1.0));
        EXPECT_EQ(derivativeAt(h, 7.0), h.derivative(1.0));
        EXPECT_EQ(secondDerivativeAt(h, -1.0), h.secondDerivative(0.0));
        const double t = rng.uniform(0.05, 0.95), step = 1e-5;
        // Central differences of a cubic: error (h^2/6)|C'''| for C', exact
        // for C'' (C' is quadratic) up to rounding eps/h.
        const Point2 fd1 = (evalAt(h, t + step) - evalAt(h, t - step)) / (2.0 * step);
        const Point2 fd2 = (derivativeAt(h, t + step) - derivativeAt(h, t - step)) / (2.0 * step);
        EXPECT_LE(glm::length(derivativeAt(h, t) - fd1), 1e-8);
        EXPECT_LE(glm::length(secondDerivativeAt(h, t) - fd2), 1e-8);
        EXPECT_EQ(evalAt(h, t), h.eval(t));
    }
}

TEST(HermiteSpline, InterpolatesPointsAndTangentsWithC1Joints) {
    Rng rng(1103);
    for (int trial = 0; trial < 500; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(2, 9));
        std::vector<Point3> p(n);
        std::vector<Vec3> m(n);
        for (std::size_t i = 0; i < n; ++i) {
            p[i] = rng.point(-5, 5);
            m[i] = rng.point(-5, 5);
        }
        const auto curve = hermiteSpline(p, m);
        ASSERT_TRUE(curve);
        ASSERT_EQ(curve->pieceCount(), n - 1);
        const double tol = 64.0 * kEps * 5.0;
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_LE(maxAbs(curve->eval(static_cast<double>(i)) - p[i]), tol);
            // Both one-sided derivatives at a joint equal the given tangent.
            if (i > 0) {
                EXPECT_LE(maxAbs(curve->pieces[i - 1].derivative().eval(1.0) - m[i]), tol);
            }
            if (i + 1 < n) {
                EXPECT_LE(maxAbs(curve->pieces[i].derivative().eval(0.0) - m[i]), tol);
            }
        }
    }
    const std::vector<Point3> two{{0, 0, 0}, {1, 0, 0}};
    const std::vector<Vec3> one{{1, 0, 0}};
    EXPECT_FALSE(hermiteSpline(two, one));
    EXPECT_FALSE(hermiteSpline(std::vector<Point3>{{0, 0, 0}}, one));
}

TEST(HermiteSpline, NonUniformKnotsReproduceACubicInItsOwnParameter) {
    // f a cubic in t; the spline through f(t_k) with tangents f'(t_k) on the
    // knots t_k is f itself: C(k + s) = f(t_k + s Δ_k), dC/du = Δ_k f'.
    Rng rng(1104);
    for (int trial = 0; trial < 500; ++trial) {
        const Quintic f = randomQuintic(rng, 3);
        const std::size_t n = static_cast<std::size_t>(rng.integer(2, 8));
        const std::vector<double> t = randomKnots(rng, n);
        std::vector<Point3> p(n);
        std::vector<Vec3> m(n);
        for (std::size_t i = 0; i < n; ++i) {
            p[i] = f.eval(t[i]);
            m[i] = f.d1(t[i]);
        }
        const auto curve = hermiteSpline(p, m, t);
        ASSERT_TRUE(curve);
        const double scale = maxAbs(f.eval(t.back())) + maxAbs(f.eval(t.front())) + 100.0;
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const double h = t[k + 1] - t[k];
            for (int j = 0; j <= 8; ++j) {
                const double s = j / 8.0, u = static_cast<double>(k) + s;
                const double tk = t[k] + s * h;
                const auto& piece = curve->pieces[k];
                EXPECT_LE(maxAbs(piece.eval(s) - f.eval(tk)), 1e-13 * scale) << "piece " << k << " s " << s;
                EXPECT_LE(maxAbs(piece.derivative().eval(s) - h * f.d1(tk)), 1e-12 * scale);
                EXPECT_LE(maxAbs(piece.derivative().derivative().eval(s) - h * h * f.d2(tk)), 1e-11 * scale);
                if (j > 0 && j < 8) {
                    EXPECT_EQ(curve->eval(u), piece.eval(s));
                }
            }
        }
    }
    const std::vector<Point3> p{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    const std::vector<Vec3> m{{1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    EXPECT_FALSE(hermiteSpline(p, m, std::vector<double>{0.0, 1.0, 1.0}));
    EXPECT_FALSE(hermiteSpline(p, m, std::vector<double>{0.0, 2.0, 1.0}));
    EXPECT_FALSE(hermiteSpline(p, m, std::vector<double>{0.0, std::nan(""), 1.0}));
    EXPECT_FALSE(hermiteSpline(p, m, std::vector<double>{0.0, 1.0}));
    EXPECT_TRUE(hermiteSpline(p, m, std::vector<double>{-3.0, 1.0, 1.5}));
}

TEST(QuinticHermite, ReproducesQuinticsAndAgreesWithItsBezierPoints) {
    // Any polynomial of degree <= 5 on [0, 1] is the quintic Hermite segment
    // of its own end jets; that checks eval and both derivatives at once.
    Rng rng(1105);
    for (int trial = 0; trial < 1000; ++trial) {
        const Quintic f = randomQuintic(rng);
        const QuinticHermite<Point3> h{f.eval(0.0), f.d1(0.0), f.d2(0.0), f.eval(1.0), f.d1(1.0), f.d2(1.0)};
        const auto b = h.toBezier();
        EXPECT_EQ(b[0], h.p0);
        EXPECT_EQ(b[5], h.p1);
        for (int k = 0; k <= 12; ++k) {
            const double t = k == 12 ? rng.uniform(0.0, 1.0) : k / 11.0;
            EXPECT_LE(maxAbs(h.eval(t) - f.eval(t)), 1e-14 * 16.0) << "t " << t;
            EXPECT_LE(maxAbs(h.derivative(t) - f.d1(t)), 1e-13 * 16.0) << "t " << t;
            EXPECT_LE(maxAbs(h.secondDerivative(t) - f.d2(t)), 1e-12 * 16.0) << "t " << t;
            EXPECT_LE(maxAbs(deCasteljau(b, t) - f.eval(t)), 1e-14 * 16.0) << "t " << t;
        }
    }
}

TEST(QuinticHermite, MatchesEndJetsAndProtocol) {
    Rng rng(1106);
    for (int trial = 0; trial < 500; ++trial) {
        const QuinticHermite<Point2> h{{rng.uniform(-1, 1), rng.uniform(-1, 1)}, {rng.uniform(-4, 4), 0.5},
                                       {rng.uniform(-9, 9), rng.uniform(-9, 9)}, {rng.uniform(-1, 1), 2.0},
                                       {rng.uniform(-4, 4), rng.uniform(-4, 4)}, {rng.uniform(-9, 9), -1.0}};
        const double tol = 1e-13;
        EXPECT_EQ(evalAt(h, 0.0), h.p0);
        EXPECT_LE(glm::length(evalAt(h, 1.0) - h.p1), tol);
        EXPECT_LE(glm::length(derivativeAt(h, 0.0) - h.v0), tol);
        EXPECT_LE(glm::length(derivativeAt(h, 1.0) - h.v1), tol);
        EXPECT_LE(glm::length(secondDerivativeAt(h, 0.0) - h.a0), tol);
        EXPECT_LE(glm::length(secondDerivativeAt(h, 1.0) - h.a1), 4.0 * tol);
        EXPECT_EQ(evalAt(h, -1.0), evalAt(h, 0.0));
        EXPECT_EQ(secondDerivativeAt(h, 2.0), secondDerivativeAt(h, 1.0));
        EXPECT_EQ(domainOf(h).hi, 1.0);
        // Bézier hodograph relations at the ends.
        const auto b = h.toBezier();
        EXPECT_LE(glm::length(5.0 * (b[1] - b[0]) - h.v0), tol);
        EXPECT_LE(glm::length(20.0 * (b[2] - 2.0 * b[1] + b[0]) - h.a0), 16.0 * tol);
        EXPECT_LE(glm::length(20.0 * (b[5] - 2.0 * b[4] + b[3]) - h.a1), 16.0 * tol);
    }
}

TEST(QuinticHermiteSpline, ReproducesAQuinticAcrossNonUniformKnots) {
    Rng rng(1107);
    for (int trial = 0; trial < 300; ++trial) {
        const Quintic f = randomQuintic(rng);
        const std::size_t n = static_cast<std::size_t>(rng.integer(2, 7));
        std::vector<double> t = randomKnots(rng, n);
        for (double& x : t) x *= 0.4;  // keep |t| small so f stays O(1)
        std::vector<Point3> p(n);
        std::vector<Vec3> v(n), a(n);
        for (std::size_t i = 0; i < n; ++i) {
            p[i] = f.eval(t[i]);
            v[i] = f.d1(t[i]);
            a[i] = f.d2(t[i]);
        }
        const auto s = quinticHermiteSpline<Point3>(p, v, a, t);
        ASSERT_TRUE(s);
        EXPECT_EQ(domainOf(*s).lo, t.front());
        EXPECT_EQ(domainOf(*s).hi, t.back());
        double scale = 1.0;
        for (double x = t.front(); x <= t.back(); x += 0.01) scale = std::max(scale, maxAbs(f.eval(x)));
        for (int k = 0; k < 60; ++k) {
            const double x = k < 50 ? rng.uniform(t.front(), t.back()) : t[static_cast<std::size_t>(k) % n];
            EXPECT_LE(maxAbs(evalAt(*s, x) - f.eval(x)), 1e-12 * scale) << "t " << x;
            EXPECT_LE(maxAbs(derivativeAt(*s, x) - f.d1(x)), 1e-11 * scale) << "t " << x;
            EXPECT_LE(maxAbs(secondDerivativeAt(*s, x) - f.d2(x)), 1e-10 * scale) << "t " << x;
        }
        // Clamped outside the domain.
        EXPECT_EQ(evalAt(*s, t.front() - 5.0), evalAt(*s, t.front()));
        EXPECT_EQ(derivativeAt(*s, t.back() + 5.0), derivativeAt(*s, t.back()));
    }
}

TEST(QuinticHermiteSpline, RandomDataGiveC2JointsThatInterpolate) {
    Rng rng(1108);
    for (int trial = 0; trial < 300; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(3, 8));
        std::vector<Point3> p(n);
        std::vector<Vec3> v(n), a(n);
        for (std::size_t i = 0; i < n; ++i) {
            p[i] = rng.point(-2, 2);
            v[i] = rng.point(-2, 2);
            a[i] = rng.point(-2, 2);
        }
        const auto s = quinticHermiteSpline<Point3>(p, v, a);  // knots 0..n-1
        ASSERT_TRUE(s);
        EXPECT_EQ(s->domain().hi, static_cast<double>(n - 1));
        ASSERT_EQ(s->pieceCount(), n - 1);
        const double tol = 1e-12;
        for (std::size_t i = 0; i < n; ++i) {
            const double x = static_cast<double>(i);
            EXPECT_LE(maxAbs(s->eval(x) - p[i]), tol);
            EXPECT_LE(maxAbs(s->derivative(x) - v[i]), tol);
            EXPECT_LE(maxAbs(s->secondDerivative(x) - a[i]), tol);
            // The limit from the left, through the previous piece at s = 1.
            if (i > 0) {
                const auto left = s->piece(i - 1);
                EXPECT_LE(maxAbs(left.eval(1.0) - p[i]), tol);
                EXPECT_LE(maxAbs(left.derivative(1.0) - v[i]), tol);
                EXPECT_LE(maxAbs(left.secondDerivative(1.0) - a[i]), 4.0 * tol);
            }
        }
        // locate: piece and local parameter, following piece at a knot.
        for (std::size_t i = 0; i + 1 < n; ++i) {
            EXPECT_EQ(s->locate(static_cast<double>(i)).piece, i);
            EXPECT_EQ(s->locate(static_cast<double>(i)).t, 0.0);
            const PieceParam q = s->locate(static_cast<double>(i) + 0.25);
            EXPECT_EQ(q.piece, i);
            EXPECT_EQ(q.t, 0.25);
        }
        EXPECT_EQ(s->locate(static_cast<double>(n - 1)).piece, n - 2);
        EXPECT_EQ(s->locate(static_cast<double>(n - 1)).t, 1.0);
        // Derivatives against central differences inside a piece.
        const double x = static_cast<double>(rng.integer(0, static_cast<int>(n) - 2)) + rng.uniform(0.1, 0.9);
        const double step = 1e-5;
        const Vec3 fd1 = (s->eval(x + step) - s->eval(x - step)) / (2.0 * step);
        const Vec3 fd2 = (s->derivative(x + step) - s->derivative(x - step)) / (2.0 * step);
        EXPECT_LE(maxAbs(s->derivative(x) - fd1), 1e-7);
        EXPECT_LE(maxAbs(s->secondDerivative(x) - fd2), 1e-7);
    }
    const std::vector<Point3> p{{0, 0, 0}, {1, 0, 0}};
    const std::vector<Vec3> v{{1, 0, 0}, {1, 0, 0}}, a1{{0, 0, 0}};
    EXPECT_FALSE(quinticHermiteSpline<Point3>(p, v, a1));
    EXPECT_FALSE(quinticHermiteSpline<Point3>(p, v, v, std::vector<double>{1.0, 1.0}));
    EXPECT_FALSE(quinticHermiteSpline<Point3>(std::vector<Point3>{{0, 0, 0}}, std::vector<Vec3>{{0, 0, 0}},
                                              std::vector<Vec3>{{0, 0, 0}}));
}

}  // namespace
}  // namespace swept::test
