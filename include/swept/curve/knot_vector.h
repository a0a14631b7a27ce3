// Knot vectors of B-spline and NURBS curves: construction, and the one
// tolerance by which knots count as equal.
//
// A knot vector U = {U_0 <= U_1 <= ... <= U_m} of a degree-p curve with n + 1
// control points has m + 1 = n + p + 2 knots (Piegl & Tiller, The NURBS Book,
// 2nd ed., §2.2). Whether two knots are "the same" (their multiplicity) is
// decided with a tolerance relative to the knot range U_m - U_0, never an
// absolute one, so scaling a knot vector by any positive factor (1e-9 or 1e9)
// changes neither its validity nor its multiplicities.
#pragma once

#include <cstddef>
#include <vector>

#include "swept/math/span.h"

namespace swept {

/// Knots closer than kKnotRelativeTolerance·(U_m - U_0) count as one knot
/// (for multiplicities, validation and knot insertion). 1e-12 is ~4500 ulps
/// of the range: far above the rounding of knot arithmetic, far below any
/// spacing a modeller means.
inline constexpr double kKnotRelativeTolerance = 1e-12;

/// The absolute knot tolerance of U, kKnotRelativeTolerance·(U.back() - U.front());
/// 0 for an empty or constant knot vector.
[[nodiscard]] double knotTolerance(Span<const double> U) noexcept;

/// A distinct knot value and how many knots of U equal it (within the tolerance).
struct KnotRun {
    double value = 0.0;     ///< the first knot of the run
    std::size_t first = 0;  ///< index in U of the first knot of the run
    std::size_t multiplicity = 0;
};

/// The runs of equal knots of a non-decreasing U, in order: consecutive knots
/// whose difference is at most knotTolerance(U) join one run.
[[nodiscard]] std::vector<KnotRun> knotRuns(Span<const double> U);

/// U with every knot replaced by the first knot of its run (knotRuns): the
/// knots that count as one made equal, so that exact comparisons and the
/// tolerance agree. A valid U stays valid, with the same runs.
[[nodiscard]] std::vector<double> snapKnots(Span<const double> U);

/// Whether u belongs to the run U[first..last]: within tol of it, judged by
/// differences (U[first] - u <= tol, u - U[last] <= tol) as knotRuns judges
/// consecutive knots, never by U[last] + tol, whose rounding could take in
/// the first knot of the next run (and make the two runs overlap).
[[nodiscard]] bool withinRun(Span<const double> U, std::size_t first, std::size_t last, double u, double tol) noexcept;

/// The multiplicity of u in U: the size of the run of equal knots (as
/// knotRuns forms them) that lies within knotTolerance(U) of u; 0 if u is
/// not a knot.
[[nodiscard]] std::size_t knotMultiplicity(Span<const double> U, double u) noexcept;

/// The distinct knot values of a degree-p curve's domain [U_p, U_{m-p}], both
/// ends included (exactly U_p and U_{m-p}; inside, the first knot of each
/// run): the breakpoints between its polynomial pieces, one more of them than
/// non-empty spans.
[[nodiscard]] std::vector<double> domainBreakpoints(int p, Span<const double> U);

/// Clamped uniform knots for `count` >= p + 1 control points of degree p >= 1:
/// p + 1 zeros, the interior knots i/(count - p) for i = 1..count-p-1, and p + 1
/// ones; the domain is [0, 1] and the curve interpolates its end points
/// (The NURBS Book, eq. 2.13).
[[nodiscard]] std::vector<double> clampedUniformKnots(std::size_t count, int p);

/// Unclamped uniform knots U_i = i for i = 0..count+p, for `count` >= p + 1
/// control points of degree p >= 1; the domain is [p, count] and the curve is
/// C^{p-1} everywhere (no end interpolation).
[[nodiscard]] std::vector<double> uniformKnots(std::size_t count, int p);

}  // namespace swept
