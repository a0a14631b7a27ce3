// A curve and its derivatives at many parameters in one call: what a
// caller with an array of parameters (the Python module, a benchmark)
// hands over at once instead of calling evalAt per sample.
#pragma once

#include <cstddef>
#include <type_traits>

#include "swept/curve/bspline.h"
#include "swept/curve/curve.h"
#include "swept/curve/nurbs.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Writes C(u_i) and, up to `order` (0, 1 or 2), C'(u_i) and C''(u_i) for
/// every parameter, each vector as `dims` (2 or 3) doubles: derivative k of
/// sample i starts at out[(k n + i) dims], n = u.size(), so `out` holds
/// (order + 1) n dims doubles. A 2D caller takes x and y and leaves out z.
/// Parameters are clamped to the domain as evalAt does (the caller checks
/// them if it must refuse those outside). B-splines and NURBS find the knot
/// span once per parameter for all orders (evalWithDerivatives); other
/// curves use the protocol's evalAt, derivativeAt and secondDerivativeAt.
template <class C>
void evaluateBatch(const C& c, Span<const double> u, int order, int dims, double* out) noexcept {
    const std::size_t n = u.size();
    const std::size_t d = static_cast<std::size_t>(dims);
    auto put = [&](int k, std::size_t i, const Vec3& v) {
        double* p = out + (static_cast<std::size_t>(k) * n + i) * d;
        for (std::size_t j = 0; j < d; ++j) p[j] = v[static_cast<int>(j)];
    };
    for (std::size_t i = 0; i < n; ++i) {
        if constexpr (std::is_same_v<C, BSpline> || std::is_same_v<C, Nurbs>) {
            if (order > 0) {
                const Jet jet = evalWithDerivatives(c, u[i]);  // clamps u itself
                put(0, i, jet.position);
                put(1, i, jet.d1);
                if (order > 1) put(2, i, jet.d2);
                continue;
            }
        }
        put(0, i, evalAt(c, u[i]));
        if (order > 0) put(1, i, derivativeAt(c, u[i]));
        if (order > 1) put(2, i, secondDerivativeAt(c, u[i]));
    }
}

}  // namespace swept
