#include "swept/view/viewer_state.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>

#include <glm/common.hpp>

#include "swept/curve/bezier_curve.h"
#include "swept/math/number_text.h"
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

/// Control points of a curve object or of a figure's pieces, or a circle's
/// box corners.
Box3 curveBounds(const SwpObject& o) {
    Box3 b;
    if (isFigure(o.kind)) {
        for (const FigurePath& path : o.figure.paths)
            for (const BezierPiece& piece : path.chain.pieces)
                for (const Point3& p : piece.cp) b.include(p);
        return b;
    }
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
    if (!isSurface(o.kind)) return curveBounds(o);
    switch (familyOf(o.kind)) {
        case KindFamily::PatchSet:
        case KindFamily::SplineSurface:
            return curveBounds(o);  // the net's box holds the surface (positive weights)
        case KindFamily::PatchFile: {
            Box3 b;
            for (const BezierPatch& patch : o.patches)
                for (const Point3& p : patch.points) b.include(p);
            return b;
        }
        case KindFamily::Lofted:
        case KindFamily::Extruded: {
            // The sections' boxes (the loft may bulge a little between
            // them); the contours', from z = 0 up to the depth.
            Box3 b;
            for (const NameRef& section : o.sections)
                if (section.object < model.objects.size()) {
                    const Box3 sb = curveBounds(model.objects[section.object]);
                    if (!sb.empty()) b.include(sb.lo), b.include(sb.hi);
                }
            if (familyOf(o.kind) == KindFamily::Extruded && !b.empty()) {
                b.include(Point3(b.lo.x, b.lo.y, o.base));
                b.include(Point3(b.lo.x, b.lo.y, o.base + o.depth));
            }
            return b;
        }
        default:
            break;
    }
    if (o.profile.object >= model.objects.size()) return {};
    const SwpObject& profile = model.objects[o.profile.object];
    const Box3 pb = curveBounds(profile);
    Box3 b;
    if (pb.empty()) return b;
    if (familyOf(o.kind) == KindFamily::Revolution && o.axisDirection) {
        // About a direction: every point within the profile's reach of the
        // origin (a ball, its box), risen along the axis by a screw.
        double reach = 0.0;
        for (const Point3& c : {pb.lo, pb.hi, Point3{pb.lo.x, pb.hi.y, 0.0}, Point3{pb.hi.x, pb.lo.y, 0.0}})
            reach = std::max(reach, glm::length(c));
        reach += std::abs(o.pitch * o.turns);
        b.include(Point3{-reach});
        b.include(Point3{reach});
        return b;
    }
    if (familyOf(o.kind) == KindFamily::Revolution) {
        std::vector<Point3> corners = profile.points;
        if (familyOf(profile.kind) == KindFamily::Circle || isFigure(profile.kind))
            corners = {pb.lo, pb.hi, {pb.lo.x, pb.hi.y, 0.0}, {pb.hi.x, pb.lo.y, 0.0}};
        const double r = radiusAbout(corners, o.axis);
        const int k = o.axis == Axis::X ? 0 : o.axis == Axis::Y ? 1 : 2;
        Point3 lo{-r}, hi{r};
        // Along the axis, the profile's extent in that coordinate, and what
        // a screw rises.
        const double rise = o.pitch * std::abs(o.turns);
        lo[k] = pb.lo[k] + std::min(0.0, rise);
        hi[k] = pb.hi[k] + std::max(0.0, rise);
        b.include(lo);
        b.include(hi);
        return b;
    }
    // gcyl: the sweep's box grown by the section's reach.
    if (o.sweep.object >= model.objects.size()) return b;
    const Box3 sb = curveBounds(model.objects[o.sweep.object]);
    if (sb.empty()) return b;
    // A scale= widens it: its largest value (a spline or a curve may pass a
    // little above its points).
    double scale = 1.0;
    if (!o.scale.empty()) scale = *std::max_element(o.scale.begin(), o.scale.end());
    if (!o.scaleCurve.name.empty() && o.scaleCurve.object < model.objects.size())
        for (const Point3& p : model.objects[o.scaleCurve.object].points) scale = std::max(scale, std::abs(p.y));
    const double reach = scale * std::max(glm::length(pb.lo), glm::length(pb.hi));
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

namespace {

/// How many points a piece adds (p for a Bézier curve of degree p, 2 for a
/// Hermite pair, else 1), and the least number the kind allows; 0, 0 for
/// kinds whose count cannot change.
struct CountRule {
    std::size_t step = 0;
    std::size_t minimum = 0;
    bool bezier = false;
};

CountRule countRule(const SwpObject& o) {
    const ObjectKindInfo& info = kindInfo(o.kind);
    if (info.fixedPoints > 0) return {};
    switch (info.pointRule) {
        case PointRule::CubicBezier:
            return {3, 4, true};
        case PointRule::BezierOfDegree:
            return {o.degree, o.degree + 1, true};
        case PointRule::CubicBSpline:
            return {1, 4, false};
        case PointRule::BSplineOfDegree:
            return {1, std::size_t(o.degree) + 1, false};
        case PointRule::HermitePairs:
            return {2, 4, false};
        case PointRule::ThroughPoints:
        case PointRule::ThroughDistinctPoints:
            return {1, 2, false};
        case PointRule::None:
            break;
    }
    return {};
}

PointEdit refused(std::string why) {
    PointEdit e;
    e.error = std::move(why);
    return e;
}

/// Why points of `o` cannot be added or deleted; "" when they can.
std::string countProblem(const SwpObject& o, const CountRule& rule) {
    if (rule.step == 0) {
        const int fixed = kindInfo(o.kind).fixedPoints;
        return fixed > 0 ? labelOf(o) + " always has " + std::to_string(fixed) + " control points"
                         : labelOf(o) + " has no control points";
    }
    if (o.knotMode == KnotMode::Explicit || !o.weights.empty())
        return labelOf(o) + " has a knots= or weights= list, which would have to change too: edit it in the file";
    return "";
}

/// The points of an edit as the shortest decimals within two units in the
/// last place of each coordinate: a point computed from others keeps what
/// the arithmetic meant (1.6, not the 1.5999999999999999 of 1.2 + 2 * 0.2),
/// and moves by no more than its rounding.
PointEdit tidied(PointEdit e) {
    for (Point3& p : e.points)
        for (int k = 0; k < 3; ++k) {
            const double a = std::abs(p[k]);
            p[k] = shortestWithin(p[k], 2.0 * (std::nextafter(a, std::numeric_limits<double>::infinity()) - a));
        }
    return e;
}

}  // namespace

PointEdit addPointsAfter(const SwpObject& o, std::size_t point) {
    const CountRule rule = countRule(o);
    if (const std::string why = countProblem(o, rule); !why.empty()) return refused(why);
    const std::vector<Point3>& cp = o.points;
    const std::size_t n = cp.size();
    if (point >= n || n < 2) return refused("no such control point");
    PointEdit e;
    const bool last = rule.bezier || rule.step == 1 ? point == n - 1 : point / 2 == n / 2 - 1;
    if (rule.bezier) {
        const std::size_t p = rule.step;
        if (last) {
            // A piece along the end tangent, its points equally spaced: C1.
            const Vec3 d = cp[n - 1] - cp[n - 2];
            e.first = n;
            for (std::size_t j = 1; j <= p; ++j) e.points.push_back(cp[n - 1] + double(j) * d);
            e.select = n + p - 1;
            return tidied(std::move(e));
        }
        return splitPiece(o, std::min(point / p, (n - 1) / p - 1), 0.5);
    }
    if (rule.step == 2) {  // Hermite: items P0 m0 P1 m1 ...
        const std::size_t j = point / 2;
        const Point3 p0 = cp[2 * j];
        const Vec3 m0 = cp[2 * j + 1];
        e.first = 2 * j + 2;
        e.select = 2 * j + 2;
        if (last) {
            e.points = {p0 + m0, m0};
            return tidied(std::move(e));
        }
        const Point3 p1 = cp[2 * j + 2];
        const Vec3 m1 = cp[2 * j + 3];
        // H(1/2) and H'(1/2) of the cubic Hermite piece; the new pieces span
        // half the parameter, so the tangent there is halved.
        const Point3 mid = 0.5 * (p0 + p1) + 0.125 * (m0 - m1);
        const Vec3 tangent = 1.5 * (p1 - p0) - 0.25 * (m0 + m1);
        e.points = {mid, 0.5 * tangent};
        return tidied(std::move(e));
    }
    e.first = point + 1;
    e.select = point + 1;
    e.points = {last ? cp[n - 1] + (cp[n - 1] - cp[n - 2]) : 0.5 * (cp[point] + cp[point + 1])};
    return tidied(std::move(e));
}

PointEdit splitPiece(const SwpObject& o, std::size_t piece, double t) {
    const CountRule rule = countRule(o);
    if (!rule.bezier)
        return refused(labelOf(o) + " is not a piecewise Bézier curve: only those split without changing shape here");
    if (!(t > 0.0 && t < 1.0)) return refused("t must lie inside (0, 1) to split a piece");
    const std::size_t p = rule.step;
    if ((piece + 1) * p >= o.points.size()) return refused("no such piece");
    BezierCurve<Point3> b;
    b.cp.assign(o.points.begin() + std::ptrdiff_t(piece * p), o.points.begin() + std::ptrdiff_t(piece * p + p + 1));
    const auto halves = splitAt(b, t);
    PointEdit e;
    e.first = piece * p;
    e.count = p + 1;
    e.points = halves.first.cp;
    e.points.insert(e.points.end(), halves.second.cp.begin() + 1, halves.second.cp.end());
    e.select = piece * p + p;
    // The piece's ends are the points they were; the new ones are tidied.
    const Point3 first = e.points.front(), last = e.points.back();
    e = tidied(std::move(e));
    e.points.front() = first;
    e.points.back() = last;
    return e;
}

PointEdit deletePoint(const SwpObject& o, std::size_t point) {
    const CountRule rule = countRule(o);
    if (const std::string why = countProblem(o, rule); !why.empty()) return refused(why);
    const std::size_t n = o.points.size();
    if (point >= n) return refused("no such control point");
    if (n < rule.minimum + rule.step)
        return refused(labelOf(o) + " keeps at least " + std::to_string(rule.minimum) + " control points" +
                       (rule.bezier ? " (one piece)" : ""));
    PointEdit e;
    e.count = rule.step;
    if (rule.bezier) {
        const std::size_t p = rule.step;
        const std::size_t joint = std::min((point + p / 2) / p * p, n - 1);  // the nearest joint
        e.first = joint == 0 ? 0 : joint == n - 1 ? n - p : joint - (p - 1) / 2;
    } else {
        e.first = rule.step == 2 ? point / 2 * 2 : point;
    }
    e.select = std::min(e.first, n - rule.step - 1);
    return e;
}

HandleType handleTypeAt(const ViewerState& state, const SwpModel& model, std::size_t object, std::size_t joint) {
    const auto it = state.handleTypes.find({object, joint});
    return it != state.handleTypes.end() ? it->second : handleTypeOf(model.objects[object], joint);
}

double snapStepFor(const SwpModel& model) {
    const Box3 b = modelBounds(model);
    const double extent = b.empty() ? 0.0 : std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z});
    if (!(extent > 0.0) || !std::isfinite(extent)) return 0.1;
    // Of 1, 2, 5 times 10^k, the one nearest extent / 20 (in ratio).
    const double target = extent / 20.0;
    const double decade = std::pow(10.0, std::floor(std::log10(target)));
    double best = decade;
    for (const double m : {1.0, 2.0, 5.0, 10.0})
        if (std::abs(std::log(m * decade / target)) < std::abs(std::log(best / target))) best = m * decade;
    return best;
}

