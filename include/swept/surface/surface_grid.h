// A surface evaluated on a tensor grid of parameters (u_i, v_j): positions,
// first partials and unit normals at every grid point. On a grid the basis
// functions of u_i and of v_j are computed once each (The NURBS Book, 2nd
// ed., A2.3; for a Bézier patch the Bernstein polynomials, the basis on
// clamped knots [0, 1]), and every point is two short sums:
//   R_l(u_i)  = sum_k N_k(u_i) P^w_kl,   R'_l(u_i) = sum_k N'_k(u_i) P^w_kl   (once per row i),
//   A = sum_l N_l(v_j) R_l,  A_u = sum_l N_l(v_j) R'_l,  A_v = sum_l N'_l(v_j) R_l,
// on the homogeneous points P^w = (w P, w); then S = A / w, S_u = (A_u - w_u S) / w,
// S_v = (A_v - w_v S) / w (eq. 4.20 at order 1). The sums over j run along
// contiguous arrays of one row, so the compiler vectorises them.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "swept/math/interval.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"
#include "swept/surface/bezier_patch.h"
#include "swept/surface/nurbs_surface.h"

namespace swept {

/// A surface sampled on countU × countV parameters: point (i, j) at
/// (u_i, v_j) is element i·countV + j of each array (row by row, i along u,
/// as the control nets are laid out).
struct SurfaceGrid {
    std::size_t countU = 0;
    std::size_t countV = 0;
    std::vector<Point3> positions;  ///< S(u_i, v_j)
    std::vector<Vec3> du;           ///< S_u(u_i, v_j)
    std::vector<Vec3> dv;           ///< S_v(u_i, v_j)
    /// The unit normal as normalAt gives it: S_u × S_v normalised, or where
    /// that is nearly zero (|S_u × S_v| <= 1e-6 max(|S_u|, |S_v|)², which
    /// holds wherever normalAt sees it vanish) normalAt itself, which takes
    /// the limit from inside the domain (a collapsed edge); zero where
    /// normalAt finds none.
    std::vector<Vec3> normals;
    /// How many normals came from normalAt (the nearly-vanishing ones).
    std::size_t pointwiseNormals = 0;

    [[nodiscard]] std::size_t size() const noexcept { return positions.size(); }
};

/// The patch on the grid u × v (each parameter clamped to [0, 1], NaN to
/// 0, as eval does), into `out`, whose arrays are reused (no allocation
/// when they are already large enough). Returns false, and leaves `out`
/// empty, if the patch is invalid (validate).
bool evalGridInto(const BezierPatch& patch, Span<const double> u, Span<const double> v, SurfaceGrid& out);

/// The surface on the grid u × v (each parameter clamped to the surface's
/// domain, NaN to its start; at an interior knot the span to its right, as
/// eval and partialDerivatives do), into `out`. Parameters in increasing
/// order are fastest (the v sums then run over long stretches of one knot
/// span), but any order is taken. Returns false, and leaves `out` empty, if
/// the surface is invalid (validate).
bool evalGridInto(const NurbsSurface& surface, Span<const double> u, Span<const double> v, SurfaceGrid& out);

/// evalGridInto into a new grid; nullopt if the patch or surface is invalid.
[[nodiscard]] std::optional<SurfaceGrid> evalGrid(const BezierPatch& patch, Span<const double> u, Span<const double> v);
[[nodiscard]] std::optional<SurfaceGrid> evalGrid(const NurbsSurface& surface, Span<const double> u,
                                                  Span<const double> v);

/// n >= 2 parameters spread evenly over the interval, t_i = a + (b - a) i / (n - 1),
/// with t_{n-1} = b exactly (as meshPatches samples [0, 1]); n = 1 gives {a},
/// n = 0 nothing.
[[nodiscard]] std::vector<double> uniformParameters(const Interval& domain, std::size_t n);

}  // namespace swept
