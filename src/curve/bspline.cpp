#include "swept/curve/bspline.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "spline_common.h"
#include "swept/curve/knot_vector.h"
#include "swept/math/binomial.h"

namespace swept {

using spline::exactClampedEnd;
using spline::knotsOf;

Interval BSpline::domain() const noexcept { return spline::domainOf(degree, knots); }

KnotCheck checkKnots(int degree, Span<const double> U, std::size_t pointCount) noexcept {
    if (degree < 1 || degree > kMaxBSplineDegree) return {BSplineError::BadDegree};
    const std::size_t p = static_cast<std::size_t>(degree);
    if (pointCount < p + 1) return {BSplineError::TooFewPoints};
    if (U.size() != pointCount + p + 1) return {BSplineError::WrongKnotCount};
    for (std::size_t i = 0; i < U.size(); ++i) {
        if (!std::isfinite(U[i]) || (i > 0 && U[i] < U[i - 1])) return {BSplineError::DecreasingKnots, i};
    }
    // Multiplicities and the domain use the tolerance relative to the range.
    const double tol = knotTolerance(U);
    std::size_t first = 0;
    for (std::size_t i = 1; i <= U.size(); ++i) {
        if (i < U.size() && U[i] - U[i - 1] <= tol) continue;
        if (i - first > p + 1) return {BSplineError::MultiplicityTooHigh, first, i - first};
        first = i;
    }
    // The domain [U_p, U_{m-p}] is empty unless U_p and U_{m-p} fall in
    // different runs, as knotRuns forms them: some consecutive pair inside
    // differs by more than tol. (Comparing U_{m-p} - U_p with tol instead
    // would let a chain of knots each within tol of the next pass as a
    // domain that every later step, merging the chain into one knot, sees
    // as empty: a size computed from it then wraps around.)
    for (std::size_t i = p; i + 1 + p < U.size(); ++i)
        if (U[i + 1] - U[i] > tol) return {};
    return {BSplineError::EmptyDomain};
}

BSplineError validateKnots(int degree, Span<const double> U, std::size_t pointCount) noexcept {
    return checkKnots(degree, U, pointCount).error;
}

BSplineError validate(const BSpline& c) noexcept {
    return validateKnots(c.degree, Span<const double>(c.knots.data(), c.knots.size()), c.points.size());
}

std::size_t findSpan(int p, Span<const double> U, std::size_t n, double u) noexcept {
    const std::size_t pp = static_cast<std::size_t>(p);
    // The last non-empty span ends at U[n+1]; u there belongs to it.
    if (u >= U[n + 1]) {
        std::size_t k = n;
        while (k > pp && U[k] == U[k + 1]) --k;
        return k;
    }
    if (u <= U[pp]) {
        std::size_t k = pp;
        while (k < n && U[k + 1] <= u) ++k;
        return k;
    }
    // Binary search for U[k] <= u < U[k+1].
    std::size_t lo = pp, hi = n + 1;
    while (hi - lo > 1) {
        const std::size_t mid = (lo + hi) / 2;
        if (u < U[mid])
            hi = mid;
        else
            lo = mid;
    }
    return lo;
}

namespace {

/// The NURBS Book, A2.3: the basis functions of every degree and the knot
/// differences in one triangular table, then the derivatives up to order d
/// as combinations of the degree p - k functions. `ders` is any table with
/// rows 0..d of p + 1 entries.
template <class Table>
void basisDerivativesInto(std::size_t span, double u, int p, int d, Span<const double> U, Table& ders) noexcept {
    constexpr int kMax = kMaxBSplineDegree + 1;
    double ndu[kMax][kMax];
    double left[kMax], right[kMax];
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = u - U[span + 1 - static_cast<std::size_t>(j)];
        right[j] = U[span + static_cast<std::size_t>(j)] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
            const double temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    for (int j = 0; j <= p; ++j) ders[0][static_cast<std::size_t>(j)] = ndu[j][p];
    const int nd = std::min(d, p);
    double a[2][kMax];
    for (int r = 0; r <= p; ++r) {
        // a[s2][j] are the coefficients of the k-th derivative of N_{r,p} in
        // terms of the degree p - k functions, built from those of k - 1.
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int k = 1; k <= nd; ++k) {
            double dk = 0.0;
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                dk = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                dk += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                dk += a[s2][k] * ndu[r][pk];
            }
            ders[static_cast<std::size_t>(k)][static_cast<std::size_t>(r)] = dk;
            std::swap(s1, s2);
        }
    }
    // Multiply by p (p - 1) ... (p - k + 1).
    double factor = p;
    for (int k = 1; k <= nd; ++k) {
        for (int j = 0; j <= p; ++j) ders[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] *= factor;
        factor *= (p - k);
    }
}

}  // namespace

