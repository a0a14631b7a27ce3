// Properties of surfaces of revolution (surface/revolve.h): Pappus's
// theorems and their exact discrete form, watertightness, welded poles,
// outward normals whichever way the profile runs, creases, the placement of
// the rings for each axis, and the course's layout.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "surface_test_helpers.h"
#include "swept/math/turn.h"

namespace swept::test {
namespace {

TEST(RevolveProfile, TorusMatchesPappusAndConverges) {
    // Torus, tube radius r, centre radius R: area 4π²Rr, volume 2π²Rr²
    // (Pappus). The mesh is the inscribed polyhedron; its error shrinks like
    // 1/n², so doubling both step counts divides it by about 4.
    expectTorusConverges(
        "revolved torus",
        [](auto real, double R, double r, std::uint32_t n) { return revolvedTorus<decltype(real)>(R, r, n, n); },
        [](double R, double r, std::uint32_t n) {
            // The exact measures of the inscribed polyhedron.
            const auto profile = sampleCircle(Circle{{-R, 0.0}, r}, n);
            return revolvedPolygon(radiusHeight(profile, true), true, n);
        });
}

TEST(RevolveProfile, DiscretePappusHoldsForRandomProfiles) {
    // Random closed star-shaped profiles (closed uniform B-splines) on either
    // side of the axis, revolved with random ring counts: volume and area
    // equal the exact measures of the revolved polygon.
    Rng rng(1001);
    for (int trial = 0; trial < 100; ++trial) {
        const std::size_t k = static_cast<std::size_t>(rng.integer(5, 9));
        const double side = trial % 2 == 0 ? 1.0 : -1.0;
        const Point3 centre{side * rng.uniform(2.0, 4.0), rng.uniform(-2.0, 2.0), 0.0};
        std::vector<Point3> cp;
        for (std::size_t i = 0; i < k; ++i) {
            const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(k);
            const double rad = rng.uniform(0.6, 1.0);
            cp.push_back(centre + rad * Vec3{std::cos(a), std::sin(a), 0.0});
        }
        cp.insert(cp.end(), {cp[0], cp[1], cp[2]});
        const auto profile = sampleUniform(*uniformCubicBSpline(cp), static_cast<std::uint32_t>(rng.integer(3, 10)));
        RevolveParams p;
        p.steps = static_cast<std::uint32_t>(rng.integer(3, 60));
        const auto s = revolveProfile<double>(profile, p);
        EXPECT_TRUE(s.closed);
        expectWatertightOutward(s.mesh, "random closed profile");
        const MeshCheck c = checkMesh(s.mesh);
        const RevolvedMeasures exact = revolvedPolygon(radiusHeight(profile, true), true, p.steps);
        EXPECT_NEAR(c.signedVolume, exact.volume, 1e-11 * exact.volume) << "trial " << trial;
        EXPECT_NEAR(c.area, exact.area, 1e-11 * exact.area) << "trial " << trial;
    }
}

/// A half circle of radius `radius` from (0, -radius) to (0, radius) through
/// x > 0, as two Bézier quarter arcs.
std::vector<Point3> halfCircle(double radius) {
    const double k = 4.0 * (std::sqrt(2.0) - 1.0) / 3.0 * radius;
    return {Point3{0, -radius, 0}, Point3{k, -radius, 0}, Point3{radius, -k, 0}, Point3{radius, 0, 0},
            Point3{radius, k, 0},  Point3{k, radius, 0},  Point3{0, radius, 0}};
}

TEST(RevolveProfile, AxisToAxisProfileWeldsPoles) {
    for (double side : {1.0, -1.0}) {
        for (bool reverse : {false, true}) {
            auto profile = sampleUniform(*piecewiseBezier(halfCircle(1.5)), 12);
            if (side < 0) profile = mirroredX(profile);
            if (reverse) profile = reversed(profile);
            RevolveParams p;
            p.steps = 24;
            const auto s = revolveProfile<double>(profile, p);
            EXPECT_TRUE(s.closed);
            expectWatertightOutward(s.mesh, "sphere-like");
            // Exactly one vertex at each pole, and no zero-area triangle there.
            for (double y : {-1.5, 1.5}) {
                const auto at =
                    std::count_if(s.mesh.positions.begin(), s.mesh.positions.end(), [&](const glm::dvec3& q) {
                        return maxAbs(q - Vec3{0, y, 0}) <= 1e-12;
                    });
                EXPECT_EQ(at, 1) << "pole at y = " << y;
            }
            // The ordinary points, one per ring, plus the two poles.
            EXPECT_EQ(s.mesh.positions.size(), 24u * (profile.size() - 2) + 2);
            const MeshCheck c = checkMesh(s.mesh);
            EXPECT_EQ(c.degenerate, 0u);
            // A pole has one normal, along the axis, pointing out.
            for (std::size_t corner = 0; corner < s.mesh.indices.size(); ++corner) {
                const glm::dvec3 q = s.mesh.positions[s.mesh.indices[corner]];
                if (std::abs(q.x) + std::abs(q.z) > 1e-12) continue;
                const glm::dvec3 n = s.mesh.normals[s.mesh.normalIndex(corner)];
                EXPECT_LE(maxAbs(n - Vec3{0, q.y > 0 ? 1.0 : -1.0, 0}), 1e-12);
            }
            // The exact volume of the revolved polygon (closed along the axis).
            const RevolvedMeasures exact = revolvedPolygon(radiusHeight(profile, false), false, p.steps);
            EXPECT_NEAR(c.signedVolume, exact.volume, 1e-12);
            EXPECT_NEAR(c.area, exact.area, 1e-12);
            // Close to the sphere (Bézier arcs within 3e-4 of the circle, 24 rings).
            EXPECT_NEAR(c.signedVolume, 4.0 / 3.0 * M_PI * 1.5 * 1.5 * 1.5, 0.03 * 14.14);
        }
    }
}

TEST(RevolveProfile, NormalsPointOutwardWhicheverWayTheProfileRuns) {
    // The torus profile as drawn, reversed, mirrored to x > 0, and both:
    // the same solid, positive volume, and every normal points away from the
    // tube's centre circle.
    const double R = 2.0, r = 0.5;
    const auto base = sampleCircle(Circle{{-R, 0.0}, r}, 20);
    double reference = 0.0;
    for (int variant = 0; variant < 4; ++variant) {
        auto profile = base;
        if (variant & 1) profile = reversed(profile);
        if (variant & 2) profile = mirroredX(profile);
        RevolveParams p;
        p.steps = 28;
        const auto s = revolveProfile<double>(profile, p);
        expectWatertightOutward(s.mesh, "torus variant");
        const MeshCheck c = checkMesh(s.mesh);
        if (variant == 0) reference = c.signedVolume;
        EXPECT_NEAR(c.signedVolume, reference, 1e-12 * reference) << "variant " << variant;
        for (std::size_t corner = 0; corner < s.mesh.indices.size(); ++corner) {
            const glm::dvec3 q = s.mesh.positions[s.mesh.indices[corner]];
            const glm::dvec3 n = s.mesh.normals[s.mesh.normalIndex(corner)];
            const glm::dvec3 centre = R * glm::normalize(glm::dvec3{q.x, 0.0, q.z});
            EXPECT_GT(glm::dot(n, glm::normalize(q - centre)), 0.99) << "variant " << variant;
        }
    }
}

TEST(RevolveProfile, OpenProfileNormalsPointAwayFromTheAxis) {
    // An open profile (a vase wall) gets normals away from the axis, both ways round.
    const std::vector<Point3> cp = {Point3{1, 0, 0}, Point3{2, 1, 0}, Point3{0.5, 2, 0}, Point3{1.2, 3, 0}};
    for (bool reverse : {false, true}) {
        auto profile = sampleUniform(*piecewiseBezier(cp), 16);
        if (reverse) profile = reversed(profile);
        RevolveParams p;
        p.steps = 32;
        const auto s = revolveProfile<double>(profile, p);
        EXPECT_FALSE(s.closed);
        const MeshCheck c = checkMesh(s.mesh);
        EXPECT_EQ(c.invertedFaces, 0u);
        EXPECT_EQ(c.misorientedEdges, 0u);
        EXPECT_EQ(c.degenerate, 0u);
        EXPECT_EQ(c.boundaryEdges, 2u * 32u);  // the two rims
        EXPECT_TRUE(judge(c, false).ok);
        double outward = 0.0;
        for (std::size_t corner = 0; corner < s.mesh.indices.size(); ++corner) {
            const glm::dvec3 q = s.mesh.positions[s.mesh.indices[corner]];
            outward += glm::dot(s.mesh.normals[s.mesh.normalIndex(corner)], glm::dvec3{q.x, 0.0, q.z});
        }
        EXPECT_GT(outward, 0.0);
    }
}

TEST(RevolveProfile, CornersMakeCreasesAndStayWatertight) {
    // A square profile with straight sides: the corners keep two normals,
    // each face's normal is the face's own (flat faces exactly), and the
    // volume is m sin(2π/m) · area · centroid radius.
    const std::vector<Point3> corners = {Point3{3, -1.5, 0}, Point3{6, -1.5, 0}, Point3{6, 1.5, 0}, Point3{3, 1.5, 0},
                                         Point3{3, -1.5, 0}};
    for (bool reverse : {false, true}) {
        auto profile = sampleUniform(*piecewiseBezier(piecewiseLinePoints(corners)), 3);
        if (reverse) profile = reversed(profile);
        RevolveParams p;
        p.steps = 40;
        const auto s = revolveProfile<double>(profile, p);
        EXPECT_TRUE(s.closed);
        EXPECT_FALSE(s.mesh.normalIndices.empty());
        expectWatertightOutward(s.mesh, "revolved square");
        const MeshCheck c = checkMesh(s.mesh);
        EXPECT_NEAR(c.signedVolume, 40.0 * std::sin(2.0 * M_PI / 40.0) * 9.0 * 4.5, 1e-10);
        // Distinct normals used at each vertex: 2 at the corners, 1 elsewhere.
        std::map<std::uint32_t, std::set<std::uint32_t>> used;
        for (std::size_t corner = 0; corner < s.mesh.indices.size(); ++corner)
            used[s.mesh.indices[corner]].insert(s.mesh.normalIndex(corner));
        for (const auto& [v, normals] : used) {
            const glm::dvec3 q = s.mesh.positions[v];
            const double rho = std::hypot(q.x, q.z);
            const bool corner =
                std::abs(std::abs(q.y) - 1.5) < 1e-12 && (std::abs(rho - 3) < 1e-12 || std::abs(rho - 6) < 1e-12);
            EXPECT_EQ(normals.size(), corner ? 2u : 1u) << "vertex at rho " << rho << ", h " << q.y;
        }
        // Each triangle's corner normals are those of its flat or cylindrical side.
        for (std::size_t f = 0; f < s.mesh.triangleCount(); ++f) {
            glm::dvec3 q[3];
            for (int k = 0; k < 3; ++k) q[k] = s.mesh.positions[s.mesh.indices[3 * f + static_cast<std::size_t>(k)]];
            for (int k = 0; k < 3; ++k) {
                const glm::dvec3 n = s.mesh.normals[s.mesh.normalIndex(3 * f + static_cast<std::size_t>(k))];
                const glm::dvec3 radial = glm::normalize(glm::dvec3{q[k].x, 0.0, q[k].z});
                glm::dvec3 expected;
                if (std::abs(q[0].y - 1.5) + std::abs(q[1].y - 1.5) + std::abs(q[2].y - 1.5) < 1e-12)
                    expected = {0, 1, 0};
                else if (std::abs(q[0].y + 1.5) + std::abs(q[1].y + 1.5) + std::abs(q[2].y + 1.5) < 1e-12)
                    expected = {0, -1, 0};
                else if (std::hypot(q[0].x, q[0].z) + std::hypot(q[1].x, q[1].z) + std::hypot(q[2].x, q[2].z) > 17.9)
                    expected = radial;
                else
                    expected = -radial;
                EXPECT_LE(maxAbs(n - expected), 1e-12) << "triangle " << f;
            }
        }
    }
}

/// Where the header places profile point (x, y) at angle θ_j: h·axis + ρ(cos θ a + sin θ b).
Point3 placed(Axis axis, const Point3& p, std::int64_t j, std::int64_t rings) {
    const CosSin cs = cosSinTurn(j, rings);
    switch (axis) {
        case Axis::X:
            return Point3{p.x, 0, 0} + p.y * Vec3{0, cs.cos, cs.sin};
        case Axis::Z:
            return Point3{0, 0, p.y} + p.x * Vec3{cs.cos, cs.sin, 0};
        default:
            return Point3{0, p.y, 0} + p.x * Vec3{cs.cos, 0, -cs.sin};
    }
}

TEST(RevolveProfile, AxisPlacesRingsAsDocumented) {
    // The course's layout numbers vertex j·P + i, so each ring can be checked
    // against the formula; swept's layout must give the same set of points.
    const std::vector<Point3> cp = {Point3{1, 0.5, 0}, Point3{2, 1, 0}, Point3{1.5, 2, 0}, Point3{2.5, 3, 0}};
    const auto profile = sampleUniform(*piecewiseBezier(cp), 5);
    const std::size_t P = profile.size();
    const std::uint32_t rings = 12;
    for (Axis axis : {Axis::X, Axis::Y, Axis::Z}) {
        RevolveParams p;
        p.steps = rings;
        p.axis = axis;
        p.convention = Convention::Mit6837;
        const auto course = revolveProfile<double>(profile, p);
        ASSERT_EQ(course.mesh.positions.size(), P * rings);
        for (std::uint32_t j = 0; j < rings; ++j)
            for (std::size_t i = 0; i < P; ++i) {
                EXPECT_LE(maxAbs(course.mesh.positions[j * P + i] - placed(axis, profile[i].position, j, rings)), 1e-14)
                    << "axis " << static_cast<int>(axis) << ", ring " << j << ", point " << i;
            }
        // Ring 0: the profile itself for x and y, turned up into xz for z.
        for (std::size_t i = 0; i < P; ++i) {
            const Point3& q = profile[i].position;
            const Point3 ring0 = axis == Axis::Z ? Point3{q.x, 0, q.y} : Point3{q.x, q.y, 0};
            EXPECT_LE(maxAbs(course.mesh.positions[i] - ring0), 1e-15);
        }
        // A quarter turn is exact (cosSinTurn): y: (0, y, -x); x: (x, 0, y); z: (0, x, y).
        const Point3& q = profile[0].position;
        const Point3 quarter = axis == Axis::Y   ? Point3{0, q.y, -q.x}
                               : axis == Axis::X ? Point3{q.x, 0, q.y}
                                                 : Point3{0, q.x, q.y};
        EXPECT_EQ(course.mesh.positions[3 * P], quarter);

        p.convention = Convention::Swept;
        const auto swept = revolveProfile<double>(profile, p);
        ASSERT_EQ(swept.mesh.positions.size(), P * rings);
        for (const glm::dvec3& v : course.mesh.positions) {
            const bool found = std::any_of(swept.mesh.positions.begin(), swept.mesh.positions.end(),
                                           [&](const glm::dvec3& w) { return maxAbs(v - w) <= 1e-14; });
            EXPECT_TRUE(found) << "axis " << static_cast<int>(axis);
        }
        // A closed profile about each axis is watertight and outward.
        const auto torusProfile = sampleCircle(Circle{{3.0, 3.0}, 1.0}, 16);
        p.steps = 20;
        const auto torus = revolveProfile<double>(torusProfile, p);
        expectWatertightOutward(torus.mesh, "torus about an axis");
    }
}

/// a - b reduced to (-1/2, 1/2]: parameters that agree modulo 1.
double wrapUnit(double a, double b) { return a - b - std::round(a - b); }

TEST(RevolveProfile, UnitUvsAreArcLengthAndAngleFractionsWithSeams) {
    // uv=unit: u = arc length fraction along the profile, v = fraction of
    // the turn. On a torus (profile circle centred at (R, 0), so the angle can
    // be read back from each position) both are the angles over 2π, and no
    // triangle spans the seam: its uvs jump from 1 back to 0 there, not inside it.
    const double R = 3.0, r = 1.0;
    const auto profile = sampleCircle(Circle{{R, 0.0}, r}, 18);
    RevolveParams p;
    p.steps = 22;
    p.uvMode = UvMode::Unit;
    const auto s = revolveProfile<double>(profile, p);
    const auto& m = s.mesh;
    ASSERT_FALSE(m.uvs.empty());
    ASSERT_EQ(m.uvIndices.size(), m.indices.size());
    for (std::size_t f = 0; f < m.triangleCount(); ++f) {
        double ulo = 2, uhi = -1, vlo = 2, vhi = -1;
        for (std::size_t k = 3 * f; k < 3 * f + 3; ++k) {
            const glm::dvec3 q = m.positions[m.indices[k]];
            const glm::dvec2 uv = m.uvs[m.uvIndex(k)];
            const double theta = std::atan2(-q.z, q.x) / (2.0 * M_PI);
            const double phi = std::atan2(q.y, std::hypot(q.x, q.z) - R) / (2.0 * M_PI);
            EXPECT_NEAR(wrapUnit(uv.y, theta), 0.0, 1e-12) << "triangle " << f;
            EXPECT_NEAR(wrapUnit(uv.x, phi), 0.0, 1e-12) << "triangle " << f;
            EXPECT_GE(uv.x, 0.0);
            EXPECT_LE(uv.x, 1.0);
            EXPECT_GE(uv.y, 0.0);
            EXPECT_LE(uv.y, 1.0);
            ulo = std::min(ulo, uv.x);
            uhi = std::max(uhi, uv.x);
            vlo = std::min(vlo, uv.y);
            vhi = std::max(vhi, uv.y);
        }
        EXPECT_LT(uhi - ulo, 0.5) << "triangle " << f << " spans the profile seam";
        EXPECT_LT(vhi - vlo, 0.5) << "triangle " << f << " spans the revolution seam";
    }
    // Without uvs, none.
    p.uvs = false;
    const auto bare = revolveProfile<double>(profile, p);
    EXPECT_TRUE(bare.mesh.uvs.empty());
    EXPECT_TRUE(bare.mesh.uvIndices.empty());
}

TEST(RevolveProfile, RepeatedSamplesAreDropped) {
    // Swept's convention drops a sample that repeats the previous one: the
    // mesh is the one without the repeat, with no zero-area triangles.
    const std::vector<Point3> cp = {Point3{1, 0, 0}, Point3{2, 1, 0}, Point3{0.5, 2, 0}, Point3{1.2, 3, 0}};
    const auto profile = sampleUniform(*piecewiseBezier(cp), 10);
    auto doubled = profile;
    doubled.insert(doubled.begin() + 4, doubled[4]);
    doubled.insert(doubled.begin() + 9, doubled[9]);
    RevolveParams p;
    p.steps = 16;
    const auto a = revolveProfile<double>(profile, p);
    const auto b = revolveProfile<double>(doubled, p);
    EXPECT_EQ(a.mesh.positions, b.mesh.positions);
    EXPECT_EQ(a.mesh.indices, b.mesh.indices);
    EXPECT_EQ(checkMesh(b.mesh).degenerate, 0u);
}

template <class Real>
void expectSameSurface(const SurfaceMesh<Real>& a, const SurfaceMesh<Real>& b, const char* what) {
    EXPECT_EQ(a.closed, b.closed) << what;
    EXPECT_TRUE(a.mesh.positions == b.mesh.positions) << what << ": positions differ";
    EXPECT_TRUE(a.mesh.normals == b.mesh.normals) << what << ": normals differ";
    EXPECT_TRUE(a.mesh.uvs == b.mesh.uvs) << what << ": uvs differ";
    EXPECT_EQ(a.mesh.indices, b.mesh.indices) << what;
    EXPECT_EQ(a.mesh.normalIndices, b.mesh.normalIndices) << what;
    EXPECT_EQ(a.mesh.uvIndices, b.mesh.uvIndices) << what;
}

TEST(RevolveProfile, IntoAnExistingMeshGivesTheFreshResult) {
    // revolveProfileInto reuses the arrays of whatever the mesh held before:
    // a larger or smaller surface, with or without creases, uvs or poles. The
    // result must not depend on it.
    const std::vector<Point3> corners = {Point3{3, -1.5, 0}, Point3{6, -1.5, 0}, Point3{6, 1.5, 0}, Point3{3, 1.5, 0},
                                         Point3{3, -1.5, 0}};
    const auto square = sampleUniform(*piecewiseBezier(piecewiseLinePoints(corners)), 3);
    const auto torus = sampleCircle(Circle{{-2.0, 0.0}, 0.5}, 24);
    const auto sphere = sampleUniform(*piecewiseBezier(halfCircle(1.0)), 8);
    struct Job {
        const std::vector<CurveSample>* profile;
        RevolveParams params;
    };
    RevolveParams big, small, bare, course, aboutZ;
    big.steps = 64;
    small.steps = 5;
    bare.steps = 12;
    bare.uvs = false;
    course.steps = 9;
    course.convention = Convention::Mit6837;
    aboutZ.steps = 17;
    aboutZ.axis = Axis::Z;
    const std::vector<Job> jobs = {{&torus, big},     {&square, small},  {&torus, bare}, {&sphere, small},
                                   {&square, course}, {&sphere, aboutZ}, {&square, big}, {&torus, small}};
    SurfaceMesh<double> reused;
    SurfaceMesh<float> reusedF;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        revolveProfileInto(Span<const CurveSample>(*jobs[k].profile), jobs[k].params, reused);
        revolveProfileInto(Span<const CurveSample>(*jobs[k].profile), jobs[k].params, reusedF);
        const std::string what = "job " + std::to_string(k);
        expectSameSurface(reused, revolveProfile<double>(*jobs[k].profile, jobs[k].params), what.c_str());
        expectSameSurface(reusedF, revolveProfile<float>(*jobs[k].profile, jobs[k].params), what.c_str());
    }
}

TEST(RevolveProfile, Mit6837ReproducesTheCourseLayout) {
    // srev: R = steps rings, vertex j·P + i at (x cos θ, y, -x sin θ), normal
    // -(rotated left normal), faces (a, a+1, b), (a+1, b+1, b) ring by ring with
    // i fastest and wrap faces, 2(P-1)·steps of them (reference README §8.6, §8.8).
    Rng rng(1002);
    for (int trial = 0; trial < 50; ++trial) {
        auto cp = std::vector<Point3>(4);
        for (Point3& q : cp) q = {rng.uniform(-3.0, -0.5), rng.uniform(-2.0, 2.0), 0.0};
        const auto profile = sampleUniform(*uniformCubicBSpline(cp), static_cast<std::uint32_t>(rng.integer(2, 12)));
        const std::size_t P = profile.size();
        RevolveParams p;
        p.steps = static_cast<std::uint32_t>(rng.integer(3, 30));
        p.convention = Convention::Mit6837;
        const auto s = revolveProfile<double>(profile, p);
        const auto& m = s.mesh;
        EXPECT_FALSE(s.closed);
        EXPECT_TRUE(m.uvs.empty());
        EXPECT_TRUE(m.normalIndices.empty());
        ASSERT_EQ(m.positions.size(), P * p.steps);
        ASSERT_EQ(m.normals.size(), P * p.steps);
        for (std::uint32_t j = 0; j < p.steps; ++j) {
            const double theta = 2.0 * M_PI * j / p.steps, c = std::cos(theta), sn = std::sin(theta);
            for (std::size_t i = 0; i < P; ++i) {
                const Point3& q = profile[i].position;
                EXPECT_LE(maxAbs(m.positions[j * P + i] - Vec3{q.x * c, q.y, -q.x * sn}), 1e-13);
                const Vec3& t = profile[i].tangent;
                const Vec2 left = glm::normalize(Vec2{-t.y, t.x});
                EXPECT_LE(maxAbs(m.normals[j * P + i] + Vec3{left.x * c, left.y, -left.x * sn}), 1e-13);
            }
        }
        ASSERT_EQ(m.triangleCount(), 2 * (P - 1) * p.steps);
        expectCourseGridTriangles(m.indices, P, p.steps, /*wrapRings=*/true);
    }
}

}  // namespace
}  // namespace swept::test
