#include "swept/view/viewer_state.h"

#include <algorithm>
#include <cmath>

#include "swept/scene/object_kinds.h"
#include "swept/view/control_handles.h"
#include "swept/view/de_casteljau.h"

namespace swept {

namespace {

/// The largest distance of a profile's points from an axis through the origin.
double radiusAbout(const std::vector<Point3>& points, Axis axis) {
    double r = 0.0;
    for (const Point3& p : points) {
        const double d = axis == Axis::X   ? std::hypot(p.y, p.z)
                         : axis == Axis::Y ? std::hypot(p.x, p.z)
                                           : std::hypot(p.x, p.y);
        r = std::max(r, d);
    }
    return r;
}

/// Control points of a curve object, or a circle's box corners.
Box3 curveBounds(const SwpObject& o) {
    Box3 b;
    if (familyOf(o.kind) == KindFamily::Circle) {
        b.include(Point3{o.center.x - o.radius, o.center.y - o.radius, 0.0});
        b.include(Point3{o.center.x + o.radius, o.center.y + o.radius, 0.0});
        return b;
    }
    for (const Point3& p : o.points) b.include(p);
    return b;
}

Box3 objectBounds(const SwpModel& model, std::size_t index) {
    const SwpObject& o = model.objects[index];
    if (isCurve(o.kind)) return curveBounds(o);
    if (o.profile.object >= model.objects.size()) return {};
    const SwpObject& profile = model.objects[o.profile.object];
    const Box3 pb = curveBounds(profile);
    Box3 b;
    if (pb.empty()) return b;
    if (familyOf(o.kind) == KindFamily::Revolution) {
        std::vector<Point3> corners = profile.points;
        if (familyOf(profile.kind) == KindFamily::Circle)
            corners = {pb.lo, pb.hi, {pb.lo.x, pb.hi.y, 0.0}, {pb.hi.x, pb.lo.y, 0.0}};
        const double r = radiusAbout(corners, o.axis);
        const int k = o.axis == Axis::X ? 0 : o.axis == Axis::Y ? 1 : 2;
        Point3 lo{-r}, hi{r};
        // Along the axis, the profile's extent in that coordinate.
        lo[k] = pb.lo[k];
        hi[k] = pb.hi[k];
        b.include(lo);
        b.include(hi);
        return b;
    }
    // gcyl: the sweep's box grown by the section's reach.
    if (o.sweep.object >= model.objects.size()) return b;
    const Box3 sb = curveBounds(model.objects[o.sweep.object]);
    if (sb.empty()) return b;
    const double reach = std::max(glm::length(pb.lo), glm::length(pb.hi));
    b.include(sb.lo - Vec3{reach});
    b.include(sb.hi + Vec3{reach});
    return b;
}

double aspectOf(const Viewport& v) { return v.height > 0.0 ? v.width / v.height : 1.0; }

/// The piece of a curve that holds control point `point`.
std::size_t pieceOfPoint(const SwpObject& o, std::size_t point) {
    const std::size_t count = bezierPieceCount(o);
    if (count == 0) return 0;
    const bool bezier = familyOf(o.kind) == KindFamily::CourseBezier;
    const std::size_t piece = bezier ? (point == 0 ? 0 : (point - 1) / 3) : (point >= 3 ? point - 3 : 0);
    return std::min(piece, count - 1);
}

void select(ViewerState& state, const SwpModel& model, PointRef ref) {
    state.selected = ref;
    state.piece = pieceOfPoint(model.objects[ref.object], ref.point);
}

}  // namespace

void cycleSurfaceMode(DisplayOptions& d) noexcept {
    switch (d.surfaceMode) {
        case SurfaceMode::None:
            d.surfaceMode = SurfaceMode::Smooth;
            break;
        case SurfaceMode::Smooth:
            d.surfaceMode = SurfaceMode::WireframeNormals;
            break;
        case SurfaceMode::WireframeNormals:
            d.surfaceMode = SurfaceMode::None;
            break;
    }
    d.surfaces = d.surfaceMode != SurfaceMode::None;
    d.wireframe = d.surfaceMode == SurfaceMode::WireframeNormals;
    d.normals = d.surfaceMode == SurfaceMode::WireframeNormals;
}

Box3 modelBounds(const SwpModel& model) {
    Box3 b;
    for (std::size_t i = 0; i < model.objects.size(); ++i) b.merge(objectBounds(model, i));
    return b;
}

Box3 selectionBounds(const SwpModel& model, const ViewerState& state) {
    if (!state.selected || state.selected->object >= model.objects.size()) return modelBounds(model);
    return objectBounds(model, state.selected->object);
}

ViewerState initialState(const SwpModel& model, Viewport viewport) {
    ViewerState s;
    s.viewport = viewport;
    fitToModel(s, model);
    s.camera = frameBox(modelBounds(model), kHomeAzimuthDeg, kHomeElevationDeg, aspectOf(viewport));
    return s;
}

void fitToModel(ViewerState& state, const SwpModel& model) {
    const std::size_t n = model.objects.size();
    state.visible.resize(n, true);
    state.stepsOverride.resize(n, 0);
    if (state.selected &&
        (state.selected->object >= n || state.selected->point >= model.objects[state.selected->object].points.size()))
        state.selected.reset();
    if (state.gesture == ViewerState::Gesture::DragPoint) state.gesture = ViewerState::Gesture::None;
    if (state.selected) {
        const std::size_t count = bezierPieceCount(model.objects[state.selected->object]);
        state.piece = count == 0 ? 0 : std::min(state.piece, count - 1);
    }
}

SwpModel displayModel(const SwpModel& model, const ViewerState& state) {
    SwpModel m = model;
    for (std::size_t i = 0; i < m.objects.size() && i < state.stepsOverride.size(); ++i)
        if (state.stepsOverride[i] > 0) m.objects[i].steps = state.stepsOverride[i];
    return m;
}

BuildOptions displayBuildOptions(const ViewerState& state) {
    BuildOptions o;
    o.frames = state.frames;
    return o;
}

Effects applyEvent(ViewerState& state, LiveModel& live, const InputEvent& e) {
    Effects fx;
    EditSession& session = live.session;
    const SwpModel& model = session.model();
    const glm::dvec2 at{e.x, e.y};
    using Type = InputEvent::Type;
    using Gesture = ViewerState::Gesture;
    switch (e.type) {
        case Type::PointerDown: {
            state.pressAt = at;
            state.last = at;
            if (e.button != PointerButton::Left || e.shift) {
                state.gesture = Gesture::Pan;
                break;
            }
            std::optional<Pick> pick;
            if (state.display.controls)
                pick = pickControlPoint(model, state.camera, at, state.viewport, kPickRadiusPixels, &state.visible);
            if (pick && session.beginDrag(pick->ref)) {
                select(state, model, pick->ref);
                state.dragOrigin = handleOf(model.objects[pick->ref.object], pick->ref.point);
                state.gesture = Gesture::DragPoint;
            } else {
                state.gesture = Gesture::Orbit;
            }
            break;
        }
        case Type::PointerMove: {
            const glm::dvec2 d = at - state.last;
            state.last = at;
            if (state.gesture == Gesture::Orbit) {
                orbit(state.camera, -d.x * kOrbitDegreesPerPixel, d.y * kOrbitDegreesPerPixel);
            } else if (state.gesture == Gesture::Pan) {
                pan(state.camera, d.x, d.y, state.viewport.height);
            } else if (state.gesture == Gesture::DragPoint && session.dragged()) {
                const PointRef ref = *session.dragged();
                const bool planar = isPlanarCurve(model.objects[ref.object].kind);
                if (const auto p =
                        dragPoint(state.camera, state.dragOrigin, state.pressAt, at, state.viewport, planar)) {
                    session.dragTo(itemFromHandle(model.objects[ref.object], ref.point, *p));
                    fx.geometryChanged = true;
                }
            }
            break;
        }
        case Type::PointerUp:
            if (state.gesture == Gesture::DragPoint) {
                if (session.endDrag()) fx.message = "moved a control point";
                fx.geometryChanged = true;  // rebuild once more, with the mesh checks the drag skipped
            }
            state.gesture = Gesture::None;
            break;
        case Type::Scroll:
            zoom(state.camera, std::pow(kZoomPerNotch, e.amount));
            break;
        case Type::Orbit:
            orbit(state.camera, e.x, e.y);
            break;
        case Type::Pan:
            pan(state.camera, e.x, e.y, state.viewport.height);
            break;
        case Type::Zoom:
            zoom(state.camera, e.amount);
            break;
        case Type::Pick: {
            const auto pick =
                pickControlPoint(model, state.camera, at, state.viewport, kPickRadiusPixels, &state.visible);
            if (pick)
                select(state, model, pick->ref);
            else
                state.selected.reset();
            fx.geometryChanged = true;
            break;
        }
        case Type::Screenshot:
            fx.screenshot = e.path;
            break;
        case Type::Frames:
            fx.frames = e.count;
            break;
        case Type::Quit:
            fx.quit = true;
            break;
        case Type::Key: {
            DisplayOptions& d = state.display;
            fx.geometryChanged = true;
            switch (e.key) {
                case ViewerKey::Curves:
                    d.curves = !d.curves;
                    d.frames = d.curves;
                    break;
                case ViewerKey::Controls:
                    d.controls = !d.controls;
                    break;
                case ViewerKey::SurfaceMode:
                    cycleSurfaceMode(d);
                    break;
                case ViewerKey::ResetView:
                    state.camera =
                        frameBox(modelBounds(model), kHomeAzimuthDeg, kHomeElevationDeg, aspectOf(state.viewport));
                    fx.geometryChanged = false;
                    break;
                case ViewerKey::FrameSelection:
                case ViewerKey::FrameAll: {
                    const Box3 box = e.key == ViewerKey::FrameAll ? modelBounds(model) : selectionBounds(model, state);
                    state.camera = frameBox(box, state.camera.azimuthDeg, state.camera.elevationDeg,
                                            aspectOf(state.viewport), 0.05, state.camera.fovyDeg);
                    fx.geometryChanged = false;
                    break;
                }
                case ViewerKey::Grid:
                    d.grid = !d.grid;
                    break;
                case ViewerKey::Wireframe:
                    d.wireframe = !d.wireframe;
                    break;
                case ViewerKey::Normals:
                    d.normals = !d.normals;
                    break;
                case ViewerKey::DeCasteljau:
                    state.deCasteljau = !state.deCasteljau;
                    break;
                case ViewerKey::Play:
                    state.playing = !state.playing;
                    break;
                case ViewerKey::Screenshot:
                    fx.screenshot = std::string();
                    fx.geometryChanged = false;
                    break;
                case ViewerKey::Undo:
                    if (!session.undo()) fx.message = "nothing to undo";
                    break;
                case ViewerKey::Redo:
                    if (!session.redo()) fx.message = "nothing to redo";
                    break;
                case ViewerKey::Save: {
                    const SaveResult r = saveLive(live);
                    fx.message = r.ok ? "saved " + session.path() : "cannot save: " + r.error;
                    fx.geometryChanged = false;
                    break;
                }
            }
            break;
        }
    }
    return fx;
}

void advanceTime(ViewerState& state, double seconds) noexcept {
    if (!state.playing || !(seconds > 0.0)) return;
    state.t += seconds / kPlaySeconds;
    state.t -= std::floor(state.t);
}

}  // namespace swept
