// The OBJ writer, read back by an independent parser (tinyobjloader).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "swept/frame/rotation_minimizing.h"
#include "swept/io/obj.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/surface/revolve.h"
#include "swept/surface/sweep.h"
#include "test_support.h"

namespace swept::test {
namespace {

std::string writeToFile(const std::string& path, const std::vector<std::pair<std::string, const Mesh*>>& meshes,
                        ObjFlavor flavor) {
    std::ofstream out(path, std::ios::binary);
    ObjWriter writer(out, flavor);
    writer.comment("test");
    for (const auto& [name, mesh] : meshes) writer.write(*mesh, name);
    EXPECT_TRUE(writer.finish());
    return path;
}

/// Every corner of the file refers to the same position, normal and uv as
/// the corresponding corner of the in-memory meshes (offsets included).
void expectSameCorners(const ObjMesh& obj, const std::vector<const Mesh*>& meshes, bool uvs) {
    std::size_t corner = 0;
    for (const Mesh* m : meshes) {
        for (std::size_t c = 0; c < m->indices.size(); ++c, ++corner) {
            ASSERT_LT(corner, obj.corners.size());
            const auto& oc = obj.corners[corner];
            const glm::dvec3 p = obj.positions.at(static_cast<std::size_t>(oc.v));
            const glm::dvec3 n = obj.normals.at(static_cast<std::size_t>(oc.n));
            // Shortest round-trip text: the float comes back exactly.
            EXPECT_EQ(static_cast<float>(p.x), m->positions[m->indices[c]].x);
            EXPECT_EQ(static_cast<float>(p.y), m->positions[m->indices[c]].y);
            EXPECT_EQ(static_cast<float>(p.z), m->positions[m->indices[c]].z);
            const auto& mn = m->normals[m->normalIndex(c)];
            EXPECT_EQ(static_cast<float>(n.x), mn.x);
            EXPECT_EQ(static_cast<float>(n.y), mn.y);
            EXPECT_EQ(static_cast<float>(n.z), mn.z);
            if (uvs) {
                ASSERT_GE(oc.t, 0);
                const glm::dvec2 t = obj.uvs.at(static_cast<std::size_t>(oc.t));
                EXPECT_EQ(static_cast<float>(t.x), m->uvs[m->uvIndex(c)].x);
                EXPECT_EQ(static_cast<float>(t.y), m->uvs[m->uvIndex(c)].y);
            }
        }
    }
    EXPECT_EQ(corner, obj.corners.size());
}

TEST(ObjWriter, ReadsBackIdenticallyWithTinyObjLoader) {
    const std::string dir = makeTempDir();
    const Mesh a = creasedRevolutionMesh();
    const Mesh b = torusMesh();
    ASSERT_FALSE(a.normalIndices.empty()) << "the profile's corner should give a crease";
    ASSERT_FALSE(a.uvIndices.empty());
    const std::string path = writeToFile(dir + "/two.obj", {{"goblet", &a}, {"torus", &b}}, ObjFlavor::Swept);
    std::string error;
    const auto obj = readObj(path, &error);
    ASSERT_TRUE(obj) << error;
    EXPECT_EQ(obj->positions.size(), a.positions.size() + b.positions.size());
    EXPECT_EQ(obj->normals.size(), a.normals.size() + b.normals.size());
    EXPECT_EQ(obj->uvs.size(), a.uvs.size() + b.uvs.size());
    ASSERT_EQ(obj->shapeNames.size(), 2u);
    EXPECT_EQ(obj->shapeNames[0], "goblet");
    EXPECT_EQ(obj->shapeNames[1], "torus");
    expectSameCorners(*obj, {&a, &b}, true);
}

TEST(ObjWriter, MeshWithoutUvsWritesDoubleSlashFaces) {
    const std::string dir = makeTempDir();
    Mesh m = torusMesh();
    m.uvs.clear();
    m.uvIndices.clear();
    const std::string path = writeToFile(dir + "/plain.obj", {{"", &m}}, ObjFlavor::Swept);
    const auto text = readFile(path);
    ASSERT_TRUE(text);
    EXPECT_NE(text->find("\nf 1//1 "), std::string::npos);
    EXPECT_EQ(text->find("vt "), std::string::npos);
    const auto obj = readObj(path);
    ASSERT_TRUE(obj);
    expectSameCorners(*obj, {&m}, false);
}

TEST(ObjWriter, CourseFlavorMatchesTheReferenceLayout) {
    Mesh m;
    m.positions = {{1.5f, 0.0f, -0.0f}, {0.1234567f, 2e-7f, 3.0f}, {-1.0f, 1e6f, 0.5f}};
    m.normals = {{0.0f, 0.0f, 1.0f}, {0.0f, -0.0f, 1.0f}, {0.0f, 1.0f, 0.0f}};
    m.indices = {0, 1, 2};
    std::ostringstream out;
    {
        ObjWriter writer(out, ObjFlavor::Mit6837);
        writer.comment("not written in this flavor");
        writer.write(m);
        ASSERT_TRUE(writer.finish());
    }
    // Reference README §5: two spaces after v, %g with 6 digits, -0 kept,
    // one vt line, faces a/1/a with a trailing space.
    EXPECT_EQ(out.str(),
              "v  1.5 0 -0\n"
              "v  0.123457 2e-07 3\n"
              "v  -1 1e+06 0.5\n"
              "vn 0 0 1\n"
              "vn 0 -0 1\n"
              "vn 0 1 0\n"
              "vt  0 0 0\n"
              "f  1/1/1 2/1/2 3/1/3 \n");
}

TEST(ObjWriter, NumbersAreTheShortestTextOfTheirFloat) {
    // Random floats of every magnitude: each reads back to the same float
    // and is never longer than %.9g writes it.
    Rng rng(9);
    Mesh mesh;
    for (int i = 0; i < 3000; ++i) {
        glm::vec3 p;
        for (int a = 0; a < 3; ++a)
            p[a] = static_cast<float>((rng.integer(0, 1) ? -1 : 1) * rng.uniform(1, 10) *
                                      std::pow(10.0, rng.integer(-30, 30)));
        mesh.positions.push_back(p);
    }
    std::ostringstream out;
    ObjWriter writer(out, ObjFlavor::Swept);
    writer.write(mesh);
    ASSERT_TRUE(writer.finish());
    std::istringstream lines(out.str());
    std::size_t n = 0;
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("v ", 0) != 0) continue;
        std::istringstream words(line.substr(2));
        for (int a = 0; a < 3; ++a) {
            std::string word;
            words >> word;
            const float expected = mesh.positions[n][a];
            char longest[32];
            std::snprintf(longest, sizeof longest, "%.9g", static_cast<double>(expected));
            EXPECT_EQ(std::strtof(word.c_str(), nullptr), expected) << word;
            EXPECT_LE(word.size(), std::strlen(longest)) << word << " against " << longest;
        }
        ++n;
    }
    EXPECT_EQ(n, mesh.positions.size());
}

TEST(ObjWriter, LargeMeshSpansManyBufferFlushes) {
    // About 5 MB of text: several 1 MiB buffer flushes.
    RevolveParams p;
    p.steps = 400;
    const auto profile = sampleCircle(Circle{{-3, 0}, 1.0}, 400);
    const Mesh m = revolveProfile<float>(profile, p).mesh;
    const std::string dir = makeTempDir();
    const std::string path = writeToFile(dir + "/big.obj", {{"big", &m}}, ObjFlavor::Swept);
    const auto obj = readObj(path);
    ASSERT_TRUE(obj);
    EXPECT_EQ(obj->positions.size(), m.positions.size());
    EXPECT_EQ(obj->corners.size(), m.indices.size());
    expectSameCorners(*obj, {&m}, true);
}

}  // namespace
}  // namespace swept::test
