// checkMesh and judge (mesh/check.h) on small hand-built meshes whose every
// count is known: a tetrahedron and its defects one at a time; then the edge
// counts of random meshes against a plain sort of every edge, in one pass
// and in many, and the sums whatever the number of threads.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "swept/math/parallel.h"
#include "swept/mesh/check.h"
#include "swept/mesh/combine.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// The tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1), moved by `offset`,
/// faces counter-clockwise seen from outside, normals per vertex pointing
/// away from the centroid. Volume 1/6, area 3/2 + √3/2.
Mesh64 tetrahedron(const glm::dvec3& offset = glm::dvec3{0.0}) {
    Mesh64 m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const glm::dvec3 centroid{0.25, 0.25, 0.25};
    for (const auto& p : m.positions) m.normals.push_back(glm::normalize(p - centroid));
    for (auto& p : m.positions) p += offset;
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    return m;
}

void flipFace(Mesh64& m, std::size_t f) { std::swap(m.indices[3 * f + 1], m.indices[3 * f + 2]); }

bool hasFailure(const MeshVerdict& v, const std::string& fragment) {
    for (const std::string& f : v.failures)
        if (f.find(fragment) != std::string::npos) return true;
    return false;
}

TEST(CheckMesh, TetrahedronIsClosedWithVolumeOneSixth) {
    Rng rng(1201);
    for (int trial = 0; trial < 200; ++trial) {
        const glm::dvec3 offset = trial == 0 ? glm::dvec3{0.0} : rng.point(-10.0, 10.0);
        const Mesh64 m = tetrahedron(offset);
        const MeshCheck c = checkMesh(m);
        EXPECT_EQ(c.vertices, 4u);
        EXPECT_EQ(c.triangles, 4u);
        EXPECT_EQ(c.nonFinite, 0u);
        EXPECT_EQ(c.badIndices, 0u);
        EXPECT_EQ(c.nonUnitNormals, 0u);
        EXPECT_EQ(c.degenerate, 0u);
        EXPECT_EQ(c.nonManifoldEdges, 0u);
        EXPECT_EQ(c.misorientedEdges, 0u);
        EXPECT_EQ(c.boundaryEdges, 0u);
        EXPECT_EQ(c.invertedFaces, 0u);
        EXPECT_TRUE(c.watertight());
        // A closed surface's volume does not depend on where it sits.
        EXPECT_NEAR(c.signedVolume, 1.0 / 6.0, 1e-13);
        EXPECT_NEAR(c.area, 1.5 + std::sqrt(3.0) / 2.0, 1e-13);
        EXPECT_TRUE(judge(c, true).ok);
        EXPECT_TRUE(judge(c, false).ok);
        EXPECT_TRUE(judge(c, true).failures.empty());
    }
}

TEST(CheckMesh, WindingGivesTheSignOfTheVolume) {
    Mesh64 m = tetrahedron({1.0, 2.0, 3.0});
    for (std::size_t f = 0; f < 4; ++f) flipFace(m, f);
    for (auto& n : m.normals) n = -n;  // normals follow the winding: no inverted faces
    const MeshCheck c = checkMesh(m);
    EXPECT_NEAR(c.signedVolume, -1.0 / 6.0, 1e-13);
    EXPECT_EQ(c.misorientedEdges, 0u);
    EXPECT_EQ(c.invertedFaces, 0u);
    EXPECT_TRUE(c.watertight());
    const MeshVerdict closed = judge(c, true);
    EXPECT_FALSE(closed.ok);
    ASSERT_EQ(closed.failures.size(), 1u);
    EXPECT_TRUE(hasFailure(closed, "volume"));
    EXPECT_TRUE(judge(c, false).ok);  // an open-surface verdict does not look at the volume
}

