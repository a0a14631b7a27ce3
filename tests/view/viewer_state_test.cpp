#include "swept/view/viewer_state.h"
#include "swept/view/viewer_draw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <glm/glm.hpp>

#include "swept/math/number_text.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"
#include "test_support.h"
#include "viewer_fixture.h"

namespace swept {
namespace {

constexpr const char* kModel =
    "bez2 profile 8 4 [0.2 -1] [1 -0.5] [1 0.5] [0.3 1]  # a bowl\n"
    "srev vase 24 profile\n"
    "circ ring 16 0.2\n"
    "bez3 path 8 4 [0 0 0] [1 1 0] [2 1 1] [3 0 1]\n"
    "gcyl tube ring path\n";

using Fixture = test::ViewerFixture;

Fixture openModel(const char* text = kModel) { return test::openViewerModel(text); }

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

TEST(ViewerState, FrontSideAndTopKeysLookAlongTheAxesAndFrameTheModel) {
    struct View {
        ViewerKey key;
        Vec3 forward, right, up;
    };
    const View views[] = {
        {ViewerKey::ViewFront, {0, 0, -1}, {1, 0, 0}, {0, 1, 0}},  // from +z: x right, y up
        {ViewerKey::ViewSide, {-1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  // from +x: -z right, y up
        {ViewerKey::ViewTop, {0, -1, 0}, {1, 0, 0}, {0, 0, -1}},   // from +y: x right, -z up
    };
    for (const View& v : views) {
        Fixture f = openModel();
        orbit(f.state.camera, 77, -33);
        zoom(f.state.camera, 5);
        EXPECT_FALSE(applyEvent(f.state, f.live, key(v.key)).geometryChanged);
        const OrbitCamera& c = f.state.camera;
        EXPECT_LE(glm::length(c.forward() - v.forward), 1e-15);
        EXPECT_LE(glm::length(c.right() - v.right), 1e-15);
        EXPECT_LE(glm::length(c.up() - v.up), 1e-15);
        // The whole model in the picture, its box's centre at the centre.
        const Box3 box = modelBounds(f.live.session.model());
        EXPECT_LE(glm::length(c.target - 0.5 * (box.lo + box.hi)), 1e-12);
        for (const SwpObject& o : f.live.session.model().objects)
            for (const Point3& p : o.points) {
                const glm::dvec2 at = screenOf(f.state, p);
                EXPECT_GT(at.x, 0.0);
                EXPECT_LT(at.x, 800.0);
                EXPECT_GT(at.y, 0.0);
                EXPECT_LT(at.y, 600.0);
            }
        EXPECT_FALSE(f.live.session.dirty());
    }
}

InputEvent answer(QuitAnswer a) {
    InputEvent e;
    e.type = InputEvent::Type::Answer;
    e.answer = a;
    return e;
}

/// Drags point `ref` by `by` pixels in 8 motions (Control held when `ctrl`).
void dragBy(Fixture& f, PointRef ref, glm::dvec2 by, bool ctrl = false) {
    const glm::dvec2 from = screenOf(f.state, f.live.session.model().objects[ref.object].points[ref.point]);
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerDown, from));
    ASSERT_EQ(f.state.gesture, ViewerState::Gesture::DragPoint);
    for (int k = 1; k <= 8; ++k) {
        InputEvent move = pointer(InputEvent::Type::PointerMove, from + by * (k / 8.0));
        move.ctrl = ctrl;
        applyEvent(f.state, f.live, move);
    }
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerUp, from + by));
}

TEST(ViewerState, CombAndTangentKeysToggleTheOverlays) {
    Fixture f = openModel();
    const std::size_t plain = viewerSceneDraw(f.live.session.model(), f.state).list.lines.size();
    EXPECT_TRUE(applyEvent(f.state, f.live, key(ViewerKey::Comb)).geometryChanged);
    EXPECT_TRUE(f.state.display.comb);
    const std::size_t combed = viewerSceneDraw(f.live.session.model(), f.state).list.lines.size();
    EXPECT_GT(combed, plain);
    applyEvent(f.state, f.live, key(ViewerKey::Tangents));
    EXPECT_TRUE(f.state.display.tangents);
    EXPECT_GT(viewerSceneDraw(f.live.session.model(), f.state).list.lines.size(), combed);
    applyEvent(f.state, f.live, key(ViewerKey::Comb));
    applyEvent(f.state, f.live, key(ViewerKey::Tangents));
    EXPECT_EQ(viewerSceneDraw(f.live.session.model(), f.state).list.lines.size(), plain);
}

