// A cubic curve in power (monomial) form, for evaluating many parameters fast.
#pragma once

#include "swept/curve/bezier.h"
#include "swept/math/vec.h"

namespace swept {

/// C(t) = c0 + c1 t + c2 t^2 + c3 t^3, evaluated by Horner's rule.
///
/// This is the cubic matrix form of a Bézier segment, C(t) = [1 t t^2 t^3]·M·P
/// with the Bernstein-to-monomial matrix
///     M = [ 1  0  0  0 ; -3  3  0  0 ; 3 -6  3  0 ; -1  3 -3  1 ],
/// applied once per segment so that each sample costs three multiply-adds per
/// coordinate for the point and two for the derivative, with no branches.
struct CubicPolynomial {
    Vec3 c0, c1, c2, c3;

    [[nodiscard]] constexpr Point3 eval(double t) const noexcept { return c0 + t * (c1 + t * (c2 + t * c3)); }
    /// C'(t) = c1 + 2 c2 t + 3 c3 t^2.
    [[nodiscard]] constexpr Vec3 derivative(double t) const noexcept { return c1 + t * (2.0 * c2 + t * (3.0 * c3)); }
    /// C''(t) = 2 c2 + 6 c3 t.
    [[nodiscard]] constexpr Vec3 secondDerivative(double t) const noexcept { return 2.0 * c2 + (6.0 * t) * c3; }
    /// C'''(t) = 6 c3, constant.
    [[nodiscard]] constexpr Vec3 thirdDerivative() const noexcept { return 6.0 * c3; }
};

/// Power-form coefficients of a cubic Bézier segment (the matrix M above).
[[nodiscard]] constexpr CubicPolynomial toPolynomial(const CubicBezier<Point3>& b) noexcept {
    const auto& p = b.cp;
    return {p[0], 3.0 * (p[1] - p[0]), 3.0 * (p[0] - 2.0 * p[1] + p[2]), (p[3] - p[0]) + 3.0 * (p[1] - p[2])};
}

}  // namespace swept
