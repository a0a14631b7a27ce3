// The viewer's state and how input changes it: camera, display toggles,
// selection, point drags, de Casteljau mode. Pure logic; the window only
// turns this state into pictures.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "swept/scene/build.h"
#include "swept/view/camera.h"
#include "swept/view/control_handles.h"
#include "swept/view/input_script.h"
#include "swept/view/live_model.h"
#include "swept/view/pick.h"
#include "swept/view/scene_draw.h"

namespace swept {

/// What the s key cycles through (the course's viewer: none, smooth,
/// wireframe with normals).
enum class SurfaceMode { None, Smooth, WireframeNormals };

/// The layers shown.
struct DisplayOptions {
    SurfaceMode surfaceMode = SurfaceMode::Smooth;
    bool surfaces = true;
    bool wireframe = false;
    bool normals = false;
    bool curves = true;
    bool frames = false;
    bool controls = true;
    bool grid = true;
    bool comb = false;      ///< curvature combs of the visible curves
    bool tangents = false;  ///< unit tangent vectors along the visible curves
};

/// Steps the surface mode on and sets surfaces / wireframe / normals to match.
void cycleSurfaceMode(DisplayOptions& display) noexcept;

/// The starting view: azimuth and elevation of the camera that space resets to.
inline constexpr double kHomeAzimuthDeg = 30.0;
inline constexpr double kHomeElevationDeg = 20.0;
/// Camera turn per pixel of a left drag.
inline constexpr double kOrbitDegreesPerPixel = 0.4;
/// Zoom per wheel notch.
inline constexpr double kZoomPerNotch = 1.12;
/// How far (pixels) from a control point a click still picks it.
inline constexpr double kPickRadiusPixels = 10.0;
/// Seconds of one sweep of t from 0 to 1 while playing.
inline constexpr double kPlaySeconds = 4.0;

struct ViewerState {
    OrbitCamera camera;
    Viewport viewport{1280.0, 800.0};
    DisplayOptions display;
    std::vector<bool> visible;  ///< per object of the model; missing entries are visible
    /// Per object: STEPS used for display instead of the model's (0: the model's).
    std::vector<std::uint32_t> stepsOverride;
    std::optional<FrameMode> frames;  ///< overrides every frames= for display
    std::optional<PointRef> selected;

    // The pointer gesture in progress.
    enum class Gesture { None, Orbit, Pan, DragPoint };
    Gesture gesture = Gesture::None;
    glm::dvec2 pressAt{0.0};
    glm::dvec2 last{0.0};
    Point3 dragOrigin{0.0};
    /// Where the dragged point is drawn (a profile on its surface), found at
    /// the press: it does not depend on the profile's own points, so it
    /// holds for the whole drag.
    std::optional<ProfilePlacement> dragPlacement;

    /// The handle type of each Bézier joint set with the h key, by (object,
    /// joint); a joint without an entry is what handleTypeOf finds.
    std::map<std::pair<std::size_t, std::size_t>, HandleType> handleTypes;
    /// Of the drag in progress: the joint the dragged point belongs to and
    /// how its handles follow.
    std::optional<std::size_t> dragJoint;
    HandleType dragHandles = HandleType::Free;

    /// The 2D canvas: the xy-plane seen face on (from +z), orthographic, a
    /// grid in that plane at snapStep; a left drag off the points pans, the
    /// camera never turns. cameraBefore2D is the camera to go back to.
    bool canvas2D = false;
    OrbitCamera cameraBefore2D;

    /// Esc (or closing the window) with unsaved edits asks "save, discard or
    /// cancel?": true while the question waits for its answer.
    bool confirmingQuit = false;
    /// The grid that a drag with Control held snaps coordinates to (model
    /// units; snapStepFor).
    double snapStep = 0.1;

