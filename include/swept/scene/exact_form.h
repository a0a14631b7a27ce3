// The exact geometry of a model's objects: the NURBS curves and surfaces
// that their meshes approximate, for the exact-geometry writers (STEP and
// IGES, io/step.h and io/iges.h).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "swept/curve/nurbs.h"
#include "swept/math/up_axis.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_model.h"
#include "swept/surface/nurbs_surface.h"

namespace swept {

/// The exact form of one object: its curve, or its surfaces, as NURBS in
/// model coordinates (2D curves and profiles in the plane z = 0), on the
/// parameters the builder evaluates them at.
struct ExactForm {
    std::string name;                    ///< the object's name, "" for an anonymous one
    std::vector<Nurbs> curves;           ///< a curve object: its one curve
    std::vector<NurbsSurface> surfaces;  ///< a surface object: its surfaces (one per patch of a patch or bpt)
    /// Why the object has no exact form ("" when it has one): a sweep or a
    /// screw without a tolerance or not within it, a loft whose sections do
    /// not loft.
    std::string none;
    /// What of the object's mesh the form leaves out ("" when nothing): the
    /// planar caps a mesh closes its ends with.
    std::string omitted;

    /// For a sweep or a screw, which have no exact NURBS form: the distance
    /// within which the surfaces approximate it, and the largest distance
    /// measured (at most half the tolerance); 0 for an exact form.
    double tolerance = 0.0;
    double deviation = 0.0;

    [[nodiscard]] bool exists() const noexcept { return none.empty(); }
    [[nodiscard]] bool approximated() const noexcept { return tolerance > 0.0; }
};

/// The exact form of object `index` of the model, as buildSurface and
/// sampleObject see it under `options` (its convention):
/// - a bspline or nurbs: nurbsOfObject, its own knots and weights; every
///   other curve: nurbsOfChain of chainOfObject (the course's cubics, the
///   interpolating splines and a circ's four rational quarters joined at
///   their breaks, on the same parameter);
/// - srev: revolveNurbs of its profile's exact curve about the axis the mesh
///   turns it about (axis=, or axis=dx,dy,dz in swept's convention, with the
///   profile stood up as revolveProfile places it) by its angle (a whole
///   turn for turns >= 1 or the course's convention; negative turns turn
///   about the reversed axis); a screw (pitch= with swept's convention) has
///   no rational form (a helix is transcendental) and gives none;
/// - patch and bpt: each Bézier patch as a NURBS surface on [0, 1]²;
///   nsurf: surfaceOfObject; loft: loftOfObject's surface; extrude: each
///   contour's wall, the exact curve ruled to its copy at the depth (degree 1
///   along z);
/// - gcyl: a sweep along moving frames is not a NURBS surface; with a
///   tolerance > 0, the surfaces that its profile's (and each hole's)
///   control points trace through the frames its mesh converges to as the
///   sweep's samples grow dense (rotation-minimizing frames carried by
///   double reflection, the course's recursion by the same from its first
///   frame, Frenet's exactly; scaled and twisted as the mesh), each path a
///   cubic B-spline in the sweep curve's parameter, C0 at the curve's
///   breaks: one surface per stretch between corners of the curve, and at
///   each corner the ruled band between the arriving and leaving rings.
///   Otherwise none.
/// The paths of an approximation are fitted at dense samples to within half
/// the tolerance (surface/path_fit.h: the surface is as close as its worst
/// path); none, saying so, if they cannot be. Caps that the mesh adds
/// (srev, gcyl, loft, extrude) are named in `omitted`.
[[nodiscard]] ExactForm exactFormOf(const SwpModel& model, std::size_t index, const BuildOptions& options = {},
                                    double tolerance = 0.0);

/// The forms of the model's objects, index for index, as a STEP or IGES
/// file holds them: exactFormOf each named object (an anonymous one's form
/// is left empty), a sweep or a screw approximated within its tolerance
/// (tolerance=, or the options' override), by default 1e-6 of the model's
/// size: the diagonal of the box around the control points of every form,
/// the approximated ones fitted coarsely for it first.
[[nodiscard]] std::vector<ExactForm> namedExactForms(const SwpModel& model, const BuildOptions& options = {});

/// The form turned and scaled as orientForExport (mesh/mesh_export.h) turns
/// and scales a mesh: every control point, weights unchanged (a rotation
/// and a scale are affine: the NURBS stays exact).
void orientForExport(ExactForm& form, UpAxis drawnUp, UpAxis targetUp, double scale) noexcept;

/// The exact curve of a curve object (the curve of exactFormOf).
[[nodiscard]] Nurbs exactCurveOf(const SwpObject& curve);

}  // namespace swept
