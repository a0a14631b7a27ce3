#include "swept/view/viewer_draw.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "swept/curve/bezier.h"
#include "swept/scene/swp_parse.h"

namespace swept {
namespace {

SwpModel parse(const char* text) {
    ParseResult r = parseSwp(text, "m.swp");
    EXPECT_TRUE(r.model);
    return *r.model;
}

TEST(ViewerDraw, DeCasteljauAddsEveryLevelAndThePointOnTheCurve) {
    const SwpModel m = parse("bez3 c 8 7 [0 0 0] [1 2 0] [3 2 1] [4 0 1] [5 -2 1] [7 -2 0] [8 0 0]\n");
    ViewerState s = initialState(m, {640, 480});
    s.deCasteljau = true;
    const DrawListStats unselected = statsOf(viewerSceneDraw(m, s).list);
    s.deCasteljau = false;
    EXPECT_EQ(statsOf(viewerSceneDraw(m, s).list).points, unselected.points);  // nothing selected: nothing added
    s.selected = PointRef{0, 5};
    const DrawListStats plain = statsOf(viewerSceneDraw(m, s).list);
    s.deCasteljau = true;
    s.piece = 1;
    s.t = 0.3;
    const SceneDraw draw = viewerSceneDraw(m, s);
    const DrawListStats stats = statsOf(draw.list);
    EXPECT_EQ(stats.points - plain.points, 4u + 3u + 2u + 1u);
    EXPECT_EQ(stats.lineSegments - plain.lineSegments, 3u + 2u + 1u);
    // The last point item is B(t) of the second piece.
    const CubicBezier<Point3> piece{
        {m.objects[0].points[3], m.objects[0].points[4], m.objects[0].points[5], m.objects[0].points[6]}};
    const glm::vec3 onCurve = draw.list.points.back().points.at(0);
    EXPECT_NEAR(glm::length(glm::dvec3(onCurve) - piece.eval(0.3)), 0.0, 1e-6);
}

TEST(ViewerDraw, OptionsFollowTheState) {
    const SwpModel m = parse("bez2 a 4 4 [0 0] [1 0] [1 1] [0 1]\nsrev s 8 a\n");
    ViewerState s = initialState(m, {640, 480});
    s.visible[1] = false;
    s.display.grid = false;
    s.display.wireframe = true;
    s.selected = PointRef{0, 2};
    const DrawOptions o = drawOptionsOf(s);
    EXPECT_EQ(o.hidden, std::vector<std::size_t>{1});
    EXPECT_FALSE(o.show.grid);
    EXPECT_FALSE(o.show.axes);
    EXPECT_TRUE(o.show.wireframe);
    EXPECT_EQ(o.selectedObject, 0u);
    EXPECT_EQ(o.selectedPoint, 2u);
    // The hidden surface is not drawn.
    EXPECT_EQ(statsOf(viewerSceneDraw(m, s).list).meshes, 0u);
    s.visible[1] = true;
    EXPECT_EQ(statsOf(viewerSceneDraw(m, s).list).meshes, 1u);
}

}  // namespace
}  // namespace swept
