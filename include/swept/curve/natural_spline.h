// Interpolating C2 cubic splines on the uniform parameter u = i at P_i:
// natural (zero second derivative at both ends), periodic (closed) and
// clamped (given end tangents), with the tridiagonal solvers behind them.
//
// Write piece i on [i, i + 1] as the cubic Hermite segment with the unknown
// tangents D_i = C'(i). On a unit interval its second derivatives at the ends
// are C''(i+) = 6(P_{i+1} - P_i) - 4 D_i - 2 D_{i+1} and
// C''((i+1)-) = -6(P_{i+1} - P_i) + 2 D_i + 4 D_{i+1}, so C2 at an interior
// point P_i is the tridiagonal row
//   D_{i-1} + 4 D_i + D_{i+1} = 3(P_{i+1} - P_{i-1})
// (de Boor, A Practical Guide to Splines, chapter IV; Farin, Curves and
// Surfaces for CAGD, the chapter on C2 cubic spline interpolation). The end
// conditions close the system: C''(0) = 0 gives 2 D_0 + D_1 = 3(P_1 - P_0),
// C''(n-1) = 0 gives D_{n-2} + 2 D_{n-1} = 3(P_{n-1} - P_{n-2}); a closed
// curve wraps the rows around (cyclic); a clamped one fixes D_0 and D_{n-1}.
// Each matrix is strictly diagonally dominant, so the solves need no pivoting
// and are stable.
#pragma once

#include <optional>
#include <vector>

#include "swept/curve/piecewise_cubic.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Solves the tridiagonal system
///   sub[i] x_{i-1} + diag[i] x_i + super[i] x_{i+1} = rhs[i],  i = 0..n-1,
/// (sub[0] and super[n-1] are not used) by the Thomas algorithm: forward
/// elimination then back substitution, O(n). All four inputs have size
/// n >= 1. Without pivoting it is stable for diagonally dominant matrices;
/// nullopt if the sizes differ, n = 0, or a pivot is zero or not finite.
[[nodiscard]] std::optional<std::vector<Vec3>> solveTridiagonal(Span<const double> sub, Span<const double> diag,
                                                                Span<const double> super, Span<const Vec3> rhs);

/// Solves the cyclic tridiagonal system
///   sub[i] x_{i-1} + diag[i] x_i + super[i] x_{i+1} = rhs[i],  indices mod n,
/// so that sub[0] multiplies x_{n-1} and super[n-1] multiplies x_0, for
/// n >= 3. The corner entries are a rank-one update u v^T of a tridiagonal
/// matrix T, removed by the Sherman–Morrison formula
///   x = y - (v·y)/(1 + v·z) z,  T y = rhs,  T z = u,
/// with u = (g, 0, ..., 0, super[n-1]), v = (1, 0, ..., 0, sub[0]/g) and
/// g = -diag[0] (two Thomas solves, O(n)). nullopt if the sizes differ,
/// n < 3, or a pivot (or 1 + v·z) is zero or not finite.
[[nodiscard]] std::optional<std::vector<Vec3>> solveCyclicTridiagonal(Span<const double> sub, Span<const double> diag,
                                                                      Span<const double> super, Span<const Vec3> rhs);

/// The natural cubic spline through n >= 2 points: n - 1 pieces, piece i on
/// u in [i, i + 1] from P_i to P_{i+1}, C2 in u, with C''(0) = C''(n-1) = 0.
/// Two points give the straight segment traversed at constant speed.
/// nullopt if n < 2 (or the solve fails, which only non-finite input causes).
[[nodiscard]] std::optional<PiecewiseCubic> naturalCubicSpline(Span<const Point3> points);

/// The periodic cubic spline through n >= 3 points: n pieces, the last from
/// P_{n-1} back to P_0, C2 everywhere including the closing joint (the
/// first point is not repeated at the end). nullopt if n < 3.
[[nodiscard]] std::optional<PiecewiseCubic> periodicCubicSpline(Span<const Point3> points);

/// The clamped cubic spline through n >= 2 points with C'(0) = startTangent
/// and C'(n-1) = endTangent (derivatives in u): n - 1 pieces, C2 in u. It
/// reproduces any cubic polynomial sampled at u = 0..n-1 when given the
/// polynomial's own end derivatives. nullopt if n < 2.
[[nodiscard]] std::optional<PiecewiseCubic> clampedCubicSpline(Span<const Point3> points, const Vec3& startTangent,
                                                               const Vec3& endTangent);

}  // namespace swept
