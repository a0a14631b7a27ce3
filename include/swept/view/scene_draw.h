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
#include "swept/surface/revolve.h"
#include "swept/view/camera.h"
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
    bool grid = true;       ///< a ground grid under the model, across the up axis
    bool axes = true;       ///< x (red), y (green), z (blue): a gizmo in a corner
    /// Faces seen from behind in orange, so that the side the normals point
    /// to shows everywhere. Without it back faces look like front faces, and
    /// orange marks only the faces the mesh checks find inverted or
    /// misoriented.
    bool orientation = false;
    bool shadow = true;  ///< a soft shadow on the ground under the model
};

/// Parses "surfaces,wireframe,frames": exactly the named layers are shown
/// (so a list without `shadow` turns the shadow off).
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
    Rgba surfaceBack{0.86f, 0.30f, 0.18f, 1.0f};  ///< orange: a wrongly oriented face, or a back face
    Rgba shadow{0.0f, 0.0f, 0.0f, 0.45f};         ///< the shadow's colour and opacity at its darkest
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
    /// Vertex normals, as a multiple of the mesh's median edge length.
    double normalLength = 1.0;
    /// At most this many normals per mesh, every k-th of its vertices.
    std::size_t maxNormals = 2000;
    /// The world's up axis: the ground (grid and shadow) lies across it,
    /// below the model's box.
    UpAxis up = UpAxis::Y;
    /// Draw each profile curve, with its control points, where its surface
    /// places it (profilePlacement) instead of where its points are. Off by
    /// default: whoever turns it on must pick and drag the points where they
    /// are drawn (swept render; the viewer outside its 2D canvas, through
    /// viewerPlacements).
    bool placeProfiles = false;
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

/// Faces (indices of triangles) whose orientation is wrong, as the mesh
/// checks see it: faces whose winding disagrees with their vertex normals
/// (checkMesh's inverted faces); where there are none, the faces on an edge
/// that two triangles run the same way along (misoriented edges), since
/// which of the two is wrong cannot be told. Empty for a sound mesh.
[[nodiscard]] std::vector<std::size_t> orientationFaults(const Mesh& mesh);

/// Moves the faces of `mesh` listed into a mesh of their own, added to the
/// list, orange on both sides (palette.surfaceBack), so that they show
/// whichever way they are seen.
void markOrientationFaults(DrawList& list, std::size_t mesh, const std::vector<std::size_t>& faces,
                           const DrawPalette& palette);

/// Where a profile curve is drawn: on the first surface that uses it as its
/// profile, as that surface's builder places it (the plane of the revolution
/// at angle 0 about the model's axis; the gcyl's first sweep frame).
struct ProfilePlacement {
    std::size_t surface = 0;  ///< the object that places it
    bool revolution = true;
    Axis axis = Axis::Y;  ///< a srev's axis
    Vec3 direction{0.0};  ///< a srev's axis of any direction (axis=dx,dy,dz), or zero
    Frame frame;          ///< a gcyl's first sweep frame
};

/// The placement of a curve object, or nullopt for a curve no surface uses
/// as its profile (drawn where it is) or whose surface is hidden.
[[nodiscard]] std::optional<ProfilePlacement> profilePlacement(const SwpModel& model, std::size_t curve,
                                                               const BuildOptions& build,
                                                               const std::vector<std::size_t>& hidden = {});

/// A profile point (its xy) where the placement puts it.
[[nodiscard]] Point3 placeProfilePoint(const ProfilePlacement& placement, const Point3& p) noexcept;

/// Builds the draw list of a model: each visible surface (srev, gcyl) is
/// built and checked (a surface that fails to build is left out and
/// reported); each visible curve is sampled with its frames (sampleCurve,
/// so --frames and compat apply); control points and polygons of the visible
/// curves; vertex normals (at most maxNormals per mesh, as long as the
/// mesh's median edge); the grid and a soft shadow on the ground under the
/// model's box, and the axes gizmo. With placeProfiles a profile curve is
/// drawn, with its control points, where its surface places it
/// (profilePlacement). Faces the checks find inverted or misoriented are
/// orange (markOrientationFaults); with show.orientation every back face is.
/// Frame lengths scale with the box of the model. The selected object is
/// drawn in the highlight colour and its selected control point larger, in
/// its own colour.
///
/// Item order is stable for a model of the same shape (an edited control
/// point keeps every slot), so that a Renderer re-upload reuses buffers.
[[nodiscard]] SceneDraw buildSceneDraw(const SwpModel& model, const BuildOptions& build,
                                       const DrawOptions& options = {});

}  // namespace swept
