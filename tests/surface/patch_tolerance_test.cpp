// Meshes of patch sets within a distance tolerance (surface/patch_mesh.h:
// PatchMeshParams::tolerance): the second-derivative bound holds on random
// patches, polynomial and rational; the sample counts are the fewest the
// bound allows; a NURBS sphere, a random rational patch and a bumpy B-spline
// surface are meshed within 1e-2, 1e-3 and 1e-4 of their size both ways
// (surface to mesh and mesh to surface), closed where the input is, with
// neighbours of different counts stitched without T-junctions.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "patch_mesh_support.h"
#include "patch_test_helpers.h"
#include "swept/math/box.h"
#include "swept/mesh/check.h"
#include "swept/surface/nurbs_revolution.h"
#include "swept/surface/patch_mesh.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// The errors both ways and the counts of the tolerance mesh of a model.
struct Measured {
    double toMesh = 0.0, toSurface = 0.0;
    std::size_t triangles = 0;
    MeshCheck check;
};
Measured measure(const std::vector<BezierPatch>& patches, const PatchMesh<double>& result, double tolerance) {
    Measured m;
    m.toMesh = surfaceToMesh(patches, result.mesh, 2.0 * tolerance);
    m.toSurface = meshToSurface(patches, result);
    m.check = checkMesh(result.mesh);
    m.triangles = m.check.triangles;
    return m;
}

TEST(PatchTolerance, BoundCoversTheSecondDerivatives) {
    Rng rng(1986);
    for (int trial = 0; trial < 200; ++trial) {
        const BezierPatch s = randomPatch(rng, trial % 2 == 1, 5);
        const SecondDerivativeBound b = secondDerivativeBound(s);
        for (int k = 0; k < 50; ++k) {
            const double u = k == 0 ? 0.0 : rng.uniform(0, 1), v = k == 1 ? 1.0 : rng.uniform(0, 1);
            const SurfacePartials d = partialDerivatives(s, u, v, 2);
            EXPECT_LE(glm::length(d(2, 0)), b.uu * (1 + 1e-12)) << trial;
            EXPECT_LE(glm::length(d(1, 1)), b.uv * (1 + 1e-12)) << trial;
            EXPECT_LE(glm::length(d(0, 2)), b.vv * (1 + 1e-12)) << trial;
        }
    }
    // A bilinear patch has S_uu = S_vv = 0; the hyperbolic paraboloid
    // S = (u, v, uv) has S_uv = (0, 0, 1), the bound exactly that.
    BezierPatch saddle;
    saddle.degreeU = saddle.degreeV = 1;
    saddle.points = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 1}};
    const SecondDerivativeBound b = secondDerivativeBound(saddle);
    EXPECT_EQ(b.uu, 0.0);
    EXPECT_EQ(b.vv, 0.0);
    EXPECT_NEAR(b.uv, 1.0, 1e-12);
}

TEST(PatchTolerance, CountsAreTheFewestTheBoundAllows) {
    Rng rng(8);
    for (int trial = 0; trial < 100; ++trial) {
        const SecondDerivativeBound b{rng.uniform(0, 10), rng.uniform(0, 3), rng.uniform(0, 10)};
        const double tolerance = rng.uniform(0.002, 0.05);
        const auto nm = samplesForTolerance(b, tolerance, 2, 2);
        ASSERT_TRUE(nm);
        EXPECT_LE(interpolationErrorBound(b, (*nm)[0], (*nm)[1]), tolerance);
        // No grid of fewer quads meets it.
        const std::uint64_t quads = std::uint64_t{(*nm)[0] - 1} * ((*nm)[1] - 1);
        for (std::uint32_t n = 2; n - 1 < quads; ++n)
            for (std::uint32_t m = 2; (n - 1) * (m - 1) < quads; ++m)
                EXPECT_GT(interpolationErrorBound(b, n, m), tolerance) << n << " x " << m;
    }
    // The minimums hold, and what cannot be asked is refused.
    const SecondDerivativeBound b{1, 0, 1};
    const auto least = samplesForTolerance(b, 1.0, 7, 3);
    ASSERT_TRUE(least);
    EXPECT_EQ((*least)[0], 7u);
    EXPECT_EQ((*least)[1], 3u);
    EXPECT_FALSE(samplesForTolerance(b, 0.0, 2, 2));
    EXPECT_FALSE(samplesForTolerance(b, -1.0, 2, 2));
    EXPECT_FALSE(samplesForTolerance(b, std::nan(""), 2, 2));
    EXPECT_FALSE(samplesForTolerance(b, 1e-30, 2, 2)) << "beyond 2^31 samples each way";
    EXPECT_FALSE(samplesForTolerance({std::nan(""), 0, 0}, 1.0, 2, 2));
}

