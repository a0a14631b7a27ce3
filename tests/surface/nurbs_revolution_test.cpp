// The exact NURBS surfaces of revolution (surface/nurbs_revolution.h): the
// sphere and the torus against their implicit equations, their normals
// (poles included), their areas by Pappus against a Gauss-Legendre
// integration of |S_u × S_v|, their curvatures against the closed forms, and
// revolveNurbs's partial turns and refusals.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "patch_test_helpers.h"
#include "swept/curve/circle_nurbs.h"
#include "swept/curve/knot_vector.h"
#include "swept/surface/nurbs_revolution.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Gauss-Legendre nodes and weights of n points on [-1, 1]: the roots of
/// P_n by Newton's method from Chebyshev guesses (P_n and P_n' by the
/// three-term recurrence), weights 2 / ((1 - x²) P_n'(x)²).
std::vector<std::pair<double, double>> gaussLegendre(int n) {
    std::vector<std::pair<double, double>> rule;
    for (int i = 0; i < n; ++i) {
        double x = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0.0;
        for (int iteration = 0; iteration < 100; ++iteration) {
            double p0 = 1.0, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            const double pn = n == 0 ? 1.0 : p1, pm = n == 1 ? 1.0 : p0;
            dp = n * (x * pn - pm) / (x * x - 1.0);
            const double step = pn / dp;
            x -= step;
            if (std::abs(step) < 1e-16) break;
        }
        rule.push_back({x, 2.0 / ((1.0 - x * x) * dp * dp)});
    }
    return rule;
}

/// The area ∫∫ |S_u × S_v| du dv by an n × n Gauss-Legendre rule on every
/// pair of knot spans (the integrand is smooth inside each).
double area(const NurbsSurface& s, int n) {
    const std::vector<std::pair<double, double>> rule = gaussLegendre(n);
    const std::vector<double> bu = domainBreakpoints(s.degreeU, Span<const double>(s.knotsU.data(), s.knotsU.size()));
    const std::vector<double> bv = domainBreakpoints(s.degreeV, Span<const double>(s.knotsV.data(), s.knotsV.size()));
    double sum = 0.0;
    for (std::size_t a = 0; a + 1 < bu.size(); ++a)
        for (std::size_t b = 0; b + 1 < bv.size(); ++b) {
            const double hu = 0.5 * (bu[a + 1] - bu[a]), hv = 0.5 * (bv[b + 1] - bv[b]);
            for (const auto& [xu, wu] : rule)
                for (const auto& [xv, wv] : rule) {
                    const double u = bu[a] + hu * (1.0 + xu), v = bv[b] + hv * (1.0 + xv);
                    const SurfacePartials d = partialDerivatives(s, u, v, 1);
                    sum += wu * wv * hu * hv * glm::length(glm::cross(d(1, 0), d(0, 1)));
                }
        }
    return sum;
}

struct SphereCase {
    Point3 center;
    double radius;
};
const SphereCase kSpheres[] = {{{0, 0, 0}, 1.0}, {{1.0, -2.0, 3.0}, 0.5}, {{-40.0, 7.0, 0.25}, 3e3}};

TEST(NurbsSphere, EveryPointIsOnTheSphere) {
    Rng rng(1301);
    double worst = 0.0;
    for (const SphereCase& c : kSpheres) {
        const NurbsSurface s = nurbsSphere(c.center, c.radius);
        ASSERT_TRUE(validate(s).ok());
        EXPECT_EQ(s.countU(), 9u);
        EXPECT_EQ(s.countV(), 5u);
        for (int k = 0; k < 2000; ++k) {
            const double u = k < 20 ? k / 19.0 : rng.uniform(0, 1), v = k < 20 ? (k % 2) : rng.uniform(0, 1);
            const double rel = std::abs(glm::length(s.eval(u, v) - c.center) / c.radius - 1.0);
            worst = std::max(worst, rel);
            EXPECT_LE(rel, 1e-12) << u << ", " << v;
        }
        // The poles and the seam.
        const double rounding = 4e-16 * (maxAbs(c.center) + c.radius);
        for (int k = 0; k <= 8; ++k) {
            const double u = k / 8.0;
            EXPECT_LE(maxAbs(s.eval(u, 0.0) - (c.center - Vec3(0, 0, c.radius))), rounding);
            EXPECT_LE(maxAbs(s.eval(u, 1.0) - (c.center + Vec3(0, 0, c.radius))), rounding);
            const double v = rng.uniform(0, 1);
            EXPECT_EQ(s.eval(0.0, v), s.eval(1.0, v));
        }
    }
    std::printf("NURBS sphere: max relative radial error %.3g\n", worst);
}

