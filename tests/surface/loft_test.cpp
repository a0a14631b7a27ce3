// Lofted surfaces (surface/loft.h): a loft of translated copies of one curve
// is that extrusion; a loft passes through each of its sections (different
// degrees and knot vectors, unclamped and broken ones, rational ones, exact
// circles), open and closed; two sections make the ruled surface; a closed
// ring is periodic in v; and the refusals.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/circle_nurbs.h"
#include "swept/curve/knot_vector.h"
#include "swept/surface/loft.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

Span<const Nurbs> view(const std::vector<Nurbs>& x) { return {x.data(), x.size()}; }

/// C at the parameter u in [0, 1] of its domain mapped linearly (the loft's u).
Point3 evalNormalised(const Nurbs& c, double u) {
    const Interval d = c.domain();
    return c.eval(d.lo + u * (d.hi - d.lo));
}

/// A random u of [0, 1], sometimes an end.
double randomU(Rng& rng) {
    const int coin = rng.integer(0, 9);
    return coin == 0 ? 0.0 : coin == 1 ? 1.0 : rng.uniform(0.0, 1.0);
}

/// The curve with its weights w replaced by w^0.3 (log-uniform in [1/4, 4]
/// becomes [0.66, 1.5]): weights that differ between sections, by less than
/// would often make the interpolated weights dip to 0.
Nurbs milderWeights(Nurbs c) {
    for (double& w : c.weights) w = std::pow(w, 0.3);
    return c;
}

Nurbs translated(Nurbs c, const Vec3& offset) {
    for (Point3& p : c.points) p += offset;
    return c;
}

/// The largest |S(u, v_k) - C_k(u)| over random u, every section.
double sectionError(Rng& rng, const Loft& l, const std::vector<Nurbs>& sections) {
    double worst = 0.0;
    for (std::size_t k = 0; k < sections.size(); ++k)
        for (int s = 0; s < 20; ++s) {
            const double u = randomU(rng);
            worst = std::max(worst, glm::length(l.surface.eval(u, l.sectionV[k]) - evalNormalised(sections[k], u)));
        }
    return worst;
}

TEST(Loft, TranslatedCopiesMakeTheExtrusion) {
    Rng rng(10301);
    double worst = 0.0;
    for (int trial = 0; trial < 60; ++trial) {
        const Nurbs c = randomNurbs(rng, rng.integer(0, 1) == 1, {5, 6, false, 0.3});
        const Vec3 direction = rng.point(-2.0, 2.0), start = rng.point(-1.0, 1.0);
        const std::size_t count = static_cast<std::size_t>(rng.integer(2, 7));
        std::vector<double> s{0.0};
        while (s.size() < count) s.push_back(s.back() + rng.uniform(0.1, 1.0));
        std::vector<Nurbs> sections;
        for (const double sk : s) sections.push_back(translated(c, start + sk * direction));
        LoftParams params;
        params.degreeV = rng.integer(1, 5);
        const std::optional<Loft> l = loft(view(sections), params);
        ASSERT_TRUE(l);
        ASSERT_TRUE(validate(l->surface).ok());
        // Chord length: v_k = s_k / s_{K-1}, so line(v) = start + v s_{K-1} direction.
        for (int sample = 0; sample < 40; ++sample) {
            const double u = randomU(rng), v = randomU(rng);
            const Point3 expected = evalNormalised(c, u) + start + v * s.back() * direction;
            worst = std::max(worst, glm::length(l->surface.eval(u, v) - expected));
        }
    }
    EXPECT_LT(worst, 1e-12) << scientific(worst);
}

