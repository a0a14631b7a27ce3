// Properties of general B-splines (curve/bspline.h) on random valid knot
// vectors of degree 1 to 5, checked against the Cox–de Boor recursion written
// out here, finite differences, and the uniform cubic B-spline.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/bspline.h"
#include "swept/curve/piecewise_cubic.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Random B-splines of degree 1 to 5 with p+1..p+8 control points and
/// multiplicities up to p + 1.
constexpr RandomSplineShape kShape{5, 7, true, 0.3};

/// N_{i,q}(u) for all i and q <= p by the Cox–de Boor recursion, with
/// 0/0 = 0; N_{i,0} is 1 on the span given (the half-open span holding u, or
/// at the end of the domain the last non-empty span).
struct CoxDeBoor {
    std::vector<std::vector<double>> N;   // N[q][i]
    std::vector<std::vector<double>> D1;  // d/du N[q][i]
    std::vector<double> D2;               // d2/du2 N[p][i]
};

double ratio(double num, double den) { return den == 0.0 ? 0.0 : num / den; }

CoxDeBoor coxDeBoor(const std::vector<double>& U, int p, std::size_t span, double u) {
    const std::size_t m = U.size() - 1;
    CoxDeBoor r;
    r.N.assign(static_cast<std::size_t>(p) + 1, std::vector<double>(m, 0.0));
    r.D1.assign(static_cast<std::size_t>(p) + 1, std::vector<double>(m, 0.0));
    r.N[0][span] = 1.0;
    for (std::size_t q = 1; q <= static_cast<std::size_t>(p); ++q)
        for (std::size_t i = 0; i + q < m; ++i) {
            r.N[q][i] = ratio(u - U[i], U[i + q] - U[i]) * r.N[q - 1][i] +
                        ratio(U[i + q + 1] - u, U[i + q + 1] - U[i + 1]) * r.N[q - 1][i + 1];
            const double dq = static_cast<double>(q);
            r.D1[q][i] =
                dq * (ratio(r.N[q - 1][i], U[i + q] - U[i]) - ratio(r.N[q - 1][i + 1], U[i + q + 1] - U[i + 1]));
        }
    const std::size_t pp = static_cast<std::size_t>(p);
    r.D2.assign(m, 0.0);
    for (std::size_t i = 0; i + pp < m; ++i)
        r.D2[i] = static_cast<double>(p) *
                  (ratio(r.D1[pp - 1][i], U[i + pp] - U[i]) - ratio(r.D1[pp - 1][i + 1], U[i + pp + 1] - U[i + 1]));
    return r;
}

/// The span the definition assigns to u, by linear search.
std::size_t referenceSpan(const BSpline& c, double u) {
    const std::size_t p = static_cast<std::size_t>(c.degree), n = c.points.size() - 1;
    const auto& U = c.knots;
    if (u >= U[n + 1]) {
        std::size_t k = n;
        while (!(U[k] < U[k + 1])) --k;
        return k;
    }
    std::size_t k = p;
    while (!(U[k] <= u && u < U[k + 1])) ++k;
    return k;
}

/// Control points of the k-th derivative curve (The NURBS Book, eq. 3.8):
/// P^(k)_i = (p-k+1)/(U_{i+p+1} - U_{i+k}) (P^(k-1)_{i+1} - P^(k-1)_i). By
/// the convex hull property, |C^(k)(u)| <= max_i |P^(k)_i| (infinity norm).
double derivativeBound(const BSpline& c, int k) {
    if (k > c.degree) return 0.0;
    std::vector<Vec3> P(c.points.begin(), c.points.end());
    const std::size_t p = static_cast<std::size_t>(c.degree);
    for (std::size_t d = 1; d <= static_cast<std::size_t>(k); ++d) {
        std::vector<Vec3> Q(P.size() - 1);
        for (std::size_t i = 0; i + 1 < P.size(); ++i)
            Q[i] = ratio(static_cast<double>(p - d + 1), c.knots[i + p + 1] - c.knots[i + d]) * (P[i + 1] - P[i]);
        P = std::move(Q);
    }
    double m = 0.0;
    for (const Vec3& v : P) m = std::max(m, maxAbs(v));
    return m;
}

Span<const double> knotSpan(const BSpline& c) { return {c.knots.data(), c.knots.size()}; }

