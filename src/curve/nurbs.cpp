#include "swept/curve/nurbs.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace swept {

namespace {

Span<const double> knotsOf(const Nurbs& c) noexcept { return {c.knots.data(), c.knots.size()}; }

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

double binomial(int n, int k) noexcept {
    double b = 1.0;
    for (int i = 1; i <= k; ++i) b = b * static_cast<double>(n - k + i) / static_cast<double>(i);
    return b;
}

/// The end control point at a clamped end, where C(u) = w_0 P_0 / w_0 is
/// P_0 only up to rounding; otherwise the computed position.
Point3 exactClampedEnd(const Nurbs& c, double u, const Point3& position) noexcept {
    const Interval d = c.domain();
    const std::size_t p = static_cast<std::size_t>(c.degree), m = c.knots.size() - 1;
    if (u == d.lo && c.knots[0] == c.knots[p]) return c.points.front();
    if (u == d.hi && c.knots[m] == c.knots[m - p]) return c.points.back();
    return position;
}

}  // namespace

Interval Nurbs::domain() const noexcept {
    const std::size_t m = knots.size() - 1;
    return {knots[static_cast<std::size_t>(degree)], knots[m - static_cast<std::size_t>(degree)]};
}

NurbsError validate(const Nurbs& c) noexcept {
    switch (validateKnots(c.degree, knotsOf(c), c.points.size())) {
        case BSplineError::None:
            break;
        case BSplineError::BadDegree:
            return NurbsError::BadDegree;
        case BSplineError::TooFewPoints:
            return NurbsError::TooFewPoints;
        case BSplineError::WrongKnotCount:
            return NurbsError::WrongKnotCount;
        case BSplineError::DecreasingKnots:
            return NurbsError::DecreasingKnots;
        case BSplineError::MultiplicityTooHigh:
            return NurbsError::MultiplicityTooHigh;
        case BSplineError::EmptyDomain:
            return NurbsError::EmptyDomain;
    }
    return checkWeights(c.weights, c.points.size()).error;
}

WeightCheck checkWeights(Span<const double> weights, std::size_t pointCount) noexcept {
    if (weights.size() != pointCount) return {NurbsError::WrongWeightCount};
    for (std::size_t i = 0; i < weights.size(); ++i)
        if (!(std::isfinite(weights[i]) && weights[i] > 0.0)) return {NurbsError::BadWeight, i};
    return {};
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
    assert(validate(c) == NurbsError::None);
    const Interval d = c.domain();
    u = std::clamp(u, d.lo, d.hi);
    const std::size_t n = c.points.size() - 1, p = static_cast<std::size_t>(c.degree);
    const std::size_t span = findSpan(c.degree, knotsOf(c), n, u);
    const std::array<double, kMaxBSplineDegree + 1> N = basisFunctions(span, u, c.degree, knotsOf(c));
    HomogeneousPoint cw(0.0);
    for (std::size_t j = 0; j <= p; ++j) {
        const std::size_t i = span - p + j;
        cw += N[j] * HomogeneousPoint(c.weights[i] * c.points[i], c.weights[i]);
    }
    return cw;
}

std::vector<Vec3> derivativesAt(const Nurbs& c, double u, int d) {
    assert(validate(c) == NurbsError::None && d >= 0);
    const Interval dom = c.domain();
    u = std::clamp(u, dom.lo, dom.hi);
    const std::size_t n = c.points.size() - 1, p = static_cast<std::size_t>(c.degree);
    const std::size_t span = findSpan(c.degree, knotsOf(c), n, u);
    const int nd = std::min(d, c.degree);
    const BasisDerivativeTable b = basisFunctionDerivatives(span, u, c.degree, nd, knotsOf(c));
    // A^(k) and w^(k), the derivatives of the homogeneous curve (A3.2 on P^w);
    // those above order p vanish.
    const std::size_t count = static_cast<std::size_t>(d) + 1;
    std::vector<Vec3> A(count, Vec3(0.0));
    std::vector<double> w(count, 0.0);
    for (std::size_t k = 0; k <= static_cast<std::size_t>(nd); ++k)
        for (std::size_t j = 0; j <= p; ++j) {
            const std::size_t i = span - p + j;
            A[k] += b.ders[k][j] * c.weights[i] * c.points[i];
            w[k] += b.ders[k][j] * c.weights[i];
        }
    // The NURBS Book, A4.2.
    std::vector<Vec3> ck(count);
    for (std::size_t k = 0; k < count; ++k) {
        Vec3 v = A[k];
        for (std::size_t i = 1; i <= k; ++i) v -= binomial(static_cast<int>(k), static_cast<int>(i)) * w[i] * ck[k - i];
        ck[k] = v / w[0];
    }
    ck[0] = exactClampedEnd(c, u, ck[0]);
    return ck;
}

