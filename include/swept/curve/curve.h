// The generic curve protocol, and its overloads for the Bézier segments and
// the piecewise cubic.
//
// Generic algorithms (arc length, nearest point, curvature, flattening,
// sampling, continuity) work on any curve type C through four free functions
// in namespace swept, declared next to the type (function templates for
// templated types) and found by argument-dependent lookup:
//
//     Interval domainOf(const C& c) noexcept;              // parameter interval [lo, hi]
//     P evalAt(const C& c, double t) noexcept;             // C(t), P = Point2 or Point3
//     V derivativeAt(const C& c, double t) noexcept;       // C'(t), exact
//     V secondDerivativeAt(const C& c, double t) noexcept; // C''(t), exact
//
// - The derivatives are exact (from the curve's own derivative, e.g. the
//   hodograph of a Bézier segment), never finite differences.
// - Parameters outside the domain are clamped to it, so a generic algorithm
//   may evaluate at lo and hi without care for rounding just past them.
// - V is the vector type of P (Point2 and Vec2 are one type, as are Point3
//   and Vec3).
// - At an interior joint of a piecewise curve the derivatives are those of
//   the following piece (the convention of PiecewiseCubic::locate).
//
// This header provides the protocol for QuadraticBezier<P>, CubicBezier<P>
// (both on [0, 1]) and PiecewiseCubic (on [0, pieceCount()]), and includes
// bezier_curve.h, which provides it for BezierCurve<P> of any degree.
#pragma once

#include <utility>

#include "swept/curve/bezier.h"
#include "swept/curve/bezier_curve.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/math/vec.h"

namespace swept {

/// The point type of a curve type C under the protocol (Point2 or Point3).
template <class C>
using PointOf = decltype(evalAt(std::declval<const C&>(), 0.0));

// ---- QuadraticBezier<P>: t in [0, 1] ----

template <class P>
[[nodiscard]] constexpr Interval domainOf(const QuadraticBezier<P>&) noexcept {
    return {0.0, 1.0};
}
template <class P>
[[nodiscard]] constexpr P evalAt(const QuadraticBezier<P>& b, double t) noexcept {
    return b.eval(clampUnit(t));
}
/// B'(t) = 2(1-t)(P1 - P0) + 2t(P2 - P1).
template <class P>
[[nodiscard]] constexpr P derivativeAt(const QuadraticBezier<P>& b, double t) noexcept {
    return b.derivative().eval(clampUnit(t));
}
/// B'' = 2(P2 - 2 P1 + P0), constant.
template <class P>
[[nodiscard]] constexpr P secondDerivativeAt(const QuadraticBezier<P>& b, double) noexcept {
    return 2.0 * (b.cp[2] - 2.0 * b.cp[1] + b.cp[0]);
}

// ---- CubicBezier<P>: t in [0, 1] ----

template <class P>
[[nodiscard]] constexpr Interval domainOf(const CubicBezier<P>&) noexcept {
    return {0.0, 1.0};
}
template <class P>
[[nodiscard]] constexpr P evalAt(const CubicBezier<P>& b, double t) noexcept {
    return b.eval(clampUnit(t));
}
/// B'(t), the quadratic hodograph 3(P_{i+1} - P_i) at t.
template <class P>
[[nodiscard]] constexpr P derivativeAt(const CubicBezier<P>& b, double t) noexcept {
    return b.derivative().eval(clampUnit(t));
}
/// B''(t) = 6[(1-t)(P2 - 2P1 + P0) + t(P3 - 2P2 + P1)].
template <class P>
[[nodiscard]] constexpr P secondDerivativeAt(const CubicBezier<P>& b, double t) noexcept {
    return b.derivative().derivative().eval(clampUnit(t));
}

// ---- PiecewiseCubic: u in [0, pieceCount()] (PiecewiseCubic::locate clamps) ----

[[nodiscard]] inline Interval domainOf(const PiecewiseCubic& c) noexcept { return c.domain(); }
[[nodiscard]] inline Point3 evalAt(const PiecewiseCubic& c, double u) noexcept { return c.eval(u); }
[[nodiscard]] inline Vec3 derivativeAt(const PiecewiseCubic& c, double u) noexcept { return c.derivative(u); }
[[nodiscard]] inline Vec3 secondDerivativeAt(const PiecewiseCubic& c, double u) noexcept {
    return c.secondDerivative(u);
}

}  // namespace swept