BasisDerivatives basisFunctionDerivatives(std::size_t span, double u, int p, Span<const double> U) noexcept {
    BasisDerivatives out;
    basisDerivativesInto(span, u, p, 2, U, out.ders);
    return out;
}

Jet evalWithDerivatives(const BSpline& c, double u) noexcept {
    assert(validate(c) == BSplineError::None);
    u = spline::clampToDomain(c, u);
    const std::size_t span = spline::spanOf(c, u);
    const BasisDerivatives b = basisFunctionDerivatives(span, u, c.degree, knotsOf(c));
    Jet out;
    const std::size_t p = static_cast<std::size_t>(c.degree);
    for (std::size_t j = 0; j <= p; ++j) {
        const Point3& P = c.points[span - p + j];
        out.position += b.ders[0][j] * P;
        out.d1 += b.ders[1][j] * P;
        out.d2 += b.ders[2][j] * P;
    }
    out.position = exactClampedEnd(c, u, out.position);
    return out;
}

namespace {

/// The same curve with p + 1 equal knots at each end of its domain and
/// nothing outside it: the multiplicity of U[p] and U[m-p] is raised to p by
/// knot insertion, then the knots and control points that only act outside
/// the domain are dropped and the end knot is written p + 1 times.
BSpline clampToDomain(const BSpline& c) {
    const std::size_t p = static_cast<std::size_t>(c.degree);
    // Knots that count as one are made one, so that the runs found below
    // and the spans the pieces come from agree.
    BSpline out = c;
    out.knots = snapKnots(knotsOf(c));
    const Interval d = out.domain();
    const std::size_t sLo = knotMultiplicity(knotsOf(out), d.lo);
    if (sLo < p) out = *insertKnot(out, d.lo, static_cast<int>(p - sLo));
    const std::size_t sHi = knotMultiplicity(knotsOf(out), d.hi);
    if (sHi < p) out = *insertKnot(out, d.hi, static_cast<int>(p - sHi));
    const std::vector<KnotRun> runs = knotRuns(knotsOf(out));
    const double tol = knotTolerance(knotsOf(out));
    std::size_t lastLo = 0, firstHi = 0;
    for (const KnotRun& r : runs) {
        const std::size_t last = r.first + r.multiplicity - 1;
        if (withinRun(out.knots, r.first, last, d.lo, tol)) lastLo = last;
        if (withinRun(out.knots, r.first, last, d.hi, tol)) firstHi = r.first;
    }
    // The first span [lo, ..) is span lastLo, whose control points start at
    // lastLo - p; the last span is firstHi - 1, whose points end there.
    BSpline clamped;
    clamped.degree = c.degree;
    clamped.points.assign(out.points.begin() + static_cast<std::ptrdiff_t>(lastLo - p),
                          out.points.begin() + static_cast<std::ptrdiff_t>(firstHi));
    clamped.knots.assign(p + 1, d.lo);
    clamped.knots.insert(clamped.knots.end(), out.knots.begin() + static_cast<std::ptrdiff_t>(lastLo + 1),
                         out.knots.begin() + static_cast<std::ptrdiff_t>(firstHi));
    clamped.knots.insert(clamped.knots.end(), p + 1, d.hi);
    assert(clamped.knots.size() == clamped.points.size() + p + 1);
    return clamped;
}

/// Removes one copy of the knot U[r] (r the last index of its run of
/// multiplicity s) from a curve of degree q that is smooth enough there for
/// the removal to be exact (The NURBS Book, §5.4 and A5.8, without the
/// removability test). The insertion relations
///   P_i = a_i R_i + (1 - a_i) R_{i-1},  a_i = (u - U_i)/(U_{i+q+1} - U_i),
/// for i = r-q..r-s are solved for the new points R from both ends towards
/// the middle: from the left where a_i is near 1, from the right where it is
/// near 0, so no step divides by a small number.
void removeKnotOnce(int q, std::size_t r, std::size_t s, std::vector<double>& U, std::vector<Point3>& P) {
    const std::size_t first = r - static_cast<std::size_t>(q), last = r - s;
    const double u = U[r];
    auto alpha = [&](std::size_t i) { return (u - U[i]) / (U[i + static_cast<std::size_t>(q) + 1] - U[i]); };
    // R[i - first + 1] holds the new point R_i for i = first-1..last.
    std::vector<Point3> R(last - first + 2);
    R.front() = P[first - 1];
    R.back() = P[last + 1];
    std::size_t i = first, j = last;
    while (j > i) {
        const double ai = alpha(i), aj = alpha(j);
        const Point3 left = (P[i] - (1.0 - ai) * R[i - first]) / ai;
        const Point3 right = (P[j] - aj * R[j - first + 1]) / (1.0 - aj);
        if (j - 1 == i) {
            R[i - first + 1] = 0.5 * (left + right);  // both sides reach the middle point
        } else {
            R[i - first + 1] = left;
            R[j - first] = right;
        }
        ++i;
        --j;
    }
    std::vector<Point3> out(P.begin(), P.begin() + static_cast<std::ptrdiff_t>(first));
    out.insert(out.end(), R.begin() + 1, R.end() - 1);
    out.insert(out.end(), P.begin() + static_cast<std::ptrdiff_t>(last + 1), P.end());
    P = std::move(out);
    U.erase(U.begin() + static_cast<std::ptrdiff_t>(r));
}

}  // namespace

