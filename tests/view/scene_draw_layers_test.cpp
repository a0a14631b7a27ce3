// What the draw list shows of a model: profiles where their surfaces place
// them, faces the checks find wrongly oriented, normals sized from the mesh,
// the ground's shadow and the axes gizmo (no GL).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "swept/scene/swp_parse.h"
#include "swept/view/scene_draw.h"
#include "test_support.h"

namespace swept {
namespace {

SwpModel parsed(const std::string& text) {
    ParseResult r = parseSwp(text, "m.swp");
    for (const Diagnostic& d : r.errors) ADD_FAILURE() << formatDiagnostic(d);
    return r.model ? *r.model : SwpModel{};
}

ShowLayers only(bool curves, bool controls) {
    ShowLayers s;
    s.surfaces = s.grid = s.axes = s.shadow = false;
    s.curves = curves;
    s.controls = controls;
    return s;
}

/// The distance from p to the nearest vertex of the mesh, over the mesh's size.
double relativeDistance(const Mesh64& mesh, const Point3& p) {
    Box3 box;
    for (const glm::dvec3& v : mesh.positions) box.include(v);
    double best = 1e300;
    for (const glm::dvec3& v : mesh.positions) best = std::min(best, glm::length(v - p));
    return best / glm::length(box.hi - box.lo);
}

/// The profile (object 0) is drawn on the surface (object `surface`) built from it.
void expectProfileOnSurface(const std::string& text, std::size_t surface) {
    const SwpModel model = parsed(text);
    ASSERT_EQ(model.objects.size(), surface + 1) << text;
    const Mesh64 mesh = buildSurface<double>(model, surface, BuildOptions{}).mesh;
    const std::optional<ProfilePlacement> placement = profilePlacement(model, 0, BuildOptions{});
    ASSERT_TRUE(placement);
    EXPECT_EQ(placement->surface, surface);
    // Every sample of the profile, placed, is a vertex of the surface's first ring.
    const std::vector<CurveSample> samples = sampleObject(model.objects[0], BuildOptions{});
    ASSERT_FALSE(samples.empty());
    for (const CurveSample& s : samples)
        EXPECT_LE(relativeDistance(mesh, placeProfilePoint(*placement, s.position)), 1e-9) << text;
    // The draw list shows the curve there (in float), control points placed alike.
    DrawOptions o;
    o.show = only(true, true);
    o.placeProfiles = true;
    const SceneDraw d = buildSceneDraw(model, BuildOptions{}, o);
    const auto strip = std::find_if(d.list.lines.begin(), d.list.lines.end(), [](const DrawLines& l) {
        return l.object == 0 && l.topology == DrawLines::Topology::Strip;
    });
    ASSERT_NE(strip, d.list.lines.end());
    ASSERT_EQ(strip->points.size(), samples.size());
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const Point3 want = placeProfilePoint(*placement, samples[k].position);
        EXPECT_LE(glm::length(Point3(strip->points[k]) - want), 1e-6 * (1.0 + glm::length(want))) << text;
    }
    if (model.objects[0].points.empty()) return;  // a circ: no control points
    const auto item =
        std::find_if(d.list.points.begin(), d.list.points.end(), [](const DrawPoints& p) { return p.object == 0; });
    ASSERT_NE(item, d.list.points.end());
    const DrawPoints& controls = *item;
    ASSERT_EQ(controls.points.size(), model.objects[0].points.size());
    for (std::size_t k = 0; k < controls.points.size(); ++k) {
        const Point3 want = placeProfilePoint(*placement, model.objects[0].points[k]);
        EXPECT_LE(glm::length(Point3(controls.points[k]) - want), 1e-6 * (1.0 + glm::length(want))) << text;
    }
}

constexpr const char* kProfile = "bez2 p 6 7 [0.2 0] [0.9 0.1] [1 0.6] [0.7 1] [0.4 1.4] [0.8 1.8] [0.6 2]\n";

TEST(ProfileInPlace, SurfaceOfRevolutionAboutY) { expectProfileOnSurface(std::string(kProfile) + "srev s 24 p\n", 1); }

TEST(ProfileInPlace, SurfaceOfRevolutionAboutZ) {
    expectProfileOnSurface(std::string(kProfile) + "srev s 24 p axis=z\n", 1);
}

TEST(ProfileInPlace, SurfaceOfRevolutionAboutX) {
    expectProfileOnSurface(std::string(kProfile) + "srev s 24 p axis=x\n", 1);
}

TEST(ProfileInPlace, GeneralizedCylinderOnItsFirstFrame) {
    expectProfileOnSurface("circ c 12 0.3\nbez3 path 8 4 [1 2 3] [3 2 4] [4 5 3] [6 5 5]\ngcyl tube c path\n", 2);
    expectProfileOnSurface(
        "catmull2 sec 6 4 [0.2 0] [0 0.1] [-0.2 0] [0 -0.1] closed=yes\n"
        "bez3 path 8 7 [0 0 0] [0 1 0] [1 2 0] [1 3 1] [1 4 2] [2 4 2] [3 4 2]\ngcyl tube sec path\n",
        2);
}

TEST(ProfileInPlace, ACurveNoSurfaceUsesStaysWhereItIs) {
    const SwpModel model = parsed(std::string(kProfile) + "bez3 q 4 4 [0 0 0] [1 1 0] [2 1 1] [3 0 1]\n");
    EXPECT_FALSE(profilePlacement(model, 0, BuildOptions{}));
    DrawOptions o;
    o.show = only(false, true);
    o.placeProfiles = true;
    const SceneDraw d = buildSceneDraw(model, BuildOptions{}, o);
    ASSERT_FALSE(d.list.points.empty());
    for (std::size_t k = 0; k < model.objects[0].points.size(); ++k)
        EXPECT_LE(glm::length(Point3(d.list.points[0].points[k]) - model.objects[0].points[k]), 1e-6);
}

TEST(ProfileInPlace, OnlyWhenAsked) {
    // The viewer picks control points where the model has them, so by
    // default they are drawn there.
    const SwpModel model = parsed(std::string(kProfile) + "srev s 24 p axis=z\n");
    DrawOptions o;
    o.show = only(false, true);
    const SceneDraw d = buildSceneDraw(model, BuildOptions{}, o);
    ASSERT_FALSE(d.list.points.empty());
    for (std::size_t k = 0; k < model.objects[0].points.size(); ++k)
        EXPECT_LE(glm::length(Point3(d.list.points[0].points[k]) - model.objects[0].points[k]), 1e-6);
    o.placeProfiles = true;
    const SceneDraw placed = buildSceneDraw(model, BuildOptions{}, o);
    // With axis=z the profile stands in the xz-plane: its y becomes z.
    EXPECT_NEAR(placed.list.points[0].points[1].z, model.objects[0].points[1].y, 1e-6);
    EXPECT_NEAR(placed.list.points[0].points[1].y, 0.0, 1e-6);
}

// A unit sphere about y: 12 rings of 24.
constexpr const char* kSphere = R"(bez2 profile 6 7
[0 1] [-0.5523 1] [-1 0.5523] [-1 0] [-1 -0.5523] [-0.5523 -1] [0 -1]
srev sphere 24 profile
)";

