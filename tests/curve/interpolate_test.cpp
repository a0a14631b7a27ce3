// Global B-spline interpolation (curve/interpolate.h): the curve passes
// through its points at its parameters, open and closed, for degrees 1..5
// and every parametrization; the closed curve is C^{p-1} across its seam;
// polynomials of degree <= p are reproduced; The NURBS Book's Example 9.1;
// and the refusals.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/interpolate.h"
#include "swept/curve/knot_vector.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr Parametrization kParametrizations[] = {Parametrization::Uniform, Parametrization::ChordLength,
                                                 Parametrization::Centripetal};

std::vector<Point3> randomPoints(Rng& rng, std::size_t count) {
    std::vector<Point3> q;
    for (std::size_t k = 0; k < count; ++k) q.push_back(rng.point(-1.0, 1.0));
    return q;
}

Span<const double> view(const std::vector<double>& x) { return {x.data(), x.size()}; }
Span<const Point3> view(const std::vector<Point3>& x) { return {x.data(), x.size()}; }

TEST(Interpolate, ExampleNineOneOfTheNurbsBook) {
    // Q = (0,0), (3,4), (-1,4), (-4,0), (-4,-3): chords 5, 4, 5, 3 of 17.
    const std::vector<Point3> q{{0, 0, 0}, {3, 4, 0}, {-1, 4, 0}, {-4, 0, 0}, {-4, -3, 0}};
    const auto t = interpolationParameters(view(q), Parametrization::ChordLength);
    ASSERT_TRUE(t);
    const std::vector<double> expected{0.0, 5.0 / 17, 9.0 / 17, 14.0 / 17, 1.0};
    for (std::size_t k = 0; k < q.size(); ++k) EXPECT_NEAR((*t)[k], expected[k], 1e-15);
    const std::vector<double> U = averagedKnots(view(*t), 3);
    ASSERT_EQ(U.size(), 9u);
    EXPECT_NEAR(U[4], 28.0 / 51, 1e-15);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(U[static_cast<std::size_t>(i)], 0.0);
        EXPECT_EQ(U[static_cast<std::size_t>(5 + i)], 1.0);
    }
    const auto c = interpolateBSpline(view(q), 3);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->knots, U);
    for (std::size_t k = 0; k < q.size(); ++k) EXPECT_LT(glm::length(c->eval((*t)[k]) - q[k]), 1e-13);
}

TEST(Interpolate, OpenCurvePassesThroughItsPoints) {
    Rng rng(9201);
    double worst = 0.0;
    for (int p = 1; p <= 5; ++p)
        for (const Parametrization param : kParametrizations)
            for (int trial = 0; trial < 20; ++trial) {
                const std::vector<Point3> q = randomPoints(rng, static_cast<std::size_t>(rng.integer(p + 1, p + 40)));
                const auto t = interpolationParameters(view(q), param);
                const auto c = interpolateBSpline(view(q), p, param);
                ASSERT_TRUE(t && c);
                ASSERT_EQ(validate(*c), BSplineError::None);
                EXPECT_EQ(c->degree, p);
                EXPECT_EQ(c->domain().lo, 0.0);
                EXPECT_EQ(c->domain().hi, 1.0);
                EXPECT_EQ(c->points.size(), q.size());
                for (std::size_t k = 0; k < q.size(); ++k)
                    worst = std::max(worst, glm::length(c->eval((*t)[k]) - q[k]));
            }
    EXPECT_LT(worst, 1e-12) << scientific(worst);
}

TEST(Interpolate, GivenParametersAreWhereThePointsAre) {
    Rng rng(9202);
    double worst = 0.0;
    for (int p = 1; p <= 5; ++p)
        for (int trial = 0; trial < 30; ++trial) {
            const std::size_t count = static_cast<std::size_t>(rng.integer(p + 1, p + 25));
            std::vector<double> t{rng.uniform(-5.0, 5.0)};
            while (t.size() < count) t.push_back(t.back() + rng.uniform(0.05, 2.0));
            const std::vector<Point3> q = randomPoints(rng, count);
            const auto c = interpolateBSpline(view(q), view(t), p);
            ASSERT_TRUE(c);
            EXPECT_EQ(c->domain().lo, t.front());
            EXPECT_EQ(c->domain().hi, t.back());
            for (std::size_t k = 0; k < count; ++k) worst = std::max(worst, glm::length(c->eval(t[k]) - q[k]));
        }
    EXPECT_LT(worst, 1e-12) << scientific(worst);
}

