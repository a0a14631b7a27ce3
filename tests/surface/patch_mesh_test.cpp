// Meshes of patch sets (surface/patch_mesh.h): a NURBS sphere cut into its
// Bézier patches, some of them reversed, welds into one closed, outward
// mesh whatever was reversed, with the vertex and triangle counts of its
// grid and a volume that converges at second order; creases keep two
// normals, smooth joins one; welding works within its tolerance and not
// beyond it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "patch_mesh_support.h"
#include "swept/mesh/check.h"
#include "swept/surface/nurbs_revolution.h"
#include "swept/surface/nurbs_surface.h"
#include "swept/surface/patch_mesh.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A bilinear patch with these corners: S(0,0) = a, S(0,1) = b, S(1,0) = c, S(1,1) = d.
BezierPatch bilinear(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    BezierPatch s;
    s.degreeU = 1;
    s.degreeV = 1;
    s.points = {a, b, c, d};
    return s;
}

TEST(PatchMesh, SphereIsClosedWhateverPatchesAreReversed) {
    // nurbsSphere: 4 spans around (u), 2 from pole to pole (v): 8 rational
    // biquadratic patches. Every one of the 2^8 choices of reversed patches.
    const Point3 center(0.25, -0.5, 1.0);
    const double r = 2.0;
    const std::vector<BezierPatch> sphere = decomposeToBezierPatches(nurbsSphere(center, r));
    ASSERT_EQ(sphere.size(), 8u);
    const std::uint32_t N = 7, M = 5;
    // Rings along v: 2(M - 1) + 1, the two poles one vertex each, the others
    // 4(N - 1) vertices (the seam and the patch edges shared). Triangles: two
    // per quad, less one per quad on a pole (all 8 patches touch one).
    const std::size_t vertices = (2 * M - 3) * 4 * (N - 1) + 2;
    const std::size_t triangles = 8 * 2 * (N - 1) * (M - 1) - 8 * (N - 1);
    double volume0 = 0.0;
    for (unsigned mask = 0; mask < 256; ++mask) {
        std::vector<BezierPatch> patches = sphere;
        for (std::size_t k = 0; k < 8; ++k)
            if (mask & (1u << k)) patches[k] = reversedU(patches[k]);
        const auto result = meshOfPatches<double>(patches, N, M);
        ASSERT_TRUE(result);
        const MeshCheck c = checkMesh(result->mesh);
        EXPECT_EQ(c.vertices, vertices) << "mask " << mask;
        EXPECT_EQ(c.triangles, triangles) << "mask " << mask;
        EXPECT_EQ(c.vertices - 3 * c.triangles / 2 + c.triangles, 2u) << "Euler characteristic of a sphere";
        EXPECT_TRUE(c.watertight()) << "mask " << mask;
        EXPECT_EQ(c.boundaryEdges, 0u);
        EXPECT_EQ(c.misorientedEdges, 0u) << "mask " << mask;
        EXPECT_EQ(c.nonManifoldEdges, 0u);
        EXPECT_EQ(c.degenerate, 0u);
        EXPECT_EQ(c.invertedFaces, 0u) << "mask " << mask;
        EXPECT_EQ(c.nonUnitNormals + c.nonFinite + c.badIndices, 0u);
        EXPECT_TRUE(judge(c, true).ok);
        EXPECT_GT(c.signedVolume, 0.0) << "mask " << mask;
        EXPECT_EQ(result->components, 1u);
        EXPECT_EQ(result->orientationConflicts, 0u);
        ASSERT_EQ(result->outwardDecided.size(), 1u);
        EXPECT_TRUE(result->outwardDecided[0]);
        // A patch was turned exactly when it was reversed.
        for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(result->turned[k] != 0, (mask & (1u << k)) != 0);
        if (mask == 0) volume0 = c.signedVolume;
        EXPECT_NEAR(c.signedVolume, volume0, 1e-12 * volume0);
        EXPECT_GT(closestVertexPair(result->mesh), 100.0 * result->weldDistance);
        // Every normal points away from the centre.
        for (const auto& n : result->mesh.normals) EXPECT_GT(glm::length(n), 0.999);
        for (std::size_t corner = 0; corner < result->mesh.indices.size(); ++corner) {
            const Vec3 radial = glm::normalize(result->mesh.positions[result->mesh.indices[corner]] - center);
            EXPECT_GT(glm::dot(radial, result->mesh.normals[result->mesh.normalIndex(corner)]), 0.999);
        }
    }
}

