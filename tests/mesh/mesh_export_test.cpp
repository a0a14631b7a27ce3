// What the writers do to a mesh first: turning it to the target's up axis
// and scale, and giving each corner one vertex with all its attributes.
#include <cmath>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "swept/mesh/check.h"
#include "swept/mesh/mesh_export.h"
#include "test_support.h"

namespace swept::test {
namespace {

TEST(OrientForExport, ZUpTurnsYOntoZAndKeepsVolumeAndUnitNormals) {
    const Mesh original = torusMesh();
    const double volume = checkMesh(original).signedVolume;
    ASSERT_GT(volume, 0.0);
    for (const double scale : {1.0, 25.4, 0.001}) {
        SCOPED_TRACE(scale);
        Mesh m = original;
        orientForExport(m, UpAxis::Y, UpAxis::Z, scale);
        for (std::size_t v = 0; v < m.vertexCount(); ++v) {
            const glm::vec3 p = original.positions[v];
            EXPECT_NEAR(m.positions[v].x, p.x * scale, 1e-6 * scale);
            EXPECT_NEAR(m.positions[v].y, -p.z * scale, 1e-6 * scale);
            EXPECT_NEAR(m.positions[v].z, p.y * scale, 1e-6 * scale);
        }
        for (std::size_t n = 0; n < m.normals.size(); ++n) {
            EXPECT_EQ(m.normals[n], glm::vec3(original.normals[n].x, -original.normals[n].z, original.normals[n].y));
            EXPECT_NEAR(glm::length(m.normals[n]), 1.0f, 1e-6f);
        }
        // A rotation and a positive scale: the same winding, the volume scaled by s³.
        EXPECT_NEAR(checkMesh(m).signedVolume, volume * scale * scale * scale, 1e-5 * volume * scale * scale * scale);
        EXPECT_EQ(m.indices, original.indices);
    }
    for (const UpAxis up : {UpAxis::Y, UpAxis::Z}) {
        Mesh same = original;
        orientForExport(same, up, up, 1.0);
        EXPECT_EQ(same.positions, original.positions);
        EXPECT_EQ(same.normals, original.normals);
    }
    // z-up to y-up undoes y-up to z-up, exactly (the turns only move and negate numbers).
    Mesh there = original;
    orientForExport(there, UpAxis::Y, UpAxis::Z, 1.0);
    orientForExport(there, UpAxis::Z, UpAxis::Y, 1.0);
    EXPECT_EQ(there.positions, original.positions);
    EXPECT_EQ(there.normals, original.normals);
    Mesh back = original;
    orientForExport(back, UpAxis::Z, UpAxis::Y, 1.0);
    EXPECT_NEAR(checkMesh(back).signedVolume, volume, 1e-5 * volume);
    EXPECT_EQ(back.positions[1], glm::vec3(original.positions[1].x, original.positions[1].z, -original.positions[1].y));
}

/// (position, normal, uv) of corner c.
using Triple = std::tuple<glm::vec3, glm::vec3, glm::vec2>;
Triple cornerOf(const Mesh& m, std::size_t c) {
    return {m.positions[m.indices[c]], m.normals[m.normalIndex(c)],
            m.uvs.empty() ? glm::vec2(0.0f) : m.uvs[m.uvIndex(c)]};
}

TEST(PerVertexAttributes, EveryCornerKeepsItsTripleWithOneVertexPerDistinctTriple) {
    for (const Mesh& m : {creasedRevolutionMesh(), torusMesh()}) {
        const PerVertexMesh split = perVertexAttributes(m);
        const Mesh& s = split.mesh;
        EXPECT_TRUE(s.normalIndices.empty());
        EXPECT_TRUE(s.uvIndices.empty());
        ASSERT_EQ(s.indices.size(), m.indices.size());
        ASSERT_EQ(s.normals.size(), s.positions.size());
        ASSERT_EQ(s.uvs.size(), m.uvs.empty() ? 0 : s.positions.size());
        ASSERT_EQ(split.source.size(), s.positions.size());
        std::set<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> distinct;
        for (std::size_t c = 0; c < m.indices.size(); ++c) {
            EXPECT_EQ(cornerOf(s, c), cornerOf(m, c)) << c;
            EXPECT_EQ(split.source[s.indices[c]], m.indices[c]);
            distinct.insert({m.indices[c], m.normalIndex(c), m.uvs.empty() ? 0 : m.uvIndex(c)});
        }
        // Every position stays (a vertex of its own, used or not), and each
        // further triple adds one.
        std::set<std::uint32_t> used(m.indices.begin(), m.indices.end());
        EXPECT_EQ(s.positions.size(), distinct.size() + (m.positions.size() - used.size()));
        for (std::size_t v = 0; v < m.positions.size(); ++v) EXPECT_EQ(split.source[v], v);
        // Positions are shared where attributes agree: never more vertices than corners.
        EXPECT_LE(s.positions.size(), m.indices.size());
        EXPECT_GE(s.positions.size(), m.positions.size());
    }
}

TEST(PerVertexAttributes, DirectionlessNormalsBecomeTheirTrianglesOwn) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2};
    m.normals = {{0, 0, 0}, {0, 0, 2}, {NAN, 0, 0}};
    const Mesh s = perVertexAttributes(m).mesh;
    EXPECT_EQ(s.normals[0], glm::vec3(0, 0, 1));  // the face's, from the winding
    EXPECT_EQ(s.normals[1], glm::vec3(0, 0, 1));  // normalised
    EXPECT_EQ(s.normals[2], glm::vec3(0, 0, 1));
    // A zero-area triangle's corner gets +z rather than nothing.
    Mesh flat = m;
    flat.positions[2] = {2, 0, 0};
    EXPECT_EQ(perVertexAttributes(flat).mesh.normals[0], glm::vec3(0, 0, 1));
}

TEST(FaceNormal, IsTheUnitNormalOfTheWindingOrZero) {
    Mesh m;
    m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {4, 0, 0}};
    m.indices = {0, 1, 2, 0, 2, 1, 0, 1, 3};
    EXPECT_EQ(faceNormal(m, 0), glm::vec3(0, 0, 1));
    EXPECT_EQ(faceNormal(m, 1), glm::vec3(0, 0, -1));
    EXPECT_EQ(faceNormal(m, 2), glm::vec3(0, 0, 0));
}

}  // namespace
}  // namespace swept::test
