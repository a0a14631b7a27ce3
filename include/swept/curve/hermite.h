// Hermite interpolation: cubic segments from end points and end tangents,
// quintic segments from end points, velocities and accelerations, and the
// splines made of them.
//
// Every segment lives on t in [0, 1] and converts exactly to Bézier form
// (Farin, Curves and Surfaces for CAGD, 5th ed., the chapter on Hermite
// interpolation): a cubic Hermite segment is the cubic Bézier with
//   b0 = p0, b1 = p0 + m0/3, b2 = p1 - m1/3, b3 = p1,
// because B'(0) = 3(b1 - b0) and B'(1) = 3(b3 - b2).
//
// A spline on knots t_0 < ... < t_{n-1} maps segment k, t in [t_k, t_{k+1}],
// to the unit interval by s = (t - t_k)/Δ_k, Δ_k = t_{k+1} - t_k. By the chain
// rule d/ds = Δ_k d/dt and d²/ds² = Δ_k² d²/dt², so a tangent m given in t
// enters the unit segment as Δ_k m and an acceleration a as Δ_k² a.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "swept/curve/bezier.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Cubic Hermite segment on t in [0, 1]:
///   C(t) = h00(t) p0 + h10(t) m0 + h01(t) p1 + h11(t) m1,
///   h00 = 2t^3 - 3t^2 + 1,  h10 = t^3 - 2t^2 + t,
///   h01 = -2t^3 + 3t^2,     h11 = t^3 - t^2,
/// so that C(0) = p0, C'(0) = m0, C(1) = p1, C'(1) = m1. P is Point2 or
/// Point3; the tangents m0, m1 have the same glm type (V = P).
/// The members accept any t (the polynomial extends past [0, 1]); the
/// protocol functions below clamp t to [0, 1].
template <class P>
struct CubicHermite {
    using V = P;
    P p0;
    V m0;
    P p1;
    V m1;

    /// C(t), written as p0 + h01 (p1 - p0) + h10 m0 + h11 m1 (h00 + h01 = 1).
    [[nodiscard]] constexpr P eval(double t) const noexcept {
        const double t2 = t * t;
        const double h01 = t2 * (3.0 - 2.0 * t);
        const double h10 = t * (t2 - 2.0 * t + 1.0);
        const double h11 = t2 * (t - 1.0);
        return p0 + h01 * (p1 - p0) + h10 * m0 + h11 * m1;
    }
    /// C'(t) = 6t(1 - t)(p1 - p0) + (3t^2 - 4t + 1) m0 + (3t^2 - 2t) m1.
    [[nodiscard]] constexpr V derivative(double t) const noexcept {
        return (6.0 * t * (1.0 - t)) * (p1 - p0) + (t * (3.0 * t - 4.0) + 1.0) * m0 + (t * (3.0 * t - 2.0)) * m1;
    }
    /// C''(t) = (6 - 12t)(p1 - p0) + (6t - 4) m0 + (6t - 2) m1.
    [[nodiscard]] constexpr V secondDerivative(double t) const noexcept {
        return (6.0 - 12.0 * t) * (p1 - p0) + (6.0 * t - 4.0) * m0 + (6.0 * t - 2.0) * m1;
    }
    /// The same cubic in Bézier form: b1 = p0 + m0/3, b2 = p1 - m1/3.
    [[nodiscard]] constexpr CubicBezier<P> toBezier() const noexcept {
        return {{p0, p0 + m0 / 3.0, p1 - m1 / 3.0, p1}};
    }
};

/// Quintic Hermite segment on t in [0, 1], matching position, velocity and
/// acceleration at both ends:
///   C(t) = H0 p0 + H1 v0 + H2 a0 + H3 a1 + H4 v1 + H5 p1,
///   H0 = 1 - 10t^3 + 15t^4 - 6t^5,   H5 = 10t^3 - 15t^4 + 6t^5,
///   H1 = t - 6t^3 + 8t^4 - 3t^5,     H4 = -4t^3 + 7t^4 - 3t^5,
///   H2 = (t^2 - 3t^3 + 3t^4 - t^5)/2, H3 = (t^3 - 2t^4 + t^5)/2,
/// so C(0) = p0, C'(0) = v0, C''(0) = a0 and C(1) = p1, C'(1) = v1,
/// C''(1) = a1. Splines of such segments are C2: motion paths with continuous
/// acceleration. Any polynomial of degree <= 5 is reproduced exactly from its
/// own end jets. The members accept any t; the protocol functions clamp.
template <class P>
struct QuinticHermite {
    using V = P;
    P p0;
    V v0;
    V a0;
    P p1;
    V v1;
    V a1;

