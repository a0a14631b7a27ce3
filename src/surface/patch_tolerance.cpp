// The interpolation error bound of a Bézier patch and the grid it asks for
// (surface/patch_mesh.h: secondDerivativeBound, interpolationErrorBound,
// samplesForTolerance).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "swept/math/box.h"
#include "swept/surface/patch_mesh.h"

namespace swept {

namespace {

/// Levels of the bound's quadtree: its finest cells are 1/16 of the patch
/// a side; those of level kFirstLook (1/4) are the first looked at.
constexpr int kBoundLevels = 4;
constexpr int kFirstLook = 2;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Control points a side of a net at most (degree kMaxBSplineDegree).
constexpr std::size_t kMaxSide = static_cast<std::size_t>(kMaxBSplineDegree) + 1;

/// A homogeneous net of rows × cols points (row i along u), in storage of
/// its own.
struct Net {
    std::array<glm::dvec4, kMaxSide * kMaxSide> h;
    std::size_t rows = 0, cols = 0;
    [[nodiscard]] glm::dvec4& at(std::size_t i, std::size_t j) { return h[i * cols + j]; }
    [[nodiscard]] const glm::dvec4& at(std::size_t i, std::size_t j) const { return h[i * cols + j]; }
    /// Becomes a copy of `other` (its points only, not the whole storage).
    void assign(const Net& other) {
        rows = other.rows;
        cols = other.cols;
        std::copy(other.h.begin(), other.h.begin() + static_cast<std::ptrdiff_t>(rows * cols), h.begin());
    }
};

/// Splits the curve of the `count` points cp[0], cp[stride], ... at 1/2
/// (de Casteljau): the control points of its halves into left[k·outStride]
/// and right[k·outStride].
void halves(const glm::dvec4* cp, std::size_t stride, std::size_t count, glm::dvec4* left, glm::dvec4* right,
            std::size_t outStride) {
    const std::size_t d = count - 1;
    std::array<glm::dvec4, kMaxSide> W;
    for (std::size_t i = 0; i < count; ++i) W[i] = cp[i * stride];
    left[0] = W[0];
    right[d * outStride] = W[d];
    for (std::size_t level = 1; level <= d; ++level) {
        for (std::size_t i = 0; i + level <= d; ++i) W[i] = 0.5 * (W[i] + W[i + 1]);
        left[level * outStride] = W[0];
        right[(d - level) * outStride] = W[d - level];
    }
}

/// m (m - 1) ... (m - k + 1).
double falling(double m, int k) {
    double f = 1.0;
    for (int i = 0; i < k; ++i) f *= m - i;
    return f;
}

/// Bounds on the derivatives of one homogeneous net's patch, in its own
/// parameters: second (chained as in secondDerivativeBound) and third,
/// d[k][l] for |S_{k,l}| (k + l = 2, 3); and for a polynomial net its exact
/// second derivatives at its centre (1/2, 1/2), centre[k][l] for k + l = 2.
struct NetBounds {
    std::array<std::array<double, 4>, 4> d{};
    std::array<std::array<Vec3, 3>, 3> centre{};
};

/// B_{i,r}(1/2) = C(r, i) / 2^r: row r, i = 0..r, for r <= kMaxBSplineDegree
/// (exact in double).
const std::array<std::array<double, kMaxSide>, kMaxSide>& bernsteinAtHalf() {
    static const std::array<std::array<double, kMaxSide>, kMaxSide> table = [] {
        std::array<std::array<double, kMaxSide>, kMaxSide> B{};
        for (std::size_t r = 0; r < kMaxSide; ++r) {
            double c = 1.0;
            for (std::size_t i = 0; i <= r; ++i) {
                B[r][i] = std::ldexp(c, -static_cast<int>(r));
                c = c * static_cast<double>(r - i) / static_cast<double>(i + 1);
            }
        }
        return B;
    }();
    return table;
}

NetBounds netBounds(const glm::dvec4* net, std::size_t rows, std::size_t cols, bool rational) {
    const std::size_t size = rows * cols;
    Net base, diff;  // Δ^{0,l} and Δ^{k,l} of the net Q, below
    base.rows = rows;
    base.cols = cols;
    double wMin = 1.0, R = 0.0;
    if (rational) {
        // The net Q_ij = w_ij (P_ij - c) with its weights, and R.
        Box3 box;
        wMin = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < size; ++k) {
            box.include(Point3(net[k]) / net[k].w);
            wMin = std::min(wMin, net[k].w);
        }
        const Point3 c = box.center();
        double R2 = 0.0;
        for (std::size_t k = 0; k < size; ++k) {
            const glm::dvec4& h = net[k];
            const Point3 p = Point3(h) / h.w - c;
            R2 = std::max(R2, glm::dot(p, p));
            base.h[k] = glm::dvec4(Point3(h) - h.w * c, h.w);
        }
        R = std::sqrt(R2);
    } else {
        // Every weight 1: translation changes no difference, and the
        // weights' differences (the b below) are 0.
        std::copy(net, net + size, base.h.begin());
    }
    const double m = static_cast<double>(rows - 1), n = static_cast<double>(cols - 1);
    // a[k][l], b[k][l]: the polynomial bounds of the nets Q and w,
    // m!/(m-k)! n!/(n-l)! max |Δ^{k,l}|, for k + l <= 3; the differences by
    // successive differencing: Δ^{0,l} along v from Δ^{0,l-1}, then
    // Δ^{k,l} along u from Δ^{k-1,l}.
    std::array<std::array<double, 4>, 4> a{}, b{};
    NetBounds out;
    for (std::size_t l = 0; l <= 3 && l < cols; ++l) {
        if (l > 0) {
            for (std::size_t i = 0; i < base.rows; ++i)
                for (std::size_t j = 0; j + 1 < base.cols; ++j)
                    base.h[i * (base.cols - 1) + j] = base.at(i, j + 1) - base.at(i, j);
            base.cols -= 1;
        }
        diff.assign(base);
        for (std::size_t k = 0; k + l <= 3 && k < rows; ++k) {
            if (k > 0) {
                for (std::size_t i = 0; i + 1 < diff.rows; ++i)
                    for (std::size_t j = 0; j < diff.cols; ++j) diff.at(i, j) = diff.at(i + 1, j) - diff.at(i, j);
                diff.rows -= 1;
            }
            // A polynomial net's bounds use no first difference.
            if (k + l == 0 || (k + l == 1 && !rational)) continue;
            double q2 = 0.0, wMax = 0.0;
            Vec3 centre(0.0);
            const bool atCentre = k + l == 2 && !rational;
            const std::array<double, kMaxSide>& Bu = bernsteinAtHalf()[diff.rows - 1];
            const std::array<double, kMaxSide>& Bv = bernsteinAtHalf()[diff.cols - 1];
            for (std::size_t i = 0; i < diff.rows; ++i)
                for (std::size_t j = 0; j < diff.cols; ++j) {
                    const glm::dvec4& e = diff.at(i, j);
                    const Vec3 x(e);
                    q2 = std::max(q2, glm::dot(x, x));
                    if (rational) wMax = std::max(wMax, std::abs(e.w));
                    if (atCentre) centre += (Bu[i] * Bv[j]) * x;
                }
            const double factor = falling(m, static_cast<int>(k)) * falling(n, static_cast<int>(l));
            a[k][l] = factor * std::sqrt(q2);
            b[k][l] = rational ? factor * wMax : 0.0;
            if (k + l == 2) out.centre[k][l] = factor * centre;
        }
    }
    // From A = w (S - c), the Leibniz rule solved for the highest term of S.
    const double Du = (a[1][0] + b[1][0] * R) / wMin, Dv = (a[0][1] + b[0][1] * R) / wMin;
    auto& d = out.d;
    d[2][0] = (a[2][0] + 2 * b[1][0] * Du + b[2][0] * R) / wMin;
    d[1][1] = (a[1][1] + b[1][0] * Dv + b[0][1] * Du + b[1][1] * R) / wMin;
    d[0][2] = (a[0][2] + 2 * b[0][1] * Dv + b[0][2] * R) / wMin;
    // A_uuu = w_uuu S' + 3 w_uu S_u + 3 w_u S_uu + w S_uuu;
    // A_uuv = w_uuv S' + w_uu S_v + 2 w_uv S_u + 2 w_u S_uv + w_v S_uu + w S_uuv.
    d[3][0] = (a[3][0] + 3 * b[1][0] * d[2][0] + 3 * b[2][0] * Du + b[3][0] * R) / wMin;
    d[2][1] =
        (a[2][1] + b[2][0] * Dv + 2 * b[1][1] * Du + 2 * b[1][0] * d[1][1] + b[0][1] * d[2][0] + b[2][1] * R) / wMin;
    d[1][2] =
        (a[1][2] + b[0][2] * Du + 2 * b[1][1] * Dv + 2 * b[0][1] * d[1][1] + b[1][0] * d[0][2] + b[1][2] * R) / wMin;
    d[0][3] = (a[0][3] + 3 * b[0][1] * d[0][2] + 3 * b[0][2] * Dv + b[0][3] * R) / wMin;
    return out;
}

/// Whether (N-1, M-1) = (a, b) meets the tolerance t.
bool meets(const SecondDerivativeBound& B, double a, double b, double t) {
    return (B.uu / (a * a) + 2.0 * B.uv / (a * b) + B.vv / (b * b)) / 8.0 <= t;
}

/// The Bernstein polynomials B_{i,r}(t), i = 0..r (The NURBS Book, A1.3).
std::array<double, kMaxSide> bernstein(std::size_t r, double t) {
    std::array<double, kMaxSide> B{};
    B[0] = 1.0;
    for (std::size_t j = 1; j <= r; ++j) {
        double saved = 0.0;
        for (std::size_t k = 0; k < j; ++k) {
            const double temp = B[k];
            B[k] = saved + (1.0 - t) * temp;
            saved = t * temp;
        }
        B[j] = saved;
    }
    return B;
}

/// The largest |S_uu|, |S_uv|, |S_vv| of a polynomial patch at the corners
/// of the finest cells (u, v = i/16): values the surface reaches, so each at
/// most the true largest. From the nets of the second derivatives, each
/// summed along u first for a row of points, then along v.
std::array<double, 3> reachedAtCorners(const BezierPatch& patch) {
    const std::size_t rows = patch.countU(), cols = patch.countV();
    const std::size_t m = rows - 1, n = cols - 1;
    const auto P = [&](std::size_t i, std::size_t j) { return patch.points[i * cols + j]; };
    constexpr std::size_t kSide = (std::size_t{1} << kBoundLevels) + 1;
    std::array<double, 3> most{};
    std::vector<Vec3> net, row;
    for (int x = 0; x < 3; ++x) {
        // The net of S_uu (x = 0), S_uv (1), S_vv (2): du, dv differences.
        const std::size_t du = 2 - static_cast<std::size_t>(x), dv = static_cast<std::size_t>(x);
        if (m < du || n < dv) continue;
        const std::size_t R = m - du, C = n - dv;
        const double factor = falling(static_cast<double>(m), static_cast<int>(du)) *
                              falling(static_cast<double>(n), static_cast<int>(dv));
        net.assign((R + 1) * (C + 1), Vec3(0.0));
        for (std::size_t i = 0; i <= R; ++i)
            for (std::size_t j = 0; j <= C; ++j) {
                Vec3 d(0.0);
                if (x == 0) d = P(i + 2, j) - 2.0 * P(i + 1, j) + P(i, j);
                if (x == 1) d = P(i + 1, j + 1) - P(i + 1, j) - P(i, j + 1) + P(i, j);
                if (x == 2) d = P(i, j + 2) - 2.0 * P(i, j + 1) + P(i, j);
                net[i * (C + 1) + j] = factor * d;
            }
        std::array<std::array<double, kMaxSide>, kSide> Bv;
        for (std::size_t t = 0; t < kSide; ++t) Bv[t] = bernstein(C, static_cast<double>(t) / (kSide - 1));
        row.resize(C + 1);
        for (std::size_t s = 0; s < kSide; ++s) {
            const std::array<double, kMaxSide> Bu = bernstein(R, static_cast<double>(s) / (kSide - 1));
            std::fill(row.begin(), row.end(), Vec3(0.0));
            for (std::size_t i = 0; i <= R; ++i)
                for (std::size_t j = 0; j <= C; ++j) row[j] += Bu[i] * net[i * (C + 1) + j];
            for (std::size_t t = 0; t < kSide; ++t) {
                Vec3 value(0.0);
                for (std::size_t j = 0; j <= C; ++j) value += Bv[t][j] * row[j];
                most[x] = std::max(most[x], glm::length(value));
            }
        }
    }
    return most;
}

}  // namespace

