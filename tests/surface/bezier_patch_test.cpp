// Bézier patches (surface/bezier_patch.h): de Casteljau against the
// Bernstein double sum, the patch against the B-spline surface on clamped
// knots, partial derivatives against central differences, normals at
// collapsed and degenerate edges against the normals just inside, and
// curvature against a closed form.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "patch_test_helpers.h"
#include "swept/curve/circle_nurbs.h"
#include "swept/math/binomial.h"
#include "swept/surface/bezier_patch.h"
#include "swept/surface/nurbs_surface.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// S(u, v) as the explicit double sum of Bernstein polynomials, written
/// independently of the library's de Casteljau.
Point3 bernsteinSum(const BezierPatch& s, double u, double v) {
    Point3 num(0.0);
    double den = 0.0;
    for (int i = 0; i <= s.degreeU; ++i)
        for (int j = 0; j <= s.degreeV; ++j) {
            const double bu = binomial(s.degreeU, i) * std::pow(u, i) * std::pow(1.0 - u, s.degreeU - i);
            const double bv = binomial(s.degreeV, j) * std::pow(v, j) * std::pow(1.0 - v, s.degreeV - j);
            const std::size_t k = static_cast<std::size_t>(i) * s.countV() + static_cast<std::size_t>(j);
            const double w = s.rational() ? s.weights[k] : 1.0;
            num += bu * bv * w * s.points[k];
            den += bu * bv * w;
        }
    return num / den;
}

TEST(BezierPatch, DeCasteljauIsTheBernsteinSum) {
    Rng rng(1101);
    double worst = 0.0;
    for (int trial = 0; trial < 600; ++trial) {
        const BezierPatch s = randomPatch(rng, trial % 2 == 1);
        ASSERT_TRUE(validate(s).ok());
        for (int k = 0; k < 20; ++k) {
            const double u = k == 0 ? 0.0 : k == 1 ? 1.0 : rng.uniform(0.0, 1.0);
            const double v = k == 0 ? 1.0 : k == 1 ? 0.0 : rng.uniform(0.0, 1.0);
            const double diff = maxAbs(s.eval(u, v) - bernsteinSum(s, u, v));
            worst = std::max(worst, diff);
            EXPECT_LE(diff, 1e-14) << "degrees " << s.degreeU << " x " << s.degreeV << " at " << u << ", " << v;
        }
        // The corners are the corner control points.
        EXPECT_LE(maxAbs(s.eval(0, 0) - s.point(0, 0)), 1e-15);
        EXPECT_LE(maxAbs(s.eval(1, 1) - s.point(s.countU() - 1, s.countV() - 1)), 1e-15);
    }
    std::printf("Bezier patch: de Casteljau against the Bernstein sum, max difference %.3g\n", worst);
}

TEST(BezierPatch, IsTheBSplineSurfaceOnClampedKnots) {
    Rng rng(1102);
    double worst = 0.0;
    for (int trial = 0; trial < 400; ++trial) {
        const BezierPatch s = randomPatch(rng, trial % 2 == 1);
        const NurbsSurface b = toNurbsSurface(s);
        ASSERT_TRUE(validate(b).ok());
        for (int k = 0; k < 10; ++k) {
            const double u = rng.uniform(0.0, 1.0), v = rng.uniform(0.0, 1.0);
            EXPECT_LE(maxAbs(s.eval(u, v) - b.eval(u, v)), 1e-14);
            const SurfacePartials ds = partialDerivatives(s, u, v, 3), db = partialDerivatives(b, u, v, 3);
            const std::vector<double> scale = orderScales(ds);
            for (int i = 0; i <= 3; ++i)
                for (int j = 0; i + j <= 3; ++j) {
                    const double rel = maxAbs(ds(i, j) - db(i, j)) / scale[static_cast<std::size_t>(i + j)];
                    worst = std::max(worst, rel);
                    EXPECT_LE(rel, 1e-12) << "S_" << i << j << ", degrees " << s.degreeU << " x " << s.degreeV;
                }
        }
    }
    std::printf("Bezier patch against the clamped B-spline surface: max relative difference %.3g\n", worst);
}

/// Every partial of total order 1..maxOrder against the central difference
/// of step h of the one below it (in u where k > 0, else in v), relative to
/// the largest partial of that order there; returns the worst.
template <class Surface>
double compareWithDifferences(const Surface& s, double u, double v, double h, int maxOrder) {
    const SurfacePartials d = partialDerivatives(s, u, v, maxOrder);
    const SurfacePartials up = partialDerivatives(s, u + h, v, maxOrder),
                          um = partialDerivatives(s, u - h, v, maxOrder);
    const SurfacePartials vp = partialDerivatives(s, u, v + h, maxOrder),
                          vm = partialDerivatives(s, u, v - h, maxOrder);
    const std::vector<double> scale = orderScales(d);
    double worst = 0.0;
    for (int k = 0; k <= maxOrder; ++k)
        for (int l = 0; k + l <= maxOrder; ++l) {
            if (k + l == 0) continue;
            const Vec3 fd =
                k > 0 ? (up(k - 1, l) - um(k - 1, l)) / (2.0 * h) : (vp(k, l - 1) - vm(k, l - 1)) / (2.0 * h);
            const double rel = maxAbs(d(k, l) - fd) / scale[static_cast<std::size_t>(k + l)];
            worst = std::max(worst, rel);
            EXPECT_LE(rel, 1e-6) << "S_" << k << l << " at " << u << ", " << v;
        }
    return worst;
}

