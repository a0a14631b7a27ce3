// Circles and circular arcs: exact as NURBS, approximate as cubic Béziers.
#pragma once

#include <optional>
#include <vector>

#include "swept/curve/nurbs.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/math/vec.h"

namespace swept {

/// The exact circular arc
///   C(θ) = center + r (cos θ X + sin θ Y),  θ from startAngle to endAngle,
/// as a degree-2 NURBS curve (The NURBS Book, A7.1): the sweep
/// Δ = endAngle - startAngle is split into 1 to 4 equal arcs of at most 90°
/// (≤ 90°: 1, ≤ 180°: 2, ≤ 270°: 3, else 4), each a rational quadratic Bézier
/// with end weights 1 and middle weight cos(Δ/2n), its middle control point
/// center + r/cos(Δ/2n) (cos φ X + sin φ Y) at the mid angle φ, where the
/// end tangents meet. Knots 0,0,0, 1/n,1/n, ..., 1,1,1 (domain [0, 1], not
/// proportional to the angle). X and Y must be orthonormal; the default is
/// the xy-plane. A full turn (Δ = 2π) ends exactly on its first point.
/// nullopt unless radius >= 0, the inputs are finite and 0 < Δ <= 2π.
[[nodiscard]] std::optional<Nurbs> nurbsArc(const Point3& center, double radius, double startAngle, double endAngle,
                                            const Vec3& xAxis = {1.0, 0.0, 0.0}, const Vec3& yAxis = {0.0, 1.0, 0.0});

/// The knots 0,0,0, 1/n,1/n, ..., (n-1)/n,(n-1)/n, 1,1,1 of n >= 1 quadratic
/// arcs joined end to end (those of nurbsArc, and of a surface revolved
/// through n arcs).
[[nodiscard]] std::vector<double> quadraticArcKnots(int n);

/// The full circle of the given radius >= 0 in the xy-plane, counter-clockwise
/// from (center.x + r, center.y): nurbsArc(center, radius, 0, 2π), 9 control
/// points, 4 quarter arcs.
[[nodiscard]] Nurbs nurbsCircle(const Point3& center, double radius);

/// Handle length of the classic cubic Bézier quarter circle, chosen so that
/// the midpoint t = 1/2 lies on the circle: k = 4/3 (√2 - 1) ≈ 0.5523.
inline constexpr double kBezierCircleHandle = 0.55228474983079339840;

/// The circle in the xy-plane approximated by 4 cubic Bézier quarters,
/// counter-clockwise from (center.x + r, center.y); the quarter from angle
/// 0 to 90° has control points r·(1,0), r·(1,k), r·(k,1), r·(0,1) about the
/// center. It lies outside the circle except at t = 0, 1/2, 1 of each piece,
/// with the largest radial error at t = (3 ± √3)/6:
///   max |B(t) - center| / r - 1 = sqrt(71/54 - 2√2/9) - 1 ≈ 2.7253e-4.
[[nodiscard]] PiecewiseCubic bezierCircleApproximation(const Point3& center, double radius);

}  // namespace swept
