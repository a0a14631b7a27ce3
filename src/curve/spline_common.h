// What the B-spline and the NURBS code share: both curves have a degree p,
// knots U and control points P, and are evaluated on the knot span that
// holds the parameter. Private to src/curve.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "swept/curve/bspline.h"
#include "swept/math/interval.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept::spline {

/// The domain [U[p], U[m-p]] of degree p on the knots U (m + 1 knots).
[[nodiscard]] inline Interval domainOf(int p, const std::vector<double>& U) noexcept {
    const std::size_t m = U.size() - 1;
    return {U[static_cast<std::size_t>(p)], U[m - static_cast<std::size_t>(p)]};
}

template <class Spline>
[[nodiscard]] Span<const double> knotsOf(const Spline& c) noexcept {
    return {c.knots.data(), c.knots.size()};
}

/// u clamped to the domain of c.
template <class Spline>
[[nodiscard]] double clampToDomain(const Spline& c, double u) noexcept {
    const Interval d = c.domain();
    return std::clamp(u, d.lo, d.hi);
}

/// The knot span of c holding u, a parameter in the domain (findSpan, The
/// NURBS Book A2.1).
template <class Spline>
[[nodiscard]] std::size_t spanOf(const Spline& c, double u) noexcept {
    return findSpan(c.degree, knotsOf(c), c.points.size() - 1, u);
}

/// The end control point at a clamped end (p + 1 equal knots), where the
/// computed C(u) equals it only up to rounding (the basis there is 1, a
/// rational curve divides w_0 P_0 by w_0); otherwise the computed position.
template <class Spline>
[[nodiscard]] Point3 exactClampedEnd(const Spline& c, double u, const Point3& position) noexcept {
    const Interval d = c.domain();
    const std::size_t p = static_cast<std::size_t>(c.degree), m = c.knots.size() - 1;
    if (u == d.lo && c.knots[0] == c.knots[p]) return c.points.front();
    if (u == d.hi && c.knots[m] == c.knots[m - p]) return c.points.back();
    return position;
}

}  // namespace swept::spline
