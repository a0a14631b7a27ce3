// Properties of generalized cylinders (surface/sweep.h): the torus of
// Pappus built as a sweep, watertight closed tubes, outward normals whichever
// way the profile runs, creases, invariance under rigid motions, and the
// course's layout.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "surface_test_helpers.h"
#include "swept/frame/course_frames.h"

namespace swept::test {
namespace {

TEST(SweepAlong, TorusMatchesPappusAndConverges) {
    // A circle of radius r swept along a circle of radius R with
    // rotation-minimizing frames (N toward the centre, B = +z): the same
    // inscribed torus as the revolution, ρ = R - x and h = y.
    expectTorusConverges(
        "swept torus",
        [](auto real, double R, double r, std::uint32_t n) {
            auto torus = sweptTorus<decltype(real)>(R, r, n, n);
            EXPECT_EQ(torus.mesh.positions.size(), static_cast<std::size_t>(n) * n);  // no seam copies
            return torus;
        },
        [](double R, double r, std::uint32_t n) {
            std::vector<Point2> rh;
            const auto profile = sampleCircle(Circle{{0.0, 0.0}, r}, n);
            for (std::size_t i = 0; i + 1 < profile.size(); ++i)
                rh.push_back({R - profile[i].position.x, profile[i].position.y});
            return revolvedPolygon(rh, true, n);
        });
}

TEST(SweepAlong, SweptAndRevolvedToriAgree) {
    // Revolving about y and sweeping about z place the rings differently,
    // but both are the same inscribed polyhedron: equal volume and area.
    for (std::uint32_t n : {8u, 20u, 33u}) {
        const MeshCheck a = checkMesh(sweptTorus<double>(3.0, 1.0, n, n + 3).mesh);
        const MeshCheck b = checkMesh(revolvedTorus<double>(3.0, 1.0, n, n + 3).mesh);
        EXPECT_NEAR(a.signedVolume, b.signedVolume, 1e-12 * b.signedVolume);
        EXPECT_NEAR(a.area, b.area, 1e-12 * b.area);
    }
}

TEST(SweepAlong, NormalsPointOutwardWhicheverWayTheProfileRuns) {
    const double R = 2.0, r = 0.5;
    const auto path = sampleCircle(Circle{{0.0, 0.0}, R}, 30);
    const RmfFrames frames = rotationMinimizingFrames(path);
    for (bool reverse : {false, true}) {
        for (bool mirror : {false, true}) {
            auto profile = sampleCircle(Circle{{0.0, 0.0}, r}, 18);
            if (reverse) profile = reversed(profile);
            if (mirror) profile = mirroredX(profile);
            const auto s = sweepAlong<double>(profile, frames.frames, SweepParams{});
            EXPECT_TRUE(s.closed);
            expectWatertightOutward(s.mesh, "swept torus variant");
            for (std::size_t corner = 0; corner < s.mesh.indices.size(); ++corner) {
                const glm::dvec3 q = s.mesh.positions[s.mesh.indices[corner]];
                const glm::dvec3 centre = R * glm::normalize(glm::dvec3{q.x, q.y, 0.0});
                EXPECT_GT(glm::dot(s.mesh.normals[s.mesh.normalIndex(corner)], glm::normalize(q - centre)), 0.99);
            }
        }
    }
}

TEST(SweepAlong, ClosedProfileAlongClosedSweepIsWatertight) {
    // Thin tubes around random wobbly 3D loops: watertight, outward, and by
    // the tube formula of volume π r² L (here the inscribed polygon's area
    // times the length).
    Rng rng(1101);
    for (int trial = 0; trial < 40; ++trial) {
        std::vector<Point3> loop;
        const std::size_t k = static_cast<std::size_t>(rng.integer(5, 9));
        for (std::size_t i = 0; i < k; ++i) {
            const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(k);
            loop.push_back({3.0 * std::cos(a), 3.0 * std::sin(a), rng.uniform(-1.0, 1.0)});
        }
        loop.insert(loop.end(), {loop[0], loop[1], loop[2]});
        const auto path = sampleUniform(*uniformCubicBSpline(loop), 24);
        const RmfFrames frames = rotationMinimizingFrames(path);
        ASSERT_TRUE(frames.closed);
        const double r = 0.2;
        const std::uint32_t n = 16;
        const auto profile = sampleCircle(Circle{{0.0, 0.0}, r}, n);
        const auto s = sweepAlong<double>(profile, frames.frames, SweepParams{});
        EXPECT_TRUE(s.closed);
        expectWatertightOutward(s.mesh, "tube");
        double length = 0.0;
        for (std::size_t i = 1; i < path.size(); ++i) length += glm::length(path[i].position - path[i - 1].position);
        const double expected = 0.5 * n * r * r * std::sin(2.0 * M_PI / n) * length;
        EXPECT_NEAR(checkMesh(s.mesh).signedVolume, expected, 0.01 * expected) << "trial " << trial;
        // One ring per frame, the repeated last frame dropped; one vertex per profile point.
        EXPECT_EQ(s.mesh.positions.size(), (path.size() - 1) * n);
    }
}

TEST(SweepAlong, OpenSweepIsOpenAtItsEnds) {
    Rng rng(1102);
    for (int trial = 0; trial < 40; ++trial) {
        std::vector<Point3> cp;
        for (int i = 0; i < 6; ++i)
            cp.push_back({static_cast<double>(i), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)});
        const auto path = sampleUniform(*uniformCubicBSpline(cp), 10);
        const RmfFrames frames = rotationMinimizingFrames(path);
        ASSERT_FALSE(frames.closed);
        const auto profile = sampleCircle(Circle{{0.0, 0.0}, 0.1}, 12);
        const auto s = sweepAlong<double>(profile, frames.frames, SweepParams{});
        EXPECT_FALSE(s.closed);
        const MeshCheck c = checkMesh(s.mesh);
        EXPECT_EQ(c.boundaryEdges, 2u * 12u);
        EXPECT_EQ(c.misorientedEdges, 0u);
        EXPECT_EQ(c.invertedFaces, 0u);
        EXPECT_EQ(c.degenerate, 0u);
        EXPECT_TRUE(judge(c, false).ok);
        EXPECT_FALSE(judge(c, true).ok);
    }
}

TEST(SweepAlong, CornersMakeCreasesAndStayWatertight) {
    // A square profile around the sweep curve: two normals at each corner.
    const std::vector<Point3> corners = {Point3{-0.3, -0.3, 0}, Point3{0.3, -0.3, 0}, Point3{0.3, 0.3, 0},
                                         Point3{-0.3, 0.3, 0}, Point3{-0.3, -0.3, 0}};
    const auto profile = sampleUniform(*piecewiseBezier(piecewiseLinePoints(corners)), 3);
    const auto path = sampleCircle(Circle{{0.0, 0.0}, 2.0}, 24);
    const RmfFrames frames = rotationMinimizingFrames(path);
    for (bool reverse : {false, true}) {
        const auto s = sweepAlong<double>(reverse ? reversed(profile) : profile, frames.frames, SweepParams{});
        EXPECT_TRUE(s.closed);
        EXPECT_FALSE(s.mesh.normalIndices.empty());
        expectWatertightOutward(s.mesh, "square tube");
        std::map<std::uint32_t, std::set<std::uint32_t>> used;
        for (std::size_t corner = 0; corner < s.mesh.indices.size(); ++corner)
            used[s.mesh.indices[corner]].insert(s.mesh.normalIndex(corner));
        std::size_t creased = 0;
        for (const auto& entry : used) creased += entry.second.size() == 2 ? 1 : 0;
        EXPECT_EQ(creased, 4u * 24u);  // four corners on each of the 24 rings
        // Exact volume: ρ = 2 - x, h = y over the square, with 24 rings.
        EXPECT_NEAR(checkMesh(s.mesh).signedVolume, 24.0 * std::sin(2.0 * M_PI / 24.0) * 0.36 * 2.0, 1e-12);
    }
}

TEST(SweepAlong, FoldedSweepIsReported) {
    // A profile wider than the sweep's radius of curvature folds the surface
    // through the axis; the documented symptom is inverted faces.
    const auto path = sampleCircle(Circle{{0.0, 0.0}, 1.0}, 32);
    const auto profile = sampleCircle(Circle{{0.0, 0.0}, 1.5}, 16);
    const auto s = sweepAlong<double>(profile, rotationMinimizingFrames(path).frames, SweepParams{});
    const MeshCheck c = checkMesh(s.mesh);
    EXPECT_GT(c.invertedFaces, 0u);
    EXPECT_FALSE(judge(c, true).ok);
}

TEST(SweepAlong, InvariantUnderRigidMotions) {
    // A tube on a moved 3D sweep (rotation-minimizing frames, resampled from
    // moved control points) is the moved tube, vertex for vertex.
    Rng rng(1103);
    for (int trial = 0; trial < 60; ++trial) {
        const bool loop = trial % 2 == 1;
        std::vector<Point3> cp;
        const std::size_t k = static_cast<std::size_t>(rng.integer(5, 8));
        for (std::size_t i = 0; i < k; ++i) {
            const double a = (loop ? 2.0 : 1.0) * M_PI * static_cast<double>(i) / static_cast<double>(k);
            cp.push_back({3.0 * std::cos(a), 3.0 * std::sin(a), rng.uniform(-1.0, 1.0)});
        }
        if (loop) cp.insert(cp.end(), {cp[0], cp[1], cp[2]});
        const auto profile = sampleCircle(Circle{{0.1, -0.05}, 0.3}, 10);
        const std::uint32_t steps = 12;
        const auto a = sweepAlong<double>(
            profile, rotationMinimizingFrames(sampleUniform(*uniformCubicBSpline(cp), steps)).frames, SweepParams{});
        const RigidMotion m = randomMotion(rng);
        for (Point3& p : cp) p = m.apply(p);
        const auto b = sweepAlong<double>(
            profile, rotationMinimizingFrames(sampleUniform(*uniformCubicBSpline(cp), steps)).frames, SweepParams{});
        EXPECT_EQ(a.closed, loop);
        EXPECT_EQ(b.closed, loop);
        ASSERT_EQ(a.mesh.positions.size(), b.mesh.positions.size());
        ASSERT_EQ(a.mesh.normals.size(), b.mesh.normals.size());
        EXPECT_EQ(a.mesh.indices, b.mesh.indices);
        EXPECT_EQ(a.mesh.normalIndices, b.mesh.normalIndices);
        for (std::size_t v = 0; v < a.mesh.positions.size(); ++v)
            EXPECT_LE(maxAbs(b.mesh.positions[v] - m.apply(a.mesh.positions[v])), 1e-9)
                << "trial " << trial << " vertex " << v;
        for (std::size_t v = 0; v < a.mesh.normals.size(); ++v)
            EXPECT_LE(maxAbs(b.mesh.normals[v] - m.rotate(a.mesh.normals[v])), 1e-9)
                << "trial " << trial << " normal " << v;
    }
}

TEST(SweepAlong, UnitUvsAreArcLengthFractionsWithSeams) {
    // uv=unit: u = arc length fraction along the profile, v = along the
    // sweep; on the swept torus both are angles over 2π, and no triangle
    // spans a seam.
    const double R = 3.0, r = 1.0;
    SweepParams params;
    params.uvMode = UvMode::Unit;
    const auto s = sweepAlong<double>(sampleCircle(Circle{{0.0, 0.0}, r}, 14),
                                      rotationMinimizingFrames(sampleCircle(Circle{{0.0, 0.0}, R}, 26)).frames, params);
    const auto& m = s.mesh;
    ASSERT_EQ(m.uvIndices.size(), m.indices.size());
    auto wrapUnit = [](double a, double b) { return a - b - std::round(a - b); };
    for (std::size_t f = 0; f < m.triangleCount(); ++f) {
        double ulo = 2, uhi = -1, vlo = 2, vhi = -1;
        for (std::size_t k = 3 * f; k < 3 * f + 3; ++k) {
            const glm::dvec3 q = m.positions[m.indices[k]];
            const glm::dvec2 uv = m.uvs[m.uvIndex(k)];
            const double theta = std::atan2(q.y, q.x) / (2.0 * M_PI);
            const double phi = std::atan2(q.z, R - std::hypot(q.x, q.y)) / (2.0 * M_PI);
            EXPECT_NEAR(wrapUnit(uv.y, theta), 0.0, 1e-12) << "triangle " << f;
            EXPECT_NEAR(wrapUnit(uv.x, phi), 0.0, 1e-12) << "triangle " << f;
            ulo = std::min(ulo, uv.x);
            uhi = std::max(uhi, uv.x);
            vlo = std::min(vlo, uv.y);
            vhi = std::max(vhi, uv.y);
        }
        EXPECT_LT(uhi - ulo, 0.5) << "triangle " << f;
        EXPECT_LT(vhi - vlo, 0.5) << "triangle " << f;
    }
}

TEST(SweepAlong, RepeatedFramesAreDropped) {
    const auto path = sampleUniform(
        *uniformCubicBSpline(std::vector<Point3>{Point3{0, 0, 0}, Point3{1, 0.5, 0.2}, Point3{2, -0.3, 0.5},
                                                 Point3{3, 0.2, 0.1}, Point3{4, 0, 0}}),
        8);
    const auto frames = rotationMinimizingFrames(path).frames;
    auto doubled = frames;
    doubled.insert(doubled.begin() + 5, doubled[5]);
    const auto profile = sampleCircle(Circle{{0.0, 0.0}, 0.2}, 10);
    const auto a = sweepAlong<double>(profile, frames, SweepParams{});
    const auto b = sweepAlong<double>(profile, doubled, SweepParams{});
    EXPECT_EQ(a.mesh.positions, b.mesh.positions);
    EXPECT_EQ(a.mesh.indices, b.mesh.indices);
    EXPECT_EQ(checkMesh(b.mesh).degenerate, 0u);
}

TEST(SweepAlong, IntoAnExistingMeshGivesTheFreshResult) {
    // sweepAlongInto reuses the arrays of whatever the mesh held before.
    const std::vector<Point3> corners = {Point3{-0.3, -0.3, 0}, Point3{0.3, -0.3, 0}, Point3{0.3, 0.3, 0},
                                         Point3{-0.3, 0.3, 0}, Point3{-0.3, -0.3, 0}};
    const auto square = sampleUniform(*piecewiseBezier(piecewiseLinePoints(corners)), 3);
    const auto circle = sampleCircle(Circle{{0.0, 0.0}, 0.4}, 20);
    const auto ring = rotationMinimizingFrames(sampleCircle(Circle{{0.0, 0.0}, 2.0}, 48)).frames;
    const auto arc = rotationMinimizingFrames(
                         sampleUniform(*uniformCubicBSpline(std::vector<Point3>{Point3{0, 0, 0}, Point3{1, 1, 0.5},
                                                                                Point3{2, -1, 1}, Point3{3, 0, 0}}),
                                       6))
                         .frames;
    SweepParams plain, bare, course;
    bare.uvs = false;
    course.convention = Convention::Mit6837;
    struct Job {
        const std::vector<CurveSample>* profile;
        const std::vector<Frame>* path;
        SweepParams params;
    };
    const std::vector<Job> jobs = {{&circle, &ring, plain},  {&square, &arc, plain},  {&circle, &arc, bare},
                                   {&square, &ring, course}, {&square, &ring, plain}, {&circle, &ring, bare}};
    SurfaceMesh<double> reused;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        sweepAlongInto(Span<const CurveSample>(*jobs[k].profile), Span<const Frame>(*jobs[k].path), jobs[k].params,
                       reused);
        const auto fresh = sweepAlong<double>(*jobs[k].profile, *jobs[k].path, jobs[k].params);
        EXPECT_EQ(reused.closed, fresh.closed) << "job " << k;
        EXPECT_TRUE(reused.mesh.positions == fresh.mesh.positions) << "job " << k;
        EXPECT_TRUE(reused.mesh.normals == fresh.mesh.normals) << "job " << k;
        EXPECT_TRUE(reused.mesh.uvs == fresh.mesh.uvs) << "job " << k;
        EXPECT_EQ(reused.mesh.indices, fresh.mesh.indices) << "job " << k;
        EXPECT_EQ(reused.mesh.normalIndices, fresh.mesh.normalIndices) << "job " << k;
        EXPECT_EQ(reused.mesh.uvIndices, fresh.mesh.uvIndices) << "job " << k;
    }
}

