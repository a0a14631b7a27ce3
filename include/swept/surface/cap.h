// Planar caps: the region of the plane that closed contours bound, as
// triangles (the ends of a capped sweep).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Which points of the plane closed contours enclose: those around which
/// the contours wind a non-zero number of times, or an odd number.
enum class FillRule { NonZero, EvenOdd };

/// A triangulation of a region of the plane.
struct PlanarFill {
    /// The contours' points, contour after contour in their order, then any
    /// point added where two contours (or one with itself) cross.
    std::vector<Point2> points;
    /// Three indices into points per triangle, each counter-clockwise.
    std::vector<std::uint32_t> triangles;
};

/// Fills the region that closed contours bound (each a loop: its last point
/// joins its first), by the fill rule, with triangles whose corners are the
/// contours' points, and where contours cross, the crossings. Contours may
/// run either way, nest (a hole is a contour inside another, running the
/// other way for NonZero), touch and repeat points. GLU's tessellator
/// (SGI's libtess) does the work, in double precision. nullopt where it
/// fails: a non-finite point, or a contour of over 2^31 points.
[[nodiscard]] std::optional<PlanarFill> fillContours(Span<const std::vector<Point2>> contours,
                                                     FillRule rule = FillRule::NonZero);

/// The boundary of a region of the plane.
struct PlanarBoundary {
    /// The contours' points, contour after contour in their order, then any
    /// point added where two contours (or one with itself) cross.
    std::vector<Point2> points;
    /// Closed loops of indices into points, the last joined to the first:
    /// outlines counter-clockwise, holes clockwise; they neither cross nor
    /// overlap.
    std::vector<std::vector<std::uint32_t>> loops;
};

/// The boundary of the region that closed contours bound by the fill rule,
/// as fillContours finds the region (GLU's tessellator, boundary only):
/// where contours overlap or cross (two glyphs kerned into each other, a
/// letter's accent on its body), their union's outline. nullopt where it
/// fails, as fillContours.
[[nodiscard]] std::optional<PlanarBoundary> regionBoundary(Span<const std::vector<Point2>> contours,
                                                           FillRule rule = FillRule::NonZero);

/// The signed area of a closed contour (positive when counter-clockwise).
[[nodiscard]] double signedArea(Span<const Point2> contour) noexcept;

}  // namespace swept
