// NURBS curves (curve/nurbs.h) and circles (curve/circle_nurbs.h): unit
// weights reproduce the B-spline, rational derivatives against finite
// differences and against the identities of the circle, knot insertion,
// decomposition and elevation keep the curve and its weights, and the exact
// circle against the cubic Bézier approximation.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/bspline.h"
#include "swept/curve/circle_nurbs.h"
#include "swept/curve/knot_vector.h"
#include "swept/curve/nurbs.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = 3.14159265358979323846;

/// A random NURBS curve: a random B-spline, then its weights, log-uniform in [1/4, 4].
Nurbs randomWeightedNurbs(Rng& rng) {
    Nurbs c = toNurbs(randomBSpline(rng));
    for (double& w : c.weights) w = std::exp(rng.uniform(std::log(0.25), std::log(4.0)));
    return c;
}

Span<const double> knotsOf(const Nurbs& c) { return {c.knots.data(), c.knots.size()}; }

double scaleOf(const Nurbs& c) {
    double s = 0.0;
    for (const Point3& q : c.points) s = std::max(s, maxAbs(q));
    return s;
}

std::vector<double> denseParameters(Rng& rng, const Nurbs& c, int count) {
    std::vector<double> us = domainBreakpoints(c.degree, knotsOf(c));
    const Interval d = c.domain();
    for (int i = 0; i < count; ++i) us.push_back(rng.uniform(d.lo, d.hi));
    return us;
}

double maxCurveDistance(const std::vector<double>& us, const Nurbs& a, const Nurbs& b) {
    double m = 0.0;
    for (const double u : us) m = std::max(m, maxAbs(evalAt(a, u) - evalAt(b, u)));
    return m;
}

/// Largest | |C(u) - center| / r - 1 | over `count` parameters evenly over the domain.
double maxRadialError(const Nurbs& c, const Point3& center, double r, int count) {
    const Interval d = c.domain();
    double worst = 0.0;
    for (int i = 0; i < count; ++i) {
        const double u = d.lo + (d.hi - d.lo) * i / (count - 1);
        worst = std::max(worst, std::abs(glm::length(evalAt(c, u) - center) / r - 1.0));
    }
    return worst;
}

TEST(Nurbs, UnitWeightsAreTheBSpline) {
    Rng rng(601);
    for (int trial = 0; trial < 1000; ++trial) {
        const BSpline b = randomBSpline(rng);
        const Nurbs c = toNurbs(b);
        ASSERT_EQ(validate(c), NurbsError{});
        EXPECT_EQ(domainOf(c).lo, domainOf(b).lo);
        EXPECT_EQ(domainOf(c).hi, domainOf(b).hi);
        const Interval d = c.domain();
        for (int k = 0; k < 8; ++k) {
            const double u = k == 0 ? d.lo : k == 1 ? d.hi : rng.uniform(d.lo, d.hi);
            EXPECT_NEAR(evalHomogeneous(c, u).w, 1.0, 32.0 * kEps);
            EXPECT_LE(maxAbs(evalAt(c, u) - evalAt(b, u)), 1e-14);
            const std::vector<Vec3> dn = derivativesAt(c, u, c.degree + 1), db = derivativesAt(b, u, b.degree + 1);
            // Orders up to 2 agree to 1e-12. Above, the rational formula
            // multiplies the rounding of w^(i) = sum_j N^(i)_j (exactly 0 here)
            // by C(k,i) |C^(k-i)|, so order k is compared relative to the
            // largest derivative of lower order, more loosely.
            double scale = 0.0;
            for (std::size_t j = 0; j < dn.size(); ++j) {
                scale = std::max(scale, maxAbs(db[j]));
                EXPECT_LE(maxAbs(dn[j] - db[j]), (j <= 2 ? 1e-12 : 1e-9) * (1.0 + scale)) << "order " << j;
            }
            EXPECT_LE(maxAbs(derivativeAt(c, u) - derivativeAt(b, u)), 1e-12 * (1.0 + maxAbs(derivativeAt(b, u))));
            EXPECT_LE(maxAbs(secondDerivativeAt(c, u) - secondDerivativeAt(b, u)),
                      1e-12 * (1.0 + maxAbs(secondDerivativeAt(b, u))));
        }
    }
}

