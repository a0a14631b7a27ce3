// findSelfIntersections and trianglesIntersect (mesh/intersections.h): pairs
// whose answer is known by construction (crossing, touching, coplanar,
// sharing a vertex or an edge), clean closed meshes, meshes that pass
// through themselves, and the accelerated search against every pair.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "swept/mesh/intersections.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/surface/sweep.h"
#include "test_support.h"

namespace swept::test {
namespace {

using Triangle = std::array<Point3, 3>;
using Pair = std::array<std::uint32_t, 2>;

/// A mesh of separate triangles (no shared indices).
Mesh64 soup(const std::vector<Triangle>& triangles) {
    Mesh64 m;
    for (const Triangle& t : triangles)
        for (const Point3& p : t) {
            m.indices.push_back(static_cast<std::uint32_t>(m.positions.size()));
            m.positions.push_back(p);
            m.normals.push_back({0, 0, 1});
        }
    return m;
}

/// Every pair f < g that trianglesIntersect counts: the O(F²) answer.
std::vector<Pair> bruteForce(const Mesh64& m) {
    std::vector<Pair> pairs;
    auto corners = [&](std::size_t f) {
        return Triangle{m.positions[m.indices[3 * f]], m.positions[m.indices[3 * f + 1]],
                        m.positions[m.indices[3 * f + 2]]};
    };
    for (std::size_t f = 0; f < m.triangleCount(); ++f)
        for (std::size_t g = f + 1; g < m.triangleCount(); ++g)
            if (trianglesIntersect(corners(f), corners(g)))
                pairs.push_back({static_cast<std::uint32_t>(f), static_cast<std::uint32_t>(g)});
    return pairs;
}

/// The search, with every pair reported, agrees with brute force pair for
/// pair; returns the number of pairs.
std::size_t expectSameAsBruteForce(const Mesh64& m) {
    const std::vector<Pair> expected = bruteForce(m);
    const MeshIntersections found = findSelfIntersections(m, std::numeric_limits<std::size_t>::max());
    EXPECT_EQ(found.pairs, expected.size());
    EXPECT_EQ(found.examples, expected);
    EXPECT_EQ(found.where.empty(), expected.empty());
    return expected.size();
}

/// trianglesIntersect(a, b) with the corners of each in every order and
/// the two swapped: the answer must not depend on either.
bool intersectAnyOrder(const Triangle& a, const Triangle& b) {
    const bool answer = trianglesIntersect(a, b);
    const std::array<std::array<int, 3>, 6> orders = {
        {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
    for (const auto& i : orders)
        for (const auto& j : orders) {
            const Triangle a2 = {a[i[0]], a[i[1]], a[i[2]]}, b2 = {b[j[0]], b[j[1]], b[j[2]]};
            EXPECT_EQ(trianglesIntersect(a2, b2), answer);
            EXPECT_EQ(trianglesIntersect(b2, a2), answer);
        }
    return answer;
}

TEST(TrianglesIntersect, TwoCrossingTrianglesAreOnePair) {
    // a in z = 0; b upright in y = 0.5, through a along x in [0, 1.5].
    const Triangle a = {{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}};
    const Triangle b = {{{-1, 0.5, -1}, {3, 0.5, -1}, {1, 0.5, 1}}};
    EXPECT_TRUE(intersectAnyOrder(a, b));
    const MeshIntersections found = findSelfIntersections(soup({a, b}));
    EXPECT_EQ(found.pairs, 1u);
    ASSERT_EQ(found.examples.size(), 1u);
    EXPECT_EQ(found.examples[0], (Pair{0, 1}));
    EXPECT_EQ(found.skipped, 0u);
    EXPECT_LE(glm::length(found.where.lo - Point3(0, 0.5, 0)), 1e-12);
    EXPECT_LE(glm::length(found.where.hi - Point3(1.5, 0.5, 0)), 1e-12);
    // Lifted clear of a: nothing.
    const Triangle lifted = {{b[0] + Vec3(0, 0, 1.5), b[1] + Vec3(0, 0, 1.5), b[2] + Vec3(0, 0, 1.5)}};
    EXPECT_FALSE(intersectAnyOrder(a, lifted));
    const MeshIntersections none = findSelfIntersections(soup({a, lifted}));
    EXPECT_EQ(none.pairs, 0u);
    EXPECT_TRUE(none.examples.empty());
    EXPECT_TRUE(none.where.empty());
}

TEST(TrianglesIntersect, SharedVerticesAndEdgesAloneAreNotIntersections) {
    const Triangle a = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};
    // One corner in common (the same coordinates: welded or not), at an angle.
    EXPECT_FALSE(intersectAnyOrder(a, {{{0, 0, 0}, {-1, 0, 1}, {0, -1, 1}}}));
    // Coplanar, in the opposite quadrant.
    EXPECT_FALSE(intersectAnyOrder(a, {{{0, 0, 0}, {-1, 0, 0}, {0, -1, 0}}}));
    // A whole edge in common, at an angle (a hinge) and coplanar unfolded.
    EXPECT_FALSE(intersectAnyOrder(a, {{{1, 0, 0}, {0, 1, 0}, {1, 1, 1}}}));
    EXPECT_FALSE(intersectAnyOrder(a, {{{1, 0, 0}, {0, 1, 0}, {1, 1, 0}}}));
    // As meshes: with shared indices, and with the corners repeated.
    Mesh64 hinge;
    hinge.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}, {-1, -1, 0.5}};
    hinge.normals.assign(5, {0, 0, 1});
    hinge.indices = {0, 1, 2, 1, 3, 2, 0, 4, 1};
    EXPECT_EQ(findSelfIntersections(hinge).pairs, 0u);
    EXPECT_EQ(
        findSelfIntersections(soup({a, {{{1, 0, 0}, {0, 1, 0}, {1, 1, 1}}}, {{{0, 0, 0}, {-1, -1, 0.5}, {1, 0, 0}}}}))
            .pairs,
        0u);
}

TEST(TrianglesIntersect, SharingAVertexAndCrossingBeyondItIsAPair) {
    const Triangle a = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};
    // Through a's plane along the diagonal x = y, starting at the shared corner.
    EXPECT_TRUE(intersectAnyOrder(a, {{{0, 0, 0}, {1, 1, 1}, {1, 1, -1}}}));
    // The same, but reaching only a's corner: nothing beyond it.
    EXPECT_FALSE(intersectAnyOrder(a, {{{0, 0, 0}, {-1, -1, 1}, {-1, -1, -1}}}));
    // Coplanar wedges that overlap, and one that lies along a's edge.
    EXPECT_TRUE(intersectAnyOrder(a, {{{0, 0, 0}, {2, 1, 0}, {1, 2, 0}}}));
    EXPECT_TRUE(intersectAnyOrder(a, {{{0, 0, 0}, {0.5, 0, 0}, {0.5, -1, 0}}}));
    // Folded onto each other across a shared edge (coplanar, same side).
    EXPECT_TRUE(intersectAnyOrder(a, {{{1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 0}}}));
    // A duplicate face.
    EXPECT_TRUE(intersectAnyOrder(a, {{a[2], a[0], a[1]}}));
}

