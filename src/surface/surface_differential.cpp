#include "swept/surface/surface_differential.h"

#include <algorithm>
#include <cmath>

#include "swept/curve/differential.h"
#include "swept/math/binomial.h"

namespace swept {

namespace {

/// Whether the cross product c of two vectors whose sizes are at most g
/// counts as vanishing (kNormalTolerance); one that is not finite (an
/// overflow) counts as vanishing too, so that no NaN is ever normalised.
bool vanishes(const Vec3& c, double g) noexcept {
    const double length = glm::length(c);
    return !(std::isfinite(length) && length > kNormalTolerance * g * g);
}

}  // namespace

Vec2 inwardDirection(const Interval& U, const Interval& V, double u, double v) noexcept {
    return {u >= U.hi && U.hi > U.lo ? -1.0 : 1.0, v >= V.hi && V.hi > V.lo ? -1.0 : 1.0};
}

SurfaceNormal normalFromPartials(const SurfacePartials& d, const Vec2& direction) noexcept {
    assert(d.order >= 1);
    const Vec3 c0 = glm::cross(d(1, 0), d(0, 1));
    const double g0 = std::max(glm::length(d(1, 0)), glm::length(d(0, 1)));
    if (!vanishes(c0, g0)) return {c0 / glm::length(c0), 0};

    // The Taylor coefficients of S_u and S_v along t -> (u + t a, v + t b):
    //   D^i S_u / i! = (1/i!) sum_{r=0}^{i} C(i,r) a^r b^{i-r} S_{r+1, i-r},
    // and D^i S_v / i! likewise with S_{r, i-r+1}.
    const int top = std::min(kMaxNormalOrder, d.order - 1);
    const double a = direction.x, b = direction.y;
    std::vector<Vec3> su(static_cast<std::size_t>(top) + 1, Vec3(0.0)), sv = su;
    double factorial = 1.0;
    for (int i = 0; i <= top; ++i) {
        if (i > 0) factorial *= i;
        for (int r = 0; r <= i; ++r) {
            const double c = binomial(i, r) * std::pow(a, r) * std::pow(b, i - r) / factorial;
            su[static_cast<std::size_t>(i)] += c * d(r + 1, i - r);
            sv[static_cast<std::size_t>(i)] += c * d(r, i - r + 1);
        }
    }
    // The first c_k that does not vanish, each judged against the largest
    // coefficient it is made of.
    double g = 0.0;
    for (int k = 0; k <= top; ++k) {
        g = std::max({g, glm::length(su[static_cast<std::size_t>(k)]), glm::length(sv[static_cast<std::size_t>(k)])});
        Vec3 ck(0.0);
        for (int i = 0; i <= k; ++i)
            ck += glm::cross(su[static_cast<std::size_t>(i)], sv[static_cast<std::size_t>(k - i)]);
        if (!vanishes(ck, g)) return {ck / glm::length(ck), k};
    }
    return {};
}

SurfaceCurvature curvatureFromPartials(const SurfacePartials& d) noexcept {
    assert(d.order >= 2);
    const Vec3 su = d(1, 0), sv = d(0, 1);
    const Vec3 c = glm::cross(su, sv);
    if (vanishes(c, std::max(glm::length(su), glm::length(sv)))) return {};
    const Vec3 n = c / glm::length(c);
    const double E = glm::dot(su, su), F = glm::dot(su, sv), G = glm::dot(sv, sv);
    const double L = glm::dot(d(2, 0), n), M = glm::dot(d(1, 1), n), N = glm::dot(d(0, 2), n);
    // E G - F² = |S_u × S_v|², computed from the cross product: no cancellation.
    const double det = glm::dot(c, c);
    SurfaceCurvature k;
    k.gaussian = finiteOrZero((L * N - M * M) / det);
    k.mean = finiteOrZero((E * N - 2.0 * F * M + G * L) / (2.0 * det));
    // H² - K >= 0 in exact arithmetic ((κ1 - κ2)²/4); rounding may take it below.
    const double spread = std::sqrt(std::max(0.0, k.mean * k.mean - k.gaussian));
    k.maxPrincipal = k.mean + spread;
    k.minPrincipal = k.mean - spread;
    k.regular = true;
    return k;
}

}  // namespace swept
