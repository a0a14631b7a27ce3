// From a model to a draw list: surfaces built and checked, curves sampled
// with their frames, control polygons, grid and axes. No GL.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "swept/mesh/check.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_model.h"
#include "swept/view/draw_list.h"

namespace swept {

/// The layers a picture shows (the command line's --show).
struct ShowLayers {
    bool surfaces = true;
    bool wireframe = false;
    bool normals = false;   ///< vertex normals as short lines
    bool curves = true;     ///< curves as polylines through their samples
    bool frames = false;    ///< N (red), B (green), T (blue) at each sample
    bool controls = false;  ///< control points and control polygons
    bool grid = true;       ///< a ground grid in the xz-plane under the model
    bool axes = true;       ///< x (red), y (green), z (blue) from the origin
};

/// Parses "surfaces,wireframe,frames": exactly the named layers are shown.
/// nullopt (with `error` naming the bad word) for an unknown name.
[[nodiscard]] std::optional<ShowLayers> parseShowLayers(const std::string& text, std::string& error);

/// Colours of the builder, fixed so that pictures are comparable.
struct DrawPalette {
    Rgba frameNormal{0.92f, 0.18f, 0.16f, 1.0f};    ///< N: red
    Rgba frameBinormal{0.20f, 0.80f, 0.22f, 1.0f};  ///< B: green
    Rgba frameTangent{0.22f, 0.40f, 0.95f, 1.0f};   ///< T: blue
    Rgba curve{0.95f, 0.85f, 0.35f, 1.0f};
    Rgba controlPolygon{0.55f, 0.58f, 0.62f, 1.0f};
    Rgba controlPoint{0.95f, 0.95f, 0.95f, 1.0f};
    Rgba normal{0.30f, 0.85f, 0.85f, 1.0f};
    Rgba highlight{1.0f, 0.62f, 0.10f, 1.0f};      ///< the selected object's curve / control polygon
    Rgba selectedPoint{1.0f, 0.25f, 0.85f, 1.0f};  ///< the selected control point
    Rgba surfaceFront{0.70f, 0.76f, 0.86f, 1.0f};
    Rgba surfaceSelected{0.93f, 0.80f, 0.55f, 1.0f};
    Rgba surfaceBack{0.86f, 0.30f, 0.18f, 1.0f};
    Rgba grid{0.36f, 0.37f, 0.40f, 1.0f};
    Rgba gridMajor{0.48f, 0.49f, 0.53f, 1.0f};
    Rgba axisX{0.90f, 0.25f, 0.25f, 1.0f};
    Rgba axisY{0.30f, 0.85f, 0.30f, 1.0f};
    Rgba axisZ{0.30f, 0.45f, 0.95f, 1.0f};
};

/// What to draw and how.
struct DrawOptions {
    ShowLayers show;
    /// Objects (indices into SwpModel::objects) not drawn; an index past the
    /// end of the model is ignored.
    std::vector<std::size_t> hidden;
    std::optional<std::size_t> selectedObject;  ///< highlighted object
    std::optional<std::size_t> selectedPoint;   ///< control point of the selected object
    /// Frame axes, as a fraction of the diagonal of the model's box.
    double frameLength = 0.04;
    /// Vertex normals, as a fraction of the diagonal of the model's box.
    double normalLength = 0.02;
    float controlPointPixels = 7.0f;
    DrawPalette palette;
    /// Check every surface's mesh (checkMesh + judge). The viewer turns this
    /// off while a point is being dragged, where the check would cost most of
    /// the frame, and checks again when the drag ends.
    bool checkMeshes = true;
};

/// What happened to one surface while the list was built.
struct SurfaceReport {
    std::size_t object = 0;
    MeshVerdict verdict;  ///< ok without failures when checks were off
    bool checked = false;
    std::string error;  ///< non-empty when the surface could not be built
};

/// A draw list and the surfaces' reports.
struct SceneDraw {
    DrawList list;
    std::vector<SurfaceReport> surfaces;
};

/// Builds the draw list of a model: each visible surface (srev, gcyl) is
/// built and checked (a surface that fails to build is left out and
/// reported); each visible curve is sampled with its frames (sampleCurve,
/// so --frames and compat apply); control points and polygons of the visible
/// curves; vertex normals; the grid under the model's box and the axes.
/// Frame and normal lengths scale with the box of the model. The selected
/// object is drawn in the highlight colour and its selected control point
/// larger, in its own colour.
///
/// Item order is stable for a model of the same shape (an edited control
/// point keeps every slot), so that a Renderer re-upload reuses buffers.
[[nodiscard]] SceneDraw buildSceneDraw(const SwpModel& model, const BuildOptions& build,
                                       const DrawOptions& options = {});

}  // namespace swept