/// Reverses the winding of the listed faces, keeping their normals.
void flip(Mesh& mesh, const std::vector<std::size_t>& faces) {
    for (const std::size_t f : faces) {
        std::swap(mesh.indices[3 * f + 1], mesh.indices[3 * f + 2]);
        if (!mesh.normalIndices.empty()) std::swap(mesh.normalIndices[3 * f + 1], mesh.normalIndices[3 * f + 2]);
    }
}

TEST(OrientationFaults, ExactlyTheFlippedFaces) {
    const SwpModel model = parsed(kSphere);
    const Mesh sound = buildSurface<float>(model, 1, BuildOptions{}).mesh;
    EXPECT_TRUE(orientationFaults(sound).empty());
    test::Rng rng(17);
    for (int trial = 0; trial < 50; ++trial) {
        Mesh mesh = sound;
        std::vector<std::size_t> faces;
        for (std::size_t f = 0; f < mesh.triangleCount(); ++f)
            if (rng.uniform(0, 1) < 0.1) faces.push_back(f);
        flip(mesh, faces);
        EXPECT_EQ(orientationFaults(mesh), faces) << "trial " << trial;
        // Consistent with checkMesh's counts.
        EXPECT_EQ(checkMesh(mesh).invertedFaces, faces.size());
    }
}

TEST(OrientationFaults, MovedIntoAnOrangeMeshOfTheirOwn) {
    const SwpModel model = parsed(kSphere);
    DrawOptions o;
    o.show = only(false, false);
    o.show.surfaces = true;
    SceneDraw d = buildSceneDraw(model, BuildOptions{}, o);
    ASSERT_EQ(d.list.meshes.size(), 1u);
    // Back faces look like front faces unless orientation is asked for.
    EXPECT_EQ(d.list.meshes[0].back, d.list.meshes[0].front);
    const std::size_t total = d.list.meshes[0].mesh.triangleCount();
    const std::vector<std::size_t> faces = {3, 4, 5, 40, 41};
    flip(d.list.meshes[0].mesh, faces);
    const Mesh before = d.list.meshes[0].mesh;
    markOrientationFaults(d.list, 0, orientationFaults(d.list.meshes[0].mesh), o.palette);
    ASSERT_EQ(d.list.meshes.size(), 2u);
    ASSERT_EQ(d.list.meshes[0].mesh.triangleCount(), total - faces.size());
    ASSERT_EQ(d.list.meshes[1].mesh.triangleCount(), faces.size());
    // Every face, corner for corner (positions and normals), in one of the
    // two, in its order.
    std::size_t kept = 0, moved = 0;
    for (std::size_t f = 0; f < total; ++f) {
        const bool flipped = std::find(faces.begin(), faces.end(), f) != faces.end();
        const Mesh& to = d.list.meshes[flipped ? 1 : 0].mesh;
        const std::size_t at = flipped ? moved++ : kept++;
        for (std::size_t k = 0; k < 3; ++k) {
            EXPECT_EQ(to.indices[3 * at + k], before.indices[3 * f + k]) << "face " << f;
            EXPECT_EQ(to.normalIndex(3 * at + k), before.normalIndex(3 * f + k)) << "face " << f;
        }
    }
    EXPECT_EQ(d.list.meshes[1].front, o.palette.surfaceBack);
    EXPECT_EQ(d.list.meshes[1].back, o.palette.surfaceBack);
    EXPECT_TRUE(orientationFaults(d.list.meshes[0].mesh).empty());

    o.show.orientation = true;
    const SceneDraw shown = buildSceneDraw(model, BuildOptions{}, o);
    EXPECT_EQ(shown.list.meshes[0].back, o.palette.surfaceBack);
}

