// B-spline curves of any degree on any valid knot vector (Cox–de Boor).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "swept/curve/piecewise_cubic.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Highest degree the fixed-size evaluation buffers hold.
inline constexpr int kMaxBSplineDegree = 15;

/// B-spline curve C(u) = sum_{i=0}^{n} N_{i,p}(u) P_i with n + 1 control
/// points, degree p and m + 1 = n + p + 2 non-decreasing knots U. The domain is
/// [U[p], U[m-p]]; with a clamped knot vector (p + 1 equal knots at each end)
/// C(U[p]) == P[0] and C(U[m-p]) == P[n].
struct BSpline {
    int degree = 3;
    std::vector<double> knots;
    std::vector<Point3> points;

    [[nodiscard]] Interval domain() const noexcept;
};

/// Why a B-spline is invalid.
enum class BSplineError {
    None,
    BadDegree,            ///< p < 1 or p > kMaxBSplineDegree
    TooFewPoints,         ///< fewer than p + 1 control points
    WrongKnotCount,       ///< knots.size() != points.size() + p + 1
    DecreasingKnots,      ///< U[i] > U[i+1] somewhere, or a non-finite knot
    MultiplicityTooHigh,  ///< a knot repeated more than p + 1 times
    EmptyDomain,          ///< U[p] == U[m-p]
};

/// Checks degree, counts and knots (reference: Piegl & Tiller §2.2).
[[nodiscard]] BSplineError validate(const BSpline& curve) noexcept;

/// The knot span index k with U[k] <= u < U[k+1], p <= k <= n; u at the end
/// of the domain maps to the last non-empty span (The NURBS Book, A2.1).
[[nodiscard]] std::size_t findSpan(int p, Span<const double> knots, std::size_t n, double u) noexcept;

/// Values and first two derivatives of the p + 1 basis functions
/// N_{k-p..k, p} that do not vanish on span k (The NURBS Book, A2.3).
/// ders[d][j] is the d-th derivative of N_{k-p+j, p}(u).
struct BasisDerivatives {
    std::array<std::array<double, kMaxBSplineDegree + 1>, 3> ders{};
};
[[nodiscard]] BasisDerivatives basisFunctionDerivatives(std::size_t span, double u, int p,
                                                        Span<const double> knots) noexcept;

/// A point of a curve with its first two derivatives.
struct PointDerivatives {
    Point3 position{0.0};
    Vec3 d1{0.0};
    Vec3 d2{0.0};
};

/// C(u), C'(u), C''(u) of a valid B-spline, u clamped to its domain.
[[nodiscard]] PointDerivatives evalWithDerivatives(const BSpline& curve, double u) noexcept;

}  // namespace swept
