// Operations on general B-splines (curve/bspline.h, curve/knot_vector.h) on
// random knot vectors of degree 1 to 7 with repeated knots: the basis
// (partition of unity, non-negativity, derivatives of every order), de Boor
// against the basis functions, and knot insertion, Bézier decomposition and
// degree elevation checked to preserve the curve densely.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/bspline.h"
#include "swept/curve/knot_vector.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Random curves with interior knots up to multiplicity p + 1 (a jump).
constexpr RandomSplineShape kBreaks{7, 8, true, 0.35};

Span<const double> knotsOf(const BSpline& c) { return {c.knots.data(), c.knots.size()}; }

/// Largest control point coordinate: the scale of "relative" below.
double scaleOf(const BSpline& c) {
    double s = 0.0;
    for (const Point3& q : c.points) s = std::max(s, maxAbs(q));
    return std::max(s, 1e-300);
}

/// Parameters that cover the domain densely: both ends, every breakpoint,
/// and `count` random values.
std::vector<double> denseParameters(Rng& rng, const BSpline& c, int count) {
    std::vector<double> us = domainBreakpoints(c.degree, knotsOf(c));
    const Interval d = c.domain();
    for (int i = 0; i < count; ++i) us.push_back(rng.uniform(d.lo, d.hi));
    return us;
}

/// Max over the parameters of |a(u) - b(u)| (infinity norm).
template <class A, class B>
double maxDistance(const std::vector<double>& us, A a, B b) {
    double m = 0.0;
    for (const double u : us) m = std::max(m, maxAbs(a(u) - b(u)));
    return m;
}

/// The Bézier curve sum_i B_{i,n}(t) b_i by de Casteljau.
Point3 deCasteljau(std::vector<Point3> b, double t) {
    for (std::size_t r = 1; r < b.size(); ++r)
        for (std::size_t i = 0; i + r < b.size(); ++i) b[i] = (1.0 - t) * b[i] + t * b[i + 1];
    return b[0];
}

TEST(KnotVector, UniformConstructions) {
    for (int p = 1; p <= 7; ++p)
        for (std::size_t count = static_cast<std::size_t>(p) + 1; count <= 12; ++count) {
            const std::size_t pp = static_cast<std::size_t>(p), spans = count - pp;
            const std::vector<double> U = clampedUniformKnots(count, p);
            ASSERT_EQ(U.size(), count + pp + 1);
            EXPECT_EQ(validateKnots(p, U, count), BSplineError::None);
            for (std::size_t i = 0; i <= pp; ++i) {
                EXPECT_EQ(U[i], 0.0);
                EXPECT_EQ(U[U.size() - 1 - i], 1.0);
            }
            for (std::size_t i = 1; i < spans; ++i)
                EXPECT_DOUBLE_EQ(U[pp + i], static_cast<double>(i) / static_cast<double>(spans));
            EXPECT_EQ(domainBreakpoints(p, U).size(), spans + 1);

            const std::vector<double> V = uniformKnots(count, p);
            ASSERT_EQ(V.size(), count + pp + 1);
            EXPECT_EQ(validateKnots(p, V, count), BSplineError::None);
            for (std::size_t i = 0; i < V.size(); ++i) EXPECT_EQ(V[i], static_cast<double>(i));
            BSpline c;
            c.degree = p;
            c.knots = V;
            c.points.assign(count, Point3(0.0));
            EXPECT_EQ(c.domain().lo, static_cast<double>(p));
            EXPECT_EQ(c.domain().hi, static_cast<double>(count));
        }
    // Runs, multiplicities and breakpoints of a hand-made vector (p = 2).
    const std::vector<double> U = {0, 0, 0, 1, 1, 2.5, 3, 3, 3};
    const std::vector<KnotRun> runs = knotRuns(U);
    ASSERT_EQ(runs.size(), 4u);
    EXPECT_EQ(runs[1].value, 1.0);
    EXPECT_EQ(runs[1].first, 3u);
    EXPECT_EQ(runs[1].multiplicity, 2u);
    EXPECT_EQ(knotMultiplicity(U, 3.0), 3u);
    EXPECT_EQ(knotMultiplicity(U, 2.0), 0u);
    EXPECT_EQ(domainBreakpoints(2, U), (std::vector<double>{0, 1, 2.5, 3}));
}

