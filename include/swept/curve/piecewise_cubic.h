// A chain of cubic Bézier pieces: the curve type behind the course's bez2/bez3
// and (after a change of basis) bsp2/bsp3.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "swept/curve/bezier.h"
#include "swept/curve/curve.h"
#include "swept/math/interval.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Piece index and local parameter of a global parameter u.
struct PieceParam {
    std::size_t piece = 0;
    double t = 0.0;  // in [0, 1]
};

/// Piecewise cubic curve: piece k is a cubic Bézier segment on the global
/// parameter u in [k, k + 1], so the domain is [0, pieceCount()]. Pieces are
/// meant to join (piece k ends where piece k + 1 starts) but nothing enforces
/// it; continuity is a property of the data, reported by analysis code.
struct PiecewiseCubic {
    std::vector<CubicBezier<Point3>> pieces;

    [[nodiscard]] std::size_t pieceCount() const noexcept { return pieces.size(); }
    [[nodiscard]] Interval domain() const noexcept { return {0.0, static_cast<double>(pieces.size())}; }

    /// Piece k = min(floor(u), n - 1) and t = u - k, for u in the domain
    /// (values outside are clamped to it). At an interior joint u = k the
    /// following piece is chosen, with t = 0.
    [[nodiscard]] PieceParam locate(double u) const noexcept;

    /// C(u).
    [[nodiscard]] Point3 eval(double u) const noexcept;
    /// C'(u) = dC/du, exact (the hodograph of the piece).
    [[nodiscard]] Vec3 derivative(double u) const noexcept;
    /// C''(u).
    [[nodiscard]] Vec3 secondDerivative(double u) const noexcept;
    /// C'''(u), constant on each piece.
    [[nodiscard]] Vec3 thirdDerivative(double u) const noexcept;
};

/// Piecewise cubic Bézier through 3k + 1 control points, k >= 1: piece j uses
/// P[3j .. 3j+3], and consecutive pieces share their end point. Returns
/// nullopt for any other count.
[[nodiscard]] std::optional<PiecewiseCubic> piecewiseBezier(Span<const Point3> cp);

/// The cubic Bézier segment equal to the uniform cubic B-spline segment on
/// the window Q0..Q3 (Farin, Curves and Surfaces for CAGD, §7.6):
///   b0 = (Q0 + 4 Q1 + Q2)/6,  b1 = (4 Q1 + 2 Q2)/6,
///   b2 = (2 Q1 + 4 Q2)/6,     b3 = (Q1 + 4 Q2 + Q3)/6.
[[nodiscard]] CubicBezier<Point3> uniformBSplineSegment(const Point3& q0, const Point3& q1, const Point3& q2,
                                                        const Point3& q3) noexcept;

/// Uniform cubic B-spline on n >= 4 control points as n - 3 Bézier pieces,
/// one per window P[j .. j+3]; the result is C2 where the pieces meet.
/// Repeating the first three points at the end closes the curve (C2 loop);
/// tripling an end point makes the curve reach it. nullopt if n < 4.
[[nodiscard]] std::optional<PiecewiseCubic> uniformCubicBSpline(Span<const Point3> cp);

}  // namespace swept
