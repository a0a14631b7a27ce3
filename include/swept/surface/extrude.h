// Straight extrusions: the region that closed planar contours bound, lifted
// into a solid of a given depth (lettering, a logo coin, a name plate).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "swept/math/span.h"
#include "swept/sampling/curve_sample.h"
#include "swept/surface/cap.h"
#include "swept/surface/surface.h"

namespace swept {

/// Parameters of extrudeContours.
struct ExtrudeParams {
    double depth = 1.0;  ///< the solid runs from z = base to z = base + depth (depth > 0)
    double base = 0.0;
    /// A chamfer round the top edge: the walls stop this far below the top
    /// and a band leaning 45 degrees inward meets the top cap, whose outline
    /// is every sample moved this far into the material (along its normal,
    /// at a corner to where the two sides' offset lines meet, at most 4
    /// times as far). 0 for none; ignored unless 0 < bevel < depth. Valid
    /// while the bevel stays below the figure's thinnest part and its
    /// concave radii: beyond, the moved outlines cross, which the mesh
    /// checks report.
    double bevel = 0.0;
    FillRule rule = FillRule::NonZero;
    /// Flat caps at its bottom and top over the region the rule fills, so
    /// that the surface is closed; without them, only the walls.
    bool caps = true;
};

/// The contours (each a closed loop of samples in the plane z = 0: its last
/// sample at its first's position, as a sampled closed curve ends) extruded
/// along +z, from z = base to base + depth:
/// - a wall over every contour: for each sample (but those inside a straight
///   stretch, which add nothing) a vertex at the bottom and one at
///   the top, quads between consecutive samples, its normal the contour's
///   normal in the plane at each sample (from the exact tangent), two
///   normals where the contour turns a corner (tangentIn and tangent
///   differ);
/// - walls face the side of their contour that the rule leaves empty (out
///   of the material: outward on an outline, into a hole), whichever way
///   the contour runs: the side is found by the winding number, under the
///   rule, of all the contours at a point just beside the contour;
/// - caps from fillContours over the contours' points, sharing the walls'
///   vertices, facing -z at the bottom and +z at the top.
/// Contours that cross, touch or overlap (two glyphs kerned into each
/// other, an accent on its letter) are first replaced by the outline of
/// the region they fill together (regionBoundary): their samples where the
/// outline runs along them, a corner at each crossing; the others stay as
/// they are. Contours are grouped by overlapping boxes, and each group is
/// filled on its own, so a page of text costs about what its letters cost
/// one by one. The surface is closed when capped. Contours of fewer than
/// three distinct points are left out.
template <class Real>
[[nodiscard]] SurfaceMesh<Real> extrudeContours(Span<const std::vector<CurveSample>> contours,
                                                const ExtrudeParams& params);

/// The winding number of many closed polylines about points (as
/// windingNumber), each query looking only at the polylines whose boxes
/// hold the point, found through a grid of their boxes: a page of text's
/// contours in time about linear in their points. The polylines must
/// outlive the index.
class WindingIndex {
public:
    explicit WindingIndex(Span<const std::vector<Point2>> contours);
    [[nodiscard]] int operator()(const Point2& p) const noexcept;
    [[nodiscard]] Span<const std::vector<Point2>> contours() const noexcept { return contours_; }
    /// For each polyline, the number of its cluster: polylines whose boxes
    /// overlap, directly or through others, share one, numbered from 0 in
    /// the order of their first polylines. Polylines of different clusters
    /// neither cross nor wind about each other's points, so each cluster's
    /// region can be found on its own.
    [[nodiscard]] std::vector<std::uint32_t> clusters() const;

private:
    struct Bounds {
        Point2 lo, hi;
    };
    Span<const std::vector<Point2>> contours_;
    std::vector<Bounds> bounds_;
    Point2 origin_{0.0};
    double cell_ = 1.0;
    std::size_t columns_ = 0, rows_ = 0;
    std::vector<std::uint32_t> start_;  ///< cell c's contours: entries_[start_[c] .. start_[c + 1])
    std::vector<std::uint32_t> entries_;
};

/// Whether the region that the rule fills (from all the closed polylines)
/// lies on the left of polyline k, judged just beside the middle of its
/// longest edge; false for a polyline of no length.
[[nodiscard]] bool filledOnLeft(const WindingIndex& contours, std::size_t k, FillRule rule) noexcept;

/// The winding number of the closed polylines (each contour's points, the
/// last joined to the first) about the point p: the number of times they
/// run counter-clockwise around it, less the clockwise ones.
[[nodiscard]] int windingNumber(Span<const std::vector<Point2>> contours, const Point2& p) noexcept;

}  // namespace swept