TEST(PatchTolerance, SphereWithinToleranceAndClosed) {
    const double r = 2.0;
    const NurbsSurface surface = nurbsSphere({0.5, -1, 2}, r);
    const std::vector<BezierPatch> sphere = decomposeToBezierPatches(surface);
    const double size = sizeOf(sphere);
    for (const double relative : {1e-2, 1e-3, 1e-4}) {
        const double tolerance = relative * size;
        PatchMeshParams params;
        params.samplesU = params.samplesV = 2;
        params.tolerance = tolerance;
        const auto result = meshSurface<double>(surface, params);
        ASSERT_TRUE(result);
        const Measured m = measure(sphere, *result, tolerance);
        const MeshCheck& c = m.check;
        EXPECT_LE(m.toMesh, tolerance);
        EXPECT_LE(m.toSurface, tolerance);
        EXPECT_TRUE(c.watertight());
        EXPECT_EQ(c.boundaryEdges + c.nonManifoldEdges + c.misorientedEdges + c.invertedFaces + c.degenerate, 0u);
        EXPECT_EQ(c.vertices - 3 * c.triangles / 2 + c.triangles, 2u) << "Euler characteristic of a sphere";
        EXPECT_GT(c.signedVolume, 0.0);
        // The exact distance to the sphere, too.
        double radial = 0.0;
        for (const auto& p : result->mesh.positions)
            radial = std::max(radial, std::abs(glm::length(p - Point3(0.5, -1, 2)) - r));
        EXPECT_LE(radial, tolerance);
        const std::uint32_t n = uniformReaching(sphere, m.toMesh, largestGrid(*result));
        const std::size_t uniform = checkMesh(meshOfPatches<double>(sphere, n, n)->mesh).triangles;
        std::printf(
            "sphere, tolerance %.0e of its size (%.3e): surface to mesh %.3e, mesh to surface %.3e; %zu triangles "
            "(grids %u x %u); uniform %u x %u reaching %.3e: %zu triangles\n",
            relative, tolerance, m.toMesh, m.toSurface, m.triangles, result->grid[0][0], result->grid[0][1], n, n,
            m.toMesh, uniform);
    }
}

TEST(PatchTolerance, RandomRationalPatchWithinTolerance) {
    Rng rng(2718);
    // A bicubic over the unit square with a random height in [-0.2, 0.2] and
    // weights in [1/2, 2].
    BezierPatch s;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            s.points.push_back(
                {i / 3.0 + rng.uniform(-0.1, 0.1), j / 3.0 + rng.uniform(-0.1, 0.1), rng.uniform(-0.2, 0.2)});
            s.weights.push_back(std::exp(rng.uniform(std::log(0.5), std::log(2.0))));
        }
    const std::vector<BezierPatch> patches = {s};
    const double size = sizeOf(patches);
    for (const double relative : {1e-2, 1e-3, 1e-4}) {
        const double tolerance = relative * size;
        const auto result = meshWithin<double>(patches, tolerance);
        ASSERT_TRUE(result);
        const Measured m = measure(patches, *result, tolerance);
        EXPECT_LE(m.toMesh, tolerance);
        EXPECT_LE(m.toSurface, tolerance);
        const std::uint32_t N = result->grid[0][0], M = result->grid[0][1];
        EXPECT_EQ(m.check.boundaryEdges, 2u * (N - 1) + 2u * (M - 1));
        EXPECT_EQ(m.check.nonManifoldEdges + m.check.degenerate + m.check.invertedFaces, 0u);
        std::printf(
            "rational patch, tolerance %.0e of its size (%.3e): surface to mesh %.3e, mesh to surface %.3e; %zu "
            "triangles (%u x %u)",
            relative, tolerance, m.toMesh, m.toSurface, m.triangles, N, M);
        // The uniform grid as close (at 1e-4 its search would take seconds).
        if (relative > 1e-4) {
            const std::uint32_t n = uniformReaching(patches, m.toMesh, largestGrid(*result));
            std::printf("; uniform %u x %u reaching %.3e: %zu triangles", n, n, m.toMesh,
                        std::size_t{2} * (n - 1) * (n - 1));
        }
        std::printf("\n");
    }
}

