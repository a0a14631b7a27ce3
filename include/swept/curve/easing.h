// CSS cubic Bézier easing functions, as CSS Easing Functions Level 1 defines
// them (https://www.w3.org/TR/css-easing-1/#cubic-bezier-easing-functions).
#pragma once

#include <optional>
#include <string_view>

namespace swept {

/// The easing function cubic-bezier(x1, y1, x2, y2): the cubic Bézier curve
///   (x(t), y(t)) = B(t) with P0 = (0, 0), P1 = (x1, y1), P2 = (x2, y2), P3 = (1, 1),
/// read as the function y of x on [0, 1]. Because x1 and x2 lie in [0, 1],
/// x(t) = 3 x1 t(1-t)^2 + 3 x2 t^2(1-t) + t^3 is non-decreasing (its
/// derivative is a non-negative quadratic) and takes each x in [0, 1] at
/// exactly one t, so y(x) is well defined; y1 and y2 are free, and y may
/// leave [0, 1] ("overshoot"). Build it with makeCubicBezierEasing, which
/// checks those ranges.
struct CubicBezierEasing {
    double x1 = 0.0;
    double y1 = 0.0;
    double x2 = 1.0;
    double y2 = 1.0;

    /// The output progress y for the input progress x.
    ///
    /// For x in [0, 1]: y(t) at the t with x(t) = x (solveT). Outside, the
    /// curve continues along its end tangents, as the specification says:
    /// for x < 0 the line through P0 and P1 if x1 > 0, else through P0 and
    /// P2 if x2 > 0, else y = 0; for x > 1 the line through P2 and P3 if
    /// x2 < 1, else through P1 and P3 if x1 < 1, else y = 1. NaN gives NaN.
    ///
    /// Accuracy: y is y(t) at a double t within about one ulp of the exact
    /// t*, so its error is about 1e-16 (1 + |y'(t*)|) wherever x'(t*) is not
    /// tiny. At the flat points of x (x'(t*) = 0: near x = 0 for x1 = 0,
    /// near x = 1 for x2 = 1, near x = 1/2 for x1 = 1, x2 = 0), where y(x) is
    /// steep and Newton's method alone stalls, the residual x(t) - x is
    /// evaluated in double-double arithmetic; rounding then moves t by at
    /// most about (1e-32)^(1/3) ~ 2e-11, and the closed-form cases of the
    /// tests stay within 1.3e-15 (a plain double residual leaves 1e-5 there).
    [[nodiscard]] double y(double x) const noexcept;

    /// The curve parameter t in [0, 1] with x(t) = x (x clamped to [0, 1]):
    /// Newton's method on x(t) - x inside a bisection bracket [0, 1] that
    /// shrinks at every step, down to adjacent doubles. The residual
    /// x(t) - x is computed by compensated (double-double) de Casteljau
    /// evaluation, so its sign is right even where x(t) is flat.
    [[nodiscard]] double solveT(double x) const noexcept;

    /// x(t) and y(t) on the curve, t in [0, 1] (de Casteljau, double).
    [[nodiscard]] double xAt(double t) const noexcept;
    [[nodiscard]] double yAt(double t) const noexcept;
};

/// cubic-bezier(x1, y1, x2, y2), or nullopt unless x1 and x2 lie in [0, 1]
/// and all four numbers are finite (the specification makes such a value
/// invalid).
[[nodiscard]] std::optional<CubicBezierEasing> makeCubicBezierEasing(double x1, double y1, double x2,
                                                                     double y2) noexcept;

/// The named cubic Bézier easings of the specification: "ease"
/// (0.25, 0.1, 0.25, 1), "ease-in" (0.42, 0, 1, 1), "ease-out"
/// (0, 0, 0.58, 1), "ease-in-out" (0.42, 0, 0.58, 1), and "linear" as
/// cubic-bezier(0, 0, 1, 1), which is y = x exactly. nullopt for any other
/// name.
[[nodiscard]] std::optional<CubicBezierEasing> presetEasing(std::string_view name) noexcept;

}  // namespace swept
