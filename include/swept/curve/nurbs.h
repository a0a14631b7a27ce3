// Non-uniform rational B-splines (NURBS): B-splines in homogeneous coordinates.
//
// A NURBS curve of degree p is the projection of the B-spline
// C^w(u) = sum_i N_{i,p}(u) P^w_i with homogeneous control points
// P^w_i = (w_i x_i, w_i y_i, w_i z_i, w_i) (Piegl & Tiller, The NURBS Book,
// 2nd ed., §4.2). Knot insertion, Bézier decomposition and degree elevation
// are linear in the control points, so they act on P^w exactly as on a
// B-spline, and the weights travel with the points.
#pragma once

#include <optional>
#include <vector>

#include <glm/vec4.hpp>

#include "swept/curve/bezier_piece.h"
#include "swept/curve/bspline.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/math/vec.h"

namespace swept {

/// A homogeneous point (w x, w y, w z, w).
using HomogeneousPoint = glm::dvec4;

/// NURBS curve
///   C(u) = sum_i N_{i,p}(u) w_i P_i / sum_i N_{i,p}(u) w_i
/// with n + 1 control points, n + 1 weights w_i > 0, degree p and the knot
/// vector U of a B-spline (n + p + 2 knots, domain [U[p], U[m-p]]).
struct Nurbs {
    int degree = 3;
    std::vector<double> knots;
    std::vector<Point3> points;
    std::vector<double> weights;

    /// The curve protocol (curve/curve.h): the domain, C(u), C'(u) and C''(u)
    /// exactly, u clamped to the domain. The curve must be valid.
    [[nodiscard]] Interval domain() const noexcept;
    [[nodiscard]] Point3 eval(double u) const noexcept;
    [[nodiscard]] Vec3 derivative(double u) const noexcept;
    [[nodiscard]] Vec3 secondDerivative(double u) const noexcept;
};

/// Why a NURBS curve's weights are invalid.
enum class WeightError {
    None,
    WrongWeightCount,  ///< weights.size() != points.size()
    BadWeight,         ///< a weight that is not finite and > 0
};

/// Why a NURBS curve is invalid: the B-spline reason for its degree, counts
/// and knots (BSplineError, validateKnots), else the reason for its weights.
/// At most one of the two is not None; NurbsError{} means valid.
struct NurbsError {
    BSplineError knots = BSplineError::None;
    WeightError weights = WeightError::None;

    friend constexpr bool operator==(NurbsError a, NurbsError b) noexcept {
        return a.knots == b.knots && a.weights == b.weights;
    }
    friend constexpr bool operator!=(NurbsError a, NurbsError b) noexcept { return !(a == b); }
};

/// Checks degree, counts, knots (validateKnots), then weights (checkWeights).
[[nodiscard]] NurbsError validate(const Nurbs& curve) noexcept;

/// The weights' part of validate, saying where: WrongWeightCount when there
/// are not `pointCount` of them, else BadWeight at the first one that is not
/// finite and > 0, else None.
struct WeightCheck {
    WeightError error = WeightError::None;
    std::size_t weight = 0;  ///< BadWeight: its index
};
[[nodiscard]] WeightCheck checkWeights(Span<const double> weights, std::size_t pointCount) noexcept;

/// The B-spline as a NURBS curve with unit weights (the same curve).
[[nodiscard]] Nurbs toNurbs(const BSpline& curve);

/// Whether every weight is the same (none counts): a NURBS curve or
/// surface with such weights is polynomial, sum N P, whatever the common
/// weight, and the file writers write it as a B-spline.
[[nodiscard]] bool weightsAreEqual(Span<const double> weights) noexcept;

/// C^w(u) = sum_i N_{i,p}(u) P^w_i, the point in homogeneous coordinates
/// (The NURBS Book, A4.1, before the division); u clamped to the domain.
[[nodiscard]] HomogeneousPoint evalHomogeneous(const Nurbs& curve, double u) noexcept;

/// C^(k)(u) for k = 0..d (d >= 0) from the derivatives A^(k) of the weighted
/// points and w^(k) of the weights (The NURBS Book, eq. 4.8 and A4.2):
///   C^(k) = (A^(k) - sum_{i=1}^{k} C(k,i) w^(i) C^(k-i)) / w.
/// u is clamped to the domain; at an interior knot, the right-hand span.
[[nodiscard]] std::vector<Vec3> derivativesAt(const Nurbs& curve, double u, int d);

/// C(u), C'(u), C''(u) by the same formula without allocation; exact end
/// points at clamped ends.
[[nodiscard]] Jet evalWithDerivatives(const Nurbs& curve, double u) noexcept;

/// The curve with knot u inserted r times (A5.1 on the homogeneous points;
/// the new weights are the fourth coordinates). nullopt in the cases of
/// insertKnot(BSpline).
[[nodiscard]] std::optional<Nurbs> insertKnot(const Nurbs& curve, double u, int r);

/// The rational Bézier pieces of every non-empty span of the domain, in
/// order, one weight per control point (A5.6 on the homogeneous points); piece j is the
/// curve on [b_j, b_{j+1}] of domainBreakpoints(p, U).
[[nodiscard]] std::vector<BezierPiece> decomposeToBezier(const Nurbs& curve);

/// The same curve at degree p + t (elevateDegree on the homogeneous points):
/// clamped to the domain, each distinct knot's multiplicity raised by t.
/// nullopt if t < 0 or p + t > kMaxBSplineDegree; t = 0 returns the curve.
[[nodiscard]] std::optional<Nurbs> elevateDegree(const Nurbs& curve, int t);

}  // namespace swept
