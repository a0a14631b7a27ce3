// Bézier curves of any degree n >= 1 on t in [0, 1]:
//   B(t) = sum_{i=0}^{n} B_{i,n}(t) P_i,  B_{i,n}(t) = C(n,i) t^i (1-t)^{n-i}
// (Farin, Curves and Surfaces for CAGD, 5th ed., ch. 4-5).
//
// Evaluation three ways (de Casteljau, Bernstein sum, cubic matrix form),
// derivatives of any order through the hodograph, subdivision, degree
// elevation, the tight bounding box and the control hull. The curve follows
// the generic protocol of curve/curve.h.
#pragma once

#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include <glm/common.hpp>

#include "swept/curve/bezier.h"
#include "swept/curve/detail/bezier_curve.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/math/box.h"
#include "swept/math/convex_hull.h"
#include "swept/math/roots.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Bézier curve of degree n = cp.size() - 1 on t in [0, 1], P = Point2 or
/// Point3. A valid curve has n >= 1; a hodograph of a line (degree 0, one
/// constant point) is also representable and evaluates to that point.
template <class P>
struct BezierCurve {
    std::vector<P> cp;

    [[nodiscard]] int degree() const noexcept { return static_cast<int>(cp.size()) - 1; }

    /// The curve protocol (curve/curve.h) on [0, 1]: B(t) by de Casteljau
    /// (evalDeCasteljau), B'(t) and B''(t) through the hodograph
    /// (derivativeAt of order 1 and 2).
    [[nodiscard]] P eval(double t) const noexcept;
    [[nodiscard]] P derivative(double t) const noexcept;
    [[nodiscard]] P secondDerivative(double t) const noexcept;
};

// ---- Evaluation ----

/// B(t) by de Casteljau's algorithm (Farin §4.2), t in [0, 1]. The reference
/// evaluation: numerically stable, and exact at t = 0 (B(0) == P0 bitwise).
template <class P>
[[nodiscard]] P evalDeCasteljau(const BezierCurve<P>& c, double t) noexcept {
    assert(!c.cp.empty());
    return detail::withScratch(c.cp.data(), c.cp.size(),
                               [t](P* w, std::size_t m) { return detail::deCasteljauInPlace(w, m, t); });
}

/// B(t) as the Bernstein sum sum_i C(n,i) t^i (1-t)^{n-i} P_i. The binomial
/// coefficients come from the exact recurrence C(n,i+1) = C(n,i)(n-i)/(i+1)
/// (exact in double up to n = 50, where C(n,i) < 2^53), never from
/// factorials; every basis value is non-negative, so the sum has the same
/// error bound as de Casteljau's, a few (n + 1) ulps of max |P_i|.
template <class P>
[[nodiscard]] P evalBernstein(const BezierCurve<P>& c, double t) noexcept;

/// B(t) of a cubic in matrix (power-basis) form, [1 t t^2 t^3]·M·P with
///     M = [ 1  0  0  0 ; -3  3  0  0 ; 3 -6  3  0 ; -1  3 -3  1 ],
/// the same coefficients as toPolynomial (curve/cubic_polynomial.h), by
/// Horner's rule. Accurate for t in [0, 1]; the power basis loses precision
/// for high degrees, which is why only cubics get this form.
template <class P>
[[nodiscard]] constexpr P evalMatrixForm(const CubicBezier<P>& b, double t) noexcept {
    const auto& p = b.cp;
    const P c1 = 3.0 * (p[1] - p[0]);
    const P c2 = 3.0 * (p[0] - 2.0 * p[1] + p[2]);
    const P c3 = (p[3] - p[0]) + 3.0 * (p[1] - p[2]);
    return p[0] + t * (c1 + t * (c2 + t * c3));
}

// ---- Derivatives ----

/// The hodograph B'(t), a Bézier curve of degree n - 1 with control points
/// n (P_{i+1} - P_i) (Farin §4.3). A line gives a degree-0 curve (its constant
/// direction).
template <class P>
[[nodiscard]] BezierCurve<P> hodograph(const BezierCurve<P>& c);

/// The r-th derivative B^(r)(t) = n!/(n-r)! sum_{i=0}^{n-r} Δ^r P_i B_{i,n-r}(t)
/// (Farin §5.3), t in [0, 1]; order 0 is B(t) itself, and every order above
/// n is the zero vector.
template <class P>
[[nodiscard]] P derivativeAt(const BezierCurve<P>& c, double t, int order) noexcept;