TEST(BSplineBasis, PartitionOfUnityAndNonNegativity) {
    Rng rng(401);
    for (int trial = 0; trial < 2000; ++trial) {
        const BSpline c = randomBSpline(rng, kShape);
        const Interval d = c.domain();
        const std::size_t n = c.points.size() - 1;
        for (int k = 0; k < 12; ++k) {
            const double u = k == 0 ? d.lo : k == 1 ? d.hi : rng.uniform(d.lo, d.hi);
            const std::size_t span = findSpan(c.degree, knotSpan(c), n, u);
            const BasisDerivatives b = basisFunctionDerivatives(span, u, c.degree, knotSpan(c));
            double sum = 0.0, sum1 = 0.0, sum2 = 0.0, scale1 = 0.0, scale2 = 0.0;
            for (int j = 0; j <= c.degree; ++j) {
                EXPECT_GE(b.ders[0][static_cast<std::size_t>(j)], 0.0) << "degree " << c.degree << ", u " << u;
                EXPECT_LE(b.ders[0][static_cast<std::size_t>(j)], 1.0 + 4.0 * kEps);
                sum += b.ders[0][static_cast<std::size_t>(j)];
                sum1 += b.ders[1][static_cast<std::size_t>(j)];
                sum2 += b.ders[2][static_cast<std::size_t>(j)];
                scale1 = std::max(scale1, std::abs(b.ders[1][static_cast<std::size_t>(j)]));
                scale2 = std::max(scale2, std::abs(b.ders[2][static_cast<std::size_t>(j)]));
            }
            EXPECT_NEAR(sum, 1.0, 16.0 * kEps) << "degree " << c.degree << ", u " << u;
            // The derivatives of a constant vanish: sum N' = sum N'' = 0.
            EXPECT_NEAR(sum1, 0.0, 64.0 * kEps * (1.0 + scale1));
            EXPECT_NEAR(sum2, 0.0, 64.0 * kEps * (1.0 + scale2));
        }
    }
}

TEST(BSplineBasis, MatchesCoxDeBoorRecursion) {
    Rng rng(402);
    for (int trial = 0; trial < 1000; ++trial) {
        const BSpline c = randomBSpline(rng, kShape);
        const Interval d = c.domain();
        const std::size_t n = c.points.size() - 1, p = static_cast<std::size_t>(c.degree);
        for (int k = 0; k < 8; ++k) {
            const double u = k == 0 ? d.lo : k == 1 ? d.hi : rng.uniform(d.lo, d.hi);
            const std::size_t span = findSpan(c.degree, knotSpan(c), n, u);
            ASSERT_EQ(span, referenceSpan(c, u)) << "u " << u;
            const BasisDerivatives b = basisFunctionDerivatives(span, u, c.degree, knotSpan(c));
            const CoxDeBoor ref = coxDeBoor(c.knots, c.degree, span, u);
            for (std::size_t j = 0; j <= p; ++j) {
                const std::size_t i = span - p + j;
                EXPECT_NEAR(b.ders[0][j], ref.N[p][i], 1e-13) << "N_" << i << "," << p << "(" << u << ")";
                EXPECT_NEAR(b.ders[1][j], ref.D1[p][i], 1e-11 * (1.0 + std::abs(ref.D1[p][i])));
                if (p >= 2) {
                    EXPECT_NEAR(b.ders[2][j], ref.D2[i], 1e-10 * (1.0 + std::abs(ref.D2[i])));
                } else {
                    EXPECT_EQ(b.ders[2][j], 0.0);
                }
            }
            // The other basis functions vanish on this span.
            for (std::size_t i = 0; i + p + 1 < c.knots.size(); ++i)
                if (i + p < span || i > span) {
                    EXPECT_EQ(ref.N[p][i], 0.0);
                }
        }
    }
}

