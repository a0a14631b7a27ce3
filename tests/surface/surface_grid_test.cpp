// Grid evaluation (surface/surface_grid.h) against the pointwise functions:
// every grid point's position against eval, its partials against
// partialDerivatives, its normal against normalAt, on random Bézier patches
// and B-spline/NURBS surfaces (degrees 1-7, polynomial and rational), and at
// collapsed edges, where normalAt takes a limit that the grid must give too.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "patch_test_helpers.h"
#include "swept/surface/bezier_patch.h"
#include "swept/surface/nurbs_revolution.h"
#include "swept/surface/nurbs_surface.h"
#include "swept/surface/surface_grid.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// Relative agreement asked of the grid: its sums are in another order than
/// de Casteljau's (patches) or the pointwise A3.6 (surfaces), so a few
/// roundings of the scale apart.
constexpr double kRelative = 1e-13;

/// Random parameters of a domain: both ends, then random ones, in
/// increasing order when `sorted` (the fast case), shuffled otherwise.
std::vector<double> randomParameters(Rng& rng, const Interval& d, std::size_t n, bool sorted) {
    std::vector<double> t{d.lo, d.hi};
    while (t.size() < n) t.push_back(rng.uniform(d));
    if (sorted)
        std::sort(t.begin(), t.end());
    else
        std::shuffle(t.begin(), t.end(), rng.engine());
    return t;
}

/// Compares every grid point with the pointwise functions of the surface.
/// Normals: to kRelative times the condition of normalising the cross
/// product, max(|S_u|, |S_v|)² / |S_u × S_v| (at least 1), which grows as
/// the partials turn parallel.
template <class Surface>
void expectGridMatchesPointwise(const Surface& s, const std::vector<double>& u, const std::vector<double>& v,
                                const SurfaceGrid& g) {
    ASSERT_EQ(g.countU, u.size());
    ASSERT_EQ(g.countV, v.size());
    ASSERT_EQ(g.size(), u.size() * v.size());
    const double scale = scaleOf(s);
    for (std::size_t i = 0; i < u.size(); ++i)
        for (std::size_t j = 0; j < v.size(); ++j) {
            const std::size_t k = i * v.size() + j;
            const SurfacePartials d = partialDerivatives(s, u[i], v[j], 1);
            const double slopeScale = orderScales(d)[1];
            ASSERT_LE(maxAbs(g.positions[k] - s.eval(u[i], v[j])), kRelative * scale) << "u " << u[i] << " v " << v[j];
            ASSERT_LE(maxAbs(g.du[k] - d(1, 0)), kRelative * slopeScale) << "u " << u[i] << " v " << v[j];
            ASSERT_LE(maxAbs(g.dv[k] - d(0, 1)), kRelative * slopeScale) << "u " << u[i] << " v " << v[j];
            const SurfaceNormal n = normalAt(s, u[i], v[j]);
            const double cross = glm::length(glm::cross(d(1, 0), d(0, 1)));
            const double gmax = std::max(glm::length(d(1, 0)), glm::length(d(0, 1)));
            const double condition = n.order == 0 ? std::max(1.0, gmax * gmax / cross) : 1.0;
            ASSERT_LE(maxAbs(g.normals[k] - n.normal), kRelative * condition)
                << "u " << u[i] << " v " << v[j] << " order " << n.order;
        }
}

TEST(SurfaceGrid, BezierPatchesMatchPointwiseEvaluation) {
    Rng rng(20261223);
    for (int trial = 0; trial < 120; ++trial) {
        const bool rational = trial % 2 == 1, sorted = trial % 3 != 0;
        const BezierPatch s = randomPatch(rng, rational, 7);
        const std::vector<double> u = randomParameters(rng, {0.0, 1.0}, 9, sorted);
        const std::vector<double> v = randomParameters(rng, {0.0, 1.0}, 11, sorted);
        const std::optional<SurfaceGrid> g = evalGrid(s, u, v);
        ASSERT_TRUE(g) << "trial " << trial;
        SCOPED_TRACE(::testing::Message() << "trial " << trial << " degrees " << s.degreeU << " x " << s.degreeV
                                          << (rational ? " rational" : ""));
        expectGridMatchesPointwise(s, u, v, *g);
    }
}

TEST(SurfaceGrid, NurbsSurfacesMatchPointwiseEvaluation) {
    Rng rng(11);
    for (int trial = 0; trial < 120; ++trial) {
        const bool rational = trial % 2 == 1, sorted = trial % 3 != 0;
        const NurbsSurface s = randomSurface(rng, rational);
        // Some parameters on the knots, where the span to the right counts.
        std::vector<double> u = randomParameters(rng, s.domainU(), 12, sorted);
        std::vector<double> v = randomParameters(rng, s.domainV(), 10, sorted);
        u.push_back(s.knotsU[s.knotsU.size() / 2]);
        v.push_back(s.knotsV[s.knotsV.size() / 2]);
        const std::optional<SurfaceGrid> g = evalGrid(s, u, v);
        ASSERT_TRUE(g) << "trial " << trial;
        SCOPED_TRACE(::testing::Message() << "trial " << trial << " degrees " << s.degreeU << " x " << s.degreeV
                                          << (rational ? " rational" : ""));
        expectGridMatchesPointwise(s, u, v, *g);
    }
}

