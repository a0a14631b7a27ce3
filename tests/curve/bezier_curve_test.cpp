// Bézier curves of any degree (curve/bezier_curve.h), the curve protocol
// (curve/curve.h) and curvature (curve/differential.h), checked against
// closed forms, finite differences and each other's independent methods.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/bezier_curve.h"
#include "swept/curve/cubic_polynomial.h"
#include "swept/curve/curve.h"
#include "swept/curve/differential.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

template <class V>
double normInf(const V& v) {
    double m = 0.0;
    for (int k = 0; k < V::length(); ++k) m = std::max(m, std::abs(v[k]));
    return m;
}

template <class P>
BezierCurve<P> randomCurve(Rng& rng, int degree, double scale = 1.0) {
    BezierCurve<P> c;
    for (int i = 0; i <= degree; ++i) c.cp.push_back(randomPoint<P>(rng, -scale, scale));
    return c;
}

template <class P>
double extent(const BezierCurve<P>& c) {
    double m = 0.0;
    for (const P& p : c.cp) m = std::max(m, normInf(p));
    return m;
}

/// C(n, k) from the gamma function, rounded to the integer it is (exact for
/// the small n used here).
double binomial(int n, int k) {
    return std::round(std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0)));
}

/// Bernstein coefficients (degree m + n) of the product of two Bernstein
/// polynomials: (fg)_k = sum_{i+j=k} C(m,i) C(n,j) / C(m+n,k) f_i g_j.
std::vector<double> multiply(const std::vector<double>& f, const std::vector<double>& g) {
    const int m = static_cast<int>(f.size()) - 1, n = static_cast<int>(g.size()) - 1;
    std::vector<double> h(m + n + 1, 0.0);
    for (int i = 0; i <= m; ++i)
        for (int j = 0; j <= n; ++j) h[i + j] += binomial(m, i) * binomial(n, j) / binomial(m + n, i + j) * f[i] * g[j];
    return h;
}

/// Bernstein coefficients of prod_k (t - r_k): the line t - r is (-r, 1 - r).
std::vector<double> fromRoots(const std::vector<double>& roots) {
    std::vector<double> p{1.0};
    for (double r : roots) p = multiply(p, {-r, 1.0 - r});
    return p;
}

template <class P>
void expectEvaluationsAgree(std::uint64_t seed) {
    Rng rng(seed);
    for (int trial = 0; trial < 400; ++trial) {
        const int degree = rng.integer(1, 14);
        const auto c = randomCurve<P>(rng, degree, std::pow(10.0, rng.uniform(-3.0, 3.0)));
        const double bound = 1e-13 * extent(c);
        for (int k = 0; k <= 16; ++k) {
            const double t = k == 16 ? rng.uniform(0.0, 1.0) : k / 15.0;
            EXPECT_LE(normInf(evalDeCasteljau(c, t) - evalBernstein(c, t)), bound) << "degree " << degree;
        }
        EXPECT_EQ(evalDeCasteljau(c, 0.0), c.cp.front());
        EXPECT_LE(normInf(evalBernstein(c, 1.0) - c.cp.back()), 4.0 * kEps * extent(c));
    }
    for (int trial = 0; trial < 400; ++trial) {
        const auto c = randomCurve<P>(rng, 3, std::pow(10.0, rng.uniform(-3.0, 3.0)));
        const CubicBezier<P> b = *toCubicBezier(c);
        const double bound = 1e-13 * extent(c);
        for (int k = 0; k <= 16; ++k) {
            const double t = rng.uniform(0.0, 1.0);
            EXPECT_LE(normInf(evalMatrixForm(b, t) - evalDeCasteljau(c, t)), bound);
            EXPECT_LE(normInf(evalMatrixForm(b, t) - evalBernstein(c, t)), bound);
        }
    }
}

TEST(BezierCurve, ThreeEvaluationsAgree) {
    expectEvaluationsAgree<Point2>(301);
    expectEvaluationsAgree<Point3>(302);
}