TEST(BezierPatch, PartialsAgreeWithCentralDifferences) {
    Rng rng(1103);
    double worst[2] = {0.0, 0.0};
    for (int trial = 0; trial < 600; ++trial) {
        const bool rational = trial % 2 == 1;
        const BezierPatch s = randomPatch(rng, rational);
        for (int k = 0; k < 4; ++k) {
            const double u = rng.uniform(0.01, 0.99), v = rng.uniform(0.01, 0.99);
            worst[rational] = std::max(worst[rational], compareWithDifferences(s, u, v, 2e-6, 4));
        }
    }
    std::printf("Bezier patch partials (orders 1-4) against central differences: polynomial %.3g, rational %.3g\n",
                worst[0], worst[1]);
}

TEST(BezierPatch, PartialsAboveTheDegreeVanish) {
    Rng rng(1104);
    for (int trial = 0; trial < 100; ++trial) {
        const BezierPatch s = randomPatch(rng, false, 4);
        const int order = s.degreeU + s.degreeV + 1;
        const SurfacePartials d = partialDerivatives(s, rng.uniform(0, 1), rng.uniform(0, 1), order);
        for (int k = 0; k <= order; ++k)
            for (int l = 0; k + l <= order; ++l)
                if (k > s.degreeU || l > s.degreeV) {
                    EXPECT_EQ(d(k, l), Vec3(0.0));
                }
    }
}

double angleBetween(const Vec3& a, const Vec3& b) { return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)); }

TEST(BezierPatch, NormalAtACollapsedEdgeIsTheLimitFromInside) {
    // Row 0 (u = 0) or row m (u = 1) collapsed to one point, as at the top of
    // the Utah teapot's lid: S_v = 0 along that edge.
    Rng rng(1105);
    double worst = 0.0;
    for (int trial = 0; trial < 400; ++trial) {
        BezierPatch s = randomPatch(rng, trial % 2 == 1);
        const bool atEnd = trial % 4 >= 2;
        const std::size_t row = atEnd ? s.countU() - 1 : 0;
        for (std::size_t j = 0; j < s.countV(); ++j) s.points[row * s.countV() + j] = s.point(row, 0);
        const double edge = atEnd ? 1.0 : 0.0, inside = atEnd ? 1.0 - 1e-6 : 1e-6;
        for (int k = 0; k < 5; ++k) {
            const double v = k == 0 ? 0.0 : k == 1 ? 1.0 : rng.uniform(0.0, 1.0);
            const SurfaceNormal n = normalAt(s, edge, v), near = normalAt(s, inside, v);
            ASSERT_GE(n.order, 1) << "the cross product should vanish on the edge";
            ASSERT_EQ(near.order, 0);
            EXPECT_NEAR(glm::length(n.normal), 1.0, 1e-14);
            EXPECT_LE(maxAbs(s.eval(edge, v) - s.point(row, 0)), 1e-14);
            const double a = angleBetween(n.normal, near.normal);
            worst = std::max(worst, a);
            EXPECT_LT(a, 1e-3) << "degrees " << s.degreeU << " x " << s.degreeV << ", v " << v;
        }
    }
    std::printf("Bezier patch, collapsed edge: largest angle to the normal 1e-6 inside %.3g rad\n", worst);
}

TEST(BezierPatch, NormalAtTheTopOfALidIsVertical) {
    // A quarter of a lid in the manner of the Utah teapot's: a bicubic whose
    // row 0 is the apex four times over, row 1 level with it (a horizontal
    // tangent plane there), the rows turned about z along the classic cubic
    // quarter circle. S_u runs outward from the apex and S_v around
    // counter-clockwise, so every normal has z > 0, and at the apex, where
    // S_v = 0 for every v, the limit is +z exactly.
    const double k = kBezierCircleHandle;
    const double radius[] = {0.0, 0.8, 0.2, 0.6}, height[] = {3.15, 3.15, 2.85, 2.7};
    BezierPatch lid;
    lid.degreeU = lid.degreeV = 3;
    for (int i = 0; i < 4; ++i) {
        const double r = radius[i], z = height[i];
        for (const Point2 xy : {Point2(1, 0), Point2(1, k), Point2(k, 1), Point2(0, 1)})
            lid.points.push_back({r * xy.x, r * xy.y, z});
    }
    ASSERT_TRUE(validate(lid).ok());
    for (int j = 0; j <= 10; ++j) {
        const double v = j / 10.0;
        const SurfaceNormal top = normalAt(lid, 0.0, v);
        EXPECT_GE(top.order, 1);
        EXPECT_LE(maxAbs(top.normal - Vec3(0, 0, 1)), 1e-15) << "v " << v;
        for (const double u : {1e-6, 1e-3, 0.3, 0.7, 1.0}) {
            const SurfaceNormal n = normalAt(lid, u, v);
            EXPECT_EQ(n.order, 0);
            EXPECT_GT(n.normal.z, 0.0) << u << ", " << v;
        }
        EXPECT_LT(angleBetween(top.normal, normalAt(lid, 1e-6, v).normal), 1e-5);
    }
}