// ---- Subdivision and degree elevation ----

/// The two halves of B split at t in [0, 1] by de Casteljau subdivision: the
/// left half has control points the left edge of the de Casteljau triangle,
/// the right half the right edge; left(u) = B(t u), right(u) = B(t + (1-t) u).
template <class P>
[[nodiscard]] std::pair<BezierCurve<P>, BezierCurve<P>> splitAt(const BezierCurve<P>& c, double t);

/// The same curve as degree n + 1 (Farin §5.1):
///   Q_i = (i/(n+1)) P_{i-1} + (1 - i/(n+1)) P_i,  i = 0..n+1.
template <class P>
[[nodiscard]] BezierCurve<P> elevateDegree(const BezierCurve<P>& c);

/// The same curve as degree n + r, r >= 0 (r single elevations).
template <class P>
[[nodiscard]] BezierCurve<P> elevateDegree(const BezierCurve<P>& c, int r);

// ---- Bounds ----

/// The tight axis-aligned box of B on [0, 1]: per coordinate, the extremes of
/// the end points and of B at the roots in (0, 1) of that coordinate of B'
/// (bernsteinRoots of the hodograph). Every candidate is a point of the
/// curve, so the box never exceeds the true one (up to rounding of B), and it
/// is never smaller than the true box by more than the root error allows
/// (nothing, to first order, at a simple extremum).
template <class P>
[[nodiscard]] Box<P> boundingBox(const BezierCurve<P>& c);

/// The convex hull of the control points; the whole curve lies in it (each
/// B(t) is a convex combination of the P_i).
[[nodiscard]] std::vector<Point2> controlHull(const BezierCurve<Point2>& c);

/// Whether q lies in the control hull of c (within tol).
[[nodiscard]] bool controlHullContains(const BezierCurve<Point2>& c, const Point2& q, double tol = 0.0);

// ---- Conversions ----

template <class P>
[[nodiscard]] BezierCurve<P> toBezierCurve(const LinearBezier<P>& b) {
    return {{b.cp.begin(), b.cp.end()}};
}
template <class P>
[[nodiscard]] BezierCurve<P> toBezierCurve(const QuadraticBezier<P>& b) {
    return {{b.cp.begin(), b.cp.end()}};
}
template <class P>
[[nodiscard]] BezierCurve<P> toBezierCurve(const CubicBezier<P>& b) {
    return {{b.cp.begin(), b.cp.end()}};
}

/// The quadratic segment equal to c: degree 2 as is, degree 1 elevated;
/// nullopt for degree 0 or above 2 (no exact quadratic exists in general).
template <class P>
[[nodiscard]] std::optional<QuadraticBezier<P>> toQuadraticBezier(const BezierCurve<P>& c);

/// The cubic segment equal to c: degree 3 as is, degrees 1 and 2 elevated;
/// nullopt for degree 0 or above 3.
template <class P>
[[nodiscard]] std::optional<CubicBezier<P>> toCubicBezier(const BezierCurve<P>& c);

// ---- Implementation ----

template <class P>
P BezierCurve<P>::eval(double t) const noexcept {
    return evalDeCasteljau(*this, t);
}
template <class P>
P BezierCurve<P>::derivative(double t) const noexcept {
    return derivativeAt(*this, t, 1);
}
template <class P>
P BezierCurve<P>::secondDerivative(double t) const noexcept {
    return derivativeAt(*this, t, 2);
}

template <class P>
P evalBernstein(const BezierCurve<P>& c, double t) noexcept {
    assert(!c.cp.empty());
    const int n = c.degree();
    const double s = 1.0 - t;
    P sum(0.0);
    double binomial = 1.0;  // C(n, i)
    double tPower = 1.0;    // t^i
    for (int i = 0; i <= n; ++i) {
        const double basis = binomial * tPower * std::pow(s, n - i);
        sum += basis * c.cp[i];
        binomial = binomial * (n - i) / (i + 1);
        tPower *= t;
    }
    return sum;
}

