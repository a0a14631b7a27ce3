// Tensor-product B-spline and NURBS surfaces:
//   S(u, v) = sum_i sum_j N_{i,p}(u) N_{j,q}(v) w_ij P_ij / sum_i sum_j N_{i,p}(u) N_{j,q}(v) w_ij
// of degree p in u and q in v on the knot vectors U and V (Piegl & Tiller,
// The NURBS Book, 2nd ed., §3.4 and §4.4). Evaluation and derivatives by
// A3.5/A3.6 and A4.3/A4.4 on the curve layer's basis functions; knot
// insertion, Bézier decomposition and degree elevation apply the curve
// routines (curve/bspline.h, on homogeneous points as curve/nurbs.h does) to
// every row or column of the control net.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "swept/math/interval.h"
#include "swept/math/vec.h"
#include "swept/surface/bezier_patch.h"
#include "swept/surface/surface_differential.h"
#include "swept/surface/surface_error.h"

namespace swept {

/// A B-spline surface (no weights) or a NURBS surface (one weight per
/// control point): a B-spline surface is the NURBS surface with every
/// w_ij = 1, and every function here takes both.
///
/// Layout: countU() = |U| - p - 1 control points along u, countV() = |V| - q - 1
/// along v, stored row by row: P_ij = points[i countV() + j], i along u, j
/// along v (as BezierPatch; row i is the control polygon of the curve in v
/// that u-index i contributes). weights is empty or has the same layout.
/// The domain is [U_p, U_{|U|-p-1}] × [V_q, V_{|V|-q-1}]; u and v outside it
/// are clamped to it (NaN to its start), and at an interior knot the
/// derivatives are those of the span to its right (at the end of a domain,
/// of the last span), as for curves.
struct NurbsSurface {
    int degreeU = 3;
    int degreeV = 3;
    std::vector<double> knotsU;
    std::vector<double> knotsV;
    std::vector<Point3> points;
    std::vector<double> weights;

    [[nodiscard]] bool rational() const noexcept { return !weights.empty(); }
    [[nodiscard]] std::size_t countU() const noexcept;
    [[nodiscard]] std::size_t countV() const noexcept;
    /// P_ij.
    [[nodiscard]] const Point3& point(std::size_t i, std::size_t j) const noexcept { return points[i * countV() + j]; }
    [[nodiscard]] Interval domainU() const noexcept;
    [[nodiscard]] Interval domainV() const noexcept;

    /// S(u, v) (The NURBS Book, A3.5, and A4.3 on the homogeneous points when
    /// rational). The surface must be valid.
    [[nodiscard]] Point3 eval(double u, double v) const noexcept;
};

/// Checks the surface: degree p and U against countU() points
/// (validateKnots: p in [1, kMaxBSplineDegree], at least p + 1 points,
/// finite non-decreasing knots, multiplicities at most p + 1, a non-empty
/// domain), the same for q and V, then points.size() == countU() · countV(),
/// then the weights (none, or one finite weight > 0 per point).
[[nodiscard]] SurfaceError validate(const NurbsSurface& surface) noexcept;

/// The B-spline surface of these parts, or nullopt if validate rejects it.
[[nodiscard]] std::optional<NurbsSurface> bsplineSurface(int degreeU, int degreeV, std::vector<double> knotsU,
                                                         std::vector<double> knotsV, std::vector<Point3> points);

/// The NURBS surface of these parts (weights in the layout of the points),
/// or nullopt if validate rejects it.
[[nodiscard]] std::optional<NurbsSurface> nurbsSurface(int degreeU, int degreeV, std::vector<double> knotsU,
                                                       std::vector<double> knotsV, std::vector<Point3> points,
                                                       std::vector<double> weights);

/// The patch as a surface on clamped knots [0 (m+1 times), 1 (m+1 times)] ×
/// [0 (n+1 times), 1 (n+1 times)]: the same surface on [0, 1]².
[[nodiscard]] NurbsSurface toNurbsSurface(const BezierPatch& patch);

/// The partial derivatives S_{k,l}(u, v) for k + l <= order (order >= 0):
/// The NURBS Book, A3.6 (sums of the basis function derivatives of A2.3
/// times the control points, zero for k > p or l > q), on the homogeneous
/// points when rational, then eq. 4.20 / A4.4 (see partialDerivatives of a
/// BezierPatch for the formula).
[[nodiscard]] SurfacePartials partialDerivatives(const NurbsSurface& surface, double u, double v, int order);

/// The unit normal at (u, v) (normalFromPartials): S_u × S_v normalised, or
/// where that vanishes (a collapsed edge: the poles of nurbsSphere) its
/// limit from inside the domain (inwardDirection).
[[nodiscard]] SurfaceNormal normalAt(const NurbsSurface& surface, double u, double v);

/// Gaussian, mean and principal curvatures at (u, v) (curvatureFromPartials).
[[nodiscard]] SurfaceCurvature curvatureAt(const NurbsSurface& surface, double u, double v);

/// A parameter direction of a surface.
enum class SurfaceDirection { U, V };

/// The surface with the knot t inserted r times in one direction (A5.1 on
/// every column for U, every row for V: The NURBS Book, A5.3): the same
/// surface with r more rows (U) or columns (V). nullopt in the cases of
/// insertKnot for curves (r < 0, t outside that direction's domain, or a
/// multiplicity above the degree); r = 0 returns the surface.
[[nodiscard]] std::optional<NurbsSurface> insertKnot(const NurbsSurface& surface, SurfaceDirection direction, double t,
                                                     int r);

/// The surface at degree p + t in u (direction U) or q + t in v (V), by
/// elevateDegree of the curve layer on every column or row: clamped to its
/// domain in that direction, each distinct knot's multiplicity raised by t.
/// nullopt if t < 0 or the new degree exceeds kMaxBSplineDegree; t = 0
/// returns the surface.
[[nodiscard]] std::optional<NurbsSurface> elevateDegree(const NurbsSurface& surface, SurfaceDirection direction, int t);

/// The strips of the surface that are Bézier in one direction: for each
/// non-empty span [b_k, b_{k+1}] of that direction (domainBreakpoints), the
/// surface on it reparametrised to [0, 1] there, on knots 0 (degree + 1
/// times), 1 (degree + 1 times); the other direction keeps its knots. In order.
[[nodiscard]] std::vector<NurbsSurface> decomposeToBezier(const NurbsSurface& surface, SurfaceDirection direction);

/// Every Bézier patch of the surface, row by row: patch a · spansV + b is the
/// surface on [bu_a, bu_{a+1}] × [bv_b, bv_{b+1}] (the breakpoints of U and V)
/// reparametrised to [0, 1]², spansV the number of non-empty spans in v.
[[nodiscard]] std::vector<BezierPatch> decomposeToBezierPatches(const NurbsSurface& surface);

}  // namespace swept