TEST(PatchMesh, SphereVolumeConvergesAtSecondOrder) {
    // The mesh is inscribed (its vertices lie on the sphere), so its volume
    // falls short of 4/3 π r³ by O(h²): doubling the samples per patch
    // divides the error by about 4.
    const double r = 1.5;
    const std::vector<BezierPatch> sphere = decomposeToBezierPatches(nurbsSphere({0, 0, 0}, r));
    const double exact = 4.0 / 3.0 * kPi * r * r * r;
    std::vector<double> errors;
    for (const std::uint32_t n : {5u, 9u, 17u, 33u}) {
        const auto result = meshOfPatches<double>(sphere, n, n);
        ASSERT_TRUE(result);
        const MeshCheck c = checkMesh(result->mesh);
        EXPECT_TRUE(c.watertight());
        const double error = (exact - c.signedVolume) / exact;
        EXPECT_GT(error, 0.0) << "inscribed";
        errors.push_back(error);
        std::printf("sphere, %u x %u samples per patch: %zu vertices, %zu triangles, relative volume error %.3e\n", n,
                    n, c.vertices, c.triangles, error);
    }
    for (std::size_t k = 1; k < errors.size(); ++k) {
        const double ratio = errors[k - 1] / errors[k];
        EXPECT_GT(ratio, 3.5) << k;
        EXPECT_LT(ratio, 4.5) << k;
    }
    EXPECT_LT(errors.back(), 2e-3);
}

TEST(PatchMesh, TorusFromItsSurfaceIsClosed) {
    // meshSurface cuts the surface at its knots: 4 × 4 spans of the torus.
    const auto result = meshSurface<float>(nurbsTorus({1, 2, 3}, 3.0, 1.0), PatchMeshParams{});
    ASSERT_TRUE(result);
    const MeshCheck c = checkMesh(result->mesh);
    EXPECT_EQ(c.vertices, 16u * 8 * 8);
    EXPECT_EQ(c.triangles, 16u * 2 * 8 * 8);
    EXPECT_TRUE(judge(c, true).ok) << (judge(c, true).failures.empty() ? "" : judge(c, true).failures[0]);
    EXPECT_NEAR(c.signedVolume, 2.0 * kPi * kPi * 3.0 * 1.0, 0.05 * 2.0 * kPi * kPi * 3.0);
}

TEST(PatchMesh, CreaseKeepsTwoNormalsSmoothJoinOne) {
    const std::uint32_t n = 5;
    // A fold of 90° along x = 1: the floor z = 0 and the wall x = 1.
    const BezierPatch floor = bilinear({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0});
    const BezierPatch wall = bilinear({1, 0, 0}, {1, 1, 0}, {1, 0, 1}, {1, 1, 1});
    const auto creased = meshOfPatches<double>({floor, wall}, n, n);
    ASSERT_TRUE(creased);
    const MeshCheck c = checkMesh(creased->mesh);
    EXPECT_EQ(c.vertices, 2u * n * n - n);
    EXPECT_EQ(creased->mesh.normals.size(), 2u * n * n) << "the shared edge keeps both normals";
    EXPECT_EQ(c.boundaryEdges, 4u * (n - 1) + 2 * (n - 1));
    EXPECT_EQ(c.misorientedEdges + c.invertedFaces + c.degenerate, 0u);
    EXPECT_EQ(creased->components, 1u);
    // Each vertex on the edge has one normal of each patch: +-z and +-x.
    std::vector<int> onEdge(c.vertices, 0);
    for (std::size_t corner = 0; corner < creased->mesh.indices.size(); ++corner) {
        const std::uint32_t v = creased->mesh.indices[corner];
        if (std::abs(creased->mesh.positions[v].x - 1.0) > 1e-12 || creased->mesh.positions[v].z != 0.0) continue;
        const Vec3 normal = creased->mesh.normals[creased->mesh.normalIndex(corner)];
        EXPECT_TRUE(std::abs(std::abs(normal.z) - 1.0) < 1e-12 || std::abs(std::abs(normal.x) - 1.0) < 1e-12);
        onEdge[v] = 1;
    }
    EXPECT_EQ(std::count(onEdge.begin(), onEdge.end(), 1), static_cast<long>(n));

    // The floor continued flat: one normal per vertex, and a flat set keeps
    // its first patch's orientation (S_u × S_v = +z), turning the second
    // one given the other way round.
    const BezierPatch next = reversedU(bilinear({1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}));
    const auto smooth = meshOfPatches<double>({floor, next}, n, n);
    ASSERT_TRUE(smooth);
    EXPECT_EQ(smooth->mesh.normals.size(), 2u * n * n - n);
    EXPECT_EQ(smooth->turned, (std::vector<std::uint8_t>{0, 1}));
    ASSERT_EQ(smooth->outwardDecided.size(), 1u);
    EXPECT_FALSE(smooth->outwardDecided[0]);
    for (const auto& normal : smooth->mesh.normals) EXPECT_EQ(normal, Vec3(0, 0, 1));
    const MeshCheck s = checkMesh(smooth->mesh);
    EXPECT_EQ(s.misorientedEdges + s.invertedFaces, 0u);

    // A slight bend (5°, under smoothAngle): the normals on the edge are averaged.
    const double t = std::tan(5.0 * kPi / 180.0);
    const auto bent = meshOfPatches<double>({floor, bilinear({1, 0, 0}, {1, 1, 0}, {2, 0, t}, {2, 1, t})}, n, n);
    ASSERT_TRUE(bent);
    EXPECT_EQ(bent->mesh.normals.size(), 2u * n * n - n);
    for (std::size_t corner = 0; corner < bent->mesh.indices.size(); ++corner)
        if (std::abs(bent->mesh.positions[bent->mesh.indices[corner]].x - 1.0) < 1e-12) {
            const Vec3 normal = bent->mesh.normals[bent->mesh.normalIndex(corner)];
            EXPECT_NEAR(std::acos(std::abs(normal.z)), 2.5 * kPi / 180.0, 1e-12);
        }
}