TEST(ViewerState, OrthographicProjectsAlongTheViewAndDragsFollowThePointer) {
    Fixture f = openModel();
    const OrbitCamera before = f.state.camera;
    EXPECT_EQ(applyEvent(f.state, f.live, key(ViewerKey::Orthographic)).message, "orthographic");
    const OrbitCamera& c = f.state.camera;
    ASSERT_TRUE(c.orthographic);
    EXPECT_EQ(c.target, before.target);
    EXPECT_EQ(c.distance, before.distance);
    // Parallel projection: moving a point along the view does not move its
    // pixel; one pixel is 2 h / height of the view plane, h = d tan(fovy/2).
    const Point3 p = f.live.session.model().objects[3].points[2];
    const glm::dvec2 at = screenOf(f.state, p);
    EXPECT_LE(glm::length(screenOf(f.state, p + 3.0 * c.forward()) - at), 1e-9);
    const double perPixel = 2.0 * c.distance * std::tan(0.5 * glm::radians(c.fovyDeg)) / 600.0;
    EXPECT_NEAR(screenOf(f.state, p + 10.0 * perPixel * c.right()).x - at.x, 10.0, 1e-9);
    // The ray through a pixel runs along the view and through the point there.
    const Ray r = rayThroughPixel(c, at.x, at.y, 800, 600);
    EXPECT_LE(glm::length(r.direction - c.forward()), 1e-15);
    const Vec3 off = p - r.origin;
    EXPECT_LE(glm::length(off - glm::dot(off, r.direction) * r.direction), 1e-12);
    // A drag moves a 3D point in the view plane by the pointer's motion.
    dragBy(f, {3, 2}, {40, -24});
    const Vec3 moved = f.live.session.model().objects[3].points[2] - p;
    const double bound = kDragPrecision * f.live.session.modelSize() * 4.0;
    EXPECT_NEAR(glm::dot(moved, c.right()), 40.0 * perPixel, bound);
    EXPECT_NEAR(glm::dot(moved, c.up()), 24.0 * perPixel, bound);
    EXPECT_NEAR(glm::dot(moved, c.forward()), 0.0, bound);
    EXPECT_EQ(applyEvent(f.state, f.live, key(ViewerKey::Orthographic)).message, "perspective");
    EXPECT_FALSE(f.state.camera.orthographic);
}