TEST(Nurbs, HomogeneousEvaluationIsTheWeightedSum) {
    // C^w(u) = sum N_i (w_i P_i, w_i) with the basis written out by A2.2, the
    // point is its projection, and scaling all weights by one factor leaves
    // the curve unchanged (projective invariance).
    Rng rng(602);
    for (int trial = 0; trial < 1000; ++trial) {
        const Nurbs c = randomWeightedNurbs(rng);
        Nurbs scaled = c;
        const double f = rng.uniform(0.01, 100.0);
        for (double& w : scaled.weights) w *= f;
        const std::size_t p = static_cast<std::size_t>(c.degree);
        for (const double u : denseParameters(rng, c, 8)) {
            const std::size_t span = findSpan(c.degree, knotsOf(c), c.points.size() - 1, u);
            const auto N = basisFunctions(span, u, c.degree, knotsOf(c));
            HomogeneousPoint sum(0.0);
            for (std::size_t j = 0; j <= p; ++j) {
                const std::size_t i = span - p + j;
                sum += N[j] * HomogeneousPoint(c.weights[i] * c.points[i], c.weights[i]);
            }
            const HomogeneousPoint cw = evalHomogeneous(c, u);
            EXPECT_LE(std::abs(cw.w - sum.w), 1e-14 * sum.w);
            const Point3 x = evalAt(c, u);
            EXPECT_LE(maxAbs(x - Point3(sum) / sum.w), 1e-14 * 8.0);
            EXPECT_LE(maxAbs(evalAt(scaled, u) - x), 1e-14 * 8.0);
            EXPECT_LE(maxAbs(evalWithDerivatives(c, u).position - x), 1e-14 * 8.0);
        }
    }
}