TEST(Loft, PassesThroughEverySection) {
    // Sections of degrees 1..5 on their own knots (clamped or not, repeated
    // knots, some with jumps), rational or not, made compatible.
    Rng rng(10302);
    double worst = 0.0;
    int refused = 0, lofts = 0;
    for (int trial = 0; trial < 120; ++trial) {
        const bool rational = rng.integer(0, 1) == 1;
        const std::size_t count = static_cast<std::size_t>(rng.integer(2, 6));
        std::vector<Nurbs> sections;
        for (std::size_t k = 0; k < count; ++k) {
            const RandomSplineShape shape{5, 5, rng.integer(0, 3) == 0, 0.3};
            sections.push_back(translated(milderWeights(randomNurbs(rng, rational, shape)),
                                          Vec3(0.0, 0.0, 2.0 * static_cast<double>(k))));
        }
        LoftParams params;
        params.degreeV = rng.integer(1, 4);
        params.closed = rng.integer(0, 2) == 0;
        params.parametrization = static_cast<Parametrization>(rng.integer(0, 2));
        const std::optional<Loft> l = loft(view(sections), params);
        if (!l) {
            // Only different weights may be refused (a weight <= 0 between them).
            EXPECT_TRUE(rational);
            ++refused;
            continue;
        }
        ++lofts;
        ASSERT_TRUE(validate(l->surface).ok());
        EXPECT_EQ(l->surface.rational(), rational);
        ASSERT_EQ(l->sectionV.size(), count);
        EXPECT_EQ(l->sectionV.front(), 0.0);
        if (!params.closed) {
            EXPECT_EQ(l->sectionV.back(), 1.0);
        }
        int p = 1;
        for (const Nurbs& c : sections) p = std::max(p, c.degree);
        EXPECT_EQ(l->surface.degreeU, p);
        EXPECT_EQ(l->surface.degreeV, std::min(params.degreeV, static_cast<int>(count) - 1));
        EXPECT_EQ(l->surface.domainU().lo, 0.0);
        EXPECT_EQ(l->surface.domainU().hi, 1.0);
        worst = std::max(worst, sectionError(rng, *l, sections));
    }
    EXPECT_LT(worst, 1e-12) << scientific(worst);
    EXPECT_GT(lofts, 4 * refused) << lofts << " lofts, " << refused << " refused";
}

TEST(Loft, PassesThroughExactCircles) {
    // Circles of different radii and centres (rational, equal weights at
    // corresponding points), and in every other trial a polynomial curve after them.
    Rng rng(10303);
    double worst = 0.0, radial = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<Nurbs> sections;
        std::vector<std::pair<Point3, double>> circles;
        for (int k = 0; k < 4; ++k) {
            const Point3 center = rng.point(-0.5, 0.5) + Vec3(0.0, 0.0, 1.5 * k);
            const double r = rng.uniform(0.5, 2.0);
            sections.push_back(nurbsCircle(center, r));
            circles.push_back({center, r});
        }
        if (trial % 2 == 1) {
            // A polynomial section among them (weights 1 against the circles' 1 and √2/2).
            sections.push_back(translated(randomNurbs(rng, false, {4, 4, false, 0.3}), {0.0, 0.0, 6.0}));
        }
        for (const bool closed : {false, true}) {
            LoftParams params;
            params.closed = closed;
            const std::optional<Loft> l = loft(view(sections), params);
            ASSERT_TRUE(l);
            worst = std::max(worst, sectionError(rng, *l, sections));
            // Each circle row is still exactly round.
            for (std::size_t k = 0; k < circles.size(); ++k)
                for (int s = 0; s < 20; ++s) {
                    const Point3 x = l->surface.eval(rng.uniform(0.0, 1.0), l->sectionV[k]);
                    const Vec3 d = x - circles[k].first;
                    radial = std::max(radial, std::abs(std::hypot(d.x, d.y) - circles[k].second) + std::abs(d.z));
                }
        }
    }
    EXPECT_LT(worst, 1e-12) << scientific(worst);
    EXPECT_LT(radial, 1e-12) << scientific(radial);
}

