// B-spline curves of any degree on any valid knot vector (Cox–de Boor).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "swept/curve/piecewise_cubic.h"
#include "swept/math/jet.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Highest degree the fixed-size evaluation buffers hold.
inline constexpr int kMaxBSplineDegree = 15;

/// B-spline curve C(u) = sum_{i=0}^{n} N_{i,p}(u) P_i with n + 1 control
/// points, degree p and m + 1 = n + p + 2 non-decreasing knots U. The domain is
/// [U[p], U[m-p]]; with a clamped knot vector (p + 1 equal knots at each end)
/// C(U[p]) == P[0] and C(U[m-p]) == P[n].
struct BSpline {
    int degree = 3;
    std::vector<double> knots;
    std::vector<Point3> points;

    /// The curve protocol (curve/curve.h): the domain [U[p], U[m-p]], C(u),
    /// C'(u) and C''(u) exactly, u clamped to the domain. The curve must be
    /// valid.
    [[nodiscard]] Interval domain() const noexcept;
    [[nodiscard]] Point3 eval(double u) const noexcept;
    [[nodiscard]] Vec3 derivative(double u) const noexcept;
    [[nodiscard]] Vec3 secondDerivative(double u) const noexcept;
};

/// Why a B-spline is invalid.
enum class BSplineError {
    None,
    BadDegree,            ///< p < 1 or p > kMaxBSplineDegree
    TooFewPoints,         ///< fewer than p + 1 control points
    WrongKnotCount,       ///< knots.size() != points.size() + p + 1
    DecreasingKnots,      ///< U[i] > U[i+1] somewhere, or a non-finite knot
    MultiplicityTooHigh,  ///< a knot repeated more than p + 1 times
    EmptyDomain,          ///< U[p] == U[m-p]
};

/// Checks the degree p, the number of knots against `pointCount` control
/// points and the knots themselves (Piegl & Tiller §2.2): finite and
/// non-decreasing, no knot more than p + 1 times, U[p] < U[m-p]. Knots within
/// knotTolerance(U) (relative to the knot range, swept/curve/knot_vector.h)
/// count as one knot, so the verdict does not change when U is scaled.
/// Multiplicity p + 1 is allowed in the interior: the curve may jump there
/// (it is C^{-1}), and each side is a valid clamped piece.
[[nodiscard]] BSplineError validateKnots(int p, Span<const double> U, std::size_t pointCount) noexcept;

/// The verdict of validateKnots with where in U it applies, for messages.
struct KnotCheck {
    BSplineError error = BSplineError::None;
    /// DecreasingKnots: the first knot that is not finite or smaller than the
    /// one before it. MultiplicityTooHigh: the first knot of the run that is
    /// too long.
    std::size_t knot = 0;
    /// MultiplicityTooHigh: how many knots the run holds, all of them.
    std::size_t multiplicity = 0;
};

/// validateKnots, saying where: the first rule U breaks, in the order the
/// BSplineError values are listed.
[[nodiscard]] KnotCheck checkKnots(int p, Span<const double> U, std::size_t pointCount) noexcept;

/// Checks degree, counts and knots (validateKnots on the curve's data).
[[nodiscard]] BSplineError validate(const BSpline& curve) noexcept;

/// The knot span index k with U[k] <= u < U[k+1], p <= k <= n; u at the end
/// of the domain maps to the last non-empty span (The NURBS Book, A2.1).
[[nodiscard]] std::size_t findSpan(int p, Span<const double> knots, std::size_t n, double u) noexcept;

/// Values and first two derivatives of the p + 1 basis functions
/// N_{k-p..k, p} that do not vanish on span k (The NURBS Book, A2.3).
/// ders[d][j] is the d-th derivative of N_{k-p+j, p}(u).
struct BasisDerivatives {
    std::array<std::array<double, kMaxBSplineDegree + 1>, 3> ders{};
};
[[nodiscard]] BasisDerivatives basisFunctionDerivatives(std::size_t span, double u, int p,
                                                        Span<const double> knots) noexcept;

/// C(u), C'(u), C''(u) of a valid B-spline, u clamped to its domain.
[[nodiscard]] Jet evalWithDerivatives(const BSpline& curve, double u) noexcept;