TEST(BSpline, DerivativesMatchFiniteDifferences) {
    // Central differences inside one knot span: the error of the first is at
    // most (h^2/6)|C'''|, that of the second difference (h^2/12)|C''''|, with
    // the bounds taken from the derivative control points, plus rounding.
    Rng rng(403);
    for (int trial = 0; trial < 1000; ++trial) {
        const BSpline c = randomBSpline(rng, kShape);
        const Interval d = c.domain();
        const double m0 = derivativeBound(c, 0), m3 = derivativeBound(c, 3), m4 = derivativeBound(c, 4);
        const double h = 1e-4, h2 = 2e-3;
        for (int k = 0; k < 8; ++k) {
            const double u = rng.uniform(d.lo, d.hi);
            const std::size_t span = referenceSpan(c, u);
            if (u - c.knots[span] < 2 * h2 || c.knots[span + 1] - u < 2 * h2) continue;
            const Jet e = evalWithDerivatives(c, u);
            const Vec3 fd1 =
                (evalWithDerivatives(c, u + h).position - evalWithDerivatives(c, u - h).position) / (2 * h);
            EXPECT_LE(maxAbs(e.d1 - fd1), h * h / 6.0 * m3 + 64.0 * kEps * m0 / h) << "degree " << c.degree;
            const Vec3 fd2 =
                (evalWithDerivatives(c, u + h2).position - 2.0 * e.position + evalWithDerivatives(c, u - h2).position) /
                (h2 * h2);
            EXPECT_LE(maxAbs(e.d2 - fd2), h2 * h2 / 12.0 * m4 + 128.0 * kEps * m0 / (h2 * h2)) << "degree " << c.degree;
            const Vec3 fd21 = (evalWithDerivatives(c, u + h).d1 - evalWithDerivatives(c, u - h).d1) / (2 * h);
            EXPECT_LE(maxAbs(e.d2 - fd21), h * h / 6.0 * m4 + 64.0 * kEps * derivativeBound(c, 1) / h);
            // The bounds themselves hold (convex hull of the derivative curves).
            EXPECT_LE(maxAbs(e.d1), derivativeBound(c, 1) * (1.0 + 1e-12));
            EXPECT_LE(maxAbs(e.d2), derivativeBound(c, 2) * (1.0 + 1e-12));
        }
    }
}

TEST(BSpline, PositionIsTheBasisCombination) {
    Rng rng(404);
    for (int trial = 0; trial < 1000; ++trial) {
        const BSpline c = randomBSpline(rng, kShape);
        const Interval d = c.domain();
        const std::size_t p = static_cast<std::size_t>(c.degree);
        for (int k = 0; k < 6; ++k) {
            const double u = rng.uniform(d.lo, d.hi);
            const std::size_t span = referenceSpan(c, u);
            const CoxDeBoor ref = coxDeBoor(c.knots, c.degree, span, u);
            Point3 sum{0.0};
            for (std::size_t i = 0; i < c.points.size(); ++i) sum += ref.N[p][i] * c.points[i];
            EXPECT_LE(maxAbs(evalWithDerivatives(c, u).position - sum), 1e-13);
        }
        // Affine invariance: translating the points translates the curve.
        BSpline moved = c;
        const Vec3 offset = rng.point(-100.0, 100.0);
        for (Point3& q : moved.points) q += offset;
        const double u = rng.uniform(d.lo, d.hi);
        EXPECT_LE(maxAbs(evalWithDerivatives(moved, u).position - evalWithDerivatives(c, u).position - offset), 1e-12);
        EXPECT_LE(maxAbs(evalWithDerivatives(moved, u).d1 - evalWithDerivatives(c, u).d1), 1e-10);
    }
}

/// A random B-spline with clamped knots (p + 1 equal knots at each end).
BSpline randomClampedBSpline(Rng& rng) {
    for (;;) {
        BSpline c = randomBSpline(rng, kShape);
        const std::size_t p = static_cast<std::size_t>(c.degree), m = c.knots.size() - 1;
        if (c.knots[0] == c.knots[p] && c.knots[m] == c.knots[m - p]) return c;
    }
}

TEST(BSpline, ClampedEndsInterpolateEndControlPoints) {
    // Within rounding: the end basis function is 1 and the others 0.
    Rng rng(405);
    for (int trial = 0; trial < 2000; ++trial) {
        const BSpline c = randomClampedBSpline(rng);
        const Interval d = c.domain();
        const Point3 start = evalWithDerivatives(c, d.lo).position;
        const Point3 end = evalWithDerivatives(c, d.hi).position;
        EXPECT_LE(maxAbs(start - c.points.front()), 4.0 * kEps);
        EXPECT_LE(maxAbs(end - c.points.back()), 4.0 * kEps);
        // Outside the domain, u is clamped to it.
        EXPECT_EQ(evalWithDerivatives(c, d.lo - 1.0).position, start);
        EXPECT_EQ(evalWithDerivatives(c, d.hi + 1.0).position, end);
        // The end tangent is along the first and last legs of the polygon:
        // C'(U[p]) = p/(U[p+1] - U[1]) (P1 - P0).
        const std::size_t p = static_cast<std::size_t>(c.degree);
        const Vec3 d1 = evalWithDerivatives(c, d.lo).d1;
        const Vec3 expected = static_cast<double>(p) / (c.knots[p + 1] - c.knots[1]) * (c.points[1] - c.points[0]);
        EXPECT_LE(maxAbs(d1 - expected), 1e-12 * (1.0 + maxAbs(expected)));
    }
}

