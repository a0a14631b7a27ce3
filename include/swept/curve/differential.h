// Differential geometry of parametric curves: curvature and torsion from the
// derivatives, and the maximum curvature of a curve (do Carmo, Differential
// Geometry of Curves and Surfaces, §1-5; Farin, Curves and Surfaces for
// CAGD, §10.2).
//
// The formulas hold for any regular parametrisation, so they take the raw
// derivatives C', C'', C''' of whatever parameter the curve has. Where the
// speed |C'| vanishes (a cusp, a repeated control point) curvature is not
// defined; these functions return 0 there instead of NaN, and likewise
// wherever the quotient overflows or underflows to a non-finite value.
// Close to such a point the true curvature is unbounded and the returned
// value is as large as the arithmetic makes it.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "swept/curve/curve.h"
#include "swept/math/vec.h"

namespace swept {

/// Finite quotient, or 0 where it is NaN or infinite.
[[nodiscard]] inline double finiteOrZero(double x) noexcept { return std::isfinite(x) ? x : 0.0; }

/// Signed curvature of a plane curve, κ = (x'y'' - y'x'') / |C'|^3: positive
/// where the curve turns counter-clockwise. 0 where |C'| = 0.
[[nodiscard]] inline double signedCurvature(const Vec2& d1, const Vec2& d2) noexcept {
    const double speed = glm::length(d1);
    return finiteOrZero((d1.x * d2.y - d1.y * d2.x) / (speed * speed * speed));
}

/// Curvature of a plane curve, κ = |C' × C''| / |C'|^3 >= 0. 0 where |C'| = 0.
[[nodiscard]] inline double curvature(const Vec2& d1, const Vec2& d2) noexcept {
    return std::abs(signedCurvature(d1, d2));
}

/// Curvature of a space curve, κ = |C' × C''| / |C'|^3 >= 0. 0 where |C'| = 0.
[[nodiscard]] inline double curvature(const Vec3& d1, const Vec3& d2) noexcept {
    const double speed = glm::length(d1);
    return finiteOrZero(glm::length(glm::cross(d1, d2)) / (speed * speed * speed));
}

/// Torsion of a space curve, τ = ((C' × C'') · C''') / |C' × C''|^2 (positive
/// for a right-handed helix). 0 where C' and C'' are parallel (κ = 0, where
/// the osculating plane and so τ are undefined).
[[nodiscard]] inline double torsion(const Vec3& d1, const Vec3& d2, const Vec3& d3) noexcept {
    const Vec3 b = glm::cross(d1, d2);
    return finiteOrZero(glm::dot(b, d3) / glm::dot(b, b));
}

/// κ(t) of any curve of the protocol (curve/curve.h), from its exact C' and C''.
template <class C>
[[nodiscard]] double curvatureAt(const C& c, double t) noexcept {
    return curvature(derivativeAt(c, t), secondDerivativeAt(c, t));
}

/// Default parameter tolerance of maxCurvature.
inline constexpr double kDefaultCurvatureTolerance = 1e-10;

/// Where the curvature is largest: its parameter and value.
struct CurvatureMax {
    double t = 0.0;
    double curvature = 0.0;
};

/// The maximum of κ over the domain of c (curve/curve.h protocol).
///
/// Method: κ is sampled at 64 evenly spaced parameters per unit of the
/// domain (at least 64, at most 8192, end points included); each sample that
/// is a discrete local maximum, and each end sample, is refined by
/// golden-section search on the bracket of its two neighbours, down to a
/// bracket narrower than tol (in the parameter).
///
/// Guarantees: the result is the largest κ evaluated, so it is never below
/// the value at any sample; its t is within tol of a local maximiser when κ
/// is unimodal on that bracket; and it is the global maximum when every peak
/// of κ is wider than the sample spacing. A narrower spike (a near-cusp
/// between two samples) can be missed. At a true cusp κ is unbounded and
/// the result is a large finite value next to it (κ is reported as 0 at the
/// cusp itself, see above).
template <class C>
[[nodiscard]] CurvatureMax maxCurvature(const C& c, double tol = kDefaultCurvatureTolerance) {
    const Interval d = domainOf(c);
    const double width = d.hi - d.lo;
    const int n = static_cast<int>(std::clamp(std::ceil(64.0 * width), 64.0, 8192.0));
    const auto paramAt = [&](int i) { return i == n ? d.hi : d.lo + width * (static_cast<double>(i) / n); };

    std::vector<double> kappa(n + 1);
    CurvatureMax best{d.lo, -1.0};
    const auto consider = [&](double t, double k) {
        if (k > best.curvature) best = {t, k};
    };
    for (int i = 0; i <= n; ++i) {
        kappa[i] = curvatureAt(c, paramAt(i));
        consider(paramAt(i), kappa[i]);
    }

    // Golden-section refinement of each discrete local maximum.
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);  // 1/φ
    for (int i = 0; i <= n; ++i) {
        const bool peak = (i == 0 || kappa[i] > kappa[i - 1]) && (i == n || kappa[i] >= kappa[i + 1]);
        if (!peak) continue;
        double a = paramAt(std::max(i - 1, 0)), b = paramAt(std::min(i + 1, n));
        double x1 = b - g * (b - a), x2 = a + g * (b - a);
        double f1 = curvatureAt(c, x1), f2 = curvatureAt(c, x2);
        consider(x1, f1);
        consider(x2, f2);
        for (int iteration = 0; iteration < 200 && b - a > tol; ++iteration) {
            if (f1 < f2) {
                a = x1;
                x1 = x2;
                f1 = f2;
                x2 = a + g * (b - a);
                f2 = curvatureAt(c, x2);
                consider(x2, f2);
            } else {
                b = x2;
                x2 = x1;
                f2 = f1;
                x1 = b - g * (b - a);
                f1 = curvatureAt(c, x1);
                consider(x1, f1);
            }
        }
    }
    return best;
}

}  // namespace swept
