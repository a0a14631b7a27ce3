#include "swept/surface/nurbs_surface.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <type_traits>
#include <utility>

#include "swept/curve/bspline.h"
#include "swept/curve/curve.h"
#include "swept/curve/nurbs.h"
#include "tensor_common.h"

namespace swept {

using tensor::Homogeneous;
using tensor::HomogeneousPartials;

namespace {

Span<const double> spanOf(const std::vector<double>& knots) noexcept { return {knots.data(), knots.size()}; }

/// Control points along one direction: |knots| - degree - 1 (0 if fewer knots).
std::size_t countOf(int degree, const std::vector<double>& knots) noexcept {
    const std::size_t needed = static_cast<std::size_t>(degree < 0 ? 0 : degree) + 1;
    return knots.size() > needed ? knots.size() - needed : 0;
}

Interval domainOfKnots(int degree, const std::vector<double>& knots) noexcept {
    const std::size_t p = static_cast<std::size_t>(degree);
    return {knots[p], knots[knots.size() - 1 - p]};
}

/// Homogeneous control point ij: (w P, w), w = 1 when polynomial.
Homogeneous homogeneousPoint(const NurbsSurface& s, std::size_t index) noexcept {
    const double w = s.rational() ? s.weights[index] : 1.0;
    return Homogeneous(w * s.points[index], w);
}

/// The knot spans of (u, v), both already in the domain.
struct Spans {
    std::size_t u = 0, v = 0;
};
Spans spansAt(const NurbsSurface& s, double u, double v) noexcept {
    return {findSpan(s.degreeU, spanOf(s.knotsU), s.countU() - 1, u),
            findSpan(s.degreeV, spanOf(s.knotsV), s.countV() - 1, v)};
}

/// The NURBS Book, A3.6 on the homogeneous points: A_{k,l} = sum_r N^(k)_{su-p+r}(u)
/// sum_s N^(l)_{sv-q+s}(v) P^w_{su-p+r, sv-q+s}; orders above p (q) are zero.
HomogeneousPartials homogeneousPartials(const NurbsSurface& s, double u, double v, int order) {
    const int p = s.degreeU, q = s.degreeV;
    const std::size_t pp = static_cast<std::size_t>(p), qq = static_cast<std::size_t>(q), cols = s.countV();
    const Spans span = spansAt(s, u, v);
    const int du = std::min(order, p), dv = std::min(order, q);
    const BasisDerivativeTable Nu = basisFunctionDerivatives(span.u, u, p, du, spanOf(s.knotsU));
    const BasisDerivativeTable Nv = basisFunctionDerivatives(span.v, v, q, dv, spanOf(s.knotsV));
    HomogeneousPartials A = HomogeneousPartials::withOrder(order);
    std::vector<Homogeneous> temp(qq + 1);
    for (int k = 0; k <= du; ++k) {
        const std::size_t kk = static_cast<std::size_t>(k);
        // temp_s = sum_r N^(k)_r(u) P^w_{su-p+r, sv-q+s}: the k-th u-derivative's net in v.
        for (std::size_t c = 0; c <= qq; ++c) {
            temp[c] = Homogeneous(0.0);
            for (std::size_t r = 0; r <= pp; ++r)
                temp[c] += Nu.ders[kk][r] * homogeneousPoint(s, (span.u - pp + r) * cols + span.v - qq + c);
        }
        for (int l = 0; l <= std::min(order - k, dv); ++l)
            for (std::size_t c = 0; c <= qq; ++c) A(k, l) += Nv.ders[static_cast<std::size_t>(l)][c] * temp[c];
    }
    return A;
}

/// The surface with u and v (and everything that goes with them) swapped:
/// P'_ji = P_ij. The directional operations below work along v, on the rows,
/// and reach u through this.
NurbsSurface transposed(const NurbsSurface& s) {
    NurbsSurface t;
    t.degreeU = s.degreeV;
    t.degreeV = s.degreeU;
    t.knotsU = s.knotsV;
    t.knotsV = s.knotsU;
    const std::size_t rows = s.countU(), cols = s.countV();
    t.points.resize(s.points.size());
    if (s.rational()) t.weights.resize(s.weights.size());
    for (std::size_t i = 0; i < rows; ++i)
        for (std::size_t j = 0; j < cols; ++j) {
            t.points[j * rows + i] = s.points[i * cols + j];
            if (s.rational()) t.weights[j * rows + i] = s.weights[i * cols + j];
        }
    return t;
}

/// Row i of the net (u-index i) as a curve in v: a BSpline, or a Nurbs with
/// the row's weights.
template <class Curve>
Curve rowCurve(const NurbsSurface& s, std::size_t i) {
    const std::size_t cols = s.countV();
    const auto first = static_cast<std::ptrdiff_t>(i * cols), last = static_cast<std::ptrdiff_t>((i + 1) * cols);
    Curve c;
    c.degree = s.degreeV;
    c.knots = s.knotsV;
    c.points.assign(s.points.begin() + first, s.points.begin() + last);
    if constexpr (std::is_same_v<Curve, Nurbs>) c.weights.assign(s.weights.begin() + first, s.weights.begin() + last);
    return c;
}

/// The surface whose row i is f(row i) for every row, f a curve operation
/// (on BSpline or Nurbs, as the surface is polynomial or rational) that
/// returns an optional curve; the knots in v are those of the new rows
/// (every row gets the same: they depend on the knots alone). nullopt if f
/// fails on a row.
template <class F>
std::optional<NurbsSurface> mapRows(const NurbsSurface& s, const F& f) {
    NurbsSurface out;
    out.degreeU = s.degreeU;
    out.knotsU = s.knotsU;
    const auto append = [&out](const auto& c) {
        out.degreeV = c.degree;
        out.knotsV = c.knots;
        out.points.insert(out.points.end(), c.points.begin(), c.points.end());
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, Nurbs>)
            out.weights.insert(out.weights.end(), c.weights.begin(), c.weights.end());
    };
    for (std::size_t i = 0; i < s.countU(); ++i) {
        if (s.rational()) {
            const std::optional<Nurbs> c = f(rowCurve<Nurbs>(s, i));
            if (!c) return std::nullopt;
            append(*c);
        } else {
            const std::optional<BSpline> c = f(rowCurve<BSpline>(s, i));
            if (!c) return std::nullopt;
            append(*c);
        }
    }
    assert(validate(out).ok());
    return out;
}

/// f along the chosen direction: on the rows for V, on the transposed
/// surface's rows (the columns) for U.
template <class F>
std::optional<NurbsSurface> mapLines(const NurbsSurface& s, SurfaceDirection direction, const F& f) {
    if (direction == SurfaceDirection::V) return mapRows(s, f);
    const std::optional<NurbsSurface> t = mapRows(transposed(s), f);
    if (!t) return std::nullopt;
    return transposed(*t);
}

/// Knots 0 (degree + 1 times), 1 (degree + 1 times).
std::vector<double> bezierKnots(int degree) {
    std::vector<double> U(static_cast<std::size_t>(degree) + 1, 0.0);
    U.insert(U.end(), static_cast<std::size_t>(degree) + 1, 1.0);
    return U;
}

/// The Bézier strips in v (decomposeToBezier of every row): strip k holds
/// piece k of every row.
std::vector<NurbsSurface> stripsAlongV(const NurbsSurface& s) {
    const std::size_t rows = s.countU();
    std::vector<NurbsSurface> strips;
    const auto place = [&](std::size_t i, std::size_t k, const std::vector<Point3>& cp, const double* w) {
        if (strips.size() <= k) {
            NurbsSurface strip;
            strip.degreeU = s.degreeU;
            strip.degreeV = s.degreeV;
            strip.knotsU = s.knotsU;
            strip.knotsV = bezierKnots(s.degreeV);
            strip.points.resize(rows * cp.size());
            if (w) strip.weights.resize(rows * cp.size());
            strips.push_back(std::move(strip));
        }
        NurbsSurface& strip = strips[k];
        for (std::size_t j = 0; j < cp.size(); ++j) {
            strip.points[i * cp.size() + j] = cp[j];
            if (w) strip.weights[i * cp.size() + j] = w[j];
        }
    };
    for (std::size_t i = 0; i < rows; ++i) {
        if (s.rational()) {
            const std::vector<BezierPiece> pieces = decomposeToBezier(rowCurve<Nurbs>(s, i));
            for (std::size_t k = 0; k < pieces.size(); ++k) place(i, k, pieces[k].cp, pieces[k].weights.data());
        } else {
            const std::vector<std::vector<Point3>> pieces = decomposeToBezier(rowCurve<BSpline>(s, i));
            for (std::size_t k = 0; k < pieces.size(); ++k) place(i, k, pieces[k], nullptr);
        }
    }
    return strips;
}

}  // namespace

