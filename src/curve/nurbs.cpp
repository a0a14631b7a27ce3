#include "swept/curve/nurbs.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "spline_common.h"
#include "swept/math/binomial.h"

namespace swept {

using spline::exactClampedEnd;
using spline::knotsOf;

namespace {

/// The homogeneous curve as two B-splines on the same knots: the weighted
/// points w_i P_i, and the weights (w_i, 0, 0). Every operation here is
/// linear in the control points and depends only on the knots, so applying
/// it to both is applying it to P^w.
struct HomogeneousParts {
    BSpline weighted;
    BSpline weights;
};

HomogeneousParts split(const Nurbs& c) {
    HomogeneousParts h;
    h.weighted.degree = h.weights.degree = c.degree;
    h.weighted.knots = h.weights.knots = c.knots;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
        h.weighted.points.push_back(c.weights[i] * c.points[i]);
        h.weights.points.push_back(Point3(c.weights[i], 0.0, 0.0));
    }
    return h;
}

Nurbs join(const BSpline& weighted, const BSpline& weights) {
    assert(weighted.knots == weights.knots && weighted.points.size() == weights.points.size());
    Nurbs c;
    c.degree = weighted.degree;
    c.knots = weighted.knots;
    for (std::size_t i = 0; i < weighted.points.size(); ++i) {
        const double w = weights.points[i].x;
        c.points.push_back(weighted.points[i] / w);
        c.weights.push_back(w);
    }
    return c;
}

/// A^(k) = sum_j N_j^(k)(u) w_j P_j and w^(k) = sum_j N_j^(k)(u) w_j for
/// k < orders, the derivatives of the homogeneous curve on knot span `span`
/// (A3.2 on P^w), from the basis derivatives ders[k][j]; the entries of A
/// and w must start at zero.
template <class Ders, class A, class W>
void homogeneousDerivatives(const Nurbs& c, std::size_t span, const Ders& ders, std::size_t orders, A& a,
                            W& w) noexcept {
    const std::size_t p = static_cast<std::size_t>(c.degree);
    for (std::size_t k = 0; k < orders; ++k)
        for (std::size_t j = 0; j <= p; ++j) {
            const std::size_t i = span - p + j;
            a[k] += ders[k][j] * c.weights[i] * c.points[i];
            w[k] += ders[k][j] * c.weights[i];
        }
}

/// C^(k) = (A^(k) - sum_{i=1}^{k} C(k,i) w^(i) C^(k-i)) / w for k < count
/// (The NURBS Book, eq. 4.8 and A4.2).
template <class A, class W, class Out>
void rationalDerivatives(const A& a, const W& w, std::size_t count, Out& ck) noexcept {
    for (std::size_t k = 0; k < count; ++k) {
        Vec3 v = a[k];
        for (std::size_t i = 1; i <= k; ++i) v -= binomial(static_cast<int>(k), static_cast<int>(i)) * w[i] * ck[k - i];
        ck[k] = v / w[0];
    }
}

}  // namespace

Interval Nurbs::domain() const noexcept { return spline::domainOf(degree, knots); }

NurbsError validate(const Nurbs& c) noexcept {
    const BSplineError knots = validateKnots(c.degree, knotsOf(c), c.points.size());
    if (knots != BSplineError::None) return {knots};
    return {BSplineError::None, checkWeights(c.weights, c.points.size()).error};
}

WeightCheck checkWeights(Span<const double> weights, std::size_t pointCount) noexcept {
    if (weights.size() != pointCount) return {WeightError::WrongWeightCount};
    for (std::size_t i = 0; i < weights.size(); ++i)
        if (!(std::isfinite(weights[i]) && weights[i] > 0.0)) return {WeightError::BadWeight, i};
    return {};
}

bool weightsAreEqual(Span<const double> weights) noexcept {
    for (std::size_t i = 1; i < weights.size(); ++i)
        if (weights[i] != weights[0]) return false;
    return true;
}

Nurbs toNurbs(const BSpline& b) {
    Nurbs c;
    c.degree = b.degree;
    c.knots = b.knots;
    c.points = b.points;
    c.weights.assign(b.points.size(), 1.0);
    return c;
}

