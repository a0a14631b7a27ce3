// Revolutions meshed within a tolerance (tolerance= on an srev, or
// --tolerance): the profile within half of it, the rings within the other
// half. Measured on a torus against its closed form, both ways: every
// point of the mesh (vertices, edge midpoints, centroids) within the
// tolerance of the torus, and dense points of the torus within it of the
// mesh; the triangle counts against the coarser grid that the same model
// gets without a tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "patch_mesh_support.h"
#include "swept/mesh/check.h"
#include "swept/sampling/chain_sampling.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"
#include "test_support.h"

namespace swept::test {
namespace {

SwpModel parsed(const std::string& text) {
    ParseResult r = parseSwp(text, "m.swp");
    EXPECT_TRUE(r.model) << (r.errors.empty() ? "" : r.errors.front().message);
    return r.model ? *r.model : SwpModel{};
}

TEST(SurfaceTolerance, ATorusIsWithinItsToleranceBothWays) {
    // Tube radius r = 0.5 about the circle of radius R = 2 (about y): size 5.
    const double R = 2.0, r = 0.5, size = 2.0 * (R + r);
    auto distanceToTorus = [&](const glm::dvec3& p) { return std::abs(std::hypot(std::hypot(p.x, p.z) - R, p.y) - r); };
    for (const double share : {1e-2, 1e-3, 1e-4}) {
        const double t = share * size;
        const SwpModel model =
            parsed("circ tube 4 0.5 center=2,0\nsrev torus 4 tube tolerance=" + scientific(t) + "\n");
        const SurfaceMesh<double> s = buildSurface<double>(model, 1, BuildOptions{});
        const MeshCheck c = checkMesh(s.mesh);
        EXPECT_TRUE(s.closed && c.watertight());
        // Mesh to torus: every vertex, edge midpoint and centroid.
        double meshToTorus = 0.0;
        const auto& p = s.mesh.positions;
        for (std::size_t k = 0; k < s.mesh.indices.size(); k += 3) {
            const glm::dvec3 a = p[s.mesh.indices[k]], b = p[s.mesh.indices[k + 1]], e = p[s.mesh.indices[k + 2]];
            for (const glm::dvec3& q : {a, (a + b) / 2.0, (b + e) / 2.0, (e + a) / 2.0, (a + b + e) / 3.0})
                meshToTorus = std::max(meshToTorus, distanceToTorus(q));
        }
        // Torus to mesh: a dense grid of the torus and random points.
        const TriangleGrid grid(s.mesh, 4.0 * t);
        double torusToMesh = 0.0;
        Rng rng(4242);
        auto torusPoint = [&](double theta, double phi) {
            const double rho = R + r * std::cos(phi);
            return glm::dvec3(rho * std::cos(theta), r * std::sin(phi), -rho * std::sin(theta));
        };
        for (int i = 0; i < 120; ++i)
            for (int j = 0; j < 60; ++j)
                torusToMesh =
                    std::max(torusToMesh, grid.distance(torusPoint(2 * M_PI * i / 120.0, 2 * M_PI * j / 60.0)));
        for (int k = 0; k < 3000; ++k)
            torusToMesh =
                std::max(torusToMesh, grid.distance(torusPoint(rng.uniform(0, 2 * M_PI), rng.uniform(0, 2 * M_PI))));
        EXPECT_LE(meshToTorus, t) << share;
        EXPECT_LE(torusToMesh, t) << share;
        // Not needlessly fine: the worst error is at least a quarter of the
        // tolerance (each half of it is met with a whole number of steps).
        EXPECT_GE(std::max(meshToTorus, torusToMesh), 0.25 * t) << share;
        std::printf("torus, tolerance %.0e of its size: %zu triangles, mesh to torus %.3f of it, torus to mesh %.3f\n",
                    share, c.triangles, meshToTorus / t, torusToMesh / t);
    }
}

TEST(SurfaceTolerance, TheCommandLineToleranceMeshesRevolutionsToo) {
    // --tolerance overrides: the same rings as tolerance= on the srev.
    const SwpModel own = parsed("circ tube 4 0.5 center=2,0\nsrev torus 4 tube tolerance=0.001\n");
    const SwpModel plain = parsed("circ tube 4 0.5 center=2,0\nsrev torus 4 tube\n");
    BuildOptions options;
    options.tolerance = 0.001;
    const SurfaceMesh<double> a = buildSurface<double>(own, 1, BuildOptions{});
    const SurfaceMesh<double> b = buildSurface<double>(plain, 1, options);
    EXPECT_EQ(a.mesh.positions, b.mesh.positions);
    EXPECT_GT(a.mesh.positions.size(), 4u * 4u * 100u);
    // The rings: the widest circle (radius 2.5) within 0.0005.
    EXPECT_EQ(revolveParamsOf(own, 1, BuildOptions{}).steps, circleStepsWithin(2.5, 0.0005, 4));
}

}  // namespace
}  // namespace swept::test