TEST(CheckMesh, FlippedFaceIsMisorientedAndInverted) {
    for (std::size_t f = 0; f < 4; ++f) {
        Mesh64 m = tetrahedron({0.5, -1.0, 2.0});
        flipFace(m, f);
        const MeshCheck c = checkMesh(m);
        EXPECT_EQ(c.misorientedEdges, 3u) << "face " << f;  // each of its edges runs the same way as its neighbour's
        EXPECT_EQ(c.invertedFaces, 1u) << "face " << f;
        EXPECT_EQ(c.boundaryEdges, 0u);
        EXPECT_EQ(c.nonManifoldEdges, 0u);
        // The volume changes by twice that face's tetrahedron with the origin.
        const glm::dvec3 a = m.positions[m.indices[3 * f]], b = m.positions[m.indices[3 * f + 1]],
                         d = m.positions[m.indices[3 * f + 2]];
        EXPECT_NEAR(c.signedVolume, 1.0 / 6.0 + 2.0 * glm::dot(a, glm::cross(b, d)) / 6.0, 1e-12);
        const MeshVerdict v = judge(c, true);
        EXPECT_FALSE(v.ok);
        EXPECT_TRUE(hasFailure(v, "3 edges with inconsistent winding"));
        EXPECT_TRUE(hasFailure(v, "1 inverted faces"));
        EXPECT_FALSE(judge(c, false).ok);
    }
}

TEST(CheckMesh, OpenSurfaceHasBoundaryEdges) {
    Mesh64 m = tetrahedron();
    m.indices.resize(9);  // drop the slanted face
    const MeshCheck c = checkMesh(m);
    EXPECT_EQ(c.boundaryEdges, 3u);
    EXPECT_FALSE(c.watertight());
    EXPECT_NEAR(c.area, 1.5, 1e-15);
    EXPECT_TRUE(judge(c, false).ok);
    const MeshVerdict v = judge(c, true);
    EXPECT_FALSE(v.ok);
    EXPECT_TRUE(hasFailure(v, "3 boundary edges"));
}

TEST(CheckMesh, EdgeOfThreeTrianglesIsNonManifold) {
    Mesh64 m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
    m.normals.assign(5, {0, 0, 1});
    m.indices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
    const MeshCheck c = checkMesh(m);
    EXPECT_EQ(c.nonManifoldEdges, 1u);
    EXPECT_EQ(c.misorientedEdges, 1u);  // 0 -> 1 is used by the first and the third
    EXPECT_EQ(c.boundaryEdges, 6u);
    const MeshVerdict v = judge(c, false);
    EXPECT_FALSE(v.ok);
    EXPECT_TRUE(hasFailure(v, "1 edges shared by more than two triangles"));
}

TEST(CheckMesh, DegenerateTriangles) {
    Mesh64 m = tetrahedron();
    // A repeated vertex, and three collinear points (zero area).
    m.positions.push_back({0.5, 0.5, 0.0});
    m.normals.push_back({0, 0, 1});
    m.indices.insert(m.indices.end(), {1, 1, 2, 1, 4, 2});
    const MeshCheck c = checkMesh(m);
    EXPECT_EQ(c.degenerate, 2u);
    EXPECT_EQ(c.invertedFaces, 0u);  // not judged for degenerate triangles
    const MeshVerdict v = judge(c, true);
    EXPECT_FALSE(v.ok);
    EXPECT_TRUE(hasFailure(v, "2 degenerate triangles"));
    // Degenerate means flat against the triangle's own size (|e1 × e2| at
    // most 1e-12 of the longest edge squared), not merely small: a tiny
    // tetrahedron, and a tiny triangle beside a large one, are proper.
    Mesh64 small = tetrahedron();
    for (auto& p : small.positions) p *= 1e-6;
    EXPECT_EQ(checkMesh(small).degenerate, 0u);
    EXPECT_NEAR(checkMesh(small).signedVolume, 1e-18 / 6.0, 1e-30);
    Mesh64 mixed;
    mixed.positions = {{0, 0, 0}, {1000, 0, 0}, {0, 1000, 0}, {0, 0, 0}, {1e-4, 0, 0}, {0, 1e-4, 0}};
    mixed.normals.assign(6, {0, 0, 1});
    mixed.indices = {0, 1, 2, 3, 4, 5};
    EXPECT_EQ(checkMesh(mixed).degenerate, 0u);
    // Nearly collinear corners: |e1 × e2| = 1e-13 |e|^2 is degenerate, 1e-11 is not.
    for (double height : {1e-13, 1e-11}) {
        Mesh64 flat;
        flat.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, height, 0}};
        flat.normals.assign(3, {0, 0, 1});
        flat.indices = {0, 1, 2};
        EXPECT_EQ(checkMesh(flat).degenerate, height < 1e-12 ? 1u : 0u) << "height " << height;
    }
}