TEST(KnotVector, ToleranceIsRelativeToTheRange) {
    // The same knot vectors at scales 1e-9, 1 and 1e9 get the same verdict:
    // a run of knots 1e-14 of the range apart is one knot (too many times
    // here), and gaps of 1e-10 of the range stay distinct. An absolute
    // tolerance fails one of the two scales.
    const double base[] = {0, 0, 0, 0.5, 0.5 + 1e-14, 0.5 + 2e-14, 0.5 + 3e-14, 1, 1, 1};
    const double fine[] = {0, 0, 0, 0.5, 0.5 + 1e-10, 0.5 + 2e-10, 0.5 + 3e-10, 1, 1, 1};
    for (const double scale : {1e-9, 1.0, 1e9}) {
        std::vector<double> U, V;
        for (const double k : base) U.push_back(scale * (k - 0.25));
        for (const double k : fine) V.push_back(scale * (k - 0.25));
        EXPECT_EQ(validateKnots(2, U, 7), BSplineError::MultiplicityTooHigh) << "scale " << scale;
        EXPECT_EQ(validateKnots(2, V, 7), BSplineError::None) << "scale " << scale;
        EXPECT_EQ(knotMultiplicity(U, U[4]), 4u);
        EXPECT_EQ(knotMultiplicity(V, V[4]), 1u);
        // A domain 1e-14 of the range long is empty.
        const std::vector<double> W = {0, scale * 0.5, scale * (0.5 + 1e-14), scale};
        EXPECT_EQ(validateKnots(1, W, 2), BSplineError::EmptyDomain) << "scale " << scale;
    }

    // Knots 0.8 tolerances apart chain into one run, and every member of it
    // reports the run's multiplicity.
    const std::vector<double> chain = {0, 0, 0, 0.5, 0.5 + 0.8e-12, 0.5 + 1.6e-12, 1, 1, 1};
    EXPECT_EQ(knotRuns(chain).size(), 3u);
    EXPECT_EQ(knotMultiplicity(chain, chain[3]), 3u);
    EXPECT_EQ(knotMultiplicity(chain, chain[5]), 3u);
    EXPECT_EQ(domainBreakpoints(2, chain), (std::vector<double>{0, 0.5, 1}));

    // Random curves scaled by 1e-9 and 1e9: the same validity, runs, values,
    // derivatives (times lambda^k), and the same knot insertions.
    Rng rng(511);
    for (int trial = 0; trial < 300; ++trial) {
        const BSpline c = randomBSpline(rng, kBreaks);
        for (const double lambda : {1e-9, 1e9}) {
            BSpline s = c;
            for (double& k : s.knots) k *= lambda;
            ASSERT_EQ(validate(s), BSplineError::None);
            const std::vector<KnotRun> a = knotRuns(knotsOf(c)), b = knotRuns(knotsOf(s));
            ASSERT_EQ(a.size(), b.size());
            for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].multiplicity, b[i].multiplicity);
            const Interval d = c.domain();
            for (int k = 0; k < 10; ++k) {
                const double u = rng.uniform(d.lo, d.hi);
                EXPECT_LE(maxAbs(evalAt(s, lambda * u) - evalAt(c, u)), 1e-12 * scaleOf(c));
                const std::vector<Vec3> dc = derivativesAt(c, u, 2), ds = derivativesAt(s, lambda * u, 2);
                EXPECT_LE(maxAbs(ds[1] * lambda - dc[1]), 1e-10 * (1.0 + maxAbs(dc[1])));
                EXPECT_LE(maxAbs(ds[2] * lambda * lambda - dc[2]), 1e-9 * (1.0 + maxAbs(dc[2])));
            }
            // Insertion at an existing knot, nudged by 1e-14 of the range,
            // snaps to it at every scale.
            const std::size_t i = static_cast<std::size_t>(c.degree) + 1;
            if (i + static_cast<std::size_t>(c.degree) < c.knots.size()) {
                const double range = c.knots.back() - c.knots.front();
                const double u = c.knots[i] + 1e-14 * range;
                const auto ic = insertKnot(c, u, 1);
                const auto is = insertKnot(s, lambda * u, 1);
                ASSERT_EQ(ic.has_value(), is.has_value());
                if (ic) {
                    EXPECT_EQ(knotRuns(knotsOf(*ic)).size(), a.size()) << "the nudged knot must join its run";
                    EXPECT_EQ(knotRuns(knotsOf(*is)).size(), a.size());
                }
            }
        }
    }
}