TEST(NurbsSphere, NormalsAreRadialAndOutwardPolesIncluded) {
    Rng rng(1302);
    double worst = 0.0, worstPole = 0.0;
    for (const SphereCase& c : kSpheres) {
        const NurbsSurface s = nurbsSphere(c.center, c.radius);
        for (int k = 0; k < 2000; ++k) {
            const double u = rng.uniform(0, 1);
            const double v = k < 40 ? (k % 2) : k < 80 ? rng.uniform(0, 1e-7) : rng.uniform(0, 1);
            const SurfaceNormal n = normalAt(s, u, v);
            ASSERT_GE(n.order, 0);
            const Vec3 radial = (s.eval(u, v) - c.center) / c.radius;
            const double err = maxAbs(n.normal - radial);
            if (v == 0.0 || v == 1.0) {
                EXPECT_GE(n.order, 1) << "the pole is a collapsed edge";
                EXPECT_LE(maxAbs(n.normal - Vec3(0, 0, v == 0.0 ? -1.0 : 1.0)), 1e-12) << "u " << u;
                worstPole = std::max(worstPole, err);
            } else {
                worst = std::max(worst, err);
            }
            // Within 1e-7 of a pole S_u is about δ S_uv plus a rounding
            // error of ε |S|, so its direction is good to about ε/δ; the
            // limit takes over where that would pass kNormalTolerance.
            EXPECT_LE(err, v < 1e-7 || v > 1.0 - 1e-7 ? 1e-6 : 1e-12) << u << ", " << v << ", order " << n.order;
        }
        // Just off a pole the regular normal agrees with the limit.
        for (const double v : {1e-4, 1.0 - 1e-4}) {
            const SurfaceNormal near = normalAt(s, 0.3, v);
            EXPECT_EQ(near.order, 0);
            EXPECT_NEAR(near.normal.z, v < 0.5 ? -1.0 : 1.0, 1e-6);
        }
    }
    std::printf("NURBS sphere normals: max error against the radial direction %.3g, at the poles %.3g\n", worst,
                worstPole);
}

TEST(NurbsSphere, CurvatureIsThatOfTheSphere) {
    // Outward normals: K = 1/r², H = -1/r (surface_differential.h's sign
    // convention: positive bending towards the normal).
    Rng rng(1303);
    double worst = 0.0;
    for (const SphereCase& c : kSpheres) {
        const NurbsSurface s = nurbsSphere(c.center, c.radius);
        const double r = c.radius;
        for (int k = 0; k < 1000; ++k) {
            const double u = rng.uniform(0, 1), v = rng.uniform(0.001, 0.999);
            const SurfaceCurvature kk = curvatureAt(s, u, v);
            ASSERT_TRUE(kk.regular);
            const double errs[] = {std::abs(kk.gaussian * r * r - 1.0), std::abs(kk.mean * r + 1.0),
                                   std::abs(kk.maxPrincipal * r + 1.0), std::abs(kk.minPrincipal * r + 1.0)};
            for (const double e : errs) {
                worst = std::max(worst, e);
                EXPECT_LE(e, 1e-7) << u << ", " << v;
            }
        }
        // At a pole the fundamental forms are singular: no NaN, flagged.
        const SurfaceCurvature pole = curvatureAt(s, 0.25, 0.0);
        EXPECT_FALSE(pole.regular);
        EXPECT_EQ(pole.gaussian, 0.0);
    }
    std::printf("NURBS sphere curvature: max relative error %.3g\n", worst);
}