HomogeneousPoint evalHomogeneous(const Nurbs& c, double u) noexcept {
    assert(validate(c) == NurbsError{});
    u = spline::clampToDomain(c, u);
    const std::size_t p = static_cast<std::size_t>(c.degree);
    const std::size_t span = spline::spanOf(c, u);
    const std::array<double, kMaxBSplineDegree + 1> N = basisFunctions(span, u, c.degree, knotsOf(c));
    HomogeneousPoint cw(0.0);
    for (std::size_t j = 0; j <= p; ++j) {
        const std::size_t i = span - p + j;
        cw += N[j] * HomogeneousPoint(c.weights[i] * c.points[i], c.weights[i]);
    }
    return cw;
}

std::vector<Vec3> derivativesAt(const Nurbs& c, double u, int d) {
    assert(validate(c) == NurbsError{} && d >= 0);
    u = spline::clampToDomain(c, u);
    const std::size_t span = spline::spanOf(c, u);
    const int nd = std::min(d, c.degree);
    const BasisDerivativeTable b = basisFunctionDerivatives(span, u, c.degree, nd, knotsOf(c));
    // Derivatives of the homogeneous curve above order p vanish.
    const std::size_t count = static_cast<std::size_t>(d) + 1;
    std::vector<Vec3> A(count, Vec3(0.0));
    std::vector<double> w(count, 0.0);
    homogeneousDerivatives(c, span, b.ders, static_cast<std::size_t>(nd) + 1, A, w);
    std::vector<Vec3> ck(count);
    rationalDerivatives(A, w, count, ck);
    ck[0] = exactClampedEnd(c, u, ck[0]);
    return ck;
}

Jet evalWithDerivatives(const Nurbs& c, double u) noexcept {
    assert(validate(c) == NurbsError{});
    u = spline::clampToDomain(c, u);
    const std::size_t span = spline::spanOf(c, u);
    const BasisDerivatives b = basisFunctionDerivatives(span, u, c.degree, knotsOf(c));
    std::array<Vec3, 3> A{Vec3(0.0), Vec3(0.0), Vec3(0.0)};
    std::array<double, 3> w{};
    homogeneousDerivatives(c, span, b.ders, 3, A, w);
    std::array<Vec3, 3> ck;
    rationalDerivatives(A, w, 3, ck);
    return {exactClampedEnd(c, u, ck[0]), ck[1], ck[2]};
}

std::optional<Nurbs> insertKnot(const Nurbs& c, double u, int r) {
    assert(validate(c) == NurbsError{});
    const HomogeneousParts h = split(c);
    const std::optional<BSpline> a = insertKnot(h.weighted, u, r);
    const std::optional<BSpline> w = insertKnot(h.weights, u, r);
    if (!a || !w) return std::nullopt;
    return join(*a, *w);
}

std::vector<BezierPiece> decomposeToBezier(const Nurbs& c) {
    assert(validate(c) == NurbsError{});
    const HomogeneousParts h = split(c);
    const std::vector<std::vector<Point3>> a = decomposeToBezier(h.weighted);
    const std::vector<std::vector<Point3>> w = decomposeToBezier(h.weights);
    assert(a.size() == w.size());
    std::vector<BezierPiece> pieces(a.size());
    for (std::size_t k = 0; k < a.size(); ++k)
        for (std::size_t i = 0; i < a[k].size(); ++i) {
            pieces[k].cp.push_back(a[k][i] / w[k][i].x);
            pieces[k].weights.push_back(w[k][i].x);
        }
    return pieces;
}

std::optional<Nurbs> elevateDegree(const Nurbs& c, int t) {
    assert(validate(c) == NurbsError{});
    if (t == 0) return c;
    const HomogeneousParts h = split(c);
    const std::optional<BSpline> a = elevateDegree(h.weighted, t);
    const std::optional<BSpline> w = elevateDegree(h.weights, t);
    if (!a || !w) return std::nullopt;
    return join(*a, *w);
}

Point3 Nurbs::eval(double u) const noexcept {
    const HomogeneousPoint cw = evalHomogeneous(*this, u);
    const Interval d = domain();
    return exactClampedEnd(*this, std::clamp(u, d.lo, d.hi), Point3(cw) / cw.w);
}

Vec3 Nurbs::derivative(double u) const noexcept { return evalWithDerivatives(*this, u).d1; }

Vec3 Nurbs::secondDerivative(double u) const noexcept { return evalWithDerivatives(*this, u).d2; }

}  // namespace swept