TEST(ViewerState, TheCanvas2DShowsTheXyPlaneFlatPansAndGoesBack) {
    Fixture f = openModel();
    orbit(f.state.camera, 40, 15);
    const OrbitCamera before = f.state.camera;
    EXPECT_TRUE(applyEvent(f.state, f.live, key(ViewerKey::Canvas2D)).geometryChanged);  // its own grid
    ASSERT_TRUE(f.state.canvas2D);
    const OrbitCamera c2 = f.state.camera;
    EXPECT_TRUE(c2.orthographic);
    EXPECT_LE(glm::length(c2.forward() - Vec3{0, 0, -1}), 1e-15);
    EXPECT_LE(glm::length(c2.up() - Vec3{0, 1, 0}), 1e-15);
    EXPECT_FALSE(drawOptionsOf(f.state).show.grid);  // no ground grid
    // The profile's points keep their x and y on screen, whatever z.
    const Point3 q = f.live.session.model().objects[0].points[1];
    EXPECT_LE(glm::length(screenOf(f.state, q + Vec3{0, 0, 5}) - screenOf(f.state, q)), 1e-9);
    // The camera never turns: orbits are refused, a left drag off the points pans.
    EXPECT_NE(applyEvent(f.state, f.live,
                         [] {
                             InputEvent e;
                             e.type = InputEvent::Type::Orbit;
                             e.x = 30;
                             return e;
                         }())
                  .message.find("does not turn"),
              std::string::npos);
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerDown, {5, 5}));
    EXPECT_EQ(f.state.gesture, ViewerState::Gesture::Pan);
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerMove, {45, 5}));
    applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerUp, {45, 5}));
    EXPECT_EQ(f.state.camera.azimuthDeg, c2.azimuthDeg);
    EXPECT_EQ(f.state.camera.elevationDeg, c2.elevationDeg);
    EXPECT_LT(f.state.camera.target.x, c2.target.x);  // dragged right: the scene follows
    EXPECT_FALSE(applyEvent(f.state, f.live, key(ViewerKey::Orthographic)).geometryChanged);
    EXPECT_TRUE(f.state.camera.orthographic);  // the canvas stays orthographic
    // A Ctrl drag of a profile point lands on the canvas grid.
    dragBy(f, {0, 1}, {23, -31}, true);
    const Point3 snapped = f.live.session.model().objects[0].points[1];
    EXPECT_NE(snapped, q);
    EXPECT_EQ(snapped.x, shortestWithin(std::round(snapped.x / f.state.snapStep) * f.state.snapStep, 1e-12));
    EXPECT_EQ(snapped.y, shortestWithin(std::round(snapped.y / f.state.snapStep) * f.state.snapStep, 1e-12));
    EXPECT_EQ(snapped.z, 0.0);
    // 2 again: back to the camera before it.
    applyEvent(f.state, f.live, key(ViewerKey::Canvas2D));
    EXPECT_FALSE(f.state.canvas2D);
    EXPECT_EQ(f.state.camera.azimuthDeg, before.azimuthDeg);
    EXPECT_EQ(f.state.camera.elevationDeg, before.elevationDeg);
    EXPECT_EQ(f.state.camera.target, before.target);
    EXPECT_FALSE(f.state.camera.orthographic);
    // A view key leaves the canvas for that view, perspective as before.
    applyEvent(f.state, f.live, key(ViewerKey::Canvas2D));
    applyEvent(f.state, f.live, key(ViewerKey::ViewSide));
    EXPECT_FALSE(f.state.canvas2D);
    EXPECT_FALSE(f.state.camera.orthographic);
    EXPECT_LE(glm::length(f.state.camera.forward() - Vec3{-1, 0, 0}), 1e-15);
}

TEST(ViewerInPlace, AProfileIsPickedAndDraggedWhereItIsDrawn) {
    // A revolution about z stands its profile in the xz-plane, and a gcyl's
    // section lies in the path's first frame: each point is picked where it
    // is drawn, and a drag from the drawn point to the drawn place of
    // P + (0.1, 0.2) moves P by exactly that (to rounding).
    Fixture f = openModel(
        "bez2 profile 8 4 [0.2 -1] [1 -0.5] [1 0.5] [0.3 1]\n"
        "srev vase 24 profile axis=z\n"
        "bez2 ring 8 4 [0.3 0] [0.3 0.3] [-0.3 0.3] [-0.3 0]\n"
        "bez3 path 8 4 [2 0 0] [3 1 0] [4 1 1] [5 0 1]\n"
        "gcyl tube ring path\n");
    const std::vector<std::optional<ProfilePlacement>> placements = viewerPlacements(f.live.session.model(), f.state);
    ASSERT_EQ(placements.size(), 5u);
    ASSERT_TRUE(placements[0] && placements[2]);
    EXPECT_FALSE(placements[3]);  // a path is drawn where it is
    for (const std::size_t object : {std::size_t(0), std::size_t(2)}) {
        SCOPED_TRACE(object);
        const std::size_t point = object == 0 ? 2 : 1;
        const Point3 p = f.live.session.model().objects[object].points[point];
        const ProfilePlacement& place = *placements[object];
        if (object == 0) {
            EXPECT_LE(glm::length(placeProfilePoint(place, p) - Point3(p.x, 0.0, p.y)), 1e-12);
        }
        const glm::dvec2 from = screenOf(f.state, placeProfilePoint(place, p));
        const Point3 target = p + Vec3(0.1, 0.2, 0.0);
        const glm::dvec2 to = screenOf(f.state, placeProfilePoint(place, target));
        applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerDown, from));
        ASSERT_EQ(f.state.gesture, ViewerState::Gesture::DragPoint);
        EXPECT_EQ(*f.state.selected, (PointRef{object, point}));
        applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerMove, to));
        applyEvent(f.state, f.live, pointer(InputEvent::Type::PointerUp, to));
        const Point3 q = f.live.session.model().objects[object].points[point];
        EXPECT_EQ(q.z, 0.0);
        EXPECT_LE(glm::length(q - target), 1e-9) << q.x << " " << q.y;
    }
    // On the 2D canvas every curve is where it is.
    applyEvent(f.state, f.live, key(ViewerKey::Canvas2D));
    for (const auto& placement : viewerPlacements(f.live.session.model(), f.state)) EXPECT_FALSE(placement);
}