    /// C(t), written as p0 + H5 (p1 - p0) + ... (H0 + H5 = 1).
    [[nodiscard]] constexpr P eval(double t) const noexcept {
        const double t2 = t * t, t3 = t2 * t;
        const double h5 = t3 * (10.0 + t * (-15.0 + 6.0 * t));
        const double h1 = t + t3 * (-6.0 + t * (8.0 - 3.0 * t));
        const double h2 = 0.5 * t2 * (1.0 + t * (-3.0 + t * (3.0 - t)));
        const double h3 = 0.5 * t3 * (1.0 + t * (-2.0 + t));
        const double h4 = t3 * (-4.0 + t * (7.0 - 3.0 * t));
        return p0 + h5 * (p1 - p0) + h1 * v0 + h2 * a0 + h3 * a1 + h4 * v1;
    }
    /// C'(t), with H5' = 30t^2(1 - t)^2, H1' = 1 - 18t^2 + 32t^3 - 15t^4,
    /// H2' = (2t - 9t^2 + 12t^3 - 5t^4)/2, H3' = (3t^2 - 8t^3 + 5t^4)/2,
    /// H4' = -12t^2 + 28t^3 - 15t^4.
    [[nodiscard]] constexpr V derivative(double t) const noexcept {
        const double t2 = t * t, s = 1.0 - t;
        const double d5 = 30.0 * t2 * s * s;
        const double d1 = 1.0 + t2 * (-18.0 + t * (32.0 - 15.0 * t));
        const double d2 = 0.5 * t * (2.0 + t * (-9.0 + t * (12.0 - 5.0 * t)));
        const double d3 = 0.5 * t2 * (3.0 + t * (-8.0 + 5.0 * t));
        const double d4 = t2 * (-12.0 + t * (28.0 - 15.0 * t));
        return d5 * (p1 - p0) + d1 * v0 + d2 * a0 + d3 * a1 + d4 * v1;
    }
    /// C''(t), with H5'' = 60t - 180t^2 + 120t^3, H1'' = -36t + 96t^2 - 60t^3,
    /// H2'' = 1 - 9t + 18t^2 - 10t^3, H3'' = 3t - 12t^2 + 10t^3,
    /// H4'' = -24t + 84t^2 - 60t^3.
    [[nodiscard]] constexpr V secondDerivative(double t) const noexcept {
        const double dd5 = t * (60.0 + t * (-180.0 + 120.0 * t));
        const double dd1 = t * (-36.0 + t * (96.0 - 60.0 * t));
        const double dd2 = 1.0 + t * (-9.0 + t * (18.0 - 10.0 * t));
        const double dd3 = t * (3.0 + t * (-12.0 + 10.0 * t));
        const double dd4 = t * (-24.0 + t * (84.0 - 60.0 * t));
        return dd5 * (p1 - p0) + dd1 * v0 + dd2 * a0 + dd3 * a1 + dd4 * v1;
    }
    /// The six control points of the same quintic in Bézier form,
    ///   b0 = p0, b1 = p0 + v0/5, b2 = p0 + 2 v0/5 + a0/20,
    ///   b3 = p1 - 2 v1/5 + a1/20, b4 = p1 - v1/5, b5 = p1,
    /// from B'(0) = 5(b1 - b0) and B''(0) = 20(b2 - 2 b1 + b0), and the
    /// mirrored relations at t = 1.
    [[nodiscard]] constexpr std::array<P, 6> toBezier() const noexcept {
        return {p0, p0 + v0 / 5.0, p0 + 0.4 * v0 + a0 / 20.0, p1 - 0.4 * v1 + a1 / 20.0, p1 - v1 / 5.0, p1};
    }
};

/// Spline of quintic Hermite segments through n >= 2 points on strictly
/// increasing knots t_0 < ... < t_{n-1}: segment k joins points[k] and
/// points[k+1] on [t_k, t_{k+1}] with the given velocities dC/dt and
/// accelerations d²C/dt² at both ends, so the curve is C2 in t. The domain
/// is [t_0, t_{n-1}]. Build it with quinticHermiteSpline(), which checks the
/// sizes and the knots; the members assume a valid spline.
template <class P>
struct QuinticHermiteSpline {
    using V = P;
    std::vector<P> points;
    std::vector<V> velocities;
    std::vector<V> accelerations;
    std::vector<double> knots;

    [[nodiscard]] std::size_t pieceCount() const noexcept { return points.size() - 1; }
    [[nodiscard]] Interval domain() const noexcept { return {knots.front(), knots.back()}; }

    /// Segment k with t_k <= t < t_{k+1} and its local parameter
    /// s = (t - t_k)/Δ_k in [0, 1]; t outside the domain (or NaN) is clamped
    /// to it. At an interior knot the following segment is chosen, with s = 0.
    [[nodiscard]] PieceParam locate(double t) const noexcept {
        const std::size_t n = pieceCount();
        if (!(t > knots.front())) return {0, 0.0};
        if (t >= knots.back()) return {n - 1, 1.0};
        const auto it = std::upper_bound(knots.begin(), knots.end(), t);
        const std::size_t k = static_cast<std::size_t>(it - knots.begin()) - 1;
        const double s = (t - knots[k]) / (knots[k + 1] - knots[k]);
        return {k, std::min(s, 1.0)};
    }

