// Global B-spline interpolation of points (Piegl & Tiller, The NURBS Book,
// 2nd ed., §9.2.1, A9.1): the curve of degree p through Q_0..Q_n at chosen
// parameters t_0 < ... < t_n, with knots by averaging the parameters
// (eq. 9.8), its control points the solution of the banded collocation system
//   sum_i N_{i,p}(t_k) P_i = Q_k,  k = 0..n,
// and the closed variant: a periodic B-spline through a ring of points.
//
// The system is linear and depends only on the parameters and the knots, so
// the same solve interpolates points of any dimension: the *Values routines
// work on rows of `dimension` numbers (homogeneous points in R^4, or the
// whole control polygons of loft sections at once); the BSpline routines are
// the same on Point3.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "swept/curve/bspline.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// How the parameter step between consecutive points follows from the
/// distance d_k = |Q_k - Q_{k-1}| between them (The NURBS Book, eq. 9.4-9.6):
/// Uniform: a step of 1; ChordLength: d_k; Centripetal: sqrt(d_k).
enum class Parametrization { Uniform, ChordLength, Centripetal };

/// The parameters 0 = t_0 < t_1 < ... < t_n = 1 of n + 1 points whose n
/// consecutive distances are `distances` (d_k between point k-1 and k):
///   t_k = t_{k-1} + s_k / sum_j s_j,  s_k = 1, d_k or sqrt(d_k)
/// as `parametrization` says; t_n is exactly 1. nullopt if there are no
/// distances, if one is negative or not finite, or if a step s_k is 0 (two
/// equal consecutive points with ChordLength or Centripetal).
[[nodiscard]] std::optional<std::vector<double>> parametersFromDistances(Span<const double> distances,
                                                                         Parametrization parametrization);

/// parametersFromDistances of the polyline Q_0..Q_n: n + 1 parameters, one per
/// point. nullopt as there, or if a point is not finite or there are fewer
/// than 2.
[[nodiscard]] std::optional<std::vector<double>> interpolationParameters(Span<const Point3> points,
                                                                         Parametrization parametrization);

/// parametersFromDistances of the closed polygon Q_0..Q_{n-1}, Q_0 (the ring
/// given without repeating its first point): n + 1 parameters, t_k for Q_k and
/// t_n = 1 for the return to Q_0. nullopt as there, or if a point is not
/// finite or there are fewer than 2.
[[nodiscard]] std::optional<std::vector<double>> closedInterpolationParameters(Span<const Point3> points,
                                                                               Parametrization parametrization);

/// The clamped knots of degree p by averaging n + 1 parameters
/// (The NURBS Book, eq. 9.8): p + 1 copies of t_0, the interior knots
///   U_{j+p} = (1/p) sum_{i=j}^{j+p-1} t_i,  j = 1..n-p,
/// and p + 1 copies of t_n; n + p + 2 knots in all. Every t_k then lies in the
/// support of N_{k,p} (Schoenberg-Whitney), so the system of A9.1 is
/// non-singular. Empty unless 1 <= p <= n.
[[nodiscard]] std::vector<double> averagedKnots(Span<const double> parameters, int p);

/// The knots of the periodic interpolant of degree p through n points at
/// t_0 < ... < t_{n-1} with period T = t_n - t_0 (parameters holds t_0..t_n):
/// for odd p the parameters themselves, for even p the midpoints between them
/// (knots at the parameters would make the system singular for an even
/// count of uniform parameters), extended periodically (U_{i+n} = U_i + T) to
/// n + 2p + 1 knots for the n + p control points of the wrapped polygon. The
/// domain [U_p, U_{n+p}] is one period: [t_0, t_n] for odd p, and
/// [(t_{n-1} - T + t_0)/2, (t_{n-1} + t_n)/2] (from the middle of the closing
/// chord's parameter interval) for even p; every t_k, k < n, lies in it.
/// Empty unless 1 <= p < n and the parameters increase.
[[nodiscard]] std::vector<double> periodicKnots(Span<const double> parameters, int p);

/// A B-spline in R^dimension: degree p, knots U, and controls.size() /
/// dimension control points stored one after the other (point i is
/// controls[i·dimension .. i·dimension + dimension - 1]).
struct SplineValues {
    int degree = 3;
    std::vector<double> knots;
    std::size_t dimension = 0;
    std::vector<double> controls;

