#include "swept/curve/interpolate.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace swept {

namespace {

/// Whether every number is finite.
bool allFinite(Span<const double> x) noexcept {
    return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

/// Whether t_0 < t_1 < ... strictly, all finite, at least two of them.
bool strictlyIncreasing(Span<const double> t) noexcept {
    if (t.size() < 2 || !allFinite(t)) return false;
    for (std::size_t k = 1; k < t.size(); ++k)
        if (!(t[k] > t[k - 1])) return false;
    return true;
}

/// A pivot at or below this (the basis functions are at most 1) is taken
/// for a singular system.
constexpr double kTinyPivot = 1e-14;

/// A square matrix of order n with kl sub- and ku super-diagonals, row by
/// row: a(i, c) for i - kl <= c <= i + ku.
struct BandMatrix {
    std::size_t n = 0, kl = 0, ku = 0;
    std::vector<double> entries;

    BandMatrix(std::size_t order, std::size_t lower, std::size_t upper)
        : n(order), kl(lower), ku(upper), entries(order * (lower + upper + 1), 0.0) {}
    double& operator()(std::size_t i, std::size_t c) noexcept { return entries[i * (kl + ku + 1) + (c + kl - i)]; }
};

/// Solves A X = B in place (B: n rows of `dim` numbers, X replaces it) by
/// Gaussian elimination without pivoting, which keeps the band; false if a
/// pivot is not safely away from 0.
bool solveBanded(BandMatrix& a, std::vector<double>& b, std::size_t dim) {
    const std::size_t n = a.n;
    for (std::size_t j = 0; j < n; ++j) {
        const double pivot = a(j, j);
        if (!(std::abs(pivot) > kTinyPivot)) return false;
        for (std::size_t i = j + 1; i < n && i <= j + a.kl; ++i) {
            const double f = a(i, j) / pivot;
            if (f == 0.0) continue;
            for (std::size_t c = j; c < n && c <= j + a.ku; ++c) a(i, c) -= f * a(j, c);
            for (std::size_t d = 0; d < dim; ++d) b[i * dim + d] -= f * b[j * dim + d];
        }
    }
    for (std::size_t j = n; j-- > 0;) {
        for (std::size_t c = j + 1; c < n && c <= j + a.ku; ++c)
            for (std::size_t d = 0; d < dim; ++d) b[j * dim + d] -= a(j, c) * b[c * dim + d];
        for (std::size_t d = 0; d < dim; ++d) b[j * dim + d] /= a(j, j);
    }
    return allFinite(Span<const double>(b.data(), b.size()));
}

/// Solves A X = B in place for a dense n × n matrix (row by row) by Gaussian
/// elimination with partial pivoting; false if a pivot is too small.
bool solveDense(std::vector<double>& a, std::size_t n, std::vector<double>& b, std::size_t dim) {
    for (std::size_t j = 0; j < n; ++j) {
        std::size_t best = j;
        for (std::size_t i = j + 1; i < n; ++i)
            if (std::abs(a[i * n + j]) > std::abs(a[best * n + j])) best = i;
        if (!(std::abs(a[best * n + j]) > kTinyPivot)) return false;
        if (best != j) {
            for (std::size_t c = 0; c < n; ++c) std::swap(a[j * n + c], a[best * n + c]);
            for (std::size_t d = 0; d < dim; ++d) std::swap(b[j * dim + d], b[best * dim + d]);
        }
        for (std::size_t i = j + 1; i < n; ++i) {
            const double f = a[i * n + j] / a[j * n + j];
            if (f == 0.0) continue;
            for (std::size_t c = j; c < n; ++c) a[i * n + c] -= f * a[j * n + c];
            for (std::size_t d = 0; d < dim; ++d) b[i * dim + d] -= f * b[j * dim + d];
        }
    }
    for (std::size_t j = n; j-- > 0;) {
        for (std::size_t c = j + 1; c < n; ++c)
            for (std::size_t d = 0; d < dim; ++d) b[j * dim + d] -= a[j * n + c] * b[c * dim + d];
        for (std::size_t d = 0; d < dim; ++d) b[j * dim + d] /= a[j * n + j];
    }
    return allFinite(Span<const double>(b.data(), b.size()));
}

/// The flat coordinates of points.
std::vector<double> flatten(Span<const Point3> points) {
    std::vector<double> values;
    values.reserve(3 * points.size());
    for (const Point3& q : points) values.insert(values.end(), {q.x, q.y, q.z});
    return values;
}

/// The B-spline of 3-dimensional SplineValues.
BSpline toBSpline(const SplineValues& s) {
    BSpline c;
    c.degree = s.degree;
    c.knots = s.knots;
    for (std::size_t i = 0; i < s.count(); ++i)
        c.points.push_back(Point3(s.controls[3 * i], s.controls[3 * i + 1], s.controls[3 * i + 2]));
    return c;
}

/// One entry of the cyclic collocation matrix: row, column, value.
struct Entry {
    std::size_t row, column;
    double value;
};

}  // namespace

std::optional<std::vector<double>> parametersFromDistances(Span<const double> distances,
                                                           Parametrization parametrization) {
    if (distances.empty()) return std::nullopt;
    std::vector<double> steps;
    steps.reserve(distances.size());
    for (const double d : distances) {
        if (!std::isfinite(d) || d < 0.0) return std::nullopt;
        const double s = parametrization == Parametrization::Uniform       ? 1.0
                         : parametrization == Parametrization::ChordLength ? d
                                                                           : std::sqrt(d);
        if (!(s > 0.0)) return std::nullopt;
        steps.push_back(s);
    }
    double total = 0.0;
    for (const double s : steps) total += s;
    if (!std::isfinite(total)) return std::nullopt;
    std::vector<double> t{0.0};
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
        sum += steps[k];
        t.push_back(sum / total);
    }
    t.push_back(1.0);
    if (!strictlyIncreasing(Span<const double>(t.data(), t.size()))) return std::nullopt;
    return t;
}

