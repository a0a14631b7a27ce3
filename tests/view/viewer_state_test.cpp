#include "swept/view/viewer_state.h"
#include "swept/view/viewer_draw.h"

#include <gtest/gtest.h>

#include <fstream>

#include <glm/glm.hpp>

#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"
#include "test_support.h"

namespace swept {
namespace {

constexpr const char* kModel =
    "bez2 profile 8 4 [0.2 -1] [1 -0.5] [1 0.5] [0.3 1]  # a bowl\n"
    "srev vase 24 profile\n"
    "circ ring 16 0.2\n"
    "bez3 path 8 4 [0 0 0] [1 1 0] [2 1 1] [3 0 1]\n"
    "gcyl tube ring path\n";

struct Fixture {
    std::string path;
    LiveModel live;
    ViewerState state;
};

Fixture openModel(const char* text = kModel) {
    Fixture f;
    f.path = test::makeTempDir() + "/m.swp";
    std::ofstream(f.path, std::ios::binary) << text;
    std::string error;
    auto live = openLiveModel(f.path, error);
    EXPECT_TRUE(live) << error;
    f.live = std::move(*live);
    f.state = initialState(f.live.session.model(), {800, 600});
    return f;
}

InputEvent pointer(InputEvent::Type type, glm::dvec2 at, PointerButton button = PointerButton::Left) {
    InputEvent e;
    e.type = type;
    e.x = at.x;
    e.y = at.y;
    e.button = button;
    return e;
}

InputEvent key(ViewerKey k) {
    InputEvent e;
    e.type = InputEvent::Type::Key;
    e.key = k;
    return e;
}

glm::dvec2 screenOf(const ViewerState& s, const Point3& p) {
    return projectToScreen(s.camera, p, s.viewport.width, s.viewport.height).pixel;
}

TEST(ViewerState, DraggingAControlPointMovesItInOneUndoStep) {
    Fixture f = openModel();
    const Point3 p = f.live.session.model().objects[3].points[2];
    const glm::dvec2 from = screenOf(f.state, p);
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerDown, from));
    EXPECT_EQ(f.state.gesture, ViewerState::Gesture::DragPoint);
    ASSERT_TRUE(f.state.selected);
    EXPECT_EQ(*f.state.selected, (PointRef{3, 2}));
    for (int k = 1; k <= 12; ++k) {
        const Effects fx =
            applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerMove, from + glm::dvec2{5.0 * k, 2.0 * k}));
        EXPECT_TRUE(fx.geometryChanged);
        EXPECT_FALSE(drawOptionsOf(f.state).checkMeshes);  // mesh checks wait for the end of the drag
    }
    const Effects up = applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerUp, from + glm::dvec2{60, 24}));
    EXPECT_TRUE(up.geometryChanged);  // one more rebuild, checked
    EXPECT_TRUE(drawOptionsOf(f.state).checkMeshes);
    const Point3 q = f.live.session.model().objects[3].points[2];
    EXPECT_NEAR(glm::length(screenOf(f.state, q) - (from + glm::dvec2{60, 24})), 0.0, 1e-6);
    EXPECT_EQ(f.live.session.undoCount(), 1u);
    EXPECT_TRUE(f.live.session.dirty());
    applyEvent(f.state, f.live, key(ViewerKey::Undo));
    EXPECT_EQ(f.live.session.model().objects[3].points[2], p);
    applyEvent(f.state, f.live, key(ViewerKey::Redo));
    EXPECT_EQ(f.live.session.model().objects[3].points[2], q);
}

