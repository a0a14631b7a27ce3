// The renderer's uploads and the GPU expansion of meshes.
#include <algorithm>
#include <utility>

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "swept/render/gpu_mesh.h"

namespace swept::test {
namespace {

/// Two triangles folded along the edge 0-1 with a crease: each side has
/// its own normal, so positions 0 and 1 carry two normals each.
Mesh creasedPair() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, 0, 1}};
    m.indices = {0, 1, 2, 1, 0, 3};
    m.normals = {{0, 0, 1}, {0, -1, 0}};
    m.normalIndices = {0, 0, 0, 1, 1, 1};
    return m;
}

TEST(GpuMesh, SeparateNormalIndicesGiveOneVertexPerPositionNormalPair) {
    const Mesh m = creasedPair();
    const GpuMesh g = expandForGpu(m);
    EXPECT_EQ(g.vertices.size(), 6u);  // 0 and 1 twice, 2 and 3 once
    ASSERT_EQ(g.indices.size(), m.indices.size());
    for (std::size_t c = 0; c < m.indices.size(); ++c) {
        const GpuVertex& v = g.vertices[g.indices[c]];
        EXPECT_EQ(v.position, m.positions[m.indices[c]]) << "corner " << c;
        EXPECT_EQ(v.normal, m.normals[m.normalIndices[c]]) << "corner " << c;
    }
}

TEST(GpuMesh, SharedNormalsKeepVerticesOneToOne) {
    Mesh m = creasedPair();
    m.normalIndices.clear();
    m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, -1, 0}};
    const GpuMesh g = expandForGpu(m);
    EXPECT_EQ(g.vertices.size(), 4u);
    EXPECT_TRUE(std::equal(g.indices.begin(), g.indices.end(), m.indices.begin(), m.indices.end()));
    EXPECT_EQ(g.vertices[3].normal, m.normals[3]);
}

TEST(GpuMesh, MissingNormalsComeFromTheFaces) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2};
    const GpuMesh g = expandForGpu(m);
    ASSERT_EQ(g.vertices.size(), 3u);
    for (const GpuVertex& v : g.vertices) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
}

DrawList listWith(const Mesh& mesh, std::size_t strips) {
    DrawList list;
    DrawMesh m;
    m.mesh = mesh;
    list.meshes.push_back(m);
    for (std::size_t k = 0; k < strips; ++k) {
        DrawLines l;
        l.points = {{0, 0, 0}, {1, 1, 1}, {2, 0, float(k)}};
        l.colors = {{1, 0, 0, 1}};
        list.lines.push_back(l);
    }
    DrawPoints p;
    p.points = {{0, 0, 0}};
    p.colors = {{1, 1, 1, 1}};
    list.points.push_back(p);
    list.bounds.include({0, 0, 0});
    list.bounds.include({2, 1, 1});
    return list;
}

TEST(Renderer, ReuploadOfTheSameShapeCreatesNoBuffers) {
    SWEPT_REQUIRE_GL(gl);
    Renderer renderer;
    Mesh mesh = creasedPair();
    renderer.upload(listWith(mesh, 2));
    const std::size_t created = renderer.buffersCreated();
    EXPECT_GT(created, 0u);
    EXPECT_EQ(renderer.uploadedTriangles(), 2u);
    for (int k = 0; k < 5; ++k) {
        mesh.positions[2].y += 0.1f;  // an edited vertex: same sizes
        renderer.upload(listWith(mesh, 2));
    }
    EXPECT_EQ(renderer.buffersCreated(), created);
    // A larger mesh reallocates storage but keeps the buffer objects.
    mesh.positions.push_back({2, 2, 2});
    mesh.indices.insert(mesh.indices.end(), {1, 4, 2});
    mesh.normalIndices.insert(mesh.normalIndices.end(), {0, 0, 0});
    renderer.upload(listWith(mesh, 2));
    EXPECT_EQ(renderer.buffersCreated(), created);
    EXPECT_EQ(renderer.uploadedTriangles(), 3u);
    // A new item needs new buffers.
    renderer.upload(listWith(mesh, 3));
    EXPECT_GT(renderer.buffersCreated(), created);
}