TEST(BezierCurve, MatrixFormAgreesWithToPolynomial) {
    Rng rng(303);
    for (int trial = 0; trial < 500; ++trial) {
        const auto c = randomCurve<Point3>(rng, 3, 10.0);
        const CubicBezier<Point3> b = *toCubicBezier(c);
        const CubicPolynomial poly = toPolynomial(b);
        for (int k = 0; k < 8; ++k) {
            const double t = rng.uniform(0.0, 1.0);
            EXPECT_LE(normInf(evalMatrixForm(b, t) - poly.eval(t)), 4.0 * kEps * 80.0);
        }
    }
}

TEST(BezierCurve, BernsteinBasisIsExactForHighDegree) {
    // All control points at the same place: partition of unity makes every
    // evaluation return it; a linear function of i (P_i = i/n) gives B(t) = t
    // at any degree (linear precision), through binomials up to C(40, 20).
    for (int n : {5, 20, 40}) {
        BezierCurve<Point2> c;
        for (int i = 0; i <= n; ++i) c.cp.push_back({static_cast<double>(i) / n, 2.5});
        for (int k = 0; k <= 20; ++k) {
            const double t = k / 20.0;
            EXPECT_NEAR(evalBernstein(c, t).x, t, 64.0 * kEps) << "n = " << n;
            EXPECT_NEAR(evalBernstein(c, t).y, 2.5, 64.0 * 2.5 * kEps) << "n = " << n;
            EXPECT_NEAR(evalDeCasteljau(c, t).x, t, 64.0 * kEps) << "n = " << n;
        }
    }
}

TEST(BezierCurve, DerivativesMatchFiniteDifferencesAndHodographs) {
    Rng rng(304);
    for (int trial = 0; trial < 200; ++trial) {
        const int degree = rng.integer(1, 9);
        const auto c = randomCurve<Point3>(rng, degree);
        const double m = extent(c);
        // The hodograph chain, an independent path to every order.
        std::vector<BezierCurve<Point3>> chain{c};
        while (chain.back().degree() >= 1) chain.push_back(hodograph(chain.back()));
        ASSERT_EQ(static_cast<int>(chain.size()), degree + 1);
        EXPECT_EQ(chain.back().degree(), 0);
        for (int k = 0; k < 6; ++k) {
            const double t = rng.uniform(0.05, 0.95);
            for (int r = 0; r <= degree; ++r)
                EXPECT_LE(normInf(derivativeAt(c, t, r) - evalDeCasteljau(chain[r], t)), 1e-12 * m * std::pow(10.0, r))
                    << "order " << r;
            EXPECT_EQ(derivativeAt(c, t, degree + 1), Point3(0.0));
            // Central differences, error h^2 |B'''| / 6 plus rounding.
            const double h = 1e-5;
            const Vec3 fd = (evalAt(c, t + h) - evalAt(c, t - h)) / (2.0 * h);
            EXPECT_LE(normInf(derivativeAt(c, t) - fd), 1e-8 * m * std::pow(degree, 3) + 1e-10 * m);
            const Vec3 fd2 = (derivativeAt(c, t + h) - derivativeAt(c, t - h)) / (2.0 * h);
            EXPECT_LE(normInf(secondDerivativeAt(c, t) - fd2), 1e-8 * m * std::pow(degree, 4) + 1e-9 * m);
        }
    }
}

TEST(BezierCurve, SplitReproducesTheCurve) {
    Rng rng(305);
    for (int trial = 0; trial < 300; ++trial) {
        const int degree = rng.integer(1, 10);
        const auto c = randomCurve<Point2>(rng, degree);
        const double t0 = rng.uniform(0.0, 1.0);
        const auto [left, right] = splitAt(c, t0);
        ASSERT_EQ(left.degree(), degree);
        ASSERT_EQ(right.degree(), degree);
        EXPECT_EQ(left.cp.front(), c.cp.front());
        EXPECT_EQ(right.cp.back(), c.cp.back());
        EXPECT_EQ(left.cp.back(), right.cp.front());
        for (int k = 0; k <= 10; ++k) {
            const double u = k / 10.0;
            EXPECT_LE(normInf(evalAt(left, u) - evalAt(c, t0 * u)), 1e-13);
            EXPECT_LE(normInf(evalAt(right, u) - evalAt(c, t0 + (1.0 - t0) * u)), 1e-13);
        }
    }
}