TEST(ViewerInPlace, OverlaysOfAProfileAreDrawnWithIt) {
    // The de Casteljau construction of the profile of a revolution about z
    // lies in the xz-plane, as the profile does: every point has y = 0.
    Fixture f = openModel(
        "bez2 profile 8 4 [0.2 -1] [1 -0.5] [1 0.5] [0.3 1]\n"
        "srev vase 24 profile axis=z\n");
    f.state.selected = PointRef{0, 1};
    applyEvent(f.state, f.live, key(ViewerKey::DeCasteljau));
    ASSERT_TRUE(f.state.deCasteljau);
    const SceneDraw draw = viewerSceneDraw(f.live.session.model(), f.state);
    std::size_t seen = 0;
    for (const DrawPoints& points : draw.list.points)
        if (points.object == 0)
            for (const glm::vec3& p : points.points) {
                EXPECT_EQ(p.y, 0.0f);
                ++seen;
            }
    EXPECT_GE(seen, 10u);  // 4 + 3 + 2 + 1 points of the construction, and the control points
    for (const CanvasLabel& label : canvasLabels(f.live.session.model(), f.state)) EXPECT_EQ(label.at.y, 0.0);
}

TEST(ViewerQuit, EscWithUnsavedEditsAsksAndCancelKeepsThem) {
    Fixture f = openModel();
    EXPECT_TRUE(applyEvent(f.state, f.live, key(ViewerKey::Quit)).quit);  // nothing to lose: quits at once
    dragBy(f, {3, 2}, {30, 10});
    ASSERT_TRUE(f.live.session.dirty());
    const Point3 edited = f.live.session.model().objects[3].points[2];
    const Effects asked = applyEvent(f.state, f.live, key(ViewerKey::Quit));
    EXPECT_FALSE(asked.quit);
    EXPECT_TRUE(f.state.confirmingQuit);
    EXPECT_EQ(test::readFile(f.path).value_or(""), kModel);
    const Effects cancelled = applyEvent(f.state, f.live, answer(QuitAnswer::Cancel));
    EXPECT_FALSE(cancelled.quit);
    EXPECT_FALSE(f.state.confirmingQuit);
    EXPECT_TRUE(f.live.session.dirty());
    EXPECT_EQ(f.live.session.model().objects[3].points[2], edited);
    EXPECT_EQ(test::readFile(f.path).value_or(""), kModel);
    // A second Esc while asking cancels too.
    applyEvent(f.state, f.live, key(ViewerKey::Quit));
    EXPECT_FALSE(applyEvent(f.state, f.live, key(ViewerKey::Quit)).quit);
    EXPECT_FALSE(f.state.confirmingQuit);
    EXPECT_TRUE(f.live.session.dirty());
}

TEST(ViewerQuit, DiscardQuitsAndLeavesTheFile) {
    Fixture f = openModel();
    dragBy(f, {3, 2}, {30, 10});
    EXPECT_FALSE(applyEvent(f.state, f.live, answer(QuitAnswer::Discard)).quit);  // nothing was asked
    applyEvent(f.state, f.live, key(ViewerKey::Quit));
    EXPECT_TRUE(applyEvent(f.state, f.live, answer(QuitAnswer::Discard)).quit);
    EXPECT_EQ(test::readFile(f.path).value_or(""), kModel);
}

