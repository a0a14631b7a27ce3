// Revolutions meshed within a tolerance (tolerance= on an srev, or
// --tolerance): the profile within half of it, the rings within the other
// half. Measured on a torus against its closed form, and on a screw (a
// helical tube) against points of it refined by Newton's method, both
// ways: every point of the mesh (vertices, edge midpoints, centroids)
// within the tolerance of the surface, and dense points of the surface
// within it of the mesh; the triangle counts against the coarser grid that
// the same model gets without a tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "patch_mesh_support.h"
#include "swept/mesh/check.h"
#include "swept/sampling/chain_sampling.h"
#include "swept/scene/budget.h"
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

/// The largest distance(q) over the points q of a mesh's triangles that
/// stray most from a smooth surface through its vertices: the vertices,
/// the edges' midpoints and the centroids.
template <class Distance>
double meshToSurface(const BasicMesh<double>& mesh, const Distance& distance) {
    double worst = 0.0;
    const auto& p = mesh.positions;
    for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
        const glm::dvec3 a = p[mesh.indices[k]], b = p[mesh.indices[k + 1]], e = p[mesh.indices[k + 2]];
        for (const glm::dvec3& q : {a, (a + b) / 2.0, (b + e) / 2.0, (e + a) / 2.0, (a + b + e) / 3.0})
            worst = std::max(worst, distance(q));
    }
    return worst;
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
        const double meshToTorus = meshToSurface(s.mesh, distanceToTorus);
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

/// The helical tube of a screw: the circle of radius r about (R, 0) in the
/// xy plane turned by θ about y (towards z if turn = 1, towards -z if -1)
/// and raised by rise·θ, θ in [0, end].
struct HelicalTube {
    double R, r, rise, end, turn;
    glm::dvec3 at(double phi, double theta) const {
        const double rho = R + r * std::cos(phi);
        return {rho * std::cos(turn * theta), r * std::sin(phi) + rise * theta, rho * std::sin(turn * theta)};
    }
    /// The distance from q to the tube: the nearest of the points that
    /// Newton's method on |at(φ, θ) - q|² reaches from each turn's guess in
    /// q's meridian plane (θ kept within [0, end]). Any point of the tube
    /// bounds the distance from above, so a miss can only overstate it.
    double distance(const glm::dvec3& q) const {
        const double psi = std::atan2(q.z, q.x) * turn;
        double best = std::numeric_limits<double>::infinity();
        for (int k = -1; k * 2.0 * M_PI <= end + 2.0 * M_PI; ++k) {
            double theta = std::clamp(std::fmod(psi + 4.0 * M_PI, 2.0 * M_PI) + 2.0 * M_PI * k, 0.0, end);
            double phi = std::atan2(q.y - rise * theta, std::hypot(q.x, q.z) - R);
            for (int step = 0; step < 30; ++step) {
                const double h = 1e-6;  // the gradient and Hessian of f = |at - q|^2 / 2
                const auto f = [&](double a, double b) {
                    const glm::dvec3 d = at(a, b) - q;
                    return 0.5 * glm::dot(d, d);
                };
                const double f0 = f(phi, theta);
                const double ga = (f(phi + h, theta) - f(phi - h, theta)) / (2 * h);
                const double gb = (f(phi, theta + h) - f(phi, theta - h)) / (2 * h);
                const double haa = (f(phi + h, theta) - 2 * f0 + f(phi - h, theta)) / (h * h);
                const double hbb = (f(phi, theta + h) - 2 * f0 + f(phi, theta - h)) / (h * h);
                const double hab =
                    (f(phi + h, theta + h) - f(phi + h, theta - h) - f(phi - h, theta + h) + f(phi - h, theta - h)) /
                    (4 * h * h);
                const double det = haa * hbb - hab * hab;
                if (!(det > 0.0) || !(haa > 0.0)) break;
                const double da = (hbb * ga - hab * gb) / det, db = (haa * gb - hab * ga) / det;
                phi -= da;
                theta = std::clamp(theta - db, 0.0, end);
                if (std::abs(da) + std::abs(db) < 1e-13) break;
            }
            best = std::min(best, glm::length(at(phi, theta) - q));
        }
        return best;
    }
};