SecondDerivativeBound secondDerivativeBound(const BezierPatch& patch) {
    const std::size_t rows = patch.countU(), cols = patch.countV(), size = rows * cols;
    const bool rational = patch.rational();
    // The cells of the current level: their nets one after another, and
    // where they are (row a, column b of the level's k × k).
    std::vector<glm::dvec4> nets(size), next, half(2 * size);
    std::vector<std::array<int, 2>> cells{{0, 0}}, nextCells;
    for (std::size_t k = 0; k < size; ++k) {
        const double w = rational ? patch.weights[k] : 1.0;
        nets[k] = glm::dvec4(w * patch.points[k], w);
    }
    // What is known: `least`, the largest |S_uu|, |S_uv|, |S_vv| found at a
    // cell's centre or (polynomial) corner, each at most the true largest;
    // `most`, the largest bound of a finest cell.
    std::array<double, 3> least = rational ? std::array<double, 3>{} : reachedAtCorners(patch), most{};
    std::vector<std::array<double, 3>> bound;
    for (int level = 0; level <= kBoundLevels; ++level) {
        const double k = std::ldexp(1.0, level);
        const std::array<double, 4> power = {1.0, k, k * k, k * k * k};
        // Cells of the first levels are too large for their bounds to set
        // any aside: they are split unlooked at.
        const bool look = level >= kFirstLook;
        bound.assign(cells.size(), {kInfinity, kInfinity, kInfinity});
        for (std::size_t c = 0; c < cells.size() && look; ++c) {
            const NetBounds local = netBounds(nets.data() + c * size, rows, cols, rational);
            const auto at = [&](int x, int y) { return local.d[x][y] * power[x + y]; };
            // The second derivatives at the cell's centre, exactly: from
            // the cell's own net when polynomial, else by partialDerivatives.
            std::array<double, 3> centre{};
            if (rational) {
                const SurfacePartials p =
                    partialDerivatives(patch, (cells[c][0] + 0.5) / k, (cells[c][1] + 0.5) / k, 2);
                centre = {glm::length(p(2, 0)), glm::length(p(1, 1)), glm::length(p(0, 2))};
            } else {
                centre = {glm::length(local.centre[2][0]) * power[2], glm::length(local.centre[1][1]) * power[2],
                          glm::length(local.centre[0][2]) * power[2]};
            }
            // On the cell: the smaller of its net's bound and the centre's
            // value plus what the third derivatives can add within half a
            // cell each way.
            const double reach = 0.5 / k;
            bound[c] = {std::min(at(2, 0), centre[0] + reach * (at(3, 0) + at(2, 1))),
                        std::min(at(1, 1), centre[1] + reach * (at(2, 1) + at(1, 2))),
                        std::min(at(0, 2), centre[2] + reach * (at(1, 2) + at(0, 3)))};
            for (int x = 0; x < 3; ++x) least[x] = std::max(least[x], centre[x]);
        }
        if (level == kBoundLevels) {
            for (const std::array<double, 3>& b : bound)
                for (int x = 0; x < 3; ++x) most[x] = std::max(most[x], b[x]);
            break;
        }
        // Split the cells whose bound exceeds what is known to be reached
        // in one of the three; the others can raise none of them.
        next.clear();
        nextCells.clear();
        for (std::size_t c = 0; c < cells.size(); ++c) {
            if (!(bound[c][0] > least[0] || bound[c][1] > least[1] || bound[c][2] > least[2])) continue;
            const glm::dvec4* net = nets.data() + c * size;
            glm::dvec4 *lower = half.data(), *upper = half.data() + size;  // in u
            for (std::size_t j = 0; j < cols; ++j) halves(net + j, cols, rows, lower + j, upper + j, cols);
            for (int x = 0; x < 2; ++x) {
                const glm::dvec4* strip = x == 0 ? lower : upper;
                const std::size_t at = next.size();
                next.resize(at + 2 * size);
                for (std::size_t i = 0; i < rows; ++i)
                    halves(strip + i * cols, 1, cols, next.data() + at + i * cols, next.data() + at + size + i * cols,
                           1);
                nextCells.push_back({2 * cells[c][0] + x, 2 * cells[c][1]});
                nextCells.push_back({2 * cells[c][0] + x, 2 * cells[c][1] + 1});
            }
        }
        nets.swap(next);
        cells.swap(nextCells);
    }
    // The largest |S_uu| lies in a finest cell still there, or in one set
    // aside, where it is at most `least`, which it reaches.
    return {std::max(most[0], least[0]), std::max(most[1], least[1]), std::max(most[2], least[2])};
}

