// Newell's teapot (the shared teapot.bpt) read and meshed: welded without
// cracks or duplicate vertices, one vertex at each collapsed centre, the
// normals with the winding everywhere and outward, the counts of its grid,
// an area that converges to that of the patches, and what checkMesh says
// about it: four open shells (body, lid, handle, spout), not a solid; and
// within a tolerance, with fewer triangles than a uniform grid as close.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "patch_mesh_support.h"
#include "swept/io/bpt.h"
#include "swept/io/obj.h"
#include "swept/mesh/check.h"
#include "swept/surface/patch_mesh.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// The vertices of a mesh within `distance` of p.
template <class Real>
std::vector<std::uint32_t> verticesNear(const BasicMesh<Real>& mesh, const Point3& p, double distance) {
    std::vector<std::uint32_t> near;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        if (glm::length(glm::dvec3(mesh.positions[v]) - p) <= distance) near.push_back(static_cast<std::uint32_t>(v));
    return near;
}

/// The normals of the corners at vertex v.
template <class Real>
std::vector<Vec3> normalsAt(const BasicMesh<Real>& mesh, std::uint32_t v) {
    std::vector<Vec3> normals;
    for (std::size_t c = 0; c < mesh.indices.size(); ++c)
        if (mesh.indices[c] == v) normals.push_back(Vec3(mesh.normals[mesh.normalIndex(c)]));
    return normals;
}

/// The area of the patches, ∫∫ |S_u × S_v| du dv, by a 5-point
/// Gauss-Legendre rule on each of 16 × 16 squares of every patch (the
/// integrand is smooth on the closed square, collapsed edges included:
/// there it vanishes linearly).
double patchArea(const std::vector<BezierPatch>& patches) {
    // Nodes and weights on [-1, 1] (Abramowitz & Stegun, table 25.4).
    const std::array<double, 5> x = {0.0, 0.5384693101056831, -0.5384693101056831, 0.9061798459386640,
                                     -0.9061798459386640};
    const std::array<double, 5> w = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                                     0.2369268850561891};
    constexpr int kSquares = 16;
    const double h = 0.5 / kSquares;
    double sum = 0.0;
    for (const BezierPatch& s : patches)
        for (int a = 0; a < kSquares; ++a)
            for (int b = 0; b < kSquares; ++b)
                for (std::size_t i = 0; i < 5; ++i)
                    for (std::size_t j = 0; j < 5; ++j) {
                        const double u = (2 * a + 1 + x[i]) * h, v = (2 * b + 1 + x[j]) * h;
                        const SurfacePartials d = partialDerivatives(s, u, v, 1);
                        sum += w[i] * w[j] * h * h * glm::length(glm::cross(d(1, 0), d(0, 1)));
                    }
    return sum;
}

/// The counts of the teapot's mesh at N × M samples per patch (u along the
/// rows of each patch: down the profile of the body and the lid, along the
/// handle and the spout; v around).
///   Body (rim, upper and lower body, bottom: 16 patches, 4 around): the
///   profile has 4N - 3 sample rings (neighbours share one), the bottom's
///   centre is one vertex and each other ring 4(M - 1) vertices.
///   Lid (knob and lid, 8 patches): 2N - 1 rings, the top one vertex.
///   Handle and spout (4 patches each, two halves around, two along):
///   2N - 1 rings of 2(M - 1) vertices.
///   Less one: the handle's lower end touches the body at (-2, 0, 0.9), a
///   vertex of both.
/// V = (4N - 4)·4(M - 1) + 1 + (2N - 2)·4(M - 1) + 1 + 2·(2N - 1)·2(M - 1) - 1
///   = 24 (N - 1)(M - 1) + 4 (2N - 1)(M - 1) + 1.
/// Triangles: 2 per quad, less one per quad along the 8 collapsed edges
/// (4 knob patches, 4 bottom patches): T = 64 (N - 1)(M - 1) - 8 (M - 1).
/// Boundary edges: the body's opening (inside the rim), the lid's edge,
/// and both ends of the handle and of the spout: 4 + 4 + 2·2 + 2·2 rings
/// of M - 1 edges, B = 16 (M - 1).
struct TeapotCounts {
    std::size_t vertices, triangles, boundaryEdges;
};
TeapotCounts teapotCounts(std::size_t N, std::size_t M) {
    return {24 * (N - 1) * (M - 1) + 4 * (2 * N - 1) * (M - 1) + 1, 64 * (N - 1) * (M - 1) - 8 * (M - 1), 16 * (M - 1)};
}