TEST(PatchTolerance, NeighboursOfDifferentCountsAreStitched) {
    // A bicubic B-spline height field on uneven knots, one hill in a corner:
    // its Bézier patches need different counts, their shared edges the
    // larger, and the mesh is open only on the surface's own boundary.
    const int n = 8;
    std::vector<Point3> points;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double x = i / (n - 1.0), y = j / (n - 1.0);
            points.push_back({x, y, 0.6 * std::exp(-12.0 * ((x - 0.8) * (x - 0.8) + (y - 0.7) * (y - 0.7)))});
        }
    const std::vector<double> knots = {0, 0, 0, 0, 0.1, 0.3, 0.5, 0.8, 1, 1, 1, 1};
    const auto surface = bsplineSurface(3, 3, knots, knots, points);
    ASSERT_TRUE(surface);
    const std::vector<BezierPatch> patches = decomposeToBezierPatches(*surface);
    ASSERT_EQ(patches.size(), 25u);
    const double tolerance = 1e-3 * sizeOf(patches);
    PatchMeshParams params;
    params.samplesU = params.samplesV = 2;
    params.tolerance = tolerance;
    const auto result = meshSurface<double>(*surface, params);
    ASSERT_TRUE(result);
    std::size_t differing = 0;
    for (std::size_t p = 0; p + 1 < patches.size(); ++p) differing += result->grid[p] != result->grid[p + 1];
    EXPECT_GT(differing, 5u) << "the test must stitch";
    const Measured m = measure(patches, *result, tolerance);
    EXPECT_LE(m.toMesh, tolerance);
    EXPECT_LE(m.toSurface, tolerance);
    EXPECT_EQ(m.check.nonManifoldEdges + m.check.misorientedEdges + m.check.degenerate + m.check.invertedFaces, 0u);
    // Every edge used once lies on the boundary of the whole square: a
    // T-junction would leave one inside.
    const Mesh64& mesh = result->mesh;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f)
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t a = mesh.indices[3 * f + e], b = mesh.indices[3 * f + (e + 1) % 3];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    std::size_t boundary = 0;
    for (const auto& [edge, count] : uses) {
        if (count != 1) continue;
        ++boundary;
        const Point3 mid = 0.5 * (mesh.positions[edge.first] + mesh.positions[edge.second]);
        const double fromSide = std::min({mid.x, 1.0 - mid.x, mid.y, 1.0 - mid.y});
        EXPECT_LE(std::abs(fromSide), 1e-12) << mid.x << " " << mid.y;
    }
    EXPECT_EQ(boundary, m.check.boundaryEdges);
    // The same patches with every other one reversed (u backwards): its
    // edges match the other way round, and the mesh is the same.
    std::vector<BezierPatch> mixed = patches;
    for (std::size_t p = 0; p < mixed.size(); p += 2) mixed[p] = reversedU(mixed[p]);
    const auto again = meshWithin<double>(mixed, tolerance);
    ASSERT_TRUE(again);
    const MeshCheck c = checkMesh(again->mesh);
    EXPECT_EQ(c.triangles, m.check.triangles);
    EXPECT_EQ(c.vertices, m.check.vertices);
    EXPECT_EQ(c.boundaryEdges, m.check.boundaryEdges);
    EXPECT_EQ(c.nonManifoldEdges + c.misorientedEdges + c.degenerate + c.invertedFaces, 0u);
    EXPECT_EQ(again->components, 1u);
    EXPECT_EQ(again->orientationConflicts, 0u);
    std::printf("stitched height field: %zu triangles, %zu boundary edges, errors %.3e and %.3e of %.3e\n", m.triangles,
                boundary, m.toMesh, m.toSurface, tolerance);
}

TEST(PatchTolerance, FloatMeshWithinToleranceToo) {
    const std::vector<BezierPatch> sphere = decomposeToBezierPatches(nurbsSphere({100, 0, 0}, 1.0));
    const double tolerance = 1e-4 * sizeOf(sphere);
    const auto result = meshWithin<float>(sphere, tolerance);
    ASSERT_TRUE(result);
    EXPECT_LE(surfaceToMesh(sphere, result->mesh, 2.0 * tolerance), tolerance);
    EXPECT_TRUE(checkMesh(result->mesh).watertight());
}

TEST(PatchTolerance, RefusesWhatItCannotMesh) {
    const std::vector<BezierPatch> sphere = decomposeToBezierPatches(nurbsSphere({0, 0, 0}, 1.0));
    for (const double tolerance : {0.0, -1.0, std::nan(""), 1e-300})
        EXPECT_FALSE(meshWithin<double>(sphere, tolerance)) << tolerance;
    EXPECT_FALSE(meshWithin<double>(sphere, 1e-7)) << "within the weld distance (1e-7 of the size)";
    PatchMeshParams fine;
    fine.samplesU = fine.samplesV = 2;
    fine.weldTolerance = 1e-14;
    fine.tolerance = 1e-12;
    EXPECT_FALSE(meshPatches<double>(Span<const BezierPatch>(sphere.data(), sphere.size()), fine))
        << "some 1e12 samples per patch: more than a mesh indexes";
    // With no patch there is nothing to bound.
    const auto empty = meshWithin<double>({}, 1e-3);
    ASSERT_TRUE(empty);
    EXPECT_EQ(empty->mesh.vertexCount(), 0u);
}

}  // namespace
}  // namespace swept::test
