// B-spline and NURBS surfaces (surface/nurbs_surface.h): validation, partial
// derivatives against central differences, the surface against its
// isoparametric curves, and knot insertion, degree elevation and Bézier
// decomposition leaving the surface as it was.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "patch_test_helpers.h"
#include "swept/curve/knot_vector.h"
#include "swept/curve/nurbs.h"
#include "swept/surface/nurbs_surface.h"
#include "test_support.h"

namespace swept::test {
namespace {

Span<const double> knotsOf(const std::vector<double>& U) { return {U.data(), U.size()}; }

/// A random (u, v) of the surface's domain, sometimes a corner or a knot.
std::pair<double, double> randomParameter(Rng& rng, const NurbsSurface& s) {
    const Interval du = s.domainU(), dv = s.domainV();
    const auto pick = [&rng](const Interval& d, int p, const std::vector<double>& U) {
        const int coin = rng.integer(0, 9);
        if (coin == 0) return d.lo;
        if (coin == 1) return d.hi;
        if (coin == 2) {
            const std::vector<double> b = domainBreakpoints(p, knotsOf(U));
            return b[static_cast<std::size_t>(rng.integer(0, static_cast<int>(b.size()) - 1))];
        }
        return rng.uniform(d.lo, d.hi);
    };
    return {pick(du, s.degreeU, s.knotsU), pick(dv, s.degreeV, s.knotsV)};
}

TEST(NurbsSurface, ValidationNamesTheProblem) {
    NurbsSurface s{2, 1, {0, 0, 0, 1, 1, 1}, {0, 0, 1, 1}, std::vector<Point3>(6, Point3(0.0)), {}};
    EXPECT_TRUE(validate(s).ok());
    EXPECT_EQ(s.countU(), 3u);
    EXPECT_EQ(s.countV(), 2u);
    {
        NurbsSurface bad = s;
        bad.points.pop_back();
        EXPECT_TRUE(validate(bad).pointCount);
    }
    {
        NurbsSurface bad = s;
        bad.knotsU = {0, 0, 0, 2, 1, 1, 1};  // 4 points in u now, and decreasing
        EXPECT_EQ(validate(bad).u, BSplineError::DecreasingKnots);
    }
    {
        NurbsSurface bad = s;
        bad.degreeV = 0;
        EXPECT_EQ(validate(bad).v, BSplineError::BadDegree);
    }
    {
        NurbsSurface bad = s;
        bad.knotsV = {0, 0.5, 0.5, 1};  // the domain [V_1, V_2] is one point
        EXPECT_EQ(validate(bad).v, BSplineError::EmptyDomain);
    }
    {
        NurbsSurface bad = s;
        bad.weights.assign(6, 1.0);
        EXPECT_TRUE(validate(bad).ok());
        bad.weights[2] = -1.0;
        EXPECT_EQ(validate(bad).weights, WeightError::BadWeight);
        bad.weights[2] = std::nan("");
        EXPECT_EQ(validate(bad).weights, WeightError::BadWeight);
        bad.weights.pop_back();
        EXPECT_EQ(validate(bad).weights, WeightError::WrongWeightCount);
    }

    EXPECT_TRUE(bsplineSurface(2, 1, s.knotsU, s.knotsV, s.points).has_value());
    EXPECT_FALSE(bsplineSurface(2, 1, s.knotsU, s.knotsV, {Point3(0.0)}).has_value());
    EXPECT_TRUE(nurbsSurface(2, 1, s.knotsU, s.knotsV, s.points, std::vector<double>(6, 2.0)).has_value());
    EXPECT_FALSE(nurbsSurface(2, 1, s.knotsU, s.knotsV, s.points, {}).has_value());
    EXPECT_FALSE(nurbsSurface(2, 1, s.knotsU, s.knotsV, s.points, std::vector<double>(6, INFINITY)).has_value());
}

TEST(NurbsSurface, RowsAndColumnsAreTheIsoparametricCurves) {
    // S(u, v) for fixed u is the curve in v whose control points are the
    // u-curves of the columns evaluated at u: the tensor product, checked
    // through the curve layer.
    Rng rng(1201);
    for (int trial = 0; trial < 300; ++trial) {
        const bool rational = trial % 2 == 1;
        const NurbsSurface s = randomSurface(rng, rational);
        ASSERT_TRUE(validate(s).ok());
        const auto [u, v] = randomParameter(rng, s);
        Nurbs across{s.degreeV, s.knotsV, {}, {}};
        for (std::size_t j = 0; j < s.countV(); ++j) {
            Nurbs column{s.degreeU, s.knotsU, {}, {}};
            for (std::size_t i = 0; i < s.countU(); ++i) {
                column.points.push_back(s.point(i, j));
                column.weights.push_back(rational ? s.weights[i * s.countV() + j] : 1.0);
            }
            const HomogeneousPoint h = evalHomogeneous(column, u);
            across.points.push_back(Point3(h) / h.w);
            across.weights.push_back(h.w);
        }
        EXPECT_LE(maxAbs(s.eval(u, v) - across.eval(v)), 1e-13 * scaleOf(s));
    }
}

TEST(NurbsSurface, PartialsAgreeWithCentralDifferences) {
    Rng rng(1202);
    double worst[2] = {0.0, 0.0};
    const double h = 2e-6;
    for (int trial = 0; trial < 600; ++trial) {
        const bool rational = trial % 2 == 1;
        const NurbsSurface s = randomSurface(rng, rational);
        for (int k = 0; k < 3; ++k) {
            const double u = awayFromKnots(rng, s.degreeU, s.knotsU, 2.0 * h);
            const double v = awayFromKnots(rng, s.degreeV, s.knotsV, 2.0 * h);
            const SurfacePartials d = partialDerivatives(s, u, v, 4);
            const SurfacePartials up = partialDerivatives(s, u + h, v, 4), um = partialDerivatives(s, u - h, v, 4);
            const SurfacePartials vp = partialDerivatives(s, u, v + h, 4), vm = partialDerivatives(s, u, v - h, 4);
            const std::vector<double> scale = orderScales(d);
            EXPECT_LE(maxAbs(d(0, 0) - s.eval(u, v)), 1e-14 * scaleOf(s));
            for (int a = 0; a <= 4; ++a)
                for (int b = 0; a + b <= 4; ++b) {
                    if (a + b == 0) continue;
                    const Vec3 fd =
                        a > 0 ? (up(a - 1, b) - um(a - 1, b)) / (2.0 * h) : (vp(a, b - 1) - vm(a, b - 1)) / (2.0 * h);
                    const double rel = maxAbs(d(a, b) - fd) / scale[static_cast<std::size_t>(a + b)];
                    worst[rational] = std::max(worst[rational], rel);
                    EXPECT_LE(rel, 1e-6) << "S_" << a << b << ", degrees " << s.degreeU << " x " << s.degreeV;
                }
        }
    }
    std::printf("Surface partials (orders 1-4) against central differences: B-spline %.3g, NURBS %.3g\n", worst[0],
                worst[1]);
}

/// The largest |S(u, v) - T(u, v)| over `count` random parameters of S's
/// domain and its corners, relative to the size of S's net.
double maxSurfaceDistance(Rng& rng, const NurbsSurface& s, const NurbsSurface& t, int count) {
    double m = 0.0;
    for (int k = 0; k < count; ++k) {
        const auto [u, v] = randomParameter(rng, s);
        m = std::max(m, maxAbs(s.eval(u, v) - t.eval(u, v)));
    }
    return m / scaleOf(s);
}

TEST(NurbsSurface, KnotInsertionKeepsTheSurface) {
    Rng rng(1203);
    double worst = 0.0;
    int inserted = 0;
    for (int trial = 0; trial < 600; ++trial) {
        const NurbsSurface s = randomSurface(rng, trial % 2 == 1);
        const SurfaceDirection dir = trial % 4 < 2 ? SurfaceDirection::U : SurfaceDirection::V;
        const bool alongU = dir == SurfaceDirection::U;
        const int p = alongU ? s.degreeU : s.degreeV;
        const std::vector<double>& U = alongU ? s.knotsU : s.knotsV;
        const Interval d = alongU ? s.domainU() : s.domainV();
        // A new knot, or an existing one up to full multiplicity.
        double t = rng.uniform(d.lo, d.hi);
        if (rng.integer(0, 2) == 0) {
            const std::vector<double> b = domainBreakpoints(p, knotsOf(U));
            t = b[static_cast<std::size_t>(rng.integer(0, static_cast<int>(b.size()) - 1))];
        }
        const int room = p - static_cast<int>(knotMultiplicity(knotsOf(U), t));
        if (room < 1) {
            EXPECT_FALSE(insertKnot(s, dir, t, 1).has_value());
            continue;
        }
        const int r = rng.integer(1, room);
        const std::optional<NurbsSurface> q = insertKnot(s, dir, t, r);
        ASSERT_TRUE(q.has_value());
        ASSERT_TRUE(validate(*q).ok());
        EXPECT_EQ((alongU ? q->countU() : q->countV()),
                  (alongU ? s.countU() : s.countV()) + static_cast<std::size_t>(r));
        EXPECT_EQ((alongU ? q->countV() : q->countU()), (alongU ? s.countV() : s.countU()));
        const double dist = maxSurfaceDistance(rng, s, *q, 20);
        worst = std::max(worst, dist);
        EXPECT_LE(dist, 1e-12);
        EXPECT_FALSE(insertKnot(s, dir, t, room + 1).has_value());
        ++inserted;
    }
    EXPECT_GT(inserted, 300);
    std::printf("Surface knot insertion: %d surfaces, max relative change %.3g\n", inserted, worst);
}

TEST(NurbsSurface, DegreeElevationKeepsTheSurface) {
    Rng rng(1204);
    double worst = 0.0;
    RandomSplineShape shape;
    shape.maxDegree = 5;
    for (int trial = 0; trial < 300; ++trial) {
        const NurbsSurface s = randomSurface(rng, trial % 2 == 1, shape);
        const SurfaceDirection dir = trial % 4 < 2 ? SurfaceDirection::U : SurfaceDirection::V;
        const int t = rng.integer(1, 2);
        const std::optional<NurbsSurface> e = elevateDegree(s, dir, t);
        ASSERT_TRUE(e.has_value());
        ASSERT_TRUE(validate(*e).ok());
        EXPECT_EQ(e->degreeU, s.degreeU + (dir == SurfaceDirection::U ? t : 0));
        EXPECT_EQ(e->degreeV, s.degreeV + (dir == SurfaceDirection::V ? t : 0));
        const double dist = maxSurfaceDistance(rng, s, *e, 20);
        worst = std::max(worst, dist);
        EXPECT_LE(dist, 1e-12) << "degrees " << s.degreeU << " x " << s.degreeV;
    }
    std::printf("Surface degree elevation: max relative change %.3g\n", worst);
    const NurbsSurface s = randomSurface(rng, false);
    EXPECT_FALSE(elevateDegree(s, SurfaceDirection::U, -1).has_value());
    EXPECT_FALSE(elevateDegree(s, SurfaceDirection::V, kMaxBSplineDegree).has_value());
}

/// Where parameter t falls among the breakpoints b: the piece k with
/// b_k <= t < b_{k+1} (the last piece at the end) and t in its [0, 1].
std::pair<std::size_t, double> locate(const std::vector<double>& b, double t) {
    std::size_t k = 0;
    while (k + 2 < b.size() && t >= b[k + 1]) ++k;
    return {k, (t - b[k]) / (b[k + 1] - b[k])};
}

TEST(NurbsSurface, BezierPatchesReproduceTheSurface) {
    Rng rng(1205);
    double worst = 0.0;
    for (int trial = 0; trial < 300; ++trial) {
        const NurbsSurface s = randomSurface(rng, trial % 2 == 1);
        const std::vector<double> bu = domainBreakpoints(s.degreeU, knotsOf(s.knotsU));
        const std::vector<double> bv = domainBreakpoints(s.degreeV, knotsOf(s.knotsV));
        const std::vector<BezierPatch> patches = decomposeToBezierPatches(s);
        ASSERT_EQ(patches.size(), (bu.size() - 1) * (bv.size() - 1));
        const std::vector<NurbsSurface> stripsU = decomposeToBezier(s, SurfaceDirection::U);
        const std::vector<NurbsSurface> stripsV = decomposeToBezier(s, SurfaceDirection::V);
        ASSERT_EQ(stripsU.size(), bu.size() - 1);
        ASSERT_EQ(stripsV.size(), bv.size() - 1);
        for (int k = 0; k < 20; ++k) {
            const auto [u, v] = randomParameter(rng, s);
            const auto [a, su] = locate(bu, u);
            const auto [b, sv] = locate(bv, v);
            const BezierPatch& patch = patches[a * (bv.size() - 1) + b];
            ASSERT_TRUE(validate(patch).ok());
            const Point3 x = s.eval(u, v);
            const double diffs[] = {maxAbs(patch.eval(su, sv) - x), maxAbs(stripsU[a].eval(su, v) - x),
                                    maxAbs(stripsV[b].eval(u, sv) - x)};
            for (const double diff : diffs) {
                worst = std::max(worst, diff / scaleOf(s));
                EXPECT_LE(diff, 1e-12 * scaleOf(s));
            }
        }
    }
    std::printf("Surface Bezier decomposition: max relative difference %.3g\n", worst);
}

}  // namespace
}  // namespace swept::test