TEST(BSplineBasis, PartitionOfUnityAndNonNegativityDegrees1To7) {
    Rng rng(501);
    for (int trial = 0; trial < 2000; ++trial) {
        const BSpline c = randomBSpline(rng, kBreaks);
        const std::size_t n = c.points.size() - 1, p = static_cast<std::size_t>(c.degree);
        for (const double u : denseParameters(rng, c, 6)) {
            const std::size_t span = findSpan(c.degree, knotsOf(c), n, u);
            const auto N = basisFunctions(span, u, c.degree, knotsOf(c));
            const BasisDerivatives fast = basisFunctionDerivatives(span, u, c.degree, knotsOf(c));
            double sum = 0.0;
            for (std::size_t j = 0; j <= p; ++j) {
                EXPECT_GE(N[j], 0.0) << "degree " << p << ", u " << u;
                EXPECT_LE(N[j], 1.0 + 8.0 * kEps);
                EXPECT_NEAR(N[j], fast.ders[0][j], 4.0 * kEps);  // A2.2 and A2.3 agree
                sum += N[j];
            }
            EXPECT_NEAR(sum, 1.0, 32.0 * kEps) << "degree " << p << ", u " << u;
            for (std::size_t j = p + 1; j < N.size(); ++j) EXPECT_EQ(N[j], 0.0);
        }
    }
}

TEST(BSplineBasis, DerivativesOfEveryOrder) {
    // The general A2.3 against the two-derivative one (orders 0..2), against
    // central differences of the order below, and sum_j N^(k)_j = 0 (the
    // derivatives of the constant 1). Orders above p are 0.
    Rng rng(502);
    for (int trial = 0; trial < 1000; ++trial) {
        const BSpline c = randomBSpline(rng);
        const std::size_t n = c.points.size() - 1, p = static_cast<std::size_t>(c.degree);
        const Interval d = c.domain();
        const int order = std::min(kMaxBSplineDegree, c.degree + 2);
        for (int trialU = 0; trialU < 6; ++trialU) {
            const double u = rng.uniform(d.lo, d.hi), h = 1e-5;
            const std::size_t span = findSpan(c.degree, knotsOf(c), n, u);
            const BasisDerivativeTable t = basisFunctionDerivatives(span, u, c.degree, order, knotsOf(c));
            const BasisDerivatives fast = basisFunctionDerivatives(span, u, c.degree, knotsOf(c));
            for (std::size_t k = 0; k <= 2; ++k)
                for (std::size_t j = 0; j <= p; ++j)
                    EXPECT_NEAR(t.ders[k][j], fast.ders[k][j], 1e-12 * (1.0 + std::abs(fast.ders[k][j])));
            for (std::size_t k = 1; k <= static_cast<std::size_t>(order); ++k) {
                double sum = 0.0, mag = 0.0;
                for (std::size_t j = 0; j <= p; ++j) {
                    sum += t.ders[k][j];
                    mag = std::max(mag, std::abs(t.ders[k][j]));
                }
                EXPECT_LE(std::abs(sum), 1e-12 * (1.0 + mag)) << "order " << k;
                if (k > p) {
                    for (std::size_t j = 0; j <= p; ++j) EXPECT_EQ(t.ders[k][j], 0.0);
                }
            }
            if (u - c.knots[span] < 4 * h || c.knots[span + 1] - u < 4 * h) continue;
            const BasisDerivativeTable lo = basisFunctionDerivatives(span, u - h, c.degree, order, knotsOf(c));
            const BasisDerivativeTable hi = basisFunctionDerivatives(span, u + h, c.degree, order, knotsOf(c));
            for (std::size_t k = 1; k <= p; ++k)
                for (std::size_t j = 0; j <= p; ++j) {
                    // Error of the central difference: (h^2/6)|N^(k+2)| plus rounding.
                    // The rounding of N^(k-1) scales with the largest of them.
                    const double next = k + 2 <= p ? std::abs(t.ders[k + 2][j]) : 0.0;
                    double prev = 0.0;
                    for (std::size_t i = 0; i <= p; ++i)
                        prev = std::max({prev, std::abs(lo.ders[k - 1][i]), std::abs(hi.ders[k - 1][i])});
                    const double fd = (hi.ders[k - 1][j] - lo.ders[k - 1][j]) / (2 * h);
                    EXPECT_NEAR(t.ders[k][j], fd, h * h / 3.0 * next + 1e4 * kEps * (1.0 + prev) / h)
                        << "order " << k << ", degree " << p;
                }
        }
    }
}