TEST(Teapot, MeshIsWeldedOrientedAndOpen) {
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    ASSERT_EQ(patches.size(), 32u);
    for (const auto& [n, m] : {std::pair<std::uint32_t, std::uint32_t>{5, 5}, {9, 9}, {17, 17}, {5, 9}, {9, 4}}) {
        const auto result = meshOfPatches<double>(patches, n, m);
        ASSERT_TRUE(result);
        const Mesh64& mesh = result->mesh;
        const MeshCheck c = checkMesh(mesh);
        const TeapotCounts expected = teapotCounts(n, m);
        std::printf(
            "teapot %u x %u: %zu vertices, %zu normals, %zu triangles; checkMesh: %zu boundary edges, %zu "
            "non-manifold, %zu misoriented, %zu inverted, %zu degenerate, %zu slivers, area %.6f, signed volume "
            "%.6f (not a solid: meaningless)\n",
            n, m, c.vertices, mesh.normals.size(), c.triangles, c.boundaryEdges, c.nonManifoldEdges, c.misorientedEdges,
            c.invertedFaces, c.degenerate, c.slivers, c.area, c.signedVolume);
        EXPECT_EQ(c.vertices, expected.vertices);
        EXPECT_EQ(c.triangles, expected.triangles);
        EXPECT_EQ(c.boundaryEdges, expected.boundaryEdges);
        EXPECT_EQ(c.nonFinite + c.badIndices + c.nonUnitNormals, 0u);
        EXPECT_EQ(c.degenerate, 0u);
        EXPECT_EQ(c.nonManifoldEdges, 0u);
        EXPECT_EQ(c.misorientedEdges, 0u);
        EXPECT_EQ(c.invertedFaces, 0u);
        // The truth: open shells, not a closed solid.
        EXPECT_FALSE(c.watertight());
        EXPECT_FALSE(judge(c, true).ok);
        EXPECT_TRUE(judge(c, false).ok);
        // Four shells: body (rim, body, bottom), lid (knob, lid), handle, spout.
        EXPECT_EQ(result->components, 4u);
        const std::vector<std::uint32_t> shells = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1,
                                                   2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 0, 0, 0, 0};
        EXPECT_EQ(result->component, shells);
        EXPECT_EQ(result->orientationConflicts, 0u);
        for (const std::uint8_t decided : result->outwardDecided) EXPECT_TRUE(decided);
        // Every patch of the file has S_u × S_v inward, so all are turned.
        EXPECT_EQ(std::count(result->turned.begin(), result->turned.end(), 1), 32);
        // No two vertices within the weld distance (none doubled on a patch edge).
        EXPECT_GT(closestVertexPair(mesh), result->weldDistance);
        // Smooth joins everywhere: one normal per vertex, except at the
        // point where the handle touches the body (two surfaces, two normals).
        EXPECT_EQ(mesh.normals.size(), c.vertices + 1);
        const std::vector<std::uint32_t> touch = verticesNear(mesh, {-2, 0, 0.9}, 1e-9);
        ASSERT_EQ(touch.size(), 1u);
        std::vector<Vec3> touchNormals = normalsAt(mesh, touch[0]);
        std::sort(touchNormals.begin(), touchNormals.end(), [](const Vec3& a, const Vec3& b) { return a.x < b.x; });
        EXPECT_NEAR(touchNormals.front().x, -1.0, 1e-12) << "the body's, outward";
        EXPECT_GT(touchNormals.back().x, 0.3) << "the handle's end";
    }
}

