// The model-to-draw-list builder (no GL).
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "swept/scene/swp_parse.h"
#include "swept/view/scene_draw.h"

namespace swept {
namespace {

// A profile, its surface of revolution, and a 3D curve: 2 pieces of 4 steps
// (9 samples) and 1 piece of 10 steps (11 samples).
constexpr const char* kModel = R"(bez2 profile 4 7
[0 1] [-0.5523 1] [-1 0.5523] [-1 0] [-1 -0.5523] [-0.5523 -1] [0 -1]
srev ball 8 profile
bez3 path 10 4
[0 0 0] [1 1 0] [2 1 1] [3 0 1]
)";

SwpModel model(double scale = 1.0) {
    ParseResult parsed = parseSwp(kModel, "m.swp");
    EXPECT_TRUE(parsed.model);
    SwpModel m = parsed.model ? *parsed.model : SwpModel{};
    for (SwpObject& o : m.objects)
        for (Point3& p : o.points) p *= scale;
    return m;
}

ShowLayers none() {
    ShowLayers s;
    s.surfaces = s.wireframe = s.normals = s.curves = s.frames = s.controls = s.grid = s.axes = false;
    s.shadow = s.orientation = false;
    return s;
}

TEST(SceneDraw, MeshChecksCanWait) {
    // A profile crossing the axis of revolution fails the checks ...
    const ParseResult parsed = parseSwp("bez2 a 4 4 [-1 0] [1 0] [1 1] [-1 1]\nsrev s 16 a\n", "m.swp");
    ASSERT_TRUE(parsed.model);
    const SceneDraw checked = buildSceneDraw(*parsed.model, BuildOptions{});
    ASSERT_EQ(checked.surfaces.size(), 1u);
    EXPECT_TRUE(checked.surfaces[0].checked);
    EXPECT_FALSE(checked.surfaces[0].verdict.ok);
    // ... which are skipped, and said to be, while a point is dragged.
    DrawOptions o;
    o.checkMeshes = false;
    const SceneDraw unchecked = buildSceneDraw(*parsed.model, BuildOptions{}, o);
    EXPECT_FALSE(unchecked.surfaces[0].checked);
    EXPECT_TRUE(unchecked.surfaces[0].verdict.failures.empty());
    // Drawn all the same; checked, the faces the checks find wrongly
    // oriented are moved into an orange mesh of their own.
    auto triangles = [](const SceneDraw& d) {
        std::size_t n = 0;
        for (const DrawMesh& m : d.list.meshes) n += m.mesh.triangleCount();
        return n;
    };
    ASSERT_EQ(unchecked.list.meshes.size(), 1u);
    EXPECT_EQ(triangles(unchecked), triangles(checked));
    ASSERT_EQ(checked.list.meshes.size(), 2u);
    EXPECT_EQ(checked.list.meshes[1].front, o.palette.surfaceBack);
}

TEST(SceneDraw, CurvesAndSurfacesWithDefaultLayers) {
    const SceneDraw d = buildSceneDraw(model(), BuildOptions{});
    ASSERT_EQ(d.list.meshes.size(), 1u);
    EXPECT_EQ(d.list.meshes[0].object, 1u);
    EXPECT_TRUE(d.list.meshes[0].filled);
    EXPECT_FALSE(d.list.meshes[0].wireframe);
    ASSERT_EQ(d.surfaces.size(), 1u);
    EXPECT_TRUE(d.surfaces[0].verdict.ok);
    EXPECT_TRUE(d.surfaces[0].checked);
    EXPECT_TRUE(d.surfaces[0].error.empty());
    // Two curve strips, then the grid; the axes are a gizmo, not lines
    // through the model, and a shadow lies under it.
    ASSERT_EQ(d.list.lines.size(), 3u);
    EXPECT_EQ(d.list.lines[0].object, 0u);
    EXPECT_EQ(d.list.lines[0].points.size(), 9u);
    EXPECT_EQ(d.list.lines[1].object, 2u);
    EXPECT_EQ(d.list.lines[1].points.size(), 11u);
    EXPECT_TRUE(d.list.gizmo.shown);
    EXPECT_EQ(d.list.shades.size(), 1u);
    EXPECT_TRUE(d.list.points.empty());  // controls are off by default
    EXPECT_FALSE(d.list.bounds.empty());
    EXPECT_NEAR(d.list.bounds.lo.x, -1.0, 1e-6);
    EXPECT_NEAR(d.list.bounds.hi.x, 3.0, 1e-6);
}

TEST(SceneDraw, FramesAreRedGreenBlueForNormalBinormalTangent) {
    DrawOptions o;
    o.show = none();
    o.show.frames = true;
    const SceneDraw d = buildSceneDraw(model(), BuildOptions{}, o);
    ASSERT_EQ(d.list.lines.size(), 2u);  // one frame item per curve
    const DrawLines& f = d.list.lines[1];
    EXPECT_EQ(f.topology, DrawLines::Topology::Segments);
    ASSERT_EQ(f.points.size(), 6u * 11u);
    ASSERT_EQ(f.colors.size(), f.points.size());
    for (std::size_t k = 0; k < 11; ++k) {
        EXPECT_EQ(f.colors[6 * k + 0], o.palette.frameNormal);
        EXPECT_EQ(f.colors[6 * k + 2], o.palette.frameBinormal);
        EXPECT_EQ(f.colors[6 * k + 4], o.palette.frameTangent);
        // The three axes are orthonormal directions from the same origin.
        const glm::vec3 n = f.points[6 * k + 1] - f.points[6 * k];
        const glm::vec3 b = f.points[6 * k + 3] - f.points[6 * k + 2];
        const glm::vec3 t = f.points[6 * k + 5] - f.points[6 * k + 4];
        EXPECT_EQ(f.points[6 * k], f.points[6 * k + 2]);
        EXPECT_NEAR(glm::dot(n, b), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(n, t), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(glm::cross(glm::normalize(t), glm::normalize(n)) - glm::normalize(b)), 0.0f,
                    1e-5f);  // B = T x N
    }
    EXPECT_EQ(d.list.lines[0].points.size(), 6u * 9u);
    EXPECT_TRUE(d.list.meshes.empty());
}

TEST(SceneDraw, FrameLengthScalesWithTheModel) {
    DrawOptions o;
    o.show = none();
    o.show.frames = true;
    const SceneDraw small = buildSceneDraw(model(1.0), BuildOptions{}, o);
    const SceneDraw large = buildSceneDraw(model(10.0), BuildOptions{}, o);
    const auto length = [](const SceneDraw& d) {
        const DrawLines& f = d.list.lines[1];
        return double(glm::length(f.points[1] - f.points[0]));
    };
    const Box3& box = small.list.bounds;
    EXPECT_NEAR(length(small), o.frameLength * glm::length(box.hi - box.lo), 1e-5);
    EXPECT_NEAR(length(large) / length(small), 10.0, 1e-4);
}

TEST(SceneDraw, HiddenObjectsAreLeftOut) {
    DrawOptions o;
    o.hidden = {1, 2, 99};
    const SceneDraw d = buildSceneDraw(model(), BuildOptions{}, o);
    EXPECT_TRUE(d.list.meshes.empty());
    EXPECT_TRUE(d.surfaces.empty());
    ASSERT_EQ(d.list.lines.size(), 2u);  // the profile and the grid; the axes are a gizmo
    EXPECT_EQ(d.list.lines[0].object, 0u);
    EXPECT_NEAR(d.list.bounds.hi.x, 0.0, 1e-9);  // the hidden surface and path do not count
}

TEST(SceneDraw, SelectionHighlightsTheObjectAndItsPoint) {
    DrawOptions o;
    o.show = none();
    o.show.curves = o.show.controls = true;
    o.selectedObject = 2;
    o.selectedPoint = 1;
    const SceneDraw d = buildSceneDraw(model(), BuildOptions{}, o);
    // Per curve: its strip and its control polygon; control points per curve
    // and one more item for the selected point.
    ASSERT_EQ(d.list.lines.size(), 4u);
    EXPECT_EQ(d.list.lines[0].colors.front(), o.palette.curve);
    EXPECT_EQ(d.list.lines[2].colors.front(), o.palette.highlight);
    EXPECT_EQ(d.list.lines[3].colors.front(), o.palette.highlight);
    EXPECT_EQ(d.list.lines[3].points.size(), 4u);
    ASSERT_EQ(d.list.points.size(), 3u);
    EXPECT_EQ(d.list.points[0].points.size(), 7u);
    EXPECT_EQ(d.list.points[0].colors.front(), o.palette.controlPoint);
    ASSERT_EQ(d.list.points[1].colors.size(), 4u);
    EXPECT_EQ(d.list.points[1].colors[1], o.palette.selectedPoint);
    EXPECT_EQ(d.list.points[1].colors[0], o.palette.highlight);
    const DrawPoints& chosen = d.list.points[2];
    ASSERT_EQ(chosen.points.size(), 1u);
    EXPECT_EQ(chosen.points[0], glm::vec3(1, 1, 0));
    EXPECT_GT(chosen.sizePixels, o.controlPointPixels);

    DrawOptions surface;
    surface.selectedObject = 1;
    const SceneDraw s = buildSceneDraw(model(), BuildOptions{}, surface);
    EXPECT_EQ(s.list.meshes[0].front, surface.palette.surfaceSelected);
}

TEST(SceneDraw, WireframeAndNormals) {
    DrawOptions o;
    o.show = none();
    o.show.wireframe = o.show.normals = true;
    const SceneDraw d = buildSceneDraw(model(), BuildOptions{}, o);
    ASSERT_EQ(d.list.meshes.size(), 1u);
    EXPECT_FALSE(d.list.meshes[0].filled);
    EXPECT_TRUE(d.list.meshes[0].wireframe);
    ASSERT_EQ(d.list.lines.size(), 1u);
    const Mesh& mesh = d.list.meshes[0].mesh;
    const DrawLines& normals = d.list.lines[0];
    EXPECT_EQ(normals.topology, DrawLines::Topology::Segments);
    EXPECT_GE(normals.points.size(), 2 * mesh.positions.size());
    // Each normal starts at a vertex and points away from the ball's centre.
    for (std::size_t k = 0; k + 1 < normals.points.size(); k += 2) {
        const glm::vec3 base = normals.points[k];
        EXPECT_GT(glm::dot(normals.points[k + 1] - base, base), 0.0f) << "normal " << k / 2;
    }
}

TEST(SceneDraw, StatsCountWhatTheListHolds) {
    DrawOptions o;
    o.show = none();
    o.show.surfaces = o.show.curves = true;
    const SceneDraw d = buildSceneDraw(model(), BuildOptions{}, o);
    const DrawListStats s = statsOf(d.list);
    EXPECT_EQ(s.meshes, 1u);
    EXPECT_EQ(s.triangles, d.list.meshes[0].mesh.triangleCount());
    EXPECT_EQ(s.lineItems, 2u);
    EXPECT_EQ(s.lineSegments, 8u + 10u);
    EXPECT_EQ(s.points, 0u);
}

TEST(SceneDraw, ParseShowLayers) {
    std::string error;
    const std::optional<ShowLayers> s = parseShowLayers("surfaces,frames,axes", error);
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->surfaces);
    EXPECT_TRUE(s->frames);
    EXPECT_TRUE(s->axes);
    EXPECT_FALSE(s->curves);
    EXPECT_FALSE(s->grid);
    EXPECT_FALSE(parseShowLayers("surfaces,bogus", error));
    EXPECT_NE(error.find("bogus"), std::string::npos);
    EXPECT_FALSE(parseShowLayers("", error));
}

}  // namespace
}  // namespace swept
