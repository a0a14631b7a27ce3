#include "swept/view/control_handles.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "swept/curve/hermite.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"
#include "swept/view/pick.h"
#include "swept/view/viewer_state.h"
#include "test_support.h"

namespace swept {
namespace {

using test::Rng;

SwpModel parse(const char* text) {
    ParseResult r = parseSwp(text, "h.swp");
    EXPECT_TRUE(r.model) << (r.errors.empty() ? "" : r.errors[0].message);
    return r.model.value_or(SwpModel{});
}

TEST(ControlHandles, PointsAreThemselvesAndTangentsAreBezierHandles) {
    const SwpModel m = parse("hermite3 h 8 4 [0 0 0] [3 0 0] [2 1 0] [0 3 0]\nbez2 b 4 4 [0 0] [1 0] [1 1] [0 1]\n");
    const SwpObject& h = m.objects[0];
    EXPECT_FALSE(isTangentItem(h, 0));
    EXPECT_TRUE(isTangentItem(h, 1));
    EXPECT_FALSE(isTangentItem(m.objects[1], 1));
    EXPECT_EQ(handleOf(h, 0), (Point3{0, 0, 0}));
    EXPECT_EQ(handleOf(h, 1), (Point3{1, 0, 0}));  // P0 + m0/3
    EXPECT_EQ(handleOf(h, 3), (Point3{2, 2, 0}));  // P1 + m1/3
    EXPECT_EQ(handlesOf(m.objects[1]), m.objects[1].points);
    // The handle of a tangent is the inner Bézier point of the piece leaving
    // its point: b1 of the first piece.
    const BezierChain chain = chainOfObject(h);
    EXPECT_NEAR(glm::length(chain.pieces[0].cp[1] - handleOf(h, 1)), 0.0, 1e-15);
}

TEST(ControlHandles, ItemFromHandleInvertsHandleOf) {
    Rng rng(61);
    SwpObject h;
    h.kind = ObjectKind::Hermite3;
    for (int i = 0; i < 8; ++i) h.points.push_back(rng.point(-5, 5));
    for (std::size_t i = 0; i < h.points.size(); ++i) {
        EXPECT_LE(maxAbs(itemFromHandle(h, i, handleOf(h, i)) - h.points[i]), 1e-14);
        const Point3 moved = rng.point(-5, 5);
        SwpObject edited = h;
        edited.points[i] = itemFromHandle(h, i, moved);
        EXPECT_LE(maxAbs(handleOf(edited, i) - moved), 1e-14);
    }
}

TEST(ControlHandles, PickingFindsATangentAtItsHandle) {
    const SwpModel m = parse("hermite3 h 8 4 [0 0 0] [3 0 0] [2 1 0] [0 3 0]\n");
    OrbitCamera c;
    c.distance = 10.0;
    const Viewport view{640.0, 480.0};
    const ScreenPoint s = projectToScreen(c, handleOf(m.objects[0], 1), view.width, view.height);
    const auto pick = pickControlPoint(m, c, s.pixel, view, 6.0);
    ASSERT_TRUE(pick);
    EXPECT_EQ(pick->ref, (PointRef{0, 1}));
    // Nothing at the tangent's raw value (3, 0, 0), which is no place.
    const ScreenPoint raw = projectToScreen(c, {3, 0, 0}, view.width, view.height);
    EXPECT_FALSE(pickControlPoint(m, c, raw.pixel, view, 6.0));
}

TEST(ControlHandles, DraggingAHandleTurnsTheTangentAndKeepsThePoint) {
    const char* text = "hermite2 h 8 4 [0 0] [3 0] [2 1] [0 3]\n";
    OpenResult opened = openSession("h.swp", text);
    ASSERT_TRUE(opened.session);
    LiveModel live;
    live.session = std::move(*opened.session);
    ViewerState state = initialState(live.session.model(), {640.0, 480.0});
    state.display.controls = true;
    const Point3 handle = handleOf(live.session.model().objects[0], 1);
    const glm::dvec2 from = projectToScreen(state.camera, handle, 640.0, 480.0).pixel;
    const glm::dvec2 to = from + glm::dvec2{0.0, -40.0};
    InputEvent e;
    e.type = InputEvent::Type::PointerDown;
    e.x = from.x;
    e.y = from.y;
    applyEvent(state, live, e);
    ASSERT_EQ(state.gesture, ViewerState::Gesture::DragPoint);
    e.type = InputEvent::Type::PointerMove;
    e.x = to.x;
    e.y = to.y;
    applyEvent(state, live, e);
    e.type = InputEvent::Type::PointerUp;
    applyEvent(state, live, e);
    const SwpObject& h = live.session.model().objects[0];
    EXPECT_EQ(h.points[0], (Point3{0, 0, 0}));  // the point stays
    // The handle followed the pointer (in z = 0), and the tangent is 3 x (handle - P).
    const Point3 now = handleOf(h, 1);
    EXPECT_NEAR(glm::length(projectToScreen(state.camera, now, 640.0, 480.0).pixel - to), 0.0, 1e-6);
    EXPECT_LE(maxAbs(h.points[1] - 3.0 * (now - h.points[0])), 1e-12);
    EXPECT_GT(h.points[1].y, 0.1);
}

}  // namespace
}  // namespace swept
