// What the Bézier patch and the B-spline/NURBS surface code share: the
// homogeneous derivative table and its projection (The NURBS Book, A4.4),
// and the normal and curvature of any surface through its partials. Private
// to src/surface.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include <glm/vec4.hpp>

#include "swept/math/binomial.h"
#include "swept/math/interval.h"
#include "swept/math/vec.h"
#include "swept/surface/surface_differential.h"
#include "swept/surface/surface_error.h"

namespace swept::tensor {

/// A homogeneous point (w x, w y, w z, w).
using Homogeneous = glm::dvec4;

/// The homogeneous partials A_{k,l} (xyz: of w P, w: of w), k + l <= order,
/// as SurfacePartials lays them out: row k, column l of an (order + 1)² table.
struct HomogeneousPartials {
    int order = 0;
    std::vector<Homogeneous> d;

    [[nodiscard]] static HomogeneousPartials withOrder(int order) {
        const std::size_t side = static_cast<std::size_t>(order) + 1;
        return {order, std::vector<Homogeneous>(side * side, Homogeneous(0.0))};
    }
    [[nodiscard]] Homogeneous& operator()(int k, int l) noexcept {
        return d[static_cast<std::size_t>(k) * (static_cast<std::size_t>(order) + 1) + static_cast<std::size_t>(l)];
    }
    [[nodiscard]] const Homogeneous& operator()(int k, int l) const noexcept {
        return d[static_cast<std::size_t>(k) * (static_cast<std::size_t>(order) + 1) + static_cast<std::size_t>(l)];
    }
};

/// The partials of S = (w P) / w from the homogeneous ones (The NURBS Book,
/// eq. 4.20, A4.4); for a polynomial surface (w ≡ 1, A = S) the xyz as they are.
[[nodiscard]] inline SurfacePartials project(const HomogeneousPartials& A, bool rational) {
    SurfacePartials S = SurfacePartials::withOrder(A.order);
    for (int k = 0; k <= A.order; ++k)
        for (int l = 0; k + l <= A.order; ++l) {
            Vec3 v(A(k, l));
            if (rational) {
                for (int j = 1; j <= l; ++j) v -= binomial(l, j) * A(0, j).w * S(k, l - j);
                for (int i = 1; i <= k; ++i) {
                    v -= binomial(k, i) * A(i, 0).w * S(k - i, l);
                    for (int j = 1; j <= l; ++j) v -= binomial(k, i) * binomial(l, j) * A(i, j).w * S(k - i, l - j);
                }
                v /= A(0, 0).w;
            }
            S(k, l) = v;
        }
    return S;
}

/// The unit normal of a surface at (u, v) of its domain U × V, with
/// partialsAt(order) its partials there: first from order 1, and only where
/// S_u × S_v vanishes again from order kMaxNormalOrder + 1 for the limit.
template <class PartialsAt>
[[nodiscard]] SurfaceNormal normalWith(const PartialsAt& partialsAt, const Interval& U, const Interval& V, double u,
                                       double v) {
    const SurfaceNormal first = normalFromPartials(partialsAt(1), inwardDirection(U, V, u, v));
    if (first.order == 0) return first;
    return normalFromPartials(partialsAt(kMaxNormalOrder + 1), inwardDirection(U, V, u, v));
}

/// The net's part of a surface check, after the degrees and knots: `count`
/// points, then no weights (polynomial) or one finite weight > 0 per point.
inline void checkNet(SurfaceError& e, std::size_t pointCount, const std::vector<double>& weights,
                     std::size_t count) noexcept {
    if (pointCount != count) {
        e.pointCount = true;
        return;
    }
    if (!weights.empty()) e.weights = checkWeights(weights, count).error;
}

}  // namespace swept::tensor