std::optional<std::vector<double>> interpolationParameters(Span<const Point3> points, Parametrization parametrization) {
    if (points.size() < 2) return std::nullopt;
    std::vector<double> d;
    for (std::size_t k = 1; k < points.size(); ++k) d.push_back(glm::length(points[k] - points[k - 1]));
    for (const Point3& q : points)
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return std::nullopt;
    return parametersFromDistances(Span<const double>(d.data(), d.size()), parametrization);
}

std::optional<std::vector<double>> closedInterpolationParameters(Span<const Point3> points,
                                                                 Parametrization parametrization) {
    if (points.size() < 2) return std::nullopt;
    std::vector<double> d;
    for (std::size_t k = 1; k <= points.size(); ++k)
        d.push_back(glm::length(points[k % points.size()] - points[k - 1]));
    for (const Point3& q : points)
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return std::nullopt;
    return parametersFromDistances(Span<const double>(d.data(), d.size()), parametrization);
}

std::vector<double> averagedKnots(Span<const double> t, int p) {
    if (p < 1 || t.size() < static_cast<std::size_t>(p) + 1) return {};
    const std::size_t n = t.size() - 1, q = static_cast<std::size_t>(p);
    std::vector<double> U(q + 1, t[0]);
    for (std::size_t j = 1; j + q <= n; ++j) {
        double sum = 0.0;
        for (std::size_t i = j; i < j + q; ++i) sum += t[i];
        U.push_back(sum / static_cast<double>(p));
    }
    U.insert(U.end(), q + 1, t[n]);
    return U;
}

std::vector<double> periodicKnots(Span<const double> t, int p) {
    if (p < 1 || t.size() < static_cast<std::size_t>(p) + 2 || !strictlyIncreasing(t)) return {};
    const long n = static_cast<long>(t.size()) - 1;
    const double period = t[static_cast<std::size_t>(n)] - t[0];
    // The periodic extension t_{k + jn} = t_k + jT; t_n itself as given.
    const auto at = [&](long k) {
        if (k == n) return t[static_cast<std::size_t>(n)];
        const long wraps = k >= 0 ? k / n : -((-k + n - 1) / n);
        return t[static_cast<std::size_t>(k - wraps * n)] + static_cast<double>(wraps) * period;
    };
    std::vector<double> U;
    for (long k = -p; k <= n + p; ++k) U.push_back(p % 2 == 1 ? at(k) : 0.5 * (at(k - 1) + at(k)));
    return U;
}

