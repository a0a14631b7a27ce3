// Fitting the paths of a profile's control points: the fit interpolates,
// converges at the fourth order, joins pieces at their breaks, and the
// surface it gives stays within the paths' deviation of the moved profile
// (the bound of surface/path_fit.h), for random rational profiles moved by
// random rigid motions.
#include <gtest/gtest.h>

#include <cmath>

#include "swept/surface/path_fit.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// A motion of the plane z = 0 through space: a turn about a tilted axis by
/// angle t, a lift along it and a drift (a rigid motion at every t).
struct Motion {
    Vec3 axis = glm::normalize(Vec3{1.0, 2.0, 3.0});
    double lift = 0.3;
    Vec3 drift{0.5, -0.2, 0.1};

    [[nodiscard]] Point3 operator()(const Point3& p, double t) const {
        const double c = std::cos(t), s = std::sin(t);
        const Point3 turned = c * p + s * glm::cross(axis, p) + (1.0 - c) * glm::dot(axis, p) * axis;
        return turned + (lift * t) * axis + std::sin(2.0 * t) * drift;
    }
};

/// The paths of the points under the motion, `steps` per piece on the
/// pieces [breaks[k], breaks[k+1]] of t.
PathSamples pathsOf(const std::vector<Point3>& points, const Motion& motion, const std::vector<double>& pieces,
                    std::size_t steps) {
    PathSamples s;
    s.paths = points.size();
    s.breaks.push_back(0);
    for (std::size_t k = 0; k + 1 < pieces.size(); ++k) {
        for (std::size_t j = k == 0 ? 0 : 1; j <= steps; ++j) {
            const double t = pieces[k] + (pieces[k + 1] - pieces[k]) * double(j) / double(steps);
            s.t.push_back(t);
            for (const Point3& p : points) s.points.push_back(motion(p, t));
        }
        s.breaks.push_back(s.t.size() - 1);
    }
    return s;
}

TEST(PathFit, InterpolatesEveryEveryThSampleAndConvergesAtTheFourthOrder) {
    const std::vector<Point3> points{{1, 0, 0}, {0, 2, 0}, {-1, 0.5, 0}};
    double previous = 0.0;
    for (const std::size_t steps : {32u, 64u, 128u, 256u}) {
        const PathSamples s = pathsOf(points, Motion{}, {0.0, 2.0, 5.0}, steps);
        const std::optional<PathFit> fit = fitPaths(s, 8);
        ASSERT_TRUE(fit.has_value());
        // Two pieces, cubic, joined with a knot of multiplicity 3.
        EXPECT_EQ(fit->knots.front(), 0.0);
        EXPECT_EQ(fit->knots.back(), 5.0);
        EXPECT_EQ(std::count(fit->knots.begin(), fit->knots.end(), 2.0), 3);
        const std::size_t count = fit->knots.size() - 4;
        EXPECT_EQ(fit->points.size(), count * points.size());
        EXPECT_EQ(count, 2 * (steps / 8 + 1) - 1);
        if (previous > 0.0) {
            // Halving the step divides the error by about 2^4.
            EXPECT_GT(previous / fit->deviation, 10.0) << steps;
            EXPECT_LT(previous / fit->deviation, 24.0) << steps;
        }
        previous = fit->deviation;
    }
    EXPECT_LT(previous, 1e-4);
}

