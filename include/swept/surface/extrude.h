// Straight extrusions: the region that closed planar contours bound, lifted
// into a solid of a given depth (lettering, a logo coin, a name plate).
#pragma once

#include <vector>

#include "swept/math/span.h"
#include "swept/sampling/curve_sample.h"
#include "swept/surface/cap.h"
#include "swept/surface/surface.h"

namespace swept {

/// Parameters of extrudeContours.
struct ExtrudeParams {
    double depth = 1.0;  ///< the solid runs from z = 0 to z = depth (> 0)
    FillRule rule = FillRule::NonZero;
    /// Flat caps at z = 0 and z = depth over the region the rule fills, so
    /// that the surface is closed; without them, only the walls.
    bool caps = true;
};

/// The contours (each a closed loop of samples in the plane z = 0: its last
/// sample at its first's position, as a sampled closed curve ends) extruded
/// along +z:
/// - a wall over every contour: for each sample (but those inside a straight
///   stretch, which add nothing) a vertex at z = 0 and one at
///   z = depth, quads between consecutive samples, its normal the contour's
///   normal in the plane at each sample (from the exact tangent), two
///   normals where the contour turns a corner (tangentIn and tangent
///   differ);
/// - walls face the side of their contour that the rule leaves empty (out
///   of the material: outward on an outline, into a hole), whichever way
///   the contour runs: the side is found by the winding number, under the
///   rule, of all the contours at a point just beside the contour;
/// - caps from fillContours over the contours' points, sharing the walls'
///   vertices, facing -z at the bottom and +z at the top.
/// The surface is closed when capped and the contours neither cross nor
/// touch (a crossing adds cap points that no wall has, which the mesh
/// checks report as open edges). Contours of fewer than three distinct
/// points are left out.
template <class Real>
[[nodiscard]] SurfaceMesh<Real> extrudeContours(Span<const std::vector<CurveSample>> contours,
                                                const ExtrudeParams& params);

/// The winding number of the closed polylines (each contour's points, the
/// last joined to the first) about the point p: the number of times they
/// run counter-clockwise around it, less the clockwise ones.
[[nodiscard]] int windingNumber(Span<const std::vector<Point2>> contours, const Point2& p) noexcept;

}  // namespace swept
