// Where a curve's control items are shown and grabbed.
//
// For every kind but one an item is a point and is shown where it is. A
// Hermite spline's items alternate a point P and its tangent m; a tangent is
// a direction, not a place, so it is shown and dragged as the handle
// P + m/3: the inner Bézier control point of the piece leaving P (b1 =
// p0 + m0/3), the handle of drawing programs.
#pragma once

#include <cstddef>
#include <vector>

#include "swept/math/vec.h"
#include "swept/scene/swp_model.h"

namespace swept {

/// True for item i of a hermite2/hermite3 object when it is a tangent.
[[nodiscard]] bool isTangentItem(const SwpObject& object, std::size_t item) noexcept;

/// Where item i is shown: the point itself, or for a tangent the handle
/// P + m/3 of the point before it.
[[nodiscard]] Point3 handleOf(const SwpObject& object, std::size_t item) noexcept;

/// Every item's handle, in order.
[[nodiscard]] std::vector<Point3> handlesOf(const SwpObject& object);

/// The item's new value when its handle is moved to `handle`: the point
/// itself, or for a tangent 3 (handle - P).
[[nodiscard]] Point3 itemFromHandle(const SwpObject& object, std::size_t item, const Point3& handle) noexcept;

}  // namespace swept