TEST(SweepAlong, Mit6837ReproducesTheCourseLayout) {
    // gcyl: one ring per sweep sample (a closed sweep repeats its first ring),
    // vertex j·P + i at V_j + x N_j + y B_j, normal -(m_x N_j + m_y B_j), no
    // wrap faces: (a, a+1, b), (a+1, b+1, b) with b = a + P, 2(P-1)(R-1) of
    // them (reference README §8.7, §8.8).
    Rng rng(1104);
    for (int trial = 0; trial < 30; ++trial) {
        const auto profile =
            trial % 2 == 0
                ? sampleCircle(Circle{{0.0, 0.0}, rng.uniform(0.1, 0.5)},
                               static_cast<std::uint32_t>(rng.integer(3, 12)))
                : sampleUniform(*uniformCubicBSpline(std::vector<Point3>{
                                    Point3{rng.uniform(-1, 1), rng.uniform(-1, 1), 0}, Point3{0.2, 0.3, 0},
                                    Point3{rng.uniform(-1, 1), rng.uniform(-1, 1), 0}, Point3{-0.3, 0.4, 0}}),
                                6);
        const auto path = trial % 3 == 0 ? sampleCircle(Circle{{0.0, 0.0}, 2.0}, 20)
                                         : sampleUniform(*uniformCubicBSpline(std::vector<Point3>{
                                                             rng.point(-2, 2), rng.point(-2, 2), rng.point(-2, 2),
                                                             rng.point(-2, 2), rng.point(-2, 2)}),
                                                         8);
        const CourseFrames frames = courseFrames(path);
        SweepParams params;
        params.convention = Convention::Mit6837;
        const auto s = sweepAlong<double>(profile, frames.frames, params);
        const auto& m = s.mesh;
        const std::size_t P = profile.size(), R = path.size();
        EXPECT_FALSE(s.closed);
        EXPECT_TRUE(m.uvs.empty());
        EXPECT_TRUE(m.normalIndices.empty());
        ASSERT_EQ(m.positions.size(), P * R);
        ASSERT_EQ(m.normals.size(), P * R);
        for (std::size_t j = 0; j < R; ++j) {
            const Frame& f = frames.frames[j];
            for (std::size_t i = 0; i < P; ++i) {
                const Point3& q = profile[i].position;
                EXPECT_LE(maxAbs(m.positions[j * P + i] - (f.origin + q.x * f.normal + q.y * f.binormal)), 1e-13);
                const Vec3& t = profile[i].tangent;
                const Vec2 left = glm::normalize(Vec2{-t.y, t.x});
                EXPECT_LE(maxAbs(m.normals[j * P + i] + (left.x * f.normal + left.y * f.binormal)), 1e-13);
            }
        }
        ASSERT_EQ(m.triangleCount(), 2 * (P - 1) * (R - 1));
        expectCourseGridTriangles(m.indices, P, R, /*wrapRings=*/false);
    }
}

}  // namespace
}  // namespace swept::test