TEST(TrianglesIntersect, TouchingWithoutSharingIsAPair) {
    // The closed triangles meet: contact counts where no vertex is shared.
    const Triangle a = {{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}};
    // A corner on a's face, and one on a's edge.
    EXPECT_TRUE(intersectAnyOrder(a, {{{0.5, 0.5, 0}, {1, 1, 1}, {0, 1, 1}}}));
    EXPECT_TRUE(intersectAnyOrder(a, {{{1, 0, 0}, {1, -1, 1}, {2, -1, 1}}}));
    // Edge across edge, at right angles.
    EXPECT_TRUE(intersectAnyOrder(a, {{{1, 1, 0}, {2, 2, 1}, {2, 2, -1}}}));
    // Just past the corner or edge: nothing.
    EXPECT_FALSE(intersectAnyOrder(a, {{{1.0000001, 1, 0}, {2, 2, 1}, {2, 2, -1}}}));
    EXPECT_FALSE(intersectAnyOrder(a, {{{1, -1e-30, 0}, {1, -1, 1}, {2, -1, 1}}}));
}

TEST(TrianglesIntersect, CoplanarTriangles) {
    const Triangle a = {{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}};
    // Overlapping, one inside the other, and the Star of David.
    EXPECT_TRUE(intersectAnyOrder(a, {{{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}}}));
    EXPECT_TRUE(intersectAnyOrder(a, {{{0.2, 0.2, 0}, {0.5, 0.2, 0}, {0.2, 0.5, 0}}}));
    EXPECT_TRUE(
        intersectAnyOrder({{{0, 0, 0}, {3, 0, 0}, {1.5, 2.6, 0}}}, {{{0, 1.7, 0}, {3, 1.7, 0}, {1.5, -0.9, 0}}}));
    // Apart, and touching along an edge segment with no vertex shared.
    EXPECT_FALSE(intersectAnyOrder(a, {{{3, 0, 0}, {4, 0, 0}, {3, 1, 0}}}));
    EXPECT_FALSE(intersectAnyOrder(a, {{{1.1, 1, 0}, {3, 0, 0}, {3, 2, 0}}}));
    EXPECT_TRUE(intersectAnyOrder(a, {{{0.5, 0, 0}, {1.5, 0, 0}, {1, -1, 0}}}));
    // Tilted off the coordinate planes: a rotated copy of each case
    // (coordinates no longer exact, the answers clear-cut).
    const auto tilt = [](const Triangle& t) {
        const Vec3 u = glm::normalize(Vec3(1, 2, 3)), v = glm::normalize(glm::cross(u, Vec3(0, 0, 1)));
        const Vec3 w = glm::cross(u, v);
        Triangle r;
        for (int k = 0; k < 3; ++k) r[k] = t[k].x * v + t[k].y * w + t[k].z * u;
        return r;
    };
    EXPECT_TRUE(intersectAnyOrder(tilt(a), tilt({{{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}}})));
    EXPECT_TRUE(intersectAnyOrder(tilt(a), tilt({{{0.2, 0.2, 0}, {0.5, 0.2, 0}, {0.2, 0.5, 0}}})));
    EXPECT_FALSE(intersectAnyOrder(tilt(a), tilt({{{3, 0, 0}, {4, 0, 0}, {3, 1, 0}}})));
    // The meshes: two coplanar overlapping triangles, and two sharing an edge.
    EXPECT_EQ(findSelfIntersections(soup({a, {{{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}}}})).pairs, 1u);
    Mesh64 square;
    square.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    square.normals.assign(4, {0, 0, 1});
    square.indices = {0, 1, 2, 0, 2, 3};
    EXPECT_EQ(findSelfIntersections(square).pairs, 0u);
    square.indices = {0, 1, 2, 0, 1, 3};  // the second folded back over the first
    EXPECT_EQ(findSelfIntersections(square).pairs, 1u);
}