TEST(BezierPatch, NormalAtADegenerateCornerIsTheLimitFromInside) {
    // P_10 on the line through P_00 and P_01: S_u and S_v are parallel at
    // the corner (0, 0), and only there.
    Rng rng(1106);
    double worst = 0.0;
    for (int trial = 0; trial < 400; ++trial) {
        BezierPatch s = randomPatch(rng, trial % 2 == 1);
        const Point3 a = s.point(0, 0), b = s.point(0, 1);
        s.points[s.countV()] = a + rng.uniform(0.3, 2.0) * (b - a);
        const SurfaceNormal n = normalAt(s, 0.0, 0.0), near = normalAt(s, 1e-6, 1e-6);
        ASSERT_GE(n.order, 1);
        const double angle = angleBetween(n.normal, near.normal);
        worst = std::max(worst, angle);
        EXPECT_LT(angle, 1e-3) << "degrees " << s.degreeU << " x " << s.degreeV;
    }
    std::printf("Bezier patch, degenerate corner: largest angle to the normal 1e-6 inside %.3g rad\n", worst);
}

TEST(BezierPatch, NormalIsUndefinedOnlyWhereThereIsNoTangentPlane) {
    // A patch collapsed to one point has no normal: order -1 and a zero
    // vector, never NaN.
    BezierPatch s;
    s.degreeU = s.degreeV = 2;
    s.points.assign(9, Point3(1.0, 2.0, 3.0));
    const SurfaceNormal n = normalAt(s, 0.5, 0.5);
    EXPECT_EQ(n.order, -1);
    EXPECT_EQ(n.normal, Vec3(0.0));
    const SurfaceCurvature c = curvatureAt(s, 0.5, 0.5);
    EXPECT_FALSE(c.regular);
    EXPECT_EQ(c.gaussian, 0.0);
    EXPECT_EQ(c.mean, 0.0);
}

TEST(BezierPatch, CurvatureOfTheHyperbolicParaboloid) {
    // The bilinear patch through (0,0,0), (0,1,0), (1,0,0), (1,1,1) is
    // z = x y, S(u, v) = (u, v, u v): K = -1/(1 + u² + v²)², and H = -u v /
    // (1 + u² + v²)^{3/2} with n = S_u × S_v = (-v, -u, 1)/|...|.
    BezierPatch s;
    s.degreeU = s.degreeV = 1;
    s.points = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 1}};
    Rng rng(1107);
    for (int k = 0; k < 100; ++k) {
        const double u = rng.uniform(0, 1), v = rng.uniform(0, 1), q = 1.0 + u * u + v * v;
        const SurfaceCurvature c = curvatureAt(s, u, v);
        ASSERT_TRUE(c.regular);
        EXPECT_NEAR(c.gaussian, -1.0 / (q * q), 1e-14);
        EXPECT_NEAR(c.mean, -u * v / std::pow(q, 1.5), 1e-14);
        EXPECT_NEAR(c.maxPrincipal * c.minPrincipal, c.gaussian, 1e-14);
        EXPECT_NEAR(0.5 * (c.maxPrincipal + c.minPrincipal), c.mean, 1e-14);
        const SurfaceNormal n = normalAt(s, u, v);
        EXPECT_LE(maxAbs(n.normal - Vec3(-v, -u, 1.0) / std::sqrt(q)), 1e-15);
    }
}

TEST(BezierPatch, ValidationNamesTheProblem) {
    BezierPatch s;
    s.degreeU = 2;
    s.degreeV = 1;
    s.points.assign(6, Point3(0.0));
    EXPECT_TRUE(validate(s).ok());
    s.points.pop_back();
    EXPECT_TRUE(validate(s).pointCount);
    s.points.emplace_back(0.0);
    s.weights.assign(6, 1.0);
    EXPECT_TRUE(validate(s).ok());
    s.weights[3] = 0.0;
    EXPECT_EQ(validate(s).weights, WeightError::BadWeight);
    s.weights.pop_back();
    EXPECT_EQ(validate(s).weights, WeightError::WrongWeightCount);
    s.degreeU = 0;
    EXPECT_EQ(validate(s).u, BSplineError::BadDegree);
}

}  // namespace
}  // namespace swept::test
