// The definitions behind swept/curve/nearest.h, private to it: the templates
// there are instantiated for the caller's types, so this must be a header,
// but nothing in it is part of the API and it may change at any time. It is
// included at the end of nearest.h, after the declarations it defines.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "swept/curve/curve.h"

namespace swept {

namespace detail {

/// Minimises d^2(t) = |C(t) - q|^2 on [a, b], starting from t.
///
/// With g(t) = (C(t) - q)·C'(t) = (d^2)'/2 negative at a and positive at b,
/// the bracket holds a local minimum, found by Newton's method on g (with
/// g' = |C'|^2 + (C - q)·C'') kept inside a shrinking sign bracket, bisecting
/// whenever Newton would leave it. Otherwise (a minimum at a corner or an
/// end, no sign change) golden-section search on d^2. Either stops once a
/// step moves the point less than tol along the curve (|Δt| |C'| <= tol).
template <class C, class P>
[[nodiscard]] Nearest refineNearest(const C& c, const P& q, double a, double b, double t, double tol) noexcept {
    const auto g = [&](double u) { return glm::dot(evalAt(c, u) - q, derivativeAt(c, u)); };
    const auto distanceSquaredAt = [&](double u) { return lengthSquared(evalAt(c, u) - q); };
    const double ga = g(a), gb = g(b);
    if (ga < 0.0 && gb > 0.0) {
        for (int iteration = 0; iteration < 100; ++iteration) {
            const P offset = evalAt(c, t) - q;
            const P d1 = derivativeAt(c, t);
            const double gt = glm::dot(offset, d1);
            if (gt == 0.0) break;
            (gt < 0.0 ? a : b) = t;
            const double slope = lengthSquared(d1) + glm::dot(offset, secondDerivativeAt(c, t));
            double next = slope > 0.0 ? t - gt / slope : 0.5 * (a + b);
            if (!(next > a && next < b)) next = 0.5 * (a + b);
            const double move = std::abs(next - t) * glm::length(d1);
            t = next;
            if (move <= tol || next == a || next == b) break;
        }
        return {t, distanceSquaredAt(t)};
    }
    // Golden-section search for the minimum of d^2 on [a, b].
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = b - r * (b - a), x2 = a + r * (b - a);
    double f1 = distanceSquaredAt(x1), f2 = distanceSquaredAt(x2);
    for (int iteration = 0; iteration < 200; ++iteration) {
        const double speed = std::max(glm::length(derivativeAt(c, x1)), glm::length(derivativeAt(c, x2)));
        if ((b - a) * speed <= tol || !(b - a > 0.0)) break;
        if (f1 <= f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - r * (b - a);
            f1 = distanceSquaredAt(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + r * (b - a);
            f2 = distanceSquaredAt(x2);
        }
    }
    return f1 <= f2 ? Nearest{x1, f1} : Nearest{x2, f2};
}

}  // namespace detail

template <class C>
Nearest nearestPoint(const C& c, const PointOf<C>& q, double tol) {
    const Interval d = domainOf(c);
    const double width = d.hi - d.lo;
    const int n = static_cast<int>(std::clamp(std::ceil(32.0 * width), 32.0, 8192.0));
    const auto paramAt = [&](int i) { return i == n ? d.hi : d.lo + width * (static_cast<double>(i) / n); };

    std::vector<double> d2(n + 1);
    Nearest best{d.lo, lengthSquared(evalAt(c, d.lo) - q)};
    for (int i = 0; i <= n; ++i) {
        d2[i] = lengthSquared(evalAt(c, paramAt(i)) - q);
        if (d2[i] < best.distanceSquared) best = {paramAt(i), d2[i]};
    }
    for (int i = 0; i <= n; ++i) {
        const bool dip = (i == 0 || d2[i] <= d2[i - 1]) && (i == n || d2[i] < d2[i + 1]);
        if (!dip) continue;
        const Nearest r =
            detail::refineNearest(c, q, paramAt(std::max(i - 1, 0)), paramAt(std::min(i + 1, n)), paramAt(i), tol);
        if (r.distanceSquared < best.distanceSquared) best = r;
    }
    return best;
}

}  // namespace swept
