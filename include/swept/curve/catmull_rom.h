// Catmull–Rom splines: C1 cubic interpolation of every given point, with
// uniform, chordal or centripetal parameterization, as Bézier pieces.
//
// The knots are t_0 = 0, t_{i+1} = t_i + |P_{i+1} - P_i|^alpha with alpha = 0
// (uniform), 1 (chordal) or 1/2 (centripetal). On [t_i, t_{i+1}] the curve is
// the Barry–Goldman pyramid over P_{i-1}..P_{i+2} (Barry & Goldman, "A
// recursive evaluation algorithm for a class of Catmull–Rom splines",
// SIGGRAPH 1988), which is the cubic Hermite segment with the tangents
//   m_i = (P_i - P_{i-1})/Δ_{i-1} - (P_{i+1} - P_{i-1})/(Δ_{i-1} + Δ_i) + (P_{i+1} - P_i)/Δ_i
//       = Δ_i/(Δ_{i-1}(Δ_{i-1} + Δ_i)) (P_i - P_{i-1}) + Δ_{i-1}/(Δ_i(Δ_{i-1} + Δ_i)) (P_{i+1} - P_i),
// Δ_i = t_{i+1} - t_i, given as dC/dt. With alpha = 0 this is the textbook
// m_i = (P_{i+1} - P_{i-1})/2 and the matrix form
//   C(s) = [1 s s^2 s^3] · (1/2)[0 2 0 0; -1 0 1 0; 2 -5 4 -1; -1 3 -3 1] · [P_{i-1} P_i P_{i+1} P_{i+2}]^T.
//
// The centripetal choice never forms a cusp or a self-intersection inside a
// segment and stays closer to the control polygon (Yuksel, Schaefer & Keyser,
// "Parameterization and applications of Catmull–Rom curves", Computer-Aided
// Design 43(7), 2011); uniform Catmull–Rom can loop or cusp where chord
// lengths differ a lot.
#pragma once

#include <optional>
#include <vector>

#include "swept/curve/piecewise_cubic.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Knot spacing of a Catmull–Rom spline: Δ_i = |P_{i+1} - P_i|^alpha.
enum class CatmullRomParam {
    Uniform,      ///< alpha = 0: Δ_i = 1
    Chordal,      ///< alpha = 1: Δ_i = chord length
    Centripetal,  ///< alpha = 1/2: Δ_i = square root of the chord length
};

/// The exponent alpha of a parameterization (0, 1 or 0.5).
[[nodiscard]] constexpr double alphaOf(CatmullRomParam param) noexcept {
    return param == CatmullRomParam::Uniform ? 0.0 : param == CatmullRomParam::Chordal ? 1.0 : 0.5;
}

/// The knots t_0 = 0 < t_1 < ... of the Catmull–Rom spline through the
/// points: one per distinct point (consecutive repeats removed, and for a
/// closed curve a last point equal to the first), plus for a closed curve a
/// final knot for the return to the first point. Empty if there are fewer
/// than 2 distinct points.
[[nodiscard]] std::vector<double> catmullRomKnots(Span<const Point3> points,
                                                  CatmullRomParam param = CatmullRomParam::Centripetal,
                                                  bool closed = false);

/// The Catmull–Rom spline through every given point, as a PiecewiseCubic:
/// piece k runs from the k-th to the (k+1)-th distinct point.
///
/// - Repeated consecutive points are skipped (a zero chord has no direction
///   and would make the non-uniform tangent 0/0); so is a last point equal
///   to the first on a closed curve. Distinct points, however close, are kept.
/// - Open curve: the end tangents come from reflected phantom points
///   P_{-1} = 2 P_0 - P_1 and P_n = 2 P_{n-1} - P_{n-2} with Δ_{-1} = Δ_0 and
///   Δ_{n-1} = Δ_{n-2}, which reduces to m_0 = (P_1 - P_0)/Δ_0 and
///   m_{n-1} = (P_{n-1} - P_{n-2})/Δ_{n-2}: each end leaves along its chord.
///   n - 1 pieces for n distinct points (n >= 2).
/// - Closed curve: indices wrap around, n pieces for n >= 3 distinct points,
///   the last ending bitwise on the first point with the same tangent (a C1
///   loop in t).
///
/// Continuity: C1 in the spline's own parameter t. Piece k maps
/// [t_k, t_{k+1}] to u in [k, k + 1], so dC/du = Δ_k dC/dt: with Uniform the
/// curve is C1 in u as well; with Chordal and Centripetal dC/du has the same
/// direction on both sides of a joint but speeds in the ratio Δ_k/Δ_{k-1},
/// so the curve is G1 (not C1) in u. Both hold where m_k != 0; m_k vanishes
/// only where the polygon doubles back on itself along a line. The curve is
/// C2 in neither parameter.
/// nullopt if there are too few distinct points.
[[nodiscard]] std::optional<PiecewiseCubic> catmullRomSpline(Span<const Point3> points,
                                                             CatmullRomParam param = CatmullRomParam::Centripetal,
                                                             bool closed = false);

}  // namespace swept