TEST(BezierCurve, DegreeElevationKeepsTheShape) {
    Rng rng(306);
    for (int trial = 0; trial < 200; ++trial) {
        const int degree = rng.integer(1, 8);
        const int r = rng.integer(0, 5);
        const auto c = randomCurve<Point3>(rng, degree);
        const auto e = elevateDegree(c, r);
        ASSERT_EQ(e.degree(), degree + r);
        EXPECT_EQ(e.cp.front(), c.cp.front());
        EXPECT_EQ(e.cp.back(), c.cp.back());
        EXPECT_EQ(elevateDegree(c).degree(), degree + 1);
        for (int k = 0; k <= 12; ++k) {
            const double t = rng.uniform(0.0, 1.0);
            EXPECT_LE(normInf(evalAt(e, t) - evalAt(c, t)), 1e-14 * (degree + r));
        }
        // The elevated polygon is closer to the curve: its control points are
        // convex combinations of consecutive old ones.
        if (r >= 1) {
            for (const Point3& p : e.cp)
                for (int k = 0; k < 3; ++k) {
                    double lo = c.cp[0][k], hi = c.cp[0][k];
                    for (const Point3& q : c.cp) lo = std::min(lo, q[k]), hi = std::max(hi, q[k]);
                    EXPECT_GE(p[k], lo - 1e-15);
                    EXPECT_LE(p[k], hi + 1e-15);
                }
        }
    }
}

TEST(BernsteinRoots, FindsSimpleRootsAndIgnoresOutsideOnes) {
    Rng rng(307);
    for (int trial = 0; trial < 300; ++trial) {
        const int inside = rng.integer(0, 6);
        std::vector<double> roots;
        for (int k = 0; k < inside; ++k) {
            // Well separated: one root in each of `inside` equal cells.
            const double cell = 1.0 / inside;
            roots.push_back(cell * (k + rng.uniform(0.1, 0.9)));
        }
        std::vector<double> all = roots;
        for (int k = rng.integer(0, 2); k > 0; --k) all.push_back(rng.uniform(1.05, 2.0) * (k % 2 ? 1.0 : -1.0));
        const auto found = bernsteinRoots(fromRoots(all));
        ASSERT_EQ(found.size(), roots.size()) << "trial " << trial;
        for (std::size_t k = 0; k < roots.size(); ++k) EXPECT_NEAR(found[k], roots[k], 1e-12);
    }
}

TEST(BernsteinRoots, MultipleRootsAndEdgeCases) {
    // Double root (a tangency) and a simple one.
    auto found = bernsteinRoots(fromRoots({0.3, 0.3, 0.7}));
    ASSERT_EQ(found.size(), 2u);
    EXPECT_NEAR(found[0], 0.3, 1e-7);
    EXPECT_NEAR(found[1], 0.7, 1e-13);
    // Double root that never crosses zero, alone.
    found = bernsteinRoots(fromRoots({0.4142, 0.4142}));
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NEAR(found[0], 0.4142, 1e-7);
    // Triple root: a sign change with a flat crossing.
    found = bernsteinRoots(fromRoots({0.61, 0.61, 0.61}));
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NEAR(found[0], 0.61, 1e-5);
    // A root at the exact subdivision point 1/2, and roots very near the ends.
    found = bernsteinRoots(fromRoots({0.5, 1e-9, 1.0 - 1e-9}));
    ASSERT_EQ(found.size(), 3u);
    EXPECT_NEAR(found[0], 1e-9, 1e-17);
    EXPECT_EQ(found[1], 0.5);
    EXPECT_NEAR(found[2], 1.0 - 1e-9, 1e-15);
    // Roots at the ends themselves are outside the open interval.
    EXPECT_TRUE(bernsteinRoots(fromRoots({0.0, 1.0})).empty());
    // No sign anywhere: the zero polynomial, a constant, a positive quadratic.
    EXPECT_TRUE(bernsteinRoots(std::vector<double>{0.0, 0.0, 0.0}).empty());
    EXPECT_TRUE(bernsteinRoots(std::vector<double>{2.0, 2.0}).empty());
    EXPECT_TRUE(bernsteinRoots(std::vector<double>{1.0, -0.9, 1.0}).empty());  // min 0.05 at t = 1/2
}

