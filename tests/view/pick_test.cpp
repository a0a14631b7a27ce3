#include "swept/view/pick.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "test_support.h"

namespace swept {
namespace {

using test::Rng;

SwpObject curve(ObjectKind kind, std::vector<Point3> points) {
    SwpObject o;
    o.kind = kind;
    o.name = "c";
    o.steps = 4;
    o.points = std::move(points);
    return o;
}

OrbitCamera camera(double azimuth, double elevation) {
    OrbitCamera c;
    c.distance = 10.0;
    orbit(c, azimuth, elevation);
    return c;
}

constexpr Viewport kView{640.0, 480.0};

TEST(Pick, FindsThePointUnderThePointer) {
    SwpModel m;
    m.objects.push_back(curve(ObjectKind::Bez3, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1}}));
    const OrbitCamera c = camera(25, 15);
    for (std::size_t i = 0; i < 4; ++i) {
        const ScreenPoint s = projectToScreen(c, m.objects[0].points[i], kView.width, kView.height);
        const auto pick = pickControlPoint(m, c, s.pixel + glm::dvec2{2.0, -1.0}, kView, 8.0);
        ASSERT_TRUE(pick) << i;
        EXPECT_EQ(pick->ref, (PointRef{0, i}));
        EXPECT_NEAR(pick->pixelDistance, std::sqrt(5.0), 1e-9);
    }
}

TEST(Pick, NothingOutsideTheRadius) {
    SwpModel m;
    m.objects.push_back(curve(ObjectKind::Bez2, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}));
    const OrbitCamera c = camera(0, 0);
    const ScreenPoint s = projectToScreen(c, {3, 0, 0}, kView.width, kView.height);
    EXPECT_FALSE(pickControlPoint(m, c, s.pixel + glm::dvec2{0.0, 30.0}, kView, 10.0));
    EXPECT_TRUE(pickControlPoint(m, c, s.pixel + glm::dvec2{0.0, 9.0}, kView, 10.0));
}

TEST(Pick, NearestInDepthWinsATie) {
    // Two points on one line of sight: both project to the same pixel.
    OrbitCamera c = camera(40, 20);
    const Point3 near = c.target + 2.0 * (c.eye() - c.target) / 5.0 * 0.5;
    const Point3 far = c.target - 1.5 * c.forward();
    SwpModel m;
    m.objects.push_back(curve(ObjectKind::Bez3, {far, {5, 5, 5}, {6, 5, 5}, {7, 5, 5}}));
    m.objects.push_back(curve(ObjectKind::Bez3, {{-5, 5, 5}, {-6, 5, 5}, near, {-7, 5, 5}}));
    const ScreenPoint s = projectToScreen(c, c.target, kView.width, kView.height);
    const auto pick = pickControlPoint(m, c, s.pixel, kView, 10.0);
    ASSERT_TRUE(pick);
    EXPECT_EQ(pick->ref, (PointRef{1, 2}));
    // Hidden, the near one leaves the far one.
    const std::vector<bool> visible{true, false};
    const auto hidden = pickControlPoint(m, c, s.pixel, kView, 10.0, &visible);
    ASSERT_TRUE(hidden);
    EXPECT_EQ(hidden->ref, (PointRef{0, 0}));
}

TEST(Pick, NeverBehindTheEye) {
    OrbitCamera c = camera(0, 0);
    SwpModel m;
    const Point3 behind = c.eye() - 3.0 * c.forward();
    m.objects.push_back(curve(ObjectKind::Bez3, {behind, behind, behind, behind}));
    for (double x = 0; x < kView.width; x += 40)
        for (double y = 0; y < kView.height; y += 40) EXPECT_FALSE(pickControlPoint(m, c, {x, y}, kView, 50.0));
}

TEST(Drag, ThreeDPointStaysInTheViewPlaneAndFollowsThePointer) {
    Rng rng(11);
    for (int trial = 0; trial < 200; ++trial) {
        OrbitCamera c;
        c.distance = rng.uniform(3, 20);
        c.target = rng.point(-2, 2);
        orbit(c, rng.uniform(0, 360), rng.uniform(-70, 70));
        const Point3 p = c.target + rng.point(-1, 1);
        const ScreenPoint s = projectToScreen(c, p, kView.width, kView.height);
        const glm::dvec2 from = s.pixel + glm::dvec2{rng.uniform(-3, 3), rng.uniform(-3, 3)};
        const glm::dvec2 to = from + glm::dvec2{rng.uniform(-100, 100), rng.uniform(-100, 100)};
        const auto q = dragPoint(c, p, from, to, kView, false);
        ASSERT_TRUE(q);
        // Same depth: in the plane through p facing the camera.
        EXPECT_NEAR(glm::dot(*q - p, c.forward()), 0.0, 1e-9);
        // The grab offset is kept: the point moves by the pointer's motion.
        const ScreenPoint moved = projectToScreen(c, *q, kView.width, kView.height);
        EXPECT_NEAR(glm::length((moved.pixel - s.pixel) - (to - from)), 0.0, 1e-6);
    }
}

TEST(Drag, PlanarPointStaysInZZero) {
    Rng rng(12);
    for (int trial = 0; trial < 200; ++trial) {
        OrbitCamera c;
        c.distance = rng.uniform(3, 20);
        orbit(c, rng.uniform(0, 360), rng.uniform(-80, 80));
        const Point3 p{rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0};
        const ScreenPoint s = projectToScreen(c, p, kView.width, kView.height);
        const glm::dvec2 to = s.pixel + glm::dvec2{rng.uniform(-50, 50), rng.uniform(-50, 50)};
        const auto q = dragPoint(c, p, s.pixel, to, kView, true);
        if (!q) continue;  // the ray may miss z = 0 above the horizon
        EXPECT_EQ(q->z, 0.0);
        // Where the plane is not seen edge-on, the point lands under the pointer.
        if (std::abs(c.forward().z) >= 0.1) {
            const ScreenPoint moved = projectToScreen(c, *q, kView.width, kView.height);
            EXPECT_NEAR(glm::length(moved.pixel - to), 0.0, 1e-6);
        }
    }
}

TEST(Drag, PlanarPointSeenEdgeOnIsProjected) {
    // At elevation 0 and azimuth 90 the view looks along -x: z = 0 is edge-on.
    const OrbitCamera c = camera(90, 0);
    EXPECT_NEAR(c.forward().z, 0.0, 1e-12);
    const Plane plane = dragPlane(c, {0.5, 0.5, 0.0}, true);
    EXPECT_NEAR(glm::length(plane.normal - c.forward()), 0.0, 1e-12);
    const ScreenPoint s = projectToScreen(c, {0.5, 0.5, 0.0}, kView.width, kView.height);
    const auto q = dragPoint(c, {0.5, 0.5, 0.0}, s.pixel, s.pixel + glm::dvec2{40.0, -20.0}, kView, true);
    ASSERT_TRUE(q);
    EXPECT_EQ(q->z, 0.0);
    EXPECT_GT(q->y, 0.5);  // dragged up
}

TEST(Plane, IntersectionOnlyInFront) {
    const Ray ray{{0, 0, 5}, {0, 0, -1}};
    const auto hit = intersect(ray, Plane{{0, 0, 1}, {0, 0, 1}});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(glm::length(*hit - Point3{0, 0, 1}), 0.0, 1e-15);
    EXPECT_FALSE(intersect(ray, Plane{{0, 0, 7}, {0, 0, 1}}));
    EXPECT_FALSE(intersect(ray, Plane{{0, 0, 0}, {1, 0, 0}}));
}

}  // namespace
}  // namespace swept