TEST(Teapot, CoarseGridsFoldAndCheckMeshSaysSo) {
    // From 5 samples along u and 3 around (v), every triangle faces the way
    // its normals do and every edge is manifold and consistently wound.
    // Coarser grids are not the surface, and checkMesh says so rather than
    // this mesh hiding it: with 4 or fewer along u the triangles across the
    // spout's lip (its tip curls over within one patch) fold against the
    // normals (2 faces at 3 × 3, 1 at 4 × 7); with 2 around, each half of
    // the handle and of the spout is a single strip between the same two
    // rows of vertices as the other half, so their edges are used four times.
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    for (std::uint32_t n = 2; n <= 8; ++n)
        for (std::uint32_t m = 2; m <= 8; ++m) {
            const auto result = meshOfPatches<float>(patches, n, m);
            ASSERT_TRUE(result);
            const MeshCheck c = checkMesh(result->mesh);
            EXPECT_EQ(c.triangles, teapotCounts(n, m).triangles);
            EXPECT_EQ(c.vertices, teapotCounts(n, m).vertices);
            const std::size_t edgeFaults = c.misorientedEdges + c.degenerate + c.nonManifoldEdges;
            if (n >= 5 && m >= 3) {
                EXPECT_EQ(c.invertedFaces + edgeFaults, 0u) << n << " x " << m;
            } else if (m == 2) {
                EXPECT_GT(c.nonManifoldEdges, 0u) << n << " x " << m;
            }
            if ((n == 3 && m == 3) || (n == 4 && m == 7)) {
                EXPECT_EQ(c.invertedFaces, n == 3 ? 2u : 1u);
                std::printf("teapot %u x %u: %zu inverted faces (at the spout's lip)\n", n, m, c.invertedFaces);
            }
        }
}

TEST(Teapot, CollapsedCentresAreOneVertexWithTheLimitNormal) {
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    for (const std::uint32_t n : {4u, 9u, 16u}) {
        const auto result = meshOfPatches<double>(patches, n, n);
        ASSERT_TRUE(result);
        const Mesh64& mesh = result->mesh;
        // The lid's top and the bottom's centre: 4n samples each (n along
        // the collapsed edge of each of 4 patches) weld into one vertex.
        for (const auto& [centre, up] : {std::pair<Point3, double>{{0, 0, 3.15}, 1.0}, {{0, 0, 0}, -1.0}}) {
            const std::vector<std::uint32_t> near = verticesNear(mesh, centre, 1e-3);
            ASSERT_EQ(near.size(), 1u) << centre.z;
            const std::vector<Vec3> normals = normalsAt(mesh, near[0]);
            EXPECT_EQ(normals.size(), 4u * (n - 1)) << "a fan of one triangle per quad on the edge";
            for (const Vec3& normal : normals) EXPECT_LE(maxAbs(normal - Vec3(0, 0, up)), 1e-12);
            // The fan's own winding faces the same way.
            for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
                const std::uint32_t* t = &mesh.indices[3 * f];
                if (t[0] != near[0] && t[1] != near[0] && t[2] != near[0]) continue;
                const Vec3 face = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                             mesh.positions[t[2]] - mesh.positions[t[0]]);
                EXPECT_GT(face.z * up, 0.0);
            }
        }
    }
}

TEST(Teapot, NormalsPointOutOfEachShell) {
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    const auto result = meshOfPatches<double>(patches, 9, 9);
    ASSERT_TRUE(result);
    const Mesh64& mesh = result->mesh;
    // Corners of the patches, with the way out there.
    const std::vector<std::pair<Point3, Vec3>> probes = {
        {{2, 0, 0.9}, {1, 0, 0}},       // the body's widest ring
        {{0, -1.5, 0.15}, {0, -1, 0}},  // where the body meets the bottom
        {{-3, 0, 1.8}, {-1, 0, 0}},     // the handle's outer side
        {{-2.7, 0, 1.8}, {1, 0, 0}},    // the handle's inner side, towards the body
        {{0, 0, 3.15}, {0, 0, 1}},      // the knob's top
        {{0, 0, 0}, {0, 0, -1}},        // the bottom's centre
    };
    for (const auto& [p, out] : probes) {
        const std::vector<std::uint32_t> near = verticesNear(mesh, p, 1e-9);
        ASSERT_EQ(near.size(), 1u) << p.x << " " << p.y << " " << p.z;
        for (const Vec3& normal : normalsAt(mesh, near[0])) EXPECT_GT(glm::dot(normal, out), 0.5) << p.x << " " << p.z;
    }
}

