// The de Casteljau construction, level by level, for showing it.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "swept/curve/bezier_chain.h"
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

/// The rational construction: the same levels on the homogeneous points
/// (w_i P_i, w_i), each point shown projected (divided by its weight), so
/// the last level is the rational curve's point. Empty weights: polynomial.
[[nodiscard]] std::vector<std::vector<Point3>> deCasteljauLevels(Span<const Point3> cp, Span<const double> weights,
                                                                 double t);

/// Number of Bézier pieces of a curve object (scene/build.h chainOfObject):
/// (n - 1) / 3 for bez2 / bez3 with n control points, n - 3 for bsp2 / bsp3,
/// one per non-empty knot span of a bspline or nurbs, one per segment of the
/// interpolating splines; 0 for circles (they have no control points to
/// select) and surfaces.
[[nodiscard]] std::size_t bezierPieceCount(const SwpObject& object);

/// The Bézier control points (and weights, for a NURBS) of piece `piece` of
/// a curve object: P[3j..3j+3] for bez2 / bez3, and for bsp2 / bsp3 the
/// Bézier form of the uniform B-spline segment on P[j..j+3] (Farin §7.6);
/// the pieces of chainOfObject for swept's kinds. nullopt when the object has
/// no such piece.
[[nodiscard]] std::optional<BezierPiece> bezierPiece(const SwpObject& object, std::size_t piece);

}  // namespace swept
