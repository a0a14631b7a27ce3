// Properties of Frenet frames (frame/frenet.h): the principal normal toward
// the centre of curvature, the documented flip at an inflection, and the
// fallbacks on straight pieces.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "frame_test_helpers.h"
#include "swept/frame/frenet.h"

namespace swept::test {
namespace {

TEST(FrenetFrames, OrthonormalWithThePrincipalNormal) {
    // N = normalize(C'' - (C''·T) T), B = T × N, written out.
    Rng rng(901);
    for (int trial = 0; trial < 500; ++trial) {
        const auto samples = sampleUniform(randomUniformBSpline(rng, 4, 8), 12);
        const FrenetFrames f = frenetFrames(samples);
        ASSERT_EQ(f.frames.size(), samples.size());
        for (std::size_t i = 0; i < samples.size(); ++i) {
            const CurveSample& s = samples[i];
            expectOrthonormalRightHanded(f.frames[i], 1e-12, "frenet", i);
            EXPECT_EQ(f.frames[i].tangent, s.tangent);
            EXPECT_EQ(f.frames[i].origin, s.position);
            const Vec3 perp = s.d2 - glm::dot(s.d2, s.tangent) * s.tangent;
            const double kappa = glm::length(glm::cross(s.d1, s.d2)) / std::pow(glm::length(s.d1), 3);
            if (kappa > 1e-3) {
                EXPECT_LE(maxAbs(f.frames[i].normal - unit(perp)), 1e-10) << "sample " << i;
            }
        }
    }
}

TEST(FrenetFrames, NormalPointsToTheCentreOfCurvature) {
    Rng rng(902);
    // Exact circles, in either direction of travel.
    for (int trial = 0; trial < 200; ++trial) {
        const Circle circle{{rng.uniform(-3, 3), rng.uniform(-3, 3)}, rng.uniform(0.1, 5.0) * (trial % 2 ? -1.0 : 1.0)};
        const auto samples = sampleCircle(circle, static_cast<std::uint32_t>(rng.integer(3, 100)));
        const FrenetFrames f = frenetFrames(samples);
        EXPECT_EQ(f.fallbacks, 0u);
        const Point3 c{circle.center.x, circle.center.y, 0.0};
        for (std::size_t i = 0; i < samples.size(); ++i)
            EXPECT_LE(maxAbs(f.frames[i].normal - unit(c - samples[i].position)), 1e-12) << "sample " << i;
    }
    // Circle-like Bézier arcs (four quarter arcs, k = 4(√2 - 1)/3) in random planes.
    const double k = 4.0 * (std::sqrt(2.0) - 1.0) / 3.0;
    const std::vector<Point3> ring = {Point3{1, 0, 0},   Point3{1, k, 0},  Point3{k, 1, 0},  Point3{0, 1, 0},
                                      Point3{-k, 1, 0},  Point3{-1, k, 0}, Point3{-1, 0, 0}, Point3{-1, -k, 0},
                                      Point3{-k, -1, 0}, Point3{0, -1, 0}, Point3{k, -1, 0}, Point3{1, -k, 0},
                                      Point3{1, 0, 0}};
    for (int trial = 0; trial < 200; ++trial) {
        const RigidMotion m = randomMotion(rng);
        std::vector<Point3> cp;
        for (const Point3& p : ring) cp.push_back(m.apply(p));
        const auto samples = sampleUniform(*piecewiseBezier(cp), 16);
        const FrenetFrames f = frenetFrames(samples);
        const Point3 centre = m.apply(Point3{0.0});
        for (std::size_t i = 0; i < samples.size(); ++i)
            EXPECT_GT(glm::dot(f.frames[i].normal, unit(centre - samples[i].position)), 0.999) << "sample " << i;
    }
}

TEST(FrenetFrames, FlipsAcrossAnInflection) {
    // The documented weakness: on a planar S-curve N turns from right of the
    // direction of travel (the curve first bends clockwise) to left of it.
    const std::vector<Point3> cp = {Point3{0, 0, 0}, Point3{1, 1, 0}, Point3{2, -1, 0}, Point3{3, 0, 0}};
    const auto samples = sampleUniform(*piecewiseBezier(cp), 20);
    const FrenetFrames f = frenetFrames(samples);
    const Vec3 z{0, 0, 1};
    EXPECT_LT(glm::dot(f.frames.front().normal, glm::cross(z, f.frames.front().tangent)), -0.999);
    EXPECT_GT(glm::dot(f.frames.back().normal, glm::cross(z, f.frames.back().tangent)), 0.999);
    EXPECT_LE(maxAbs(f.frames.front().binormal + z), 1e-12);
    EXPECT_LE(maxAbs(f.frames.back().binormal - z), 1e-12);
}

TEST(FrenetFrames, StraightPieceFallsBackWithoutNaN) {
    // Integer points: piece 1 is exactly straight (C'' = 0) and joins C1.
    const std::vector<Point3> cp = {Point3{0, 0, 0}, Point3{1, 2, 0}, Point3{2, 3, 1}, Point3{3, 3, 2},
                                    Point3{4, 3, 3}, Point3{5, 3, 4}, Point3{6, 3, 5}, Point3{7, 3, 6},
                                    Point3{9, 5, 6}, Point3{9, 7, 9}};
    const std::uint32_t steps = 8;
    const auto samples = sampleUniform(*piecewiseBezier(cp), steps);
    const FrenetFrames f = frenetFrames(samples);
    // Samples 8 .. 15 carry the derivatives of the straight piece.
    EXPECT_EQ(f.fallbacks, steps);
    for (std::size_t i = 0; i < samples.size(); ++i) expectOrthonormalRightHanded(f.frames[i], 1e-12, "frenet", i);
    for (std::size_t i = steps; i < 2 * steps; ++i) {
        const Vec3 carried = *perpendicularUnit(f.frames[i - 1].normal, samples[i].tangent);
        EXPECT_LE(maxAbs(f.frames[i].normal - carried), 1e-12) << "sample " << i;
    }
}

TEST(FrenetFrames, StraightLineUsesInitialNormalOrAxis) {
    const std::vector<Point3> cp = {Point3{0, 0, 0}, Point3{1, 1, 2}, Point3{2, 2, 4}, Point3{3, 3, 6}};
    const auto samples = sampleUniform(*piecewiseBezier(cp), 6);
    const FrenetFrames plain = frenetFrames(samples);
    EXPECT_EQ(plain.fallbacks, samples.size());
    const Vec3 axis = axisPerpendicular(samples[0].tangent);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        expectOrthonormalRightHanded(plain.frames[i], 1e-12, "line", i);
        EXPECT_LE(maxAbs(plain.frames[i].normal - axis), 1e-12);
    }
    const Vec3 up{0, 0, 1};
    const FrenetFrames given = frenetFrames(samples, up);
    const Vec3& t = samples[0].tangent;
    const Vec3 expected = unit(up - glm::dot(up, t) * t);
    for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_LE(maxAbs(given.frames[i].normal - expected), 1e-12);
    // A single point: finite frames all the same.
    const std::vector<Point3> still(4, Point3{1, 2, 3});
    const FrenetFrames point = frenetFrames(sampleUniform(*piecewiseBezier(still), 4));
    for (std::size_t i = 0; i < point.frames.size(); ++i)
        expectOrthonormalRightHanded(point.frames[i], 1e-12, "point", i);
    EXPECT_TRUE(frenetFrames(std::vector<CurveSample>{}).frames.empty());
}

}  // namespace
}  // namespace swept::test