TEST(PatchMesh, WeldsWithinTheToleranceOnly) {
    // Two squares whose shared edge is given with a gap: 1e-9 of the size
    // welds (no crack, no boundary between them), 1e-4 does not.
    const std::uint32_t n = 4;
    const BezierPatch left = bilinear({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0});
    for (const double gap : {1e-9, 1e-4}) {
        const BezierPatch right = bilinear({1 + gap, 0, 0}, {1 + gap, 1, 0}, {2, 0, 0}, {2, 1, 0});
        const auto result = meshOfPatches<double>({left, right}, n, n);
        ASSERT_TRUE(result);
        const MeshCheck c = checkMesh(result->mesh);
        const bool welded = gap < result->weldDistance;
        EXPECT_EQ(welded, gap == 1e-9);
        EXPECT_EQ(c.vertices, welded ? 2u * n * n - n : 2u * n * n);
        EXPECT_EQ(c.boundaryEdges, welded ? 6u * (n - 1) : 8u * (n - 1));
        EXPECT_EQ(result->components, welded ? 1u : 2u);
    }
}

/// How many elements of two results' arrays differ (or differ in number);
/// positions and normals within `tolerance`.
template <class Real>
std::size_t differences(const PatchMesh<Real>& a, const PatchMesh<Real>& b, double tolerance = 0.0) {
    const auto count = [](const auto& x, const auto& y, const auto& same) {
        std::size_t n = x.size() > y.size() ? x.size() - y.size() : y.size() - x.size();
        for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k) n += same(x[k], y[k]) ? 0 : 1;
        return n;
    };
    const auto equal = [](const auto& x, const auto& y) { return x == y; };
    const auto near = [tolerance](const auto& x, const auto& y) { return maxAbs(Vec3(x) - Vec3(y)) <= tolerance; };
    return count(a.mesh.positions, b.mesh.positions, near) + count(a.mesh.normals, b.mesh.normals, near) +
           count(a.mesh.uvs, b.mesh.uvs, equal) + count(a.mesh.indices, b.mesh.indices, equal) +
           count(a.mesh.normalIndices, b.mesh.normalIndices, equal) + count(a.mesh.uvIndices, b.mesh.uvIndices, equal) +
           count(a.trianglePatch, b.trianglePatch, equal) + count(a.turned, b.turned, equal) +
           count(a.component, b.component, equal) + count(a.outwardDecided, b.outwardDecided, equal) +
           count(a.grid, b.grid, equal) + (a.components != b.components) +
           (a.orientationConflicts != b.orientationConflicts);
}

/// A bicubic B-spline height field on [0, 1]² with pseudo-random heights
/// (uniform clamped knots: C2 across its knot lines).
NurbsSurface heightField(std::size_t rows, std::size_t cols) {
    std::vector<Point3> points;
    Rng rng(17);
    for (std::size_t i = 0; i < rows; ++i)
        for (std::size_t j = 0; j < cols; ++j)
            points.emplace_back(double(i) / double(rows - 1), double(j) / double(cols - 1), rng.uniform(-0.3, 0.3));
    const auto knots = [](std::size_t n) {
        std::vector<double> k(4, 0.0);
        for (std::size_t s = 1; s + 3 < n; ++s) k.push_back(double(s) / double(n - 3));
        k.insert(k.end(), 4, 1.0);
        return k;
    };
    const std::optional<NurbsSurface> s = bsplineSurface(3, 3, knots(rows), knots(cols), points);
    EXPECT_TRUE(s);
    return s.value_or(NurbsSurface{});
}

