#include "swept/surface/bezier_patch.h"

#include <algorithm>
#include <array>
#include <cassert>

#include "swept/curve/bspline.h"
#include "swept/curve/curve.h"
#include "swept/curve/detail/bezier_curve.h"
#include "tensor_common.h"

namespace swept {

using tensor::Homogeneous;
using tensor::HomogeneousPartials;

namespace {

constexpr Interval kUnit{0.0, 1.0};

/// The control net as homogeneous points (w P, w), w = 1 when polynomial.
std::vector<Homogeneous> homogeneousNet(const BezierPatch& s) {
    std::vector<Homogeneous> net(s.points.size());
    for (std::size_t i = 0; i < net.size(); ++i) {
        const double w = s.rational() ? s.weights[i] : 1.0;
        net[i] = Homogeneous(w * s.points[i], w);
    }
    return net;
}

/// de Casteljau along v in each of `rows` rows of `cols` points (net(k) is
/// point k of the row-major net, of type V), then along u through the row
/// results; rows and cols at most kMaxBSplineDegree + 1 (a valid patch), so
/// the work fits on the stack.
template <class V, class Net>
V evalNet(const Net& net, std::size_t rows, std::size_t cols, double u, double v) noexcept {
    assert(rows <= kMaxBSplineDegree + 1 && cols <= kMaxBSplineDegree + 1);
    std::array<V, kMaxBSplineDegree + 1> column, row;
    for (std::size_t i = 0; i < rows; ++i) {
        for (std::size_t j = 0; j < cols; ++j) row[j] = net(i * cols + j);
        column[i] = detail::deCasteljauInPlace(row.data(), cols, v);
    }
    return detail::deCasteljauInPlace(column.data(), rows, u);
}

/// A_{k,l} of the homogeneous patch for k + l <= order: after k forward
/// differences along u (rows) the net has m - k + 1 rows; de Casteljau along
/// u turns it into one homogeneous curve in v, of which l forward
/// differences and de Casteljau along v give A_{k,l}, times the falling
/// factorials m!/(m-k)! and n!/(n-l)!.
HomogeneousPartials homogeneousPartials(const BezierPatch& s, double u, double v, int order) {
    const int m = s.degreeU, n = s.degreeV;
    const std::size_t cols = s.countV();
    HomogeneousPartials A = HomogeneousPartials::withOrder(order);
    std::vector<Homogeneous> diff = homogeneousNet(s);  // Δ_u^k of the net, row by row
    std::vector<Homogeneous> column(s.countU()), curve(cols);
    double scaleU = 1.0;
    for (int k = 0; k <= std::min(order, m); ++k) {
        const std::size_t rows = static_cast<std::size_t>(m - k) + 1;
        if (k > 0) {
            for (std::size_t i = 0; i < rows; ++i)
                for (std::size_t j = 0; j < cols; ++j)
                    diff[i * cols + j] = diff[(i + 1) * cols + j] - diff[i * cols + j];
            scaleU *= m - k + 1;
        }
        for (std::size_t j = 0; j < cols; ++j) {
            for (std::size_t i = 0; i < rows; ++i) column[i] = diff[i * cols + j];
            curve[j] = detail::deCasteljauInPlace(column.data(), rows, u);
        }
        double scaleV = 1.0;
        for (int l = 0; l <= std::min(order - k, n); ++l) {
            const std::size_t count = static_cast<std::size_t>(n - l) + 1;
            if (l > 0) {
                for (std::size_t j = 0; j < count; ++j) curve[j] = curve[j + 1] - curve[j];
                scaleV *= n - l + 1;
            }
            std::vector<Homogeneous> w(curve.begin(), curve.begin() + static_cast<std::ptrdiff_t>(count));
            A(k, l) = scaleU * scaleV * detail::deCasteljauInPlace(w.data(), count, v);
        }
    }
    return A;
}

}  // namespace

Point3 BezierPatch::eval(double u, double v) const noexcept {
    assert(validate(*this).ok());
    u = clampTo(kUnit, u);
    v = clampTo(kUnit, v);
    if (!rational()) return evalNet<Point3>([this](std::size_t k) { return points[k]; }, countU(), countV(), u, v);
    const auto homogeneous = [this](std::size_t k) { return Homogeneous(weights[k] * points[k], weights[k]); };
    const Homogeneous h = evalNet<Homogeneous>(homogeneous, countU(), countV(), u, v);
    return Point3(h) / h.w;
}

SurfaceError validate(const BezierPatch& s) noexcept {
    SurfaceError e;
    if (s.degreeU < 1 || s.degreeU > kMaxBSplineDegree) {
        e.u = BSplineError::BadDegree;
        return e;
    }
    if (s.degreeV < 1 || s.degreeV > kMaxBSplineDegree) {
        e.v = BSplineError::BadDegree;
        return e;
    }
    tensor::checkNet(e, s.points.size(), s.weights, s.countU() * s.countV());
    return e;
}

SurfacePartials partialDerivatives(const BezierPatch& s, double u, double v, int order) {
    assert(validate(s).ok() && order >= 0);
    u = clampTo(kUnit, u);
    v = clampTo(kUnit, v);
    return tensor::project(homogeneousPartials(s, u, v, order), s.rational());
}

SurfaceNormal normalAt(const BezierPatch& s, double u, double v) {
    u = clampTo(kUnit, u);
    v = clampTo(kUnit, v);
    return tensor::normalWith([&](int order) { return partialDerivatives(s, u, v, order); }, kUnit, kUnit, u, v);
}

SurfaceCurvature curvatureAt(const BezierPatch& s, double u, double v) {
    return curvatureFromPartials(partialDerivatives(s, u, v, 2));
}

}  // namespace swept
