// The machinery behind swept/curve/bezier_curve.h, private to it: the templates
// there are instantiated for the caller's types, so this must be a header,
// but nothing in it is part of the API and it may change at any time.
#pragma once

#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <glm/common.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "swept/curve/bezier.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/math/box.h"
#include "swept/math/convex_hull.h"
#include "swept/math/roots.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

namespace detail {

/// Control points up to this count are evaluated in a stack buffer.
inline constexpr std::size_t kBezierStackPoints = 16;

/// de Casteljau's algorithm on w[0..m-1] in place: m - 1 levels of
/// w_i <- w_i + t (w_{i+1} - w_i); returns the apex. Every level is a convex
/// combination for t in [0, 1], so the rounding error stays within a few
/// ulps of max |P_i| per level.
template <class P>
[[nodiscard]] P deCasteljauInPlace(P* w, std::size_t m, double t) noexcept {
    for (std::size_t level = 1; level < m; ++level)
        for (std::size_t i = 0; i + level < m; ++i) w[i] = w[i] + t * (w[i + 1] - w[i]);
    return w[0];
}

/// Applies f to a scratch copy of the first m entries of src (stack buffer
/// for small m) and returns f's result.
template <class P, class F>
[[nodiscard]] P withScratch(const P* src, std::size_t m, F&& f) noexcept {
    if (m <= kBezierStackPoints) {
        std::array<P, kBezierStackPoints> w;
        for (std::size_t i = 0; i < m; ++i) w[i] = src[i];
        return f(w.data(), m);
    }
    std::vector<P> w(src, src + m);
    return f(w.data(), m);
}

}  // namespace detail

}  // namespace swept