TEST(NurbsTorus, EveryPointIsAtTheMinorRadiusFromTheTubeCircle) {
    Rng rng(1304);
    double worst = 0.0, worstNormal = 0.0;
    const Point3 center(0.5, -1.0, 2.0);
    for (const auto& [R, r] : {std::pair{2.0, 0.5}, std::pair{1.0, 0.9}, std::pair{10.0, 0.01}}) {
        const NurbsSurface s = nurbsTorus(center, R, r);
        ASSERT_TRUE(validate(s).ok());
        for (int k = 0; k < 2000; ++k) {
            const double u = rng.uniform(0, 1), v = rng.uniform(0, 1);
            const Vec3 x = s.eval(u, v) - center;
            // The nearest point of the tube circle (radius R in the xy-plane).
            const Vec3 ring = R * glm::normalize(Vec3(x.x, x.y, 0.0));
            const double rel = std::abs(glm::length(x - ring) / r - 1.0);
            worst = std::max(worst, rel);
            EXPECT_LE(rel, 1e-12) << R << ", " << r << " at " << u << ", " << v;
            const SurfaceNormal n = normalAt(s, u, v);
            ASSERT_EQ(n.order, 0);
            const double e = maxAbs(n.normal - (x - ring) / r);
            worstNormal = std::max(worstNormal, e);
            EXPECT_LE(e, 1e-9);
        }
    }
    std::printf("NURBS torus: max relative error of the tube radius %.3g, of the normal %.3g\n", worst, worstNormal);
}

TEST(NurbsTorus, CurvatureIsThatOfTheTorus) {
    // With φ the angle around the tube from the outer equator, and outward
    // normals: K = cos φ / (r (R + r cos φ)), H = -(R + 2 r cos φ) / (2 r (R + r cos φ)).
    Rng rng(1305);
    const double R = 2.0, r = 0.5;
    const NurbsSurface s = nurbsTorus(Point3(0.0), R, r);
    double worst = 0.0;
    for (int k = 0; k < 1000; ++k) {
        const double u = rng.uniform(0, 1), v = rng.uniform(0, 1);
        const Point3 x = s.eval(u, v);
        const double cosPhi = (std::hypot(x.x, x.y) - R) / r;
        const SurfaceCurvature kk = curvatureAt(s, u, v);
        ASSERT_TRUE(kk.regular);
        const double K = cosPhi / (r * (R + r * cosPhi)), H = -(R + 2.0 * r * cosPhi) / (2.0 * r * (R + r * cosPhi));
        worst = std::max({worst, std::abs(kk.gaussian - K) * r * r, std::abs(kk.mean - H) * r});
        EXPECT_NEAR(kk.gaussian, K, 1e-9 / (r * r));
        EXPECT_NEAR(kk.mean, H, 1e-9 / r);
        // The principal curvatures: -1/r around the tube, -cos φ/(R + r cos φ) around the axis.
        EXPECT_NEAR(std::min(kk.minPrincipal, -1.0 / r), -1.0 / r, 1e-9 / r);
    }
    std::printf("NURBS torus curvature: max relative error %.3g\n", worst);
}

TEST(NurbsRevolution, AreasAreThoseOfPappus) {
    // Sphere 4πr², torus (2πR)(2πr): the Gauss-Legendre integration
    // converges exponentially on the smooth spans, so the error falls from
    // rule to rule until rounding.
    const double R = 2.0, r = 0.5;
    const NurbsSurface torus = nurbsTorus(Point3(1.0, 2.0, 3.0), R, r);
    const NurbsSurface sphere = nurbsSphere(Point3(0.0), r);
    const double torusArea = 4.0 * kPi * kPi * R * r, sphereArea = 4.0 * kPi * r * r;
    double previous[2] = {1.0, 1.0};
    for (const int n : {4, 8, 16}) {
        const double e[2] = {std::abs(area(torus, n) / torusArea - 1.0), std::abs(area(sphere, n) / sphereArea - 1.0)};
        std::printf("Pappus areas, %2d x %2d Gauss points per span pair: torus %.3g, sphere %.3g\n", n, n, e[0], e[1]);
        for (int i = 0; i < 2; ++i) {
            EXPECT_TRUE(e[i] < 1e-3 * previous[i] || e[i] < 1e-13) << "n " << n << ", " << (i ? "sphere" : "torus");
            previous[i] = e[i];
        }
    }
    EXPECT_LE(previous[0], 1e-13);
    EXPECT_LE(previous[1], 1e-13);
}