template <class P>
void expectTightBox(std::uint64_t seed) {
    Rng rng(seed);
    for (int trial = 0; trial < 100; ++trial) {
        const int degree = rng.integer(1, 7);
        const auto c = randomCurve<P>(rng, degree);
        const auto box = boundingBox(c);
        // Dense samples, the best of them polished by golden section: the
        // box contains them all and each face is touched.
        const int n = 2000;
        for (int k = 0; k < P::length(); ++k) {
            double lo = box.hi[k], hi = box.lo[k];
            for (int i = 0; i <= n; ++i) {
                const double v = evalAt(c, static_cast<double>(i) / n)[k];
                EXPECT_GE(v, box.lo[k] - 1e-14);
                EXPECT_LE(v, box.hi[k] + 1e-14);
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
            // A smooth extremum between samples h apart is missed by at most
            // |B''| h^2 / 8 <= n(n-1) 4 max|P| h^2 / 8 (|Δ^2 P_i| <= 4 max|P|).
            const double slack = degree * (degree - 1) * 4.0 / (8.0 * n * n) + 1e-14;
            EXPECT_LE(box.hi[k] - hi, slack);
            EXPECT_LE(lo - box.lo[k], slack);
        }
    }
}

TEST(BezierCurve, BoundingBoxIsTight) {
    expectTightBox<Point2>(308);
    expectTightBox<Point3>(309);
}

TEST(BezierCurve, BoundingBoxAtFlatExtremaAndTangencies) {
    // x(t) = (t - 0.37)^4: its minimum 0 is a triple root of x'; the control
    // polygon dips below 0, so only a root-based box is tight there.
    const auto quartic = fromRoots({0.37, 0.37, 0.37, 0.37});
    // y(t) = t: a parameter to spread the curve.
    BezierCurve<Point2> c;
    for (int i = 0; i <= 4; ++i) c.cp.push_back({quartic[i], i / 4.0});
    ASSERT_LT(*std::min_element(quartic.begin(), quartic.end()), -1e-3);
    const auto box = boundingBox(c);
    EXPECT_NEAR(box.lo.x, 0.0, 1e-16);  // the rounded coefficients, not the box, set this
    EXPECT_NEAR(box.hi.x, std::pow(0.63, 4), 1e-15);
    EXPECT_EQ(box.lo.y, 0.0);
    EXPECT_EQ(box.hi.y, 1.0);

    // The parabola y = x^2 on [-1, 1]: control polygon down to -1, curve to 0.
    const BezierCurve<Point2> parabola{{{-1.0, 1.0}, {0.0, -1.0}, {1.0, 1.0}}};
    const auto pbox = boundingBox(parabola);
    EXPECT_EQ(pbox.lo, Point2(-1.0, 0.0));
    EXPECT_EQ(pbox.hi, Point2(1.0, 1.0));
}

TEST(BezierCurve, ControlHullContainsTheCurve) {
    Rng rng(310);
    for (int trial = 0; trial < 200; ++trial) {
        const auto c = randomCurve<Point2>(rng, rng.integer(1, 9));
        const auto hull = controlHull(c);
        ASSERT_GE(hull.size(), 2u);
        // Convex and counter-clockwise, with vertices among the control points.
        for (std::size_t i = 0; hull.size() >= 3 && i < hull.size(); ++i) {
            const Vec2 e0 = hull[(i + 1) % hull.size()] - hull[i];
            const Vec2 e1 = hull[(i + 2) % hull.size()] - hull[(i + 1) % hull.size()];
            EXPECT_GT(e0.x * e1.y - e0.y * e1.x, 0.0);
            EXPECT_NE(std::find(c.cp.begin(), c.cp.end(), hull[i]), c.cp.end());
        }
        for (const Point2& p : c.cp) EXPECT_TRUE(convexHullContains(hull, p, 1e-14));
        for (int k = 0; k <= 100; ++k) EXPECT_TRUE(controlHullContains(c, evalAt(c, k / 100.0), 1e-14));
        // Just outside the middle of each edge is outside; just inside is in.
        for (std::size_t i = 0; hull.size() >= 3 && i < hull.size(); ++i) {
            const Point2 a = hull[i], b = hull[(i + 1) % hull.size()];
            const Vec2 outward = glm::normalize(Vec2(b.y - a.y, a.x - b.x));
            EXPECT_FALSE(convexHullContains(hull, 0.5 * (a + b) + 1e-9 * outward));
            EXPECT_TRUE(convexHullContains(hull, 0.5 * (a + b) - 1e-9 * outward));
        }
    }
    // Degenerate hulls: a point and a segment (collinear points).
    const BezierCurve<Point2> line{{{0.0, 0.0}, {2.0, 1.0}, {1.0, 0.5}, {4.0, 2.0}}};
    const auto seg = controlHull(line);
    ASSERT_EQ(seg.size(), 2u);
    EXPECT_TRUE(controlHullContains(line, {3.0, 1.5}));
    EXPECT_FALSE(controlHullContains(line, {3.0, 1.6}, 1e-3));
    EXPECT_FALSE(controlHullContains(line, {4.1, 2.05}, 1e-3));
    const std::vector<Point2> same{{1.0, 1.0}, {1.0, 1.0}};
    EXPECT_EQ(convexHull(same).size(), 1u);
}

TEST(BezierCurve, ConversionsToAndFromFixedDegrees) {
    Rng rng(311);
    for (int trial = 0; trial < 100; ++trial) {
        const QuadraticBezier<Point3> q{{rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1)}};
        const CubicBezier<Point3> b{{rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1)}};
        const LinearBezier<Point3> l{{rng.point(-1, 1), rng.point(-1, 1)}};
        EXPECT_EQ(toQuadraticBezier(toBezierCurve(q))->cp, q.cp);
        EXPECT_EQ(toCubicBezier(toBezierCurve(b))->cp, b.cp);
        EXPECT_FALSE(toQuadraticBezier(toBezierCurve(b)).has_value());
        EXPECT_FALSE(toCubicBezier(elevateDegree(toBezierCurve(b))).has_value());
        const CubicBezier<Point3> qc = *toCubicBezier(toBezierCurve(q));
        const CubicBezier<Point3> lc = *toCubicBezier(toBezierCurve(l));
        const QuadraticBezier<Point3> lq = *toQuadraticBezier(toBezierCurve(l));
        for (int k = 0; k <= 10; ++k) {
            const double t = k / 10.0;
            EXPECT_LE(maxAbs(qc.eval(t) - q.eval(t)), 1e-15);
            EXPECT_LE(maxAbs(lc.eval(t) - l.eval(t)), 1e-15);
            EXPECT_LE(maxAbs(lq.eval(t) - l.eval(t)), 1e-15);
            EXPECT_LE(maxAbs(evalAt(toBezierCurve(b), t) - b.eval(t)), 1e-15);
        }
    }
}

