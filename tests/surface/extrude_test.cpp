// Straight extrusions of contours with holes: closed solids of the right
// genus (Euler characteristic), volume exactly area × depth for the sampled
// polygons, walls that face out of the material whichever way a contour
// runs, creases at corners, caps that share the walls' vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "swept/curve/circle.h"
#include "swept/mesh/check.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/surface/extrude.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// A circle of samples, running counter-clockwise or (reversed) clockwise.
std::vector<CurveSample> circle(const Point2& centre, double r, std::uint32_t n, bool clockwise = false) {
    std::vector<CurveSample> s = sampleCircle(Circle{centre, r}, n);
    if (clockwise) {
        std::reverse(s.begin(), s.end());
        for (CurveSample& c : s) {
            c.tangent = -c.tangent;
            c.tangentIn = -c.tangentIn;
        }
    }
    return s;
}

/// A square of side 2a about the centre as a polyline of samples, corners
/// and all (tangentIn of a corner is the edge arriving there).
std::vector<CurveSample> square(const Point2& centre, double a, bool clockwise = false) {
    std::vector<Point2> corners{{-a, -a}, {a, -a}, {a, a}, {-a, a}};
    if (clockwise) std::reverse(corners.begin(), corners.end());
    std::vector<CurveSample> s;
    for (std::size_t i = 0; i <= 4; ++i) {
        const Point2 p = centre + corners[i % 4];
        const Vec2 out = glm::normalize(corners[(i + 1) % 4] - corners[i % 4]);
        const Vec2 in = glm::normalize(corners[i % 4] - corners[(i + 3) % 4]);
        CurveSample c;
        c.position = Point3(p, 0.0);
        c.tangent = Vec3(out, 0.0);
        c.tangentIn = Vec3(in, 0.0);
        s.push_back(c);
    }
    return s;
}

double polygonArea(const std::vector<CurveSample>& s) {
    std::vector<Point2> p;
    for (const CurveSample& c : s) p.emplace_back(c.position.x, c.position.y);
    p.pop_back();  // the closing sample
    return signedArea(p);
}

void expectSolid(const SurfaceMesh<float>& s, double volume, long euler, const char* what) {
    const MeshCheck c = checkMesh(s.mesh);
    EXPECT_TRUE(s.closed) << what;
    EXPECT_TRUE(c.watertight()) << what;
    EXPECT_EQ(c.nonManifoldEdges, 0u) << what;
    EXPECT_EQ(c.misorientedEdges, 0u) << what;
    EXPECT_EQ(c.invertedFaces, 0u) << what;
    EXPECT_EQ(c.degenerate, 0u) << what;
    EXPECT_NEAR(c.signedVolume, volume, 1e-5 * volume) << what;
    EXPECT_EQ(eulerCharacteristic(s.mesh), euler) << what;
}

TEST(Extrude, ARingIsASolidOfGenusOneWhoseVolumeIsAreaTimesDepth) {
    const std::vector<std::vector<CurveSample>> ring{circle({0, 0}, 2.0, 64), circle({0, 0}, 1.0, 48, true)};
    ExtrudeParams p;
    p.depth = 0.5;
    const double area = polygonArea(ring[0]) + polygonArea(ring[1]);
    EXPECT_GT(area, 0.0);
    expectSolid(extrudeContours<float>(ring, p), area * p.depth, 0, "ring");
}

TEST(Extrude, TwoHolesGiveGenusTwoAndSeparateOutlinesTwoSolids) {
    // A "B": an outline with two holes.
    const std::vector<std::vector<CurveSample>> b{square({0, 0}, 2.0), circle({0, 1}, 0.6, 40, true),
                                                  circle({0, -1}, 0.6, 40, true)};
    ExtrudeParams p;
    p.depth = 0.25;
    const double area = polygonArea(b[0]) + polygonArea(b[1]) + polygonArea(b[2]);
    expectSolid(extrudeContours<float>(b, p), area * p.depth, -2, "B");
    // An "i": two outlines, two spheres' worth of Euler characteristic.
    const std::vector<std::vector<CurveSample>> i{square({0, 0}, 0.5), circle({0, 2}, 0.4, 32)};
    expectSolid(extrudeContours<float>(i, p), (polygonArea(i[0]) + polygonArea(i[1])) * p.depth, 4, "i");
}

