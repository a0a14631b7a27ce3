#include "swept/curve/derivative_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace swept {

namespace {

/// The control points of [0, t] (left) or [t, 1] of the curve of `h`, in place.
void keepLeft(std::vector<glm::dvec4>& h, double t) {
    const std::size_t n = h.size() - 1;
    // After level r, h[i] for i >= r holds the level-r point of i - r;
    // the left half's point r is the first point of level r.
    for (std::size_t r = 1; r <= n; ++r)
        for (std::size_t i = n; i >= r; --i) h[i] = (1.0 - t) * h[i - 1] + t * h[i];
}

void keepRight(std::vector<glm::dvec4>& h, double t) {
    const std::size_t n = h.size() - 1;
    for (std::size_t r = 1; r <= n; ++r)
        for (std::size_t i = 0; i + r <= n; ++i) h[i] = (1.0 - t) * h[i] + t * h[i + 1];
}

}  // namespace

DerivativeBounds pieceDerivativeBounds(const BezierPiece& piece, double t0, double t1) {
    DerivativeBounds out;
    const std::size_t count = piece.cp.size();
    if (count == 0 || !(t1 > t0)) return out;
    const bool rational = piece.rational();
    std::vector<glm::dvec4> h(count);
    for (std::size_t i = 0; i < count; ++i) {
        const double w = rational ? piece.weights[i] : 1.0;
        h[i] = glm::dvec4(w * piece.cp[i], w);
    }
    // The stretch [t0, t1]: the left part up to t1, then its right part from t0 / t1.
    if (t1 < 1.0) keepLeft(h, t1);
    if (t0 > 0.0) keepRight(h, t0 / t1);
    const int n = static_cast<int>(count) - 1;
    const double length = t1 - t0;

    // Bounds of the homogeneous derivatives by the local t: the k-th
    // differences times n!/(n-k)! / length^k.
    // Each is raised by what rounding may have taken from it: the stretch's
    // points are within 2 (n + 1) ε of the largest, and a k-th difference
    // within 2^k times that.
    double largest = 0.0, largestWeight = 0.0;
    for (const glm::dvec4& p : h) {
        largest = std::max(largest, glm::length(Vec3(p)));
        largestWeight = std::max(largestWeight, std::abs(p.w));
    }
    const double rounding = 4.0 * double(count) * std::numeric_limits<double>::epsilon();
    std::array<double, 4> A{}, W{};
    std::vector<glm::dvec4> d = h;
    double factor = 1.0;
    for (int k = 0; k <= 3 && k <= n; ++k) {
        if (k > 0) {
            for (std::size_t i = 0; i + static_cast<std::size_t>(k) < count; ++i) d[i] = d[i + 1] - d[i];
            factor *= double(n - k + 1) / length;
        }
        for (std::size_t i = 0; i + static_cast<std::size_t>(k) < count; ++i) {
            A[k] = std::max(A[k], factor * glm::length(Vec3(d[i])));
            W[k] = std::max(W[k], factor * std::abs(d[i].w));
        }
        const double slack = factor * std::ldexp(rounding, k);
        A[k] += slack * largest;
        if (rational) W[k] += slack * largestWeight;
    }
    // The curve lies in the hull of the stretch's points (weights > 0).
    double wLeast = h[0].w;
    for (const glm::dvec4& p : h) {
        out.at[0] = std::max(out.at[0], glm::length(Vec3(p) / p.w) * (1.0 + rounding));
        wLeast = std::min(wLeast, p.w * (1.0 - rounding));
    }
    if (!rational) {
        for (int k = 1; k <= 3; ++k) out.at[k] = A[k];
    } else {
        const std::array<double, 4>& c = out.at;
        out.at[1] = (A[1] + c[0] * W[1]) / wLeast;
        out.at[2] = (A[2] + 2.0 * c[1] * W[1] + c[0] * W[2]) / wLeast;
        out.at[3] = (A[3] + 3.0 * c[2] * W[1] + 3.0 * c[1] * W[2] + c[0] * W[3]) / wLeast;
    }
    // C'(1/2) of the stretch, from the last two points of de Casteljau's
    // pyramid there: A' = n (b1 - b0), C' = (A' - C w') / w.
    if (n >= 1) {
        std::vector<glm::dvec4> b = h;
        for (int r = 1; r < n; ++r)
            for (std::size_t i = 0; i + static_cast<std::size_t>(r) < count; ++i) b[i] = 0.5 * (b[i] + b[i + 1]);
        const glm::dvec4 mid = 0.5 * (b[0] + b[1]), slope = (double(n) / length) * (b[1] - b[0]);
        const Vec3 c = Vec3(mid) / mid.w;
        const Vec3 speed = (Vec3(slope) - c * slope.w) / mid.w;
        out.leastSpeed = std::max(0.0, glm::length(speed) - 0.5 * length * out.at[2]);
    }
    return out;
}

}  // namespace swept