TEST(CheckMesh, SliversAreAWarning) {
    // A triangle whose height over its longest edge is below 2^-22 (two float
    // ulps) of its largest coordinate is a sliver: counted, and a warning,
    // not a failure. Heights 1e-7 and 1e-6 at coordinates about 1, so the
    // threshold 2.4e-7 lies between them.
    for (double height : {1e-7, 1e-6}) {
        Mesh64 m;
        m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, height, 0}};
        m.normals.assign(3, {0, 0, 1});
        m.indices = {0, 1, 2};
        const MeshCheck c = checkMesh(m);
        EXPECT_EQ(c.degenerate, 0u);
        EXPECT_EQ(c.slivers, height < 2.4e-7 ? 1u : 0u) << "height " << height;
        const MeshVerdict v = judge(c, false);
        EXPECT_TRUE(v.ok) << "height " << height;
        EXPECT_EQ(v.warnings.size(), c.slivers);
    }
    // The threshold grows with the distance from the origin: the same
    // triangle moved to x = 100 is a sliver.
    Mesh64 far;
    far.positions = {{100, 0, 0}, {101, 0, 0}, {100.5, 1e-6, 0}};
    far.normals.assign(3, {0, 0, 1});
    far.indices = {0, 1, 2};
    EXPECT_EQ(checkMesh(far).slivers, 1u);
    EXPECT_NE(judge(checkMesh(far), false).warnings.front().find("1 slivers"), std::string::npos);
    // The tetrahedron has none.
    EXPECT_EQ(checkMesh(tetrahedron()).slivers, 0u);
    EXPECT_TRUE(judge(checkMesh(tetrahedron()), true).warnings.empty());
}

TEST(CheckMesh, NonFiniteNumbers) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    {
        Mesh64 m = tetrahedron();
        m.positions[2].y = nan;
        EXPECT_EQ(checkMesh(m).nonFinite, 1u);
        EXPECT_TRUE(hasFailure(judge(checkMesh(m), true), "non-finite"));
    }
    {
        Mesh64 m = tetrahedron();
        m.normals[1] = {inf, 0, 0};
        m.normals[3].z = nan;
        EXPECT_EQ(checkMesh(m).nonFinite, 2u);
    }
    {
        Mesh64 m = tetrahedron();
        m.uvs = {{0, 0}, {1, 0}, {nan, 1}, {0, 1}};
        EXPECT_EQ(checkMesh(m).nonFinite, 1u);
    }
    {
        Mesh m;  // float
        m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        m.normals.assign(3, {0, 0, 1});
        m.indices = {0, 1, 2};
        m.positions[0].x = std::numeric_limits<float>::quiet_NaN();
        EXPECT_EQ(checkMesh(m).nonFinite, 1u);
    }
}