TEST(BSpline, ClampedEndsAreExactlyTheEndControlPoints) {
    // The header promises equality, C(U[p]) == P[0] and C(U[m-p]) == P[n],
    // not closeness. A fixed case first: degree 3 on {0,0,0,0,49,49,49,49},
    // where (1/49)·49 rounds below 1.
    BSpline bezier;
    bezier.degree = 3;
    bezier.points = {Point3{0.1, 0.7, 0.3}, Point3{1, 2, 3}, Point3{4, 5, 6}, Point3{0.3, 0.9, 0.11}};
    bezier.knots = {0, 0, 0, 0, 49, 49, 49, 49};
    EXPECT_EQ(evalWithDerivatives(bezier, 0.0).position, bezier.points.front());
    EXPECT_EQ(evalWithDerivatives(bezier, 49.0).position, bezier.points.back());
    Rng rng(408);
    int inexact = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const BSpline c = randomClampedBSpline(rng);
        const Interval d = c.domain();
        if (evalWithDerivatives(c, d.lo).position != c.points.front() ||
            evalWithDerivatives(c, d.hi).position != c.points.back()) {
            ++inexact;
        }
    }
    EXPECT_EQ(inexact, 0) << "of 2000 random clamped curves, " << inexact << " miss an end control point by rounding";
}

TEST(BSpline, UniformKnotsAgreeWithUniformCubicBSpline) {
    Rng rng(406);
    for (int trial = 0; trial < 500; ++trial) {
        BSpline c;
        c.degree = 3;
        const std::size_t count = static_cast<std::size_t>(rng.integer(4, 12));
        for (std::size_t i = 0; i < count; ++i) c.points.push_back(rng.point(-5.0, 5.0));
        const double shift = static_cast<double>(rng.integer(-5, 5));
        for (std::size_t i = 0; i < count + 4; ++i) c.knots.push_back(shift + static_cast<double>(i));
        ASSERT_EQ(validate(c), BSplineError::None);
        const auto pieces = *uniformCubicBSpline(c.points);
        const Interval d = c.domain();
        EXPECT_EQ(d.lo, shift + 3.0);
        EXPECT_EQ(d.hi, shift + static_cast<double>(count));
        for (std::size_t j = 0; j < pieces.pieceCount(); ++j)
            for (int k = 0; k < 8; ++k) {
                const double t = k == 7 ? rng.uniform(0.0, 1.0) : k / 6.0;
                const Jet e = evalWithDerivatives(c, d.lo + static_cast<double>(j) + t);
                const auto& b = pieces.pieces[j];
                EXPECT_LE(maxAbs(e.position - b.eval(t)), 1e-13);
                EXPECT_LE(maxAbs(e.d1 - b.derivative().eval(t)), 1e-12);
                EXPECT_LE(maxAbs(e.d2 - b.derivative().derivative().eval(t)), 1e-11);
            }
    }
}

TEST(BSpline, ValidateRejectsEachErrorKind) {
    BSpline good;
    good.degree = 2;
    good.points = {Point3{0, 0, 0}, Point3{1, 0, 0}, Point3{1, 1, 0}, Point3{0, 1, 0}};
    good.knots = {0, 0, 0, 0.5, 1, 1, 1};
    EXPECT_EQ(validate(good), BSplineError::None);

    for (int degree : {0, -1, kMaxBSplineDegree + 1}) {
        BSpline c = good;
        c.degree = degree;
        EXPECT_EQ(validate(c), BSplineError::BadDegree) << "degree " << degree;
    }
    {
        BSpline c = good;
        c.degree = 4;  // needs 5 points
        c.knots = {0, 0, 0, 0, 0, 1, 1, 1, 1};
        EXPECT_EQ(validate(c), BSplineError::TooFewPoints);
    }
    {
        BSpline c = good;
        c.knots.push_back(1.0);
        EXPECT_EQ(validate(c), BSplineError::WrongKnotCount);
        c.knots.resize(5);
        EXPECT_EQ(validate(c), BSplineError::WrongKnotCount);
    }
    {
        BSpline c = good;
        c.knots = {0, 0, 0, 0.7, 0.5, 1, 1};
        EXPECT_EQ(validate(c), BSplineError::DecreasingKnots);
        c.knots = {0, 0, 0, std::nan(""), 1, 1, 1};
        EXPECT_EQ(validate(c), BSplineError::DecreasingKnots);
        c.knots = {0, 0, 0, 0.5, 1, 1, std::numeric_limits<double>::infinity()};
        EXPECT_EQ(validate(c), BSplineError::DecreasingKnots);
        c.knots = {-std::numeric_limits<double>::infinity(), 0, 0, 0.5, 1, 1, 1};
        EXPECT_EQ(validate(c), BSplineError::DecreasingKnots);
    }
    {
        BSpline c = good;
        c.knots = {0, 0, 0, 0, 1, 1, 1};  // 0 four times, p + 1 = 3
        EXPECT_EQ(validate(c), BSplineError::MultiplicityTooHigh);
        c.knots = {0, 0, 0, 1, 1, 1, 1};
        EXPECT_EQ(validate(c), BSplineError::MultiplicityTooHigh);
    }
    {
        BSpline c;
        c.degree = 1;
        c.points = {Point3{0, 0, 0}, Point3{1, 0, 0}};
        c.knots = {0, 1, 1, 2};  // domain [U1, U2] = [1, 1]
        EXPECT_EQ(validate(c), BSplineError::EmptyDomain);
        c.knots = {0, 1, 2, 3};
        EXPECT_EQ(validate(c), BSplineError::None);
    }
    // Multiplicity p + 1 in the interior is allowed (a break in the curve).
    {
        BSpline c = good;
        c.points.push_back(Point3{2, 2, 2});
        c.knots = {0, 0, 0, 0.5, 0.5, 0.5, 1, 1};
        EXPECT_EQ(validate(c), BSplineError::None);
    }
}