TEST(SurfaceGrid, ParametersOutsideTheDomainAreClampedAsEvalDoes) {
    Rng rng(5);
    const BezierPatch s = randomPatch(rng, true, 4);
    const std::vector<double> u{-0.5, std::nan(""), 1.5}, v{2.0, -1.0};
    const std::optional<SurfaceGrid> g = evalGrid(s, u, v);
    ASSERT_TRUE(g);
    expectGridMatchesPointwise(s, u, v, *g);
}

TEST(SurfaceGrid, CollapsedEdgeTakesNormalAtsLimit) {
    // A cubic cone: the whole row u = 0 is one point (the apex), so S_v = 0
    // there and normalAt takes the limit from inside; the grid must too.
    Rng rng(3);
    for (const bool rational : {false, true}) {
        BezierPatch s = randomPatch(rng, rational, 3);
        s.degreeU = 3;
        s.degreeV = 3;
        s.points.resize(16);
        if (rational) s.weights.assign(16, 1.0);
        for (std::size_t i = 0; i < 4; ++i)
            for (std::size_t j = 0; j < 4; ++j) {
                const double angle = 0.5 * static_cast<double>(j), r = static_cast<double>(i);
                s.points[i * 4 + j] =
                    i == 0 ? Point3(0.0, 0.0, 2.0) : Point3(r * std::cos(angle), r * std::sin(angle), 2.0 - r);
                if (rational) s.weights[i * 4 + j] = 1.0 + 0.25 * static_cast<double>((i + j) % 3);
            }
        const std::vector<double> u = uniformParameters({0.0, 1.0}, 7), v = uniformParameters({0.0, 1.0}, 9);
        const std::optional<SurfaceGrid> g = evalGrid(s, u, v);
        ASSERT_TRUE(g);
        EXPECT_GE(g->pointwiseNormals, v.size());  // the whole row u = 0
        for (std::size_t j = 0; j < v.size(); ++j) {
            const SurfaceNormal n = normalAt(s, 0.0, v[j]);
            ASSERT_GE(n.order, 1);  // the limit, not the cross product
            EXPECT_NEAR(glm::length(g->normals[j]), 1.0, 1e-15);
            EXPECT_EQ(g->normals[j], n.normal) << "v " << v[j];
        }
        expectGridMatchesPointwise(s, u, v, *g);
    }
}

TEST(SurfaceGrid, SpherePolesTakeNormalAtsLimit) {
    const NurbsSurface sphere = nurbsSphere(Point3(1.0, -2.0, 0.5), 3.0);
    const std::vector<double> u = uniformParameters(sphere.domainU(), 17);
    const std::vector<double> v = uniformParameters(sphere.domainV(), 33);
    const std::optional<SurfaceGrid> g = evalGrid(sphere, u, v);
    ASSERT_TRUE(g);
    EXPECT_GT(g->pointwiseNormals, 0u);
    expectGridMatchesPointwise(sphere, u, v, *g);
    // Outward or inward, every normal is radial.
    for (std::size_t k = 0; k < g->size(); ++k) {
        const Vec3 radial = glm::normalize(g->positions[k] - Point3(1.0, -2.0, 0.5));
        EXPECT_NEAR(std::abs(glm::dot(radial, g->normals[k])), 1.0, 1e-7) << k;
    }
}

TEST(SurfaceGrid, IntoReusesTheGridAndRejectsInvalidInput) {
    Rng rng(8);
    const BezierPatch s = randomPatch(rng, false, 5);
    const std::vector<double> u = uniformParameters({0.0, 1.0}, 5), v = uniformParameters({0.0, 1.0}, 4);
    SurfaceGrid g;
    ASSERT_TRUE(evalGridInto(s, u, v, g));
    expectGridMatchesPointwise(s, u, v, g);
    BezierPatch broken = s;
    broken.points.pop_back();
    EXPECT_FALSE(evalGridInto(broken, u, v, g));
    EXPECT_EQ(g.size(), 0u);
    EXPECT_FALSE(evalGrid(broken, u, v));
    NurbsSurface bad = toNurbsSurface(s);
    bad.knotsU.pop_back();
    EXPECT_FALSE(evalGrid(bad, u, v));
    // An empty direction gives an empty grid.
    const std::optional<SurfaceGrid> empty = evalGrid(s, u, std::vector<double>{});
    ASSERT_TRUE(empty);
    EXPECT_EQ(empty->size(), 0u);
}

TEST(SurfaceGrid, UniformParametersEndExactlyOnTheDomain) {
    const std::vector<double> t = uniformParameters({0.25, 0.75}, 7);
    ASSERT_EQ(t.size(), 7u);
    EXPECT_EQ(t.front(), 0.25);
    EXPECT_EQ(t.back(), 0.75);
    EXPECT_DOUBLE_EQ(t[3], 0.5);
    const std::vector<double> unit = uniformParameters({0.0, 1.0}, 64);
    for (std::size_t i = 0; i + 1 < unit.size(); ++i) EXPECT_EQ(unit[i], static_cast<double>(i) / 63.0);
    EXPECT_EQ(uniformParameters({2.0, 3.0}, 1), std::vector<double>{2.0});
    EXPECT_TRUE(uniformParameters({2.0, 3.0}, 0).empty());
}

}  // namespace
}  // namespace swept::test
