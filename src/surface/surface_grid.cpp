#include "swept/surface/surface_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>

#include "swept/curve/bspline.h"
#include "swept/curve/curve.h"

namespace swept {

namespace {

/// The basis functions of one direction at its parameters: parameter t_i
/// lies in the span whose first non-zero basis function is N_{first[i]},
/// and value[k·count + i], slope[k·count + i] are N_{first[i]+k}(t_i) and
/// its derivative, k = 0..p (laid out by k, so that the sums over the
/// parameters of one span run along contiguous memory).
struct BasisTable {
    std::size_t count = 0;
    std::vector<std::size_t> first;
    std::vector<double> value;
    std::vector<double> slope;
};

BasisTable basisTable(int p, Span<const double> knots, std::size_t points, const Interval& domain,
                      Span<const double> t) {
    BasisTable b;
    const std::size_t n = t.size(), width = static_cast<std::size_t>(p) + 1;
    b.count = n;
    b.first.resize(n);
    b.value.resize(width * n);
    b.slope.resize(width * n);
    for (std::size_t i = 0; i < n; ++i) {
        const double x = clampTo(domain, t[i]);
        const std::size_t span = findSpan(p, knots, points - 1, x);
        const BasisDerivativeTable d = basisFunctionDerivatives(span, x, p, 1, knots);
        b.first[i] = span - static_cast<std::size_t>(p);
        for (std::size_t k = 0; k < width; ++k) {
            b.value[k * n + i] = d.ders[0][k];
            b.slope[k * n + i] = d.ders[1][k];
        }
    }
    return b;
}

/// A control net, as the sums read it: rows along u of `cols` points, their
/// weights (empty when polynomial).
struct NetView {
    const Point3* points = nullptr;
    const double* weights = nullptr;  // null when polynomial
    std::size_t cols = 0;
};

/// Scratch arrays of one row of the grid, one array per coordinate (structure
/// of arrays, so that the loops over j vectorise).
struct RowScratch {
    // R_l, R'_l of the row (homogeneous, per control column l).
    std::vector<double> rx, ry, rz, rw, ux, uy, uz, uw;
    // A, A_u, A_v per grid column j.
    std::vector<double> ax, ay, az, aw, aux, auy, auz, auw, avx, avy, avz, avw;
    std::vector<std::uint8_t> nearlyZero;

