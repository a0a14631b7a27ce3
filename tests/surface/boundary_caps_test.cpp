// Caps on a mesh's flat boundary loops (surface/boundary_caps.h): an open
// cylinder of patches becomes a closed solid with the prism's volume, the
// orientation stays consistent whichever way the surface runs, and loops
// that are not flat, or pinched, stay open.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "swept/curve/circle_nurbs.h"
#include "swept/mesh/check.h"
#include "swept/surface/boundary_caps.h"
#include "swept/surface/loft.h"
#include "swept/surface/patch_mesh.h"

namespace swept {
namespace {

/// The exact circle of radius r at height z.
Nurbs circleAt(double r, double z) {
    Nurbs c = nurbsCircle(Point3{0.0, 0.0, z}, r);
    return c;
}

TEST(BoundaryCaps, ALoftedCylinderClosesWithThePrismsVolume) {
    for (const bool reversed : {false, true}) {
        std::vector<Nurbs> sections = {circleAt(1.0, 0.0), circleAt(1.0, 2.0)};
        if (reversed) std::swap(sections[0], sections[1]);
        const std::optional<NurbsSurface> s = loftSections(sections, LoftParams{1});
        ASSERT_TRUE(s);
        PatchMeshParams params;
        params.samplesU = params.samplesV = 9;
        std::optional<PatchMesh<double>> m = meshSurface<double>(*s, params);
        ASSERT_TRUE(m);
        const MeshCheck open = checkMesh(m->mesh);
        EXPECT_GT(open.boundaryEdges, 0u);
        const BoundaryCaps caps = capPlanarBoundaries(m->mesh);
        EXPECT_EQ(caps.loops, 2u);
        EXPECT_EQ(caps.capped, 2u);
        const MeshCheck c = checkMesh(m->mesh);
        EXPECT_EQ(c.boundaryEdges, 0u);
        EXPECT_EQ(c.misorientedEdges, 0u);
        EXPECT_EQ(c.nonManifoldEdges, 0u);
        EXPECT_EQ(c.invertedFaces, 0u);
        // The prism between the two end polygons (the same points of the
        // circle, 2 apart): the polygon's area (shoelace of its vertices in
        // angle order) times the height, outward.
        std::vector<glm::dvec3> bottom;
        for (const auto& p : m->mesh.positions)
            if (std::abs(p.z) < 1e-12) bottom.push_back(p);
        std::sort(bottom.begin(), bottom.end(),
                  [](const glm::dvec3& a, const glm::dvec3& b) { return std::atan2(a.y, a.x) < std::atan2(b.y, b.x); });
        double area = 0.0;
        for (std::size_t i = 0; i < bottom.size(); ++i) {
            const glm::dvec3& a = bottom[i];
            const glm::dvec3& b = bottom[(i + 1) % bottom.size()];
            area += 0.5 * (a.x * b.y - b.x * a.y);
        }
        EXPECT_EQ(bottom.size(), open.boundaryEdges / 2);
        EXPECT_NEAR(c.signedVolume, area * 2.0, 1e-12);
    }
}

TEST(BoundaryCaps, ALoopThatIsNotFlatStaysOpen) {
    // A saddle's border is a closed loop off any plane.
    BezierPatch saddle;
    saddle.degreeU = saddle.degreeV = 2;
    saddle.points = {{0, 0, 0}, {1, 0, 1}, {2, 0, 0}, {0, 1, 1}, {1, 1, 0}, {2, 1, 1}, {0, 2, 0}, {1, 2, 1}, {2, 2, 0}};
    std::optional<PatchMesh<double>> m = meshPatches<double>(std::vector<BezierPatch>{saddle});
    ASSERT_TRUE(m);
    const std::size_t before = m->mesh.indices.size();
    const BoundaryCaps caps = capPlanarBoundaries(m->mesh);
    EXPECT_EQ(caps.loops, 1u);
    EXPECT_EQ(caps.capped, 0u);
    EXPECT_EQ(m->mesh.indices.size(), before);
    // A flat square closes onto itself: two faces back to back.
    BezierPatch square;
    square.degreeU = square.degreeV = 1;
    square.points = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}};
    std::optional<PatchMesh<double>> flat = meshPatches<double>(std::vector<BezierPatch>{square});
    ASSERT_TRUE(flat);
    EXPECT_EQ(capPlanarBoundaries(flat->mesh).capped, 1u);
    EXPECT_EQ(checkMesh(flat->mesh).boundaryEdges, 0u);
}

}  // namespace
}  // namespace swept
