// Properties of the course's frames (frame/course_frames.h): the recursion
// written out here, B = +z in the plane, the loop correction and its test,
// and the fallbacks where the course's program writes NaN.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "frame_test_helpers.h"
#include "swept/frame/course_frames.h"

namespace swept::test {
namespace {

TEST(CourseFrames, FollowTheRecursion) {
    // N_i = normalize(B_{i-1} × T_i), B_i = normalize(T_i × N_i), B_{-1} = seed.
    Rng rng(801);
    for (int trial = 0; trial < 500; ++trial) {
        const auto cp = randomPoints(rng, 3 * static_cast<std::size_t>(rng.integer(1, 4)) + 1);
        const auto samples = sampleUniform(*piecewiseBezier(cp), static_cast<std::uint32_t>(rng.integer(2, 20)));
        CourseFrameParams params;
        if (trial % 2 == 1) params.seedBinormal = rng.unitVector();
        const CourseFrames c = courseFrames(samples, params);
        ASSERT_EQ(c.frames.size(), samples.size());
        EXPECT_FALSE(c.closed);
        EXPECT_EQ(c.fallbacks, 0u);
        Vec3 b = params.seedBinormal;
        for (std::size_t i = 0; i < samples.size(); ++i) {
            const Vec3& t = samples[i].tangent;
            const Vec3 n = unit(glm::cross(b, t));
            b = unit(glm::cross(t, n));
            const Frame& f = c.frames[i];
            expectOrthonormalRightHanded(f, 1e-12, "course", i);
            EXPECT_EQ(f.tangent, t);
            EXPECT_EQ(f.origin, samples[i].position);
            EXPECT_LE(maxAbs(f.normal - n), 1e-12) << "sample " << i;
            EXPECT_LE(maxAbs(f.binormal - b), 1e-12) << "sample " << i;
        }
    }
}

TEST(CourseFrames, XYPlaneCurvesKeepBinormalPlusZ) {
    Rng rng(802);
    for (int trial = 0; trial < 500; ++trial) {
        auto cp = randomPoints(rng, 3 * static_cast<std::size_t>(rng.integer(1, 4)) + 1);
        for (Point3& p : cp) p.z = 0.0;
        const auto samples = sampleUniform(*piecewiseBezier(cp), static_cast<std::uint32_t>(rng.integer(1, 20)));
        const CourseFrames c = courseFrames(samples);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            // Exactly +z on an open curve, and N = z × T, the left normal.
            EXPECT_EQ(c.frames[i].binormal, (Vec3{0, 0, 1})) << "sample " << i;
            EXPECT_LE(maxAbs(c.frames[i].normal - glm::cross(Vec3{0, 0, 1}, samples[i].tangent)), 4e-16);
        }
    }
    // Circles (the course's analytic circle: N toward the centre, B = +z),
    // which are loops, so the correction runs but turns by (almost) nothing.
    for (double radius : {1.0, 3.0, 0.0}) {
        const auto samples = sampleCircle(Circle{{0.5, 0.5}, radius}, 24);
        const CourseFrames c = courseFrames(samples);
        EXPECT_TRUE(c.closed);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            EXPECT_LE(maxAbs(c.frames[i].binormal - Vec3{0, 0, 1}), 1e-12);
            const double theta = 2.0 * M_PI * static_cast<double>(i) / 24.0;
            EXPECT_LE(maxAbs(c.frames[i].normal - Vec3{-std::cos(theta), -std::sin(theta), 0.0}), 1e-12);
        }
    }
}