    void resize(std::size_t cols, std::size_t m) {
        for (std::vector<double>* r : {&rx, &ry, &rz, &rw, &ux, &uy, &uz, &uw}) r->assign(cols, 0.0);
        for (std::vector<double>* a : {&ax, &ay, &az, &aw, &aux, &auy, &auz, &auw, &avx, &avy, &avz, &avw})
            a->assign(m, 0.0);
        nearlyZero.assign(m, 0);
    }
};

/// |S_u × S_v|² at or below this times max(|S_u|², |S_v|²)² sends a point to
/// normalAt: (1e-6)², a hundred times normalAt's own kNormalTolerance, so
/// every point where normalAt takes a limit is among them, and everywhere
/// else both normalise the same cross product.
constexpr double kPointwiseNormal2 = 1e-12;

/// The grid of a net with the two basis tables; `pointwiseNormal(u, v)` is
/// normalAt of the surface.
template <bool Rational, class PointwiseNormal>
void evalNetGrid(const NetView& net, int p, int q, const BasisTable& bu, const BasisTable& bv, Span<const double> u,
                 Span<const double> v, const PointwiseNormal& pointwiseNormal, SurfaceGrid& out) {
    const std::size_t N = bu.count, M = bv.count, cols = net.cols;
    const std::size_t pw = static_cast<std::size_t>(p) + 1, qw = static_cast<std::size_t>(q) + 1;
    RowScratch s;
    s.resize(cols, M);
    out.pointwiseNormals = 0;
    for (std::size_t i = 0; i < N; ++i) {
        // R_l = sum_k N_k(u_i) P^w_kl and R'_l likewise, for every column l.
        std::fill(s.rx.begin(), s.rx.end(), 0.0);
        for (std::vector<double>* r : {&s.ry, &s.rz, &s.rw, &s.ux, &s.uy, &s.uz, &s.uw})
            std::fill(r->begin(), r->end(), 0.0);
        for (std::size_t k = 0; k < pw; ++k) {
            const double a = bu.value[k * N + i], b = bu.slope[k * N + i];
            const std::size_t row = (bu.first[i] + k) * cols;
            for (std::size_t l = 0; l < cols; ++l) {
                const Point3& P = net.points[row + l];
                const double w = Rational ? net.weights[row + l] : 1.0;
                s.rx[l] += a * (w * P.x), s.ry[l] += a * (w * P.y), s.rz[l] += a * (w * P.z);
                s.ux[l] += b * (w * P.x), s.uy[l] += b * (w * P.y), s.uz[l] += b * (w * P.z);
                if (Rational) s.rw[l] += a * w, s.uw[l] += b * w;
            }
        }

        // A, A_u, A_v at every v_j, a run of parameters of one span at a time.
        for (std::size_t j0 = 0; j0 < M;) {
            const std::size_t f = bv.first[j0];
            std::size_t j1 = j0 + 1;
            while (j1 < M && bv.first[j1] == f) ++j1;
            for (std::size_t l = 0; l < qw; ++l) {
                const double* a = bv.value.data() + l * M;
                const double* b = bv.slope.data() + l * M;
                const std::size_t c = f + l;
                const double rx = s.rx[c], ry = s.ry[c], rz = s.rz[c], rw = s.rw[c];
                const double ux = s.ux[c], uy = s.uy[c], uz = s.uz[c], uw = s.uw[c];
                const bool start = l == 0;
                for (std::size_t j = j0; j < j1; ++j) {
                    const double aj = a[j], bj = b[j];
                    s.ax[j] = (start ? 0.0 : s.ax[j]) + aj * rx;
                    s.ay[j] = (start ? 0.0 : s.ay[j]) + aj * ry;
                    s.az[j] = (start ? 0.0 : s.az[j]) + aj * rz;
                    s.aux[j] = (start ? 0.0 : s.aux[j]) + aj * ux;
                    s.auy[j] = (start ? 0.0 : s.auy[j]) + aj * uy;
                    s.auz[j] = (start ? 0.0 : s.auz[j]) + aj * uz;
                    s.avx[j] = (start ? 0.0 : s.avx[j]) + bj * rx;
                    s.avy[j] = (start ? 0.0 : s.avy[j]) + bj * ry;
                    s.avz[j] = (start ? 0.0 : s.avz[j]) + bj * rz;
                    if (Rational) {
                        s.aw[j] = (start ? 0.0 : s.aw[j]) + aj * rw;
                        s.auw[j] = (start ? 0.0 : s.auw[j]) + aj * uw;
                        s.avw[j] = (start ? 0.0 : s.avw[j]) + bj * rw;
                    }
                }
            }
            j0 = j1;
        }

        // Project (eq. 4.20), cross, normalise; write the row.
        Point3* position = out.positions.data() + i * M;
        Vec3* du = out.du.data() + i * M;
        Vec3* dv = out.dv.data() + i * M;
        Vec3* normal = out.normals.data() + i * M;
        std::size_t nearlyZero = 0;
        for (std::size_t j = 0; j < M; ++j) {
            double x = s.ax[j], y = s.ay[j], z = s.az[j];
            double sux = s.aux[j], suy = s.auy[j], suz = s.auz[j];
            double svx = s.avx[j], svy = s.avy[j], svz = s.avz[j];
            if (Rational) {
                const double inv = 1.0 / s.aw[j], wu = s.auw[j], wv = s.avw[j];
                x *= inv, y *= inv, z *= inv;
                sux = (sux - wu * x) * inv, suy = (suy - wu * y) * inv, suz = (suz - wu * z) * inv;
                svx = (svx - wv * x) * inv, svy = (svy - wv * y) * inv, svz = (svz - wv * z) * inv;
            }
            const double cx = suy * svz - suz * svy, cy = suz * svx - sux * svz, cz = sux * svy - suy * svx;
            const double cc = cx * cx + cy * cy + cz * cz;
            const double g2 = std::max(sux * sux + suy * suy + suz * suz, svx * svx + svy * svy + svz * svz);
            const bool tiny = !(cc > kPointwiseNormal2 * g2 * g2);
            const double inv = tiny ? 0.0 : 1.0 / std::sqrt(cc);
            position[j] = Point3(x, y, z);
            du[j] = Vec3(sux, suy, suz);
            dv[j] = Vec3(svx, svy, svz);
            normal[j] = Vec3(cx * inv, cy * inv, cz * inv);
            s.nearlyZero[j] = tiny ? 1 : 0;
            nearlyZero += tiny ? 1 : 0;
        }
        // Where the cross product (nearly) vanishes, normalAt decides: it
        // takes the limit from inside the domain at a collapsed edge.
        if (nearlyZero > 0)
            for (std::size_t j = 0; j < M; ++j)
                if (s.nearlyZero[j]) normal[j] = pointwiseNormal(u[i], v[j]);
        out.pointwiseNormals += nearlyZero;
    }
}

void resizeGrid(SurfaceGrid& out, std::size_t n, std::size_t m) {
    out.countU = n;
    out.countV = m;
    out.positions.resize(n * m);
    out.du.resize(n * m);
    out.dv.resize(n * m);
    out.normals.resize(n * m);
    out.pointwiseNormals = 0;
}

void clearGrid(SurfaceGrid& out) { resizeGrid(out, 0, 0); }

template <class Surface>
void evalWithTables(const Surface& s, const NetView& net, int p, int q, const BasisTable& bu, const BasisTable& bv,
                    Span<const double> u, Span<const double> v, SurfaceGrid& out) {
    resizeGrid(out, u.size(), v.size());
    const auto pointwise = [&s](double a, double b) { return normalAt(s, a, b).normal; };
    if (net.weights)
        evalNetGrid<true>(net, p, q, bu, bv, u, v, pointwise, out);
    else
        evalNetGrid<false>(net, p, q, bu, bv, u, v, pointwise, out);
}

/// Clamped knots of a Bézier curve of degree p on [0, 1].
std::vector<double> bezierKnots(int p) {
    std::vector<double> knots(2 * (static_cast<std::size_t>(p) + 1), 0.0);
    std::fill(knots.begin() + p + 1, knots.end(), 1.0);
    return knots;
}

}  // namespace

bool evalGridInto(const BezierPatch& patch, Span<const double> u, Span<const double> v, SurfaceGrid& out) {
    if (!validate(patch).ok()) {
        clearGrid(out);
        return false;
    }
    constexpr Interval kUnit{0.0, 1.0};
    const std::vector<double> knotsU = bezierKnots(patch.degreeU), knotsV = bezierKnots(patch.degreeV);
    const BasisTable bu = basisTable(patch.degreeU, knotsU, patch.countU(), kUnit, u);
    const BasisTable bv = basisTable(patch.degreeV, knotsV, patch.countV(), kUnit, v);
    const NetView net{patch.points.data(), patch.rational() ? patch.weights.data() : nullptr, patch.countV()};
    evalWithTables(patch, net, patch.degreeU, patch.degreeV, bu, bv, u, v, out);
    return true;
}

bool evalGridInto(const NurbsSurface& surface, Span<const double> u, Span<const double> v, SurfaceGrid& out) {
    if (!validate(surface).ok()) {
        clearGrid(out);
        return false;
    }
    const BasisTable bu = basisTable(surface.degreeU, surface.knotsU, surface.countU(), surface.domainU(), u);
    const BasisTable bv = basisTable(surface.degreeV, surface.knotsV, surface.countV(), surface.domainV(), v);
    const NetView net{surface.points.data(), surface.rational() ? surface.weights.data() : nullptr, surface.countV()};
    evalWithTables(surface, net, surface.degreeU, surface.degreeV, bu, bv, u, v, out);
    return true;
}

std::optional<SurfaceGrid> evalGrid(const BezierPatch& patch, Span<const double> u, Span<const double> v) {
    SurfaceGrid out;
    if (!evalGridInto(patch, u, v, out)) return std::nullopt;
    return out;
}

std::optional<SurfaceGrid> evalGrid(const NurbsSurface& surface, Span<const double> u, Span<const double> v) {
    SurfaceGrid out;
    if (!evalGridInto(surface, u, v, out)) return std::nullopt;
    return out;
}

std::vector<double> uniformParameters(const Interval& domain, std::size_t n) {
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i)
        t[i] = i + 1 == n && n > 1
                   ? domain.hi
                   : domain.lo +
                         (domain.hi - domain.lo) * (n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0);
    return t;
}

}  // namespace swept