PointDerivatives evalWithDerivatives(const Nurbs& c, double u) noexcept {
    assert(validate(c) == NurbsError::None);
    const Interval dom = c.domain();
    u = std::clamp(u, dom.lo, dom.hi);
    const std::size_t n = c.points.size() - 1, p = static_cast<std::size_t>(c.degree);
    const std::size_t span = findSpan(c.degree, knotsOf(c), n, u);
    const BasisDerivatives b = basisFunctionDerivatives(span, u, c.degree, knotsOf(c));
    std::array<Vec3, 3> A{Vec3(0.0), Vec3(0.0), Vec3(0.0)};
    std::array<double, 3> w{};
    for (std::size_t k = 0; k < 3; ++k)
        for (std::size_t j = 0; j <= p; ++j) {
            const std::size_t i = span - p + j;
            A[k] += b.ders[k][j] * c.weights[i] * c.points[i];
            w[k] += b.ders[k][j] * c.weights[i];
        }
    // C = A/w, C' = (A' - w' C)/w, C'' = (A'' - 2 w' C' - w'' C)/w.
    PointDerivatives out;
    out.position = A[0] / w[0];
    out.d1 = (A[1] - w[1] * out.position) / w[0];
    out.d2 = (A[2] - 2.0 * w[1] * out.d1 - w[2] * out.position) / w[0];
    out.position = exactClampedEnd(c, u, out.position);
    return out;
}

std::optional<Nurbs> insertKnot(const Nurbs& c, double u, int r) {
    assert(validate(c) == NurbsError::None);
    const HomogeneousParts h = split(c);
    const std::optional<BSpline> a = insertKnot(h.weighted, u, r);
    const std::optional<BSpline> w = insertKnot(h.weights, u, r);
    if (!a || !w) return std::nullopt;
    return join(*a, *w);
}

Point3 RationalBezier::eval(double t) const noexcept {
    assert(!cp.empty() && cp.size() == weights.size() && cp.size() <= kMaxBSplineDegree + 1);
    std::array<HomogeneousPoint, kMaxBSplineDegree + 1> b;
    const std::size_t count = cp.size();
    for (std::size_t i = 0; i < count; ++i) b[i] = HomogeneousPoint(weights[i] * cp[i], weights[i]);
    for (std::size_t r = 1; r < count; ++r)
        for (std::size_t i = 0; i + r < count; ++i) b[i] = (1.0 - t) * b[i] + t * b[i + 1];
    return Point3(b[0]) / b[0].w;
}

std::vector<RationalBezier> decomposeToBezier(const Nurbs& c) {
    assert(validate(c) == NurbsError::None);
    const HomogeneousParts h = split(c);
    const std::vector<std::vector<Point3>> a = decomposeToBezier(h.weighted);
    const std::vector<std::vector<Point3>> w = decomposeToBezier(h.weights);
    assert(a.size() == w.size());
    std::vector<RationalBezier> pieces(a.size());
    for (std::size_t k = 0; k < a.size(); ++k)
        for (std::size_t i = 0; i < a[k].size(); ++i) {
            pieces[k].cp.push_back(a[k][i] / w[k][i].x);
            pieces[k].weights.push_back(w[k][i].x);
        }
    return pieces;
}

std::optional<Nurbs> elevateDegree(const Nurbs& c, int t) {
    assert(validate(c) == NurbsError::None);
    if (t == 0) return c;
    const HomogeneousParts h = split(c);
    const std::optional<BSpline> a = elevateDegree(h.weighted, t);
    const std::optional<BSpline> w = elevateDegree(h.weights, t);
    if (!a || !w) return std::nullopt;
    return join(*a, *w);
}

Interval domainOf(const Nurbs& c) noexcept { return c.domain(); }

Point3 evalAt(const Nurbs& c, double u) noexcept {
    const HomogeneousPoint cw = evalHomogeneous(c, u);
    const Interval d = c.domain();
    return exactClampedEnd(c, std::clamp(u, d.lo, d.hi), Point3(cw) / cw.w);
}

Vec3 derivativeAt(const Nurbs& c, double u) noexcept { return evalWithDerivatives(c, u).d1; }

Vec3 secondDerivativeAt(const Nurbs& c, double u) noexcept { return evalWithDerivatives(c, u).d2; }

}  // namespace swept
