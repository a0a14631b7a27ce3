// Input for the viewer as data: the keys it knows, the events a window or a
// script produces, and the script format (`swept view --script FILE`).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swept/scene/swp_model.h"

namespace swept {

/// The viewer's key commands (docs/viewer.md lists the keys).
enum class ViewerKey {
    Curves,          ///< c: curves and their frames on / off
    Controls,        ///< p: control points and polygons on / off
    SurfaceMode,     ///< s: surfaces none -> smooth -> wireframe + normals
    ResetView,       ///< space: the starting view of the whole model
    FrameSelection,  ///< f: frame the selected object (all when none)
    FrameAll,        ///< z: frame the whole model, keeping the angles
    Grid,            ///< g: grid and axes on / off
    Wireframe,       ///< w: wireframe on / off
    Normals,         ///< n: vertex normals on / off
    DeCasteljau,     ///< d: de Casteljau construction of the selected piece on / off
    Play,            ///< t: play / pause the construction's t
    Screenshot,      ///< o or F12: write a PNG
    Undo,            ///< ctrl+z
    Redo,            ///< ctrl+y or ctrl+shift+z
    Save,            ///< ctrl+s
    Quit,            ///< esc: quit; with unsaved edits, ask first (save, discard, cancel)
    AddPoint,        ///< insert: add control points after the selected one (a piece, or one point)
    DeletePoint,     ///< delete, backspace: delete the selected control point (a Bézier curve: its joint's piece)
    HandleType,      ///< h: the selected Bézier joint's handles: aligned -> mirrored -> free
    Split,           ///< k: split the selected curve's piece at the de Casteljau t
    ViewFront,       ///< 1: from +z, the xy-plane face on (azimuth 0, elevation 0), whole model framed
    ViewSide,        ///< 3: from +x (azimuth 90, elevation 0), whole model framed
    ViewTop,         ///< 7: from +y, straight down (azimuth 0, elevation 90), whole model framed
    Orthographic,    ///< 5: orthographic / perspective projection
    Canvas2D,        ///< 2: the 2D canvas (the xy-plane face on, orthographic, no orbit) on / off
    Comb,            ///< b: curvature combs of the visible curves on / off
    Tangents,        ///< v: tangent vectors of the visible curves on / off
};

/// The answers to the question "unsaved edits: save, discard or cancel?"
/// that closing the viewer asks.
enum class QuitAnswer { Save, Discard, Cancel };

/// The key of a name as scripts write it ("c", "space", "f12", "ctrl+z");
/// nullopt for a name the viewer does not know.
[[nodiscard]] std::optional<ViewerKey> keyOfName(std::string_view name) noexcept;

/// The names keyOfName accepts, for messages: "c, p, s, space, ...".
[[nodiscard]] std::string keyNames();

enum class PointerButton { Left, Right, Middle };

/// One input event, from the window or a script, in the terms the viewer
/// reacts to. Pixels count from the top left of the window.
struct InputEvent {
    enum class Type {
        PointerDown,    ///< button pressed at (x, y); `shift` held
        PointerMove,    ///< pointer now at (x, y)
        PointerUp,      ///< button released at (x, y)
        Scroll,         ///< wheel by `amount` notches (positive: away from the user, zooms in)
        Key,            ///< key command
        Orbit,          ///< turn the camera by (x, y) degrees of azimuth and elevation
        Pan,            ///< move the view by (x, y) pixels
        Zoom,           ///< divide the camera distance by `amount`
        Pick,           ///< select the control point nearest (x, y)
        Screenshot,     ///< write a PNG to `path`
        Frames,         ///< draw `count` frames before the next event
        Quit,           ///< stop at once (a script's quit; never asks)
        Answer,         ///< answer the quit question with `answer`
        SetCoordinate,  ///< set coordinate `count` (0 x, 1 y, 2 z) of the selected point to `amount`
    };
    Type type = Type::Frames;
    double x = 0.0;
    double y = 0.0;
    double amount = 0.0;
    PointerButton button = PointerButton::Left;
    bool shift = false;
    bool ctrl = false;  ///< Control held: a point drag snaps to the grid
    ViewerKey key = ViewerKey::Curves;
    std::string path;
    int count = 1;
    QuitAnswer answer = QuitAnswer::Cancel;
    int line = 0;  ///< script line, 0 for window events
};

/// Default number of motion events of a script's drag.
inline constexpr int kDefaultDragSteps = 10;

/// What parseInputScript found: the events in order, or errors at
/// file:line:column.
struct InputScript {
    std::vector<InputEvent> events;
    std::vector<Diagnostic> errors;
};

/// Parses a script: one command per line, '#' starts a comment, blank lines
/// are skipped.
///
///   orbit DX DY              turn by DX degrees of azimuth, DY of elevation
///   pan DX DY                move the view by DX, DY pixels
///   zoom F                   divide the distance by F (> 0)
///   key NAME                 a key command (keyOfName)
///   pick X Y                 select the control point nearest pixel (X, Y)
///   drag X0 Y0 X1 Y1 [STEPS] [ctrl]
///                            press the left button at (X0, Y0), move to
///                            (X1, Y1) in STEPS equal steps (default 10),
///                            release; with `ctrl` Control is held (snap)
///   set x|y|z VALUE          type a coordinate of the selected point
///   answer save|discard|cancel  answer the question an esc with unsaved
///                            edits asks
///   undo | redo | save       as ctrl+z, ctrl+y, ctrl+s
///   screenshot PATH          write a PNG of the view
///   frames N                 draw N frames (N >= 1)
///   quit                     stop (the script's end also stops)
///
/// A drag becomes PointerDown, STEPS PointerMove and PointerUp events.
/// Every error names its line and column.
[[nodiscard]] InputScript parseInputScript(std::string_view text, std::string_view fileName);

}  // namespace swept
