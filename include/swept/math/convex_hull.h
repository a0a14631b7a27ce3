// Convex hulls of point sets in the plane.
#pragma once

#include <vector>

#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Convex hull of a point set in the plane, counter-clockwise, without
/// repeated or collinear vertices (Andrew's monotone chain). Degenerate sets
/// give one vertex (all points equal) or two (all collinear).
[[nodiscard]] std::vector<Point2> convexHull(Span<const Point2> points);

/// Whether q lies in the convex polygon `hull` (counter-clockwise, as from
/// convexHull) or within distance tol of it. A one- or two-vertex hull is a
/// point or a segment.
[[nodiscard]] bool convexHullContains(Span<const Point2> hull, const Point2& q, double tol = 0.0) noexcept;

}  // namespace swept
