#include "swept/curve/bspline.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace swept {

Interval BSpline::domain() const noexcept {
    const std::size_t m = knots.size() - 1;
    return {knots[static_cast<std::size_t>(degree)], knots[m - static_cast<std::size_t>(degree)]};
}

BSplineError validate(const BSpline& c) noexcept {
    if (c.degree < 1 || c.degree > kMaxBSplineDegree) return BSplineError::BadDegree;
    const std::size_t p = static_cast<std::size_t>(c.degree);
    if (c.points.size() < p + 1) return BSplineError::TooFewPoints;
    if (c.knots.size() != c.points.size() + p + 1) return BSplineError::WrongKnotCount;
    std::size_t run = 1;
    for (std::size_t i = 0; i < c.knots.size(); ++i) {
        if (!std::isfinite(c.knots[i])) return BSplineError::DecreasingKnots;
        if (i == 0) continue;
        if (c.knots[i] < c.knots[i - 1]) return BSplineError::DecreasingKnots;
        run = c.knots[i] == c.knots[i - 1] ? run + 1 : 1;
        if (run > p + 1) return BSplineError::MultiplicityTooHigh;
    }
    const Interval d = c.domain();
    if (!(d.lo < d.hi)) return BSplineError::EmptyDomain;
    return BSplineError::None;
}

std::size_t findSpan(int p, Span<const double> U, std::size_t n, double u) noexcept {
    const std::size_t pp = static_cast<std::size_t>(p);
    // The last non-empty span ends at U[n+1]; u there belongs to it.
    if (u >= U[n + 1]) {
        std::size_t k = n;
        while (k > pp && U[k] == U[k + 1]) --k;
        return k;
    }
    if (u <= U[pp]) {
        std::size_t k = pp;
        while (k < n && U[k + 1] <= u) ++k;
        return k;
    }
    // Binary search for U[k] <= u < U[k+1].
    std::size_t lo = pp, hi = n + 1;
    while (hi - lo > 1) {
        const std::size_t mid = (lo + hi) / 2;
        if (u < U[mid])
            hi = mid;
        else
            lo = mid;
    }
    return lo;
}

BasisDerivatives basisFunctionDerivatives(std::size_t span, double u, int p, Span<const double> U) noexcept {
    // The NURBS Book, A2.3, for derivatives up to order 2.
    constexpr int kMax = kMaxBSplineDegree + 1;
    double ndu[kMax][kMax];
    double left[kMax], right[kMax];
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = u - U[span + 1 - static_cast<std::size_t>(j)];
        right[j] = U[span + static_cast<std::size_t>(j)] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
            const double temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    BasisDerivatives out;
    for (int j = 0; j <= p; ++j) out.ders[0][j] = ndu[j][p];
    const int nd = std::min(2, p);
    double a[2][kMax];
    for (int r = 0; r <= p; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int k = 1; k <= nd; ++k) {
            double d = 0.0;
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            out.ders[static_cast<std::size_t>(k)][static_cast<std::size_t>(r)] = d;
            std::swap(s1, s2);
        }
    }
    double factor = p;
    for (int k = 1; k <= nd; ++k) {
        for (int j = 0; j <= p; ++j) out.ders[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] *= factor;
        factor *= (p - k);
    }
    return out;
}

PointDerivatives evalWithDerivatives(const BSpline& c, double u) noexcept {
    assert(validate(c) == BSplineError::None);
    const Interval d = c.domain();
    u = std::clamp(u, d.lo, d.hi);
    const std::size_t n = c.points.size() - 1;
    const Span<const double> U(c.knots.data(), c.knots.size());
    const std::size_t span = findSpan(c.degree, U, n, u);
    const BasisDerivatives b = basisFunctionDerivatives(span, u, c.degree, U);
    PointDerivatives out;
    const std::size_t p = static_cast<std::size_t>(c.degree);
    for (std::size_t j = 0; j <= p; ++j) {
        const Point3& P = c.points[span - p + j];
        out.position += b.ders[0][j] * P;
        out.d1 += b.ders[1][j] * P;
        out.d2 += b.ders[2][j] * P;
    }
    // A clamped end interpolates its control point; make it exact (the
    // basis there is 1 only up to rounding).
    const std::size_t m = c.knots.size() - 1;
    if (u == d.lo && c.knots[0] == c.knots[p]) out.position = c.points.front();
    if (u == d.hi && c.knots[m] == c.knots[m - p]) out.position = c.points.back();
    return out;
}

}  // namespace swept
