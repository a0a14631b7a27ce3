// Exact NURBS surfaces of revolution: a NURBS profile turned about an axis
// along the exact NURBS circle (The NURBS Book, 2nd ed., §8.5, A8.1), and
// the sphere and the torus made that way.
#pragma once

#include <optional>

#include "swept/curve/nurbs.h"
#include "swept/math/vec.h"
#include "swept/surface/nurbs_surface.h"

namespace swept {

/// The surface swept by the profile C(v) turning about the axis through
/// axisPoint O along axisDirection T (any length > 0) by `angle` θ in
/// (0, 2π], right-handed about T (The NURBS Book, A8.1):
///   S(u, v) = O_v + ρ_v (cos φ(u) X_v + sin φ(u) Y_v),  Y_v = T × X_v,
/// where O_v is the foot of C(v) on the axis, ρ_v X_v = C(v) - O_v and φ runs
/// from 0 to θ along the rational quadratic arcs of nurbsArc: n = 1..4 arcs
/// of Δ = θ/n <= 90°.
///
/// Parameters: u goes around the axis, degree 2 on the knots 0,0,0, 1/n,1/n,
/// ..., 1,1,1 (domain [0, 1], not proportional to the angle, as for
/// nurbsArc); v is the profile's own parameter (its degree, knots and domain).
///
/// Net: 2n + 1 rows (u) of the profile's count (v). Row k holds the profile's
/// points turned by k Δ/2; the odd rows are the arcs' middle rows, at ρ /
/// cos(Δ/2) from the axis with weights w_j cos(Δ/2), the even rows keep the
/// profile's weights w_j. Row 0 is the profile's points exactly, and for a
/// full turn so is row 2n (the seam closes bit for bit; the angles of a full
/// turn are exact eighths, cosSinTurn). A profile point within rounding of
/// the axis (ρ <= 8ε(|P| + |O|)) stays where it is in every row: that edge
/// of the net collapses to one point (a pole), where normalAt takes the limit.
///
/// Orientation: S_u × S_v is a positive multiple (ρ φ') of h' X - ρ' T, where
/// (ρ', h') is the profile's tangent in its half-plane (ρ the distance from
/// the axis, h the height along T): the tangent turned clockwise there, away
/// from the axis where the profile rises, so outward for a profile that runs
/// counter-clockwise around the region it encloses.
///
/// nullopt unless the profile is valid (validate), O and T are finite, T is
/// not zero and 0 < θ <= 2π.
[[nodiscard]] std::optional<NurbsSurface> revolveNurbs(const Nurbs& profile, const Point3& axisPoint,
                                                       const Vec3& axisDirection, double angle);

/// revolveNurbs of a B-spline profile, as the NURBS curve with unit weights
/// (toNurbs): the surface is rational through its circle direction only.
[[nodiscard]] std::optional<NurbsSurface> revolveNurbs(const BSpline& profile, const Point3& axisPoint,
                                                       const Vec3& axisDirection, double angle);

/// The exact sphere of radius r > 0 about `center`: the half circle from the
/// south pole center - r z through center + r x to the north pole
/// center + r z (degree 2, 5 points, weights 1, √2/2, 1, √2/2, 1, knots
/// 0,0,0, 1/2,1/2, 1,1,1) revolved a full turn about the z axis through the
/// center. u in [0, 1] goes around from the x axis counter-clockwise seen
/// from +z, v in [0, 1] from the south pole (v = 0) to the north pole
/// (v = 1); both poles are collapsed edges of the 9 × 5 net, and the normal
/// (S_u × S_v, its limit at the poles) points outward.
[[nodiscard]] NurbsSurface nurbsSphere(const Point3& center, double radius);

/// The exact torus about the z axis through `center`: the tube circle of
/// radius r > 0 about center + R x (R > r for a ring torus), in the xz-plane,
/// counter-clockwise from its outer point (nurbsCircle's 9 points and
/// weights), revolved a full turn: a 9 × 9 net on [0, 1]², u around the z
/// axis from the x axis, v around the tube from the outer equator (towards
/// +z first); normals point out of the tube.
[[nodiscard]] NurbsSurface nurbsTorus(const Point3& center, double majorRadius, double minorRadius);

}  // namespace swept
