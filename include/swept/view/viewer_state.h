// The viewer's state and how input changes it: camera, display toggles,
// selection, point drags, de Casteljau mode. Pure logic; the window only
// turns this state into pictures.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "swept/scene/build.h"
#include "swept/view/camera.h"
#include "swept/view/input_script.h"
#include "swept/view/live_model.h"
#include "swept/view/pick.h"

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

/// A fresh state for a model: everything visible, the home view framing it.
[[nodiscard]] ViewerState initialState(const SwpModel& model, Viewport viewport);

/// Brings the per-object vectors and the selection in line with a model
/// that was reloaded (a different shape drops what no longer exists).
void fitToModel(ViewerState& state, const SwpModel& model);

/// The model as displayed: the session's model with stepsOverride applied.
[[nodiscard]] SwpModel displayModel(const SwpModel& model, const ViewerState& state);

/// Build options for display (frames override).
[[nodiscard]] BuildOptions displayBuildOptions(const ViewerState& state);

/// Applies one event to the state and the model: camera gestures, picks and
/// drags (a drag is one undo step), keys, undo / redo / save.
Effects applyEvent(ViewerState& state, LiveModel& live, const InputEvent& event);

/// Advances time by `seconds`: moves t while playing.
void advanceTime(ViewerState& state, double seconds) noexcept;

}  // namespace swept