TEST(Nurbs, RationalDerivativesMatchFiniteDifferences) {
    // Order k against the central difference of order k - 1 inside a span,
    // for k up to 3; the fixed-size evaluation agrees with A4.2.
    Rng rng(603);
    int checked = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        const Nurbs c = randomWeightedNurbs(rng);
        const Interval d = c.domain();
        for (int k = 0; k < 6; ++k) {
            const double u = rng.uniform(d.lo, d.hi), h = 1e-5;
            const std::vector<Vec3> D = derivativesAt(c, u, 5);
            const Jet e = evalWithDerivatives(c, u);
            EXPECT_LE(maxAbs(D[0] - e.position), 1e-14 * 8.0);
            EXPECT_LE(maxAbs(D[1] - e.d1), 1e-12 * (1.0 + maxAbs(D[1])));
            EXPECT_LE(maxAbs(D[2] - e.d2), 1e-12 * (1.0 + maxAbs(D[2])));
            const std::size_t span = findSpan(c.degree, knotsOf(c), c.points.size() - 1, u);
            if (u - c.knots[span] < 4 * h || c.knots[span + 1] - u < 4 * h) continue;
            const std::vector<Vec3> lo = derivativesAt(c, u - h, 5), hi = derivativesAt(c, u + h, 5);
            for (std::size_t j = 1; j <= 3; ++j) {
                // (h^2/6)|C^(j+2)| with a margin, plus the rounding of C^(j-1).
                const double prev = std::max(maxAbs(lo[j - 1]), maxAbs(hi[j - 1]));
                const double tol = h * h / 3.0 * maxAbs(D[j + 2]) + 1e4 * kEps * (1.0 + prev) / h;
                EXPECT_LE(maxAbs(D[j] - (hi[j - 1] - lo[j - 1]) / (2 * h)), tol)
                    << "order " << j << ", degree " << c.degree;
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, 3000);
}

TEST(Nurbs, CircleDerivativesSatisfyTheCircleIdentities) {
    // Differentiating |C - c|^2 = r^2: (C - c)·C' = 0 and
    // (C - c)·C'' + |C'|^2 = 0, and C lies in the plane of the circle.
    Rng rng(604);
    for (int trial = 0; trial < 200; ++trial) {
        const Point3 center = rng.point(-10.0, 10.0);
        const double r = std::exp(rng.uniform(-5.0, 5.0));
        const double a = rng.uniform(-4.0, 4.0), sweep = rng.uniform(0.1, 2.0 * kPi);
        const Nurbs c = *nurbsArc(center, r, a, a + sweep);
        for (int k = 0; k <= 50; ++k) {
            const double u = k / 50.0;
            const std::vector<Vec3> D = derivativesAt(c, u, 2);
            const Vec3 radial = D[0] - center;
            const double speed2 = glm::dot(D[1], D[1]);
            // Rounding: C carries errors of a few ulps of |center| + r.
            const double extent = maxAbs(center) + r;
            EXPECT_LE(std::abs(glm::dot(radial, D[1])), 64.0 * kEps * extent * std::sqrt(speed2));
            EXPECT_LE(std::abs(glm::dot(radial, D[2]) + speed2), 256.0 * kEps * (extent * glm::length(D[2]) + speed2));
            EXPECT_LE(std::abs(D[0].z - center.z), 1e-15 * (1.0 + std::abs(center.z)));
        }
    }
}

TEST(Nurbs, InsertKnotKeepsCurveAndWeights) {
    Rng rng(605);
    for (int trial = 0; trial < 1000; ++trial) {
        const Nurbs c = randomWeightedNurbs(rng);
        const double u = rng.uniform(c.domain());
        const std::size_t s = knotMultiplicity(knotsOf(c), u);
        const int r = rng.integer(1, c.degree - static_cast<int>(s));
        if (r < 1) continue;
        const auto q = insertKnot(c, u, r);
        ASSERT_TRUE(q.has_value());
        ASSERT_EQ(validate(*q), NurbsError{});
        EXPECT_EQ(q->weights.size(), c.points.size() + static_cast<std::size_t>(r));
        EXPECT_LE(maxCurveDistance(denseParameters(rng, c, 200), *q, c), 1e-12 * scaleOf(c));
        EXPECT_FALSE(insertKnot(c, u, c.degree + 1).has_value());
    }
    // Splitting every quarter of the circle keeps it a circle.
    const Nurbs circle = nurbsCircle(Point3(1.0, 2.0, 3.0), 2.5);
    Nurbs refined = circle;
    for (const double u : {0.1, 0.3, 0.3, 0.6, 0.9}) refined = *insertKnot(refined, u, 1);
    EXPECT_LE(maxRadialError(refined, Point3(1.0, 2.0, 3.0), 2.5, 10000), 1e-14);
    bool nonUnit = false;
    for (const double w : refined.weights) nonUnit = nonUnit || std::abs(w - 1.0) > 1e-3;
    EXPECT_TRUE(nonUnit);
}

TEST(Nurbs, DecomposeToBezierKeepsTheWeights) {
    Rng rng(606);
    for (int trial = 0; trial < 800; ++trial) {
        const Nurbs c = randomWeightedNurbs(rng);
        const std::vector<double> breaks = domainBreakpoints(c.degree, knotsOf(c));
        const std::vector<BezierPiece> pieces = decomposeToBezier(c);
        ASSERT_EQ(pieces.size() + 1, breaks.size());
        double worst = 0.0;
        for (std::size_t j = 0; j < pieces.size(); ++j) {
            ASSERT_EQ(pieces[j].cp.size(), static_cast<std::size_t>(c.degree) + 1);
            ASSERT_EQ(pieces[j].weights.size(), pieces[j].cp.size());
            for (const double w : pieces[j].weights) EXPECT_GT(w, 0.0);
            for (int k = 0; k <= 20; ++k) {
                const double t = k / 20.0;
                const double u = breaks[j] + t * (breaks[j + 1] - breaks[j]);
                worst = std::max(worst, maxAbs(pieces[j].eval(t) - evalAt(c, std::min(u, breaks[j + 1]))));
            }
        }
        EXPECT_LE(worst, 1e-12 * scaleOf(c)) << "degree " << c.degree;
    }
    // The circle's quarters are rational quadratics with weights 1, √2/2, 1:
    // dropping the weights would give a parabola-like curve off the circle.
    const std::vector<BezierPiece> quarters = decomposeToBezier(nurbsCircle(Point3(0.0), 1.0));
    ASSERT_EQ(quarters.size(), 4u);
    for (const BezierPiece& q : quarters) {
        ASSERT_EQ(q.weights.size(), 3u);
        EXPECT_NEAR(q.weights[0], 1.0, 1e-15);
        EXPECT_NEAR(q.weights[1], std::sqrt(0.5), 1e-15);
        EXPECT_NEAR(q.weights[2], 1.0, 1e-15);
        for (int k = 0; k <= 100; ++k) EXPECT_NEAR(glm::length(q.eval(k / 100.0)), 1.0, 1e-15);
    }
}

TEST(Nurbs, ElevateDegreeKeepsCurveAndWeights) {
    Rng rng(607);
    for (int trial = 0; trial < 600; ++trial) {
        const Nurbs c = randomWeightedNurbs(rng);
        const int t = rng.integer(1, 3);
        const auto e = elevateDegree(c, t);
        ASSERT_TRUE(e.has_value());
        ASSERT_EQ(validate(*e), NurbsError{});
        EXPECT_EQ(e->degree, c.degree + t);
        const std::vector<KnotRun> runs = knotRuns(knotsOf(*e));
        const std::vector<double> breaks = domainBreakpoints(c.degree, knotsOf(c));
        ASSERT_EQ(runs.size(), breaks.size());
        for (std::size_t i = 1; i + 1 < runs.size(); ++i)
            EXPECT_EQ(runs[i].multiplicity, knotMultiplicity(knotsOf(c), breaks[i]) + static_cast<std::size_t>(t));
        EXPECT_LE(maxCurveDistance(denseParameters(rng, c, 200), *e, c), 1e-12 * scaleOf(c))
            << "degree " << c.degree << " + " << t;
    }
    // The circle at degree 3 and 5 is still exactly a circle.
    const Nurbs circle = nurbsCircle(Point3(-1.0, 0.5, 2.0), 3.0);
    for (const int t : {1, 3}) {
        const Nurbs e = *elevateDegree(circle, t);
        EXPECT_EQ(e.degree, 2 + t);
        EXPECT_LE(maxRadialError(e, Point3(-1.0, 0.5, 2.0), 3.0, 10000), 1e-14) << "degree " << 2 + t;
    }
    EXPECT_FALSE(elevateDegree(circle, -1).has_value());
    EXPECT_FALSE(elevateDegree(circle, kMaxBSplineDegree).has_value());
    EXPECT_EQ(elevateDegree(circle, 0)->knots, circle.knots);
}

TEST(Nurbs, ValidateReportsEachError) {
    Nurbs good = nurbsCircle(Point3(0.0), 1.0);
    ASSERT_EQ(validate(good), NurbsError{});
    auto with = [&](auto change) {
        Nurbs c = good;
        change(c);
        return validate(c);
    };
    EXPECT_EQ(with([](Nurbs& c) { c.degree = 0; }), NurbsError{BSplineError::BadDegree});
    EXPECT_EQ(with([](Nurbs& c) { c.degree = 9; }), NurbsError{BSplineError::TooFewPoints});
    EXPECT_EQ(with([](Nurbs& c) { c.knots.pop_back(); }), NurbsError{BSplineError::WrongKnotCount});
    EXPECT_EQ(with([](Nurbs& c) { c.knots[4] = 0.1; }), NurbsError{BSplineError::DecreasingKnots});  // 0.25 0.1 0.5
    EXPECT_EQ(with([](Nurbs& c) { c.knots[5] = std::numeric_limits<double>::infinity(); }),
              NurbsError{BSplineError::DecreasingKnots});
    EXPECT_EQ(with([](Nurbs& c) { c.knots[3] = c.knots[4] = c.knots[5] = c.knots[6] = 0.5; }),
              NurbsError{BSplineError::MultiplicityTooHigh});
    EXPECT_EQ(with([](Nurbs& c) {
                  c.degree = 1;
                  c.points.resize(2);
                  c.weights.resize(2);
                  c.knots = {0, 1, 1, 2};
              }),
              NurbsError{BSplineError::EmptyDomain});
    const NurbsError wrongWeightCount{BSplineError::None, WeightError::WrongWeightCount};
    const NurbsError badWeight{BSplineError::None, WeightError::BadWeight};
    EXPECT_EQ(with([](Nurbs& c) { c.weights.pop_back(); }), wrongWeightCount);
    EXPECT_EQ(with([](Nurbs& c) { c.weights[3] = 0.0; }), badWeight);
    EXPECT_EQ(with([](Nurbs& c) { c.weights[3] = -1.0; }), badWeight);
    EXPECT_EQ(with([](Nurbs& c) { c.weights[3] = std::nan(""); }), badWeight);
    EXPECT_EQ(with([](Nurbs& c) { c.weights[3] = std::numeric_limits<double>::infinity(); }), badWeight);
}

TEST(Nurbs, ProtocolClampsToTheDomain) {
    Rng rng(608);
    for (int trial = 0; trial < 200; ++trial) {
        const Nurbs c = randomWeightedNurbs(rng);
        const Interval d = domainOf(c);
        EXPECT_EQ(evalAt(c, d.lo - 3.0), evalAt(c, d.lo));
        EXPECT_EQ(evalAt(c, d.hi + 3.0), evalAt(c, d.hi));
        EXPECT_EQ(derivativeAt(c, d.lo - 3.0), derivativeAt(c, d.lo));
        EXPECT_EQ(secondDerivativeAt(c, d.hi + 3.0), secondDerivativeAt(c, d.hi));
        const std::size_t p = static_cast<std::size_t>(c.degree), m = c.knots.size() - 1;
        if (c.knots[0] == c.knots[p]) {
            EXPECT_EQ(evalAt(c, d.lo), c.points.front());
        }
        if (c.knots[m] == c.knots[m - p]) {
            EXPECT_EQ(evalAt(c, d.hi), c.points.back());
        }
    }
}

TEST(NurbsCircle, ArcsAreExactCircles) {
    // A7.1: 1..4 arcs by the sweep, weights 1 and cos(sweep/2n), radial error
    // below 1e-14 of the radius at 10,000 parameters, ends on the given
    // angles, counter-clockwise (the angle increases along the curve).
    Rng rng(609);
    double worst = 0.0;
    for (int trial = 0; trial < 60; ++trial) {
        // Coordinates carry rounding of a few ulps of |center| + r, so the
        // center is kept within a radius of the origin to measure 1e-14 of r.
        const double r = std::exp(rng.uniform(-3.0, 3.0));
        const Point3 center = r * rng.point(-1.0, 1.0);
        const double a = rng.uniform(-10.0, 10.0);
        const double sweep = trial < 4 ? (trial + 1) * kPi / 2 : rng.uniform(1e-3, 2.0 * kPi);
        const auto arc = nurbsArc(center, r, a, a + sweep);
        ASSERT_TRUE(arc.has_value());
        ASSERT_EQ(validate(*arc), NurbsError{});
        const int n = static_cast<int>(std::ceil(sweep / (kPi / 2) - 1e-12));
        ASSERT_EQ(arc->points.size(), static_cast<std::size_t>(2 * n + 1)) << "sweep " << sweep;
        EXPECT_EQ(arc->degree, 2);
        for (std::size_t i = 0; i < arc->weights.size(); ++i)
            EXPECT_NEAR(arc->weights[i], i % 2 ? std::cos(sweep / (2 * n)) : 1.0, 1e-15);
        const double err = maxRadialError(*arc, center, r, 10000);
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-14) << "sweep " << sweep;
        EXPECT_LE(maxAbs(evalAt(*arc, 0.0) - (center + r * Vec3(std::cos(a), std::sin(a), 0.0))), 1e-15 * r);
        EXPECT_LE(maxAbs(evalAt(*arc, 1.0) - (center + r * Vec3(std::cos(a + sweep), std::sin(a + sweep), 0.0))),
                  1e-14 * r);
        double turned = 0.0;
        Vec3 prev = evalAt(*arc, 0.0) - center;
        for (int k = 1; k <= 1000; ++k) {
            const Vec3 x = evalAt(*arc, k / 1000.0) - center;
            const double step = std::atan2(prev.x * x.y - prev.y * x.x, prev.x * x.x + prev.y * x.y);
            EXPECT_GT(step, 0.0);
            turned += step;
            prev = x;
        }
        EXPECT_NEAR(turned, sweep, 1e-12);
    }
    std::printf("NURBS arcs: max relative radial error %.3g at 10,000 parameters\n", worst);
    // An arc in another plane, through its axes.
    const Vec3 X = glm::normalize(Vec3(1.0, 1.0, 0.0)), Y = glm::normalize(Vec3(-1.0, 1.0, 2.0));
    const auto tilted = *nurbsArc(Point3(0.0), 2.0, 0.3, 4.0, X, Y);
    EXPECT_LT(maxRadialError(tilted, Point3(0.0), 2.0, 10000), 1e-14);
    const Vec3 normal = glm::cross(X, Y);
    for (int k = 0; k <= 100; ++k) EXPECT_LE(std::abs(glm::dot(evalAt(tilted, k / 100.0), normal)), 1e-15);
    // Invalid input.
    EXPECT_FALSE(nurbsArc(Point3(0.0), 1.0, 1.0, 1.0).has_value());
    EXPECT_FALSE(nurbsArc(Point3(0.0), 1.0, 1.0, 0.5).has_value());
    EXPECT_FALSE(nurbsArc(Point3(0.0), 1.0, 0.0, 7.0).has_value());
    EXPECT_FALSE(nurbsArc(Point3(0.0), -1.0, 0.0, 1.0).has_value());
    EXPECT_FALSE(nurbsArc(Point3(0.0), std::nan(""), 0.0, 1.0).has_value());
    EXPECT_FALSE(nurbsArc(Point3(std::nan(""), 0.0, 0.0), 1.0, 0.0, 1.0).has_value());
}