TEST(SurfaceTolerance, AScrewIsWithinItsToleranceBothWays) {
    // A tube of radius 0.5 about the circle of radius 2, rising 1.5 a turn
    // for 1.25 turns: 5 wide, the size the tolerance is a share of.
    const double R = 2.0, r = 0.5, pitch = 1.5, turns = 1.25, size = 2.0 * (R + r);
    for (const double share : {1e-2, 1e-3, 1e-4}) {
        const double t = share * size;
        const SwpModel model = parsed(
            "circ tube 4 0.5 center=2,0\nsrev screw 4 tube turns=1.25 pitch=1.5 caps=no tolerance=" + scientific(t) +
            "\n");
        const SurfaceMesh<double> s = buildSurface<double>(model, 1, BuildOptions{});
        const MeshCheck c = checkMesh(s.mesh);
        EXPECT_EQ(c.nonFinite + c.degenerate + c.nonManifoldEdges, 0u) << share;
        // The memory estimate counts the cut profile's points.
        EXPECT_GE(surfaceMemory(model, 1, BuildOptions{}).vertices, s.mesh.positions.size()) << share;
        // Which way it turns: the last ring, a quarter turn past the first,
        // lies towards +z or -z.
        const auto top = std::max_element(s.mesh.positions.begin(), s.mesh.positions.end(),
                                          [](const auto& a, const auto& b) { return a.y < b.y; });
        const HelicalTube tube{R, r, pitch / (2.0 * M_PI), 2.0 * M_PI * turns, top->z > 0.0 ? 1.0 : -1.0};
        const double meshToScrew = meshToSurface(s.mesh, [&](const glm::dvec3& q) { return tube.distance(q); });
        const TriangleGrid grid(s.mesh, 4.0 * t);
        double screwToMesh = 0.0;
        Rng rng(4243);
        for (int i = 0; i <= 300; ++i)
            for (int j = 0; j < 60; ++j)
                screwToMesh = std::max(screwToMesh, grid.distance(tube.at(2 * M_PI * j / 60.0, tube.end * i / 300.0)));
        for (int k = 0; k < 4000; ++k)
            screwToMesh =
                std::max(screwToMesh, grid.distance(tube.at(rng.uniform(0, 2 * M_PI), rng.uniform(0, tube.end))));
        EXPECT_LE(meshToScrew, t) << share;
        EXPECT_LE(screwToMesh, t) << share;
        EXPECT_GE(std::max(meshToScrew, screwToMesh), 0.1 * t) << share;
        std::printf(
            "screw, tolerance %.0e of its size: %zu triangles (%u rings a turn), mesh to screw %.3f of it, "
            "screw to mesh %.3f\n",
            share, c.triangles, revolveParamsOf(model, 1, BuildOptions{}).steps, meshToScrew / t, screwToMesh / t);
    }
}