TEST(Teapot, WithoutOrientingEachPatchKeepsItsOwn) {
    // orient = false: no patch turned. The file's patches already agree
    // along their shared edges, all with S_u × S_v pointing in.
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    PatchMeshParams params;
    params.orient = false;
    const auto result = meshPatches<double>(Span<const BezierPatch>(patches.data(), patches.size()), params);
    ASSERT_TRUE(result);
    EXPECT_EQ(std::count(result->turned.begin(), result->turned.end(), 0), 32);
    EXPECT_EQ(result->orientationConflicts, 0u);
    const MeshCheck c = checkMesh(result->mesh);
    EXPECT_EQ(c.misorientedEdges + c.invertedFaces, 0u);
    const std::vector<std::uint32_t> widest = verticesNear(result->mesh, {2, 0, 0.9}, 1e-9);
    ASSERT_EQ(widest.size(), 1u);
    for (const Vec3& normal : normalsAt(result->mesh, widest[0])) EXPECT_LT(normal.x, -0.5) << "inward";
}

TEST(Teapot, AreaConvergesToThatOfThePatches) {
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    // 52.883303 (the handle's and the spout's ends inside the body included).
    const double exact = patchArea(patches);
    EXPECT_NEAR(exact, 52.883303, 1e-6);
    std::vector<double> errors;
    for (const std::uint32_t n : {5u, 9u, 17u, 33u}) {
        const auto result = meshOfPatches<double>(patches, n, n);
        ASSERT_TRUE(result);
        const double area = checkMesh(result->mesh).area;
        errors.push_back((exact - area) / exact);
        std::printf("teapot %u x %u: area %.6f of %.6f, relative error %.3e\n", n, n, area, exact, errors.back());
        EXPECT_GT(errors.back(), 0.0) << "flat triangles inscribed in curved patches";
    }
    for (std::size_t k = 1; k < errors.size(); ++k) {
        EXPECT_GT(errors[k - 1] / errors[k], 3.5);
        EXPECT_LT(errors[k - 1] / errors[k], 4.5);
    }
}

TEST(Teapot, PatchesGivenEitherWayGiveTheSameMesh) {
    // Reversed patches (u backwards: the other orientation) are turned back:
    // the same counts, the same checks, the same normals at the same places.
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    const auto plain = meshOfPatches<double>(patches, 7, 7);
    ASSERT_TRUE(plain);
    Rng rng(3232);
    for (int trial = 0; trial < 8; ++trial) {
        std::vector<BezierPatch> mixed = patches;
        std::vector<std::uint8_t> reversed(patches.size(), 0);
        for (std::size_t k = 0; k < mixed.size(); ++k)
            if (rng.integer(0, 1) == 1) {
                mixed[k] = reversedU(mixed[k]);
                reversed[k] = 1;
            }
        const auto result = meshOfPatches<double>(mixed, 7, 7);
        ASSERT_TRUE(result);
        const MeshCheck a = checkMesh(plain->mesh), b = checkMesh(result->mesh);
        EXPECT_EQ(b.vertices, a.vertices);
        EXPECT_EQ(b.triangles, a.triangles);
        EXPECT_EQ(b.boundaryEdges, a.boundaryEdges);
        EXPECT_EQ(b.misorientedEdges + b.invertedFaces + b.degenerate, 0u);
        // A reversed patch cuts each quad along its other diagonal (the
        // triangles follow the patch's own u and v), which moves the area
        // by a second-order term: 1e-6 of it here.
        EXPECT_NEAR(b.area, a.area, 1e-5 * a.area);
        for (std::size_t k = 0; k < patches.size(); ++k) EXPECT_EQ(result->turned[k], reversed[k] ? 0 : 1) << k;
        // The normal at each vertex of the plain mesh is one of the mixed
        // mesh's at the same position.
        for (std::size_t corner = 0; corner < plain->mesh.indices.size(); corner += 97) {
            const Point3 p = plain->mesh.positions[plain->mesh.indices[corner]];
            const Vec3 n = plain->mesh.normals[plain->mesh.normalIndex(corner)];
            const std::vector<std::uint32_t> near = verticesNear(result->mesh, p, 1e-9);
            ASSERT_EQ(near.size(), 1u);
            double best = 2.0;
            for (const Vec3& m : normalsAt(result->mesh, near[0])) best = std::min(best, maxAbs(m - n));
            EXPECT_LE(best, 1e-9);
        }
    }
}

