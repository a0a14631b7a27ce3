// Partial revolutions and screws (RevolveParams::turns, pitch, caps): a
// capped wedge is closed with exactly its share of the whole revolution's
// volume and area, a screw's volume converges to Pappus's, its normals are
// the exact normals of the helical surface (checked against finite
// differences of the surface itself), and every variant of axis, turn
// direction and profile direction stays closed and outward.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "surface_test_helpers.h"

namespace swept::test {
namespace {

/// The basis of revolve.h: axis, and the (a, b) that e_ρ(θ) = cos θ a + sin θ b turns in.
struct Basis {
    Vec3 axis, a, b;
};
Basis basisFor(Axis axis) {
    switch (axis) {
        case Axis::X:
            return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        case Axis::Z:
            return {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
        default:
            return {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}};
    }
}

/// A circle profile of radius r at (ρ, h) = (R, 0), as (x, y) for the axis.
std::vector<CurveSample> tubeProfile(Axis axis, double R, double r, std::uint32_t n, bool reverse) {
    auto s = sampleCircle(Circle{{axis == Axis::X ? 0.0 : R, axis == Axis::X ? R : 0.0}, r}, n);
    return reverse ? reversed(s) : s;
}

TEST(PartialRevolution, ACappedWedgeHasItsShareOfTheWholeTurn) {
    // turns = b/n with n rings per turn gives b bands of exactly the whole
    // revolution's angle step: the wedge is b of the n wedges of the whole
    // polyhedron, closed by two copies of the profile polygon.
    const double R = 2.0, r = 0.5;
    const std::uint32_t n = 24, q = 16;
    for (const Axis axis : {Axis::X, Axis::Y, Axis::Z})
        for (const double turns : {0.25, -0.25, 0.75, -0.5})
            for (const bool reverse : {false, true}) {
                const auto profile = tubeProfile(axis, R, r, q, reverse);
                RevolveParams whole;
                whole.steps = n;
                whole.axis = axis;
                const MeshCheck full = checkMesh(revolveProfile<double>(profile, whole).mesh);
                RevolveParams p = whole;
                p.turns = turns;
                p.caps = true;
                const auto wedge = revolveProfile<double>(profile, p);
                EXPECT_TRUE(wedge.closed);
                expectWatertightOutward(wedge.mesh, "capped wedge");
                const MeshCheck c = checkMesh(wedge.mesh);
                const double share = std::abs(turns);
                EXPECT_NEAR(c.signedVolume, share * full.signedVolume, 1e-12 * full.signedVolume);
                const double polygon = 0.5 * q * r * r * std::sin(2.0 * M_PI / q);
                EXPECT_NEAR(c.area, share * full.area + 2.0 * polygon, 1e-12 * full.area);
                p.caps = false;
                const auto open = revolveProfile<double>(profile, p);
                EXPECT_FALSE(open.closed);
                EXPECT_EQ(checkMesh(open.mesh).boundaryEdges, 2u * q);
            }
}

TEST(PartialRevolution, AQuarterTurnEndsExactlyInItsPlane) {
    // 90° is a whole number of degrees: the last ring lies exactly in the
    // plane e_ρ = b (for the y axis, x = 0), not 6e-17 off it.
    const auto profile = tubeProfile(Axis::Y, 2.0, 0.5, 12, false);
    RevolveParams p;
    p.steps = 30;
    p.turns = 0.25;
    const auto s = revolveProfile<double>(profile, p);
    const std::size_t q = 12, rings = 30 / 4 + 2;  // ceil(7.5) bands + 1
    ASSERT_EQ(s.mesh.positions.size(), rings * q);
    for (std::size_t i = 0; i < q; ++i) {
        EXPECT_EQ(s.mesh.positions[(rings - 1) * q + i].x, 0.0);
        EXPECT_EQ(s.mesh.positions[i].z, 0.0);
    }
}

TEST(Screw, VolumeConvergesToPappus) {
    // A disk of radius r at distance R from the axis, risen by a pitch of
    // more than its diameter per turn (no self-contact), turned twice: the
    // volume is turns·2π·R·πr² (the screw motion moves the disk's plane
    // through the axis, so Pappus holds), approached at second order.
    const double R = 2.0, r = 0.4, pitch = 1.2, turns = 2.0;
    const double exact = turns * 2.0 * M_PI * R * M_PI * r * r;
    double previous = 0.0;
    for (const std::uint32_t n : {16u, 32u, 64u, 128u}) {
        RevolveParams p;
        p.steps = n;
        p.turns = turns;
        p.pitch = pitch;
        p.caps = true;
        const auto s = revolveProfile<double>(tubeProfile(Axis::Y, R, r, n, false), p);
        EXPECT_TRUE(s.closed);
        expectWatertightOutward(s.mesh, "screw");
        const double error = std::abs(checkMesh(s.mesh).signedVolume - exact);
        if (previous > 0.0) {
            EXPECT_NEAR(previous / error, 4.0, 0.5) << n;
        }
        previous = error;
    }
    EXPECT_LT(previous, 1e-3 * exact);
}

TEST(Screw, EveryVariantIsClosedAndOutward) {
    for (const Axis axis : {Axis::X, Axis::Y, Axis::Z})
        for (const double turns : {1.5, -1.5, 0.3})
            for (const double pitch : {1.5, -1.5})
                for (const bool reverse : {false, true}) {
                    RevolveParams p;
                    p.steps = 20;
                    p.axis = axis;
                    p.turns = turns;
                    p.pitch = pitch;
                    p.caps = true;
                    const auto s = revolveProfile<double>(tubeProfile(axis, 2.0, 0.5, 10, reverse), p);
                    EXPECT_TRUE(s.closed);
                    expectWatertightOutward(s.mesh, "screw variant");
                }
}

TEST(Screw, NormalsAreThoseOfTheHelicalSurface) {
    // X(s, θ) = (h(s) + c θ) axis + ρ(s) e_ρ(θ) for the circle profile,
    // c = pitch/2π·sign(turns). Its normal, from central differences of X
    // itself, agrees with the mesh's normal at every vertex; the sign is
    // outward (away from the tube's centre helix).
    const double R = 2.0, r = 0.5, pitch = 0.9;
    for (const Axis axis : {Axis::Y, Axis::Z, Axis::X})
        for (const double turns : {1.25, -1.25}) {
            const std::uint32_t n = 16, q = 12;
            RevolveParams p;
            p.steps = n;
            p.axis = axis;
            p.turns = turns;
            p.pitch = pitch;
            const auto s = revolveProfile<double>(tubeProfile(axis, R, r, q, false), p);
            const Basis basis = basisFor(axis);
            const double c = (turns < 0 ? -1.0 : 1.0) * pitch / (2.0 * M_PI);
            auto X = [&](double a, double theta) {
                const double rho = R + r * std::cos(a), h = r * std::sin(a);
                return (h + c * theta) * basis.axis + rho * (std::cos(theta) * basis.a + std::sin(theta) * basis.b);
            };
            const std::size_t rings = static_cast<std::size_t>(std::ceil(n * std::abs(turns))) + 1;
            ASSERT_EQ(s.mesh.positions.size(), rings * q);
            for (std::size_t j = 0; j < rings; ++j)
                for (std::size_t i = 0; i < q; ++i) {
                    // The circle sample i is at angle 2πi/q of the circle,
                    // read as (x, y) = (ρ, h), or as (h, ρ) about x, where
                    // it stands at π/2 - 2πi/q from the ρ direction.
                    const double circleAngle = 2.0 * M_PI * static_cast<double>(i) / q;
                    const double a = axis == Axis::X ? M_PI / 2 - circleAngle : circleAngle;
                    const double theta = 2.0 * M_PI * turns * static_cast<double>(j) / static_cast<double>(rings - 1);
                    const glm::dvec3 at = s.mesh.positions[j * q + i];
                    EXPECT_LT(glm::length(at - X(a, theta)), 1e-12);
                    const double d = 1e-6;
                    const Vec3 xs = (X(a + d, theta) - X(a - d, theta)) / (2 * d);
                    const Vec3 xt = (X(a, theta + d) - X(a, theta - d)) / (2 * d);
                    Vec3 expected = glm::normalize(glm::cross(xs, xt));
                    const Vec3 centre =
                        c * theta * basis.axis + R * (std::cos(theta) * basis.a + std::sin(theta) * basis.b);
                    if (glm::dot(expected, Vec3(at) - centre) < 0) expected = -expected;
                    // Every corner at this vertex has this normal (no crease).
                    for (std::size_t k = 0; k < s.mesh.indices.size(); ++k) {
                        if (s.mesh.indices[k] != j * q + i) continue;
                        const glm::dvec3 normal = s.mesh.normals[s.mesh.normalIndex(k)];
                        EXPECT_LT(glm::length(normal - expected), 1e-8);
                    }
                }
        }
}

TEST(Screw, AProfileOnTheAxisTracesASegmentNotAPole) {
    // A half disk against the axis, screwed: its axis points rise with the
    // rings, so none weld, and the surface stays closed once capped. The
    // profile's edge on the axis sweeps a segment of the axis: its band is
    // two zero-area triangles per ring, which keep the mesh watertight.
    std::vector<Point3> cp = {{0, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {0, 0.5, 0}, {0, -0.5, 0}};
    const auto profile = sampleUniform(*piecewiseBezier(piecewiseLinePoints(cp)), 1);
    RevolveParams p;
    p.steps = 12;
    p.turns = 1.0;
    p.pitch = 1.5;
    p.caps = true;
    const auto s = revolveProfile<double>(profile, p);
    EXPECT_EQ(s.mesh.positions.size(), 13u * 4u);
    EXPECT_TRUE(s.closed);
    const MeshCheck c = checkMesh(s.mesh);
    EXPECT_EQ(c.boundaryEdges, 0u);
    EXPECT_EQ(c.misorientedEdges, 0u);
    EXPECT_EQ(c.nonFinite, 0u);
    EXPECT_EQ(c.degenerate, 2u * 12u);
    EXPECT_GT(c.signedVolume, 0.0);
}

}  // namespace
}  // namespace swept::test

namespace swept::test {
namespace {

TEST(RevolveAboutADirection, ATorusAboutAnyAxisIsTheTorusAboutZTurned) {
    // The same volume and area as about z; every vertex on the torus about
    // the direction (distance ρ from the axis line and height h along it:
    // (ρ - R)² + h² = r²); normals unit and outward from the tube's centre
    // circle. Screws and caps come along.
    const double R = 2.0, r = 0.5;
    const auto profile = sampleCircle(Circle{{R, 0.0}, r}, 16);
    RevolveParams aboutZ;
    aboutZ.steps = 24;
    aboutZ.axis = Axis::Z;
    const MeshCheck reference = checkMesh(revolveProfile<double>(profile, aboutZ).mesh);
    Rng rng(77);
    for (int trial = 0; trial < 10; ++trial) {
        const Vec3 d = randomPoint<Vec3>(rng, -1.0, 1.0);
        RevolveParams p = aboutZ;
        p.direction = d;
        const auto s = revolveProfile<double>(profile, p);
        expectWatertightOutward(s.mesh, "torus about a direction");
        const MeshCheck c = checkMesh(s.mesh);
        EXPECT_NEAR(c.signedVolume, reference.signedVolume, 1e-12 * reference.signedVolume);
        EXPECT_NEAR(c.area, reference.area, 1e-12 * reference.area);
        const Vec3 axis = glm::normalize(d);
        for (std::size_t k = 0; k < s.mesh.indices.size(); ++k) {
            const Vec3 q = s.mesh.positions[s.mesh.indices[k]];
            const double h = glm::dot(q, axis), rho = glm::length(q - h * axis);
            EXPECT_NEAR((rho - R) * (rho - R) + h * h, r * r, 1e-12);
            const Vec3 centre = R * glm::normalize(q - h * axis);
            EXPECT_GT(glm::dot(Vec3(s.mesh.normals[s.mesh.normalIndex(k)]), glm::normalize(q - centre)), 0.99);
        }
        p.turns = 1.5;
        p.pitch = 1.2;
        p.caps = true;
        const auto screw = revolveProfile<double>(profile, p);
        EXPECT_TRUE(screw.closed);
        expectWatertightOutward(screw.mesh, "screw about a direction");
        // Placing a profile point agrees with ring 0 of the mesh.
        EXPECT_LT(glm::length(placeOnRevolution(profile[3].position, d) - Vec3(s.mesh.positions[3])), 1e-12);
    }
}

}  // namespace
}  // namespace swept::test
