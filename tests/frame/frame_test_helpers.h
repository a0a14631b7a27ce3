// Helpers shared by the frame tests: random curves, rigid motions and the
// frame checks every frame rule must pass.
#pragma once

#include <cmath>
#include <iomanip>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/piecewise_cubic.h"
#include "swept/frame/frame.h"
#include "swept/sampling/uniform_sampling.h"
#include "test_support.h"

namespace swept::test {

inline std::vector<Point3> randomPoints(Rng& rng, std::size_t n, double lo = -1.0, double hi = 1.0) {
    std::vector<Point3> p(n);
    for (Point3& q : p) q = rng.point(lo, hi);
    return p;
}

/// A uniform cubic B-spline on minPoints to maxPoints (drawn first) random
/// control points of [-1, 1]^3.
inline PiecewiseCubic randomUniformBSpline(Rng& rng, int minPoints, int maxPoints) {
    return *uniformCubicBSpline(randomPoints(rng, static_cast<std::size_t>(rng.integer(minPoints, maxPoints))));
}

/// Frame parameters with closeLoops off: the frames before the loop
/// correction.
template <class Params>
Params openLoops() {
    Params p;
    p.closeLoops = false;
    return p;
}

/// Control points of a closed uniform B-spline: the first three repeated.
inline std::vector<Point3> closedLoop(std::vector<Point3> p) {
    const std::vector<Point3> head(p.begin(), p.begin() + 3);
    p.insert(p.end(), head.begin(), head.end());
    return p;
}

/// Control points of a wobbly 3D loop around the z axis: k points on a unit
/// circle with radial and height perturbations. Its curvature stays well
/// away from 0, and it is far from planar.
inline std::vector<Point3> wobblyLoopPoints(Rng& rng, std::size_t k, double wobble = 0.3) {
    std::vector<Point3> p;
    for (std::size_t i = 0; i < k; ++i) {
        const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(k);
        const double r = 1.0 + rng.uniform(-0.1, 0.1);
        p.push_back({r * std::cos(a), r * std::sin(a), rng.uniform(-wobble, wobble)});
    }
    return closedLoop(p);
}

inline Vec3 unit(const Vec3& v) { return v / glm::length(v); }

/// Orthonormal, right-handed (B = T × N) and finite, to `tol`.
inline void expectOrthonormalRightHanded(const Frame& f, double tol, const char* what, std::size_t i) {
    const bool finite = std::isfinite(f.tangent.x + f.tangent.y + f.tangent.z + f.normal.x + f.normal.y + f.normal.z +
                                      f.binormal.x + f.binormal.y + f.binormal.z);
    ASSERT_TRUE(finite) << what << " frame " << i << " is not finite";
    EXPECT_NEAR(glm::length(f.tangent), 1.0, tol) << what << " frame " << i;
    EXPECT_NEAR(glm::length(f.normal), 1.0, tol) << what << " frame " << i;
    EXPECT_NEAR(glm::length(f.binormal), 1.0, tol) << what << " frame " << i;
    EXPECT_NEAR(glm::dot(f.tangent, f.normal), 0.0, tol) << what << " frame " << i;
    EXPECT_NEAR(glm::dot(f.tangent, f.binormal), 0.0, tol) << what << " frame " << i;
    EXPECT_NEAR(glm::dot(f.normal, f.binormal), 0.0, tol) << what << " frame " << i;
    EXPECT_LE(maxAbs(f.binormal - glm::cross(f.tangent, f.normal)), tol) << what << " frame " << i;
}

/// Angle in (-π, π] congruent to a modulo 2π.
inline double wrapAngle(double a) {
    a = std::remainder(a, 2.0 * M_PI);
    return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace swept::test
