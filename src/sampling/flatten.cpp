#include "swept/sampling/flatten.h"

#include <cmath>

namespace swept {

namespace {

/// |u × v|: the area of the parallelogram on u and v.
double crossLength(const Vec2& u, const Vec2& v) { return std::abs(u.x * v.y - u.y * v.x); }
double crossLength(const Vec3& u, const Vec3& v) { return glm::length(glm::cross(u, v)); }

template <class P>
detail::ParabolaSpan parabolaSpanOf(const P& q0, const P& q1, const P& q2, double sqrtTol) {
    // With d0 = q1 - q0, d1 = q2 - q1 and k = d1 - d0 (half of Q''), the
    // tangent Q'(t)/2 = d0 + t k has a constant component |d0 × k| / |k|
    // across the axis k and a component (d0·k + t|k|^2)/|k| along it. On
    // y = x^2 the slope is 2x, so x(t) = (d0·k + t |k|^2) / (2 |d0 × k|),
    // from x0 = d0·k / (2|d0 × k|) to x2 = d1·k / (2|d0 × k|). The width of
    // the arc across the axis, |(q2 - q0) × k| / |k| = 2|d0 × k| / |k|, is
    // s (x2 - x0) for the parabola scaled by s, so s = 4 |d0 × k|^2 / |k|^3.
    const P d0 = q1 - q0, d1 = q2 - q1, k = d1 - d0;
    const double kk = glm::dot(k, k);
    const double cross = crossLength(d0, k);
    detail::ParabolaSpan span;
    if (!(cross > 0.0) || !(kk > 0.0)) return span;  // straight: one chord, checked by the caller
    const double halfInverseCross = 0.5 / cross;
    const double x0 = glm::dot(d0, k) * halfInverseCross, x2 = glm::dot(d1, k) * halfInverseCross;
    const double scale = 4.0 * cross * cross / (kk * std::sqrt(kk));
    if (!std::isfinite(x0) || !std::isfinite(x2) || !(scale > 0.0) || !std::isfinite(scale)) return span;
    const double a0 = detail::parabolaIntegral(x0), a2 = detail::parabolaIntegral(x2);
    const double u0 = detail::parabolaIntegralInverse(a0), u2 = detail::parabolaIntegralInverse(a2);
    span.a0 = a0;
    span.da = a2 - a0;
    span.u0 = u0;
    span.uScale = u2 > u0 ? 1.0 / (u2 - u0) : 0.0;
    const double sqrtScale = std::sqrt(scale);
    if ((x0 < 0.0) == (x2 < 0.0)) {
        span.count = 0.5 * std::abs(span.da) * sqrtScale / sqrtTol;
    } else {
        // The vertex lies inside: one chord covers |x| <= x_m = sqrt(τ/s).
        const double xm = sqrtTol / sqrtScale;
        span.count = 0.5 * std::abs(span.da) / detail::parabolaIntegral(xm);
    }
    return span;
}

/// sqrt(|C' × C''| / |C'|) of the cubic at t; 0 where C' = 0 (its limit).
template <class P>
double sqrtCurvatureSpeed(const QuadraticBezier<P>& d1, const LinearBezier<P>& d2, double t) {
    const P v = d1.eval(t);
    const double speed = glm::length(v);
    if (!(speed > 0.0)) return 0.0;
    return std::sqrt(crossLength(v, d2.eval(t)) / speed);
}

/// Adaptive Simpson's rule on [a, b] with f(a), f(m), f(b) and the whole
/// Simpson estimate `whole`; splits until the two halves agree within 15·eps.
template <class F>
double adaptiveSimpson(const F& f, double a, double b, double fa, double fm, double fb, double whole, double eps,
                       int depth) {
    const double m = 0.5 * (a + b);
    const double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    const double flm = f(lm), frm = f(rm);
    const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
    const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
    const double both = left + right;
    if (depth <= 0 || std::abs(both - whole) <= 15.0 * eps) return both + (both - whole) / 15.0;
    return adaptiveSimpson(f, a, m, fa, flm, fm, left, 0.5 * eps, depth - 1) +
           adaptiveSimpson(f, m, b, fm, frm, fb, right, 0.5 * eps, depth - 1);
}

template <class P>
double segmentEstimate(const CubicBezier<P>& c, double tol) {
    assert(tol > 0.0);
    const QuadraticBezier<P> d1 = c.derivative();
    const LinearBezier<P> d2 = d1.derivative();
    const auto f = [&](double t) { return sqrtCurvatureSpeed(d1, d2, t); };
    // Start from 16 panels so that a narrow peak (a near-cusp) is seen. The
    // integrand has the unit sqrt(length); the accuracy asked is 1e-9 of
    // its largest grid value, and never below 1e-6 sqrt(extent of the
    // control polygon): on a straight curve C' x C'' is rounding noise of
    // about ε |C'| |C''|, so the integrand is noise of about
    // sqrt(ε |C''|) ≈ 1e-7 sqrt(extent), which no accuracy below it can
    // resolve.
    constexpr int kPanels = 16;
    double coarse = 0.0, extent = 0.0;
    for (int i = 0; i <= kPanels; ++i) coarse = std::max(coarse, f(static_cast<double>(i) / kPanels));
    for (const P& p : c.cp) extent = std::max(extent, glm::length(p - c.cp[0]));
    const double eps = std::max(1e-9 * coarse, 1e-6 * std::sqrt(extent)) / kPanels;
    if (!(eps > 0.0)) return 0.0;  // all control points coincide
    double integral = 0.0;
    for (int i = 0; i < kPanels; ++i) {
        const double a = static_cast<double>(i) / kPanels, b = static_cast<double>(i + 1) / kPanels;
        const double fa = f(a), fm = f(0.5 * (a + b)), fb = f(b);
        integral += adaptiveSimpson(f, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), eps, 20);
    }
    return integral / std::sqrt(8.0 * tol);
}

}  // namespace

namespace detail {

ParabolaSpan parabolaSpan(const Point2& q0, const Point2& q1, const Point2& q2, double sqrtTol) noexcept {
    return parabolaSpanOf(q0, q1, q2, sqrtTol);
}
ParabolaSpan parabolaSpan(const Point3& q0, const Point3& q1, const Point3& q2, double sqrtTol) noexcept {
    return parabolaSpanOf(q0, q1, q2, sqrtTol);
}

}  // namespace detail

double flattenedSegmentEstimate(const CubicBezier<Point2>& c, double tol) { return segmentEstimate(c, tol); }
double flattenedSegmentEstimate(const CubicBezier<Point3>& c, double tol) { return segmentEstimate(c, tol); }

}  // namespace swept
