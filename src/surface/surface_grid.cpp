#include "swept/surface/surface_grid.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>

#include "surface_grid_points.h"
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

/// A, A_u, A_v of the grid columns j0..j1 - 1, whose parameters share the
/// span with first basis function f: sums over the qw basis functions of v.
/// Width is qw known at compile time (the sum unrolls into registers and the
/// loop over j vectorises) or 0 for any qw.
template <std::size_t Width, bool Rational>
[[gnu::always_inline]] inline void sumRun(RowScratch& s, const BasisTable& bv, std::size_t f, std::size_t j0,
                                          std::size_t j1, std::size_t qw) {
    const std::size_t M = bv.count, width = Width > 0 ? Width : qw;
    const double* value = bv.value.data();
    const double* slope = bv.slope.data();
    const double *rx = s.rx.data() + f, *ry = s.ry.data() + f, *rz = s.rz.data() + f, *rw = s.rw.data() + f;
    const double *ux = s.ux.data() + f, *uy = s.uy.data() + f, *uz = s.uz.data() + f, *uw = s.uw.data() + f;
    for (std::size_t j = j0; j < j1; ++j) {
        double ax = 0.0, ay = 0.0, az = 0.0, aw = 0.0, aux = 0.0, auy = 0.0, auz = 0.0, auw = 0.0;
        double avx = 0.0, avy = 0.0, avz = 0.0, avw = 0.0;
        for (std::size_t l = 0; l < width; ++l) {
            const double a = value[l * M + j], b = slope[l * M + j];
            ax += a * rx[l], ay += a * ry[l], az += a * rz[l];
            aux += a * ux[l], auy += a * uy[l], auz += a * uz[l];
            avx += b * rx[l], avy += b * ry[l], avz += b * rz[l];
            if (Rational) aw += a * rw[l], auw += a * uw[l], avw += b * rw[l];
        }
        s.ax[j] = ax, s.ay[j] = ay, s.az[j] = az;
        s.aux[j] = aux, s.auy[j] = auy, s.auz[j] = auz;
        s.avx[j] = avx, s.avy[j] = avy, s.avz[j] = avz;
        if (Rational) s.aw[j] = aw, s.auw[j] = auw, s.avw[j] = avw;
    }
}

/// |S_u × S_v|² at or below this times max(|S_u|², |S_v|²)² sends a point to
/// normalAt: (1e-6)², a hundred times normalAt's own kNormalTolerance, so
/// every point where normalAt takes a limit is among them, and everywhere
/// else both normalise the same cross product.
constexpr double kPointwiseNormal2 = 1e-12;

/// The grid of a net with the two basis tables; `pointwiseNormal(u, v)` is
/// normalAt of the surface.
/// Where evalNetGrid writes: point (i, j) is element i·countV + j of each
/// array; du and dv are null when only positions and normals are wanted.
struct GridOutput {
    Point3* positions = nullptr;
    Vec3* du = nullptr;
    Vec3* dv = nullptr;
    Vec3* normals = nullptr;
    std::size_t pointwiseNormals = 0;
};

template <bool Rational, bool Partials, class PointwiseNormal>
[[gnu::always_inline]] inline void evalNetGrid(const NetView& net, int p, int q, const BasisTable& bu,
                                               const BasisTable& bv, Span<const double> u, Span<const double> v,
                                               const PointwiseNormal& pointwiseNormal, GridOutput& out) {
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
            if (qw == 4)
                sumRun<4, Rational>(s, bv, f, j0, j1, qw);
            else
                sumRun<0, Rational>(s, bv, f, j0, j1, qw);
            j0 = j1;
        }

        // Project (eq. 4.20), cross, normalise; write the row.
        Point3* position = out.positions + i * M;
        Vec3* du = Partials ? out.du + i * M : nullptr;
        Vec3* dv = Partials ? out.dv + i * M : nullptr;
        Vec3* normal = out.normals + i * M;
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
            if (Partials) {
                du[j] = Vec3(sux, suy, suz);
                dv[j] = Vec3(svx, svy, svz);
            }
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

// The same loops compiled for AVX2 (four doubles a vector instead of
// SSE2's two), chosen at run time where the processor has it: the library
// itself is built for any x86-64. Both give the same sums in the same order
// (no contraction into FMAs: the project compiles ISO C++, which keeps
// them apart).
#if defined(__GNUC__) && defined(__x86_64__)
#define SWEPT_GRID_AVX2 1
template <bool Rational, bool Partials, class PointwiseNormal>
__attribute__((target("avx2"))) void evalNetGridAvx2(const NetView& net, int p, int q, const BasisTable& bu,
                                                     const BasisTable& bv, Span<const double> u, Span<const double> v,
                                                     const PointwiseNormal& pointwiseNormal, GridOutput& out) {
    evalNetGrid<Rational, Partials>(net, p, q, bu, bv, u, v, pointwiseNormal, out);
}
#endif