TEST(CheckMesh, BadIndices) {
    {
        Mesh64 m = tetrahedron();
        m.indices[4] = 4;  // one past the last vertex
        m.indices[7] = 1000;
        const MeshCheck c = checkMesh(m);
        EXPECT_EQ(c.badIndices, 2u);
        EXPECT_TRUE(hasFailure(judge(c, false), "2 bad indices"));
    }
    {
        Mesh64 m = tetrahedron();
        m.normals.pop_back();  // per-position normals must match the positions
        EXPECT_GT(checkMesh(m).badIndices, 0u);
    }
    {
        Mesh64 m = tetrahedron();
        m.normalIndices.assign(m.indices.size() - 1, 0);  // wrong length
        EXPECT_GT(checkMesh(m).badIndices, 0u);
    }
    {
        Mesh64 m = tetrahedron();
        m.normalIndices = m.indices;
        m.normalIndices[5] = 4;  // past the last normal
        EXPECT_EQ(checkMesh(m).badIndices, 1u);
    }
    {
        Mesh64 m = tetrahedron();
        m.normalIndices.assign(m.indices.size() + 3, 0);  // more corners than the mesh has
        EXPECT_GT(checkMesh(m).badIndices, 0u);
    }
    {
        // The last triangle indexes its normal; the others take their
        // positions', and one of those positions has none.
        Mesh64 m = tetrahedron();
        m.normalIndices = {0, 0, 0};
        EXPECT_EQ(checkMesh(m).badIndices, 0u);
        m.normals.resize(2);
        EXPECT_GT(checkMesh(m).badIndices, 0u);
    }
}

TEST(CheckMesh, NormalIndicesOfTheLastTrianglesOnly) {
    // The cube's top face (triangles 10 and 11) with a normal of its own,
    // the other faces with their corners' position normals: the index of
    // each corner is its position's before the indexed triangles, and
    // indexEveryNormal writes the same indices out for every corner.
    Mesh64 m;
    for (int i = 0; i < 8; ++i) m.positions.push_back({i & 1 ? 1.0 : 0.0, i & 2 ? 1.0 : 0.0, i & 4 ? 1.0 : 0.0});
    for (const auto& p : m.positions) m.normals.push_back(glm::normalize(p - glm::dvec3(0.5)));
    m.normals.push_back({0.0, 0.0, 1.0});
    const std::uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& q : quads) m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    m.normalIndices.assign(6, 8);
    EXPECT_EQ(m.normalIndexStart(), 30u);
    for (std::size_t c = 0; c < 36; ++c) EXPECT_EQ(m.normalIndex(c), c < 30 ? m.indices[c] : 8u) << c;
    const MeshCheck c = checkMesh(m);
    EXPECT_EQ(c.badIndices, 0u);
    EXPECT_EQ(c.invertedFaces, 0u);
    EXPECT_TRUE(judge(c, true).ok);
    Mesh64 every = m;
    indexEveryNormal(every);
    ASSERT_EQ(every.normalIndices.size(), 36u);
    for (std::size_t k = 0; k < 36; ++k) EXPECT_EQ(every.normalIndex(k), m.normalIndex(k)) << k;
    // Turned inside out, corner by corner the same normals, negated.
    Mesh64 flipped = m;
    flipOrientation(flipped);
    for (std::size_t k = 0; k < 36; ++k) {
        const std::size_t from = k % 3 == 0 ? k : (k % 3 == 1 ? k + 1 : k - 1);
        EXPECT_EQ(flipped.indices[k], m.indices[from]);
        EXPECT_EQ(flipped.normals[flipped.normalIndex(k)], -m.normals[m.normalIndex(from)]) << k;
    }
    EXPECT_EQ(checkMesh(flipped).invertedFaces, 0u);
    EXPECT_LT(checkMesh(flipped).signedVolume, 0.0);
    // Joined after a mesh whose normals follow its positions, and before one
    // that indexes all of its own: each corner keeps its normal.
    Mesh64 plain = m;
    plain.normalIndices.clear();
    plain.normals.resize(8);
    Mesh64 joined = plain;
    appendMesh(joined, Mesh64(m));
    appendMesh(joined, Mesh64(every));
    ASSERT_EQ(joined.indices.size(), 3u * 36u);
    for (std::size_t k = 0; k < 36; ++k) {
        EXPECT_EQ(joined.normals[joined.normalIndex(k)], plain.normals[plain.normalIndex(k)]);
        EXPECT_EQ(joined.normals[joined.normalIndex(36 + k)], m.normals[m.normalIndex(k)]);
        EXPECT_EQ(joined.normals[joined.normalIndex(72 + k)], m.normals[m.normalIndex(k)]);
    }
    EXPECT_EQ(checkMesh(joined).badIndices, 0u);
}