TEST(SurfaceTolerance, AHelicoidIsWithinItsToleranceWhereOnlyCuttingItsProfileKeepsItThere) {
    // A radial segment from x = 1 to 3 screwed 8 a turn: one segment long
    // across the axis, whose bands twist most. Without the cuts (reach
    // infinite) its bands stray 0.88 T from it at 1e-2 and 2.8 T at 1e-3.
    const double pitch = 8.0, turns = 1.25, size = 6.0;
    for (const double share : {1e-2, 1e-3}) {
        const double t = share * size;
        const SwpModel model = parsed(
            "bezier2 blade 1 1 2 [1 0] [3 0]\nsrev screw 4 blade turns=1.25 pitch=8 tolerance=" + scientific(t) + "\n");
        const SurfaceMesh<double> s = buildSurface<double>(model, 1, BuildOptions{});
        EXPECT_GE(surfaceMemory(model, 1, BuildOptions{}).vertices, s.mesh.positions.size()) << share;
        const double reach = screwSegmentReach(model, 1, BuildOptions{});
        EXPECT_LT(reach, 2.0) << share;
        const auto top = std::max_element(s.mesh.positions.begin(), s.mesh.positions.end(),
                                          [](const auto& a, const auto& b) { return a.y < b.y; });
        const double turn = top->z > 0.0 ? 1.0 : -1.0, rise = pitch / (2.0 * M_PI), end = 2.0 * M_PI * turns;
        // The helicoid ((1 + 2λ) cos θ, rise θ, (1 + 2λ) sin θ): for a point
        // q the nearest point of the ruling at θ is found in closed form,
        // and θ by golden-section search near q's own turn, where the
        // distance is unimodal.
        const auto at = [&](double lambda, double theta) {
            const double rho = 1.0 + 2.0 * lambda;
            return glm::dvec3(rho * std::cos(turn * theta), rise * theta, rho * std::sin(turn * theta));
        };
        const auto ruling = [&](const glm::dvec3& q, double theta) {
            const glm::dvec3 a = at(0.0, theta), b = at(1.0, theta);
            const double lambda = std::clamp(glm::dot(q - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
            return glm::length(a + lambda * (b - a) - q);
        };
        const auto distance = [&](const glm::dvec3& q) {
            const double guess = std::clamp(q.y / rise, 0.0, end);
            double lo = std::max(0.0, guess - 0.5), hi = std::min(end, guess + 0.5);
            for (int k = 0; k < 80; ++k) {
                const double m1 = lo + 0.382 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
                (ruling(q, m1) < ruling(q, m2) ? hi : lo) = ruling(q, m1) < ruling(q, m2) ? m2 : m1;
            }
            return ruling(q, 0.5 * (lo + hi));
        };
        const double meshToHelicoid = meshToSurface(s.mesh, distance);
        const TriangleGrid grid(s.mesh, 4.0 * t);
        double surfaceToMesh = 0.0;
        for (int i = 0; i <= 400; ++i)
            for (int j = 0; j <= 40; ++j)
                surfaceToMesh = std::max(surfaceToMesh, grid.distance(at(j / 40.0, end * i / 400.0)));
        EXPECT_LE(meshToHelicoid, t) << share;
        EXPECT_LE(surfaceToMesh, t) << share;
        std::printf("helicoid, tolerance %.0e of its size: %zu triangles, mesh to it %.3f of it, it to mesh %.3f\n",
                    share, s.mesh.triangleCount(), meshToHelicoid / t, surfaceToMesh / t);
    }
}

TEST(SurfaceTolerance, ScrewProfilesAreCutOnTheirChordsAndNowhereElse) {
    std::vector<CurveSample> profile(3);
    profile[0].position = Point3(1.0, 0.0, 0.0);
    profile[1].position = Point3(3.0, 0.5, 0.0);  // 2 across the y axis: cut in 5 for a reach of 0.45
    profile[2].position = Point3(3.1, 2.5, 0.0);  // 0.1 across: kept
    for (CurveSample& c : profile) c.tangent = c.tangentIn = glm::dvec3(0.0, 1.0, 0.0);
    const std::vector<CurveSample> cut = screwProfile(profile, Axis::Y, 0.45);
    ASSERT_EQ(cut.size(), 7u);
    EXPECT_EQ(cut.front().position, profile[0].position);
    EXPECT_EQ(cut[5].position, profile[1].position);
    EXPECT_EQ(cut.back().position, profile[2].position);
    for (std::size_t k = 1; k < 5; ++k) {
        EXPECT_NEAR(cut[k].position.x, 1.0 + 0.4 * double(k), 1e-15);
        EXPECT_NEAR(cut[k].position.y, 0.1 * double(k), 1e-15);
        EXPECT_LE(std::abs(cut[k].position.x - cut[k - 1].position.x), 0.45);
    }
    EXPECT_EQ(screwProfile(profile, Axis::Y, std::numeric_limits<double>::infinity()).size(), 3u);
    // About x the extent across is |Δy|: 0.5 in 2, 2 in 5.
    EXPECT_EQ(screwProfile(profile, Axis::X, 0.45).size(), 3u + 1u + 4u);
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
