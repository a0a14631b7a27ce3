// The de Casteljau construction, level by level, for showing it.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "swept/math/span.h"
#include "swept/math/vec.h"
#include "swept/scene/swp_model.h"

namespace swept {

/// Every level of de Casteljau's algorithm for the Bézier curve of degree
/// n = cp.size() - 1 at t (Farin, Curves and Surfaces for CAGD, 5th ed., §3.1):
///   level 0:  P_i^0 = cp[i],                               i = 0..n
///   level k:  P_i^k = (1 - t) P_i^{k-1} + t P_{i+1}^{k-1},  i = 0..n-k
/// so level k holds n + 1 - k points and level n the single point B(t).
/// The left edge P_0^0, P_0^1, ..., P_0^n and the right edge P_0^n, P_1^{n-1},
/// ..., P_n^0 of the triangle are the control points of the curve's halves
/// on [0, t] and [t, 1]. Empty input gives no levels.
[[nodiscard]] std::vector<std::vector<Point3>> deCasteljauLevels(Span<const Point3> cp, double t);

/// Number of cubic Bézier pieces of a curve object: (n - 1) / 3 for bez2 /
/// bez3 with n control points, n - 3 for bsp2 / bsp3, 0 for anything else
/// (circles and surfaces have no control polygon).
[[nodiscard]] std::size_t bezierPieceCount(const SwpObject& object) noexcept;

/// The Bézier control points of piece `piece` of a curve object: P[3j..3j+3]
/// for bez2 / bez3, and for bsp2 / bsp3 the Bézier form of the uniform
/// B-spline segment on P[j..j+3] (Farin §7.6); nullopt when the object has no
/// such piece.
[[nodiscard]] std::optional<std::array<Point3, 4>> bezierPiece(const SwpObject& object, std::size_t piece);

}  // namespace swept
