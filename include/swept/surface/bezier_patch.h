// Tensor-product Bézier patches of any degrees m × n on (u, v) in [0, 1]²,
// polynomial or rational:
//   S(u, v) = sum_{i=0}^{m} sum_{j=0}^{n} B_{i,m}(u) B_{j,n}(v) w_ij P_ij
//             / sum_i sum_j B_{i,m}(u) B_{j,n}(v) w_ij
// (Farin, Curves and Surfaces for CAGD, 5th ed., ch. 16; The NURBS Book,
// 2nd ed., §3.4 and §4.4), evaluated by de Casteljau's algorithm in both
// directions on the homogeneous points (w_ij P_ij, w_ij).
#pragma once

#include <cstddef>
#include <vector>

#include "swept/math/vec.h"
#include "swept/surface/surface_differential.h"
#include "swept/surface/surface_error.h"

namespace swept {

/// A Bézier patch of degree m = degreeU in u and n = degreeV in v.
///
/// Layout: `points` holds the (m + 1)(n + 1) control points row by row,
/// P_ij = points[i (n + 1) + j], i = 0..m along u, j = 0..n along v (a row
/// is one u index: the control polygon of the curve S(u_i, ·)). `weights` is
/// empty for a polynomial patch (every w_ij = 1), or holds one weight > 0 per
/// control point in the same layout. The corners are S(0,0) = P_00,
/// S(0,1) = P_0n, S(1,0) = P_m0, S(1,1) = P_mn.
struct BezierPatch {
    int degreeU = 3;
    int degreeV = 3;
    std::vector<Point3> points;
    std::vector<double> weights;

    [[nodiscard]] bool rational() const noexcept { return !weights.empty(); }
    [[nodiscard]] std::size_t countU() const noexcept { return static_cast<std::size_t>(degreeU) + 1; }
    [[nodiscard]] std::size_t countV() const noexcept { return static_cast<std::size_t>(degreeV) + 1; }
    /// P_ij.
    [[nodiscard]] const Point3& point(std::size_t i, std::size_t j) const noexcept { return points[i * countV() + j]; }

    /// S(u, v) by de Casteljau's algorithm: along v in every row, then along
    /// u through the row results (on homogeneous points when rational); u
    /// and v clamped to [0, 1], NaN to 0. The patch must be valid.
    [[nodiscard]] Point3 eval(double u, double v) const noexcept;
};

/// Checks a patch: degrees in [1, kMaxBSplineDegree] (SurfaceError::u, ::v
/// as BadDegree), (m + 1)(n + 1) points (pointCount), and either no weights
/// or one finite weight > 0 per point (weights).
[[nodiscard]] SurfaceError validate(const BezierPatch& patch) noexcept;

/// The partial derivatives S_{k,l}(u, v) for k + l <= order (order >= 0), u
/// and v clamped to [0, 1]. A polynomial patch's come from the forward
/// differences of the net (Farin §16.5),
///   ∂^{k+l}S/∂u^k∂v^l = m!/(m-k)! n!/(n-l)! sum_i sum_j Δ^{k,l} P_ij B_{i,m-k}(u) B_{j,n-l}(v),
/// each evaluated by de Casteljau (zero for k > m or l > n). A rational
/// patch's come from those of its homogeneous form, A_{k,l} (of w P) and
/// w_{k,l} (of w), by The NURBS Book, eq. 4.20 and A4.4:
///   S_{k,l} = (A_{k,l} - sum_{i=1}^{k} C(k,i) w_{i,0} S_{k-i,l} - sum_{j=1}^{l} C(l,j) w_{0,j} S_{k,l-j}
///              - sum_{i=1}^{k} C(k,i) sum_{j=1}^{l} C(l,j) w_{i,j} S_{k-i,l-j}) / w_{0,0}.
[[nodiscard]] SurfacePartials partialDerivatives(const BezierPatch& patch, double u, double v, int order);

/// The unit normal at (u, v) (normalFromPartials): S_u × S_v normalised, or
/// where that vanishes (a collapsed edge, as at the top of the Utah teapot's
/// lid) its limit from inside [0, 1]² (inwardDirection). Orientation: that of
/// S_u × S_v.
[[nodiscard]] SurfaceNormal normalAt(const BezierPatch& patch, double u, double v);

/// Gaussian, mean and principal curvatures at (u, v) (curvatureFromPartials,
/// its sign convention: positive bending towards S_u × S_v).
[[nodiscard]] SurfaceCurvature curvatureAt(const BezierPatch& patch, double u, double v);

}  // namespace swept
