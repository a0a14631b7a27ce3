// Arc length of any curve of the protocol (curve/curve.h), and its inverse.
//
// s(t0, t1) = ∫_{t0}^{t1} |C'(t)| dt, by adaptive Gauss–Legendre quadrature:
// the integrand is the exact speed |C'(t)|, never a polyline.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "swept/curve/curve.h"
#include "swept/curve/detail/arc_length.h"

namespace swept {

/// Default absolute tolerance of the arc-length functions, in model units.
inline constexpr double kDefaultArcLengthTolerance = 1e-9;

/// Arc length ∫_{t0}^{t1} |C'(t)| dt of c between two parameters (clamped to
/// the domain); negative when t1 < t0.
///
/// Steps: (1) cut the interval into ceil(8 (t1 - t0)) equal pieces (8 per
/// unit of parameter, so unit-spaced joints of piecewise curves are piece
/// ends); (2) cut again at every local minimum of the speed, found where
/// C'·C'' = (|C'|^2)'/2 changes sign from - to + between 16 samples of a
/// piece, refined by bisection; (3) integrate each part adaptively
/// (detail::adaptiveArcLength) with a share of tol in proportion to its
/// width.
///
/// Step (2) is what keeps cusps and near-cusps accurate. At a cusp C' = 0
/// and |C'| ~ |t - tc| has a kink; the error of a Gauss rule across a kink
/// changes sign with the kink's position, so the halves-versus-whole
/// estimate can vanish by coincidence while the error is large, a trap
/// that leaves quadrature-based lengths off by up to percents. Split at
/// the kink, each side is smooth and the estimate is reliable again.
///
/// Guarantee: within tol of the true length on smooth curves, across
/// corners, and on cusps and loops whose speed minima are at least 1/128 of
/// a parameter unit apart from other critical points of the speed (so the
/// sampling sees the sign change), unless tol is below the rounding level
/// of about 1e-14 of the length (then the result is as accurate as double
/// precision allows).
///
/// The work is bounded whatever the curve (detail::kArcLengthMaxSteps
/// subdivisions in all, each piece at most detail::kArcLengthMaxDepth
/// deep); arcLengthEstimate says whether the tolerance was met within it.
template <class C>
[[nodiscard]] double arcLength(const C& c, double t0, double t1, double tol = kDefaultArcLengthTolerance) noexcept;

/// An arc length and whether it is known within the tolerance asked for.
struct ArcLengthEstimate {
    double length = 0.0;
    /// False where the work bound stopped the refinement first or the speed
    /// is not finite: `length` is then the best estimate, not within tol.
    bool converged = true;
};

/// arcLength(c, t0, t1, tol), saying whether it converged.
template <class C>
[[nodiscard]] ArcLengthEstimate arcLengthEstimate(const C& c, double t0, double t1,
                                                  double tol = kDefaultArcLengthTolerance) noexcept {
    const Interval d = domainOf(c);
    t0 = std::clamp(t0, d.lo, d.hi);
    t1 = std::clamp(t1, d.lo, d.hi);
    if (t1 < t0) {
        ArcLengthEstimate e = arcLengthEstimate(c, t1, t0, tol);
        e.length = -e.length;
        return e;
    }
    if (!(t1 > t0)) return {};
    const int pieces = static_cast<int>(std::clamp(std::ceil(8.0 * (t1 - t0)), 1.0, 65536.0));
    const auto pieceEnd = [&](int k) { return k == pieces ? t1 : t0 + (t1 - t0) * (static_cast<double>(k) / pieces); };
    // (|C'|^2)'/2; a sign change from - to + is a local minimum of the speed.
    const auto speedSlope = [&c](double t) { return glm::dot(derivativeAt(c, t), secondDerivativeAt(c, t)); };
    constexpr int kSamples = detail::kSpeedSamplesPerPiece;

    const auto speed = [&c](double t) { return glm::length(derivativeAt(c, t)); };
    double length = 0.0;
    detail::ArcLengthWork work;
    const auto integrate = [&](double a, double b) {
        if (b > a)
            length += detail::adaptiveArcLength(speed, a, b, detail::gaussSpeedIntegral(speed, a, b),
                                                tol * ((b - a) / (t1 - t0)), 0, work);
    };
    for (int k = 0; k < pieces; ++k) {
        const double a = pieceEnd(k), b = pieceEnd(k + 1);
        double start = a;  // start of the part not yet integrated
        double tPrev = a, gPrev = speedSlope(a);
        for (int j = 1; j <= kSamples; ++j) {
            const double t = j == kSamples ? b : a + (b - a) * (static_cast<double>(j) / kSamples);
            const double g = speedSlope(t);
            if (gPrev < 0.0 && g >= 0.0) {
                // Bisection for the minimum of the speed in (tPrev, t].
                double lo = tPrev, hi = t;
                for (int iteration = 0; iteration < 100; ++iteration) {
                    const double mid = 0.5 * (lo + hi);
                    if (!(mid > lo && mid < hi)) break;
                    (speedSlope(mid) < 0.0 ? lo : hi) = mid;
                }
                integrate(start, hi);
                start = hi;
            }
            tPrev = t;
            gPrev = g;
        }
        integrate(start, b);
    }
    return {length, work.converged && std::isfinite(length)};
}

template <class C>
double arcLength(const C& c, double t0, double t1, double tol) noexcept {
    return arcLengthEstimate(c, t0, t1, tol).length;
}

/// Arc length of the whole curve, within tol (see the interval version).
template <class C>
[[nodiscard]] double arcLength(const C& c, double tol = kDefaultArcLengthTolerance) noexcept {
    const Interval d = domainOf(c);
    return arcLength(c, d.lo, d.hi, tol);
}

/// The parameter t at which the arc length from the start of the domain is
/// s: |arcLength(c, lo, t) - s| <= tol, with s clamped to [0, arcLength(c)].
///
/// Newton's method on f(t) = s(lo, t) - s, whose derivative is the speed
/// |C'(t)|, kept inside a bracket [a, b] with f(a) <= 0 <= f(b); wherever
/// the Newton step leaves the bracket or the speed vanishes (a cusp) the
/// step is a bisection. Each step integrates only the arc between the old
/// and the new parameter. Where the speed is 0 on an interval of parameters
/// (never, for a non-degenerate curve) any of them is a valid answer.
template <class C>
[[nodiscard]] double paramAtArcLength(const C& c, double s, double tol = kDefaultArcLengthTolerance) noexcept {
    const Interval d = domainOf(c);
    // Error budget: tol/8 for the total, tol/256 for each of at most 64
    // integration steps, tol/4 for the stopping test (0.625 tol in all).
    const double stepTol = tol / 256.0;
    const double total = arcLength(c, d.lo, d.hi, tol / 8.0);
    if (!(s > 0.0)) return d.lo;
    if (s >= total) return d.hi;

    double a = d.lo, b = d.hi;
    double t = d.lo + (d.hi - d.lo) * (s / total);
    double length = arcLength(c, d.lo, t, stepTol);  // s(lo, t)
    for (int iteration = 0; iteration < 64; ++iteration) {
        const double f = length - s;
        if (std::abs(f) <= 0.25 * tol) return t;
        (f < 0.0 ? a : b) = t;
        const double speed = glm::length(derivativeAt(c, t));
        double next = speed > 0.0 ? t - f / speed : a;
        if (!(next > a && next < b)) next = 0.5 * (a + b);
        if (next == t) return t;  // the bracket is down to adjacent doubles
        length += arcLength(c, t, next, stepTol);
        t = next;
    }
    return t;
}

/// The point at arc length s from the start of the curve (s clamped to
/// [0, arcLength(c)]): evalAt(c, paramAtArcLength(c, s, tol)).
template <class C>
[[nodiscard]] auto evalAtArcLength(const C& c, double s, double tol = kDefaultArcLengthTolerance) noexcept {
    return evalAt(c, paramAtArcLength(c, s, tol));
}

}  // namespace swept