TEST(CurveProtocol, OverloadsAgreeWithTheTypes) {
    static_assert(std::is_same_v<PointOf<CubicBezier<Point2>>, Point2>);
    static_assert(std::is_same_v<PointOf<BezierCurve<Point3>>, Point3>);
    static_assert(std::is_same_v<PointOf<PiecewiseCubic>, Point3>);
    Rng rng(312);
    const QuadraticBezier<Point3> q{{rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1)}};
    const CubicBezier<Point3> b{{rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1)}};
    std::vector<Point3> cp;
    for (int i = 0; i < 10; ++i) cp.push_back(rng.point(-1, 1));
    const PiecewiseCubic pc = *piecewiseBezier(cp);
    const auto bq = toBezierCurve(q), bb = toBezierCurve(b);
    EXPECT_EQ(domainOf(q).hi, 1.0);
    EXPECT_EQ(domainOf(bb).lo, 0.0);
    EXPECT_EQ(domainOf(pc).hi, 3.0);
    // Clamping outside the domain.
    EXPECT_EQ(evalAt(b, -0.5), b.cp[0]);
    EXPECT_EQ(evalAt(bb, 1.5), evalAt(bb, 1.0));
    EXPECT_EQ(evalAt(pc, 7.0), evalAt(pc, 3.0));
    for (int k = 0; k <= 20; ++k) {
        const double t = k / 20.0;
        // Each against the any-degree curve, an independent implementation.
        EXPECT_LE(maxAbs(evalAt(q, t) - evalAt(bq, t)), 1e-15);
        EXPECT_LE(maxAbs(derivativeAt(q, t) - derivativeAt(bq, t)), 1e-14);
        EXPECT_LE(maxAbs(secondDerivativeAt(q, t) - secondDerivativeAt(bq, t)), 1e-14);
        EXPECT_LE(maxAbs(evalAt(b, t) - evalAt(bb, t)), 1e-15);
        EXPECT_LE(maxAbs(derivativeAt(b, t) - derivativeAt(bb, t)), 1e-14);
        EXPECT_LE(maxAbs(secondDerivativeAt(b, t) - secondDerivativeAt(bb, t)), 1e-13);
        // The piecewise curve's middle piece.
        const BezierCurve<Point3> piece{{cp[3], cp[4], cp[5], cp[6]}};
        EXPECT_LE(maxAbs(evalAt(pc, 1.0 + t) - evalAt(piece, t)), 1e-15);
        EXPECT_LE(maxAbs(derivativeAt(pc, 1.0 + 0.999 * t) - derivativeAt(piece, 0.999 * t)), 1e-13);
        EXPECT_LE(maxAbs(secondDerivativeAt(pc, 1.0 + 0.999 * t) - secondDerivativeAt(piece, 0.999 * t)), 1e-12);
    }
}