TEST(ViewerState, DraggingAProfilePointKeepsItPlanarAndSaves) {
    Fixture f = openModel();
    const Point3 p = f.live.session.model().objects[0].points[1];
    const glm::dvec2 from = screenOf(f.state, p);
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerDown, from));
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerMove, from + glm::dvec2{30, -10}));
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerUp, from + glm::dvec2{30, -10}));
    const Point3 q = f.live.session.model().objects[0].points[1];
    EXPECT_EQ(q.z, 0.0);
    EXPECT_NE(q, p);
    const Effects fx = applyEvent(f.state, f.live, key(ViewerKey::Save));
    EXPECT_EQ(fx.message, "saved " + f.path);
    EXPECT_FALSE(f.live.session.dirty());
    ParseResult reread = parseSwp(*test::readFile(f.path), f.path);
    ASSERT_TRUE(reread.model);
    EXPECT_EQ(reread.model->objects[0].points[1], q);
}

TEST(ViewerState, LeftDragOffThePointsOrbitsAndRightDragPans) {
    Fixture f = openModel();
    const OrbitCamera before = f.state.camera;
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerDown, {5, 5}));
    EXPECT_EQ(f.state.gesture, ViewerState::Gesture::Orbit);
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerMove, {55, 5}));
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerUp, {55, 5}));
    EXPECT_NEAR(f.state.camera.azimuthDeg, before.azimuthDeg - 50 * kOrbitDegreesPerPixel, 1e-9);
    EXPECT_EQ(f.live.session.undoCount(), 0u);

    const Point3 target = f.state.camera.target;
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerDown, {5, 5}, PointerButton::Right));
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerMove, {25, 5}, PointerButton::Right));
    EXPECT_GT(glm::length(f.state.camera.target - target), 0.0);
    // The target moves opposite the camera's right: the scene follows the pointer.
    EXPECT_LT(glm::dot(f.state.camera.target - target, f.state.camera.right()), 0.0);
}

TEST(ViewerState, KeysToggleTheCoursesModes) {
    Fixture f = openModel();
    DisplayOptions& d = f.state.display;
    EXPECT_TRUE(d.surfaces);
    applyEvent(f.state, f.live, key(ViewerKey::SurfaceMode));
    EXPECT_EQ(d.surfaceMode, SurfaceMode::WireframeNormals);
    EXPECT_TRUE(d.wireframe && d.normals && d.surfaces);
    applyEvent(f.state, f.live, key(ViewerKey::SurfaceMode));
    EXPECT_EQ(d.surfaceMode, SurfaceMode::None);
    EXPECT_FALSE(d.surfaces || d.wireframe || d.normals);
    applyEvent(f.state, f.live, key(ViewerKey::SurfaceMode));
    EXPECT_EQ(d.surfaceMode, SurfaceMode::Smooth);
    EXPECT_TRUE(d.surfaces);
    EXPECT_FALSE(d.wireframe || d.normals);

    applyEvent(f.state, f.live, key(ViewerKey::Curves));
    EXPECT_FALSE(d.curves);
    applyEvent(f.state, f.live, key(ViewerKey::Curves));
    EXPECT_TRUE(d.curves && d.frames);
    applyEvent(f.state, f.live, key(ViewerKey::Controls));
    EXPECT_FALSE(d.controls);
    // Without control points shown, a click on one orbits instead of grabbing it.
    const glm::dvec2 at = screenOf(f.state, f.live.session.model().objects[3].points[0]);
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerDown, at));
    EXPECT_EQ(f.state.gesture, ViewerState::Gesture::Orbit);
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerUp, at));

    // Space brings back the home view.
    const OrbitCamera home = initialState(f.live.session.model(), f.state.viewport).camera;
    orbit(f.state.camera, 77, 12);
    zoom(f.state.camera, 3);
    applyEvent(f.state, f.live, key(ViewerKey::ResetView));
    EXPECT_NEAR(glm::length(f.state.camera.eye() - home.eye()), 0.0, 1e-12);
}