std::optional<SplineValues> interpolateValues(Span<const double> values, std::size_t dimension, Span<const double> t,
                                              Span<const double> U, int p) {
    if (dimension == 0 || t.size() < 2 || values.size() != t.size() * dimension) return std::nullopt;
    const std::size_t n = t.size() - 1;
    if (p < 1 || p > kMaxBSplineDegree || static_cast<std::size_t>(p) > n) return std::nullopt;
    if (!strictlyIncreasing(t) || !allFinite(values)) return std::nullopt;
    const std::size_t q = static_cast<std::size_t>(p);
    if (validateKnots(p, U, n + 1) != BSplineError::None) return std::nullopt;
    for (std::size_t i = 0; i <= q; ++i)
        if (U[i] != t[0] || U[U.size() - 1 - i] != t[n]) return std::nullopt;

    // The collocation rows N_{span-p..span}(t_k), and the band they span.
    std::vector<std::size_t> spans(n + 1);
    std::vector<std::array<double, kMaxBSplineDegree + 1>> rows(n + 1);
    std::size_t kl = 0, ku = 0;
    for (std::size_t k = 0; k <= n; ++k) {
        spans[k] = findSpan(p, U, n, t[k]);
        rows[k] = basisFunctions(spans[k], t[k], p, U);
        const std::size_t first = spans[k] - q;
        if (k > first) kl = std::max(kl, k - first);
        if (spans[k] > k) ku = std::max(ku, spans[k] - k);
    }
    BandMatrix a(n + 1, kl, ku);
    for (std::size_t k = 0; k <= n; ++k)
        for (std::size_t j = 0; j <= q; ++j) {
            const std::size_t c = spans[k] - q + j;
            if (c + kl >= k && c <= k + ku) a(k, c) += rows[k][j];
        }
    std::vector<double> x(values.begin(), values.end());
    if (!solveBanded(a, x, dimension)) return std::nullopt;
    // The clamped ends interpolate exactly: the first and last rows are e_0, e_n.
    std::copy(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(dimension), x.begin());
    std::copy(values.end() - static_cast<std::ptrdiff_t>(dimension), values.end(),
              x.end() - static_cast<std::ptrdiff_t>(dimension));
    return SplineValues{p, std::vector<double>(U.begin(), U.end()), dimension, std::move(x)};
}

