// Differential geometry of parametric surfaces S(u, v): the table of partial
// derivatives, the unit normal (with its limit where S_u × S_v vanishes) and
// the Gaussian, mean and principal curvatures from the first and second
// fundamental forms (do Carmo, Differential Geometry of Curves and Surfaces,
// §3-3; The NURBS Book, 2nd ed., §3.4 for the derivatives). The surface types
// (surface/bezier_patch.h, surface/nurbs_surface.h) compute the partials;
// everything here works on any surface through them.
#pragma once

#include <cassert>
#include <cstddef>
#include <vector>

#include "swept/math/interval.h"
#include "swept/math/vec.h"

namespace swept {

/// The partial derivatives S_{k,l} = ∂^{k+l} S / ∂u^k ∂v^l at one (u, v) for
/// k + l <= order (order >= 0): S_{0,0} is the point, S_{1,0} = S_u, S_{0,1} =
/// S_v, S_{1,1} = S_uv and so on. `d` is the (order + 1) × (order + 1) table,
/// row k, column l (d[k (order + 1) + l]); the entries with k + l > order are
/// zero (not computed).
struct SurfacePartials {
    int order = 0;
    std::vector<Vec3> d;

    /// The zero table of this order (>= 0).
    [[nodiscard]] static SurfacePartials withOrder(int order) {
        assert(order >= 0);
        const std::size_t side = static_cast<std::size_t>(order) + 1;
        return {order, std::vector<Vec3>(side * side, Vec3(0.0))};
    }
    [[nodiscard]] const Vec3& operator()(int k, int l) const noexcept { return d[index(k, l)]; }
    [[nodiscard]] Vec3& operator()(int k, int l) noexcept { return d[index(k, l)]; }

private:
    [[nodiscard]] std::size_t index(int k, int l) const noexcept {
        assert(k >= 0 && l >= 0 && k + l <= order);
        return static_cast<std::size_t>(k) * (static_cast<std::size_t>(order) + 1) + static_cast<std::size_t>(l);
    }
};

/// S_u × S_v counts as vanishing where |S_u × S_v| <= kNormalTolerance·g² with
/// g = max(|S_u|, |S_v|) (and each later Taylor term likewise, g the largest
/// Taylor coefficient of S_u and S_v up to its order). Rounding makes S_v at a
/// collapsed edge about ε·|S| instead of 0 (ε = 2.2e-16), so its direction is
/// noise there; 1e-8 ≈ √ε balances that noise (relative ε/δ at a parameter
/// distance δ from the edge) against the error of the limit used inside the
/// threshold (relative δ): both about 1e-8, times the ratio of the point's
/// size to its derivatives' (the sphere tests see up to 1.2e-7 next to a pole
/// of a sphere of radius 3000).
inline constexpr double kNormalTolerance = 1e-8;

/// The highest Taylor term of S_u × S_v that normalAt looks at (it needs the
/// partials up to order kMaxNormalOrder + 1).
inline constexpr int kMaxNormalOrder = 6;

/// A unit normal and where it came from.
struct SurfaceNormal {
    Vec3 normal{0.0};  ///< unit length where order >= 0; zero where order is -1
    /// 0: S_u × S_v / |S_u × S_v| itself. k >= 1: S_u × S_v vanishes at the
    /// point (a collapsed edge, a sphere's pole, parallel partials) and the
    /// normal is the limit along the way into the domain, from the k-th
    /// Taylor term of the cross product. -1: every term up to kMaxNormalOrder
    /// vanishes (the surface is a curve or a point around (u, v)).
    int order = -1;
};

/// The direction (a, b), a, b = ±1, along which normalAt approaches (u, v)
/// from inside the domain U × V: a = -1 at the upper end of U, else +1 (the
/// lower end and inside); b likewise in V. Inside the domain the limit is
/// taken from the side of increasing u and v.
[[nodiscard]] Vec2 inwardDirection(const Interval& U, const Interval& V, double u, double v) noexcept;

/// The unit normal from the partials (order >= 1): S_u × S_v normalised where
/// it does not vanish. Where it does and d.order >= 2, the first term of the
/// Taylor expansion of
///   f(t) = S_u(u + t a, v + t b) × S_v(u + t a, v + t b) = sum_k c_k t^k,
///   c_k = sum_{i+j=k} (D^i S_u / i!) × (D^j S_v / j!),  D = a ∂/∂u + b ∂/∂v,
/// that does not vanish (up to order d.order - 1 and kMaxNormalOrder),
/// normalised: as t > 0 it is the limit of the normals just inside the
/// domain, so it points the way its neighbours do. At a sphere's pole (S_v =
/// 0 along the edge) that is c_1 = S_u × S_uv, up to the sign of a.
[[nodiscard]] SurfaceNormal normalFromPartials(const SurfacePartials& d, const Vec2& direction) noexcept;

/// Curvatures of a surface at one point, with the normal n = S_u × S_v /
/// |S_u × S_v|. From the first fundamental form E = S_u·S_u, F = S_u·S_v,
/// G = S_v·S_v and the second L = S_uu·n, M = S_uv·n, N = S_vv·n:
///   K = (L N - M²) / (E G - F²),
///   H = (E N - 2 F M + G L) / (2 (E G - F²)),
///   κ_{1,2} = H ± sqrt(H² - K)  (κ1 >= κ2).
/// Sign convention: a normal curvature is positive where the surface bends
/// towards n. A sphere of radius r whose normals point outward has K = 1/r²,
/// H = -1/r, κ1 = κ2 = -1/r; with inward normals (the parametrisation turned
/// around) H = +1/r. K does not depend on the orientation.
struct SurfaceCurvature {
    double gaussian = 0.0;
    double mean = 0.0;
    double maxPrincipal = 0.0;  ///< κ1
    double minPrincipal = 0.0;  ///< κ2
    /// false where S_u × S_v vanishes (as for SurfaceNormal order 0): the
    /// fundamental forms are singular there and every value above is 0.
    bool regular = false;
};

/// The curvatures from the partials (d.order >= 2). Never NaN: 0 with
/// regular = false where E G - F² vanishes or a quotient is not finite.
[[nodiscard]] SurfaceCurvature curvatureFromPartials(const SurfacePartials& d) noexcept;

}  // namespace swept
