// Bounds on a (rational) Bézier piece's derivatives over a stretch of its
// parameter, from the control points of the stretch alone: a polynomial's
// k-th derivative is the Bézier curve of its k-th differences (scaled), and
// lies in their convex hull; a rational piece C = A / w with w > 0 bounds
// its derivatives through the homogeneous ones by Leibniz's rule,
// C^(k) = (A^(k) - sum_{i>=1} C(k,i) w^(i) C^(k-i)) / w (The NURBS Book,
// eq. 4.8), each factor replaced by its bound and w by its least weight.
#pragma once

#include <array>

#include "swept/curve/bezier_piece.h"

namespace swept {

/// What pieceDerivativeBounds finds over [t0, t1] of a piece's local t.
struct DerivativeBounds {
    /// at[k] >= |C^(k)(t)| for every t in [t0, t1], k = 0..3 (by the local t).
    std::array<double, 4> at{};
    /// A lower bound on |C'(t)| over [t0, t1]; 0 where none is known.
    double leastSpeed = 0.0;
};

/// Bounds on the piece and its first three derivatives over [t0, t1]
/// (0 <= t0 < t1 <= 1), from the stretch's own control points (de Casteljau
/// subdivision). A piece of degree k or less has at[k + 1..] = 0. The least
/// speed is |C'| at the middle less at[2] times half the stretch.
[[nodiscard]] DerivativeBounds pieceDerivativeBounds(const BezierPiece& piece, double t0, double t1);

}  // namespace swept
