// The machinery behind swept/sampling/flatten.h, private to it: the templates
// there are instantiated for the caller's types, so this must be a header,
// but nothing in it is part of the API and it may change at any time.
#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "swept/curve/bezier.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Share of the tolerance given to approximating a cubic by quadratics.
/// The quadratics only place the vertices (the check is on the cubic), so
/// this trades the number of quadratics against how well the placement
/// matches the cubic.
inline constexpr double kFlattenQuadraticShare = 0.1;
/// Tolerance that Levien's estimate aims at, as a share of the tolerance:
/// below 1 so that few chords are rejected by the exact check and split
/// (on the W6 cubics 0.95 gives the fewest segments; 1.0 gives 4-8 % more).
inline constexpr double kFlattenTargetShare = 0.95;

namespace detail {

inline constexpr double kThird = 1.0 / 3.0;

/// Levien's approximation of F(x) = ∫_0^x (1 + 4u^2)^(-1/4) du, the integral
/// of sqrt(curvature) along y = x^2 up to a factor sqrt(2): exact slope 1 at
/// 0 and the exact growth sqrt(2x) for large x, with D = 0.67 fitted between.
[[nodiscard]] inline double parabolaIntegral(double x) noexcept {
    constexpr double kD = 0.67;
    constexpr double kD4 = kD * kD * kD * kD;
    return x / (1.0 - kD + std::sqrt(std::sqrt(kD4 + 0.25 * x * x)));
}

/// Levien's approximation of the inverse of F: slope 1 at 0 and v^2/2 for
/// large v (the inverse of sqrt(2x)), with B = 0.39 fitted between.
[[nodiscard]] inline double parabolaIntegralInverse(double v) noexcept {
    constexpr double kB = 0.39;
    return v * (1.0 - kB + std::sqrt(kB * kB + 0.25 * v * v));
}

/// A quadratic mapped onto the parabola y = x^2 (Levien 2019). Its
/// parameter t in [0, 1] maps linearly to x in [x0, x2]; `count` segments
/// of equal steps in F(x) each deviate from their chords by about the
/// target tolerance τ. For a parabola similar to y = x^2 with scale s,
///   count = (1/2) sqrt(s/τ) (F(x2) - F(x0))
/// is ∫ sqrt(κ / (8τ)) ds. When the vertex x = 0 lies inside, the chord
/// across it covers |x| <= x_m = sqrt(τ/s) and the F-step of one segment is
/// 2F(x_m) rather than 2 x_m, so count = (F(x2) - F(x0)) / (2 F(x_m)).
struct ParabolaSpan {
    double a0 = 0.0;      ///< F(x0)
    double da = 0.0;      ///< F(x2) - F(x0)
    double u0 = 0.0;      ///< F^-1(F(x0)) with the approximate inverse
    double uScale = 0.0;  ///< 1 / (F^-1(F(x2)) - F^-1(F(x0))); 0 for a straight quadratic
    double count = 0.0;   ///< estimated number of segments (not rounded); 0 if straight