TEST(CourseFrames, LoopCorrectionMakesTheEndsMeet) {
    Rng rng(803);
    for (int trial = 0; trial < 400; ++trial) {
        const auto cp = trial % 2 == 0 ? closedLoop(randomPoints(rng, static_cast<std::size_t>(rng.integer(4, 9))))
                                       : wobblyLoopPoints(rng, static_cast<std::size_t>(rng.integer(5, 9)), 0.6);
        const auto samples = sampleUniform(*uniformCubicBSpline(cp), static_cast<std::uint32_t>(rng.integer(4, 24)));
        const CourseFrames a = courseFrames(samples, openLoops<CourseFrameParams>());
        const CourseFrames b = courseFrames(samples);
        EXPECT_FALSE(a.closed);
        ASSERT_TRUE(b.closed);
        const std::size_t n = samples.size();
        // α = atan2(N_0·B_{n-1}, N_0·N_{n-1}) of the uncorrected frames.
        const Frame& f0 = a.frames.front();
        const Frame& fl = a.frames.back();
        const double alpha = std::atan2(glm::dot(f0.normal, fl.binormal), glm::dot(f0.normal, fl.normal));
        EXPECT_NEAR(b.closureAngle, alpha, 1e-12);
        for (std::size_t i = 0; i < n; ++i) {
            const Frame expected =
                rotateAboutTangent(a.frames[i], alpha * static_cast<double>(i) / static_cast<double>(n - 1));
            EXPECT_LE(maxAbs(b.frames[i].normal - expected.normal), 1e-12) << "sample " << i;
            EXPECT_LE(maxAbs(b.frames[i].binormal - expected.binormal), 1e-12) << "sample " << i;
            expectOrthonormalRightHanded(b.frames[i], 1e-12, "course loop", i);
        }
        // The last frame equals the first.
        EXPECT_LE(maxAbs(b.frames.back().tangent - b.frames.front().tangent), 1e-12);
        EXPECT_LE(maxAbs(b.frames.back().normal - b.frames.front().normal), 1e-12) << "trial " << trial;
        EXPECT_LE(maxAbs(b.frames.back().binormal - b.frames.front().binormal), 1e-12) << "trial " << trial;
    }
}

TEST(CourseFrames, OpenCurvesAreLeftUnchanged) {
    Rng rng(804);
    for (int trial = 0; trial < 300; ++trial) {
        const auto cp = randomPoints(rng, static_cast<std::size_t>(rng.integer(4, 9)));
        const auto samples = sampleUniform(*uniformCubicBSpline(cp), 10);
        const CourseFrames a = courseFrames(samples, openLoops<CourseFrameParams>());
        const CourseFrames b = courseFrames(samples);
        EXPECT_FALSE(b.closed);
        EXPECT_EQ(b.closureAngle, 0.0);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            EXPECT_EQ(a.frames[i].normal, b.frames[i].normal);
            EXPECT_EQ(a.frames[i].binormal, b.frames[i].binormal);
        }
    }
}

TEST(CourseFrames, LoopTestIsTheCoursesApprox) {
    // Squared differences below 1e-8 count as closed (the course's approx):
    // 3.2e-9 is corrected, 3.2e-7 is not (reference README §8.5).
    Rng rng(805);
    const auto base = sampleUniform(*uniformCubicBSpline(wobblyLoopPoints(rng, 7, 0.5)), 12);
    for (double gap2 : {3.2e-9, 3.2e-7}) {
        for (int what = 0; what < 2; ++what) {
            auto samples = base;
            // Perpendicular to the tangent, so the whole gap shows in T.
            const Vec3 e = axisPerpendicular(samples.back().tangent);
            if (what == 0) {
                samples.back().position += std::sqrt(gap2) * e;
            } else {
                samples.back().tangent = unit(samples.back().tangent + std::sqrt(gap2) * e);
            }
            const CourseFrames c = courseFrames(samples);
            EXPECT_EQ(c.closed, gap2 < 1e-8) << (what == 0 ? "position" : "tangent") << " gap^2 " << gap2;
        }
    }
    // A loop that closes with a corner is not corrected.
    std::vector<Point3> corner = {Point3{0, 0, 0}, Point3{1, 0, 0}, Point3{2, 1, 0.5}, Point3{2, 2, 0},
                                  Point3{1, 2, 1}, Point3{0, 1, 0}, Point3{0, 0, 0}};
    const CourseFrames c = courseFrames(sampleUniform(*piecewiseBezier(corner), 10));
    EXPECT_FALSE(c.closed);
}

