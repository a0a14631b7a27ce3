// The interpolation error bound of a Bézier patch and the grid it asks for
// (surface/patch_mesh.h: secondDerivativeBound, interpolationErrorBound,
// samplesForTolerance).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "swept/math/box.h"
#include "swept/surface/patch_mesh.h"

namespace swept {

namespace {

/// Splits per direction of the bound's sub-patches.
constexpr int kBoundSplits = 16;

/// The control points of the curve of `cp` on [a, b] (of its [0, 1]): the
/// blossom at (a^(d-k), b^k), each by de Casteljau with the parameters
/// a (d - k times), then b (k times).
std::vector<glm::dvec4> segment(const std::vector<glm::dvec4>& cp, double a, double b) {
    const std::size_t d = cp.size() - 1;
    std::vector<glm::dvec4> out(cp.size()), work;
    for (std::size_t k = 0; k <= d; ++k) {
        work = cp;
        for (std::size_t level = 1; level <= d; ++level) {
            const double t = level <= d - k ? a : b;
            for (std::size_t i = 0; i + level <= d; ++i) work[i] = (1.0 - t) * work[i] + t * work[i + 1];
        }
        out[k] = work[0];
    }
    return out;
}

/// m (m - 1) ... (m - k + 1).
double falling(double m, int k) {
    double f = 1.0;
    for (int i = 0; i < k; ++i) f *= m - i;
    return f;
}

/// Bounds on the derivatives of one homogeneous net's patch (rows i along u
/// of `cols` points along v), in its own parameters: second (chained as in
/// secondDerivativeBound) and third, d[k][l] for |S_{k,l}| (k + l = 2, 3).
struct NetBounds {
    std::array<std::array<double, 4>, 4> d{};
};
NetBounds netBounds(const std::vector<glm::dvec4>& h, std::size_t rows, std::size_t cols) {
    Box3 box;
    double wMin = std::numeric_limits<double>::infinity();
    for (const glm::dvec4& q : h) {
        box.include(Point3(q) / q.w);
        wMin = std::min(wMin, q.w);
    }
    const Point3 c = box.center();
    std::vector<Point3> Q(h.size());
    std::vector<double> w(h.size());
    double R = 0.0;
    for (std::size_t k = 0; k < h.size(); ++k) {
        Q[k] = Point3(h[k]) - h[k].w * c;
        w[k] = h[k].w;
        R = std::max(R, glm::length(Point3(h[k]) / h[k].w - c));
    }
    const double m = static_cast<double>(rows - 1), n = static_cast<double>(cols - 1);
    // a[k][l], b[k][l]: the polynomial bounds of the nets Q and w,
    // m!/(m-k)! n!/(n-l)! max |Δ^{k,l}|, for k + l <= 3.
    std::array<std::array<double, 4>, 4> a{}, b{};
    constexpr std::array<std::array<double, 4>, 4> kBinomial = {
        {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}}};
    for (int k = 0; k <= 3; ++k)
        for (int l = 0; k + l <= 3; ++l) {
            if (k + l == 0 || static_cast<std::size_t>(k) >= rows || static_cast<std::size_t>(l) >= cols) continue;
            double qMax = 0.0, wMax = 0.0;
            for (std::size_t i = 0; i + static_cast<std::size_t>(k) < rows; ++i)
                for (std::size_t j = 0; j + static_cast<std::size_t>(l) < cols; ++j) {
                    Point3 dq(0.0);
                    double dw = 0.0;
                    for (int x = 0; x <= k; ++x)
                        for (int y = 0; y <= l; ++y) {
                            const double sign =
                                ((k - x + l - y) % 2 == 0 ? 1.0 : -1.0) * kBinomial[k][x] * kBinomial[l][y];
                            const std::size_t at =
                                (i + static_cast<std::size_t>(x)) * cols + j + static_cast<std::size_t>(y);
                            dq += sign * Q[at];
                            dw += sign * w[at];
                        }
                    qMax = std::max(qMax, glm::length(dq));
                    wMax = std::max(wMax, std::abs(dw));
                }
            const double factor = falling(m, k) * falling(n, l);
            a[k][l] = factor * qMax;
            b[k][l] = factor * wMax;
        }
    // From A = w (S - c), the Leibniz rule solved for the highest term of S.
    const double Du = (a[1][0] + b[1][0] * R) / wMin, Dv = (a[0][1] + b[0][1] * R) / wMin;
    NetBounds out;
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

}  // namespace

SecondDerivativeBound secondDerivativeBound(const BezierPatch& patch) {
    const std::size_t rows = patch.countU(), cols = patch.countV();
    std::vector<glm::dvec4> h(rows * cols);
    for (std::size_t k = 0; k < h.size(); ++k) {
        const double w = patch.rational() ? patch.weights[k] : 1.0;
        h[k] = glm::dvec4(w * patch.points[k], w);
    }
    constexpr double k = kBoundSplits;
    SecondDerivativeBound out;
    std::vector<glm::dvec4> strip(rows * cols), sub(rows * cols), line;
    for (int a = 0; a < kBoundSplits; ++a) {
        const double u0 = a / k, u1 = (a + 1) / k;
        // The strip [u0, u1] × [0, 1]: every column (fixed j, along u) cut.
        for (std::size_t j = 0; j < cols; ++j) {
            line.resize(rows);
            for (std::size_t i = 0; i < rows; ++i) line[i] = h[i * cols + j];
            line = segment(line, u0, u1);
            for (std::size_t i = 0; i < rows; ++i) strip[i * cols + j] = line[i];
        }
        for (int b = 0; b < kBoundSplits; ++b) {
            const double v0 = b / k, v1 = (b + 1) / k;
            for (std::size_t i = 0; i < rows; ++i) {
                line.assign(strip.begin() + static_cast<std::ptrdiff_t>(i * cols),
                            strip.begin() + static_cast<std::ptrdiff_t>((i + 1) * cols));
                line = segment(line, v0, v1);
                std::copy(line.begin(), line.end(), sub.begin() + static_cast<std::ptrdiff_t>(i * cols));
            }
            // In the patch's parameters: derivatives of order r are k^r
            // those in the cell's.
            const NetBounds local = netBounds(sub, rows, cols);
            const auto at = [&](int x, int y) { return local.d[x][y] * std::pow(k, x + y); };
            // The second derivatives at the cell's centre, exactly, plus
            // what the third can add within half a cell each way.
            const SurfacePartials centre = partialDerivatives(patch, (u0 + u1) / 2, (v0 + v1) / 2, 2);
            const double reach = 0.5 / k;
            const double uu = std::min(at(2, 0), glm::length(centre(2, 0)) + reach * (at(3, 0) + at(2, 1)));
            const double uv = std::min(at(1, 1), glm::length(centre(1, 1)) + reach * (at(2, 1) + at(1, 2)));
            const double vv = std::min(at(0, 2), glm::length(centre(0, 2)) + reach * (at(1, 2) + at(0, 3)));
            out.uu = std::max(out.uu, uu);
            out.uv = std::max(out.uv, uv);
            out.vv = std::max(out.vv, vv);
        }
    }
    return out;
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