TEST(Extrude, AnHWithCollinearCornersIsASolidWithoutFlatTriangles) {
    // The stems' inner sides are on the lines through the bar's ends: the
    // caps must not join three of those points into a triangle of no area.
    const std::vector<Point2> corners{{0, 0}, {1, 0}, {1, 2}, {3, 2}, {3, 0}, {4, 0},
                                      {4, 5}, {3, 5}, {3, 3}, {1, 3}, {1, 5}, {0, 5}};
    std::vector<CurveSample> h;
    for (std::size_t i = 0; i <= corners.size(); ++i) {
        const Point2& a = corners[i % corners.size()];
        const Point2& b = corners[(i + 1) % corners.size()];
        const Point2& before = corners[(i + corners.size() - 1) % corners.size()];
        CurveSample s;
        s.position = Point3(a.x, a.y, 0.0);
        s.tangent = glm::normalize(Vec3(b.x - a.x, b.y - a.y, 0.0));
        s.tangentIn = glm::normalize(Vec3(a.x - before.x, a.y - before.y, 0.0));
        h.push_back(s);
    }
    const std::vector<std::vector<CurveSample>> contours{h};
    ExtrudeParams p;
    p.depth = 0.5;
    expectSolid(extrudeContours<float>(contours, p), 12.0 * p.depth, 2, "H");
}

TEST(Extrude, WallsFaceOutOfTheMaterialWhicheverWayContoursRun) {
    // Even-odd: the hole may run either way; so may the outline.
    for (const bool outerClockwise : {false, true})
        for (const bool innerClockwise : {false, true}) {
            const std::vector<std::vector<CurveSample>> ring{circle({0, 0}, 2.0, 64, outerClockwise),
                                                             circle({0, 0}, 1.0, 48, innerClockwise)};
            ExtrudeParams p;
            p.rule = FillRule::EvenOdd;
            const double area = std::abs(polygonArea(ring[0])) - std::abs(polygonArea(ring[1]));
            expectSolid(extrudeContours<float>(ring, p), area * p.depth, 0, "even-odd ring");
        }
    // Non-zero: an outline running clockwise is still filled, and still
    // faced outward.
    const std::vector<std::vector<CurveSample>> reversed{circle({0, 0}, 1.0, 40, true)};
    expectSolid(extrudeContours<float>(reversed, {}), -polygonArea(reversed[0]), 2, "clockwise disc");
}

TEST(Extrude, CornersKeepTwoNormalsAndSmoothContoursOne) {
    const std::vector<std::vector<CurveSample>> box{square({0, 0}, 1.0)};
    const SurfaceMesh<float> s = extrudeContours<float>(box, {});
    // 4 corners × 2 wall normals, + the caps' two.
    EXPECT_EQ(s.mesh.normals.size(), 10u);
    const std::vector<std::vector<CurveSample>> disc{circle({0, 0}, 1.0, 30)};
    EXPECT_EQ(extrudeContours<float>(disc, {}).mesh.normals.size(), 32u);
    // Every wall normal is horizontal and points away from the centre.
    const Mesh& m = s.mesh;
    for (std::size_t c = 0; c < m.indices.size(); ++c) {
        const glm::vec3 n = m.normals[m.normalIndices[c]];
        if (n.z != 0.0f) continue;
        const glm::vec3 p = m.positions[m.indices[c]];
        EXPECT_GT(glm::dot(glm::vec2(n), glm::vec2(p)), 0.0f);
    }
}

TEST(Extrude, WithoutCapsOnlyWallsAndOpen) {
    const std::vector<std::vector<CurveSample>> disc{circle({0, 0}, 1.0, 30)};
    ExtrudeParams p;
    p.caps = false;
    const SurfaceMesh<float> s = extrudeContours<float>(disc, p);
    EXPECT_FALSE(s.closed);
    EXPECT_EQ(s.mesh.triangleCount(), 60u);
    EXPECT_EQ(checkMesh(s.mesh).boundaryEdges, 60u);
}