TEST(CourseFrames, FirstTangentAlongZFallsBack) {
    // T_0 = +z is parallel to the seed binormal: the course writes NaN; here
    // N_0 comes from seed +y, N_0 = normalize(y × z) = x, and B_0 = z × x = y.
    const std::vector<Point3> cp = {Point3{0, 0, 0}, Point3{0, 0, 1}, Point3{1, 0, 2}, Point3{1, 1, 3}};
    const auto samples = sampleUniform(*piecewiseBezier(cp), 10);
    ASSERT_EQ(samples[0].tangent, (Vec3{0, 0, 1}));
    const CourseFrames c = courseFrames(samples);
    EXPECT_EQ(c.fallbacks, 1u);
    EXPECT_EQ(c.frames[0].normal, (Vec3{1, 0, 0}));
    EXPECT_EQ(c.frames[0].binormal, (Vec3{0, 1, 0}));
    for (std::size_t i = 0; i < samples.size(); ++i) expectOrthonormalRightHanded(c.frames[i], 1e-12, "course", i);
    // Along -z as well; and with seed +y and T_0 = +y both the seed and the
    // +y fallback fail, which leaves the +x fallback.
    const std::vector<Point3> down = {Point3{0, 0, 0}, Point3{0, 0, -1}, Point3{1, 0, -2}, Point3{1, 1, -3}};
    const CourseFrames d = courseFrames(sampleUniform(*piecewiseBezier(down), 10));
    EXPECT_EQ(d.fallbacks, 1u);
    for (std::size_t i = 0; i < d.frames.size(); ++i) expectOrthonormalRightHanded(d.frames[i], 1e-12, "course", i);
    CourseFrameParams ySeed;
    ySeed.seedBinormal = {0, 1, 0};
    const std::vector<Point3> alongY = {Point3{0, 0, 0}, Point3{0, 1, 0}, Point3{1, 2, 0.5}, Point3{1, 3, 1}};
    const CourseFrames e = courseFrames(sampleUniform(*piecewiseBezier(alongY), 10), ySeed);
    EXPECT_EQ(e.fallbacks, 1u);
    // Seed +y along T_0 = +y: y × y = 0 and the +y fallback fails too, so N_0 = x × y = z.
    EXPECT_EQ(e.frames[0].normal, (Vec3{0, 0, 1}));
    EXPECT_EQ(e.frames[0].binormal, (Vec3{1, 0, 0}));
    for (std::size_t i = 0; i < e.frames.size(); ++i) expectOrthonormalRightHanded(e.frames[i], 1e-12, "course", i);
}

TEST(CourseFrames, LaterTangentAlongThePreviousBinormalKeepsTheNormal) {
    // A planar first piece (B = +z), then a corner whose leaving tangent is
    // +z: B_{i-1} × T_i = 0, so N_i is the previous normal made
    // perpendicular to T_i (it already is).
    const std::vector<Point3> cp = {Point3{0, 0, 0}, Point3{1, 0, 0}, Point3{2, 1, 0}, Point3{3, 1, 0},
                                    Point3{3, 1, 1}, Point3{4, 1, 2}, Point3{4, 2, 3}};
    const auto samples = sampleUniform(*piecewiseBezier(cp), 8);
    ASSERT_EQ(samples[8].tangent, (Vec3{0, 0, 1}));
    const CourseFrames c = courseFrames(samples);
    EXPECT_EQ(c.fallbacks, 1u);
    EXPECT_LE(maxAbs(c.frames[8].normal - c.frames[7].normal), 1e-15);
    for (std::size_t i = 0; i < samples.size(); ++i) expectOrthonormalRightHanded(c.frames[i], 1e-12, "course", i);
}

TEST(CourseFrames, InitialNormalIsHonoured) {
    Rng rng(806);
    for (int trial = 0; trial < 300; ++trial) {
        const auto samples = sampleUniform(*uniformCubicBSpline(randomPoints(rng, 6)), 8);
        CourseFrameParams params;
        const Vec3 up = rng.point(-1, 1);
        params.initialNormal = up;
        const CourseFrames c = courseFrames(samples, params);
        const Vec3& t = samples[0].tangent;
        EXPECT_LE(maxAbs(c.frames[0].normal - unit(up - glm::dot(up, t) * t)), 1e-12);
        for (std::size_t i = 0; i < samples.size(); ++i) expectOrthonormalRightHanded(c.frames[i], 1e-12, "course", i);
    }
}

}  // namespace
}  // namespace swept::test