TEST(NurbsCircle, FullCircle) {
    const Point3 center(3.0, -2.0, 0.5);
    const Nurbs c = nurbsCircle(center, 4.0);
    ASSERT_EQ(validate(c), NurbsError{});
    ASSERT_EQ(c.points.size(), 9u);
    EXPECT_EQ(c.knots, (std::vector<double>{0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1}));
    // Exact quarter points and corners; the loop closes bit for bit.
    EXPECT_EQ(c.points[0], center + Vec3(4, 0, 0));
    EXPECT_EQ(c.points[1], center + Vec3(4, 4, 0));
    EXPECT_EQ(c.points[2], center + Vec3(0, 4, 0));
    EXPECT_EQ(c.points[4], center + Vec3(-4, 0, 0));
    EXPECT_EQ(c.points[6], center + Vec3(0, -4, 0));
    EXPECT_EQ(c.points[8], c.points[0]);
    EXPECT_EQ(evalAt(c, 1.0), evalAt(c, 0.0));
    const double err = maxRadialError(c, center, 4.0, 10000);
    EXPECT_LT(err, 1e-14);
    std::printf("NURBS circle: max relative radial error %.3g at 10,000 parameters\n", err);
    // The same circle from the arc construction.
    const Nurbs arc = *nurbsArc(center, 4.0, 0.0, 2.0 * kPi);
    ASSERT_EQ(arc.points.size(), 9u);
    EXPECT_EQ(arc.points.back(), arc.points.front());
    for (std::size_t i = 0; i < 9; ++i) {
        EXPECT_LE(maxAbs(arc.points[i] - c.points[i]), 1e-14 * 8.0);
        EXPECT_NEAR(arc.weights[i], c.weights[i], 1e-15);
    }
}