    [[nodiscard]] std::size_t count() const noexcept { return dimension == 0 ? 0 : controls.size() / dimension; }
};

/// The degree-p B-spline through the n + 1 rows of `values` (row k holds Q_k,
/// `dimension` numbers, values.size() == (n + 1)·dimension) at the parameters
/// t_0 < ... < t_n on the given clamped knots (n + p + 2 of them, domain
/// [t_0, t_n], e.g. averagedKnots): the control points solve
///   sum_i N_{i,p}(t_k) P_i = Q_k,  k = 0..n
/// (The NURBS Book, A9.1) by banded Gaussian elimination without pivoting
/// (the collocation matrix is totally positive, so none is needed), n + 1
/// control points, C(t_k) = Q_k up to rounding and C(t_0) = Q_0, C(t_n) = Q_n.
/// nullopt if p is not in [1, min(n, kMaxBSplineDegree)], the sizes disagree,
/// the parameters do not increase strictly, a number is not finite, the knots
/// are not valid and clamped to [t_0, t_n], or the system is singular
/// (a t_k outside the support of N_{k,p}).
[[nodiscard]] std::optional<SplineValues> interpolateValues(Span<const double> values, std::size_t dimension,
                                                            Span<const double> parameters, Span<const double> knots,
                                                            int p);

/// The periodic B-spline of degree p through the ring of n rows of `values`
/// (Q_0..Q_{n-1}, the first not repeated, values.size() == n·dimension), Q_k
/// at t_k, one period T = t_n - t_0 (parameters holds n + 1 values, t_n for
/// the return to Q_0), on periodicKnots(parameters, p): n distinct control
/// points X_0..X_{n-1}, stored wrapped as n + p control points (the last p
/// repeat the first p), so the curve is C^{p-1} everywhere, across the seam
/// U_p ~ U_{n+p} too. The system is cyclic banded; it is solved by banded
/// elimination of its first n - floor(p/2) unknowns and a dense solve of the
/// remaining floor(p/2) (their Schur complement), or wholly dense when n is
/// small. nullopt if p is not in [1, min(n - 1, kMaxBSplineDegree)], the
/// sizes disagree, the parameters do not increase strictly, a number is not
/// finite, or the system is singular.
[[nodiscard]] std::optional<SplineValues> interpolateClosedValues(Span<const double> values, std::size_t dimension,
                                                                  Span<const double> parameters, int p);

/// The degree-p B-spline through Q_0..Q_n at the given parameters
/// t_0 < ... < t_n, on averagedKnots (interpolateValues on the points):
/// domain [t_0, t_n], C(t_k) = Q_k. nullopt if there are fewer than p + 1
/// points, p is not in [1, kMaxBSplineDegree], a number is not finite, the
/// counts differ or the parameters do not increase strictly.
[[nodiscard]] std::optional<BSpline> interpolateBSpline(Span<const Point3> points, Span<const double> parameters,
                                                        int p);

/// interpolateBSpline at interpolationParameters(points, parametrization):
/// domain [0, 1]. nullopt as there, or if two consecutive points are equal
/// under ChordLength or Centripetal (a zero parameter step).
[[nodiscard]] std::optional<BSpline> interpolateBSpline(Span<const Point3> points, int p,
                                                        Parametrization parametrization = Parametrization::ChordLength);

/// The closed curve of degree p through the ring Q_0..Q_{n-1} (first point
/// not repeated) at t_0 < ... < t_{n-1}, returning to Q_0 at t_n
/// (parameters: n + 1 values), as interpolateClosedValues: a B-spline with
/// the n + p wrapped control points on periodicKnots, C^{p-1} across the
/// seam, C(t_k) = Q_k. nullopt if there are fewer than p + 1 points (or
/// fewer than 2), or as interpolateClosedValues.
[[nodiscard]] std::optional<BSpline> interpolateClosedBSpline(Span<const Point3> points, Span<const double> parameters,
                                                              int p);

/// interpolateClosedBSpline at closedInterpolationParameters(points,
/// parametrization): the period is 1, Q_0 at t_0 = 0 (the start of the
/// domain for odd p).
[[nodiscard]] std::optional<BSpline> interpolateClosedBSpline(
    Span<const Point3> points, int p, Parametrization parametrization = Parametrization::ChordLength);

}  // namespace swept