/// A closed tube: a clamped cubic B-spline around (u) through an octagon's
/// corners, its first control point repeated last (a seam at u = 0, 1,
/// where the tangents meet at an angle: a crease), quadratic along z (v).
NurbsSurface tube() {
    std::vector<Point3> points;
    for (int i = 0; i <= 8; ++i) {
        const double a = 2.0 * kPi * (i % 8) / 8.0;
        for (int j = 0; j < 3; ++j) points.emplace_back(std::cos(a), std::sin(a), 0.5 * j);
    }
    const std::vector<double> knotsU = {0, 0, 0, 0, 1 / 6.0, 2 / 6.0, 0.5, 4 / 6.0, 5 / 6.0, 1, 1, 1, 1};
    const std::vector<double> knotsV = {0, 0, 0, 1, 1, 1};
    const std::optional<NurbsSurface> s = bsplineSurface(3, 2, knotsU, knotsV, points);
    EXPECT_TRUE(s);
    return s.value_or(NurbsSurface{});
}

TEST(PatchMesh, SurfaceOnItsGridIsTheMeshOfItsPatches) {
    // meshSurface meshes a C1 surface on its own grid; meshPatches of its
    // Bézier patches welds them: the same vertices, triangles, normals and
    // uvs in the same order, positions and normals to rounding.
    for (const NurbsSurface& surface : {heightField(9, 7), tube()}) {
        for (const auto& [n, m] : {std::pair<std::uint32_t, std::uint32_t>{3, 3}, {5, 4}, {9, 9}}) {
            PatchMeshParams params;
            params.samplesU = n;
            params.samplesV = m;
            const auto grid = meshSurface<double>(surface, params);
            const std::vector<BezierPatch> patches = decomposeToBezierPatches(surface);
            const auto welded = meshPatches<double>(Span<const BezierPatch>(patches.data(), patches.size()), params);
            ASSERT_TRUE(grid && welded);
            EXPECT_EQ(differences(*grid, *welded, 1e-12), 0u) << n << " x " << m;
            EXPECT_NEAR(grid->weldDistance, welded->weldDistance, 1e-12 * welded->weldDistance);
            const MeshCheck c = checkMesh(grid->mesh);
            EXPECT_EQ(c.misorientedEdges + c.nonManifoldEdges + c.degenerate + c.invertedFaces, 0u);
        }
    }
    // The tube's seam is welded: its only open edges are its two end rings.
    PatchMeshParams params;
    params.samplesU = params.samplesV = 6;
    const auto result = meshSurface<float>(tube(), params);
    ASSERT_TRUE(result);
    const MeshCheck c = checkMesh(result->mesh);
    const std::size_t around = 6 * (params.samplesU - 1);  // 6 knot spans around
    EXPECT_EQ(c.boundaryEdges, 2 * around);
    EXPECT_EQ(c.vertices, around * params.samplesV);
    EXPECT_EQ(c.misorientedEdges + c.nonManifoldEdges, 0u);
    EXPECT_GT(result->mesh.normals.size(), c.vertices) << "the seam is a crease: two normals there";
}