TEST(BezierCircle, MaxRadialErrorIsTheClosedForm) {
    // With k = 4/3 (√2 - 1) the quarter is outside the circle, touching it at
    // t = 0, 1/2, 1, farthest at t = (3 ± √3)/6 where |B|^2 = 71/54 - 2√2/9.
    const double expected = std::sqrt(71.0 / 54.0 - 2.0 * std::sqrt(2.0) / 9.0) - 1.0;
    EXPECT_NEAR(expected, 2.7253e-4, 1e-8);
    EXPECT_DOUBLE_EQ(kBezierCircleHandle, 4.0 / 3.0 * (std::sqrt(2.0) - 1.0));
    const Point3 center(2.0, -1.0, 0.25);
    const double r = 3.0;
    const PiecewiseCubic c = bezierCircleApproximation(center, r);
    ASSERT_EQ(c.pieceCount(), 4u);
    double worst = 0.0, lowest = 0.0;
    const int samples = 200000;
    for (int i = 0; i <= samples; ++i) {
        const double u = 4.0 * i / samples;
        const double e = glm::length(c.eval(u) - center) / r - 1.0;
        worst = std::max(worst, e);
        lowest = std::min(lowest, e);
    }
    std::printf("cubic Bezier circle: max relative radial error %.6e (closed form %.6e)\n", worst, expected);
    // Dense sampling finds the maximum to O(step^2).
    EXPECT_NEAR(worst, expected, 1e-10);
    EXPECT_GE(lowest, -4.0 * kEps);
    // The quarters join at the axis points, with matching tangents.
    for (std::size_t q = 0; q < 4; ++q) {
        const auto& a = c.pieces[q];
        const auto& b = c.pieces[(q + 1) % 4];
        EXPECT_LE(maxAbs(a.cp[3] - b.cp[0]), 1e-15);
        EXPECT_LE(maxAbs((a.cp[3] - a.cp[2]) - (b.cp[1] - b.cp[0])), 1e-15);
    }
    EXPECT_EQ(c.eval(0.0), center + Vec3(r, 0.0, 0.0));
    EXPECT_EQ(c.eval(1.0), center + Vec3(0.0, r, 0.0));
}

}  // namespace
}  // namespace swept::test
