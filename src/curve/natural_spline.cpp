#include "swept/curve/natural_spline.h"

#include <cmath>
#include <cstddef>

#include "swept/curve/hermite.h"

namespace swept {
namespace {

bool finitePivot(double d) { return d != 0.0 && std::isfinite(d); }

/// Thomas algorithm for one right-hand side of type T (double or Vec3);
/// false if a pivot is zero or not finite.
template <class T>
bool thomas(Span<const double> a, Span<const double> b, Span<const double> c, std::vector<T>& x) {
    const std::size_t n = b.size();
    std::vector<double> cp(n, 0.0);  // the eliminated super-diagonal c'_i
    // Forward elimination: row i becomes x_i + c'_i x_{i+1} = x'_i.
    double pivot = b[0];
    if (!finitePivot(pivot)) return false;
    cp[0] = n > 1 ? c[0] / pivot : 0.0;
    x[0] = x[0] / pivot;
    for (std::size_t i = 1; i < n; ++i) {
        pivot = b[i] - a[i] * cp[i - 1];
        if (!finitePivot(pivot)) return false;
        cp[i] = i + 1 < n ? c[i] / pivot : 0.0;
        x[i] = (x[i] - a[i] * x[i - 1]) / pivot;
    }
    // Back substitution.
    for (std::size_t i = n - 1; i-- > 0;) x[i] = x[i] - cp[i] * x[i + 1];
    return true;
}

/// Builds the pieces from points and solved tangents; closed appends the
/// return to the first point.
std::optional<PiecewiseCubic> piecesFrom(Span<const Point3> points, std::vector<Vec3> tangents, bool closed) {
    std::vector<Point3> p(points.begin(), points.end());
    if (closed) {
        p.push_back(p.front());
        tangents.push_back(tangents.front());
    }
    return hermiteSpline(p, tangents);
}

}  // namespace

std::optional<std::vector<Vec3>> solveTridiagonal(Span<const double> sub, Span<const double> diag,
                                                  Span<const double> super, Span<const Vec3> rhs) {
    const std::size_t n = diag.size();
    if (n == 0 || sub.size() != n || super.size() != n || rhs.size() != n) return std::nullopt;
    std::vector<Vec3> x(rhs.begin(), rhs.end());
    if (!thomas(sub, diag, super, x)) return std::nullopt;
    return x;
}

std::optional<std::vector<Vec3>> solveCyclicTridiagonal(Span<const double> sub, Span<const double> diag,
                                                        Span<const double> super, Span<const Vec3> rhs) {
    const std::size_t n = diag.size();
    if (n < 3 || sub.size() != n || super.size() != n || rhs.size() != n) return std::nullopt;
    // A = T + u v^T: the corners A[0][n-1] = beta, A[n-1][0] = alpha move
    // into u = (g, 0..0, alpha), v = (1, 0..0, beta/g), and T's first and
    // last diagonal entries absorb g and alpha·beta/g. g = -diag[0] keeps
    // T's first pivot away from zero (2 diag[0]).
    const double alpha = super[n - 1], beta = sub[0];
    const double g = -diag[0];
    if (!finitePivot(g)) return std::nullopt;
    std::vector<double> t(diag.begin(), diag.end());
    t[0] = diag[0] - g;
    t[n - 1] = diag[n - 1] - alpha * beta / g;
    const Span<const double> tDiag(t.data(), n);

    std::vector<Vec3> y(rhs.begin(), rhs.end());
    std::vector<double> z(n, 0.0);
    z[0] = g;
    z[n - 1] = alpha;
    if (!thomas(sub, tDiag, super, y) || !thomas(sub, tDiag, super, z)) return std::nullopt;

    const double denom = 1.0 + z[0] + (beta / g) * z[n - 1];
    if (!finitePivot(denom)) return std::nullopt;
    const Vec3 vy = y[0] + (beta / g) * y[n - 1];
    const Vec3 f = vy / denom;
    for (std::size_t i = 0; i < n; ++i) y[i] -= z[i] * f;
    return y;
}

std::optional<PiecewiseCubic> naturalCubicSpline(Span<const Point3> points) {
    const std::size_t n = points.size();
    if (n < 2) return std::nullopt;
    // Rows: 2 D_0 + D_1 = 3(P_1 - P_0); D_{i-1} + 4 D_i + D_{i+1} = 3(P_{i+1} - P_{i-1});
    // D_{n-2} + 2 D_{n-1} = 3(P_{n-1} - P_{n-2}).
    std::vector<double> sub(n, 1.0), diag(n, 4.0), super(n, 1.0);
    std::vector<Vec3> rhs(n);
    diag[0] = diag[n - 1] = 2.0;
    rhs[0] = 3.0 * (points[1] - points[0]);
    rhs[n - 1] = 3.0 * (points[n - 1] - points[n - 2]);
    for (std::size_t i = 1; i + 1 < n; ++i) rhs[i] = 3.0 * (points[i + 1] - points[i - 1]);
    auto d = solveTridiagonal(sub, diag, super, rhs);
    if (!d) return std::nullopt;
    return piecesFrom(points, std::move(*d), false);
}

std::optional<PiecewiseCubic> periodicCubicSpline(Span<const Point3> points) {
    const std::size_t n = points.size();
    if (n < 3) return std::nullopt;
    // Every row D_{i-1} + 4 D_i + D_{i+1} = 3(P_{i+1} - P_{i-1}), indices mod n.
    std::vector<double> sub(n, 1.0), diag(n, 4.0), super(n, 1.0);
    std::vector<Vec3> rhs(n);
    for (std::size_t i = 0; i < n; ++i) rhs[i] = 3.0 * (points[(i + 1) % n] - points[(i + n - 1) % n]);
    auto d = solveCyclicTridiagonal(sub, diag, super, rhs);
    if (!d) return std::nullopt;
    return piecesFrom(points, std::move(*d), true);
}

std::optional<PiecewiseCubic> clampedCubicSpline(Span<const Point3> points, const Vec3& startTangent,
                                                 const Vec3& endTangent) {
    const std::size_t n = points.size();
    if (n < 2) return std::nullopt;
    std::vector<Vec3> d(n);
    d[0] = startTangent;
    d[n - 1] = endTangent;
    if (n > 2) {
        // The n - 2 interior rows, with the known D_0 and D_{n-1} moved to the right.
        const std::size_t m = n - 2;
        std::vector<double> sub(m, 1.0), diag(m, 4.0), super(m, 1.0);
        std::vector<Vec3> rhs(m);
        for (std::size_t i = 1; i + 1 < n; ++i) rhs[i - 1] = 3.0 * (points[i + 1] - points[i - 1]);
        rhs[0] -= startTangent;
        rhs[m - 1] -= endTangent;
        const auto inner = solveTridiagonal(sub, diag, super, rhs);
        if (!inner) return std::nullopt;
        for (std::size_t i = 0; i < m; ++i) d[i + 1] = (*inner)[i];
    }
    return piecesFrom(points, std::move(d), false);
}

}  // namespace swept