TEST(TrianglesIntersect, DegenerateTrianglesIntersectNothing) {
    const Triangle a = {{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}};
    const Triangle line = {{{0, 0, -1}, {0.5, 0.5, 0}, {1, 1, 1}}};  // collinear, through a
    const Triangle point = {{{0.5, 0.5, 0}, {0.5, 0.5, 0}, {0.5, 0.5, 0}}};
    EXPECT_TRUE(degenerateTriangle(line));
    EXPECT_TRUE(degenerateTriangle(point));
    EXPECT_TRUE(degenerateTriangle({{{0, 0, 0}, {1, std::nan(""), 0}, {0, 1, 0}}}));
    EXPECT_FALSE(degenerateTriangle(a));
    EXPECT_FALSE(trianglesIntersect(a, line));
    EXPECT_FALSE(trianglesIntersect(point, a));
    Mesh64 m = soup({a, line, point});
    m.indices.insert(m.indices.end(), {0, 1, 99});  // an index out of range
    const MeshIntersections found = findSelfIntersections(m);
    EXPECT_EQ(found.pairs, 0u);
    EXPECT_EQ(found.skipped, 3u);
}

// ---------------------------------------------------------------------------
// Closed meshes.

Mesh64 tetrahedron(const Vec3& offset = Vec3(0.0), double size = 1.0) {
    Mesh64 m;
    m.positions = {{0, 0, 0}, {size, 0, 0}, {0, size, 0}, {0, 0, size}};
    for (auto& p : m.positions) p += offset;
    m.normals.assign(4, {0, 0, 1});
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    return m;
}