TEST(CheckMesh, SeparateNormalIndices) {
    // A cube: 8 positions, 6 face normals indexed per corner (flat shading).
    Mesh64 m;
    for (int i = 0; i < 8; ++i) m.positions.push_back({i & 1 ? 1.0 : 0.0, i & 2 ? 1.0 : 0.0, i & 4 ? 1.0 : 0.0});
    m.normals = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
    // Each face as two triangles, counter-clockwise seen from outside.
    const std::uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (std::uint32_t f = 0; f < 6; ++f) {
        const auto& q = quads[f];
        m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
        m.normalIndices.insert(m.normalIndices.end(), 6, f);
    }
    MeshCheck c = checkMesh(m);
    EXPECT_EQ(c.triangles, 12u);
    EXPECT_EQ(c.badIndices, 0u);
    EXPECT_EQ(c.boundaryEdges, 0u);
    EXPECT_EQ(c.misorientedEdges, 0u);
    EXPECT_EQ(c.invertedFaces, 0u);
    EXPECT_NEAR(c.signedVolume, 1.0, 1e-15);
    EXPECT_NEAR(c.area, 6.0, 1e-15);
    EXPECT_TRUE(judge(c, true).ok);
    // Pointing one face's corners at the opposite normal inverts its two triangles.
    for (std::size_t k = 0; k < 6; ++k) m.normalIndices[k] = 1;
    c = checkMesh(m);
    EXPECT_EQ(c.invertedFaces, 2u);
    EXPECT_EQ(c.misorientedEdges, 0u);
    EXPECT_FALSE(judge(c, true).ok);
}

TEST(CheckMesh, NonUnitNormals) {
    Mesh64 m = tetrahedron();
    m.normals[0] *= 1.01;
    m.normals[1] *= 1.0005;  // within 1e-3
    const MeshCheck c = checkMesh(m);
    EXPECT_EQ(c.nonUnitNormals, 1u);
    EXPECT_TRUE(hasFailure(judge(c, true), "1 normals of non-unit length"));
}

TEST(CheckMesh, FloatAndDoubleAgree) {
    Rng rng(1202);
    for (int trial = 0; trial < 100; ++trial) {
        const Mesh64 d = tetrahedron(rng.point(-3.0, 3.0));
        Mesh f;
        for (const auto& p : d.positions) f.positions.push_back(glm::vec3(p));
        for (const auto& n : d.normals) f.normals.push_back(glm::vec3(n));
        f.indices = d.indices;
        const MeshCheck a = checkMesh(d), b = checkMesh(f);
        EXPECT_NEAR(a.signedVolume, b.signedVolume, 1e-5);
        EXPECT_NEAR(a.area, b.area, 1e-5);
        EXPECT_EQ(b.boundaryEdges + b.misorientedEdges + b.invertedFaces + b.degenerate + b.nonUnitNormals, 0u);
    }
}