TEST(Extrude, CrossingContoursAreMergedAndTinyOnesAreLeftOut) {
    // Two discs that cross: one solid, their union.
    const std::vector<std::vector<CurveSample>> crossing{circle({0, 0}, 1.0, 32), circle({1, 0}, 1.0, 32)};
    const SurfaceMesh<float> merged = extrudeContours<float>(crossing, {});
    const MeshCheck c = checkMesh(merged.mesh);
    EXPECT_TRUE(merged.closed);
    EXPECT_TRUE(c.watertight());
    EXPECT_EQ(c.invertedFaces + c.misorientedEdges + c.degenerate, 0u);
    EXPECT_EQ(eulerCharacteristic(merged.mesh), 2);
    const double disc = polygonArea(crossing[0]);
    EXPECT_GT(c.signedVolume, disc);
    EXPECT_LT(c.signedVolume, 2.0 * disc);
    std::vector<CurveSample> two = circle({0, 0}, 1.0, 2);
    const std::vector<std::vector<CurveSample>> degenerate{two};
    EXPECT_EQ(extrudeContours<float>(degenerate, {}).mesh.triangleCount(), 0u);
}

TEST(Extrude, WindingNumbersCountTurnsAroundThePoint) {
    const std::vector<Point2> ccw{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    const std::vector<Point2> cw{{0, 2}, {2, 2}, {2, 0}, {0, 0}};
    const std::vector<std::vector<Point2>> one{ccw}, twice{ccw, ccw}, opposite{ccw, cw};
    EXPECT_EQ(windingNumber(one, {1, 1}), 1);
    EXPECT_EQ(windingNumber(one, {3, 1}), 0);
    EXPECT_EQ(windingNumber(twice, {1, 1}), 2);
    EXPECT_EQ(windingNumber(opposite, {1, 1}), 0);
    EXPECT_EQ(windingNumber(std::vector<std::vector<Point2>>{cw}, {1, 1}), -1);
}

/// A closed polyline through the corners, each a corner of the samples.
std::vector<CurveSample> polygonSamples(const std::vector<Point2>& corners) {
    std::vector<CurveSample> s;
    const std::size_t n = corners.size();
    for (std::size_t i = 0; i <= n; ++i) {
        CurveSample c;
        c.position = Point3(corners[i % n], 0.0);
        c.tangent = Vec3(glm::normalize(corners[(i + 1) % n] - corners[i % n]), 0.0);
        c.tangentIn = Vec3(glm::normalize(corners[i % n] - corners[(i + n - 1) % n]), 0.0);
        s.push_back(c);
    }
    return s;
}

/// The polygon's sides each moved a distance t inward (to the left of a
/// counter-clockwise polygon), the new corners where neighbouring sides
/// meet: the mitred offset, by intersecting lines, apart from the code.
double insetArea(const std::vector<Point2>& corners, double t) {
    const std::size_t n = corners.size();
    std::vector<Point2> moved;
    for (std::size_t i = 0; i < n; ++i) {
        const Point2 a = corners[(i + n - 1) % n], b = corners[i], c = corners[(i + 1) % n];
        const Point2 u = glm::normalize(b - a), v = glm::normalize(c - b);
        const Point2 nu(-u.y, u.x), nv(-v.y, v.x);
        // a + t nu + s u = b + t nv + r v: solve for s.
        const Point2 p = a + t * nu, q = b + t * nv;
        const double det = u.x * (-v.y) - u.y * (-v.x);
        const double sParam = ((q.x - p.x) * (-v.y) - (q.y - p.y) * (-v.x)) / det;
        moved.push_back(p + sParam * u);
    }
    return signedArea(moved);
}

TEST(Extrude, ABevelIsAPrismatoidOfTheMitredOffsets) {
    // A square and an L (a concave corner): the bevel band between the
    // outline at depth - b and its offset by b at the top is a prismatoid,
    // so V = A (d - b) + b/6 (A_0 + 4 A_{b/2} + A_b) exactly.
    const std::vector<std::vector<Point2>> shapes{{{0, 0}, {2, 0}, {2, 2}, {0, 2}},
                                                  {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}};
    for (const std::vector<Point2>& shape : shapes) {
        for (const bool clockwise : {false, true}) {
            std::vector<Point2> corners = shape;
            if (clockwise) std::reverse(corners.begin(), corners.end());
            const std::vector<std::vector<CurveSample>> contour{polygonSamples(corners)};
            ExtrudeParams p;
            p.depth = 1.0;
            p.bevel = 0.2;
            p.base = -0.5;
            const SurfaceMesh<float> s = extrudeContours<float>(contour, p);
            const double a0 = insetArea(shape, 0.0), half = insetArea(shape, 0.1), full = insetArea(shape, 0.2);
            const double volume = a0 * 0.8 + 0.2 / 6.0 * (a0 + 4.0 * half + full);
            expectSolid(s, volume, 2, clockwise ? "clockwise" : "counter-clockwise");
            // The band's normals lean 45 degrees: as much up as out.
            const MeshCheck c = checkMesh(s.mesh);
            EXPECT_EQ(c.invertedFaces, 0u);
            double highest = -1.0;
            for (const auto& v : s.mesh.positions) highest = std::max(highest, double(v.z));
            EXPECT_FLOAT_EQ(float(highest), 0.5f);
        }
    }
}

TEST(Extrude, ABevelOnARingKeepsItsGenus) {
    const std::vector<std::vector<CurveSample>> ring{circle({0, 0}, 2.0, 64), circle({0, 0}, 1.0, 48, true)};
    ExtrudeParams p;
    p.depth = 0.5;
    p.bevel = 0.1;
    const SurfaceMesh<float> s = extrudeContours<float>(ring, p);
    const MeshCheck c = checkMesh(s.mesh);
    EXPECT_TRUE(s.closed);
    EXPECT_TRUE(c.watertight());
    EXPECT_EQ(c.invertedFaces + c.misorientedEdges + c.degenerate, 0u);
    EXPECT_EQ(eulerCharacteristic(s.mesh), 0);
    // Less than the unbevelled ring, more than the ring cut at depth - b.
    const double area = polygonArea(ring[0]) + polygonArea(ring[1]);
    EXPECT_LT(c.signedVolume, area * 0.5);
    EXPECT_GT(c.signedVolume, area * 0.4);
}

TEST(Extrude, OverlappingOutlinesAreExtrudedAsTheirUnion) {
    // Two squares overlapping by a quarter (crossing), and two squares
    // side by side sharing part of an edge (touching): each pair one solid,
    // the union's area times the depth, as the fill rule says the region is.
    const std::vector<std::vector<CurveSample>> crossing{polygonSamples({{0, 0}, {2, 0}, {2, 2}, {0, 2}}),
                                                         polygonSamples({{1, 1}, {3, 1}, {3, 3}, {1, 3}})};
    const std::vector<std::vector<CurveSample>> touching{polygonSamples({{0, 0}, {2, 0}, {2, 2}, {0, 2}}),
                                                         polygonSamples({{2, 1}, {4, 1}, {4, 3}, {2, 3}})};
    ExtrudeParams p;
    p.depth = 0.5;
    expectSolid(extrudeContours<float>(crossing, p), 7.0 * 0.5, 2, "crossing");
    expectSolid(extrudeContours<float>(touching, p), 8.0 * 0.5, 2, "touching");
    // A square inside a larger one, wound the same way: nonzero fills both
    // as one (no hole), even-odd makes it a hole; neither crosses.
    const std::vector<std::vector<CurveSample>> nested{polygonSamples({{0, 0}, {4, 0}, {4, 4}, {0, 4}}),
                                                       polygonSamples({{1, 1}, {3, 1}, {3, 3}, {1, 3}})};
    p.rule = FillRule::EvenOdd;
    expectSolid(extrudeContours<float>(nested, p), 12.0 * 0.5, 0, "nested, even-odd");
}

}  // namespace
}  // namespace swept::test