TEST(BSpline, DeBoorMatchesTheBasisEvaluation) {
    Rng rng(503);
    for (int trial = 0; trial < 2000; ++trial) {
        const BSpline c = randomBSpline(rng, kBreaks);
        const double scale = scaleOf(c);
        for (const double u : denseParameters(rng, c, 10)) {
            const Point3 deBoor = evalDeBoor(c, u);
            EXPECT_LE(maxAbs(deBoor - evalAt(c, u)), 1e-14 * 16.0 * scale) << "degree " << c.degree;
            EXPECT_EQ(evalAt(c, u), evalWithDerivatives(c, u).position);
        }
        // Clamped ends are exact in both.
        const std::size_t p = static_cast<std::size_t>(c.degree), m = c.knots.size() - 1;
        if (c.knots[0] == c.knots[p]) {
            EXPECT_EQ(evalDeBoor(c, c.domain().lo), c.points.front());
            EXPECT_EQ(evalAt(c, c.domain().lo), c.points.front());
        }
        if (c.knots[m] == c.knots[m - p]) {
            EXPECT_EQ(evalDeBoor(c, c.domain().hi), c.points.back());
            EXPECT_EQ(evalAt(c, c.domain().hi), c.points.back());
        }
    }
}

TEST(BSpline, DerivativesAtAnyOrder) {
    Rng rng(504);
    for (int trial = 0; trial < 1000; ++trial) {
        const BSpline c = randomBSpline(rng);
        const Interval d = c.domain();
        const std::size_t n = c.points.size() - 1;
        const int order = c.degree + 2;
        for (int k = 0; k < 6; ++k) {
            const double u = rng.uniform(d.lo, d.hi), h = 1e-5;
            const std::vector<Vec3> D = derivativesAt(c, u, order);
            ASSERT_EQ(D.size(), static_cast<std::size_t>(order) + 1);
            const Jet e = evalWithDerivatives(c, u);
            EXPECT_EQ(D[0], e.position);
            EXPECT_LE(maxAbs(D[1] - e.d1), 1e-12 * (1.0 + maxAbs(e.d1)));
            EXPECT_LE(maxAbs(D[2] - e.d2), 1e-12 * (1.0 + maxAbs(e.d2)));
            EXPECT_EQ(D[static_cast<std::size_t>(c.degree) + 1], Vec3(0.0));
            EXPECT_EQ(derivativeAt(c, u), e.d1);
            EXPECT_EQ(secondDerivativeAt(c, u), e.d2);
            const std::size_t span = findSpan(c.degree, knotsOf(c), n, u);
            if (u - c.knots[span] < 4 * h || c.knots[span + 1] - u < 4 * h) continue;
            const std::vector<Vec3> lo = derivativesAt(c, u - h, order), hi = derivativesAt(c, u + h, order);
            for (int j = 1; j <= c.degree; ++j) {
                const std::size_t jj = static_cast<std::size_t>(j);
                const Vec3 fd = (hi[jj - 1] - lo[jj - 1]) / (2 * h);
                const double prev = std::max(maxAbs(hi[jj - 1]), maxAbs(lo[jj - 1]));
                EXPECT_LE(maxAbs(D[jj] - fd), h * h / 3.0 * maxAbs(D[jj + 2]) + 1e3 * kEps * (1.0 + prev) / h)
                    << "order " << j << ", degree " << c.degree;
            }
        }
    }
}