std::array<double, kMaxBSplineDegree + 1> basisFunctions(std::size_t span, double u, int p,
                                                         Span<const double> U) noexcept {
    // The NURBS Book, A2.2: raise the degree from 0 to p, keeping the non-zero
    // functions of each degree; left[j] = u - U[span+1-j], right[j] = U[span+j] - u.
    std::array<double, kMaxBSplineDegree + 1> N{};
    std::array<double, kMaxBSplineDegree + 1> left{}, right{};
    N[0] = 1.0;
    for (std::size_t j = 1; j <= static_cast<std::size_t>(p); ++j) {
        left[j] = u - U[span + 1 - j];
        right[j] = U[span + j] - u;
        double saved = 0.0;
        for (std::size_t r = 0; r < j; ++r) {
            const double temp = N[r] / (right[r + 1] + left[j - r]);
            N[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        N[j] = saved;
    }
    return N;
}

BasisDerivativeTable basisFunctionDerivatives(std::size_t span, double u, int p, int d, Span<const double> U) noexcept {
    assert(d >= 0 && d <= kMaxBSplineDegree);
    BasisDerivativeTable out;
    basisDerivativesInto(span, u, p, d, U, out.ders);
    return out;
}

Point3 evalDeBoor(const BSpline& c, double u) noexcept {
    assert(validate(c) == BSplineError::None);
    u = spline::clampToDomain(c, u);
    const std::size_t p = static_cast<std::size_t>(c.degree);
    const std::vector<double>& U = c.knots;
    const std::size_t k = spline::spanOf(c, u);
    std::array<Point3, kMaxBSplineDegree + 1> d;
    for (std::size_t j = 0; j <= p; ++j) d[j] = c.points[k - p + j];
    for (std::size_t r = 1; r <= p; ++r)
        for (std::size_t j = p; j >= r; --j) {
            const double a = (u - U[k - p + j]) / (U[k + 1 + j - r] - U[k - p + j]);
            d[j] = (1.0 - a) * d[j - 1] + a * d[j];
        }
    return d[p];
}

std::vector<Vec3> derivativesAt(const BSpline& c, double u, int d) {
    assert(validate(c) == BSplineError::None && d >= 0);
    u = spline::clampToDomain(c, u);
    const std::size_t p = static_cast<std::size_t>(c.degree);
    const std::size_t span = spline::spanOf(c, u);
    const int nd = std::min(d, c.degree);
    const BasisDerivativeTable b = basisFunctionDerivatives(span, u, c.degree, nd, knotsOf(c));
    std::vector<Vec3> ck(static_cast<std::size_t>(d) + 1, Vec3(0.0));
    for (std::size_t k = 0; k <= static_cast<std::size_t>(nd); ++k)
        for (std::size_t j = 0; j <= p; ++j) ck[k] += b.ders[k][j] * c.points[span - p + j];
    ck[0] = exactClampedEnd(c, u, ck[0]);
    return ck;
}

std::optional<BSpline> insertKnot(const BSpline& c, double u, int r) {
    assert(validate(c) == BSplineError::None);
    if (r < 0) return std::nullopt;
    const std::size_t p = static_cast<std::size_t>(c.degree);
    const std::vector<double>& U = c.knots;
    const double tol = knotTolerance(knotsOf(c));
    const Interval dom = c.domain();
    if (!(u >= dom.lo - tol && u <= dom.hi + tol)) return std::nullopt;
    // The span k with U[k] <= u < U[k+1] and the multiplicity s of u; a u
    // within the tolerance of a knot becomes that knot.
    std::size_t s = 0, k = 0;
    for (const KnotRun& run : knotRuns(knotsOf(c))) {
        const std::size_t last = run.first + run.multiplicity - 1;
        if (withinRun(U, run.first, last, u, tol)) {
            u = run.value;
            s = run.multiplicity;
            k = last;
        }
    }
    if (s == 0) k = static_cast<std::size_t>(std::upper_bound(U.begin(), U.end(), u) - U.begin()) - 1;
    const std::size_t rr = static_cast<std::size_t>(r);
    if (s + rr > p) return std::nullopt;
    if (r == 0) return c;

    // The NURBS Book, A5.1: the new knots, the unchanged points on both
    // sides, then r rounds of affine combinations of the p - s + 1 points
    // P[k-p..k-s] that the new knot affects.
    BSpline out;
    out.degree = c.degree;
    out.knots.reserve(U.size() + rr);
    out.knots.insert(out.knots.end(), U.begin(), U.begin() + static_cast<std::ptrdiff_t>(k + 1));
    out.knots.insert(out.knots.end(), rr, u);
    out.knots.insert(out.knots.end(), U.begin() + static_cast<std::ptrdiff_t>(k + 1), U.end());
    const std::vector<Point3>& P = c.points;
    std::vector<Point3>& Q = out.points;
    Q.resize(P.size() + rr);
    for (std::size_t i = 0; i + p <= k; ++i) Q[i] = P[i];
    for (std::size_t i = k - s; i < P.size(); ++i) Q[i + rr] = P[i];
    std::vector<Point3> R(P.begin() + static_cast<std::ptrdiff_t>(k - p),
                          P.begin() + static_cast<std::ptrdiff_t>(k - s + 1));
    std::size_t L = k - p;
    for (std::size_t j = 1; j <= rr; ++j) {
        L = k - p + j;
        for (std::size_t i = 0; i + j + s <= p; ++i) {
            const double a = (u - U[L + i]) / (U[i + k + 1] - U[L + i]);
            R[i] = a * R[i + 1] + (1.0 - a) * R[i];
        }
        Q[L] = R[0];
        Q[k + rr - j - s] = R[p - j - s];
    }
    for (std::size_t i = L + 1; i + s < k; ++i) Q[i] = R[i - L];
    return out;
}

std::vector<std::vector<Point3>> decomposeToBezier(const BSpline& curve) {
    assert(validate(curve) == BSplineError::None);
    const BSpline c = clampToDomain(curve);
    const int p = c.degree;
    const std::size_t pp = static_cast<std::size_t>(p);
    const std::vector<double>& U = c.knots;
    const std::vector<Point3>& P = c.points;
    const std::vector<KnotRun> runs = knotRuns(knotsOf(c));
    // The NURBS Book, A5.6: walk the runs of equal knots; at the end b of each
    // span, insert U[b] until its multiplicity is p. Each insertion finishes
    // one point of this piece and leaves one point of the next.
    std::vector<std::vector<Point3>> pieces;
    std::vector<Point3> piece(P.begin(), P.begin() + static_cast<std::ptrdiff_t>(pp + 1));
    std::size_t a = pp;  // last index of the run at the start of the piece
    double ua = U[a];
    std::array<double, kMaxBSplineDegree + 1> alphas{};
    for (std::size_t ri = 1; ri < runs.size(); ++ri) {
        const KnotRun& run = runs[ri];
        if (ri + 1 == runs.size()) {
            pieces.push_back(piece);  // the end of the domain, already p + 1 times
            break;
        }
        const std::size_t mult = run.multiplicity, b = run.first + mult - 1;
        const double ub = run.value;
        std::vector<Point3> next(pp + 1);
        if (mult < pp) {
            const std::size_t r = pp - mult;
            for (std::size_t j = pp; j > mult; --j) alphas[j - mult - 1] = (ub - ua) / (U[a + j] - ua);
            for (std::size_t j = 1; j <= r; ++j) {
                const std::size_t s = mult + j;
                for (std::size_t k = pp; k >= s; --k)
                    piece[k] = alphas[k - s] * piece[k] + (1.0 - alphas[k - s]) * piece[k - 1];
                next[r - j] = piece[pp];
            }
        }
        pieces.push_back(piece);
        // The next piece: the points left by the insertions, then the
        // control points of the next span.
        const std::size_t r = mult < pp ? pp - mult : 0;
        for (std::size_t k = r; k <= pp; ++k) next[k] = P[b - pp + k];
        piece = std::move(next);
        a = b;
        ua = ub;
    }
    return pieces;
}

std::optional<BSpline> elevateDegree(const BSpline& curve, int t) {
    assert(validate(curve) == BSplineError::None);
    if (t < 0 || curve.degree + t > kMaxBSplineDegree) return std::nullopt;
    if (t == 0) return curve;
    const int p = curve.degree, q = p + t;
    const std::size_t qq = static_cast<std::size_t>(q);

    // Bézier pieces and the multiplicities of the interior breakpoints.
    const BSpline clamped = clampToDomain(curve);
    const std::vector<std::vector<Point3>> pieces = decomposeToBezier(clamped);
    const std::vector<KnotRun> runs = knotRuns(knotsOf(clamped));
    assert(runs.size() == pieces.size() + 1);

    // Elevate each piece (The NURBS Book, eq. 5.36) and chain them into the
    // C0 B-spline of degree q with every interior knot q times; where the
    // curve jumps (an interior knot p + 1 times) it stays q + 1 times and the
    // pieces keep both end points.
    const std::size_t breakMultiplicity = static_cast<std::size_t>(p) + 1;
    BSpline out;
    out.degree = q;
    out.knots.assign(qq + 1, runs.front().value);
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        const std::vector<Point3>& b = pieces[k];
        const bool shareStart = k > 0 && runs[k].multiplicity < breakMultiplicity;
        for (int i = shareStart ? 1 : 0; i <= q; ++i) {
            Point3 e(0.0);
            for (int j = std::max(0, i - t); j <= std::min(p, i); ++j)
                e += binomial(p, j) * binomial(t, i - j) / binomial(q, i) * b[static_cast<std::size_t>(j)];
            out.points.push_back(e);
        }
        const bool endsJoint = k + 1 < pieces.size() && runs[k + 1].multiplicity < breakMultiplicity;
        out.knots.insert(out.knots.end(), endsJoint ? qq : qq + 1, runs[k + 1].value);
    }

    // Remove each interior knot until its multiplicity is s + t: the curve
    // is C^{p-s} there, which allows exactly p - s removals.
    std::size_t start = qq + 1;  // index of the first copy of the current knot
    for (std::size_t k = 1; k + 1 < runs.size(); ++k) {
        const std::size_t keep = runs[k].multiplicity + static_cast<std::size_t>(t);
        for (std::size_t mult = qq; mult > keep; --mult)
            removeKnotOnce(q, start + mult - 1, mult, out.knots, out.points);
        start += keep;
    }
    assert(validate(out) == BSplineError::None);
    return out;
}

std::optional<BSpline> periodicBSpline(Span<const Point3> points, int p) {
    if (points.size() < 2 || p < 1 || p > kMaxBSplineDegree) return std::nullopt;
    const std::size_t k = points.size(), pp = static_cast<std::size_t>(p);
    BSpline c;
    c.degree = p;
    for (std::size_t i = 0; i < k + pp; ++i) c.points.push_back(points[i % k]);
    c.knots = uniformKnots(k + pp, p);
    return c;
}

Point3 BSpline::eval(double u) const noexcept {
    const BSpline& c = *this;
    assert(validate(c) == BSplineError::None);
    u = spline::clampToDomain(c, u);
    const std::size_t p = static_cast<std::size_t>(c.degree);
    const std::size_t span = spline::spanOf(c, u);
    const std::array<double, kMaxBSplineDegree + 1> N = basisFunctions(span, u, c.degree, knotsOf(c));
    Point3 x(0.0);
    for (std::size_t j = 0; j <= p; ++j) x += N[j] * c.points[span - p + j];
    return exactClampedEnd(c, u, x);
}

Vec3 BSpline::derivative(double u) const noexcept { return evalWithDerivatives(*this, u).d1; }

Vec3 BSpline::secondDerivative(double u) const noexcept { return evalWithDerivatives(*this, u).d2; }

}  // namespace swept
