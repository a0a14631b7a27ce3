// The range of numbers swept accepts in a model and on the command line
// (docs/swp-format.md, "Numbers swept accepts"), and why.
#pragma once

#include <cmath>

namespace swept {

/// Every number is 0 or has a magnitude in [kSmallestMagnitude,
/// kLargestMagnitude]. The bound is set by the arithmetic that the numbers
/// go through, not by what models mean (1e30 metres is a hundred thousand
/// times the observable universe):
///  * the derivatives of a degree-15 rational curve reach about
///    p·(weight ratio)·(size)/(knot span) ~ 1e43·1e30 per unit of
///    parameter, and frames and curvatures multiply two or three of them
///    (|C'×C''|, |C'|³): below 1e308 only while sizes stay below ~1e30;
///  * the squares and cubes of the smallest distances (1e-15 of 1e-30)
///    stay far above the double underflow (2e-308);
///  * surfaces are written as float (largest 3.4e38, smallest normal
///    1.2e-38): every vertex swept builds from such numbers fits one.
inline constexpr double kLargestMagnitude = 1e30;
inline constexpr double kSmallestMagnitude = 1e-30;

/// A curve whose extent is below this fraction of its distance from the
/// origin (or a knot vector whose range is below it of its largest knot)
/// is below the resolution of doubles there: about 5 units in the last
/// place of each coordinate.
inline constexpr double kFinestRelativeExtent = 1e-15;

/// The largest ratio of the weights of one NURBS (the largest over the
/// smallest). A weight ratio r scales derivatives by up to r and the
/// samples a tolerance needs by up to sqrt(r); 1e15 keeps both within
/// the bounds above and within the memory budget.
inline constexpr double kLargestWeightRatio = 1e15;

/// 0, or finite with a magnitude in [kSmallestMagnitude, kLargestMagnitude].
[[nodiscard]] inline bool isAcceptedNumber(double v) noexcept {
    const double a = std::abs(v);
    return v == 0.0 || (a >= kSmallestMagnitude && a <= kLargestMagnitude);
}

}  // namespace swept