TEST(BSpline, InsertKnotPreservesTheCurve) {
    Rng rng(505);
    int inserted = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        const BSpline c = randomBSpline(rng, kBreaks);
        const Interval d = c.domain();
        const int p = c.degree;
        // A new knot, an existing interior knot, or an end of the domain.
        const int kind = rng.integer(0, 2);
        const std::size_t pick = static_cast<std::size_t>(rng.integer(p, static_cast<int>(c.points.size())));
        const double u = kind == 0 ? rng.uniform(d.lo, d.hi) : kind == 1 ? c.knots[pick] : (pick % 2 ? d.lo : d.hi);
        const std::size_t s = knotMultiplicity(knotsOf(c), u);
        EXPECT_FALSE(insertKnot(c, u, -1).has_value());
        if (s > static_cast<std::size_t>(p)) continue;
        EXPECT_FALSE(insertKnot(c, u, p + 1 - static_cast<int>(s)).has_value()) << "multiplicity above p";
        if (s == static_cast<std::size_t>(p)) continue;
        const int r = rng.integer(1, p - static_cast<int>(s));
        const auto q = insertKnot(c, u, r);
        ASSERT_TRUE(q.has_value()) << "u " << u << ", s " << s << ", r " << r;
        ++inserted;
        ASSERT_EQ(validate(*q), BSplineError::None);
        EXPECT_EQ(q->points.size(), c.points.size() + static_cast<std::size_t>(r));
        EXPECT_EQ(knotMultiplicity(knotsOf(*q), u), s + static_cast<std::size_t>(r));
        EXPECT_EQ(q->domain().lo, d.lo);
        EXPECT_EQ(q->domain().hi, d.hi);
        const std::vector<double> us = denseParameters(rng, c, 200);
        EXPECT_LE(maxDistance(
                      us, [&](double x) { return evalAt(*q, x); }, [&](double x) { return evalAt(c, x); }),
                  1e-12 * scaleOf(c))
            << "degree " << p << ", u " << u << ", r " << r;
        // Multiplicity p makes the curve pass through a control point.
        if (s + static_cast<std::size_t>(r) == static_cast<std::size_t>(p) && u > d.lo && u < d.hi) {
            double nearest = std::numeric_limits<double>::infinity();
            for (const Point3& x : q->points) nearest = std::min(nearest, maxAbs(x - evalAt(c, u)));
            EXPECT_LE(nearest, 1e-12 * scaleOf(c));
        }
    }
    EXPECT_GT(inserted, 800);
    // Outside the domain there is nothing to insert.
    Rng rng2(515);
    const BSpline c = randomBSpline(rng2);
    EXPECT_FALSE(insertKnot(c, c.domain().lo - 0.1, 1).has_value());
    EXPECT_FALSE(insertKnot(c, c.domain().hi + 0.1, 1).has_value());
    EXPECT_FALSE(insertKnot(c, std::nan(""), 1).has_value());
    ASSERT_TRUE(insertKnot(c, c.domain().lo, 0).has_value());
    EXPECT_EQ(insertKnot(c, c.domain().lo, 0)->knots, c.knots);
}

TEST(BSpline, InsertKnotMatchesBoehmsFormulaOnce) {
    // One insertion of u in span k: Q_i = a_i P_i + (1 - a_i) P_{i-1} with
    // a_i = (u - U_i)/(U_{i+p} - U_i) for k-p+1 <= i <= k, written out here.
    Rng rng(506);
    for (int trial = 0; trial < 500; ++trial) {
        const BSpline c = randomBSpline(rng);
        const double u = rng.uniform(c.domain());
        if (knotMultiplicity(knotsOf(c), u) != 0) continue;
        const std::size_t p = static_cast<std::size_t>(c.degree);
        const std::size_t k = findSpan(c.degree, knotsOf(c), c.points.size() - 1, u);
        const auto q = insertKnot(c, u, 1);
        ASSERT_TRUE(q.has_value());
        for (std::size_t i = 0; i < q->points.size(); ++i) {
            Point3 expected;
            if (i + p <= k) {
                expected = c.points[i];
            } else if (i > k) {
                expected = c.points[i - 1];
            } else {
                const double a = (u - c.knots[i]) / (c.knots[i + p] - c.knots[i]);
                expected = a * c.points[i] + (1.0 - a) * c.points[i - 1];
            }
            EXPECT_LE(maxAbs(q->points[i] - expected), 4.0 * kEps * scaleOf(c)) << "point " << i;
        }
    }
}