std::size_t NurbsSurface::countU() const noexcept { return countOf(degreeU, knotsU); }

std::size_t NurbsSurface::countV() const noexcept { return countOf(degreeV, knotsV); }

Interval NurbsSurface::domainU() const noexcept { return domainOfKnots(degreeU, knotsU); }

Interval NurbsSurface::domainV() const noexcept { return domainOfKnots(degreeV, knotsV); }

SurfaceError validate(const NurbsSurface& s) noexcept {
    SurfaceError e;
    e.u = validateKnots(s.degreeU, spanOf(s.knotsU), s.countU());
    if (e.u != BSplineError::None) return e;
    e.v = validateKnots(s.degreeV, spanOf(s.knotsV), s.countV());
    if (e.v != BSplineError::None) return e;
    tensor::checkNet(e, s.points.size(), s.weights, s.countU() * s.countV());
    return e;
}

std::optional<NurbsSurface> bsplineSurface(int degreeU, int degreeV, std::vector<double> knotsU,
                                           std::vector<double> knotsV, std::vector<Point3> points) {
    NurbsSurface s{degreeU, degreeV, std::move(knotsU), std::move(knotsV), std::move(points), {}};
    if (!validate(s).ok()) return std::nullopt;
    return s;
}

std::optional<NurbsSurface> nurbsSurface(int degreeU, int degreeV, std::vector<double> knotsU,
                                         std::vector<double> knotsV, std::vector<Point3> points,
                                         std::vector<double> weights) {
    // An empty weight list would be read as a polynomial surface: here it is
    // the wrong count.
    if (weights.empty()) return std::nullopt;
    NurbsSurface s{degreeU, degreeV, std::move(knotsU), std::move(knotsV), std::move(points), std::move(weights)};
    if (!validate(s).ok()) return std::nullopt;
    return s;
}