std::string windowTitle(const std::string& path, bool dirty) {
    const std::size_t slash = path.find_last_of('/');
    std::string title = slash == std::string::npos ? path : path.substr(slash + 1);
    if (dirty) title += '*';
    if (slash != std::string::npos) title += " (" + (slash == 0 ? std::string("/") : path.substr(0, slash)) + ")";
    return title + " - swept view";
}

ViewerState initialState(const SwpModel& model, Viewport viewport) {
    ViewerState s;
    s.viewport = viewport;
    s.snapStep = snapStepFor(model);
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
    state.handleTypes.clear();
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

std::vector<std::optional<ProfilePlacement>> viewerPlacements(const SwpModel& model, const ViewerState& state) {
    std::vector<std::optional<ProfilePlacement>> out(model.objects.size());
    if (state.canvas2D) return out;
    std::vector<std::size_t> hidden;
    for (std::size_t i = 0; i < state.visible.size(); ++i)
        if (!state.visible[i]) hidden.push_back(i);
    const BuildOptions build = displayBuildOptions(state);
    for (std::size_t i = 0; i < model.objects.size(); ++i)
        if (isCurve(model.objects[i].kind)) out[i] = profilePlacement(model, i, build, hidden);
    return out;
}

namespace {

/// The control point under the pointer, among the points where they are
/// drawn (profiles on their surfaces, `placements`: viewerPlacements).
std::optional<Pick> pickDrawn(const ViewerState& state, const SwpModel& model, glm::dvec2 at,
                              const std::vector<std::optional<ProfilePlacement>>& placements) {
    const PointPlacement place = [&](std::size_t object, const Point3& p) {
        return object < placements.size() && placements[object] ? placeProfilePoint(*placements[object], p) : p;
    };
    return pickControlPoint(model, state.camera, at, state.viewport, kPickRadiusPixels, &state.visible, place);
}

/// Leaves the 2D canvas (for a key that turns the camera); whether the
/// camera to come is orthographic: as the 3D view was before the canvas.
bool leave2D(ViewerState& state) {
    if (!state.canvas2D) return state.camera.orthographic;
    state.canvas2D = false;
    return state.cameraBefore2D.orthographic;
}

}  // namespace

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
            const std::vector<std::optional<ProfilePlacement>> placements =
                state.display.controls ? viewerPlacements(model, state)
                                       : std::vector<std::optional<ProfilePlacement>>{};
            if (state.display.controls) pick = pickDrawn(state, model, at, placements);
            if (pick && session.beginDrag(pick->ref)) {
                select(state, model, pick->ref);
                state.dragJoint = jointOf(model.objects[pick->ref.object], pick->ref.point);
                state.dragHandles =
                    state.dragJoint ? handleTypeAt(state, model, pick->ref.object, *state.dragJoint) : HandleType::Free;
                state.dragOrigin = handleOf(model.objects[pick->ref.object], pick->ref.point);
                state.dragPlacement = placements[pick->ref.object];
                state.gesture = Gesture::DragPoint;
            } else {
                state.gesture = state.canvas2D ? Gesture::Pan : Gesture::Orbit;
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
                std::optional<Point3> p;
                if (planar && state.dragPlacement) {
                    const ProfilePlacement& placement = *state.dragPlacement;
                    p = dragPlacedPoint(
                        state.camera, state.dragOrigin,
                        [&](const Point3& q) { return placeProfilePoint(placement, q); }, state.pressAt, at,
                        state.viewport);
                } else {
                    p = dragPoint(state.camera, state.dragOrigin, state.pressAt, at, state.viewport, planar);
                }
                if (p) {
                    const SwpObject& o = model.objects[ref.object];
                    const Point3 from = o.points[ref.point];
                    if (!e.ctrl) {
                        session.dragTo(itemFromHandle(o, ref.point, *p));
                    } else if (isTangentItem(o, ref.point)) {
                        // A tangent's handle snaps, not the tangent.
                        *p = glm::round(*p / state.snapStep) * state.snapStep;
                        session.dragTo(itemFromHandle(o, ref.point, *p));
                    } else {
                        session.dragTo(*p, state.snapStep);
                    }
                    // The joint's other points follow the point as it now is.
                    if (state.dragJoint)
                        for (const LinkedMove& m :
                             linkedMoves(o, *state.dragJoint, ref.point, from, o.points[ref.point], state.dragHandles))
                            session.dragAlong(m.point, m.to);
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
            if (state.canvas2D) {
                fx.message = "the 2D canvas does not turn (2 leaves it)";
                break;
            }
            orbit(state.camera, e.x, e.y);
            break;
        case Type::Pan:
            pan(state.camera, e.x, e.y, state.viewport.height);
            break;
        case Type::Zoom:
            zoom(state.camera, e.amount);
            break;
        case Type::Pick: {
            const auto pick = pickDrawn(state, model, at, viewerPlacements(model, state));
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
        case Type::Answer:
            if (!state.confirmingQuit) {
                fx.message = "no question to answer";
                break;
            }
            if (e.answer == QuitAnswer::Cancel) {
                state.confirmingQuit = false;
                fx.message = "kept the unsaved edits";
            } else if (e.answer == QuitAnswer::Discard) {
                fx.quit = true;
                fx.message = "discarded the unsaved edits";
            } else {
                const SaveResult r = saveLive(live);
                fx.quit = r.ok;
                fx.message = r.ok ? "saved " + session.path() : "cannot save: " + r.error;
            }
            break;
        case Type::SetCoordinate: {
            if (!state.selected) {
                fx.message = "no point selected to set " + std::string(1, char('x' + e.count)) + " of";
                break;
            }
            if (e.count == 2 && isPlanarCurve(model.objects[state.selected->object].kind)) {
                fx.message = "a point of a 2D curve has no z";
                break;
            }
            // A Hermite tangent is typed as the tangent, as the file writes it.
            if (session.setCoordinate(*state.selected, e.count, e.amount)) {
                fx.geometryChanged = true;
                fx.message = "set a coordinate";
            }
            break;
        }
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
                case ViewerKey::ResetView: {
                    const bool was2D = state.canvas2D;  // then the grid changes
                    const bool ortho = leave2D(state);
                    state.camera =
                        frameBox(modelBounds(model), kHomeAzimuthDeg, kHomeElevationDeg, aspectOf(state.viewport));
                    state.camera.orthographic = ortho;
                    fx.geometryChanged = was2D;
                    break;
                }
                case ViewerKey::Orthographic:
                    fx.geometryChanged = false;
                    if (state.canvas2D) {
                        fx.message = "the 2D canvas is orthographic (2 leaves it)";
                        break;
                    }
                    state.camera.orthographic = !state.camera.orthographic;
                    fx.message = state.camera.orthographic ? "orthographic" : "perspective";
                    break;
                case ViewerKey::Canvas2D:
                    if (state.canvas2D) {
                        state.camera = state.cameraBefore2D;
                        state.canvas2D = false;
                        fx.message = "3D view";
                        break;
                    }
                    state.cameraBefore2D = state.camera;
                    state.canvas2D = true;
                    state.camera =
                        frameBox(modelBounds(model), 0.0, 0.0, aspectOf(state.viewport), 0.05, state.camera.fovyDeg);
                    state.camera.orthographic = true;
                    fx.message = "2D canvas: the xy-plane";
                    break;
                case ViewerKey::ViewFront:
                case ViewerKey::ViewSide:
                case ViewerKey::ViewTop: {
                    const bool was2D = state.canvas2D;  // then the grid changes
                    const bool ortho = leave2D(state);
                    const double azimuth = e.key == ViewerKey::ViewSide ? 90.0 : 0.0;
                    const double elevation = e.key == ViewerKey::ViewTop ? 90.0 : 0.0;
                    state.camera = frameBox(modelBounds(model), azimuth, elevation, aspectOf(state.viewport), 0.05,
                                            state.camera.fovyDeg);
                    // frameBox keeps the elevation off the pole; straight down
                    // is well defined (right() does not depend on the
                    // elevation, up = right x forward = -z there), and the
                    // bounding-sphere fit is the same at any angle.
                    state.camera.elevationDeg = elevation;
                    state.camera.orthographic = ortho;
                    fx.geometryChanged = was2D;
                    break;
                }
                case ViewerKey::FrameSelection:
                case ViewerKey::FrameAll: {
                    const Box3 box = e.key == ViewerKey::FrameAll ? modelBounds(model) : selectionBounds(model, state);
                    const bool ortho = state.camera.orthographic;
                    state.camera = frameBox(box, state.camera.azimuthDeg, state.camera.elevationDeg,
                                            aspectOf(state.viewport), 0.05, state.camera.fovyDeg);
                    state.camera.orthographic = ortho;
                    fx.geometryChanged = false;
                    break;
                }
                case ViewerKey::Grid:
                    d.grid = !d.grid;
                    break;
                case ViewerKey::Comb:
                    d.comb = !d.comb;
                    break;
                case ViewerKey::Tangents:
                    d.tangents = !d.tangents;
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
                case ViewerKey::AddPoint:
                case ViewerKey::DeletePoint:
                case ViewerKey::Split: {
                    if (!state.selected) {
                        fx.message = "select a control point first";
                        break;
                    }
                    const PointRef ref = *state.selected;
                    const SwpObject& o = model.objects[ref.object];
                    const bool adding = e.key != ViewerKey::DeletePoint;
                    const PointEdit edit = e.key == ViewerKey::Split      ? splitPiece(o, state.piece, state.t)
                                           : e.key == ViewerKey::AddPoint ? addPointsAfter(o, ref.point)
                                                                          : deletePoint(o, ref.point);
                    const std::size_t added = edit.points.size(), removed = edit.count, piece = state.piece;
                    const EditResult r = edit.error.empty()
                                             ? session.replacePoints(ref.object, edit.first, edit.count, edit.points)
                                             : EditResult{false, edit.error};
                    if (!r.ok) {
                        fx.message = std::string(e.key == ViewerKey::Split ? "cannot split: "
                                                 : adding                  ? "cannot add: "
                                                                           : "cannot delete: ") +
                                     r.error;
                        break;
                    }
                    select(state, session.model(), {ref.object, edit.select});
                    // Joints moved with the points: their types are found again.
                    for (auto it = state.handleTypes.begin(); it != state.handleTypes.end();)
                        it = it->first.first == ref.object ? state.handleTypes.erase(it) : std::next(it);
                    fx.message =
                        e.key == ViewerKey::Split
                            ? "split piece " + std::to_string(piece) + " at t = " + shortestText(state.t)
                        : adding ? "added " + std::to_string(added - removed) + " control point" +
                                       (added - removed == 1 ? "" : "s")
                                 : "deleted " + std::to_string(removed) + " control point" + (removed == 1 ? "" : "s");
                    break;
                }
                case ViewerKey::HandleType: {
                    const std::optional<std::size_t> joint =
                        state.selected ? jointOf(model.objects[state.selected->object], state.selected->point)
                                       : std::nullopt;
                    if (!joint) {
                        fx.message = "select a joint of a Bézier curve, or a handle next to one";
                        break;
                    }
                    const std::size_t object = state.selected->object;
                    const HandleType now = handleTypeAt(state, model, object, *joint);
                    const HandleType next = now == HandleType::Aligned    ? HandleType::Mirrored
                                            : now == HandleType::Mirrored ? HandleType::Free
                                                                          : HandleType::Aligned;
                    state.handleTypes[{object, *joint}] = next;
                    // Made so at once: the other handle follows the selected one
                    // (the one after the joint when the joint is selected).
                    const std::size_t lead = state.selected->point == *joint - 1 ? *joint - 1 : *joint + 1;
                    const Point3 leadAt = model.objects[object].points[lead];
                    if (session.beginDrag({object, lead})) {
                        for (const LinkedMove& m :
                             linkedMoves(model.objects[object], *joint, lead, leadAt, leadAt, next))
                            session.dragAlong(m.point, m.to);
                        session.endDrag();
                    }
                    fx.message = std::string("handles ") + nameOf(next);
                    break;
                }
                case ViewerKey::Quit:
                    fx.geometryChanged = false;
                    if (state.confirmingQuit) {
                        state.confirmingQuit = false;  // a second Esc cancels the question
                        fx.message = "kept the unsaved edits";
                    } else if (session.dirty()) {
                        state.confirmingQuit = true;
                        fx.message = "unsaved edits: save, discard or cancel?";
                    } else {
                        fx.quit = true;
                    }
                    break;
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