TEST(BSpline, DecomposeToBezierReproducesEachSpan) {
    Rng rng(507);
    for (int trial = 0; trial < 1500; ++trial) {
        const BSpline c = randomBSpline(rng, kBreaks);
        const std::vector<double> breaks = domainBreakpoints(c.degree, knotsOf(c));
        const std::vector<std::vector<Point3>> pieces = decomposeToBezier(c);
        ASSERT_EQ(pieces.size() + 1, breaks.size());
        double worst = 0.0;
        for (std::size_t j = 0; j < pieces.size(); ++j) {
            ASSERT_EQ(pieces[j].size(), static_cast<std::size_t>(c.degree) + 1);
            const double a = breaks[j], b = breaks[j + 1];
            for (int k = 0; k <= 24; ++k) {
                const double t = k < 24 ? k / 23.0 : rng.uniform(0.0, 1.0);
                // At t = 1 the curve is the limit from the left (the span's own end).
                const double u = t == 1.0 ? std::nextafter(b, a) : a + t * (b - a);
                const double tt = t == 1.0 ? (u - a) / (b - a) : t;
                worst = std::max(worst, maxAbs(deCasteljau(pieces[j], tt) - evalAt(c, u)));
            }
            // The derivative at the start of the piece, (p/(b - a))(b_1 - b_0), is C'(a+).
            const Vec3 start = static_cast<double>(c.degree) / (b - a) * (pieces[j][1] - pieces[j][0]);
            const Vec3 d1 = derivativeAt(c, a);
            EXPECT_LE(maxAbs(start - d1), 1e-11 * (1.0 + maxAbs(d1)));
        }
        EXPECT_LE(worst, 1e-12 * scaleOf(c)) << "degree " << c.degree;
    }
}

TEST(BSpline, ElevateDegreePreservesTheCurveAndRaisesEachMultiplicityByT) {
    Rng rng(508);
    for (int trial = 0; trial < 1200; ++trial) {
        const BSpline c = randomBSpline(rng, kBreaks);
        const int t = rng.integer(1, 3);
        const auto e = elevateDegree(c, t);
        ASSERT_TRUE(e.has_value());
        ASSERT_EQ(validate(*e), BSplineError::None);
        EXPECT_EQ(e->degree, c.degree + t);
        EXPECT_EQ(e->domain().lo, c.domain().lo);
        EXPECT_EQ(e->domain().hi, c.domain().hi);
        // Knots: the domain breakpoints, ends p + t + 1 times, interior s + t.
        const std::vector<KnotRun> runs = knotRuns(knotsOf(*e));
        const std::vector<double> breaks = domainBreakpoints(c.degree, knotsOf(c));
        ASSERT_EQ(runs.size(), breaks.size());
        const std::size_t q = static_cast<std::size_t>(c.degree + t);
        EXPECT_EQ(runs.front().multiplicity, q + 1);
        EXPECT_EQ(runs.back().multiplicity, q + 1);
        for (std::size_t i = 1; i + 1 < runs.size(); ++i) {
            EXPECT_EQ(runs[i].value, breaks[i]);
            EXPECT_EQ(runs[i].multiplicity, knotMultiplicity(knotsOf(c), breaks[i]) + static_cast<std::size_t>(t))
                << "knot " << breaks[i] << ", degree " << c.degree << " + " << t;
        }
        const std::vector<double> us = denseParameters(rng, c, 200);
        EXPECT_LE(maxDistance(
                      us, [&](double x) { return evalAt(*e, x); }, [&](double x) { return evalAt(c, x); }),
                  1e-12 * scaleOf(c))
            << "degree " << c.degree << " + " << t;
        // Derivatives are the same functions too.
        const double u = rng.uniform(c.domain());
        EXPECT_LE(maxAbs(derivativeAt(*e, u) - derivativeAt(c, u)), 1e-10 * (1.0 + maxAbs(derivativeAt(c, u))));
    }
    // Closed form: a quadratic Bézier elevated once has the control points
    // P0, (P0 + 2 P1)/3, (2 P1 + P2)/3, P2 (The NURBS Book, eq. 5.41).
    BSpline b;
    b.degree = 2;
    b.points = {Point3{0, 0, 0}, Point3{3, 6, 0}, Point3{9, 0, 3}};
    b.knots = {0, 0, 0, 1, 1, 1};
    const auto e = *elevateDegree(b, 1);
    ASSERT_EQ(e.points.size(), 4u);
    EXPECT_EQ(e.knots, (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1}));
    EXPECT_LE(maxAbs(e.points[1] - Point3{2, 4, 0}), 1e-15);
    EXPECT_LE(maxAbs(e.points[2] - Point3{5, 4, 1}), 1e-15);
    EXPECT_EQ(elevateDegree(b, 0)->knots, b.knots);
    EXPECT_FALSE(elevateDegree(b, -1).has_value());
    EXPECT_FALSE(elevateDegree(b, kMaxBSplineDegree - 1).has_value());
}

