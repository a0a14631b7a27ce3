#include "swept/curve/hermite.h"

#include <cmath>

namespace swept {

std::optional<PiecewiseCubic> hermiteSpline(Span<const Point3> points, Span<const Vec3> tangents) {
    const std::size_t n = points.size();
    if (n < 2 || tangents.size() != n) return std::nullopt;
    PiecewiseCubic curve;
    curve.pieces.reserve(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k)
        curve.pieces.push_back(CubicHermite<Point3>{points[k], tangents[k], points[k + 1], tangents[k + 1]}.toBezier());
    return curve;
}

std::optional<PiecewiseCubic> hermiteSpline(Span<const Point3> points, Span<const Vec3> tangents,
                                            Span<const double> knots) {
    const std::size_t n = points.size();
    if (n < 2 || tangents.size() != n || knots.size() != n) return std::nullopt;
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(knots[i]) || (i > 0 && !(knots[i - 1] < knots[i]))) return std::nullopt;
    PiecewiseCubic curve;
    curve.pieces.reserve(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        // Map [t_k, t_{k+1}] to the unit interval of piece k: d/du = Δ_k d/dt.
        const double h = knots[k + 1] - knots[k];
        curve.pieces.push_back(
            CubicHermite<Point3>{points[k], h * tangents[k], points[k + 1], h * tangents[k + 1]}.toBezier());
    }
    return curve;
}

}  // namespace swept
