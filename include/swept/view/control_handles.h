// Where a curve's control items are shown and grabbed.
//
// For every kind but one an item is a point and is shown where it is. A
// Hermite spline's items alternate a point P and its tangent m; a tangent is
// a direction, not a place, so it is shown and dragged as the handle
// P + m/3: the inner Bézier control point of the piece leaving P (b1 =
// p0 + m0/3), the handle of drawing programs.
#pragma once

#include <cstddef>
#include <optional>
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

/// How the two handles of a joint of a piecewise Bézier curve move when one
/// of them, or the joint, is dragged:
/// - Free: alone.
/// - Aligned: the other handle turns about the joint, keeping its length, to
///   stay on the line through the dragged handle and the joint: P1, P3 = P0',
///   P2' stay collinear, the curve G1 there. Moving the joint carries both.
/// - Mirrored: the other handle is the dragged one reflected through the
///   joint (P2' - P3 = P3 - P2): the curve C1 there. Moving the joint
///   carries both.
enum class HandleType { Free, Aligned, Mirrored };

/// "free", "aligned", "mirrored".
[[nodiscard]] const char* nameOf(HandleType type) noexcept;

/// The interior joint of a piecewise Bézier curve of degree p >= 3 (bez2,
/// bez3, bezier2/3) that control point `point` is, or is a handle of (the
/// point just before or after it); nullopt for other points and kinds. The
/// ends of the curve are no joints.
[[nodiscard]] std::optional<std::size_t> jointOf(const SwpObject& object, std::size_t point) noexcept;

/// What a joint is now: Mirrored when its handles are reflections through it
/// (to 1e-12 of their length), Aligned when they lie on opposite sides of it
/// on one line, else Free.
[[nodiscard]] HandleType handleTypeOf(const SwpObject& object, std::size_t joint) noexcept;

/// A point that moves along with a dragged one.
struct LinkedMove {
    std::size_t point = 0;
    Point3 to{0.0};
};

/// The points of joint `joint` that move with `point` (the joint or one of
/// its handles) when it moves from `from` to `to`, by `type`, the other
/// points of `object` where they are now; empty for Free, for a point of no
/// joint, and where the direction is undefined (a handle on its joint).
[[nodiscard]] std::vector<LinkedMove> linkedMoves(const SwpObject& object, std::size_t joint, std::size_t point,
                                                  const Point3& from, const Point3& to, HandleType type);

}  // namespace swept