template <bool Rational, bool Partials, class PointwiseNormal>
void evalNetGridBest(const NetView& net, int p, int q, const BasisTable& bu, const BasisTable& bv, Span<const double> u,
                     Span<const double> v, const PointwiseNormal& pointwiseNormal, GridOutput& out) {
#ifdef SWEPT_GRID_AVX2
    static const bool avx2 = __builtin_cpu_supports("avx2");
    if (avx2) return evalNetGridAvx2<Rational, Partials>(net, p, q, bu, bv, u, v, pointwiseNormal, out);
#endif
    evalNetGrid<Rational, Partials>(net, p, q, bu, bv, u, v, pointwiseNormal, out);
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

/// normalAt(s, u, v) for a point where S_u × S_v nearly vanishes, faster:
/// normalAt normalises S_u × S_v if it does not vanish, and otherwise takes
/// the first Taylor term of the cross product that does not (from partials
/// up to order kMaxNormalOrder + 1). The terms up to c_1 need the partials
/// up to order 2 only, and each partial does not depend on the order of
/// the table it is computed in, so the answer from those is normalAt's
/// wherever it stops there (order 0 or 1: every collapsed edge whose
/// neighbours are not flat); otherwise normalAt itself.
template <class Surface>
Vec3 limitNormal(const Surface& s, const Interval& U, const Interval& V, double u, double v) {
    u = clampTo(U, u);
    v = clampTo(V, v);
    const SurfaceNormal n = normalFromPartials(partialDerivatives(s, u, v, 2), inwardDirection(U, V, u, v));
    if (n.order == 0 || n.order == 1) return n.normal;
    return normalAt(s, u, v).normal;
}

template <bool Partials, class Surface>
void evalWithTables(const Surface& s, const NetView& net, int p, int q, const BasisTable& bu, const BasisTable& bv,
                    const Interval& U, const Interval& V, Span<const double> u, Span<const double> v, GridOutput& out) {
    const auto pointwise = [&](double a, double b) { return limitNormal(s, U, V, a, b); };
    if (net.weights)
        evalNetGridBest<true, Partials>(net, p, q, bu, bv, u, v, pointwise, out);
    else
        evalNetGridBest<false, Partials>(net, p, q, bu, bv, u, v, pointwise, out);
}

template <class Surface>
void evalWithTables(const Surface& s, const NetView& net, int p, int q, const BasisTable& bu, const BasisTable& bv,
                    const Interval& U, const Interval& V, Span<const double> u, Span<const double> v,
                    SurfaceGrid& out) {
    resizeGrid(out, u.size(), v.size());
    GridOutput to{out.positions.data(), out.du.data(), out.dv.data(), out.normals.data(), 0};
    evalWithTables<true>(s, net, p, q, bu, bv, U, V, u, v, to);
    out.pointwiseNormals = to.pointwiseNormals;
}

/// The Bernstein polynomials B_{k,p}(t) and their derivatives
/// p (B_{k-1,p-1}(t) - B_{k,p-1}(t)) at each parameter (clamped to [0, 1]),
/// by the triangular scheme B_{k,r} = (1 - t) B_{k,r-1} + t B_{k-1,r-1}
/// (The NURBS Book, A1.3): the basis of a Bézier patch, one span.
BasisTable bernsteinTable(int p, Span<const double> t) {
    constexpr Interval kUnit{0.0, 1.0};
    BasisTable b;
    const std::size_t n = t.size(), width = static_cast<std::size_t>(p) + 1;
    b.count = n;
    b.first.assign(n, 0);
    b.value.resize(width * n);
    b.slope.resize(width * n);
    std::array<double, kMaxBSplineDegree + 1> B{}, lower{};
    for (std::size_t i = 0; i < n; ++i) {
        const double x = clampTo(kUnit, t[i]), x1 = 1.0 - x;
        B[0] = 1.0;
        for (std::size_t r = 1; r < width; ++r) {
            if (r + 1 == width) lower = B;  // degree p - 1, for the derivatives
            double saved = 0.0;
            for (std::size_t k = 0; k < r; ++k) {
                const double temp = B[k];
                B[k] = saved + x1 * temp;
                saved = x * temp;
            }
            B[r] = saved;
        }
        for (std::size_t k = 0; k < width; ++k) {
            const double left = k > 0 ? lower[k - 1] : 0.0, right = k + 1 < width ? lower[k] : 0.0;
            b.value[k * n + i] = B[k];
            b.slope[k * n + i] = static_cast<double>(p) * (left - right);
        }
    }
    return b;
}

}  // namespace