TEST(Loft, PassesThroughASectionThatJumps) {
    // A quadratic with a knot of multiplicity 3 at 1/2 (two pieces that do
    // not meet) beside a cubic on other knots and an unclamped quartic: the
    // others get that knot p + 1 = 4 times after elevation to degree 4.
    Rng rng(10306);
    const Nurbs jump{2,
                     {0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1},
                     {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 2, 0.5}, {3, 3, 0.5}, {4, 2, 0.5}},
                     {1, 1, 1, 1, 1, 1}};
    const Nurbs smooth{
        3, {-1, -1, -1, -1, 0.3, 2, 2, 2, 2}, {{0, 0, 1}, {1, 2, 1}, {2, 1, 1}, {3, 0, 1}, {4, 1, 1}}, {1, 1, 1, 1, 1}};
    Nurbs unclamped = randomNurbs(rng, false, {4, 4, false, 0.0});
    while (unclamped.degree != 4 || unclamped.knots[0] == unclamped.knots[4])
        unclamped = randomNurbs(rng, false, {4, 4, false, 0.0});
    const std::vector<Nurbs> sections{jump, smooth, translated(unclamped, {0.0, 0.0, 2.0})};
    for (const bool closed : {false, true}) {
        LoftParams params;
        params.closed = closed;
        const std::optional<Loft> l = loft(view(sections), params);
        ASSERT_TRUE(l);
        EXPECT_EQ(l->surface.degreeU, 4);
        EXPECT_EQ(knotMultiplicity(Span<const double>(l->surface.knotsU.data(), l->surface.knotsU.size()), 0.5), 5u);
        const double worst = sectionError(rng, *l, sections);
        EXPECT_LT(worst, 1e-12) << scientific(worst);
    }
}

TEST(Loft, TwoSectionsMakeTheRuledSurface) {
    Rng rng(10304);
    double worst = 0.0;
    for (int trial = 0; trial < 40; ++trial) {
        std::vector<Nurbs> sections{randomNurbs(rng, false, {4, 5, false, 0.3}),
                                    translated(randomNurbs(rng, false, {4, 5, false, 0.3}), {0.0, 0.0, 1.0})};
        LoftParams params;
        params.degreeV = rng.integer(1, 5);  // capped at 1
        const std::optional<Loft> l = loft(view(sections), params);
        ASSERT_TRUE(l);
        EXPECT_EQ(l->surface.degreeV, 1);
        EXPECT_FALSE(l->surface.rational());
        for (int s = 0; s < 40; ++s) {
            const double u = randomU(rng), v = randomU(rng);
            const Point3 expected = (1.0 - v) * evalNormalised(sections[0], u) + v * evalNormalised(sections[1], u);
            worst = std::max(worst, glm::length(l->surface.eval(u, v) - expected));
        }
    }
    EXPECT_LT(worst, 1e-12) << scientific(worst);
}

TEST(Loft, ClosedRingIsPeriodicInV) {
    // Sections around the z axis (circles in the planes through it, and
    // random curves), q = 1..4: position and both first partials agree at the
    // two ends of the v domain.
    Rng rng(10305);
    double position = 0.0, derivative = 0.0;
    for (int trial = 0; trial < 40; ++trial) {
        const int count = rng.integer(3, 8);
        std::vector<Nurbs> sections;
        const bool circles = trial % 2 == 0;
        for (int k = 0; k < count; ++k) {
            const double angle = 2.0 * kPi * (k + rng.uniform(-0.2, 0.2)) / count;
            const Vec3 x(std::cos(angle), std::sin(angle), 0.0), z(0.0, 0.0, 1.0);
            if (circles) {
                sections.push_back(*nurbsArc(Point3(3.0 * x), rng.uniform(0.5, 1.0), 0.0, 2.0 * kPi, x, z));
            } else {
                Nurbs c = randomNurbs(rng, false, {4, 4, false, 0.3});
                for (Point3& p : c.points) p = 3.0 * x + p.x * x + p.y * z;
                sections.push_back(c);
            }
        }
        LoftParams params;
        params.closed = true;
        params.degreeV = rng.integer(1, 4);
        params.parametrization = static_cast<Parametrization>(rng.integer(0, 2));
        const std::optional<Loft> l = loft(view(sections), params);
        ASSERT_TRUE(l);
        const Interval dv = l->surface.domainV();
        EXPECT_NEAR(dv.hi - dv.lo, 1.0, 1e-15);
        for (int s = 0; s < 20; ++s) {
            const double u = randomU(rng);
            const SurfacePartials a = partialDerivatives(l->surface, u, dv.lo, 1);
            const SurfacePartials b = partialDerivatives(l->surface, u, dv.hi, 1);
            position = std::max(position, glm::length(a(0, 0) - b(0, 0)));
            if (l->surface.degreeV >= 2) {
                const double scale = 1.0 + glm::length(a(0, 1)) + glm::length(a(1, 0));
                derivative =
                    std::max(derivative, (glm::length(a(0, 1) - b(0, 1)) + glm::length(a(1, 0) - b(1, 0))) / scale);
            }
        }
        EXPECT_LT(sectionError(rng, *l, sections), 1e-12);
    }
    EXPECT_LT(position, 1e-12) << scientific(position);
    EXPECT_LT(derivative, 1e-12) << scientific(derivative);
}