TEST(ViewerState, FrameSelectionLooksAtTheSelectedObject) {
    Fixture f = openModel();
    InputEvent pick = pointer(InputEvent::Type::Pick, screenOf(f.state, f.live.session.model().objects[3].points[3]));
    applyEvent(f.state, f.live, pick);
    ASSERT_TRUE(f.state.selected);
    EXPECT_EQ(f.state.selected->object, 3u);
    applyEvent(f.state, f.live, key(ViewerKey::FrameSelection));
    EXPECT_NEAR(glm::length(f.state.camera.target - Point3{1.5, 0.5, 0.5}), 0.0, 1e-12);
    // Every control point of the selection is in view.
    for (const Point3& p : f.live.session.model().objects[3].points) {
        const glm::dvec2 s = screenOf(f.state, p);
        EXPECT_TRUE(s.x >= 0 && s.x <= 800 && s.y >= 0 && s.y <= 600);
    }
    // A pick on nothing clears the selection.
    applyEvent(f.state, f.live, pointer(InputEvent::Type::Pick, {-100, -100}));
    EXPECT_FALSE(f.state.selected);
}

TEST(ViewerState, ModelBoundsHoldEverySurface) {
    Fixture f = openModel();
    const SwpModel& m = f.live.session.model();
    const Box3 box = modelBounds(m);
    for (std::size_t i : {std::size_t(1), std::size_t(4)}) {
        const SurfaceMesh<double> s = buildSurface<double>(m, i, BuildOptions{});
        ASSERT_FALSE(s.mesh.positions.empty());
        for (const glm::dvec3& p : s.mesh.positions)
            for (int k = 0; k < 3; ++k) {
                EXPECT_GE(p[k], box.lo[k] - 1e-9);
                EXPECT_LE(p[k], box.hi[k] + 1e-9);
            }
    }
}

TEST(ViewerState, StepsOverrideAndPlay) {
    Fixture f = openModel();
    f.state.stepsOverride[1] = 5;
    const SwpModel shown = displayModel(f.live.session.model(), f.state);
    EXPECT_EQ(shown.objects[1].steps, 5u);
    EXPECT_EQ(shown.objects[0].steps, 8u);
    f.state.frames = FrameMode::Frenet;
    EXPECT_EQ(displayBuildOptions(f.state).frames, FrameMode::Frenet);

    f.state.t = 0.9;
    advanceTime(f.state, 1.0);
    EXPECT_EQ(f.state.t, 0.9);  // not playing
    applyEvent(f.state, f.live, key(ViewerKey::Play));
    advanceTime(f.state, 0.5 * kPlaySeconds);
    EXPECT_NEAR(f.state.t, 0.4, 1e-12);  // wrapped
}

TEST(ViewerState, SelectingAPointChoosesItsPiece) {
    Fixture f = openModel("bez2 a 4 7 [0 0] [1 0] [2 0] [3 0] [4 0] [5 0] [6 0]\n");
    f.state = initialState(f.live.session.model(), {800, 600});
    applyEvent(f.state, f.live, pointer(InputEvent::Type::Pick, screenOf(f.state, {5, 0, 0})));
    ASSERT_TRUE(f.state.selected);
    EXPECT_EQ(f.state.selected->point, 5u);
    EXPECT_EQ(f.state.piece, 1u);
    applyEvent(f.state, f.live, pointer(InputEvent::Type::Pick, screenOf(f.state, {3, 0, 0})));
    EXPECT_EQ(f.state.piece, 0u);
}

TEST(ViewerState, ScriptEffects) {
    Fixture f = openModel();
    InputEvent e;
    e.type = InputEvent::Type::Screenshot;
    e.path = "a.png";
    EXPECT_EQ(applyEvent(f.state, f.live, e).screenshot, "a.png");
    e.type = InputEvent::Type::Frames;
    e.count = 4;
    EXPECT_EQ(applyEvent(f.state, f.live, e).frames, 4);
    e.type = InputEvent::Type::Quit;
    EXPECT_TRUE(applyEvent(f.state, f.live, e).quit);
    e.type = InputEvent::Type::Zoom;
    e.amount = 2.0;
    const double d = f.state.camera.distance;
    applyEvent(f.state, f.live, e);
    EXPECT_NEAR(f.state.camera.distance, d / 2, 1e-12);
}

}  // namespace
}  // namespace swept