TEST(BSpline, FindSpanOnMultipleKnotsAndDomainEnd) {
    // p = 2, n = 5: U = {0,0,0, 1,1, 2, 3,3,3}; spans [0,1) is 2, [1,2) is 4, [2,3] is 5.
    const std::vector<double> U = {0, 0, 0, 1, 1, 2, 3, 3, 3};
    const Span<const double> u(U.data(), U.size());
    EXPECT_EQ(findSpan(2, u, 5, 0.0), 2u);
    EXPECT_EQ(findSpan(2, u, 5, 0.5), 2u);
    EXPECT_EQ(findSpan(2, u, 5, std::nextafter(1.0, 0.0)), 2u);
    EXPECT_EQ(findSpan(2, u, 5, 1.0), 4u);  // past the empty span [1, 1)
    EXPECT_EQ(findSpan(2, u, 5, 1.5), 4u);
    EXPECT_EQ(findSpan(2, u, 5, 2.0), 5u);
    EXPECT_EQ(findSpan(2, u, 5, 3.0), 5u);  // the end of the domain: the last non-empty span
    // An unclamped end with a double knot: p = 2, n = 3, U = {0,1,2,3,3,4,5},
    // domain [U2, U4] = [2, 3]; at u = 3 the last non-empty span is 2.
    const std::vector<double> V = {0, 1, 2, 3, 3, 4, 5};
    const Span<const double> v(V.data(), V.size());
    EXPECT_EQ(findSpan(2, v, 3, 3.0), 2u);
    EXPECT_EQ(findSpan(2, v, 3, 2.0), 2u);
    EXPECT_EQ(findSpan(2, v, 3, 2.5), 2u);
    // A domain start inside a run of knots: p = 2, U = {0,1,1,1,2,3,4}, n = 3,
    // domain [U2, U4] = [1, 2]; u = 1 lies in span 3 = [1, 2).
    const std::vector<double> W = {0, 1, 1, 1, 2, 3, 4};
    const Span<const double> w(W.data(), W.size());
    EXPECT_EQ(findSpan(2, w, 3, 1.0), 3u);

    // Random knot vectors: U[k] <= u < U[k+1] inside, U[k] < U[k+1] = u at the end.
    Rng rng(407);
    for (int trial = 0; trial < 3000; ++trial) {
        const BSpline c = randomBSpline(rng, kShape);
        const std::size_t n = c.points.size() - 1, p = static_cast<std::size_t>(c.degree);
        const Interval d = c.domain();
        std::vector<double> us = {d.lo, d.hi, rng.uniform(d.lo, d.hi)};
        for (std::size_t i = p; i <= n + 1; ++i) us.push_back(c.knots[i]);  // every knot in the domain
        for (double x : us) {
            const std::size_t k = findSpan(c.degree, knotSpan(c), n, x);
            ASSERT_GE(k, p);
            ASSERT_LE(k, n);
            EXPECT_LT(c.knots[k], c.knots[k + 1]) << "empty span " << k << " for u " << x;
            if (x < d.hi) {
                EXPECT_LE(c.knots[k], x);
                EXPECT_LT(x, c.knots[k + 1]);
            } else {
                EXPECT_EQ(c.knots[k + 1], d.hi);
            }
        }
    }
}

}  // namespace
}  // namespace swept::test
