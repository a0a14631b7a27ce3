#include "swept/view/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>

#include "test_support.h"

namespace swept {
namespace {

using test::Rng;

OrbitCamera randomCamera(Rng& rng) {
    OrbitCamera c;
    c.target = {rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)};
    c.distance = rng.uniform(0.5, 50);
    c.azimuthDeg = rng.uniform(0, 360);
    c.elevationDeg = rng.uniform(-80, 80);
    c.fovyDeg = rng.uniform(20, 70);
    return c;
}

TEST(Camera, DefaultLooksDownMinusZFromPlusZ) {
    OrbitCamera c;
    c.distance = 3.0;
    EXPECT_NEAR(glm::length(c.eye() - Point3{0, 0, 3}), 0.0, 1e-15);
    EXPECT_NEAR(glm::length(c.forward() - Vec3{0, 0, -1}), 0.0, 1e-15);
    EXPECT_NEAR(glm::length(c.up() - Vec3{0, 1, 0}), 0.0, 1e-15);
}

TEST(Camera, BasisIsOrthonormalAndRightHanded) {
    Rng rng(11);
    for (int i = 0; i < 1000; ++i) {
        const OrbitCamera c = randomCamera(rng);
        EXPECT_NEAR(glm::length(c.forward()), 1.0, 1e-14);
        EXPECT_NEAR(glm::length(c.right()), 1.0, 1e-14);
        EXPECT_NEAR(glm::length(c.up()), 1.0, 1e-14);
        EXPECT_NEAR(glm::dot(c.forward(), c.right()), 0.0, 1e-14);
        EXPECT_NEAR(glm::dot(glm::cross(c.right(), c.up()), -c.forward()), 1.0, 1e-14);
        EXPECT_GE(c.up().y, 0.0);  // never upside down
    }
}

// The projection and the ray are inverse to each other, and both agree with
// the GL matrices the renderer uses.
TEST(Camera, RayThroughProjectedPointHitsIt) {
    Rng rng(12);
    for (int i = 0; i < 1000; ++i) {
        const OrbitCamera c = randomCamera(rng);
        const double w = rng.uniform(100, 2000), h = rng.uniform(100, 2000);
        const Point3 p = c.target + Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)} * c.distance * 0.3;
        const ScreenPoint s = projectToScreen(c, p, w, h);
        ASSERT_GT(s.depth, 0.0);
        const Ray r = rayThroughPixel(c, s.pixel.x, s.pixel.y, w, h);
        const Vec3 toP = p - r.origin;
        const double along = glm::dot(toP, r.direction);
        EXPECT_NEAR(glm::length(toP - along * r.direction), 0.0, 1e-9 * c.distance);

        const glm::dvec4 clip = c.projection(w / h) * c.view() * glm::dvec4(p, 1.0);
        const double ndcX = clip.x / clip.w, ndcY = clip.y / clip.w;
        EXPECT_NEAR(0.5 * (ndcX + 1.0) * w, s.pixel.x, 1e-7 * w);
        EXPECT_NEAR(0.5 * (1.0 - ndcY) * h, s.pixel.y, 1e-7 * h);
    }
}

TEST(Camera, FramedBoxIsInsideTheViewAtEveryAngle) {
    Rng rng(13);
    for (int i = 0; i < 300; ++i) {
        Box3 box;
        const Point3 a{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
        box.include(a);
        box.include(a + Vec3{rng.uniform(1, 5), rng.uniform(1, 5), rng.uniform(1, 5)});
        const double aspect = rng.uniform(0.3, 3.0);
        const OrbitCamera c = frameBox(box, rng.uniform(0, 360), rng.uniform(-80, 80), aspect);
        const double h = 1000, w = aspect * h;
        double minX = w, maxX = 0, minY = h, maxY = 0;
        for (int k = 0; k < 8; ++k) {
            const Point3 corner{k & 1 ? box.hi.x : box.lo.x, k & 2 ? box.hi.y : box.lo.y, k & 4 ? box.hi.z : box.lo.z};
            const ScreenPoint s = projectToScreen(c, corner, w, h);
            ASSERT_GT(s.depth, 0.0);
            EXPECT_GE(s.pixel.x, 0.0);
            EXPECT_LE(s.pixel.x, w);
            EXPECT_GE(s.pixel.y, 0.0);
            EXPECT_LE(s.pixel.y, h);
            minX = std::min(minX, s.pixel.x);
            maxX = std::max(maxX, s.pixel.x);
            minY = std::min(minY, s.pixel.y);
            maxY = std::max(maxY, s.pixel.y);
        }
        // Not absurdly far either: the box spans a fair part of the view.
        EXPECT_GT(std::max(maxX - minX, maxY - minY), 0.3 * std::min(w, h));
    }
}

TEST(Camera, PanMovesTheTargetPointWithThePointer) {
    Rng rng(14);
    for (int i = 0; i < 300; ++i) {
        OrbitCamera c = randomCamera(rng);
        const double w = 800, h = 600;
        const Point3 anchor = c.target;
        const ScreenPoint before = projectToScreen(c, anchor, w, h);
        const double dx = rng.uniform(-100, 100), dy = rng.uniform(-100, 100);
        pan(c, dx, dy, h);
        const ScreenPoint after = projectToScreen(c, anchor, w, h);
        EXPECT_NEAR(after.pixel.x - before.pixel.x, dx, 1e-6);
        EXPECT_NEAR(after.pixel.y - before.pixel.y, dy, 1e-6);
    }
}

TEST(Camera, OrbitWrapsAzimuthAndClampsElevation) {
    OrbitCamera c;
    orbit(c, -30.0, 200.0);
    EXPECT_DOUBLE_EQ(c.azimuthDeg, 330.0);
    EXPECT_LT(c.elevationDeg, 90.0);
    EXPECT_GT(c.up().y, 0.0);
    orbit(c, 750.0, -400.0);
    EXPECT_NEAR(c.azimuthDeg, 0.0, 1e-12);
    EXPECT_GT(c.elevationDeg, -90.0);
    const double d = c.distance;
    zoom(c, 2.0);
    EXPECT_DOUBLE_EQ(c.distance, d / 2.0);
    zoom(c, 0.0);  // ignored
    EXPECT_DOUBLE_EQ(c.distance, d / 2.0);
}

}  // namespace
}  // namespace swept
