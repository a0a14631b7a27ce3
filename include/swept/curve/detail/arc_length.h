// The machinery behind swept/curve/arc_length.h, private to it: the templates
// there are instantiated for the caller's types, so this must be a header,
// but nothing in it is part of the API and it may change at any time.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "swept/curve/curve.h"

namespace swept {

namespace detail {

/// 8-point Gauss–Legendre rule on [-1, 1] (exact for polynomials of degree
/// 15): the positive nodes (roots of P_8) and their weights, to 20 digits.
inline constexpr std::array<double, 4> kGaussNodes = {0.18343464249564980494, 0.52553240991632898582,
                                                      0.79666647741362673959, 0.96028985649753623168};
inline constexpr std::array<double, 4> kGaussWeights = {0.36268378337836198297, 0.31370664587788728734,
                                                        0.22238103445337447054, 0.10122853629037625915};

/// Subdivision stops at this depth even if the estimate is not met (an
/// interval of 2^-50 of the starting piece).
inline constexpr int kArcLengthMaxDepth = 50;

/// Subdivision steps (each two 8-point integrals) one arc-length
/// computation may take in all, whatever the curve: a bound on the total
/// work, not only on the depth (2^kArcLengthMaxDepth steps would be a
/// hang). A smooth piece needs a handful; 2^16 steps are about 2·10^6
/// evaluations of C': 0.17 s on a rational line whose weights span 14
/// orders of magnitude, where 2^18 took 1.1 s (and 7 s under the fuzzing
/// build's sanitizers, past the fuzzer's time limit on a busy machine).
inline constexpr long kArcLengthMaxSteps = 1L << 16;

/// What one arc-length computation has left to spend, and whether every
/// part met its share of the tolerance.
struct ArcLengthWork {
    long stepsLeft = kArcLengthMaxSteps;
    bool converged = true;
};

/// Samples of C'·C'' per starting piece, to find the minima of the speed.
inline constexpr int kSpeedSamplesPerPiece = 16;

/// ∫_a^b speed(t) dt by the 8-point rule, for any callable speed(t) >= 0:
/// |C'(t)| of a curve, or a piece's own faster form of it.
template <class Speed>
[[nodiscard]] double gaussSpeedIntegral(const Speed& speed, double a, double b) noexcept {
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    double sum = 0.0;
    for (std::size_t k = 0; k < kGaussNodes.size(); ++k) {
        const double dt = half * kGaussNodes[k];
        sum += kGaussWeights[k] * (speed(mid - dt) + speed(mid + dt));
    }
    return half * sum;
}

/// Adaptive step on [a, b], given `whole`, the 8-point value on [a, b]: the
/// two halves are integrated, and |halves - whole| estimates the error of
/// `whole` (and bounds that of the halves, which is far smaller where the
/// rule converges). Accepted when the estimate is within this interval's
/// share of the tolerance, or at the level of rounding; otherwise each half
/// recurses with half the share. The estimate is reliable where |C'| is
/// smooth on [a, b]; arcLength cuts at the kinks of |C'| (cusps) first.
///
/// Work is bounded twice: by depth (kArcLengthMaxDepth) and in total
/// (`work`, kArcLengthMaxSteps). Where a bound stops it, or where the speed
/// is not finite (it overflowed), the value is the best estimate so far and
/// work.converged turns false.
template <class Speed>
[[nodiscard]] double adaptiveArcLength(const Speed& speed, double a, double b, double whole, double tol, int depth,
                                       ArcLengthWork& work) noexcept {
    const double mid = 0.5 * (a + b);
    const double left = gaussSpeedIntegral(speed, a, mid);
    const double right = gaussSpeedIntegral(speed, mid, b);
    const double halves = left + right;
    const double estimate = std::abs(halves - whole);
    constexpr double kRoundingFloor = 64.0 * std::numeric_limits<double>::epsilon();
    if (estimate <= tol || estimate <= kRoundingFloor * halves) return halves;
    if (!std::isfinite(halves) || depth >= kArcLengthMaxDepth || !(mid > a && mid < b) || --work.stepsLeft < 0) {
        work.converged = work.converged && !(mid > a && mid < b) && std::isfinite(halves);
        return halves;
    }
    return adaptiveArcLength(speed, a, mid, left, 0.5 * tol, depth + 1, work) +
           adaptiveArcLength(speed, mid, b, right, 0.5 * tol, depth + 1, work);
}

}  // namespace detail

}  // namespace swept
