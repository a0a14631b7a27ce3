// A (rational) Bézier segment: the one piece type that NURBS decomposition,
// B-spline conversion and every chain of pieces share.
#pragma once

#include <vector>

#include "swept/math/vec.h"

namespace swept {

/// One Bézier segment of degree n = cp.size() - 1 on its local t in [0, 1]:
///   B(t) = sum_i B_{i,n}(t) w_i P_i / sum_i B_{i,n}(t) w_i
/// (Farin, Curves and Surfaces for CAGD, the chapter on rational Bézier
/// curves), polynomial when `weights` is empty (all w_i = 1); otherwise one
/// weight w_i > 0 per control point.
struct BezierPiece {
    std::vector<Point3> cp;
    std::vector<double> weights;

    [[nodiscard]] int degree() const noexcept { return static_cast<int>(cp.size()) - 1; }
    [[nodiscard]] bool rational() const noexcept { return !weights.empty(); }

    /// B(t) by de Casteljau's algorithm on the homogeneous points (w_i P_i, w_i).
    [[nodiscard]] Point3 eval(double t) const noexcept;
};

}  // namespace swept
