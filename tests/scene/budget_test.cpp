// The memory estimate of scene/budget.h against what building really holds:
// the mesh a surface gets, and how a run's parts add up.
#include <string>

#include <gtest/gtest.h>

#include "swept/mesh/check.h"
#include "swept/scene/budget.h"
#include "swept/scene/swp_parse.h"

namespace swept {
namespace {

SwpModel parsed(const std::string& text) {
    ParseResult r = parseSwp(text, "m.swp");
    EXPECT_TRUE(r.model) << (r.errors.empty() ? "" : r.errors.front().message);
    return r.model ? *r.model : SwpModel{};
}

/// The estimate of the last object's mesh bounds the mesh it gets, and is
/// within 3 % of it (the vertices of poles and of a closing seam are the
/// only slack); the check's edge table is what the estimate says.
void expectMeshEstimate(const std::string& text, Convention convention) {
    SCOPED_TRACE(text);
    const SwpModel model = parsed(text);
    BuildOptions options;
    options.convention = convention;
    const std::size_t last = model.objects.size() - 1;
    const SurfaceMemory estimate = surfaceMemory(model, last, options);
    const SurfaceMesh<float> surface = buildSurface<float>(model, last, options);
    const double bytes = double(surface.mesh.byteSize());
    EXPECT_LE(bytes, double(estimate.mesh));
    EXPECT_GE(bytes, 0.97 * double(estimate.mesh));
    EXPECT_EQ(estimate.separateNormals, !surface.mesh.normalIndices.empty());
    EXPECT_LE(surface.mesh.indices.size(), estimate.corners);
    EXPECT_GE(double(surface.mesh.indices.size()), 0.97 * double(estimate.corners));
    // checkMesh's count a vertex and its edge table, all of it at these sizes.
    EXPECT_EQ(estimate.checking, 4 * estimate.vertices + 4 * estimate.corners);
    EXPECT_EQ(estimate.searching, 40 * estimate.corners);
}

TEST(MemoryEstimate, SurfaceMeshesAreBoundedClosely) {
    const char* tube = "circ ring 60 0.2\ncirc path 90 2\ngcyl tube ring path\n";
    // Corners in the profile: a second normal per ring, separate indices.
    const char* vase =
        "bez2 profile 40 10 [0 -1] [0.8 -1] [1 -0.5] [0.4 0] [0.3 0.3] [0.6 0.8] [0.7 1] [0.6 1] [0.5 0.9] "
        "[0.4 0.9]\nsrev vase 50 profile\n";
    // Smooth joints: no creases, normals per vertex.
    const char* smooth = "bsp2 profile 30 6 [1 0] [2 1] [1 2] [2 3] [1 4] [2 5]\nsrev s 40 profile\n";
    const char* swept3d =
        "circ ring 24 0.1\nbsp3 path 30 5 [0 0 0] [1 0 0] [1 1 0] [1 1 1] [2 1 1]\ngcyl g ring path\n";
    // The same, uncapped, and a star on an open path: caps with separate
    // normals, and a loop swept with Frenet frames, which wraps uncapped.
    const char* uncapped =
        "circ ring 24 0.1\nbsp3 path 30 5 [0 0 0] [1 0 0] [1 1 0] [1 1 1] [2 1 1]\ngcyl g ring path caps=no\n";
    const char* star =
        "bez2 star 6 13 [1 0] [0.3 0.3] [0.3 0.3] [0 1] [-0.3 0.3] [-0.3 0.3] [-1 0] [-0.3 -0.3] [-0.3 -0.3] "
        "[0 -1] [0.3 -0.3] [0.3 -0.3] [1 0]\nbsp3 path 30 5 [0 0 0] [1 0 0] [1 1 0] [1 1 1] [2 1 1]\ngcyl g star "
        "path\n";
    const char* frenetLoop = "circ ring 24 0.1\ncirc path 40 2\ngcyl g ring path frames=frenet\n";
    // Partial revolutions and screws, capped and not; a twisted loop that
    // does not join up, so it keeps its last ring and gets caps.
    const char* wedge = "circ ring 24 0.3 center=1,0\nsrev w 40 ring angle=135\n";
    const char* screw = "circ ring 24 0.3 center=1,0\nsrev w 40 ring turns=2.5 pitch=0.8\n";
    const char* openWedge = "circ ring 24 0.3 center=1,0\nsrev w 40 ring angle=-200 caps=no\n";
    const char* vaseWedge =
        "bez2 profile 40 10 [0 -1] [0.8 -1] [1 -0.5] [0.4 0] [0.3 0.3] [0.6 0.8] [0.7 1] [0.6 1] [0.5 0.9] "
        "[0.4 0.9]\nsrev vase 50 profile angle=90\n";
    const char* twistedLoop = "circ ring 24 0.1\ncirc path 40 2\ngcyl g ring path twist=90 scale=1,2\n";
    const char* pipe =
        "circ ring 24 1\ncirc hole 16 0.5\nbsp3 path 30 5 [0 0 0] [1 0 0] [1 1 0] [1 1 1] [2 1 1]\ngcyl g ring path "
        "holes=hole\n";
    for (const char* text : {tube, vase, smooth, swept3d, uncapped, star, frenetLoop, wedge, screw, openWedge,
                             vaseWedge, twistedLoop, pipe}) {
        expectMeshEstimate(text, Convention::Swept);
        expectMeshEstimate(text, Convention::Mit6837);
    }
}

TEST(MemoryEstimate, PartsHeldAddUpAndOnlyTheLargestPassingOneCounts) {
    MemoryEstimate e(100);
    e.hold({"a", std::nullopt, 10});
    e.hold({"b", 3, 20});
    e.peak({"c", 4, 50});
    e.peak({"d", std::nullopt, 70});
    e.peak({"e", 5, 5});
    EXPECT_EQ(e.bytes(), 100u + 10 + 20 + 70);
    EXPECT_EQ(e.largest().what, "d");
    EXPECT_EQ(e.largestObject().what, "c");
    e.addBaseline(1);
    EXPECT_EQ(e.bytes(), 201u);
    e.hold({"huge", std::nullopt, ~std::uint64_t(0)});
    EXPECT_EQ(e.bytes(), ~std::uint64_t(0));  // saturates, never wraps
}

TEST(MemoryEstimate, ARunAboveTheBudgetIsReportedAtTheObjectThatNeedsTheMost) {
    const SwpModel model = parsed("circ ring 600 0.2\ncirc path 600 2\ngcyl tube ring path\n");
    BuildOptions options;
    options.maxMemoryBytes = std::uint64_t(16) << 20;
    MemoryEstimate e(std::uint64_t(7) << 20);
    e.peak({"gcyl 'tube'", 2, surfaceMemory(model, 2, options).peak()});
    const std::vector<Diagnostic> d = checkRunMemory(model, "m.swp", options, {2}, e);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].loc.line, 3);
    EXPECT_EQ(d[0].loc.column, 6);
    // 601 x 601 vertices: a mesh of 80 bytes a vertex, then building's or the check's 28 at most.
    EXPECT_NE(d[0].message.find("the run would need about 44.1 MiB (gcyl 'tube': 37.1 MiB of it)"), std::string::npos)
        << d[0].message;
    EXPECT_NE(d[0].message.find("more than the memory budget of 16.0 MiB (--max-memory)"), std::string::npos)
        << d[0].message;
    options.maxMemoryBytes = std::uint64_t(2) << 30;
    EXPECT_TRUE(checkRunMemory(model, "m.swp", options, {2}, e).empty());
}

}  // namespace
}  // namespace swept