TEST(Renderer, RendersAreDeterministic) {
    SWEPT_REQUIRE_GL(gl);
    const DrawList list = listWith(creasedPair(), 1);
    const OrbitCamera camera = frameBox(list.bounds, 30.0, 20.0, 4.0 / 3.0);
    const Image a = renderImage(*gl.renderer, list, camera, 96, 72);
    const Image b = renderImage(*gl.renderer, list, camera, 96, 72);
    ASSERT_EQ(a.rgba.size(), std::size_t(4 * 96 * 72));
    EXPECT_EQ(a.rgba, b.rgba);
}

TEST(Renderer, PointsHaveAFixedSizeInPixels) {
    SWEPT_REQUIRE_GL(gl);
    DrawList list;
    DrawPoints p;
    p.points = {{0, 0, 0}};
    p.colors = {{0, 1, 0, 1}};
    p.sizePixels = 9.0f;
    list.points.push_back(p);
    RenderStyle style;
    style.background = {0, 0, 0, 1};
    // An odd-sized image puts the target at a pixel centre.
    for (const double distance : {2.0, 20.0}) {
        OrbitCamera camera;
        camera.distance = distance;
        const Image image = renderImage(*gl.renderer, list, camera, 65, 65, style, 1);
        int green = 0;
        for (int y = 0; y < 65; ++y)
            for (int x = 0; x < 65; ++x) {
                const std::uint8_t* px = image.pixel(x, y);
                if (px[1] > 200 && px[0] < 50) ++green;
            }
        // 9 x 9 with a one-pixel dark rim: 7 x 7 green inside.
        EXPECT_EQ(green, 49) << "distance " << distance;
    }
}

TEST(Renderer, BackgroundAndSizeOfTheImage) {
    SWEPT_REQUIRE_GL(gl);
    RenderStyle style;
    style.background = {1.0f, 0.5f, 0.0f, 1.0f};
    const Image image = renderImage(*gl.renderer, DrawList{}, OrbitCamera{}, 33, 17, style);
    ASSERT_EQ(image.width, 33);
    ASSERT_EQ(image.height, 17);
    const std::uint8_t* px = image.pixel(32, 16);
    EXPECT_EQ(px[0], 255);
    EXPECT_NEAR(px[1], 128, 1);
    EXPECT_EQ(px[2], 0);
    EXPECT_EQ(px[3], 255);
}

TEST(Renderer, ImageRowsRunTopDown) {
    SWEPT_REQUIRE_GL(gl);
    // A red point above the target and a blue one below it.
    DrawList list;
    DrawPoints p;
    p.points = {{0, 0.5f, 0}, {0, -0.5f, 0}};
    p.colors = {{1, 0, 0, 1}, {0, 0, 1, 1}};
    p.sizePixels = 6.0f;
    list.points.push_back(p);
    OrbitCamera camera;
    camera.distance = 3.0;
    const Image image = renderImage(*gl.renderer, list, camera, 64, 64, RenderStyle{}, 1);
    int redY = -1, blueY = -1;
    for (int y = 0; y < 64; ++y) {
        const std::uint8_t* px = image.pixel(32, y);
        if (px[0] > 200 && px[2] < 60) redY = y;
        if (px[2] > 200 && px[0] < 60) blueY = y;
    }
    ASSERT_GE(redY, 0);
    ASSERT_GE(blueY, 0);
    EXPECT_LT(redY, blueY);
}

TEST(Renderer, SizesOutsideTheLimitAreRefused) {
    SWEPT_REQUIRE_GL(gl);
    EXPECT_THROW(OffscreenTarget(0, 10), RenderError);
    EXPECT_THROW(OffscreenTarget(10, 1 << 20), RenderError);
}

}  // namespace
}  // namespace swept::test