/// The edge counts the plain way, as checkMesh counted them before its
/// table of buckets: two sorted arrays of every corner's edge, directed and
/// undirected.
struct EdgeCounts {
    std::size_t boundary = 0, nonManifold = 0, misoriented = 0;
};
EdgeCounts sortedEdgeCounts(const std::vector<std::uint32_t>& indices) {
    std::vector<std::uint64_t> directed, undirected;
    for (std::size_t k = 0; k < indices.size(); ++k) {
        const std::uint32_t from = indices[k], to = indices[k % 3 == 2 ? k - 2 : k + 1];
        directed.push_back(std::uint64_t(from) << 32 | to);
        undirected.push_back(std::uint64_t(std::min(from, to)) << 32 | std::max(from, to));
    }
    std::sort(directed.begin(), directed.end());
    std::sort(undirected.begin(), undirected.end());
    EdgeCounts e;
    for (std::size_t k = 0; k < directed.size();) {
        std::size_t j = k;
        while (j < directed.size() && directed[j] == directed[k]) ++j;
        e.misoriented += j - k >= 2 ? 1 : 0;
        k = j;
    }
    for (std::size_t k = 0; k < undirected.size();) {
        std::size_t j = k;
        while (j < undirected.size() && undirected[j] == undirected[k]) ++j;
        if (std::uint32_t(undirected[k] >> 32) != std::uint32_t(undirected[k])) {
            e.boundary += j - k == 1 ? 1 : 0;
            e.nonManifold += j - k > 2 ? 1 : 0;
        }
        k = j;
    }
    return e;
}

/// A rows x columns grid of quads, two triangles each, with random defects:
/// flipped, repeated and collapsed triangles and stray ones.
Mesh randomMesh(Rng& rng, int rows, int columns) {
    Mesh m;
    for (int i = 0; i <= rows; ++i)
        for (int j = 0; j <= columns; ++j) m.positions.push_back({float(j), float(i), float(rng.uniform(-0.1, 0.1))});
    m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
    const auto at = [&](int i, int j) { return std::uint32_t(i * (columns + 1) + j); };
    const auto vertex = [&] { return std::uint32_t(rng.integer(0, int(m.positions.size()) - 1)); };
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < columns; ++j) {
            std::uint32_t t[6] = {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i + 1, j)};
            for (int k = 0; k < 2; ++k) {
                std::uint32_t* c = t + 3 * k;
                const int defect = rng.integer(0, 19);
                if (defect == 0) std::swap(c[1], c[2]);  // flipped
                if (defect == 1) c[2] = c[1];            // a repeated vertex
                if (defect == 2) c[0] = c[1] = c[2];     // collapsed to a point
                if (defect == 3) continue;               // a hole
                m.indices.insert(m.indices.end(), c, c + 3);
                if (defect == 4) m.indices.insert(m.indices.end(), c, c + 3);                    // twice
                if (defect == 5) m.indices.insert(m.indices.end(), {c[0], vertex(), vertex()});  // stray
            }
        }
    return m;
}

TEST(CheckMesh, EdgeCountsMatchASortOfEveryEdgeInOnePassOrMany) {
    Rng rng(1203);
    for (int trial = 0; trial < 300; ++trial) {
        const Mesh m = randomMesh(rng, rng.integer(1, 12), rng.integer(1, 12));
        const EdgeCounts expected = sortedEdgeCounts(std::vector<std::uint32_t>(m.indices.begin(), m.indices.end()));
        // A table of every edge, of a few buckets a pass, of one bucket a pass.
        for (const std::size_t budget : {std::size_t(1) << 20, std::size_t(40), std::size_t(1)})
            for (const bool wide : {false, true}) {
                const MeshCheck c = detail::checkMesh(m, budget, wide);
                EXPECT_EQ(c.boundaryEdges, expected.boundary) << "trial " << trial << " budget " << budget;
                EXPECT_EQ(c.nonManifoldEdges, expected.nonManifold) << "trial " << trial << " budget " << budget;
                EXPECT_EQ(c.misorientedEdges, expected.misoriented) << "trial " << trial << " budget " << budget;
            }
    }
    // The clean grid: its rim is its boundary, 2 (rows + columns) edges.
    for (int trial = 0; trial < 3; ++trial) {
        Mesh grid;
        const int rows = 7, columns = 9;
        for (int i = 0; i <= rows; ++i)
            for (int j = 0; j <= columns; ++j) grid.positions.push_back({float(j), float(i), 0.0f});
        grid.normals.assign(grid.positions.size(), glm::vec3(0, 0, 1));
        for (std::uint32_t i = 0; i < std::uint32_t(rows); ++i)
            for (std::uint32_t j = 0; j < std::uint32_t(columns); ++j) {
                const std::uint32_t a = i * (columns + 1) + j, b = a + 1, d = a + columns + 1, e = d + 1;
                grid.indices.insert(grid.indices.end(), {a, b, e, a, e, d});
            }
        const MeshCheck c = detail::checkMesh(grid, std::size_t(8) << trial, trial == 2);
        EXPECT_EQ(c.boundaryEdges, std::size_t(2 * (rows + columns)));
        EXPECT_EQ(c.nonManifoldEdges + c.misorientedEdges + c.degenerate + c.invertedFaces, 0u);
        EXPECT_NEAR(c.area, rows * columns, 1e-9);
    }
}