TEST(PatchMesh, IntoReusesTheResultAndGivesTheSame) {
    // One result meshed into again and again, with different inputs: each
    // time what meshPatches / meshSurface return anew.
    const std::vector<BezierPatch> sphere = decomposeToBezierPatches(nurbsSphere({0, 0, 0}, 1.0));
    const BezierPatch floor = bilinear({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0});
    const BezierPatch wall = bilinear({1, 0, 0}, {1, 1, 0}, {1, 0, 1}, {1, 1, 1});
    const std::vector<std::vector<BezierPatch>> sets = {sphere, {floor, wall}, sphere, {}, {floor}};
    PatchMesh<float> kept;
    for (const std::uint32_t n : {7u, 3u, 12u})
        for (const std::vector<BezierPatch>& set : sets) {
            PatchMeshParams params;
            params.samplesU = n;
            params.samplesV = n + 1;
            const Span<const BezierPatch> span(set.data(), set.size());
            ASSERT_TRUE(meshPatchesInto<float>(span, params, kept));
            const auto fresh = meshPatches<float>(span, params);
            ASSERT_TRUE(fresh);
            EXPECT_EQ(differences(kept, *fresh), 0u) << set.size() << " patches, " << n;
        }
    for (const double tolerance : {1e-2, 1e-3}) {  // stitched patches, each its own grid
        PatchMeshParams params;
        params.tolerance = tolerance;
        const Span<const BezierPatch> span(sphere.data(), sphere.size());
        ASSERT_TRUE(meshPatchesInto<float>(span, params, kept));
        const auto fresh = meshPatches<float>(span, params);
        ASSERT_TRUE(fresh);
        EXPECT_EQ(differences(kept, *fresh), 0u) << tolerance;
    }
    PatchMesh<double> surfaceKept;
    for (const NurbsSurface& surface :
         {heightField(12, 9), nurbsTorus({1, 2, 3}, 3.0, 1.0), tube(), heightField(5, 5)}) {
        PatchMeshParams params;
        params.samplesU = 6;
        params.samplesV = 5;
        ASSERT_TRUE(meshSurfaceInto<double>(surface, params, surfaceKept));
        const auto fresh = meshSurface<double>(surface, params);
        ASSERT_TRUE(fresh);
        EXPECT_EQ(differences(surfaceKept, *fresh), 0u);
    }
    // A failure empties the result.
    PatchMeshParams bad;
    bad.samplesU = 1;
    EXPECT_FALSE(meshPatchesInto<float>(Span<const BezierPatch>(sphere.data(), sphere.size()), bad, kept));
    EXPECT_EQ(kept.mesh.vertexCount(), 0u);
    EXPECT_TRUE(kept.mesh.indices.empty());
    // A copy of a result has its data (and a workspace of its own).
    ASSERT_TRUE(meshSurfaceInto<double>(heightField(6, 6), PatchMeshParams{}, surfaceKept));
    PatchMesh<double> copy = surfaceKept;
    EXPECT_EQ(differences(copy, surfaceKept), 0u);
}

TEST(PatchMesh, PatchesMeetingInsideWeldThere) {
    // A patch given twice, and one lying on another's inside: their inside
    // samples meet other patches' samples and weld into them.
    const std::uint32_t n = 9;
    const BezierPatch floor = bilinear({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0});
    const auto twice = meshOfPatches<double>({floor, floor}, n, n);
    ASSERT_TRUE(twice);
    EXPECT_EQ(twice->mesh.vertexCount(), std::size_t{n} * n) << "the copy welds onto the first";
    // The middle quarter of the floor, both at 9 × 5 samples: the floor's
    // 1/8 apart along u and 1/4 along v, the middle's 1/16 and 1/8 from
    // (1/4, 1/4), so 5 × 3 of the middle's are samples of the floor.
    const BezierPatch middle = bilinear({0.25, 0.25, 0}, {0.25, 0.75, 0}, {0.75, 0.25, 0}, {0.75, 0.75, 0});
    const auto inside = meshOfPatches<double>({floor, middle}, n, 5);
    ASSERT_TRUE(inside);
    EXPECT_EQ(inside->mesh.vertexCount(), 2 * std::size_t{n} * 5 - 5 * 3);
}

TEST(PatchMesh, RefusesWhatItCannotMesh) {
    const BezierPatch square = bilinear({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0});
    EXPECT_FALSE(meshOfPatches<double>({square}, 1, 4));
    EXPECT_FALSE(meshOfPatches<double>({square}, 4, 1));
    BezierPatch broken = square;
    broken.points.pop_back();
    EXPECT_FALSE(meshOfPatches<double>({square, broken}, 4, 4));
    BezierPatch huge = square;
    huge.points[3] = Point3(1e308, 0, 0);
    huge.points[2] = Point3(-1e308, 0, 0);
    EXPECT_FALSE(meshOfPatches<double>({huge}, 4, 4)) << "a sample overflows";
    PatchMeshParams nan;
    nan.weldTolerance = std::nan("");
    EXPECT_FALSE(meshPatches<float>(Span<const BezierPatch>(&square, 1), nan));
    nan = {};
    nan.smoothAngle = std::nan("");
    EXPECT_FALSE(meshPatches<float>(Span<const BezierPatch>(&square, 1), nan));
    const auto empty = meshOfPatches<double>({}, 4, 4);
    ASSERT_TRUE(empty);
    EXPECT_EQ(empty->mesh.vertexCount(), 0u);
    EXPECT_EQ(empty->components, 0u);
}

}  // namespace
}  // namespace swept::test