TEST(Teapot, ObjReadBackByTinyObjLoader) {
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    const auto result = meshOfPatches<float>(patches, 9, 9);
    ASSERT_TRUE(result);
    const Mesh& mesh = result->mesh;
    // In float too, no two vertices round to one.
    EXPECT_GT(closestVertexPair(mesh), result->weldDistance);
    const std::string path = makeTempDir() + "/teapot.obj";
    {
        std::ofstream file(path, std::ios::binary);
        ObjWriter writer(file, ObjFlavor::Swept);
        writer.write(mesh, "teapot");
        ASSERT_TRUE(writer.finish());
    }
    std::string error;
    const std::optional<ObjMesh> obj = readObj(path, &error);
    ASSERT_TRUE(obj) << error;
    const TeapotCounts expected = teapotCounts(9, 9);
    EXPECT_EQ(obj->positions.size(), expected.vertices);
    EXPECT_EQ(obj->normals.size(), expected.vertices + 1);
    EXPECT_EQ(obj->uvs.size(), 32u * 9 * 9);
    ASSERT_EQ(obj->corners.size(), 3 * expected.triangles);
    for (std::size_t c = 0; c < obj->corners.size(); ++c) {
        EXPECT_EQ(obj->corners[c].v, static_cast<int>(mesh.indices[c]));
        EXPECT_EQ(obj->corners[c].n, static_cast<int>(mesh.normalIndex(c)));
    }
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        EXPECT_EQ(glm::vec3(obj->positions[v]), mesh.positions[v]) << v;
}

/// The distance from p to the segment [a, b].
double distanceToSegment(const Point3& p, const Point3& a, const Point3& b) {
    const Vec3 ab = b - a;
    const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(a + t * ab - p);
}

/// The edges of a mesh used by one triangle.
template <class Real>
std::vector<std::pair<std::uint32_t, std::uint32_t>> boundaryEdges(const BasicMesh<Real>& mesh) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
        const std::uint32_t a = mesh.indices[c], b = mesh.indices[c - c % 3 + (c + 1) % 3];
        ++uses[{std::min(a, b), std::max(a, b)}];
    }
    std::vector<std::pair<std::uint32_t, std::uint32_t>> once;
    for (const auto& [edge, count] : uses)
        if (count == 1) once.push_back(edge);
    return once;
}

TEST(Teapot, ACoarseToleranceRefinesThePatchesWhoseTrianglesWouldFaceAway) {
    // At 1e-2 of its size and coarser, the bound alone leaves the spout's
    // lip, where the surface turns over, a few triangles that face away
    // from their corners' normals (checkMesh's inverted faces). Those
    // patches are sampled more finely until none does, still within the
    // tolerance, and no patch is sampled more coarsely than the bound asks.
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    const double size = sizeOf(patches);
    for (const double relative : {6e-2, 1.2e-2}) {
        const double tolerance = relative * size;
        const auto result = meshWithin<double>(patches, tolerance);
        ASSERT_TRUE(result);
        const MeshCheck c = checkMesh(result->mesh);
        EXPECT_EQ(c.invertedFaces, 0u) << relative;
        EXPECT_EQ(c.nonManifoldEdges + c.misorientedEdges + c.degenerate, 0u) << relative;
        EXPECT_LE(surfaceToMesh(patches, result->mesh, 2.0 * tolerance), tolerance) << relative;
        EXPECT_LE(meshToSurface(patches, *result), tolerance) << relative;
        std::size_t refined = 0;
        for (std::size_t p = 0; p < patches.size(); ++p) {
            const auto byBound = samplesForTolerance(secondDerivativeBound(patches[p]), tolerance, 2, 2);
            ASSERT_TRUE(byBound);
            EXPECT_GE(result->grid[p][0], (*byBound)[0]) << p;
            EXPECT_GE(result->grid[p][1], (*byBound)[1]) << p;
            if (result->grid[p][0] >= 2 * (*byBound)[0] - 1 && result->grid[p][1] >= 2 * (*byBound)[1] - 1) ++refined;
        }
        EXPECT_GT(refined, 0u) << relative << ": no patch was refined, so the test shows nothing";
    }
}