TEST(Curvature, ClosedFormsForCircleAndHelix) {
    Rng rng(313);
    for (int trial = 0; trial < 200; ++trial) {
        // Circle of radius r traversed at angular speed w: kappa = 1/r.
        const double r = std::pow(10.0, rng.uniform(-2.0, 2.0)), w = rng.uniform(0.1, 10.0);
        const double th = rng.uniform(0.0, 6.28);
        const Vec2 d1 = r * w * Vec2(-std::sin(th), std::cos(th));
        const Vec2 d2 = -r * w * w * Vec2(std::cos(th), std::sin(th));
        EXPECT_NEAR(curvature(d1, d2) * r, 1.0, 1e-13);
        EXPECT_NEAR(signedCurvature(d1, d2) * r, 1.0, 1e-13);
        EXPECT_NEAR(signedCurvature(d1, -d2) * r, -1.0, 1e-13);  // clockwise turn
        EXPECT_NEAR(curvature(lift(d1), lift(d2)) * r, 1.0, 1e-13);
        // Helix (a cos t, a sin t, b t): kappa = a/(a^2+b^2), tau = b/(a^2+b^2).
        const double a = rng.uniform(0.1, 3.0), b = rng.uniform(-3.0, 3.0), t = rng.uniform(0.0, 6.28);
        const Vec3 h1(-a * std::sin(t), a * std::cos(t), b);
        const Vec3 h2(-a * std::cos(t), -a * std::sin(t), 0.0);
        const Vec3 h3(a * std::sin(t), -a * std::cos(t), 0.0);
        EXPECT_NEAR(curvature(h1, h2), a / (a * a + b * b), 1e-13);
        EXPECT_NEAR(torsion(h1, h2, h3), b / (a * a + b * b), 1e-13);
        // Reparametrised t = c u: C' -> cC', C'' -> c^2 C'', C''' -> c^3 C'''.
        const double s = rng.uniform(0.1, 10.0);
        EXPECT_NEAR(curvature(s * h1, s * s * h2), a / (a * a + b * b), 1e-13);
        EXPECT_NEAR(torsion(s * h1, s * s * h2, s * s * s * h3), b / (a * a + b * b), 1e-12);
    }
    // Where the speed vanishes: 0, never NaN.
    EXPECT_EQ(curvature(Vec2(0.0), Vec2(1.0, 2.0)), 0.0);
    EXPECT_EQ(curvature(Vec3(0.0), Vec3(1.0, 2.0, 3.0)), 0.0);
    EXPECT_EQ(curvature(Vec3(1e-300, 0, 0), Vec3(0.0, 1.0, 0.0)), 0.0);
    EXPECT_EQ(torsion(Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 0, 1)), 0.0);
    EXPECT_EQ(torsion(Vec3(0.0), Vec3(0.0), Vec3(0.0)), 0.0);
}