TEST(Interpolate, ReproducesPolynomialsOfItsDegree) {
    // Points on a polynomial curve of degree <= p: the interpolant is it.
    Rng rng(9203);
    double worst = 0.0;
    for (int p = 1; p <= 5; ++p)
        for (int trial = 0; trial < 10; ++trial) {
            std::vector<Vec3> coefficients;
            for (int i = 0; i <= p; ++i) coefficients.push_back(rng.point(-1.0, 1.0));
            const auto poly = [&](double u) {
                Vec3 sum(0.0);
                for (int i = p; i >= 0; --i) sum = sum * u + coefficients[static_cast<std::size_t>(i)];
                return sum;
            };
            const std::size_t count = static_cast<std::size_t>(rng.integer(p + 1, p + 15));
            std::vector<Point3> q(count);
            const auto t = interpolationParameters(view(randomPoints(rng, count)), Parametrization::Centripetal);
            ASSERT_TRUE(t);
            for (std::size_t k = 0; k < count; ++k) q[k] = poly((*t)[k]);
            const auto c = interpolateBSpline(view(q), view(*t), p);
            ASSERT_TRUE(c);
            for (int s = 0; s < 50; ++s) {
                const double u = rng.uniform(0.0, 1.0);
                worst = std::max(worst, glm::length(c->eval(u) - poly(u)));
            }
        }
    EXPECT_LT(worst, 1e-11) << scientific(worst);
}

TEST(Interpolate, ClosedCurvePassesThroughItsPoints) {
    Rng rng(9204);
    double worst = 0.0;
    for (int p = 1; p <= 5; ++p)
        for (const Parametrization param : kParametrizations)
            for (int trial = 0; trial < 20; ++trial) {
                // Small rings take the dense solve, larger ones the banded one.
                const std::vector<Point3> q = randomPoints(rng, static_cast<std::size_t>(rng.integer(p + 1, p + 40)));
                const auto t = closedInterpolationParameters(view(q), param);
                const auto c = interpolateClosedBSpline(view(q), p, param);
                ASSERT_TRUE(t && c) << "p " << p << " count " << q.size();
                ASSERT_EQ(validate(*c), BSplineError::None);
                EXPECT_EQ(c->points.size(), q.size() + static_cast<std::size_t>(p));
                const Interval d = c->domain();
                EXPECT_NEAR(d.hi - d.lo, 1.0, 1e-15);
                if (p % 2 == 1) {
                    EXPECT_EQ(d.lo, 0.0);
                }
                for (std::size_t k = 0; k < q.size(); ++k) {
                    EXPECT_GE((*t)[k], d.lo);
                    EXPECT_LT((*t)[k], d.hi);
                    worst = std::max(worst, glm::length(c->eval((*t)[k]) - q[k]));
                }
                // The wrapped polygon: the last p points repeat the first p.
                for (std::size_t i = 0; i < static_cast<std::size_t>(p); ++i)
                    EXPECT_EQ(c->points[q.size() + i], c->points[i]);
            }
    EXPECT_LT(worst, 1e-12) << scientific(worst);
}

TEST(Interpolate, ClosedCurveIsSmoothAcrossItsSeam) {
    // Derivatives 0..p-1 at the end of the period equal those at its start
    // (each from its own span), and a central difference straddling the seam
    // (the curve continued periodically) agrees with C' there.
    Rng rng(9205);
    for (int p = 1; p <= 5; ++p)
        for (const Parametrization param : kParametrizations)
            for (int trial = 0; trial < 10; ++trial) {
                const std::vector<Point3> q = randomPoints(rng, static_cast<std::size_t>(rng.integer(p + 1, p + 20)));
                const auto c = interpolateClosedBSpline(view(q), p, param);
                ASSERT_TRUE(c);
                const Interval d = c->domain();
                const std::vector<Vec3> start = derivativesAt(*c, d.lo, p - 1);
                const std::vector<Vec3> end = derivativesAt(*c, d.hi, p - 1);
                for (int k = 0; k < p; ++k) {
                    const std::size_t i = static_cast<std::size_t>(k);
                    const double scale = 1.0 + glm::length(start[i]);
                    EXPECT_LT(glm::length(start[i] - end[i]), 1e-10 * scale) << "p " << p << " order " << k;
                }
                if (p >= 2) {
                    const double h = 1e-6 * (d.hi - d.lo);
                    const Vec3 central = (c->eval(d.lo + h) - c->eval(d.hi - h)) / (2.0 * h);
                    const Vec3 exact = c->derivative(d.lo);
                    // The error of the difference: h |C''| where C'' jumps (p = 2), else
                    // h² |C'''| / 6, plus rounding.
                    const double curvature =
                        glm::length(c->secondDerivative(d.lo)) + glm::length(c->secondDerivative(d.hi));
                    EXPECT_LT(glm::length(central - exact), h * curvature + 1e-6 * (1.0 + glm::length(exact)));
                }
            }
}

