// The exact form of a model's objects is the geometry its mesh shows: the
// curves at the parameters their samples carry, the revolutions about the
// axis and through the angle the rings turn (placeOnRevolution places them),
// the patches, spline surfaces and lofts as built; sweeps and screws, which
// have none, approximated within a tolerance of their meshes' vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sweep_support.h"
#include "swept/io.h"
#include "swept/scene/exact_form.h"
#include "test_support.h"

namespace swept::test {
namespace {

SwpModel modelOf(const std::string& text) {
    ParseResult r = parseSwp(text, "exact.swp");
    for (const Diagnostic& d : r.errors) ADD_FAILURE() << formatDiagnostic(d);
    return r.model.value_or(SwpModel{});
}

std::size_t indexOf(const SwpModel& model, const std::string& name) {
    const std::optional<std::size_t> k = model.find(name);
    EXPECT_TRUE(k.has_value()) << name;
    return k.value_or(0);
}

double distance(const Point3& a, const Point3& b) { return maxAbs(a - b); }

TEST(ExactForm, CurvesPassThroughTheirSamplesAtTheSameParameters) {
    int curves = 0;
    for (const char* file : {"curve-kinds.swp", "demo.swp", "bottle.swp", "de-casteljau.swp", "vase.swp"}) {
        const std::optional<std::string> text = readFile(std::string(SWEPT_SOURCE_DIR) + "/examples/" + file);
        ASSERT_TRUE(text.has_value());
        const SwpModel model = modelOf(*text);
        for (std::size_t k = 0; k < model.objects.size(); ++k) {
            const SwpObject& o = model.objects[k];
            if (!isCurve(o.kind)) continue;
            const ExactForm form = exactFormOf(model, k);
            ASSERT_TRUE(form.exists()) << labelOf(o);
            ASSERT_EQ(form.curves.size(), 1u);
            EXPECT_EQ(form.name, o.anonymous() ? "" : o.name);
            EXPECT_EQ(validate(form.curves[0]), NurbsError{}) << labelOf(o);
            for (const CurveSample& s : sampleObject(o)) {
                const Point3 p = form.curves[0].eval(s.u);
                if (o.kind == ObjectKind::Circ) {  // sampled by angle, not by the rational parameter
                    EXPECT_NEAR(glm::length(Vec2(p) - o.center), o.radius, 1e-12 * o.radius) << labelOf(o);
                } else {
                    EXPECT_LE(distance(p, s.position), 1e-12 * std::max(1.0, maxAbs(s.position)))
                        << labelOf(o) << " at u = " << s.u;
                }
                if (isPlanarCurve(o.kind)) {
                    EXPECT_EQ(p.z, 0.0);
                }
            }
            ++curves;
        }
    }
    EXPECT_GT(curves, 20);
}

TEST(ExactForm, BSplinesKeepTheirKnots) {
    const SwpModel model = modelOf("bspline3 s 8 3 6 [0 0 0] [1 0 0] [1 1 0] [0 1 1] [0 0 2] [1 0 3] knots=uniform\n");
    const ExactForm form = exactFormOf(model, 0);
    ASSERT_EQ(form.curves.size(), 1u);
    EXPECT_EQ(form.curves[0].knots, std::vector<double>({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
}

constexpr const char* kRevolutions = R"(bez2 profile 8 4
[1 0] [2 1] [1.5 2] [1 3]
srev aboutY 16 profile
srev aboutX 16 profile axis=x
srev aboutZ 16 profile axis=z
srev tilted 16 profile axis=1,2,3
srev quarter 16 profile angle=90
srev back 16 profile angle=-90
srev screw 16 profile turns=2 pitch=0.5
)";

/// The surface's u = 0 and u = 1 curves are the profile placed on the
/// first and the last ring of a turn of `turns`, about the axis the
/// revolution's mesh uses.
void expectRingsAtTheEnds(const SwpModel& model, const std::string& name, double turns) {
    const SwpObject& srev = model.objects[indexOf(model, name)];
    const ExactForm form = exactFormOf(model, indexOf(model, name));
    ASSERT_TRUE(form.exists()) << name << ": " << form.none;
    ASSERT_EQ(form.surfaces.size(), 1u);
    const NurbsSurface& s = form.surfaces[0];
    EXPECT_EQ(validate(s), SurfaceError{}) << name;
    const Nurbs profile = exactCurveOf(model.objects[srev.profile.object]);
    // The last ring of `turns` as a ring of a whole turn in quarter turns.
    const auto quarters = static_cast<std::uint32_t>(std::lround(std::fmod(turns + 1.0, 1.0) * 4.0)) % 4;
    auto place = [&](const Point3& p, std::uint32_t ring) {
        return srev.axisDirection ? placeOnRevolution(p, *srev.axisDirection, ring, 4)
                                  : placeOnRevolution(p, srev.axis, ring, 4);
    };
    for (int k = 0; k <= 20; ++k) {
        const double v = profile.domain().lo + (profile.domain().hi - profile.domain().lo) * k / 20.0;
        const Point3 c = profile.eval(v);
        EXPECT_LE(distance(s.eval(0.0, v), place(c, 0)), 1e-12) << name << " at v = " << v;
        EXPECT_LE(distance(s.eval(1.0, v), place(c, quarters)), 1e-12) << name << " at v = " << v;
        // Halfway along u, halfway around (the arcs are equal).
        if (std::abs(turns) == 0.25) continue;
        EXPECT_LE(distance(s.eval(0.5, v), place(c, turns == 1.0 ? 2 : 1)), 1e-12) << name << " at v = " << v;
    }
}

TEST(ExactForm, RevolutionsTurnAboutTheMeshsAxisByItsAngle) {
    const SwpModel model = modelOf(kRevolutions);
    expectRingsAtTheEnds(model, "aboutY", 1.0);
    expectRingsAtTheEnds(model, "aboutX", 1.0);
    expectRingsAtTheEnds(model, "aboutZ", 1.0);
    expectRingsAtTheEnds(model, "tilted", 1.0);
    expectRingsAtTheEnds(model, "quarter", 0.25);
    expectRingsAtTheEnds(model, "back", -0.25);
}

TEST(ExactForm, EveryMeshVertexOfARevolutionLiesOnItsExactSurface) {
    // Each mesh vertex sits on the exact surface: at the profile's distance
    // from the axis and height along it, for the profile point it turns.
    const SwpModel model = modelOf(kRevolutions);
    for (const char* name : {"aboutY", "aboutX", "aboutZ", "quarter"}) {
        const std::size_t k = indexOf(model, name);
        const SurfaceMesh<double> mesh = buildSurface<double>(model, k, {});
        const NurbsSurface s = exactFormOf(model, k).surfaces.at(0);
        const SwpObject& srev = model.objects[k];
        const Vec3 axis = srev.axis == Axis::X ? Vec3{1, 0, 0} : srev.axis == Axis::Y ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
        // (height, radius) of the exact surface on a fine grid, against the mesh's.
        std::vector<std::pair<double, double>> exact;
        for (int i = 0; i <= 8; ++i)
            for (int j = 0; j <= 2000; ++j) {
                const Point3 p = s.eval(i / 8.0, s.domainV().lo + (s.domainV().hi - s.domainV().lo) * j / 2000.0);
                exact.emplace_back(glm::dot(p, axis), glm::length(p - glm::dot(p, axis) * axis));
            }
        for (const auto& position : mesh.mesh.positions) {
            const Vec3 p(position);
            const double h = glm::dot(p, axis), r = glm::length(p - h * axis);
            double nearest = 1e300;
            for (const auto& [eh, er] : exact) nearest = std::min(nearest, std::hypot(eh - h, er - r));
            EXPECT_LE(nearest, 0.005) << name;  // within the grid's spacing
        }
    }
}

TEST(ExactForm, ScrewsAndSweepsHaveNoneWithoutATolerance) {
    const SwpModel model = modelOf(std::string(kRevolutions) + "circ hoop 16 1\ngcyl tube profile hoop\n");
    const ExactForm screw = exactFormOf(model, indexOf(model, "screw"));
    EXPECT_FALSE(screw.exists());
    EXPECT_TRUE(screw.surfaces.empty());
    EXPECT_NE(screw.none.find("screw"), std::string::npos) << screw.none;
    EXPECT_NE(screw.none.find("tolerance"), std::string::npos) << screw.none;
    const ExactForm tube = exactFormOf(model, indexOf(model, "tube"));
    EXPECT_FALSE(tube.exists());
    EXPECT_NE(tube.none.find("sweep"), std::string::npos) << tube.none;
    // The course's convention turns a screw once, without pitch: exactly.
    BuildOptions course;
    course.convention = Convention::Mit6837;
    const ExactForm once = exactFormOf(model, indexOf(model, "screw"), course);
    EXPECT_TRUE(once.exists());
    EXPECT_FALSE(once.approximated());
}

/// The surfaces evaluated at every (u, v) of the lists that lies in their domains.
std::vector<Point3> surfacePoints(const std::vector<NurbsSurface>& surfaces, const std::vector<double>& us,
                                  const std::vector<double>& vs) {
    std::vector<Point3> out;
    for (const NurbsSurface& s : surfaces) {
        EXPECT_EQ(validate(s), SurfaceError{});
        const Interval du = s.domainU(), dv = s.domainV();
        for (const double u : us)
            for (const double v : vs)
                if (u >= du.lo && u <= du.hi && v >= dv.lo && v <= dv.hi) out.push_back(s.eval(u, v));
    }
    return out;
}

TEST(ExactForm, SweepsAndScrewsAreApproximatedWithinTheTolerance) {
    // Every vertex of a dense mesh lies on the true surface (up to the
    // frames' fourth-order error at its samples, far below these
    // tolerances), at its own profile and sweep parameters: the
    // approximation must come as close there.
    const SwpModel model = modelOf(kSweeps);
    for (const char* name : {"knot", "pipe", "ring", "screw", "leftScrew"}) {
        SCOPED_TRACE(name);
        const std::size_t k = indexOf(model, name);
        const double tolerance = 1e-5;
        const ExactForm form = exactFormOf(model, k, {}, tolerance);
        ASSERT_TRUE(form.exists()) << form.none;
        EXPECT_TRUE(form.approximated());
        EXPECT_EQ(form.tolerance, tolerance);
        EXPECT_GT(form.deviation, 0.0);
        EXPECT_LE(form.deviation, tolerance / 2);
        const MeshParameters at = meshParameters(model, k);
        const SurfaceMesh<double> mesh = buildSurface<double>(model, k, {});
        ASSERT_GT(mesh.mesh.positions.size(), 1000u);
        EXPECT_LE(farthestVertex(mesh.mesh, surfacePoints(form.surfaces, at.u, at.v)), tolerance);
    }
    // The knot closes on itself: its one surface's ends meet.
    const ExactForm knot = exactFormOf(model, indexOf(model, "knot"), {}, 1e-5);
    ASSERT_EQ(knot.surfaces.size(), 1u);
    const NurbsSurface& s = knot.surfaces[0];
    for (double u = 0.0; u <= 1.0; u += 0.125)
        EXPECT_LE(distance(s.eval(u, s.domainV().lo), s.eval(u, s.domainV().hi)), 1e-12);
    // The bent pipe: two stretches and the band at the corner between them,
    // for the outside and for the window (its tube inside out).
    EXPECT_EQ(exactFormOf(model, indexOf(model, "pipe"), {}, 1e-5).surfaces.size(), 6u);
}

TEST(ExactForm, ApproximationsGrowWithTheirTolerance) {
    const SwpModel model = modelOf(kSweeps);
    for (const char* name : {"knot", "screw"}) {
        std::size_t previous = 0;
        for (const double tolerance : {1e-3, 1e-5, 1e-7, 1e-9}) {
            const ExactForm form = exactFormOf(model, indexOf(model, name), {}, tolerance);
            ASSERT_TRUE(form.exists()) << name << " within " << tolerance << ": " << form.none;
            EXPECT_LE(form.deviation, tolerance / 2) << name;
            const std::size_t count = form.surfaces.at(0).countV();
            EXPECT_GT(count, previous) << name << " within " << tolerance;
            previous = count;
        }
    }
}

TEST(ExactForm, SweepsFaceAsTheirMeshes) {
    // The surface's normal S_u x S_v points the way the mesh's normals do.
    const SwpModel model = modelOf(kSweeps);
    for (const char* name : {"knot", "pipe"}) {
        const std::size_t k = indexOf(model, name);
        const ExactForm form = exactFormOf(model, k, {}, 1e-4);
        ASSERT_TRUE(form.exists());
        const SurfaceMesh<double> mesh = buildSurface<double>(model, k, {});
        // The mesh's normal at the vertex nearest a point of each stretch.
        for (std::size_t n = 0; n < form.surfaces.size(); n += 1) {
            const NurbsSurface& s = form.surfaces[n];
            if (s.degreeV == 1) continue;  // a corner's band
            const double u = s.domainU().lo + 0.3 * (s.domainU().hi - s.domainU().lo);
            const double v = s.domainV().lo + 0.5 * (s.domainV().hi - s.domainV().lo);
            const SurfacePartials d = partialDerivatives(s, u, v, 1);
            const Vec3 normal = glm::cross(d(1, 0), d(0, 1));
            const Point3 at = s.eval(u, v);
            std::size_t nearest = 0;
            for (std::size_t i = 0; i < mesh.mesh.positions.size(); ++i)
                if (glm::length(Vec3(mesh.mesh.positions[i]) - at) <
                    glm::length(Vec3(mesh.mesh.positions[nearest]) - at))
                    nearest = i;
            EXPECT_GT(glm::dot(normal, Vec3(mesh.mesh.normals[nearest])), 0.0) << name << " surface " << n;
        }
    }
}

TEST(ExactForm, CourseAndFrenetSweepsAreApproximatedToo) {
    const SwpModel model = modelOf(kSweeps);
    BuildOptions course;
    course.convention = Convention::Mit6837;
    const ExactForm knot = exactFormOf(model, indexOf(model, "knot"), course, 1e-6);
    EXPECT_TRUE(knot.exists()) << knot.none;
    BuildOptions frenet;
    frenet.frames = FrameMode::Frenet;
    const ExactForm twisted = exactFormOf(model, indexOf(model, "knot"), frenet, 1e-6);
    EXPECT_TRUE(twisted.exists()) << twisted.none;
    EXPECT_LE(twisted.deviation, 5e-7);
}

TEST(ExactForm, PartialTurnsOfClosedProfilesLeaveOutTheirCaps) {
    const SwpModel model = modelOf("circ ring 16 0.5 center=2,0\nsrev half 16 ring angle=180\nsrev whole 16 ring\n");
    EXPECT_FALSE(exactFormOf(model, indexOf(model, "half")).omitted.empty());
    EXPECT_TRUE(exactFormOf(model, indexOf(model, "whole")).omitted.empty());
}

TEST(ExactForm, PatchesSplineSurfacesAndLoftsAreTheSurfacesBuilt) {
    const SwpModel model =
        modelOf(R"(patch saddle 8 2 2 9 [0 0 0] [1 0 1] [2 0 0] [0 1 1] [1 1 0] [2 1 1] [0 2 0] [1 2 1] [2 2 0]
nsurf hill 6 3 3 4 4 [0 0 0] [0 1 0] [0 2 0] [0 3 0] [1 0 0] [1 1 2] [1 2 2] [1 3 0] [2 0 0] [2 1 2] [2 2 2] [2 3 0] [3 0 0] [3 1 0] [3 2 0] [3 3 0]
bez3 base 8 4 [0 0 0] [1 0 0] [2 0 0] [3 0 0]
bez3 waist 8 4 [0 0 1] [1 1 1] [2 1 1] [3 0 1]
bez3 lip 8 4 [0 0 2] [1 0 2] [2 0 2] [3 0 2]
loft vase 8 2 3 base waist lip
)");
    const ExactForm saddle = exactFormOf(model, indexOf(model, "saddle"));
    ASSERT_EQ(saddle.surfaces.size(), 1u);
    const BezierPatch patch = patchesOfObject(model.objects[indexOf(model, "saddle")]).at(0);
    EXPECT_LE(distance(saddle.surfaces[0].eval(0.3, 0.7), patch.eval(0.3, 0.7)), 1e-14);
    const ExactForm hill = exactFormOf(model, indexOf(model, "hill"));
    ASSERT_EQ(hill.surfaces.size(), 1u);
    EXPECT_EQ(hill.surfaces[0].knotsU, surfaceOfObject(model.objects[indexOf(model, "hill")]).knotsU);
    const ExactForm vase = exactFormOf(model, indexOf(model, "vase"));
    ASSERT_EQ(vase.surfaces.size(), 1u);
    const std::optional<Loft> lofted = loftOfObject(model, model.objects[indexOf(model, "vase")]);
    ASSERT_TRUE(lofted.has_value());
    EXPECT_EQ(vase.surfaces[0].points, lofted->surface.points);
}

}  // namespace
}  // namespace swept::test