bool evalGridInto(const BezierPatch& patch, Span<const double> u, Span<const double> v, SurfaceGrid& out) {
    if (!validate(patch).ok()) {
        clearGrid(out);
        return false;
    }
    constexpr Interval kUnit{0.0, 1.0};
    const BasisTable bu = bernsteinTable(patch.degreeU, u);
    const BasisTable bv = bernsteinTable(patch.degreeV, v);
    const NetView net{patch.points.data(), patch.rational() ? patch.weights.data() : nullptr, patch.countV()};
    evalWithTables(patch, net, patch.degreeU, patch.degreeV, bu, bv, kUnit, kUnit, u, v, out);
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
    evalWithTables(surface, net, surface.degreeU, surface.degreeV, bu, bv, surface.domainU(), surface.domainV(), u, v,
                   out);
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

namespace detail {

bool evalGridPoints(const BezierPatch& patch, Span<const double> u, Span<const double> v, Point3* positions,
                    Vec3* normals) {
    if (!validate(patch).ok()) return false;
    constexpr Interval kUnit{0.0, 1.0};
    const BasisTable bu = bernsteinTable(patch.degreeU, u);
    const BasisTable bv = bernsteinTable(patch.degreeV, v);
    const NetView net{patch.points.data(), patch.rational() ? patch.weights.data() : nullptr, patch.countV()};
    GridOutput to{positions, nullptr, nullptr, normals, 0};
    evalWithTables<false>(patch, net, patch.degreeU, patch.degreeV, bu, bv, kUnit, kUnit, u, v, to);
    return true;
}

bool evalGridPoints(const NurbsSurface& surface, Span<const double> u, Span<const double> v, Point3* positions,
                    Vec3* normals) {
    if (!validate(surface).ok()) return false;
    const BasisTable bu = basisTable(surface.degreeU, surface.knotsU, surface.countU(), surface.domainU(), u);
    const BasisTable bv = basisTable(surface.degreeV, surface.knotsV, surface.countV(), surface.domainV(), v);
    const NetView net{surface.points.data(), surface.rational() ? surface.weights.data() : nullptr, surface.countV()};
    GridOutput to{positions, nullptr, nullptr, normals, 0};
    evalWithTables<false>(surface, net, surface.degreeU, surface.degreeV, bu, bv, surface.domainU(), surface.domainV(),
                          u, v, to);
    return true;
}

struct SurfaceGridRows::Tables {
    BasisTable bu, bv;
    NetView net;
};

SurfaceGridRows::SurfaceGridRows(const NurbsSurface& surface, Span<const double> u, Span<const double> v)
    : tables_(std::make_unique<Tables>()), surface_(&surface), u_(u), v_(v) {
    tables_->bu = basisTable(surface.degreeU, surface.knotsU, surface.countU(), surface.domainU(), u);
    tables_->bv = basisTable(surface.degreeV, surface.knotsV, surface.countV(), surface.domainV(), v);
    tables_->net = {surface.points.data(), surface.rational() ? surface.weights.data() : nullptr, surface.countV()};
}

SurfaceGridRows::~SurfaceGridRows() = default;

void SurfaceGridRows::rows(std::size_t i0, std::size_t i1, Point3* positions, Vec3* normals) const {
    // The table of u for these rows: a slice of the whole one.
    const BasisTable& bu = tables_->bu;
    const std::size_t n = i1 - i0, width = bu.value.size() / std::max<std::size_t>(bu.count, 1);
    BasisTable band;
    band.count = n;
    band.first.assign(bu.first.begin() + static_cast<std::ptrdiff_t>(i0),
                      bu.first.begin() + static_cast<std::ptrdiff_t>(i1));
    band.value.resize(width * n);
    band.slope.resize(width * n);
    for (std::size_t k = 0; k < width; ++k)
        for (std::size_t i = 0; i < n; ++i) {
            band.value[k * n + i] = bu.value[k * bu.count + i0 + i];
            band.slope[k * n + i] = bu.slope[k * bu.count + i0 + i];
        }
    const NurbsSurface& s = *surface_;
    GridOutput to{positions, nullptr, nullptr, normals, 0};
    evalWithTables<false>(s, tables_->net, s.degreeU, s.degreeV, band, tables_->bv, s.domainU(), s.domainV(),
                          Span<const double>(u_.data() + i0, n), v_, to);
}

}  // namespace detail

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