double interpolationErrorBound(const SecondDerivativeBound& bound, std::uint32_t N, std::uint32_t M) {
    const double hu = 1.0 / (static_cast<double>(N) - 1.0), hv = 1.0 / (static_cast<double>(M) - 1.0);
    return (hu * hu * bound.uu + 2.0 * hu * hv * bound.uv + hv * hv * bound.vv) / 8.0;
}

std::optional<std::array<std::uint32_t, 2>> samplesForTolerance(const SecondDerivativeBound& B, double t,
                                                                std::uint32_t minN, std::uint32_t minM) {
    if (!(t > 0.0) || !std::isfinite(t) || !std::isfinite(B.uu + B.uv + B.vv) || B.uu < 0 || B.uv < 0 || B.vv < 0)
        return std::nullopt;
    constexpr double kMax = 2147483648.0;  // 2^31 samples each way
    const double t8 = 8.0 * t;
    // a = N - 1 must make the u term alone less than 8t; b as few as the rest allows.
    const double aFirst = std::max({1.0, static_cast<double>(minN) - 1.0, std::floor(std::sqrt(B.uu / t8)) + 1.0});
    const double bLow = std::max({1.0, static_cast<double>(minM) - 1.0, std::ceil(std::sqrt(B.vv / t8))});
    const auto bFor = [&](double a) {
        const double r = t8 - B.uu / (a * a);
        if (!(r > 0.0)) return std::numeric_limits<double>::infinity();
        // The positive root of vv x² + (2 uv / a) x - r = 0 in x = 1/b, in its stable form.
        const double p = B.uv / a, denominator = p + std::sqrt(p * p + B.vv * r);
        double b = denominator > 0.0 ? std::max(bLow, std::ceil(denominator / r)) : bLow;
        while (b <= kMax && !meets(B, a, b, t)) b += 1.0;  // rounding of the root
        return b;
    };
    double bestA = 0.0, bestB = 0.0, best = std::numeric_limits<double>::infinity();
    constexpr int kMaxSteps = 1 << 16;
    double a = aFirst;
    for (int step = 0; step < kMaxSteps && a <= kMax && a * bLow <= best; ++step, a += 1.0) {
        const double b = bFor(a);
        if (b > kMax) continue;
        if (a * b < best || (a * b == best && a + b < bestA + bestB)) bestA = a, bestB = b, best = a * b;
    }
    if (!(best < std::numeric_limits<double>::infinity())) return std::nullopt;
    return std::array<std::uint32_t, 2>{static_cast<std::uint32_t>(bestA + 1.0),
                                        static_cast<std::uint32_t>(bestB + 1.0)};
}

}  // namespace swept
