// Texture coordinates in model units (UvMode::ArcLength, the default): a
// texture keeps its aspect however long the surface is.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "surface_test_helpers.h"

namespace swept::test {
namespace {

/// Samples of the straight segment from a to b, `n` steps.
std::vector<CurveSample> segment(const Point3& a, const Point3& b, int n) {
    std::vector<CurveSample> out;
    for (int i = 0; i <= n; ++i) {
        CurveSample s;
        const double t = static_cast<double>(i) / n;
        s.position = a + t * (b - a);
        s.d1 = b - a;
        s.tangent = s.tangentIn = glm::normalize(b - a);
        s.u = t;
        out.push_back(s);
    }
    return out;
}

/// For every triangle edge, its 3D length against its length in uv, split
/// by direction: along the profile (same v), along the sweep (same u), and
/// across (the diagonals). Returns the largest relative difference of each.
struct EdgeAgreement {
    double alongProfile = 0.0, alongSweep = 0.0, across = 0.0;
    std::size_t profileEdges = 0, sweepEdges = 0;
};

template <class Real>
EdgeAgreement edgeAgreement(const BasicMesh<Real>& m) {
    EdgeAgreement a;
    for (std::size_t f = 0; f < m.triangleCount(); ++f)
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t c0 = 3 * f + k, c1 = 3 * f + (k + 1) % 3;
            const double length = glm::length(glm::dvec3(m.positions[m.indices[c0]] - m.positions[m.indices[c1]]));
            const glm::dvec2 du = glm::dvec2(m.uvs[m.uvIndex(c0)] - m.uvs[m.uvIndex(c1)]);
            const double uvLength = glm::length(du);
            const double relative = std::abs(uvLength - length) / length;
            if (du.y == 0.0) {
                a.alongProfile = std::max(a.alongProfile, relative);
                ++a.profileEdges;
            } else if (du.x == 0.0) {
                a.alongSweep = std::max(a.alongSweep, relative);
                ++a.sweepEdges;
            } else {
                a.across = std::max(a.across, relative);
            }
        }
    return a;
}

TEST(ArcLengthUvs, ALongTubesUvEdgesAreItsEdgesInModelUnits) {
    // A tube of radius 0.1 and length 40: a prism, so it unrolls onto the
    // uv plane without stretching, every edge keeping its length.
    const auto ring = sampleCircle(Circle{{0.0, 0.0}, 0.1}, 24);
    for (const Point3& end : {Point3{40, 0, 0}, Point3{3, -20, 34}}) {
        const RmfFrames frames = rotationMinimizingFrames(segment({1, 2, 3}, end, 400));
        const auto tube = sweepAlong<double>(ring, frames.frames, SweepParams{});
        const EdgeAgreement a = edgeAgreement(tube.mesh);
        EXPECT_GT(a.profileEdges, 0u);
        EXPECT_GT(a.sweepEdges, 0u);
        EXPECT_LE(a.alongProfile, 1e-9);
        EXPECT_LE(a.alongSweep, 1e-9);
        EXPECT_LE(a.across, 1e-9);
        // The whole uv rectangle: the ring's perimeter by the tube's length.
        double umax = 0.0, vmax = 0.0;
        for (const glm::dvec2& uv : tube.mesh.uvs) umax = std::max(umax, uv.x), vmax = std::max(vmax, uv.y);
        EXPECT_NEAR(umax, 24 * 2 * 0.1 * std::sin(M_PI / 24), 1e-12);
        EXPECT_NEAR(vmax, glm::length(end - Point3{1, 2, 3}), 1e-9);
    }
    // In float, the same to float's precision.
    const RmfFrames frames = rotationMinimizingFrames(segment({0, 0, 0}, {40, 0, 0}, 400));
    const EdgeAgreement f = edgeAgreement(sweepAlong<float>(ring, frames.frames, SweepParams{}).mesh);
    EXPECT_LE(f.alongSweep, 1e-4);
    EXPECT_LE(f.alongProfile, 1e-4);
}

TEST(ArcLengthUvs, ABentTubeMatchesAlongItsCentreLineToTheSampling) {
    // Along a bend of radius 5, a tube of radius 0.1: v follows the centre
    // line, so an edge along the sweep at distance 5 - d from the bend's
    // centre is (5 - d)/5 of its uv length, off by d/(5 - d) of itself,
    // at most 0.1/4.9 on the inside; the profile's edges are exact.
    const auto ring = sampleCircle(Circle{{0.0, 0.0}, 0.1}, 16);
    const auto path = sampleCircle(Circle{{0.0, 0.0}, 5.0}, 256);
    const auto tube = sweepAlong<double>(ring, rotationMinimizingFrames(path).frames, SweepParams{});
    const EdgeAgreement a = edgeAgreement(tube.mesh);
    EXPECT_LE(a.alongProfile, 1e-9);
    EXPECT_LE(a.alongSweep, 0.1 / 4.9 + 1e-9);
    // The ring's innermost vertex is within π/16 of the inside.
    const double d = 0.1 * std::cos(M_PI / 16);
    EXPECT_GE(a.alongSweep, d / (5 - d) - 1e-9);
}

TEST(ArcLengthUvs, ARevolutionIsTrueAlongTheProfileAndOnItsWidestRing) {
    // A vase-like profile from radius 0.5 out to 2 and back to 1.
    std::vector<CurveSample> profile;
    for (int i = 0; i <= 60; ++i) {
        const double h = 6.0 * i / 60;
        CurveSample s;
        s.position = {1.25 - 0.75 * std::cos(h) + 0.25 * h / 6, h, 0.0};
        s.d1 = {0.75 * std::sin(h) + 0.25 / 6, 1.0, 0.0};
        s.tangent = s.tangentIn = glm::normalize(s.d1);
        s.u = h;
        profile.push_back(s);
    }
    double widest = 0.0;
    for (const CurveSample& s : profile) widest = std::max(widest, s.position.x);
    const std::uint32_t rings = 512;
    RevolveParams p;
    p.steps = rings;
    const auto vase = revolveProfile<double>(profile, p);
    const EdgeAgreement a = edgeAgreement(vase.mesh);
    EXPECT_LE(a.alongProfile, 1e-9);
    // v: the angle times the widest radius; the widest ring's chords are
    // its arcs to (π/rings)²/6.
    double vmax = 0.0;
    for (const glm::dvec2& uv : vase.mesh.uvs) vmax = std::max(vmax, uv.y);
    EXPECT_NEAR(vmax, 2 * M_PI * widest, 1e-12);
    const auto& m = vase.mesh;
    double worst = 0.0;
    for (std::size_t f = 0; f < m.triangleCount(); ++f)
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t c0 = 3 * f + k, c1 = 3 * f + (k + 1) % 3;
            const glm::dvec3 p0 = m.positions[m.indices[c0]], p1 = m.positions[m.indices[c1]];
            const glm::dvec2 du = m.uvs[m.uvIndex(c0)] - m.uvs[m.uvIndex(c1)];
            const double r0 = std::hypot(p0.x, p0.z);
            if (du.x != 0.0 || std::abs(r0 - widest) > 1e-12) continue;
            worst = std::max(worst, std::abs(std::abs(du.y) - glm::length(p0 - p1)) / glm::length(p0 - p1));
        }
    EXPECT_GT(worst, 0.0);
    EXPECT_LE(worst, std::pow(M_PI / rings, 2) / 6 * 1.01);
}

TEST(ArcLengthUvs, UnitUvsStayInTheUnitSquare) {
    const auto ring = sampleCircle(Circle{{0.0, 0.0}, 0.1}, 24);
    SweepParams params;
    params.uvMode = UvMode::Unit;
    const auto tube =
        sweepAlong<double>(ring, rotationMinimizingFrames(segment({0, 0, 0}, {40, 0, 0}, 100)).frames, params);
    double umax = 0.0, vmax = 0.0;
    for (const glm::dvec2& uv : tube.mesh.uvs) {
        EXPECT_GE(uv.x, 0.0);
        EXPECT_GE(uv.y, 0.0);
        umax = std::max(umax, uv.x), vmax = std::max(vmax, uv.y);
    }
    EXPECT_DOUBLE_EQ(umax, 1.0);
    EXPECT_DOUBLE_EQ(vmax, 1.0);
}

}  // namespace
}  // namespace swept::test