TEST(PathFit, TheSurfaceIsWithinThePathsDeviationOfTheMovedProfile) {
    Rng rng(20261224);
    const Motion motion;
    for (int trial = 0; trial < 40; ++trial) {
        RandomSplineShape shape;
        shape.maxDegree = 5;
        Nurbs profile = randomNurbs(rng, trial % 2 == 0, shape);
        for (Point3& p : profile.points) p.z = 0.0;
        const PathSamples s = pathsOf(profile.points, motion, {0.0, 1.5, 3.0, 4.0}, 64);
        const std::optional<PathFit> fit = fitPaths(s, 8);
        ASSERT_TRUE(fit.has_value());
        const NurbsSurface surface = surfaceOfPaths(profile, *fit);
        ASSERT_EQ(validate(surface), SurfaceError{});
        EXPECT_EQ(surface.rational(), trial % 2 == 0);
        // At every sample, for any u: the moved profile point, within the
        // paths' deviation (a rigid motion moves the curve with its points).
        for (int k = 0; k < 200; ++k) {
            const std::size_t j = static_cast<std::size_t>(rng.uniform(0.0, double(s.t.size() - 1)));
            const Interval d = profile.domain();
            const double u = rng.uniform(d.lo, d.hi);
            const Point3 moved = motion(profile.eval(u), s.t[j]);
            EXPECT_LE(glm::length(surface.eval(u, s.t[j]) - moved), fit->deviation * (1 + 1e-9) + 1e-14)
                << "trial " << trial;
        }
        // At the interpolated samples, exactly (up to rounding).
        for (std::size_t j = 0; j < s.t.size(); j += 8) {
            const double u = profile.domain().lo;
            EXPECT_LE(glm::length(surface.eval(u, s.t[j]) - motion(profile.eval(u), s.t[j])), 1e-12);
        }
    }
}

TEST(PathFit, RejectsSamplesThatDoNotFit) {
    const std::vector<Point3> points{{1, 0, 0}, {0, 1, 0}};
    const PathSamples good = pathsOf(points, Motion{}, {0.0, 1.0}, 32);
    EXPECT_TRUE(fitPaths(good, 8).has_value());
    EXPECT_FALSE(fitPaths(good, 0).has_value());
    EXPECT_FALSE(fitPaths(good, 12).has_value());  // 32 steps are not whole steps of 12
    EXPECT_FALSE(fitPaths(good, 16).has_value());  // 2 steps: too few for a cubic
    PathSamples bad = good;
    bad.points[5].y = std::nan("");
    EXPECT_FALSE(fitPaths(bad, 8).has_value());
    bad = good;
    bad.breaks = {0, 10};
    EXPECT_FALSE(fitPaths(bad, 8).has_value());
    bad = good;
    bad.points.pop_back();
    EXPECT_FALSE(fitPaths(bad, 8).has_value());
}

TEST(PathFit, ReversedRunsTheSameCurveBackwards) {
    Rng rng(7);
    for (int trial = 0; trial < 20; ++trial) {
        const Nurbs c = randomNurbs(rng, true);
        const Nurbs r = reversed(c);
        ASSERT_EQ(validate(r), NurbsError{});
        const Interval d = c.domain();
        EXPECT_NEAR(r.domain().lo, d.lo, 1e-15 * std::abs(d.lo) + 1e-15);
        EXPECT_NEAR(r.domain().hi, d.hi, 1e-15 * std::abs(d.hi) + 1e-15);
        for (int k = 0; k <= 16; ++k) {
            const double u = d.lo + (d.hi - d.lo) * k / 16.0;
            EXPECT_LE(maxAbs(r.eval(d.lo + d.hi - u) - c.eval(u)), 1e-12) << trial;
        }
    }
}

TEST(PathFit, RuledBetweenJoinsTwoPlacementsOfTheProfile) {
    const Nurbs profile = quarterCircleNurbs();
    std::vector<Point3> from = profile.points, to = profile.points;
    for (Point3& p : to) p += Vec3{0.0, 0.0, 2.0};
    const NurbsSurface s = ruledBetween(profile, from, to);
    ASSERT_EQ(validate(s), SurfaceError{});
    for (const double u : {0.0, 0.3, 1.0}) {
        EXPECT_LE(maxAbs(s.eval(u, 0.0) - profile.eval(u)), 1e-15);
        EXPECT_LE(maxAbs(s.eval(u, 0.5) - (profile.eval(u) + Vec3{0.0, 0.0, 1.0})), 1e-15);
        EXPECT_LE(maxAbs(s.eval(u, 1.0) - (profile.eval(u) + Vec3{0.0, 0.0, 2.0})), 1e-15);
    }
}

}  // namespace
}  // namespace swept::test
