#include "swept/view/viewer_draw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "swept/curve/differential.h"
#include "swept/scene/build.h"
#include "swept/view/control_handles.h"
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
    o.show.grid = d.grid && !state.canvas2D;  // the 2D canvas has its own, in the xy-plane
    o.show.axes = d.grid;
    o.checkMeshes = state.gesture != ViewerState::Gesture::DragPoint;
    o.placeProfiles = !state.canvas2D;  // as viewerPlacements: the canvas shows curves in their own plane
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

namespace {

/// The parameters of `perPiece` + 1 equally spaced points of each piece.
template <class F>
void forEachSample(const BezierChain& chain, std::size_t perPiece, F&& f) {
    const std::size_t n = std::max<std::size_t>(perPiece, 1);
    for (std::size_t k = 0; k < chain.pieceCount(); ++k)
        for (std::size_t i = 0; i <= n; ++i) {
            if (k > 0 && i == 0) continue;  // the joint was the last of the piece before
            f(chain.breaks[k] + (chain.breaks[k + 1] - chain.breaks[k]) * double(i) / double(n));
        }
}

constexpr Rgba kCombColor{0.95f, 0.55f, 0.85f, 1.0f};
constexpr Rgba kTangentColor{0.35f, 0.85f, 0.75f, 1.0f};

}  // namespace

void appendCurvatureComb(DrawList& list, const BezierChain& chain, double maxLength, std::size_t perPiece,
                         std::size_t object) {
    struct Tooth {
        Point3 at;
        Vec3 away;  ///< -N times κ
    };
    std::vector<Tooth> teeth;
    double largest = 0.0;
    forEachSample(chain, perPiece, [&](double u) {
        const Point3 p = chain.eval(u);
        const Vec3 d1 = chain.derivative(u), d2 = chain.secondDerivative(u);
        const double kappa = curvature(d1, d2);
        const double speed = glm::length(d1);
        Vec3 away{0.0};
        if (kappa > 0.0 && speed > 0.0) {
            const Vec3 t = d1 / speed;
            const Vec3 n = d2 - glm::dot(d2, t) * t;  // towards the centre of curvature
            if (glm::length(n) > 0.0) away = -kappa * glm::normalize(n);
        }
        largest = std::max(largest, kappa);
        teeth.push_back({p, away});
    });
    if (!(largest > 0.0) || !std::isfinite(largest)) return;
    const double scale = maxLength / largest;
    DrawLines comb, envelope;
    comb.object = envelope.object = object;
    comb.topology = DrawLines::Topology::Segments;
    comb.colors = envelope.colors = {kCombColor};
    comb.onTop = envelope.onTop = true;
    for (const Tooth& t : teeth) {
        const Point3 end = t.at + scale * t.away;
        comb.points.push_back(toFloat(t.at));
        comb.points.push_back(toFloat(end));
        envelope.points.push_back(toFloat(end));
    }
    list.lines.push_back(std::move(comb));
    list.lines.push_back(std::move(envelope));
}

void appendTangents(DrawList& list, const BezierChain& chain, double length, std::size_t perPiece, std::size_t object) {
    DrawLines lines;
    lines.object = object;
    lines.topology = DrawLines::Topology::Segments;
    lines.colors = {kTangentColor};
    lines.onTop = true;
    forEachSample(chain, perPiece, [&](double u) {
        const Vec3 d1 = chain.derivative(u);
        const double speed = glm::length(d1);
        if (!(speed > 0.0) || !std::isfinite(speed)) return;
        const Point3 p = chain.eval(u);
        lines.points.push_back(toFloat(p));
        lines.points.push_back(toFloat(p + (length / speed) * d1));
    });
    if (!lines.points.empty()) list.lines.push_back(std::move(lines));
}

std::vector<CanvasLabel> canvasLabels(const SwpModel& model, const ViewerState& state) {
    std::vector<CanvasLabel> labels;
    if (!state.deCasteljau || !state.selected || state.selected->object >= model.objects.size()) return labels;
    const SwpObject& o = model.objects[state.selected->object];
    const auto piece = bezierPiece(o, state.piece);
    if (!piece) return labels;
    const std::vector<Point3> handles = handlesOf(o);
    for (std::size_t i = 0; i < handles.size(); ++i) labels.push_back({handles[i], "P" + std::to_string(i)});
    const std::vector<std::vector<Point3>> levels =
        deCasteljauLevels(Span<const Point3>(piece->cp), Span<const double>(piece->weights), state.t);
    if (!levels.empty() && !levels.back().empty()) {
        char t[32];
        std::snprintf(t, sizeof t, "%.2f", state.t);
        labels.push_back({levels.back()[0], "piece " + std::to_string(state.piece) + ", t = " + t});
    }
    // Where the curve is drawn.
    if (const std::optional<ProfilePlacement> placement = viewerPlacements(model, state)[state.selected->object])
        for (CanvasLabel& label : labels) label.at = placeProfilePoint(*placement, label.at);
    return labels;
}