TEST(CheckMesh, SumsAreTheSameToTheLastBitOnAnyNumberOfThreads) {
    Rng rng(1204);
    const Mesh m = randomMesh(rng, 300, 600);  // 360 000 triangles: several ranges of blocks
    setThreadCount(1);
    const MeshCheck one = checkMesh(m);
    for (const unsigned threads : {2u, 7u}) {
        setThreadCount(threads);
        const MeshCheck c = checkMesh(m);
        EXPECT_EQ(c.area, one.area) << threads << " threads";
        EXPECT_EQ(c.signedVolume, one.signedVolume) << threads << " threads";
        EXPECT_EQ(c.degenerate, one.degenerate);
        EXPECT_EQ(c.invertedFaces, one.invertedFaces);
        EXPECT_EQ(c.boundaryEdges, one.boundaryEdges);
        EXPECT_EQ(c.nonManifoldEdges, one.nonManifoldEdges);
        EXPECT_EQ(c.misorientedEdges, one.misorientedEdges);
        // And in passes of a few buckets each, split among the threads.
        const MeshCheck passes = detail::checkMesh(m, 4096, false);
        EXPECT_EQ(passes.boundaryEdges, one.boundaryEdges);
        EXPECT_EQ(passes.nonManifoldEdges, one.nonManifoldEdges);
        EXPECT_EQ(passes.misorientedEdges, one.misorientedEdges);
    }
    setThreadCount(0);  // the default again
    EXPECT_GT(one.degenerate, 0u);
    EXPECT_GT(one.boundaryEdges, 0u);
    EXPECT_GT(one.nonManifoldEdges, 0u);
    EXPECT_GT(one.misorientedEdges, 0u);
    const EdgeCounts expected = sortedEdgeCounts(std::vector<std::uint32_t>(m.indices.begin(), m.indices.end()));
    EXPECT_EQ(one.boundaryEdges, expected.boundary);
    EXPECT_EQ(one.nonManifoldEdges, expected.nonManifold);
    EXPECT_EQ(one.misorientedEdges, expected.misoriented);
}

TEST(Judge, VerdictsForClosedAndOpenSurfaces) {
    // An empty mesh is never acceptable.
    const MeshVerdict empty = judge(checkMesh(Mesh64{}), false);
    EXPECT_FALSE(empty.ok);
    EXPECT_TRUE(hasFailure(empty, "no triangles"));
    // Each failure is a short phrase with its count ("12 degenerate triangles").
    Mesh64 m = tetrahedron();
    flipFace(m, 0);
    m.positions[0].x = std::numeric_limits<double>::quiet_NaN();
    const MeshVerdict v = judge(checkMesh(m), true);
    EXPECT_FALSE(v.ok);
    EXPECT_TRUE(hasFailure(v, "1 non-finite numbers"));
    EXPECT_TRUE(hasFailure(v, "3 edges with inconsistent winding"));
    // A NaN volume is not a positive one.
    EXPECT_TRUE(hasFailure(v, "volume"));
    // ok is exactly "no failures".
    for (bool closed : {false, true}) {
        const MeshVerdict good = judge(checkMesh(tetrahedron()), closed);
        EXPECT_EQ(good.ok, good.failures.empty());
    }
}

}  // namespace
}  // namespace swept::test
