// The render camera: fitting the model's projected box, zoom, target,
// orthographic projection, up axis and named views, checked by projecting
// the box's corners.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "swept/view/camera.h"
#include "test_support.h"

namespace swept {
namespace {

using test::Rng;

constexpr double kWidth = 640.0;

/// The projected box of the corners in pixels.
struct Projected {
    glm::dvec2 lo{1e300}, hi{-1e300};
    [[nodiscard]] glm::dvec2 size() const { return hi - lo; }
    [[nodiscard]] glm::dvec2 centre() const { return 0.5 * (lo + hi); }
};

Point3 corner(const Box3& b, int k) {
    return {(k & 1) ? b.hi.x : b.lo.x, (k & 2) ? b.hi.y : b.lo.y, (k & 4) ? b.hi.z : b.lo.z};
}

/// Where the render's matrices put a point, in pixels (y down): what the GPU
/// draws, independent of projectToScreen.
glm::dvec2 throughMatrices(const OrbitCamera& c, const Point3& p, double w, double h) {
    const glm::dvec4 clip = c.projection(w / h) * c.view() * glm::dvec4(p, 1.0);
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return {0.5 * (ndc.x + 1.0) * w, 0.5 * (1.0 - ndc.y) * h};
}

Projected project(const OrbitCamera& c, const Box3& b, double w, double h) {
    Projected p;
    for (int k = 0; k < 8; ++k) {
        const glm::dvec2 s = throughMatrices(c, corner(b, k), w, h);
        p.lo = glm::min(p.lo, s);
        p.hi = glm::max(p.hi, s);
    }
    return p;
}

Box3 randomBox(Rng& rng) {
    const Point3 c = rng.point(-10, 10);
    const Vec3 half{std::exp(rng.uniform(-3, 2)), std::exp(rng.uniform(-3, 2)), std::exp(rng.uniform(-3, 2))};
    return {c - half, c + half};
}

CameraSetup randomSetup(Rng& rng) {
    CameraSetup s;
    s.azimuthDeg = rng.uniform(0, 360);
    s.elevationDeg = rng.uniform(-90, 90);
    s.up = rng.integer(0, 1) ? UpAxis::Z : UpAxis::Y;
    s.orthographic = rng.integer(0, 1) == 1;
    return s;
}

/// The share of the limiting dimension the projection fills.
double fillOf(const Projected& p, double w, double h) { return std::max(p.size().x / w, p.size().y / h); }

TEST(CameraFit, ProjectedBoxFills85PercentFromAnyView) {
    Rng rng(2026);
    for (int trial = 0; trial < 2000; ++trial) {
        const Box3 box = randomBox(rng);
        const CameraSetup setup = randomSetup(rng);
        const double h = kWidth / rng.uniform(0.4, 2.5);
        const OrbitCamera c = placeCamera(setup, box, kWidth / h);
        const Projected p = project(c, box, kWidth, h);
        EXPECT_NEAR(fillOf(p, kWidth, h), 0.85, 0.02) << "trial " << trial;
        // Centred, so that the 15 % to spare is shared by both sides.
        EXPECT_NEAR(p.centre().x, 0.5 * kWidth, 1e-6 * kWidth) << "trial " << trial;
        EXPECT_NEAR(p.centre().y, 0.5 * h, 1e-6 * h) << "trial " << trial;
        // Every corner in front of the eye, within the depth range.
        for (int k = 0; k < 8; ++k) {
            const glm::dvec4 clip = c.projection(kWidth / h) * c.view() * glm::dvec4(corner(box, k), 1.0);
            EXPECT_LT(std::abs(clip.z / clip.w), 1.0) << "trial " << trial << " corner " << k;
        }
    }
}

TEST(CameraFit, ProjectToScreenAgreesWithTheMatrices) {
    Rng rng(7);
    for (int trial = 0; trial < 500; ++trial) {
        const Box3 box = randomBox(rng);
        const OrbitCamera c = placeCamera(randomSetup(rng), box, 4.0 / 3.0);
        const Point3 p = corner(box, rng.integer(0, 7));
        const glm::dvec2 a = projectToScreen(c, p, 640, 480).pixel, b = throughMatrices(c, p, 640, 480);
        EXPECT_NEAR(glm::length(a - b), 0.0, 1e-6) << "trial " << trial;
        // A pixel's ray passes through the point that lands on it.
        const Ray r = rayThroughPixel(c, a.x, a.y, 640, 480);
        const Vec3 off = p - r.origin;
        EXPECT_NEAR(glm::length(off - glm::dot(off, r.direction) * r.direction), 0.0, 1e-7 * glm::length(off) + 1e-9)
            << "trial " << trial;
    }
}

TEST(CameraFit, ZoomScalesTheProjectionAboutTheCentre) {
    Rng rng(99);
    for (int trial = 0; trial < 500; ++trial) {
        const Box3 box = randomBox(rng);
        CameraSetup setup = randomSetup(rng);
        const Projected base = project(placeCamera(setup, box, 1.5), box, 600, 400);
        setup.zoom = std::exp(rng.uniform(-1.5, 1.5));
        const Projected zoomed = project(placeCamera(setup, box, 1.5), box, 600, 400);
        EXPECT_NEAR(zoomed.size().x, setup.zoom * base.size().x, 1e-7 * zoomed.size().x) << "trial " << trial;
        EXPECT_NEAR(zoomed.size().y, setup.zoom * base.size().y, 1e-7 * zoomed.size().y) << "trial " << trial;
        EXPECT_NEAR(glm::length(zoomed.centre() - glm::dvec2(300, 200)), 0.0, 1e-5) << "trial " << trial;
    }
}

TEST(CameraFit, TargetStaysAtTheCentreAndTheBoxStaysInside) {
    Rng rng(5);
    for (int trial = 0; trial < 500; ++trial) {
        const Box3 box = randomBox(rng);
        CameraSetup setup = randomSetup(rng);
        setup.target = box.lo + glm::dvec3(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)) * (box.hi - box.lo);
        const OrbitCamera c = placeCamera(setup, box, 1.0);
        EXPECT_NEAR(glm::length(throughMatrices(c, *setup.target, 500, 500) - glm::dvec2(250, 250)), 0.0, 1e-6);
        const Projected p = project(c, box, 500, 500);
        // The farthest corner reaches 85 % of the way to the nearer edge.
        const double reach = std::max({250 - p.lo.x, p.hi.x - 250, 250 - p.lo.y, p.hi.y - 250});
        EXPECT_NEAR(reach, 0.85 * 250, 0.02 * 250) << "trial " << trial;
    }
}

TEST(CameraFit, OrthographicKeepsParallelLinesParallel) {
    Rng rng(31);
    for (int trial = 0; trial < 300; ++trial) {
        const Box3 box = randomBox(rng);
        CameraSetup setup = randomSetup(rng);
        setup.orthographic = true;
        const OrbitCamera c = placeCamera(setup, box, 4.0 / 3.0);
        // The box's four edges along each axis project to parallel segments
        // of equal length.
        for (int axis = 0; axis < 3; ++axis) {
            const int bit = 1 << axis;
            std::vector<glm::dvec2> edges;
            for (int k = 0; k < 8; ++k)
                if (!(k & bit))
                    edges.push_back(throughMatrices(c, corner(box, k | bit), 640, 480) -
                                    throughMatrices(c, corner(box, k), 640, 480));
            for (const glm::dvec2& d : edges)
                EXPECT_NEAR(glm::length(d - edges[0]), 0.0, 1e-7 * (glm::length(edges[0]) + 1.0))
                    << "trial " << trial << " axis " << axis;
        }
    }
    // In perspective they converge: the same check fails for a box seen
    // from near by.
    CameraSetup setup;
    const Box3 cube{Point3(-1.0), Point3(1.0)};
    const OrbitCamera c = placeCamera(setup, cube, 1.0);
    const glm::dvec2 a = throughMatrices(c, corner(cube, 1), 500, 500) - throughMatrices(c, corner(cube, 0), 500, 500);
    const glm::dvec2 b = throughMatrices(c, corner(cube, 5), 500, 500) - throughMatrices(c, corner(cube, 4), 500, 500);
    EXPECT_GT(glm::length(a - b), 1.0);
}

TEST(CameraFit, UpAxisIsUpInThePicture) {
    Rng rng(3);
    for (const UpAxis up : {UpAxis::Y, UpAxis::Z}) {
        const Vec3 worldUp = up == UpAxis::Z ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
        for (int trial = 0; trial < 300; ++trial) {
            const Box3 box = randomBox(rng);
            CameraSetup setup = randomSetup(rng);
            setup.up = up;
            setup.elevationDeg = rng.uniform(-85, 85);
            const OrbitCamera c = placeCamera(setup, box, 1.0);
            const Point3 p = box.center();
            const glm::dvec2 a = throughMatrices(c, p, 500, 500);
            const glm::dvec2 b = throughMatrices(c, p + 1e-3 * glm::length(box.hi - box.lo) * worldUp, 500, 500);
            // Up the picture (y down in pixels), with the picture's x axis
            // level: the horizon is horizontal.
            EXPECT_LT(b.y, a.y) << "trial " << trial;
            EXPECT_NEAR(glm::dot(c.right(), worldUp), 0.0, 1e-15) << "trial " << trial;
            EXPECT_GT(glm::dot(c.up(), worldUp), 0.0) << "trial " << trial;
        }
    }
}

TEST(CameraFit, NamedViews) {
    for (const UpAxis up : {UpAxis::Y, UpAxis::Z}) {
        const Vec3 worldUp = up == UpAxis::Z ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
        auto camera = [&](const char* name) {
            const NamedView* v = std::find_if(std::begin(kNamedViews), std::end(kNamedViews),
                                              [&](const NamedView& n) { return std::string(n.name) == name; });
            CameraSetup s;
            s.azimuthDeg = v->azimuthDeg;
            s.elevationDeg = v->elevationDeg;
            s.up = up;
            return placeCamera(s, Box3{Point3(-1.0), Point3(1.0)}, 1.0);
        };
        // Front: +x to the right, the up axis up, looking horizontally.
        const OrbitCamera front = camera("front");
        EXPECT_NEAR(glm::length(front.right() - Vec3{1, 0, 0}), 0.0, 1e-15);
        EXPECT_NEAR(glm::length(front.up() - worldUp), 0.0, 1e-15);
        // Side: from +x.
        EXPECT_NEAR(glm::length(camera("side").forward() - Vec3{-1, 0, 0}), 0.0, 1e-15);
        // Top: straight down the up axis, +x still to the right.
        const OrbitCamera top = camera("top");
        EXPECT_NEAR(glm::length(top.forward() + worldUp), 0.0, 1e-15);
        EXPECT_NEAR(glm::length(top.right() - Vec3{1, 0, 0}), 0.0, 1e-15);
        // Iso: along the cube's diagonal.
        const Vec3 f = camera("iso").forward();
        EXPECT_NEAR(std::abs(f.x), std::abs(f.y), 1e-12);
        EXPECT_NEAR(std::abs(f.y), std::abs(f.z), 1e-12);
    }
}

}  // namespace
}  // namespace swept