/// An icosahedron subdivided `levels` times, its vertices pushed onto the
/// unit sphere (shared between triangles through a map of edge midpoints).
Mesh64 icosphere(int levels) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    Mesh64 m;
    m.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    for (auto& p : m.positions) p = glm::normalize(p);
    m.indices = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4,  11, 10, 2,  10, 7, 6, 7, 1, 8,
                 3, 9,  4, 3, 4, 2, 3, 2, 6, 3, 6, 8,  3, 8,  9,  4, 9, 5, 2, 4,  11, 6,  2,  10, 8,  6, 7, 9, 8, 1};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        auto midpoint = [&](std::uint32_t i, std::uint32_t j) {
            const auto key = std::minmax(i, j);
            const auto it = midpoints.find(key);
            if (it != midpoints.end()) return it->second;
            m.positions.push_back(glm::normalize(m.positions[i] + m.positions[j]));
            return midpoints[key] = static_cast<std::uint32_t>(m.positions.size() - 1);
        };
        MeshArray<std::uint32_t> finer;
        for (std::size_t f = 0; f < m.indices.size() / 3; ++f) {
            const std::uint32_t a = m.indices[3 * f], b = m.indices[3 * f + 1], c = m.indices[3 * f + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        m.indices = std::move(finer);
    }
    m.normals = m.positions;
    return m;
}

/// The torus of radii R > r, n × m quads split in two, seam and all welded.
Mesh64 torus(double R, double r, std::uint32_t n, std::uint32_t m) {
    Mesh64 mesh;
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < m; ++j) {
            const double u = 2.0 * M_PI * i / n, v = 2.0 * M_PI * j / m;
            mesh.positions.push_back(
                {(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
            mesh.normals.push_back({std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)});
        }
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < m; ++j) {
            const std::uint32_t a = i * m + j, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m,
                                d = i * m + (j + 1) % m;
            mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
        }
    return mesh;
}

