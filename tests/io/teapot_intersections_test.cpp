// Newell's teapot (the shared teapot.bpt) meshed and searched for
// self-intersections: the spout and the handle pass through the body, so
// the whole teapot intersects itself, there and nowhere else; the body's
// own patches (rim, body, bottom) do not.
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "patch_mesh_support.h"
#include "swept/io/bpt.h"
#include "swept/mesh/intersections.h"
#include "swept/surface/patch_mesh.h"
#include "test_support.h"

namespace swept::test {
namespace {

// The classic order of the 32 patches (its shells are checked in
// teapot_test.cpp): rim 0-3, body 4-11, handle 12-15, spout 16-19, lid
// 20-27, bottom 28-31.
bool isHandle(std::uint32_t patch) { return patch >= 12 && patch < 16; }
bool isSpout(std::uint32_t patch) { return patch >= 16 && patch < 20; }
bool isBody(std::uint32_t patch) { return patch < 12 || patch >= 28; }

TEST(TeapotIntersections, SpoutAndHandlePassThroughTheBody) {
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    ASSERT_EQ(patches.size(), 32u);
    for (const std::uint32_t n : {9u, 17u}) {
        const auto result = meshOfPatches<double>(patches, n, n);
        ASSERT_TRUE(result);
        const MeshIntersections found = findSelfIntersections(result->mesh, 1u << 20);
        std::printf(
            "teapot %u x %u: %zu triangles, %zu intersecting pairs, where [%.3f %.3f %.3f] .. [%.3f %.3f %.3f]\n", n, n,
            result->mesh.triangleCount(), found.pairs, found.where.lo.x, found.where.lo.y, found.where.lo.z,
            found.where.hi.x, found.where.hi.y, found.where.hi.z);
        EXPECT_TRUE(found.intersects());
        EXPECT_EQ(found.skipped, 0u);
        ASSERT_EQ(found.examples.size(), found.pairs);
        // Every pair is the body against the spout or the handle, and both occur.
        std::size_t spout = 0, handle = 0;
        for (const auto& [f, g] : found.examples) {
            const std::uint32_t p = result->trianglePatch[f], q = result->trianglePatch[g];
            EXPECT_TRUE(isBody(p) != isBody(q)) << p << " " << q;
            spout += isSpout(p) || isSpout(q);
            handle += isHandle(p) || isHandle(q);
        }
        EXPECT_GT(spout, 0u);
        EXPECT_GT(handle, 0u);
        EXPECT_EQ(spout + handle, found.pairs);
        // Where: the handle's ends at x < -1.4 and the spout's root at x > 1.4.
        EXPECT_LT(found.where.lo.x, -1.4);
        EXPECT_GT(found.where.hi.x, 1.4);
    }
}

TEST(TeapotIntersections, TheBodyAloneHasNone) {
    SWEPT_REQUIRE_DATA(data);
    const std::vector<BezierPatch> patches = readTeapot(data);
    ASSERT_EQ(patches.size(), 32u);
    std::vector<BezierPatch> body, lid, spout, handle;
    for (std::uint32_t p = 0; p < patches.size(); ++p)
        (isBody(p) ? body : isSpout(p) ? spout : isHandle(p) ? handle : lid).push_back(patches[p]);
    ASSERT_EQ(body.size(), 16u);
    for (const std::uint32_t n : {5u, 9u, 17u}) {
        for (const std::vector<BezierPatch>* part : {&body, &lid, &spout, &handle}) {
            const auto result = meshOfPatches<double>(*part, n, n);
            ASSERT_TRUE(result);
            const MeshIntersections found = findSelfIntersections(result->mesh);
            EXPECT_EQ(found.pairs, 0u) << n << ", part of " << part->size() << " patches";
            EXPECT_EQ(found.skipped, 0u);
        }
    }
}

}  // namespace
}  // namespace swept::test