    // de Casteljau mode: the selected object's piece, at t.
    bool deCasteljau = false;
    std::size_t piece = 0;
    double t = 0.5;
    bool playing = false;
};

/// What the window must do after an event.
struct Effects {
    bool geometryChanged = false;  ///< the model or a display setting changed: rebuild the draw list
    bool quit = false;
    std::optional<std::string> screenshot;  ///< write a PNG here ("" : a default name)
    int frames = 0;                         ///< frames to draw before the next scripted event
    std::string message;                    ///< a status line ("saved model.swp", an error)
};

/// A box holding every object of the model: control points of curves,
/// circles, and the extent of each surface (revolved profiles, swept
/// sections), from control points (each curve lies in their convex hull).
[[nodiscard]] Box3 modelBounds(const SwpModel& model);

/// The box of the selected object (or all when nothing is selected).
[[nodiscard]] Box3 selectionBounds(const SwpModel& model, const ViewerState& state);

/// The snapping grid for a model: the 1, 2, 5 × 10^k step nearest a
/// twentieth of the largest extent of modelBounds (0.1 for a model 2 wide).
[[nodiscard]] double snapStepFor(const SwpModel& model);

/// The window's title: the file's name, "*" when it has unsaved edits, and
/// the folder it is in: "vase.swp* (examples) - swept view".
[[nodiscard]] std::string windowTitle(const std::string& path, bool dirty);

/// An edit of the number of a curve's control points: points [first,
/// first + count) become `points`; `select` is the point to select after it.
/// `error` (and nothing else) when the kind's rule does not allow it.
struct PointEdit {
    std::size_t first = 0;
    std::size_t count = 0;
    std::vector<Point3> points;
    std::size_t select = 0;
    std::string error;
};

/// Adding after control point `point`, by the kind's rule (the kinds table,
/// swept/scene/object_kinds.h):
/// - piecewise Bézier (bez2, bez3, bezier of degree p): a piece, p points.
///   Inside the curve the piece holding the point is split in two at its
///   middle by de Casteljau subdivision (the shape does not change); at the
///   last point a piece continues the curve along its end tangent (C1).
/// - Hermite: a point and its tangent, the piece's middle and half its
///   tangent there (after the last pair: one tangent further on).
/// - B-splines, Catmull-Rom, interpolating splines: one point, halfway to
///   the next (after the last: as far again beyond it).
/// Not for kinds of a fixed count (conic2), circles and surfaces, nor for
/// curves with knots= or weights= lists (which would have to change too).
[[nodiscard]] PointEdit addPointsAfter(const SwpObject& object, std::size_t point);

/// Deleting control point `point` by the kind's rule: a Bézier curve loses
/// the piece at the joint nearest the point (the joint and its two handles
/// for a cubic: p points of degree p), a Hermite spline the point with its
/// tangent, the others the point; never below the kind's minimum (one
/// piece; p + 1 points of degree p; 4 for the course's B-splines; 2 pairs
/// of a Hermite spline; 2 points through which a spline passes).
[[nodiscard]] PointEdit deletePoint(const SwpObject& object, std::size_t point);

/// Splitting piece `piece` of a piecewise Bézier curve (bez2, bez3,
/// bezier2/3 of degree p) at t in (0, 1) by de Casteljau subdivision: its
/// p + 1 points become the 2p + 1 of the two halves, the shape unchanged
/// (left(u) = B(t u), right(u) = B(t + (1 - t) u)). `select` is the new
/// joint. Other kinds refuse: their pieces cannot be split without changing
/// their knots or the curve.
[[nodiscard]] PointEdit splitPiece(const SwpObject& object, std::size_t piece, double t);

/// The handle type of a joint: as set in state.handleTypes, else as the
/// points are now (handleTypeOf).
[[nodiscard]] HandleType handleTypeAt(const ViewerState& state, const SwpModel& model, std::size_t object,
                                      std::size_t joint);

/// A fresh state for a model: everything visible, the home view framing it.
[[nodiscard]] ViewerState initialState(const SwpModel& model, Viewport viewport);

/// Brings the per-object vectors and the selection in line with a model
/// that was reloaded (a different shape drops what no longer exists).
void fitToModel(ViewerState& state, const SwpModel& model);

/// The model as displayed: the session's model with stepsOverride applied.
[[nodiscard]] SwpModel displayModel(const SwpModel& model, const ViewerState& state);

/// Build options for display (frames override).
[[nodiscard]] BuildOptions displayBuildOptions(const ViewerState& state);

/// Where the viewer draws each object's points, one entry per object: a
/// profile on its surface (profilePlacement) in the 3D view; nullopt, where
/// they are, for the other objects, for the profiles of hidden surfaces and
/// on the 2D canvas (which shows the curves in their own plane).
[[nodiscard]] std::vector<std::optional<ProfilePlacement>> viewerPlacements(const SwpModel& model,
                                                                            const ViewerState& state);

/// Applies one event to the state and the model: camera gestures, picks and
/// drags (a drag is one undo step; with ctrl it snaps to snapStep), keys,
/// undo / redo / save, typed coordinates of the selected point.
///
/// Quitting: the Quit key quits at once when there are no unsaved edits;
/// otherwise it sets confirmingQuit and nothing else happens until an
/// Answer: Save saves and quits (a failed save keeps the question and says
/// why), Discard quits leaving the file as it is, Cancel (or Quit again)
/// closes the question and keeps the edits. A script's Quit event stops at
/// once.
Effects applyEvent(ViewerState& state, LiveModel& live, const InputEvent& event);

/// Advances time by `seconds`: moves t while playing.
void advanceTime(ViewerState& state, double seconds) noexcept;

}  // namespace swept