TEST(BSpline, PeriodicLoopIsClosedAndSmooth) {
    Rng rng(509);
    for (int trial = 0; trial < 500; ++trial) {
        const int p = rng.integer(1, 7);
        std::vector<Point3> pts;
        const int k = rng.integer(2, 10);
        for (int i = 0; i < k; ++i) pts.push_back(rng.point(-1.0, 1.0));
        const auto c = periodicBSpline(pts, p);
        ASSERT_TRUE(c.has_value());
        ASSERT_EQ(validate(*c), BSplineError::None);
        EXPECT_EQ(c->points.size(), pts.size() + static_cast<std::size_t>(p));
        const Interval d = c->domain();
        EXPECT_EQ(d.lo, static_cast<double>(p));
        EXPECT_EQ(d.hi, static_cast<double>(k + p));
        // Derivatives 0..p-1 agree across the seam; the p-th generally does not.
        const std::vector<Vec3> a = derivativesAt(*c, d.lo, p), b = derivativesAt(*c, d.hi, p);
        for (int j = 0; j < p; ++j)
            EXPECT_LE(maxAbs(a[static_cast<std::size_t>(j)] - b[static_cast<std::size_t>(j)]),
                      1e-12 * (1.0 + maxAbs(a[static_cast<std::size_t>(j)])))
                << "order " << j << " of degree " << p;
        // Shifting the control points by one shifts the loop by one span.
        std::vector<Point3> rotated(pts.begin() + 1, pts.end());
        rotated.push_back(pts.front());
        const auto r = *periodicBSpline(rotated, p);
        const double u = rng.uniform(d.lo, d.hi - 1.0);
        EXPECT_LE(maxAbs(evalAt(r, u) - evalAt(*c, u + 1.0)), 1e-13);
    }
    const std::vector<Point3> one = {Point3(0.0)};
    EXPECT_FALSE(periodicBSpline(one, 2).has_value());
    const std::vector<Point3> two = {Point3(0.0), Point3(1.0)};
    EXPECT_FALSE(periodicBSpline(two, 0).has_value());
    EXPECT_FALSE(periodicBSpline(two, kMaxBSplineDegree + 1).has_value());
}

TEST(BSpline, ProtocolClampsToTheDomain) {
    Rng rng(510);
    for (int trial = 0; trial < 200; ++trial) {
        const BSpline c = randomBSpline(rng);
        const Interval d = domainOf(c);
        EXPECT_EQ(d.lo, c.domain().lo);
        EXPECT_EQ(d.hi, c.domain().hi);
        EXPECT_EQ(evalAt(c, d.lo - 5.0), evalAt(c, d.lo));
        EXPECT_EQ(evalAt(c, d.hi + 5.0), evalAt(c, d.hi));
        EXPECT_EQ(derivativeAt(c, d.hi + 5.0), derivativeAt(c, d.hi));
        EXPECT_EQ(secondDerivativeAt(c, d.lo - 5.0), secondDerivativeAt(c, d.lo));
        EXPECT_EQ(evalDeBoor(c, d.hi + 5.0), evalDeBoor(c, d.hi));
    }
}

TEST(BSpline, ValidateKnotsReportsEachError) {
    const std::vector<double> good = {0, 0, 0, 0.5, 1, 1, 1};
    EXPECT_EQ(validateKnots(2, good, 4), BSplineError::None);
    EXPECT_EQ(validateKnots(0, good, 4), BSplineError::BadDegree);
    EXPECT_EQ(validateKnots(kMaxBSplineDegree + 1, good, 4), BSplineError::BadDegree);
    EXPECT_EQ(validateKnots(4, good, 4), BSplineError::TooFewPoints);
    EXPECT_EQ(validateKnots(2, good, 5), BSplineError::WrongKnotCount);
    EXPECT_EQ(validateKnots(2, std::vector<double>{0, 0, 0, 0.7, 0.5, 1, 1}, 4), BSplineError::DecreasingKnots);
    EXPECT_EQ(validateKnots(2, std::vector<double>{0, 0, 0, NAN, 1, 1, 1}, 4), BSplineError::DecreasingKnots);
    EXPECT_EQ(validateKnots(2, std::vector<double>{0, 0, 0, 0, 1, 1, 1}, 4), BSplineError::MultiplicityTooHigh);
    EXPECT_EQ(validateKnots(1, std::vector<double>{0, 1, 1, 2}, 2), BSplineError::EmptyDomain);
    // Interior multiplicity p + 1 (a jump) is allowed.
    EXPECT_EQ(validateKnots(2, std::vector<double>{0, 0, 0, 0.5, 0.5, 0.5, 1, 1}, 5), BSplineError::None);
}

}  // namespace
}  // namespace swept::test