TEST(Interpolate, ClosedValuesInFourDimensionsMatchEachCoordinate) {
    // One solve of rows in R^4 equals the 3-d solve on the first three numbers.
    Rng rng(9206);
    for (int p = 1; p <= 5; ++p) {
        const std::vector<Point3> q = randomPoints(rng, static_cast<std::size_t>(p + 12));
        const auto t = closedInterpolationParameters(view(q), Parametrization::ChordLength);
        ASSERT_TRUE(t);
        std::vector<double> values;
        for (const Point3& x : q) values.insert(values.end(), {x.x, x.y, x.z, 1.0 + x.x * x.x});
        const auto s = interpolateClosedValues(view(values), 4, view(*t), p);
        const auto c = interpolateClosedBSpline(view(q), view(*t), p);
        ASSERT_TRUE(s && c);
        ASSERT_EQ(s->count(), c->points.size());
        for (std::size_t i = 0; i < s->count(); ++i)
            EXPECT_LT(
                glm::length(Point3(s->controls[4 * i], s->controls[4 * i + 1], s->controls[4 * i + 2]) - c->points[i]),
                1e-13);
    }
}

TEST(Interpolate, RefusesBadInput) {
    const std::vector<Point3> q{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    EXPECT_FALSE(interpolateBSpline(view(q), 0));
    EXPECT_FALSE(interpolateBSpline(view(q), 4));  // p must be < count
    EXPECT_TRUE(interpolateBSpline(view(q), 3));
    EXPECT_FALSE(interpolateBSpline(view(std::vector<Point3>{{0, 0, 0}}), 1));
    EXPECT_FALSE(interpolateClosedBSpline(view(q), 4));
    EXPECT_TRUE(interpolateClosedBSpline(view(q), 3));
    // Equal consecutive points: a zero parameter step.
    std::vector<Point3> repeated = q;
    repeated[2] = repeated[1];
    EXPECT_FALSE(interpolateBSpline(view(repeated), 2, Parametrization::ChordLength));
    EXPECT_FALSE(interpolateBSpline(view(repeated), 2, Parametrization::Centripetal));
    EXPECT_FALSE(interpolateClosedBSpline(view(repeated), 2, Parametrization::ChordLength));
    // A ring whose last point is its first: the closing chord is 0.
    std::vector<Point3> closedTwice = q;
    closedTwice.push_back(q.front());
    EXPECT_FALSE(interpolateClosedBSpline(view(closedTwice), 3, Parametrization::Centripetal));
    // Not finite.
    std::vector<Point3> nan = q;
    nan[1].y = std::nan("");
    EXPECT_FALSE(interpolateBSpline(view(nan), 2, Parametrization::Uniform));
    EXPECT_FALSE(interpolateClosedBSpline(view(nan), 2, Parametrization::Uniform));
    std::vector<Point3> inf = q;
    inf[3].x = HUGE_VAL;
    EXPECT_FALSE(interpolateBSpline(view(inf), 2, Parametrization::ChordLength));
    // Parameters that do not increase, or are too few.
    EXPECT_FALSE(interpolateBSpline(view(q), view(std::vector<double>{0, 1, 1, 2}), 2));
    EXPECT_FALSE(interpolateBSpline(view(q), view(std::vector<double>{0, 2, 1, 3}), 2));
    EXPECT_FALSE(interpolateBSpline(view(q), view(std::vector<double>{0, 1, 2}), 2));
    EXPECT_FALSE(interpolateClosedBSpline(view(q), view(std::vector<double>{0, 1, 2, 3}), 2));
    EXPECT_TRUE(interpolateClosedBSpline(view(q), view(std::vector<double>{0, 1, 2, 3, 4}), 2));
    EXPECT_FALSE(parametersFromDistances(view(std::vector<double>{}), Parametrization::Uniform));
    EXPECT_FALSE(parametersFromDistances(view(std::vector<double>{1.0, -1.0}), Parametrization::Uniform));
    // Uniform parameters ignore the distances, so equal points are allowed.
    EXPECT_TRUE(interpolateBSpline(view(repeated), 2, Parametrization::Uniform));
}

}  // namespace
}  // namespace swept::test