TEST(NurbsRevolution, PartialTurnsAndRefusals) {
    // A quarter cylinder: the segment from (1, 0, 0) to (1, 0, 1) turned by
    // 90° about z: one arc, its points at radius 1, the end on the y axis.
    Nurbs segment;
    segment.degree = 1;
    segment.knots = {0, 0, 1, 1};
    segment.points = {{1, 0, 0}, {1, 0, 1}};
    segment.weights = {1, 1};
    for (const double angle : {0.5 * kPi, 2.0, kPi, 4.0, 2.0 * kPi}) {
        const std::optional<NurbsSurface> s = revolveNurbs(segment, Point3(0.0), Vec3(0, 0, 2), angle);
        ASSERT_TRUE(s.has_value());
        const std::size_t arcs = angle <= 0.5 * kPi ? 1 : angle <= kPi ? 2 : angle <= 1.5 * kPi ? 3 : 4;
        EXPECT_EQ(s->countU(), 2 * arcs + 1);
        for (int k = 0; k <= 20; ++k) {
            const Point3 x = s->eval(k / 20.0, 0.3);
            EXPECT_NEAR(std::hypot(x.x, x.y), 1.0, 1e-14);
            EXPECT_NEAR(x.z, 0.3, 1e-15);
            // Outward: the profile rises, so the normal points away from the axis.
            EXPECT_NEAR(glm::dot(normalAt(*s, k / 20.0, 0.3).normal, Vec3(x.x, x.y, 0.0)), 1.0, 1e-13);
        }
        const Point3 end = s->eval(1.0, 0.0);
        EXPECT_NEAR(end.x, std::cos(angle), 1e-15);
        EXPECT_NEAR(end.y, std::sin(angle), 1e-15);
    }
    // The same segment as a B-spline profile gives the same surface.
    const std::optional<NurbsSurface> fromBSpline =
        revolveNurbs(BSpline{1, segment.knots, segment.points}, Point3(0.0), Vec3(0, 0, 1), kPi);
    const std::optional<NurbsSurface> fromNurbs = revolveNurbs(segment, Point3(0.0), Vec3(0, 0, 1), kPi);
    ASSERT_TRUE(fromBSpline.has_value() && fromNurbs.has_value());
    EXPECT_EQ(fromBSpline->points, fromNurbs->points);
    EXPECT_EQ(fromBSpline->weights, fromNurbs->weights);
    EXPECT_FALSE(revolveNurbs(segment, Point3(0.0), Vec3(0.0), kPi).has_value());
    EXPECT_FALSE(revolveNurbs(segment, Point3(NAN, 0, 0), Vec3(0, 0, 1), kPi).has_value());
    EXPECT_FALSE(revolveNurbs(segment, Point3(0.0), Vec3(0, 0, 1), 0.0).has_value());
    EXPECT_FALSE(revolveNurbs(segment, Point3(0.0), Vec3(0, 0, 1), 7.0).has_value());
    Nurbs broken = segment;
    broken.weights[1] = 0.0;
    EXPECT_FALSE(revolveNurbs(broken, Point3(0.0), Vec3(0, 0, 1), kPi).has_value());
}

TEST(NurbsRevolution, ATiltedAxisGivesTheSameSurfaceTurned) {
    // A random profile about a random axis: every point stays at its
    // profile point's distance from the axis and height along it.
    Rng rng(1306);
    for (int trial = 0; trial < 100; ++trial) {
        const Nurbs profile = randomNurbs(rng, trial % 2 == 1);
        const Point3 O = rng.point(-1, 1);
        const Vec3 T = rng.unitVector();
        const std::optional<NurbsSurface> s = revolveNurbs(profile, O, T, rng.uniform(0.1, 2.0 * kPi));
        ASSERT_TRUE(s.has_value());
        for (int k = 0; k < 10; ++k) {
            const double t = rng.uniform(s->domainV()), u = rng.uniform(0, 1);
            const Vec3 p = profile.eval(t) - O, x = s->eval(u, t) - O;
            EXPECT_NEAR(glm::dot(x, T), glm::dot(p, T), 1e-13);
            EXPECT_NEAR(glm::length(glm::cross(x, T)), glm::length(glm::cross(p, T)), 1e-13);
            EXPECT_LE(maxAbs(s->eval(0.0, t) - profile.eval(t)), 1e-14);
        }
    }
}

}  // namespace
}  // namespace swept::test
