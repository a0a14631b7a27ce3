#include "swept/view/viewer_draw.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cmath>

#include "swept/curve/bezier.h"
#include "swept/scene/build.h"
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

TEST(ViewerDraw, CurvatureCombOfAParabolaIsItsClosedForm) {
    // y = x^2 on [-1, 1] as a quadratic Bezier: kappa(x) = 2 / (1 + 4x^2)^(3/2),
    // largest (2) at the vertex, the centre of curvature above the curve.
    const SwpModel m = parse("bezier2 par 8 2 3 [-1 1] [0 -1] [1 1]\n");
    const BezierChain chain = chainOfObject(m.objects[0]);
    DrawList list;
    appendCurvatureComb(list, chain, 0.5, 16);
    ASSERT_EQ(list.lines.size(), 2u);
    const DrawLines& teeth = list.lines[0];
    ASSERT_EQ(teeth.points.size(), 2u * 17u);
    EXPECT_EQ(list.lines[1].points.size(), 17u);  // the envelope through the ends
    double longest = 0.0;
    for (std::size_t i = 0; i < teeth.points.size(); i += 2) {
        const glm::dvec3 base(teeth.points[i]), end(teeth.points[i + 1]);
        const double x = base.x;
        EXPECT_NEAR(base.y, x * x, 1e-6);
        const double kappa = 2.0 / std::pow(1.0 + 4.0 * x * x, 1.5);
        const glm::dvec3 tooth = end - base;
        EXPECT_NEAR(glm::length(tooth), 0.5 * kappa / 2.0, 1e-6) << x;
        // Along the normal, away from the centre: below the parabola.
        const glm::dvec3 inward = glm::normalize(glm::dvec3(-2.0 * x, 1.0, 0.0));
        EXPECT_NEAR(glm::dot(glm::normalize(tooth), inward), -1.0, 1e-6) << x;
        longest = std::max(longest, glm::length(tooth));
    }
    EXPECT_NEAR(longest, 0.5, 1e-6);
    // A straight line has no comb.
    DrawList line;
    appendCurvatureComb(line, chainOfObject(parse("bezier2 l 8 1 2 [0 0] [1 1]\n").objects[0]), 0.5);
    EXPECT_TRUE(line.lines.empty());
}

TEST(ViewerDraw, TangentsAreUnitDirectionsOfTheDerivative) {
    const SwpModel m = parse("bezier2 par 8 2 3 [-1 1] [0 -1] [1 1]\n");
    DrawList list;
    appendTangents(list, chainOfObject(m.objects[0]), 0.25, 4);
    ASSERT_EQ(list.lines.size(), 1u);
    ASSERT_EQ(list.lines[0].points.size(), 10u);
    for (std::size_t i = 0; i < 10; i += 2) {
        const glm::dvec3 base(list.lines[0].points[i]), end(list.lines[0].points[i + 1]);
        const glm::dvec3 expected = 0.25 * glm::normalize(glm::dvec3(1.0, 2.0 * base.x, 0.0));
        EXPECT_NEAR(glm::length(end - base - expected), 0.0, 1e-6) << base.x;
    }
}

TEST(ViewerDraw, OverlaysFollowTheDisplayOptions) {
    const SwpModel m = parse("bez3 c 8 4 [0 0 0] [1 2 0] [3 2 1] [4 0 1]\ncirc r 8 0.5\n");
    ViewerState s = initialState(m, {640, 480});
    const std::size_t plain = viewerSceneDraw(m, s).list.lines.size();
    s.display.comb = true;
    EXPECT_EQ(viewerSceneDraw(m, s).list.lines.size(), plain + 4);  // teeth and envelope of both curves
    s.display.tangents = true;
    EXPECT_EQ(viewerSceneDraw(m, s).list.lines.size(), plain + 6);
    s.visible = {false, true};
    const std::size_t withOverlays = viewerSceneDraw(m, s).list.lines.size();
    s.display.comb = s.display.tangents = false;
    EXPECT_EQ(withOverlays, viewerSceneDraw(m, s).list.lines.size() + 3);  // the hidden curve has none
}

TEST(ViewerDraw, TheCanvasGridLinesAreTheSnappingMultiplesInTheXyPlane) {
    Box3 box;
    box.include(Point3{-0.3, -1.0, 0.0});
    box.include(Point3{1.0, 1.2, 0.0});
    DrawList list;
    appendCanvasGrid(list, box, 0.25);
    ASSERT_EQ(list.lines.size(), 1u);
    const DrawLines& grid = list.lines[0];
    ASSERT_EQ(grid.points.size() % 2, 0u);
    std::size_t vertical = 0, horizontal = 0;
    for (std::size_t i = 0; i < grid.points.size(); i += 2) {
        const glm::vec3 a = grid.points[i], b = grid.points[i + 1];
        EXPECT_EQ(a.z, 0.0f);
        EXPECT_EQ(b.z, 0.0f);
        const bool isVertical = a.x == b.x;
        EXPECT_TRUE(isVertical || a.y == b.y);
        const float at = isVertical ? a.x : a.y;
        EXPECT_NEAR(at / 0.25f, std::round(at / 0.25f), 1e-5f) << at;
        (isVertical ? vertical : horizontal) += 1;
        // Over the box and a quarter of its size (0.55) around it.
        if (isVertical) {
            EXPECT_LE(std::min(a.y, b.y), -1.0f - 0.55f);
            EXPECT_GE(std::max(a.y, b.y), 1.2f + 0.55f);
        }
    }
    // x from floor((-0.3 - 0.55) / 0.25) = -4 to ceil((1 + 0.55) / 0.25) = 7.
    EXPECT_EQ(vertical, 12u);
    // y from floor(-1.55 / 0.25) = -7 to ceil(1.75 / 0.25) = 7.
    EXPECT_EQ(horizontal, 15u);
    DrawList tooFine;
    appendCanvasGrid(tooFine, box, 1e-4);
    EXPECT_TRUE(tooFine.lines.empty());
}

TEST(ViewerDraw, DeCasteljauLabelsNameThePointsThePieceAndT) {
    const SwpModel m = parse("bez3 c 8 7 [0 0 0] [1 2 0] [3 2 1] [4 0 1] [5 -2 1] [7 -2 0] [8 0 0]\n");
    ViewerState s = initialState(m, {640, 480});
    s.selected = PointRef{0, 5};
    EXPECT_TRUE(canvasLabels(m, s).empty());  // not in de Casteljau mode
    s.deCasteljau = true;
    s.piece = 1;
    s.t = 0.25;
    const std::vector<CanvasLabel> labels = canvasLabels(m, s);
    ASSERT_EQ(labels.size(), 8u);
    for (std::size_t i = 0; i < 7; ++i) {
        EXPECT_EQ(labels[i].text, "P" + std::to_string(i));
        EXPECT_EQ(labels[i].at, m.objects[0].points[i]);
    }
    EXPECT_EQ(labels[7].text, "piece 1, t = 0.25");
    const CubicBezier<Point3> piece{
        {m.objects[0].points[3], m.objects[0].points[4], m.objects[0].points[5], m.objects[0].points[6]}};
    EXPECT_NEAR(glm::length(labels[7].at - piece.eval(0.25)), 0.0, 1e-12);
}

}  // namespace
}  // namespace swept