/// The latitude-longitude sphere: a fan of triangles at each pole around
/// its one vertex.
Mesh64 uvSphere(std::uint32_t rings, std::uint32_t segments) {
    Mesh64 mesh;
    mesh.positions.push_back({0, 0, 1});
    for (std::uint32_t i = 1; i < rings; ++i)
        for (std::uint32_t j = 0; j < segments; ++j) {
            const double theta = M_PI * i / rings, phi = 2.0 * M_PI * j / segments;
            mesh.positions.push_back(
                {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
        }
    mesh.positions.push_back({0, 0, -1});
    const auto bottom = static_cast<std::uint32_t>(mesh.positions.size() - 1);
    auto at = [&](std::uint32_t i, std::uint32_t j) { return 1 + (i - 1) * segments + j % segments; };
    for (std::uint32_t j = 0; j < segments; ++j) {
        mesh.indices.insert(mesh.indices.end(), {0, at(1, j), at(1, j + 1)});
        mesh.indices.insert(mesh.indices.end(), {bottom, at(rings - 1, j + 1), at(rings - 1, j)});
        for (std::uint32_t i = 1; i + 1 < rings; ++i)
            mesh.indices.insert(mesh.indices.end(),
                                {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
    mesh.normals = mesh.positions;
    return mesh;
}

/// Appends b's triangles to a (b's indices moved past a's vertices).
Mesh64 combined(Mesh64 a, const Mesh64& b) {
    const auto offset = static_cast<std::uint32_t>(a.positions.size());
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    for (const std::uint32_t i : b.indices) a.indices.push_back(i + offset);
    return a;
}

TEST(FindSelfIntersections, CleanClosedMeshesHaveNone) {
    EXPECT_EQ(findSelfIntersections(tetrahedron()).pairs, 0u);
    for (int levels = 0; levels <= 4; ++levels) {
        const Mesh64 sphere = icosphere(levels);
        const MeshIntersections found = findSelfIntersections(sphere);
        EXPECT_EQ(found.pairs, 0u) << levels;
        EXPECT_EQ(found.skipped, 0u);
        // In float too (the corners rounded, still clear of each other).
        Mesh inFloat;
        inFloat.positions.assign(sphere.positions.begin(), sphere.positions.end());
        inFloat.indices = sphere.indices;
        EXPECT_EQ(findSelfIntersections(inFloat).pairs, 0u) << levels;
    }
    EXPECT_EQ(findSelfIntersections(torus(1.0, 0.3, 64, 24)).pairs, 0u);
    EXPECT_EQ(findSelfIntersections(torus(1.0, 0.999, 96, 48)).pairs, 0u) << "a torus with a tiny hole";
    EXPECT_EQ(findSelfIntersections(uvSphere(32, 48)).pairs, 0u);
    // A capped tube: planar fans at both ends, sharing the rings' vertices.
    SweepParams params;
    params.caps = true;
    std::vector<Frame> frames(6);
    for (std::size_t j = 0; j < frames.size(); ++j) frames[j].origin = {0.0, 0.0, 0.4 * static_cast<double>(j)};
    const auto tube = sweepAlong<double>(sampleCircle(Circle{{0.0, 0.0}, 0.7}, 40), frames, params);
    ASSERT_TRUE(tube.closed);
    EXPECT_EQ(findSelfIntersections(tube.mesh).pairs, 0u);
    EXPECT_EQ(findSelfIntersections(tube.mesh).skipped, 0u);
}

TEST(FindSelfIntersections, InterpenetratingSolidsAgreeWithBruteForce) {
    // Two tetrahedra through each other, one through a sphere, two tori linked.
    const Mesh64 pair = combined(tetrahedron(), tetrahedron(Vec3(0.25, 0.25, 0.25)));
    const MeshIntersections found = findSelfIntersections(pair);
    EXPECT_GT(found.pairs, 0u);
    expectSameAsBruteForce(pair);
    // Disjoint: none; one face flush against another (coplanar overlap): pairs.
    EXPECT_EQ(findSelfIntersections(combined(tetrahedron(), tetrahedron(Vec3(2, 0, 0)))).pairs, 0u);
    const Mesh64 flush = combined(tetrahedron(), tetrahedron(Vec3(0.1, 0.1, -1)));
    EXPECT_GT(findSelfIntersections(flush).pairs, 0u);
    expectSameAsBruteForce(flush);
    expectSameAsBruteForce(combined(icosphere(2), tetrahedron(Vec3(0.5, 0.5, 0.5))));
    Mesh64 second = torus(1.0, 0.3, 24, 12);
    for (Point3& p : second.positions) p = {p.x + 1.0, p.z, p.y};  // turned into the xz-plane, linked
    const Mesh64 linked = combined(torus(1.0, 0.3, 24, 12), second);
    const MeshIntersections chain = findSelfIntersections(linked);
    EXPECT_EQ(chain.pairs, 0u) << "linked but apart";
    Mesh64 third = second;
    for (Point3& p : third.positions) p.x -= 0.5;  // now through the first tube
    expectSameAsBruteForce(combined(torus(1.0, 0.3, 24, 12), third));
    EXPECT_GT(findSelfIntersections(combined(torus(1.0, 0.3, 24, 12), third)).pairs, 0u);
}

TEST(FindSelfIntersections, RandomSoupsAgreeWithBruteForce) {
    Rng rng(4242);
    std::array<std::size_t, 4> pairs{};
    for (int trial = 0; trial < 40; ++trial) {
        Mesh64 m;
        const int kind = trial % 4;
        // 0: free triangles; 1: corners drawn from a few shared vertices
        // (shared vertices and edges, duplicates); 2: all in z = 0 on a
        // small integer grid (coplanar, exact ties); 3: on an integer grid
        // in space (corners on edges and faces, exactly).
        const std::size_t vertices = kind == 1 ? 40 : 3 * 150;
        for (std::size_t v = 0; v < vertices; ++v) {
            if (kind == 2)
                m.positions.push_back({rng.integer(0, 12), rng.integer(0, 12), 0});
            else if (kind == 3)
                m.positions.push_back({rng.integer(0, 6), rng.integer(0, 6), rng.integer(0, 6)});
            else
                m.positions.push_back(rng.point(0.0, 4.0));
        }
        m.normals.assign(vertices, {0, 0, 1});
        for (std::uint32_t f = 0; f < 150; ++f) {
            if (kind == 1) {
                for (int c = 0; c < 3; ++c) m.indices.push_back(static_cast<std::uint32_t>(rng.integer(0, 39)));
            } else if (kind == 0) {
                // Small triangles: a corner and two short offsets.
                const Point3 a = m.positions[3 * f];
                m.positions[3 * f + 1] = a + rng.point(-0.7, 0.7);
                m.positions[3 * f + 2] = a + rng.point(-0.7, 0.7);
                m.indices.insert(m.indices.end(), {3 * f, 3 * f + 1, 3 * f + 2});
            } else {
                m.indices.insert(m.indices.end(), {3 * f, 3 * f + 1, 3 * f + 2});
            }
        }
        SCOPED_TRACE(trial);
        pairs[static_cast<std::size_t>(kind)] += expectSameAsBruteForce(m);
    }
    // Each kind has pairs to find (and many more that it must not).
    for (const std::size_t count : pairs) EXPECT_GT(count, 50u);
    std::printf("random soups: %zu, %zu, %zu, %zu intersecting pairs\n", pairs[0], pairs[1], pairs[2], pairs[3]);
}

/// An independent verdict for two triangles in general position: the
/// separating axis test (the two normals and the nine cross products of
/// edges), in double, with the margin by which the best axis separates
/// them (or the least overlap over all axes, negative).
double separation(const Triangle& a, const Triangle& b) {
    std::vector<Vec3> axes = {glm::cross(a[1] - a[0], a[2] - a[0]), glm::cross(b[1] - b[0], b[2] - b[0])};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) axes.push_back(glm::cross(a[(i + 1) % 3] - a[i], b[(j + 1) % 3] - b[j]));
    double best = -std::numeric_limits<double>::infinity();
    for (const Vec3& axis : axes) {
        const double length = glm::length(axis);
        if (length < 1e-9) continue;
        double aLo = std::numeric_limits<double>::infinity(), aHi = -aLo, bLo = aLo, bHi = -aLo;
        for (int k = 0; k < 3; ++k) {
            aLo = std::min(aLo, glm::dot(a[k], axis) / length), aHi = std::max(aHi, glm::dot(a[k], axis) / length);
            bLo = std::min(bLo, glm::dot(b[k], axis) / length), bHi = std::max(bHi, glm::dot(b[k], axis) / length);
        }
        best = std::max(best, std::max(bLo - aHi, aLo - bHi));
    }
    return best;
}

TEST(TrianglesIntersect, AgreesWithSeparatingAxesInGeneralPosition) {
    Rng rng(777);
    int crossing = 0, apart = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const Triangle a = {{rng.point(0, 1), rng.point(0, 1), rng.point(0, 1)}};
        const Triangle b = {{rng.point(0, 1), rng.point(0, 1), rng.point(0, 1)}};
        const double margin = separation(a, b);
        if (std::abs(margin) < 1e-6) continue;  // too close to call in double
        const bool expected = margin < 0.0;
        EXPECT_EQ(trianglesIntersect(a, b), expected) << trial;
        (expected ? crossing : apart) += 1;
    }
    EXPECT_GT(crossing, 1000);
    EXPECT_GT(apart, 1000);
}

TEST(FindSelfIntersections, AFoldedStripIsFound) {
    // A ribbon over the figure eight (sin 2t, sin t), z in [0, 1]: it passes
    // through itself along the z-axis, where t = 0 meets t = π.
    for (const std::uint32_t n : {40u, 41u, 97u}) {
        Mesh64 strip;
        for (std::uint32_t i = 0; i < n; ++i) {
            const double t = 2.0 * M_PI * (i + 0.25) / n;
            for (const double z : {0.0, 1.0}) strip.positions.push_back({std::sin(2.0 * t), std::sin(t), z});
        }
        strip.normals.assign(strip.positions.size(), {0, 0, 1});
        for (std::uint32_t i = 0; i < n; ++i) {
            const std::uint32_t a = 2 * i, b = 2 * ((i + 1) % n);
            strip.indices.insert(strip.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
        }
        const MeshIntersections found = findSelfIntersections(strip);
        SCOPED_TRACE(n);
        EXPECT_GE(found.pairs, 1u);
        expectSameAsBruteForce(strip);
        // Where: along the z-axis, over the strip's whole height.
        const double step = 2.0 * 2.0 * M_PI / n;  // |d/dt| <= sqrt(5) < 2 per unit t, generously
        EXPECT_LE(found.where.lo.z, 1e-12);
        EXPECT_GE(found.where.hi.z, 1.0 - 1e-12);
        EXPECT_LE(std::max(std::abs(found.where.lo.x), std::abs(found.where.hi.x)), step);
        EXPECT_LE(std::max(std::abs(found.where.lo.y), std::abs(found.where.hi.y)), step);
    }
}

TEST(FindSelfIntersections, ExamplesAreTheFirstPairsUpToTheLimit) {
    const Mesh64 m = combined(icosphere(2), icosphere(2));  // two copies: every face duplicated
    const std::vector<Pair> all = bruteForce(m);
    ASSERT_GT(all.size(), 20u);
    for (const std::size_t limit : {std::size_t(0), std::size_t(1), std::size_t(16), all.size() + 5}) {
        const MeshIntersections found = findSelfIntersections(m, limit);
        EXPECT_EQ(found.pairs, all.size());
        const std::size_t reported = std::min(limit, all.size());
        ASSERT_EQ(found.examples.size(), reported);
        EXPECT_TRUE(std::equal(found.examples.begin(), found.examples.end(), all.begin()));
    }
}

}  // namespace
}  // namespace swept::test