void appendCanvasGrid(DrawList& list, const Box3& box, double step, const DrawPalette& palette) {
    if (!(step > 0.0) || !std::isfinite(step)) return;
    Box3 b = box;
    if (b.empty()) {
        b.lo = Point3{-1.0};
        b.hi = Point3{1.0};
    }
    const double margin = 0.25 * std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, 4.0 * step});
    const double x0 = std::floor((b.lo.x - margin) / step), x1 = std::ceil((b.hi.x + margin) / step);
    const double y0 = std::floor((b.lo.y - margin) / step), y1 = std::ceil((b.hi.y + margin) / step);
    if (x1 - x0 > 400.0 || y1 - y0 > 400.0) return;  // a step far too fine to show
    DrawLines grid;
    grid.topology = DrawLines::Topology::Segments;
    const auto line = [&](double k, bool vertical) {
        const Rgba c = std::fmod(std::abs(k), 5.0) == 0.0 ? palette.gridMajor : palette.grid;
        const double at = k * step;  // the multiple a Ctrl drag snaps to
        grid.points.push_back(vertical ? glm::vec3(float(at), float(y0 * step), 0.0f)
                                       : glm::vec3(float(x0 * step), float(at), 0.0f));
        grid.points.push_back(vertical ? glm::vec3(float(at), float(y1 * step), 0.0f)
                                       : glm::vec3(float(x1 * step), float(at), 0.0f));
        grid.colors.push_back(c);
        grid.colors.push_back(c);
    };
    for (double k = x0; k <= x1; ++k) line(k, true);
    for (double k = y0; k <= y1; ++k) line(k, false);
    list.lines.push_back(std::move(grid));
}

namespace {

/// Where a list stands: how many lines and point sets it holds.
struct ListMark {
    std::size_t lines = 0, points = 0;
};
ListMark markOf(const DrawList& list) { return {list.lines.size(), list.points.size()}; }

/// Moves what was appended to `list` after `mark` for a profile to where
/// the profile is drawn.
void placeSince(DrawList& list, ListMark mark, const std::optional<ProfilePlacement>& placement) {
    if (!placement) return;
    const auto place = [&](glm::vec3& p) { p = toFloat(placeProfilePoint(*placement, Point3(p))); };
    for (std::size_t k = mark.lines; k < list.lines.size(); ++k)
        for (glm::vec3& p : list.lines[k].points) place(p);
    for (std::size_t k = mark.points; k < list.points.size(); ++k)
        for (glm::vec3& p : list.points[k].points) place(p);
}

}  // namespace

SceneDraw viewerSceneDraw(const SwpModel& model, const ViewerState& state) {
    const DrawOptions options = drawOptionsOf(state);
    SceneDraw draw = buildSceneDraw(model, displayBuildOptions(state), options);
    // Only the overlays below need the placements (buildSceneDraw places the
    // profiles themselves): found once, and only when one of them is on.
    std::vector<std::optional<ProfilePlacement>> placements;
    if (state.display.comb || state.display.tangents || state.deCasteljau) placements = viewerPlacements(model, state);
    if (state.canvas2D && state.display.grid)
        appendCanvasGrid(draw.list, modelBounds(model), state.snapStep, options.palette);
    if (state.display.comb || state.display.tangents) {
        for (std::size_t i = 0; i < model.objects.size(); ++i) {
            const SwpObject& o = model.objects[i];
            if (!isCurve(o.kind) || (i < state.visible.size() && !state.visible[i])) continue;
            const BezierChain chain = chainOfObject(o);
            if (chain.pieceCount() == 0) continue;
            // Sized from the curve itself (the diagonal of the box of its
            // points), so a small section beside a long path is readable.
            Box3 box;
            forEachSample(chain, 16, [&](double u) { box.include(chain.eval(u)); });
            const double size = std::max(glm::length(box.hi - box.lo), 1e-9);
            const ListMark mark = markOf(draw.list);
            if (state.display.comb) appendCurvatureComb(draw.list, chain, 0.2 * size, 16, i);
            if (state.display.tangents) appendTangents(draw.list, chain, 0.1 * size, 4, i);
            placeSince(draw.list, mark, placements[i]);
        }
    }
    if (state.deCasteljau && state.selected && state.selected->object < model.objects.size())
        if (const auto piece = bezierPiece(model.objects[state.selected->object], state.piece)) {
            const ListMark mark = markOf(draw.list);
            appendDeCasteljau(draw.list, *piece, state.t, state.selected->object);
            placeSince(draw.list, mark, placements[state.selected->object]);
        }
    return draw;
}

}  // namespace swept