TEST(Loft, WeightsThatCannotStayPositiveAreRefused) {
    // One control point's weight 100, 1, 1, 100 across four uniformly spaced
    // sections: the cubic through them is -11.375 at v = 1/2.
    const auto section = [](double w, double z) {
        return Nurbs{2, {0, 0, 0, 1, 1, 1}, {{0, 0, z}, {1, 1, z}, {2, 0, z}}, {1.0, w, 1.0}};
    };
    const std::vector<Nurbs> sections{section(100.0, 0.0), section(1.0, 1.0), section(1.0, 2.0), section(100.0, 3.0)};
    LoftParams params;
    params.parametrization = Parametrization::Uniform;
    EXPECT_FALSE(loft(view(sections), params));
    // Milder differences stay positive.
    const std::vector<Nurbs> mild{section(2.0, 0.0), section(1.0, 1.0), section(1.0, 2.0), section(2.0, 3.0)};
    const std::optional<Loft> l = loft(view(mild), params);
    ASSERT_TRUE(l);
    EXPECT_TRUE(l->surface.rational());
    EXPECT_TRUE(validate(l->surface).ok());
}

TEST(Loft, RefusesBadInput) {
    const Nurbs c = nurbsCircle({0, 0, 0}, 1.0);
    const Nurbs d = translated(c, {0.0, 0.0, 1.0});
    LoftParams params;
    EXPECT_FALSE(loft(view(std::vector<Nurbs>{}), params));
    EXPECT_FALSE(loft(view(std::vector<Nurbs>{c}), params));
    EXPECT_TRUE(loft(view(std::vector<Nurbs>{c, d}), params));
    params.degreeV = 0;
    EXPECT_FALSE(loft(view(std::vector<Nurbs>{c, d}), params));
    params.degreeV = 3;
    Nurbs bad = d;
    bad.points[2].x = std::nan("");
    EXPECT_FALSE(loft(view(std::vector<Nurbs>{c, bad}), params));
    bad = d;
    bad.points[2].y = HUGE_VAL;
    EXPECT_FALSE(loft(view(std::vector<Nurbs>{c, bad}), params));
    bad = d;
    bad.weights[1] = -1.0;
    EXPECT_FALSE(loft(view(std::vector<Nurbs>{c, bad}), params));
    // Two equal consecutive sections: a zero v step (not with Uniform).
    EXPECT_FALSE(loft(view(std::vector<Nurbs>{c, c, d}), params));
    params.parametrization = Parametrization::Centripetal;
    EXPECT_FALSE(loft(view(std::vector<Nurbs>{c, c, d}), params));
    params.parametrization = Parametrization::Uniform;
    EXPECT_TRUE(loft(view(std::vector<Nurbs>{c, c, d}), params));
    EXPECT_FALSE(loftSections(view(std::vector<Nurbs>{c}), params));
    EXPECT_TRUE(loftSections(view(std::vector<Nurbs>{c, d}), params));
}

}  // namespace
}  // namespace swept::test