    /// Parameter t at the fraction f in [0, 1] of the F-steps; the end
    /// points map to 0 and 1. Linear in f for a straight quadratic.
    [[nodiscard]] double parameterAt(double f) const noexcept {
        if (uScale == 0.0) return f;
        return (parabolaIntegralInverse(a0 + f * da) - u0) * uScale;
    }
};

/// Levien's estimate for the quadratic q0, q1, q2 and sqrt(τ).
[[nodiscard]] ParabolaSpan parabolaSpan(const Point2& q0, const Point2& q1, const Point2& q2, double sqrtTol) noexcept;
[[nodiscard]] ParabolaSpan parabolaSpan(const Point3& q0, const Point3& q1, const Point3& q2, double sqrtTol) noexcept;

/// max over s in [0, 1] of |g(s)|, g(s) = 3s(1-s)((1-s)α + sβ). g vanishes
/// at both ends, so the maximum is at a root of
///   g'(s)/3 = α + 2(β - 2α) s + 3(α - β) s^2,
/// whose discriminant 4(α^2 - αβ + β^2) is never negative.
[[nodiscard]] inline double bumpMaximum(double alpha, double beta) noexcept {
    const auto g = [&](double s) {
        const double r = 1.0 - s;
        return std::abs(3.0 * s * r * (r * alpha + s * beta));
    };
    const double qa = 3.0 * (alpha - beta), qb = 2.0 * (beta - 2.0 * alpha), qc = alpha;
    const double root = 2.0 * std::sqrt(std::max(0.0, alpha * alpha - alpha * beta + beta * beta));
    const double q = -0.5 * (qb + std::copysign(root, qb));  // the root without cancellation
    double m = g(0.5);
    if (q != 0.0) {
        const double s = qc / q;
        if (s > 0.0 && s < 1.0) m = std::max(m, g(s));
    }
    if (qa != 0.0) {
        const double s = q / qa;
        if (s > 0.0 && s < 1.0) m = std::max(m, g(s));
    }
    return m;
}

/// |e| times the components of a and b across the chord direction e:
/// signed in the plane (the same side has the same sign), lengths in space.
[[nodiscard]] inline std::pair<double, double> acrossChord(const Vec2& a, const Vec2& b, const Vec2& e) noexcept {
    return {a.x * e.y - a.y * e.x, b.x * e.y - b.y * e.x};
}
[[nodiscard]] inline std::pair<double, double> acrossChord(const Vec3& a, const Vec3& b, const Vec3& e) noexcept {
    return {glm::length(glm::cross(a, e)), glm::length(glm::cross(b, e))};
}

/// Whether δ of the cubic arc R0..R3 from its chord R0R3 (see the top of
/// this file) is at most `limit`: exact in the plane when the feet of the
/// arc stay on the chord, by an upper bound of δ otherwise. bumpMaximum is
/// homogeneous in (α, β), so the offsets are used times |e| and compared
/// with limit·|e|, squared; the bound 3/4 max(|α|, |β|) >= max |g| decides
/// most chords without the root.
template <class P>
[[nodiscard]] bool chordWithin(const P& r0, const P& r1, const P& r2, const P& r3, double limit) noexcept {
    const P e = r3 - r0;
    const P a = (r1 - r0) - kThird * e;
    const P b = (r2 - r3) + kThird * e;
    const double ee = glm::dot(e, e);
    if (ee > 0.0) {
        const double along1 = glm::dot(r1 - r0, e), along2 = glm::dot(r2 - r0, e);
        if (along1 >= 0.0 && along1 <= ee && along2 >= 0.0 && along2 <= ee) {
            const auto [alpha, beta] = acrossChord(a, b, e);
            const double allowed = limit * limit * ee;
            const double m = std::max(std::abs(alpha), std::abs(beta));
            if (0.5625 * m * m <= allowed) return true;
            const double g = bumpMaximum(alpha, beta);
            return g * g <= allowed;
        }
    }
    return bumpMaximum(glm::length(a), glm::length(b)) <= limit;
}

[[nodiscard]] inline double largestCoordinate(const Point2& p) noexcept {
    return std::max(std::abs(p.x), std::abs(p.y));
}
[[nodiscard]] inline double largestCoordinate(const Point3& p) noexcept { return maxAbs(p); }
[[nodiscard]] inline bool isFinite(const Point2& p) noexcept { return std::isfinite(p.x) && std::isfinite(p.y); }
[[nodiscard]] inline bool isFinite(const Point3& p) noexcept {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// The rounding allowance for control points whose largest coordinate is m.
[[nodiscard]] inline double roundingAllowance(double m) noexcept {
    return 64.0 * std::numeric_limits<double>::epsilon() * m;
}

/// A polyline vertex: local parameter, point and first derivative there.
template <class P>
struct FlattenVertex {
    double t = 0.0;
    P point{0.0};
    P d1{0.0};
};

/// Checks the arc from `from` to `to` against its chord and sends `to` to
/// the sink, after the vertices of any splitting the check asks for.
/// `vertexAt(t)` evaluates the curve (its t may round t to the parameter
/// grid of the caller); `limit` is the tolerance less the rounding allowance.
template <class P, class VertexAt, class Sink>
void emitCheckedChord(const VertexAt& vertexAt, const FlattenVertex<P>& from, const FlattenVertex<P>& to, double limit,
                      double offset, Sink& sink) {
    const double h3 = kThird * (to.t - from.t);
    const P r1 = from.point + h3 * from.d1;
    const P r2 = to.point - h3 * to.d1;
    if (!chordWithin(from.point, r1, r2, to.point, limit)) {
        const FlattenVertex<P> mid = vertexAt(from.t + 0.5 * (to.t - from.t));
        if (mid.t > from.t && mid.t < to.t) {
            emitCheckedChord(vertexAt, from, mid, limit, offset, sink);
            emitCheckedChord(vertexAt, mid, to, limit, offset, sink);
            return;
        }
    }
    sink(offset + to.t, to.point);
}

/// flattenCubic with vertices sent as sink(offset + t, B(t)); every t is
/// rounded so that (offset + t) - offset == t, the parameter a piecewise
/// curve gives back for offset + t.
template <class P, class Sink>
void flattenCubicFrom(const CubicBezier<P>& c, double tol, double offset, Sink& sink) {
    assert(tol > 0.0);
    const QuadraticBezier<P> hodograph = c.derivative();
    const auto vertexAt = [&](double t) {
        const double ts = (offset + t) - offset;
        return FlattenVertex<P>{ts, c.eval(ts), hodograph.eval(ts)};
    };
    const FlattenVertex<P> start = vertexAt(0.0), end = vertexAt(1.0);
    sink(offset, start.point);

    double largest = 0.0;
    bool finite = true;
    for (const P& p : c.cp) {
        largest = std::max(largest, largestCoordinate(p));
        finite = finite && isFinite(p);
    }
    if (!finite) {  // nothing can be checked; keep the end point
        sink(offset + end.t, end.point);
        return;
    }
    const double allowance = roundingAllowance(largest);
    const double limit = std::max(tol, 4.0 * allowance) - allowance;

    // Quadratics on nq equal parameter steps. The quadratic with the ends of
    // a cubic R0..R3 and middle point (3(R1 + R2) - R0 - R3)/4 differs from
    // it by (d/2) t(1-t)(1-2t), d = R3 - 3R2 + 3R1 - R0, whose largest norm
    // is sqrt(3)/36 |d| (at t = 1/2 ± sqrt(3)/6); on a step of length 1/nq
    // the third difference is d/nq^3.
    const P third = (c.cp[3] - c.cp[0]) + 3.0 * (c.cp[1] - c.cp[2]);
    const double quadraticError = std::sqrt(3.0) / 36.0 * glm::length(third);
    const double quadraticTol = kFlattenQuadraticShare * limit;
    const double steps = std::ceil(std::cbrt(quadraticError / quadraticTol));
    const std::size_t nq = static_cast<std::size_t>(std::clamp(steps, 1.0, 65536.0));
    const double stepLength = 1.0 / static_cast<double>(nq);
    const double sqrtTarget = std::sqrt(kFlattenTargetShare * limit);
    // Quadratic j on [j/nq, (j+1)/nq]: middle point (R0 + R3)/2 + h(C'(ta) - C'(tb))/4.
    const auto spanOf = [&](std::size_t j) {
        const double ta = static_cast<double>(j) * stepLength, tb = static_cast<double>(j + 1) * stepLength;
        const P q0 = c.eval(ta), q2 = c.eval(tb);
        const P q1 = 0.5 * (q0 + q2) + (0.25 * stepLength) * (hodograph.eval(ta) - hodograph.eval(tb));
        return parabolaSpan(q0, q1, q2, sqrtTarget);
    };

    // Levien's count over all quadratics together, so that no vertex is
    // forced at their joints, then vertices at equal steps of the count.
    // The first kCached spans are kept for the second pass.
    constexpr std::size_t kCached = 32;
    std::array<ParabolaSpan, kCached> cached;
    double total = 0.0;
    for (std::size_t j = 0; j < nq; ++j) {
        const ParabolaSpan span = spanOf(j);
        if (j < kCached) cached[j] = span;
        total += span.count;
    }
    const auto spanAt = [&](std::size_t j) { return j < kCached ? cached[j] : spanOf(j); };
    const std::size_t n = static_cast<std::size_t>(std::clamp(std::ceil(total), 1.0, 1e9));
    FlattenVertex<P> previous = start;
    std::size_t j = 0;
    double before = 0.0;  // count of the quadratics before j
    ParabolaSpan span = cached[0];
    const double step = total / static_cast<double>(n);
    for (std::size_t i = 1; i < n; ++i) {
        const double target = step * static_cast<double>(i);
        while (j + 1 < nq && before + span.count < target) {
            before += span.count;
            span = spanAt(++j);
        }
        const double f = span.count > 0.0 ? std::clamp((target - before) / span.count, 0.0, 1.0) : 1.0;
        const FlattenVertex<P> next = vertexAt((static_cast<double>(j) + span.parameterAt(f)) * stepLength);
        if (!(next.t > previous.t && next.t < end.t)) continue;
        emitCheckedChord(vertexAt, previous, next, limit, offset, sink);
        previous = next;
    }
    emitCheckedChord(vertexAt, previous, end, limit, offset, sink);
}

}  // namespace detail

}  // namespace swept
