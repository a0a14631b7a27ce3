// swept/swept.h alone is enough to use the core: this file includes nothing
// else of swept and links swept_core only (not swept_io).
#include "swept/swept.h"

#include <gtest/gtest.h>

#include <vector>

namespace swept {
namespace {

TEST(FrontDoor, CoreHeaderAloneBuildsASweep) {
    // A curve, its samples and frames, a surface and its check: one name
    // from each layer of the core.
    const std::vector<Point3> cp = {{2, 0, 0}, {0, 2, 1}, {-2, 0, 0}, {0, -2, -1}, {2, 0, 0}, {0, 2, 1}, {-2, 0, 0}};
    const std::optional<PiecewiseCubic> path = uniformCubicBSpline(cp);
    ASSERT_TRUE(path);
    const std::vector<CurveSample> samples = sampleUniform(*path, 16);
    EXPECT_EQ(samples.size(), uniformSampleCount(path->pieceCount(), 16));
    const RmfFrames frames = rotationMinimizingFrames(samples);
    EXPECT_TRUE(frames.closed);
    const SurfaceMesh<float> tube = sweepAlong<float>(sampleCircle(Circle{{0, 0}, 0.1}, 12), frames.frames, {});
    const MeshCheck check = checkMesh(tube.mesh);
    EXPECT_TRUE(check.watertight());
    EXPECT_TRUE(judge(check, tube.closed).ok);
}

TEST(FrontDoor, CoreHeaderAloneGivesTheCurveProtocol) {
    // The protocol functions, found by argument-dependent lookup, on an exact
    // NURBS circle and a cubic Bézier.
    const Nurbs circle = nurbsCircle({0, 0, 0}, 2.0);
    const auto d = domainOf(circle);
    EXPECT_NEAR(glm::length(evalAt(circle, 0.5 * (d.lo + d.hi))), 2.0, 1e-15);
    const CubicBezier<Point2> c{{Point2{0, 0}, Point2{1, 1}, Point2{2, 1}, Point2{3, 0}}};
    EXPECT_EQ(derivativeAt(c, 0.0), (Point2{3, 3}));
    EXPECT_EQ(secondDerivativeAt(c, 0.0), (Point2{0, -6}));
    int vertices = 0;
    flattenCubic(c, 1e-3, [&](double, const Point2&) { ++vertices; });
    EXPECT_GT(vertices, 2);
}

}  // namespace
}  // namespace swept
