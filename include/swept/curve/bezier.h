// Bézier segments of degree 1 to 3 on t in [0, 1], as small value types.
//
// The derivative of a Bézier curve of degree n is a Bézier curve of degree
// n - 1 (its hodograph) with control points n·(P_{i+1} - P_i) (Farin, Curves
// and Surfaces for CAGD, 5th ed., §4.3), so every derivative here is exact.
// The segments follow the curve protocol (curve/curve.h) on t in [0, 1]
// through their hodographs.
#pragma once

#include <array>
#include <utility>

#include "swept/curve/curve.h"
#include "swept/math/vec.h"

namespace swept {

/// Straight segment (1 - t)·P0 + t·P1.
template <class P>
struct LinearBezier {
    std::array<P, 2> cp;

    [[nodiscard]] constexpr P eval(double t) const noexcept { return cp[0] + t * (cp[1] - cp[0]); }
    /// The constant derivative P1 - P0.
    [[nodiscard]] constexpr P derivative() const noexcept { return cp[1] - cp[0]; }
};

/// Quadratic Bézier, B(t) = (1-t)^2 P0 + 2t(1-t) P1 + t^2 P2.
template <class P>
struct QuadraticBezier {
    std::array<P, 3> cp;

    /// de Casteljau evaluation (two levels of linear interpolation).
    [[nodiscard]] constexpr P eval(double t) const noexcept {
        const P a = cp[0] + t * (cp[1] - cp[0]);
        const P b = cp[1] + t * (cp[2] - cp[1]);
        return a + t * (b - a);
    }
    /// Hodograph B'(t) = 2(1-t)(P1 - P0) + 2t(P2 - P1).
    [[nodiscard]] constexpr LinearBezier<P> derivative() const noexcept {
        return {{2.0 * (cp[1] - cp[0]), 2.0 * (cp[2] - cp[1])}};
    }
};

/// Cubic Bézier, B(t) = sum_{i=0}^{3} C(3,i) t^i (1-t)^{3-i} P_i, t in [0, 1].
template <class P>
struct CubicBezier {
    std::array<P, 4> cp;

    /// de Casteljau evaluation: three levels of linear interpolation, which
    /// stays inside the convex hull of the control points in floating point.
    [[nodiscard]] constexpr P eval(double t) const noexcept {
        const P a = cp[0] + t * (cp[1] - cp[0]);
        const P b = cp[1] + t * (cp[2] - cp[1]);
        const P c = cp[2] + t * (cp[3] - cp[2]);
        const P d = a + t * (b - a);
        const P e = b + t * (c - b);
        return d + t * (e - d);
    }
    /// Hodograph B'(t), the quadratic with control points 3(P_{i+1} - P_i).
    [[nodiscard]] constexpr QuadraticBezier<P> derivative() const noexcept {
        return {{3.0 * (cp[1] - cp[0]), 3.0 * (cp[2] - cp[1]), 3.0 * (cp[3] - cp[2])}};
    }
    /// The two halves of the curve split at t by de Casteljau subdivision;
    /// together they trace the same points as the original.
    [[nodiscard]] constexpr std::pair<CubicBezier, CubicBezier> splitAt(double t) const noexcept {
        const P a = cp[0] + t * (cp[1] - cp[0]);
        const P b = cp[1] + t * (cp[2] - cp[1]);
        const P c = cp[2] + t * (cp[3] - cp[2]);
        const P d = a + t * (b - a);
        const P e = b + t * (c - b);
        const P m = d + t * (e - d);
        return {CubicBezier{{cp[0], a, d, m}}, CubicBezier{{m, e, c, cp[3]}}};
    }
};

}  // namespace swept