TEST(Curvature, OfBezierCurvesMatchesTheOsculatingCircle) {
    // kappa at t from three nearby points: the circle through them has
    // radius |a||b||c| / (4 area), converging like h to 1/kappa.
    Rng rng(314);
    for (int trial = 0; trial < 100; ++trial) {
        const auto c = randomCurve<Point3>(rng, rng.integer(2, 6));
        const double t = rng.uniform(0.1, 0.9), h = 1e-4;
        const Point3 p0 = evalAt(c, t - h), p1 = evalAt(c, t), p2 = evalAt(c, t + h);
        const double la = glm::length(p1 - p0), lb = glm::length(p2 - p1), lc = glm::length(p2 - p0);
        const double area2 = glm::length(glm::cross(p1 - p0, p2 - p0));
        const double kappa3 = 2.0 * area2 / (la * lb * lc);
        const double kappa = curvatureAt(c, t);
        if (glm::length(derivativeAt(c, t)) < 0.1) continue;  // near-cusps: ill-conditioned reference
        EXPECT_NEAR(kappa3, kappa, 1e-5 * (1.0 + kappa * kappa));
    }
    // A straight cubic with uneven spacing has kappa 0 wherever it moves.
    const BezierCurve<Point2> line{{{0.0, 0.0}, {0.1, 0.2}, {0.9, 1.8}, {1.0, 2.0}}};
    for (int k = 0; k <= 10; ++k) EXPECT_NEAR(curvatureAt(line, k / 10.0), 0.0, 1e-13);
}

TEST(Curvature, MaximumOfParabolaAndRandomCurves) {
    // y = x^2 as a quadratic Bézier: kappa = 2 / (1 + 4x^2)^(3/2), max 2 at x = 0 (t = 1/2).
    const QuadraticBezier<Point2> parabola{{Point2{-1.0, 1.0}, Point2{0.0, -1.0}, Point2{1.0, 1.0}}};
    const CurvatureMax m = maxCurvature(parabola, 1e-12);
    EXPECT_NEAR(m.t, 0.5, 1e-8);
    EXPECT_NEAR(m.curvature, 2.0, 1e-14);
    // Off-centre: y = a x^2 with x from -0.3 to 1 has its vertex at t = 0.3/1.3.
    const double a = 3.0;
    const QuadraticBezier<Point2> shifted{{Point2{-0.3, a * 0.09}, Point2{0.35, -a * 0.3}, Point2{1.0, a}}};
    const CurvatureMax ms = maxCurvature(shifted, 1e-12);
    EXPECT_NEAR(ms.t, 0.3 / 1.3, 1e-8);
    EXPECT_NEAR(ms.curvature, 2.0 * a, 1e-12);

    // Random cubics: at least the maximum of a dense grid, at the curvature it reports.
    Rng rng(315);
    for (int trial = 0; trial < 100; ++trial) {
        const CubicBezier<Point3> b{{rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1)}};
        const CurvatureMax mb = maxCurvature(b);
        EXPECT_EQ(mb.curvature, curvatureAt(b, mb.t));
        double dense = 0.0;
        for (int i = 0; i <= 20000; ++i) dense = std::max(dense, curvatureAt(b, i / 20000.0));
        EXPECT_GE(mb.curvature, dense * (1.0 - 1e-9)) << "trial " << trial;
    }
}

}  // namespace
}  // namespace swept::test