template <class P>
BezierCurve<P> hodograph(const BezierCurve<P>& c) {
    assert(c.cp.size() >= 2);
    const double n = c.degree();
    BezierCurve<P> h;
    h.cp.reserve(c.cp.size() - 1);
    for (std::size_t i = 0; i + 1 < c.cp.size(); ++i) h.cp.push_back(n * (c.cp[i + 1] - c.cp[i]));
    return h;
}

template <class P>
P derivativeAt(const BezierCurve<P>& c, double t, int order) noexcept {
    assert(!c.cp.empty() && order >= 0);
    const int n = c.degree();
    if (order > n) return P(0.0);
    return detail::withScratch(c.cp.data(), c.cp.size(), [t, n, order](P* w, std::size_t m) {
        // r forward differences Δ^r P_i, scaled by n (n-1) ... (n-r+1).
        double scale = 1.0;
        for (int k = 0; k < order; ++k) {
            for (std::size_t i = 0; i + 1 < m; ++i) w[i] = w[i + 1] - w[i];
            --m;
            scale *= n - k;
        }
        return scale * detail::deCasteljauInPlace(w, m, t);
    });
}

template <class P>
std::pair<BezierCurve<P>, BezierCurve<P>> splitAt(const BezierCurve<P>& c, double t) {
    assert(!c.cp.empty());
    const std::size_t m = c.cp.size();
    std::vector<P> w = c.cp;
    BezierCurve<P> left, right;
    left.cp.resize(m);
    right.cp.resize(m);
    left.cp[0] = w[0];
    right.cp[m - 1] = w[m - 1];
    for (std::size_t level = 1; level < m; ++level) {
        for (std::size_t i = 0; i + level < m; ++i) w[i] = w[i] + t * (w[i + 1] - w[i]);
        left.cp[level] = w[0];
        right.cp[m - 1 - level] = w[m - 1 - level];
    }
    return {std::move(left), std::move(right)};
}

template <class P>
BezierCurve<P> elevateDegree(const BezierCurve<P>& c) {
    assert(!c.cp.empty());
    const std::size_t n = c.cp.size() - 1;
    BezierCurve<P> e;
    e.cp.resize(n + 2);
    e.cp[0] = c.cp[0];
    e.cp[n + 1] = c.cp[n];
    for (std::size_t i = 1; i <= n; ++i) {
        const double a = static_cast<double>(i) / static_cast<double>(n + 1);
        e.cp[i] = a * c.cp[i - 1] + (1.0 - a) * c.cp[i];
    }
    return e;
}

template <class P>
BezierCurve<P> elevateDegree(const BezierCurve<P>& c, int r) {
    assert(r >= 0);
    BezierCurve<P> e = c;
    for (int k = 0; k < r; ++k) e = elevateDegree(e);
    return e;
}

template <class P>
Box<P> boundingBox(const BezierCurve<P>& c) {
    assert(!c.cp.empty());
    Box<P> box{glm::min(c.cp.front(), c.cp.back()), glm::max(c.cp.front(), c.cp.back())};
    if (c.cp.size() < 3) return box;  // a line: extremes at the ends
    std::vector<double> d(c.cp.size() - 1);
    for (int k = 0; k < P::length(); ++k) {
        // Bernstein coefficients of the k-th coordinate of B' (up to the factor n).
        for (std::size_t i = 0; i < d.size(); ++i) d[i] = c.cp[i + 1][k] - c.cp[i][k];
        for (double t : bernsteinRoots(d)) {
            const double v = evalDeCasteljau(c, t)[k];
            if (v < box.lo[k]) box.lo[k] = v;
            if (v > box.hi[k]) box.hi[k] = v;
        }
    }
    return box;
}

template <class P>
std::optional<QuadraticBezier<P>> toQuadraticBezier(const BezierCurve<P>& c) {
    const int n = c.degree();
    if (n < 1 || n > 2) return std::nullopt;
    const BezierCurve<P> q = elevateDegree(c, 2 - n);
    return QuadraticBezier<P>{{q.cp[0], q.cp[1], q.cp[2]}};
}

template <class P>
std::optional<CubicBezier<P>> toCubicBezier(const BezierCurve<P>& c) {
    const int n = c.degree();
    if (n < 1 || n > 3) return std::nullopt;
    const BezierCurve<P> q = elevateDegree(c, 3 - n);
    return CubicBezier<P>{{q.cp[0], q.cp[1], q.cp[2], q.cp[3]}};
}

}  // namespace swept
