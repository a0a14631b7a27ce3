#include "swept/view/viewer_draw.h"

#include <vector>

#include "swept/view/de_casteljau.h"

namespace swept {

namespace {

/// Colours of the construction's levels: control polygon, then the two
/// intermediate levels, then the point on the curve.
constexpr std::array<Rgba, 4> kLevelColors = {{
    {0.60f, 0.62f, 0.66f, 1.0f},
    {0.30f, 0.75f, 0.95f, 1.0f},
    {0.55f, 0.90f, 0.35f, 1.0f},
    {1.00f, 0.30f, 0.30f, 1.0f},
}};

glm::vec3 toFloat(const Point3& p) { return glm::vec3(p); }

}  // namespace

DrawOptions drawOptionsOf(const ViewerState& state) {
    DrawOptions o;
    const DisplayOptions& d = state.display;
    o.show.surfaces = d.surfaces;
    o.show.wireframe = d.wireframe;
    o.show.normals = d.normals;
    o.show.curves = d.curves;
    o.show.frames = d.frames;
    o.show.controls = d.controls;
    o.show.grid = d.grid;
    o.show.axes = d.grid;
    o.checkMeshes = state.gesture != ViewerState::Gesture::DragPoint;
    for (std::size_t i = 0; i < state.visible.size(); ++i)
        if (!state.visible[i]) o.hidden.push_back(i);
    if (state.selected) {
        o.selectedObject = state.selected->object;
        o.selectedPoint = state.selected->point;
    }
    return o;
}

void appendDeCasteljau(DrawList& list, const BezierPiece& piece, double t, std::size_t object) {
    const std::vector<std::vector<Point3>> levels =
        deCasteljauLevels(Span<const Point3>(piece.cp), Span<const double>(piece.weights), t);
    for (std::size_t k = 0; k < levels.size(); ++k) {
        const Rgba color = kLevelColors[std::min(k, kLevelColors.size() - 1)];
        if (levels[k].size() > 1) {
            DrawLines lines;
            lines.object = object;
            lines.topology = DrawLines::Topology::Strip;
            for (const Point3& p : levels[k]) lines.points.push_back(toFloat(p));
            lines.colors = {color};
            lines.onTop = true;
            list.lines.push_back(std::move(lines));
        }
        DrawPoints points;
        points.object = object;
        for (const Point3& p : levels[k]) points.points.push_back(toFloat(p));
        points.colors = {color};
        points.shape = DrawPoints::Shape::Disc;
        const bool onCurve = k + 1 == levels.size();
        points.sizePixels = onCurve ? 12.0f : 8.0f;
        list.points.push_back(std::move(points));
    }
}

SceneDraw viewerSceneDraw(const SwpModel& model, const ViewerState& state) {
    SceneDraw draw = buildSceneDraw(model, displayBuildOptions(state), drawOptionsOf(state));
    if (state.deCasteljau && state.selected && state.selected->object < model.objects.size())
        if (const auto piece = bezierPiece(model.objects[state.selected->object], state.piece))
            appendDeCasteljau(draw.list, *piece, state.t, state.selected->object);
    return draw;
}

}  // namespace swept