NurbsSurface toNurbsSurface(const BezierPatch& patch) {
    assert(validate(patch).ok());
    return {patch.degreeU, patch.degreeV, bezierKnots(patch.degreeU), bezierKnots(patch.degreeV),
            patch.points,  patch.weights};
}

Point3 NurbsSurface::eval(double u, double v) const noexcept {
    const NurbsSurface& s = *this;
    assert(validate(s).ok());
    u = clampTo(domainU(), u);
    v = clampTo(domainV(), v);
    const std::size_t p = static_cast<std::size_t>(degreeU), q = static_cast<std::size_t>(degreeV), cols = countV();
    const Spans span = spansAt(s, u, v);
    // The NURBS Book, A3.5 (A4.3 on P^w): S = sum_k N_k(u) sum_l N_l(v) P_kl.
    const std::array<double, kMaxBSplineDegree + 1> Nu = basisFunctions(span.u, u, degreeU, spanOf(knotsU));
    const std::array<double, kMaxBSplineDegree + 1> Nv = basisFunctions(span.v, v, degreeV, spanOf(knotsV));
    Homogeneous sum(0.0);
    for (std::size_t k = 0; k <= p; ++k) {
        Homogeneous row(0.0);
        for (std::size_t l = 0; l <= q; ++l)
            row += Nv[l] * homogeneousPoint(s, (span.u - p + k) * cols + span.v - q + l);
        sum += Nu[k] * row;
    }
    return rational() ? Point3(sum) / sum.w : Point3(sum);
}

SurfacePartials partialDerivatives(const NurbsSurface& s, double u, double v, int order) {
    assert(validate(s).ok() && order >= 0);
    u = clampTo(s.domainU(), u);
    v = clampTo(s.domainV(), v);
    return tensor::project(homogeneousPartials(s, u, v, order), s.rational());
}

SurfaceNormal normalAt(const NurbsSurface& s, double u, double v) {
    u = clampTo(s.domainU(), u);
    v = clampTo(s.domainV(), v);
    return tensor::normalWith([&](int order) { return partialDerivatives(s, u, v, order); }, s.domainU(), s.domainV(),
                              u, v);
}

SurfaceCurvature curvatureAt(const NurbsSurface& s, double u, double v) {
    return curvatureFromPartials(partialDerivatives(s, u, v, 2));
}

std::optional<NurbsSurface> insertKnot(const NurbsSurface& s, SurfaceDirection direction, double t, int r) {
    assert(validate(s).ok());
    return mapLines(s, direction, [t, r](const auto& c) { return insertKnot(c, t, r); });
}

std::optional<NurbsSurface> elevateDegree(const NurbsSurface& s, SurfaceDirection direction, int t) {
    assert(validate(s).ok());
    return mapLines(s, direction, [t](const auto& c) { return elevateDegree(c, t); });
}

std::vector<NurbsSurface> decomposeToBezier(const NurbsSurface& s, SurfaceDirection direction) {
    assert(validate(s).ok());
    if (direction == SurfaceDirection::V) return stripsAlongV(s);
    std::vector<NurbsSurface> strips = stripsAlongV(transposed(s));
    for (NurbsSurface& strip : strips) strip = transposed(strip);
    return strips;
}

std::vector<BezierPatch> decomposeToBezierPatches(const NurbsSurface& s) {
    std::vector<BezierPatch> patches;
    for (const NurbsSurface& strip : decomposeToBezier(s, SurfaceDirection::U))
        for (NurbsSurface& piece : stripsAlongV(strip))
            patches.push_back({piece.degreeU, piece.degreeV, std::move(piece.points), std::move(piece.weights)});
    return patches;
}

}  // namespace swept
