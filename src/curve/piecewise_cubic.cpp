#include "swept/curve/piecewise_cubic.h"

#include <cassert>
#include <cmath>

namespace swept {

PieceParam PiecewiseCubic::locate(double u) const noexcept {
    assert(!pieces.empty());
    const double hi = static_cast<double>(pieces.size());
    if (!(u > 0.0)) return {0, 0.0};  // also catches NaN
    if (u >= hi) return {pieces.size() - 1, 1.0};
    const double k = std::floor(u);
    return {static_cast<std::size_t>(k), u - k};
}

Point3 PiecewiseCubic::eval(double u) const noexcept {
    const PieceParam p = locate(u);
    return pieces[p.piece].eval(p.t);
}

Vec3 PiecewiseCubic::derivative(double u) const noexcept {
    const PieceParam p = locate(u);
    return pieces[p.piece].derivative().eval(p.t);
}

Vec3 PiecewiseCubic::secondDerivative(double u) const noexcept {
    const PieceParam p = locate(u);
    return pieces[p.piece].derivative().derivative().eval(p.t);
}

Vec3 PiecewiseCubic::thirdDerivative(double u) const noexcept {
    const PieceParam p = locate(u);
    return pieces[p.piece].derivative().derivative().derivative();
}

std::optional<PiecewiseCubic> piecewiseBezier(Span<const Point3> cp) {
    if (cp.size() < 4 || (cp.size() - 1) % 3 != 0) return std::nullopt;
    PiecewiseCubic curve;
    const std::size_t n = (cp.size() - 1) / 3;
    curve.pieces.reserve(n);
    for (std::size_t j = 0; j < n; ++j)
        curve.pieces.push_back({{cp[3 * j], cp[3 * j + 1], cp[3 * j + 2], cp[3 * j + 3]}});
    return curve;
}

CubicBezier<Point3> uniformBSplineSegment(const Point3& q0, const Point3& q1, const Point3& q2,
                                          const Point3& q3) noexcept {
    return {{(q0 + 4.0 * q1 + q2) / 6.0, (4.0 * q1 + 2.0 * q2) / 6.0, (2.0 * q1 + 4.0 * q2) / 6.0,
             (q1 + 4.0 * q2 + q3) / 6.0}};
}

std::optional<PiecewiseCubic> uniformCubicBSpline(Span<const Point3> cp) {
    if (cp.size() < 4) return std::nullopt;
    PiecewiseCubic curve;
    curve.pieces.reserve(cp.size() - 3);
    for (std::size_t j = 0; j + 3 < cp.size(); ++j)
        curve.pieces.push_back(uniformBSplineSegment(cp[j], cp[j + 1], cp[j + 2], cp[j + 3]));
    return curve;
}

}  // namespace swept