TEST(Teapot, WithinToleranceWithFewerTrianglesThanAGrid) {
    // At 1e-2, 1e-3 and 1e-4 of the teapot's size: every point of the
    // patches within the tolerance of the mesh and every point of the mesh
    // within it of its patch; patches of different counts stitched (no edge
    // used once but on the open rims, none more than twice), the collapsed
    // centres still one vertex with the limit normal; and fewer triangles
    // than the one uniform grid that comes as close.
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    ASSERT_EQ(patches.size(), 32u);
    const double size = sizeOf(patches);
    // The open rims, as the boundary of a fine uniform mesh (within 1e-4 of them).
    const auto fine = meshOfPatches<double>(patches, 65, 65);
    ASSERT_TRUE(fine);
    const auto rims = boundaryEdges(fine->mesh);
    ASSERT_EQ(rims.size(), teapotCounts(65, 65).boundaryEdges);
    for (const double relative : {1e-2, 1e-3, 1e-4}) {
        const double tolerance = relative * size;
        const auto result = meshWithin<double>(patches, tolerance);
        ASSERT_TRUE(result);
        const Mesh64& mesh = result->mesh;
        const double toMesh = surfaceToMesh(patches, mesh, 2.0 * tolerance),
                     toSurface = meshToSurface(patches, *result);
        EXPECT_LE(toMesh, tolerance) << relative;
        EXPECT_LE(toSurface, tolerance) << relative;
        const MeshCheck c = checkMesh(mesh);
        EXPECT_EQ(c.nonManifoldEdges + c.misorientedEdges + c.degenerate + c.invertedFaces, 0u) << relative;
        EXPECT_EQ(c.nonFinite + c.badIndices + c.nonUnitNormals, 0u);
        EXPECT_EQ(result->components, 4u);
        EXPECT_EQ(result->orientationConflicts, 0u);
        std::size_t stitched = 0;
        for (const auto& g : result->grid) stitched += g != result->grid[0];
        EXPECT_GT(stitched, 0u) << "patches of different counts";
        const auto open = boundaryEdges(mesh);
        EXPECT_EQ(open.size(), c.boundaryEdges);
        // Their ends lie on the rims, their midpoints within the tolerance.
        const auto fromRims = [&](const Point3& p) {
            double nearest = std::numeric_limits<double>::infinity();
            for (const auto& [x, y] : rims)
                nearest = std::min(nearest, distanceToSegment(p, fine->mesh.positions[x], fine->mesh.positions[y]));
            return nearest;
        };
        for (const auto& [a, b] : open) {
            const Point3 mid = 0.5 * (mesh.positions[a] + mesh.positions[b]);
            EXPECT_LE(fromRims(mesh.positions[a]), 2e-4) << "an edge used once away from the rims";
            EXPECT_LE(fromRims(mid), tolerance + 2e-4) << mid.x << " " << mid.y << " " << mid.z;
        }
        for (const auto& [centre, up] : {std::pair<Point3, double>{{0, 0, 3.15}, 1.0}, {{0, 0, 0}, -1.0}}) {
            const std::vector<std::uint32_t> near = verticesNear(mesh, centre, 1e-3);
            ASSERT_EQ(near.size(), 1u) << centre.z;
            for (const Vec3& normal : normalsAt(mesh, near[0])) EXPECT_LE(maxAbs(normal - Vec3(0, 0, up)), 1e-12);
        }
        const std::uint32_t n = uniformReaching(patches, toMesh, largestGrid(*result));
        const std::size_t uniform = teapotCounts(n, n).triangles;
        std::printf(
            "teapot, tolerance %.0e of its size (%.3e): surface to mesh %.3e, mesh to surface %.3e; %zu triangles, "
            "%zu vertices, %zu boundary edges; uniform %u x %u reaching %.3e: %zu triangles (%.2f times)\n",
            relative, tolerance, toMesh, toSurface, c.triangles, c.vertices, c.boundaryEdges, n, n, toMesh, uniform,
            static_cast<double>(uniform) / static_cast<double>(c.triangles));
        EXPECT_LT(c.triangles, uniform) << relative;
    }
}

}  // namespace
}  // namespace swept::test