std::optional<SplineValues> interpolateClosedValues(Span<const double> values, std::size_t dimension,
                                                    Span<const double> t, int p) {
    if (dimension == 0 || t.size() < 3 || values.size() != (t.size() - 1) * dimension) return std::nullopt;
    const std::size_t n = t.size() - 1;
    if (p < 1 || p > kMaxBSplineDegree || static_cast<std::size_t>(p) >= n) return std::nullopt;
    if (!strictlyIncreasing(t) || !allFinite(values)) return std::nullopt;
    const std::vector<double> U = periodicKnots(t, p);
    if (U.empty()) return std::nullopt;
    const std::size_t q = static_cast<std::size_t>(p), count = n + q;
    if (validateKnots(p, U, count) != BSplineError::None) return std::nullopt;

    // Control point i of the wrapped polygon is X_{(i - shift) mod n}: the
    // unknown X_k belongs to the basis function centred on t_k, so row k has
    // its entries within a cyclic distance half = floor(p/2) of column k.
    const std::size_t shift = q / 2, half = q / 2;
    const auto unknownOf = [&](std::size_t i) { return (i + n - shift % n) % n; };
    std::vector<Entry> entries;
    bool banded = true;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t span = findSpan(p, U, count - 1, t[k]);
        const auto N = basisFunctions(span, t[k], p, U);
        for (std::size_t j = 0; j <= q; ++j) {
            if (N[j] == 0.0) continue;
            const std::size_t c = unknownOf(span - q + j);
            const std::size_t distance = std::min((c + n - k) % n, (k + n - c) % n);
            if (distance > half) banded = false;
            entries.push_back({k, c, N[j]});
        }
    }
    std::vector<double> x(values.begin(), values.end());
    if (!banded || n < 3 * half + 3) {
        std::vector<double> a(n * n, 0.0);
        for (const Entry& e : entries) a[e.row * n + e.column] += e.value;
        if (!solveDense(a, n, x, dimension)) return std::nullopt;
    } else {
        // [A11 A12; A21 A22] with A11 the banded leading m = n - half rows and
        // columns: A11 [Z Y] = [B1 A12], S = A22 - A21 Y, S X2 = B2 - A21 Z,
        // X1 = Z - Y X2.
        const std::size_t m = n - half, wide = dimension + half;
        BandMatrix a11(m, half, half);
        std::vector<double> right(m * wide, 0.0), a21(half * m, 0.0), s(half * half, 0.0);
        for (std::size_t k = 0; k < m; ++k)
            for (std::size_t d = 0; d < dimension; ++d) right[k * wide + d] = values[k * dimension + d];
        for (const Entry& e : entries) {
            if (e.row < m && e.column < m)
                a11(e.row, e.column) += e.value;
            else if (e.row < m)
                right[e.row * wide + dimension + (e.column - m)] += e.value;
            else if (e.column < m)
                a21[(e.row - m) * m + e.column] += e.value;
            else
                s[(e.row - m) * half + (e.column - m)] += e.value;
        }
        if (!solveBanded(a11, right, wide)) return std::nullopt;
        std::vector<double> x2(half * dimension);
        for (std::size_t r = 0; r < half; ++r) {
            for (std::size_t d = 0; d < dimension; ++d) x2[r * dimension + d] = values[(m + r) * dimension + d];
            for (std::size_t k = 0; k < m; ++k) {
                const double f = a21[r * m + k];
                if (f == 0.0) continue;
                for (std::size_t d = 0; d < dimension; ++d) x2[r * dimension + d] -= f * right[k * wide + d];
                for (std::size_t c = 0; c < half; ++c) s[r * half + c] -= f * right[k * wide + dimension + c];
            }
        }
        if (!solveDense(s, half, x2, dimension)) return std::nullopt;
        for (std::size_t k = 0; k < m; ++k)
            for (std::size_t d = 0; d < dimension; ++d) {
                double v = right[k * wide + d];
                for (std::size_t c = 0; c < half; ++c) v -= right[k * wide + dimension + c] * x2[c * dimension + d];
                x[k * dimension + d] = v;
            }
        std::copy(x2.begin(), x2.end(), x.begin() + static_cast<std::ptrdiff_t>(m * dimension));
        if (!allFinite(Span<const double>(x.data(), x.size()))) return std::nullopt;
    }
    SplineValues out{p, U, dimension, {}};
    out.controls.reserve(count * dimension);
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t k = unknownOf(i);
        out.controls.insert(out.controls.end(), x.begin() + static_cast<std::ptrdiff_t>(k * dimension),
                            x.begin() + static_cast<std::ptrdiff_t>((k + 1) * dimension));
    }
    return out;
}

std::optional<BSpline> interpolateBSpline(Span<const Point3> points, Span<const double> parameters, int p) {
    if (p < 1 || points.size() < static_cast<std::size_t>(p) + 1 || parameters.size() != points.size())
        return std::nullopt;
    const std::vector<double> U = averagedKnots(parameters, p);
    const std::vector<double> values = flatten(points);
    const std::optional<SplineValues> s = interpolateValues(Span<const double>(values.data(), values.size()), 3,
                                                            parameters, Span<const double>(U.data(), U.size()), p);
    if (!s) return std::nullopt;
    return toBSpline(*s);
}

std::optional<BSpline> interpolateBSpline(Span<const Point3> points, int p, Parametrization parametrization) {
    const std::optional<std::vector<double>> t = interpolationParameters(points, parametrization);
    if (!t) return std::nullopt;
    return interpolateBSpline(points, Span<const double>(t->data(), t->size()), p);
}

std::optional<BSpline> interpolateClosedBSpline(Span<const Point3> points, Span<const double> parameters, int p) {
    if (p < 1 || points.size() < 2 || points.size() < static_cast<std::size_t>(p) + 1 ||
        parameters.size() != points.size() + 1)
        return std::nullopt;
    const std::vector<double> values = flatten(points);
    const std::optional<SplineValues> s =
        interpolateClosedValues(Span<const double>(values.data(), values.size()), 3, parameters, p);
    if (!s) return std::nullopt;
    return toBSpline(*s);
}

std::optional<BSpline> interpolateClosedBSpline(Span<const Point3> points, int p, Parametrization parametrization) {
    const std::optional<std::vector<double>> t = closedInterpolationParameters(points, parametrization);
    if (!t) return std::nullopt;
    return interpolateClosedBSpline(points, Span<const double>(t->data(), t->size()), p);
}

}  // namespace swept