TEST(NormalsLayer, AsLongAsTheMedianEdgeAndThinnedOnDenseMeshes) {
    for (const int steps : {8, 64, 400}) {
        const SwpModel model =
            parsed("bez2 p " + std::to_string(steps) + " 4 [0.5 -1] [1.5 -0.3] [1.5 0.3] [0.5 1]\nsrev s " +
                   std::to_string(steps) + " p\n");
        DrawOptions o;
        o.show = only(false, false);
        o.show.normals = true;
        const SceneDraw d = buildSceneDraw(model, BuildOptions{}, o);
        ASSERT_EQ(d.list.meshes.size(), 1u);
        ASSERT_EQ(d.list.lines.size(), 1u);
        const Mesh& mesh = d.list.meshes[0].mesh;
        const DrawLines& normals = d.list.lines[0];
        const std::size_t lines = normals.points.size() / 2;
        EXPECT_LE(lines, 2000u) << steps;
        EXPECT_GE(lines, std::min<std::size_t>(1000, mesh.positions.size())) << steps;
        // The median edge, measured here.
        std::vector<double> edges;
        for (std::size_t c = 0; c < mesh.indices.size(); c += 3)
            for (int k = 0; k < 3; ++k)
                edges.push_back(glm::length(glm::dvec3(mesh.positions[mesh.indices[c + std::size_t(k)]]) -
                                            glm::dvec3(mesh.positions[mesh.indices[c + std::size_t(k + 1) % 3]])));
        std::sort(edges.begin(), edges.end());
        const double median = edges[edges.size() / 2];
        Box3 spread;
        for (std::size_t k = 0; k + 1 < normals.points.size(); k += 2) {
            EXPECT_NEAR(glm::length(normals.points[k + 1] - normals.points[k]), median, 1e-5 * median);
            spread.include(Point3(normals.points[k]));
        }
        // Evenly spread: the thinned normals still span the whole surface.
        Box3 all;
        for (const glm::vec3& p : mesh.positions) all.include(Point3(p));
        EXPECT_NEAR(glm::length(spread.hi - spread.lo), glm::length(all.hi - all.lo),
                    0.05 * glm::length(all.hi - all.lo))
            << steps;
    }
}

TEST(GroundAndAxes, ShadowUnderTheModelAndAxesAsAGizmo) {
    for (const UpAxis up : {UpAxis::Y, UpAxis::Z}) {
        const SwpModel model = parsed(kSphere);
        DrawOptions o;
        o.up = up;
        o.show.curves = false;
        const SceneDraw d = buildSceneDraw(model, BuildOptions{}, o);
        const int u = up == UpAxis::Z ? 2 : 1;
        ASSERT_EQ(d.list.shades.size(), 1u);
        for (const glm::vec3& p : d.list.shades[0].points) EXPECT_NEAR(p[u], d.list.bounds.lo[u], 1e-6);
        for (const Rgba& c : d.list.shades[0].colors) EXPECT_LE(c.a, o.palette.shadow.a);
        EXPECT_TRUE(d.list.gizmo.shown);
        // No line item runs through the model's centre from the origin.
        for (const DrawLines& l : d.list.lines)
            for (const glm::vec3& p : l.points) EXPECT_NEAR(p[u], d.list.bounds.lo[u], 1e-6) << "only the grid";
        o.show.shadow = o.show.axes = false;
        const SceneDraw bare = buildSceneDraw(model, BuildOptions{}, o);
        EXPECT_TRUE(bare.list.shades.empty());
        EXPECT_FALSE(bare.list.gizmo.shown);
    }
}

TEST(GroundAndAxes, ShowLayersNameOrientationAndShadow) {
    std::string error;
    const std::optional<ShowLayers> s = parseShowLayers("surfaces,orientation", error);
    ASSERT_TRUE(s) << error;
    EXPECT_TRUE(s->orientation);
    EXPECT_FALSE(s->shadow);  // a list without it turns the shadow off
    EXPECT_TRUE(ShowLayers{}.shadow);
    EXPECT_FALSE(ShowLayers{}.orientation);
    EXPECT_TRUE(parseShowLayers("shadow", error)->shadow);
}

}  // namespace
}  // namespace swept