/// The p + 1 basis functions N_{k-p..k, p}(u) that do not vanish on span k
/// (The NURBS Book, A2.2, the triangular Cox–de Boor scheme); N[j] is
/// N_{k-p+j, p}(u). They are non-negative and sum to 1 up to rounding.
[[nodiscard]] std::array<double, kMaxBSplineDegree + 1> basisFunctions(std::size_t span, double u, int p,
                                                                       Span<const double> knots) noexcept;

/// Derivatives of orders 0..d of the basis functions of span k (The NURBS
/// Book, A2.3, general order): ders[k][j] = d^k/du^k N_{span-p+j, p}(u) for
/// k <= d; orders above p are 0. Requires 0 <= d <= kMaxBSplineDegree.
struct BasisDerivativeTable {
    std::array<std::array<double, kMaxBSplineDegree + 1>, kMaxBSplineDegree + 1> ders{};
};
[[nodiscard]] BasisDerivativeTable basisFunctionDerivatives(std::size_t span, double u, int p, int d,
                                                            Span<const double> knots) noexcept;

/// C(u) by de Boor's triangular scheme: starting from d_j = P_{k-p+j}, for
/// r = 1..p and j = p..r,
///   d_j <- (1 - a) d_{j-1} + a d_j,  a = (u - U_{k-p+j}) / (U_{k+1+j-r} - U_{k-p+j})
/// (The NURBS Book, §3.2 and eq. 5.16); C(u) = d_p. Independent of the basis
/// functions, and exact at clamped ends. u is clamped to the domain.
[[nodiscard]] Point3 evalDeBoor(const BSpline& curve, double u) noexcept;

/// C^(k)(u) for k = 0..d (d >= 0), d + 1 vectors, from the basis function
/// derivatives (The NURBS Book, A3.2); orders above p are 0. u is clamped to
/// the domain; at an interior knot the derivatives are those of the span to
/// its right (at the domain end, of the last span).
[[nodiscard]] std::vector<Vec3> derivativesAt(const BSpline& curve, double u, int d);

/// The curve with the knot u inserted r times (Boehm's algorithm, The NURBS
/// Book, A5.1): the same curve on the same domain, with r more control
/// points. A u within knotTolerance of an existing knot is snapped to it.
/// nullopt if r < 0, if u lies outside the domain, or if the multiplicity s of
/// u would exceed p (s + r > p). r = 0 returns the curve unchanged.
[[nodiscard]] std::optional<BSpline> insertKnot(const BSpline& curve, double u, int r);

/// The Bézier control points (p + 1 each) of every non-empty span of the
/// domain, in order (The NURBS Book, A5.6, after clamping the ends by knot
/// insertion, so unclamped knot vectors work too). Piece j is the curve on
/// [b_j, b_{j+1}] of domainBreakpoints(p, U), reparametrised to [0, 1].
[[nodiscard]] std::vector<std::vector<Point3>> decomposeToBezier(const BSpline& curve);

/// The same curve at degree p + t (t >= 0), by Bézier decomposition, degree
/// elevation of each piece,
///   Q_i = sum_{j=max(0,i-t)}^{min(p,i)} C(p,j) C(t,i-j) / C(p+t,i) P_j,
/// and removal of the knots the continuity allows (The NURBS Book, §5.5,
/// A5.6, eq. 5.36 and A5.8). The result is clamped to the domain and every
/// distinct knot of the domain has its multiplicity raised by exactly t (end
/// knots p + t + 1), not the redundant C0 form. t = 0 returns the curve
/// unchanged; nullopt if t < 0 or p + t > kMaxBSplineDegree.
[[nodiscard]] std::optional<BSpline> elevateDegree(const BSpline& curve, int t);

/// The closed C^{p-1} loop of degree p through the control polygon
/// P_0..P_{k-1}, P_0: the control points are P_{i mod k} for i = 0..k+p-1 (the
/// first p wrapped to the end) on uniformKnots(k + p, p), so the domain is
/// [p, k + p], C(p) == C(k + p) and every derivative up to p - 1 matches at
/// the seam. nullopt if k < 2 or p is not in [1, kMaxBSplineDegree].
[[nodiscard]] std::optional<BSpline> periodicBSpline(Span<const Point3> points, int p);

}  // namespace swept