TEST(ViewerQuit, SaveWritesThenQuits) {
    Fixture f = openModel();
    dragBy(f, {3, 2}, {30, 10});
    const std::string text = f.live.session.text();
    ASSERT_NE(text, kModel);
    applyEvent(f.state, f.live, key(ViewerKey::Quit));
    EXPECT_EQ(test::readFile(f.path).value_or(""), kModel);
    EXPECT_TRUE(applyEvent(f.state, f.live, answer(QuitAnswer::Save)).quit);
    EXPECT_EQ(test::readFile(f.path).value_or(""), text);
    EXPECT_FALSE(f.live.session.dirty());
}

TEST(ViewerQuit, AFailedSaveKeepsAsking) {
    Fixture f = openModel();
    dragBy(f, {3, 2}, {30, 10});
    applyEvent(f.state, f.live, key(ViewerKey::Quit));
    f.live.session = EditSession(f.path + "/not-a-folder/m.swp", f.live.session.model());
    f.live.session.movePoint({3, 1}, Point3{9, 9, 9});
    const Effects fx = applyEvent(f.state, f.live, answer(QuitAnswer::Save));
    EXPECT_FALSE(fx.quit);
    EXPECT_TRUE(f.state.confirmingQuit);
    EXPECT_EQ(fx.message.rfind("cannot save", 0), 0u) << fx.message;
}

TEST(ViewerTitle, NamesTheFileAndMarksEdits) {
    EXPECT_EQ(windowTitle("examples/vase.swp", false), "vase.swp (examples) - swept view");
    EXPECT_EQ(windowTitle("examples/vase.swp", true), "vase.swp* (examples) - swept view");
    EXPECT_EQ(windowTitle("vase.swp", true), "vase.swp* - swept view");
    EXPECT_EQ(windowTitle("/vase.swp", false), "vase.swp (/) - swept view");
}

InputEvent setCoordinate(int axis, double v) {
    InputEvent e;
    e.type = InputEvent::Type::SetCoordinate;
    e.count = axis;
    e.amount = v;
    return e;
}

TEST(ViewerCoordinates, TypedNumbersLandExactlyAndSaveAsTyped) {
    Fixture f = openModel();
    EXPECT_FALSE(applyEvent(f.state, f.live, setCoordinate(0, 0.1)).geometryChanged);  // nothing selected
    f.state.selected = PointRef{3, 1};
    applyEvent(f.state, f.live, setCoordinate(0, 0.1));
    applyEvent(f.state, f.live, setCoordinate(2, -2.675));
    const Point3 p = f.live.session.model().objects[3].points[1];
    EXPECT_EQ(p.x, 0.1);  // the double 0.1, bit for bit
    EXPECT_EQ(p.y, 1.0);
    EXPECT_EQ(p.z, -2.675);
    EXPECT_EQ(f.live.session.undoCount(), 2u);
    ASSERT_TRUE(saveLive(f.live).ok);
    const std::string saved = test::readFile(f.path).value_or("");
    EXPECT_NE(saved.find("[0 0 0] [0.1 1 -2.675] [2 1 1]"), std::string::npos) << saved;
    // A profile point has no z to type.
    f.state.selected = PointRef{0, 1};
    EXPECT_FALSE(applyEvent(f.state, f.live, setCoordinate(2, 0.5)).geometryChanged);
    EXPECT_EQ(f.live.session.model().objects[0].points[1].z, 0.0);
}

/// The significant digits of a number's text ("-0.035" has 2).
int significantDigits(const std::string& text) {
    const std::string mantissa = text.substr(0, text.find_first_of("eE"));
    std::string digits;
    for (const char c : mantissa)
        if (c >= '0' && c <= '9') digits += c;
    const std::size_t first = digits.find_first_not_of('0');
    if (first == std::string::npos) return 1;
    const std::size_t last = digits.find_last_not_of('0');
    return int(last - first + 1);
}

/// The numbers of control point `i` of object `object` as a text writes them.
std::vector<std::string> numbersOfPoint(const std::string& text, std::size_t object, std::size_t i) {
    ParseResult r = parseSwp(text, "m.swp");
    EXPECT_TRUE(r.model);
    std::vector<std::string> out;
    if (!r.model) return out;
    const PointSpan& span = r.model->objects[object].pointText[i];
    for (int k = 0; k < span.dims; ++k)
        out.push_back(text.substr(span.coords[std::size_t(k)].offset, span.coords[std::size_t(k)].length));
    return out;
}