    /// Segment k mapped to [0, 1]: velocities scaled by Δ_k, accelerations by Δ_k².
    [[nodiscard]] QuinticHermite<P> piece(std::size_t k) const noexcept {
        const double h = knots[k + 1] - knots[k];
        return {points[k],     h * velocities[k],     (h * h) * accelerations[k],
                points[k + 1], h * velocities[k + 1], (h * h) * accelerations[k + 1]};
    }

    /// C(t).
    [[nodiscard]] P eval(double t) const noexcept {
        const PieceParam q = locate(t);
        return piece(q.piece).eval(q.t);
    }
    /// C'(t) = dC/dt, exact: the local derivative divided by Δ_k.
    [[nodiscard]] V derivative(double t) const noexcept {
        const PieceParam q = locate(t);
        return piece(q.piece).derivative(q.t) / (knots[q.piece + 1] - knots[q.piece]);
    }
    /// C''(t) = d²C/dt², exact: the local second derivative divided by Δ_k².
    [[nodiscard]] V secondDerivative(double t) const noexcept {
        const PieceParam q = locate(t);
        const double h = knots[q.piece + 1] - knots[q.piece];
        return piece(q.piece).secondDerivative(q.t) / (h * h);
    }
};

/// The quintic Hermite spline on the given knots, or nullopt unless all four
/// inputs have the same size n >= 2, the knots are finite and strictly
/// increasing.
template <class P>
[[nodiscard]] std::optional<QuinticHermiteSpline<P>> quinticHermiteSpline(Span<const P> points,
                                                                          Span<const P> velocities,
                                                                          Span<const P> accelerations,
                                                                          Span<const double> knots) {
    const std::size_t n = points.size();
    if (n < 2 || velocities.size() != n || accelerations.size() != n || knots.size() != n) return std::nullopt;
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(knots[i]) || (i > 0 && !(knots[i - 1] < knots[i]))) return std::nullopt;
    return QuinticHermiteSpline<P>{{points.begin(), points.end()},
                                   {velocities.begin(), velocities.end()},
                                   {accelerations.begin(), accelerations.end()},
                                   {knots.begin(), knots.end()}};
}

/// The quintic Hermite spline on the uniform knots t_k = k (the domain is
/// [0, n - 1], segment k on [k, k + 1] as for PiecewiseCubic); nullopt unless
/// the three inputs have the same size n >= 2.
template <class P>
[[nodiscard]] std::optional<QuinticHermiteSpline<P>> quinticHermiteSpline(Span<const P> points,
                                                                          Span<const P> velocities,
                                                                          Span<const P> accelerations) {
    std::vector<double> knots(points.size());
    for (std::size_t i = 0; i < knots.size(); ++i) knots[i] = static_cast<double>(i);
    return quinticHermiteSpline<P>(points, velocities, accelerations, Span<const double>(knots));
}

/// Cubic Hermite spline through n >= 2 points with the given tangents dC/du
/// at each point: piece k is the Hermite segment (P_k, m_k, P_{k+1}, m_{k+1})
/// on u in [k, k + 1]. The result is C1 in u. nullopt unless the sizes agree
/// and n >= 2.
[[nodiscard]] std::optional<PiecewiseCubic> hermiteSpline(Span<const Point3> points, Span<const Vec3> tangents);

/// Cubic Hermite spline through n >= 2 points on strictly increasing knots
/// t_0 < ... < t_{n-1}, with tangents dC/dt given in that parameter. Piece k
/// of the result covers [t_k, t_{k+1}] mapped to u in [k, k + 1], so its
/// Hermite tangents are Δ_k m_k and Δ_k m_{k+1}.
///
/// Continuity: the curve is C1 in t. In u it is C1 only where neighbouring
/// knot intervals are equal; at a joint with Δ_{k-1} != Δ_k the derivative
/// dC/du jumps from Δ_{k-1} m_k to Δ_k m_k (same direction, speeds in ratio
/// Δ_k/Δ_{k-1}), so the curve is G1 in u wherever m_k != 0.
/// nullopt unless the sizes agree, n >= 2 and the knots strictly increase.
[[nodiscard]] std::optional<PiecewiseCubic> hermiteSpline(Span<const Point3> points, Span<const Vec3> tangents,
                                                          Span<const double> knots);

// The curve protocol (curve/curve.h) comes from the members: CubicHermite and
// QuinticHermite on [0, 1], QuinticHermiteSpline on its domain, the
// parameter clamped to the domain.

}  // namespace swept