namespace swept {
namespace {

TEST(MemoryEstimate, PatchSurfacesAreBoundedFromAbove) {
    // Patches sampled apart, before welding merges their shared edges: the
    // estimate bounds the mesh, within twice of it; with a tolerance, from
    // the same bound the mesher uses.
    const char* saddle = "patch p 10 2 2 9 [0 0 0] [1 0 1] [2 0 0] [0 1 1] [1 1 0] [2 1 1] [0 2 0] [1 2 1] [2 2 0]";
    const char* hill =
        "nsurf s 6 3 3 5 5 [0 0 0] [0 1 0] [0 2 0] [0 3 0] [0 4 0] [1 0 0] [1 1 1] [1 2 1] [1 3 1] [1 4 0] "
        "[2 0 0] [2 1 1] [2 2 3] [2 3 1] [2 4 0] [3 0 0] [3 1 1] [3 2 1] [3 3 1] [3 4 0] [4 0 0] [4 1 0] [4 2 0] "
        "[4 3 0] [4 4 0]";
    const char* fine =
        "patch p 2 2 2 9 [0 0 0] [1 0 1] [2 0 0] [0 1 1] [1 1 0] [2 1 1] [0 2 0] [1 2 1] [2 2 0] "
        "tolerance=1e-4";
    const char* lofted = "circ a 16 1\ncirc b 16 2 center=0.5,0\ncirc c 16 1\nloft l 6 2 3 a b c";
    for (const char* text : {saddle, hill, fine, lofted}) {
        SCOPED_TRACE(text);
        const SwpModel model = parsed(text);
        const std::size_t last = model.objects.size() - 1;
        const SurfaceMemory estimate = surfaceMemory(model, last, BuildOptions{});
        const SurfaceMesh<float> surface = buildSurface<float>(model, last, BuildOptions{});
        ASSERT_GT(surface.mesh.indices.size(), 0u);
        const double bytes = double(surface.mesh.byteSize());
        EXPECT_LE(bytes, double(estimate.mesh));
        EXPECT_GE(2.0 * bytes, double(estimate.mesh));
        EXPECT_LE(surface.mesh.positions.size(), estimate.vertices);
        EXPECT_LE(surface.mesh.indices.size(), estimate.corners);
    }
}

}  // namespace
}  // namespace swept