TEST(ViewerCoordinates, DragsSaveTheShortestNumbersWithinTheBound) {
    // Random drags (fixed seed): the model holds what the file says, each
    // coordinate within 1e-9 of the model's size of where the pointer put
    // it, in at most 11 significant digits (the size is about 3.3 here).
    test::Rng rng(20261217);
    for (int round = 0; round < 20; ++round) {
        Fixture f = openModel();
        const double bound = kDragPrecision * f.live.session.modelSize();
        const PointRef ref{3, std::size_t(rng.integer(0, 3))};
        const Point3 start = f.live.session.model().objects[3].points[ref.point];
        const glm::dvec2 from = screenOf(f.state, start);
        const glm::dvec2 by{rng.uniform(-80, 80), rng.uniform(-80, 80)};
        const glm::dvec2 to = from + by;
        dragBy(f, ref, by);
        const Point3 exact = *dragPoint(f.state.camera, start, from, to, f.state.viewport, false);
        const Point3 got = f.live.session.model().objects[3].points[ref.point];
        ASSERT_TRUE(saveLive(f.live).ok);
        const std::string saved = test::readFile(f.path).value_or("");
        const std::vector<std::string> numbers = numbersOfPoint(saved, 3, ref.point);
        ASSERT_EQ(numbers.size(), 3u);
        for (int k = 0; k < 3; ++k) {
            EXPECT_LE(std::abs(got[k] - exact[k]), bound);
            EXPECT_EQ(*readDecimal(numbers[std::size_t(k)]), got[k]);  // the file says what the model holds
            EXPECT_LE(significantDigits(numbers[std::size_t(k)]), 11) << numbers[std::size_t(k)];
            // No shorter number would do: one digit fewer leaves the bound.
            const int n = significantDigits(numbers[std::size_t(k)]);
            if (n > 1) {
                char buf[40];
                std::snprintf(buf, sizeof buf, "%.*e", n - 2, exact[k]);
                EXPECT_GT(std::abs(std::strtod(buf, nullptr) - exact[k]), bound) << numbers[std::size_t(k)];
            }
        }
    }
}

TEST(ViewerCoordinates, ControlDragSnapsToTheGridAndSavesGridNumbers) {
    Fixture f = openModel();
    EXPECT_EQ(f.state.snapStep, 0.2);  // the model is 4.2 wide: a twentieth is 0.21
    f.state.snapStep = 0.1;
    dragBy(f, {3, 2}, {37, -23}, true);
    const Point3 p = f.live.session.model().objects[3].points[2];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k] / 0.1, std::round(p[k] / 0.1), 1e-9) << p[k];
    ASSERT_TRUE(saveLive(f.live).ok);
    for (const std::string& n : numbersOfPoint(test::readFile(f.path).value_or(""), 3, 2))
        EXPECT_LE(significantDigits(n), 2) << n;  // "0.3", "-1.2", never "0.30000000000000004"
}

TEST(ShortestWithin, FewestDigitsInTheInterval) {
    EXPECT_EQ(shortestWithin(0.30000000000000004, 1e-12), 0.3);
    EXPECT_EQ(shortestWithin(1.23456789, 1e-3), 1.235);
    EXPECT_EQ(shortestWithin(1.23456789, 0.0), 1.23456789);
    EXPECT_EQ(shortestWithin(-0.00123456, 1e-5), -0.00123);
    EXPECT_EQ(shortestWithin(1e-12, 1e-9), 0.0);
    EXPECT_EQ(shortestWithin(123456.7, 0.5), 123457.0);
    test::Rng rng(7);
    for (int i = 0; i < 1000; ++i) {
        const double v = rng.uniform(-10, 10) * std::pow(10.0, rng.integer(-5, 5));
        const double tol = std::pow(10.0, rng.uniform(-15, 0)) * std::abs(v);
        EXPECT_LE(std::abs(shortestWithin(v, tol) - v), tol);
    }
}

}  // namespace
}  // namespace swept
