#include "swept/curve/bezier_chain.h"

#include <algorithm>
#include <array>
#include <glm/vec4.hpp>

namespace swept {

namespace {

using H = glm::dvec4;  // (w x, w y, w z, w)

constexpr std::size_t kStackPoints = 16;

/// A(t) and its first three derivatives in t for the homogeneous control
/// points q[0..n]: de Casteljau's levels n-3 .. n carry them, since
/// A^(j)(t) = n!/(n-j)! Δ^j b^{n-j}_0(t).
std::array<H, 4> homogeneousJet(H* q, std::size_t count, double t) {
    const std::size_t n = count - 1;
    std::array<H, 4> level3{}, level2{}, level1{};
    auto snapshot = [&](std::size_t level) {
        // Points of level r = n - j, for j = 3, 2, 1.
        const std::size_t j = n - level;
        if (j == 3) std::copy(q, q + 4, level3.begin());
        if (j == 2) std::copy(q, q + 3, level2.begin());
        if (j == 1) std::copy(q, q + 2, level1.begin());
    };
    if (n <= 3) snapshot(0);
    const double s = 1.0 - t;
    for (std::size_t r = 1; r <= n; ++r) {
        for (std::size_t i = 0; i + r <= n; ++i) q[i] = s * q[i] + t * q[i + 1];
        if (n - r <= 3 && n - r >= 1) snapshot(r);
    }
    const double dn = static_cast<double>(n);
    std::array<H, 4> jet{};
    jet[0] = q[0];
    if (n >= 1) jet[1] = dn * (level1[1] - level1[0]);
    if (n >= 2) jet[2] = dn * (dn - 1.0) * (level2[2] - 2.0 * level2[1] + level2[0]);
    if (n >= 3) jet[3] = dn * (dn - 1.0) * (dn - 2.0) * (level3[3] - 3.0 * level3[2] + 3.0 * level3[1] - level3[0]);
    return jet;
}

Vec3 xyz(const H& h) { return {h.x, h.y, h.z}; }

}  // namespace

int BezierChain::degree() const noexcept {
    int p = 0;
    for (const BezierPiece& piece : pieces) p = std::max(p, piece.degree());
    return p;
}

bool BezierChain::rational() const noexcept {
    return std::any_of(pieces.begin(), pieces.end(), [](const BezierPiece& p) { return p.rational(); });
}

Jet3 pieceJet(const BezierChain& chain, std::size_t k, double t) noexcept {
    const BezierPiece& piece = chain.pieces[k];
    const std::size_t count = piece.cp.size();
    std::array<H, kStackPoints> stack;
    std::vector<H> heap;
    H* q = stack.data();
    if (count > kStackPoints) {
        heap.resize(count);
        q = heap.data();
    }
    for (std::size_t i = 0; i < count; ++i) {
        const double w = piece.rational() ? piece.weights[i] : 1.0;
        q[i] = H(w * piece.cp[i], w);
    }
    const std::array<H, 4> a = homogeneousJet(q, count, t);

    Jet3 jet;
    if (!piece.rational()) {
        jet.position = xyz(a[0]);
        jet.d1 = xyz(a[1]);
        jet.d2 = xyz(a[2]);
        jet.d3 = xyz(a[3]);
    } else {
        // C = A / w and Leibniz's rule for A = w C.
        const double w = a[0].w;
        jet.position = xyz(a[0]) / w;
        jet.d1 = (xyz(a[1]) - a[1].w * jet.position) / w;
        jet.d2 = (xyz(a[2]) - 2.0 * a[1].w * jet.d1 - a[2].w * jet.position) / w;
        jet.d3 = (xyz(a[3]) - 3.0 * a[1].w * jet.d2 - 3.0 * a[2].w * jet.d1 - a[3].w * jet.position) / w;
    }
    // d/du = (1/h) d/dt on a piece of parameter length h.
    const double h = chain.breaks[k + 1] - chain.breaks[k];
    const double inv = 1.0 / h;
    jet.d1 *= inv;
    jet.d2 *= inv * inv;
    jet.d3 *= inv * inv * inv;
    return jet;
}

ChainParam locate(const BezierChain& chain, double u) noexcept {
    const std::vector<double>& b = chain.breaks;
    const std::size_t n = chain.pieces.size();
    if (!(u > b.front())) return {0, 0.0};
    if (!(u < b.back())) return {n - 1, 1.0};
    // The last break <= u: the following piece at a break.
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(b.begin(), b.end(), u) - b.begin()) - 1;
    const std::size_t piece = std::min(k, n - 1);
    const double t = (u - b[piece]) / (b[piece + 1] - b[piece]);
    return {piece, std::clamp(t, 0.0, 1.0)};
}

Point3 BezierChain::eval(double u) const noexcept {
    const ChainParam at = locate(*this, u);
    return pieceJet(*this, at.piece, at.t).position;
}

Vec3 BezierChain::derivative(double u) const noexcept {
    const ChainParam at = locate(*this, u);
    return pieceJet(*this, at.piece, at.t).d1;
}

Vec3 BezierChain::secondDerivative(double u) const noexcept {
    const ChainParam at = locate(*this, u);
    return pieceJet(*this, at.piece, at.t).d2;
}

BezierChain chainOf(const PiecewiseCubic& curve) {
    BezierChain chain;
    chain.pieces.reserve(curve.pieces.size());
    for (std::size_t k = 0; k < curve.pieces.size(); ++k) {
        const auto& cp = curve.pieces[k].cp;
        chain.pieces.push_back({{cp.begin(), cp.end()}, {}});
        chain.breaks.push_back(static_cast<double>(k));
    }
    chain.breaks.push_back(static_cast<double>(curve.pieces.size()));
    return chain;
}

BezierChain bezierChainThrough(Span<const Point3> cp, int p) {
    BezierChain chain;
    const std::size_t d = static_cast<std::size_t>(p);
    if (p < 1 || cp.size() < d + 1 || (cp.size() - 1) % d != 0) return chain;
    const std::size_t pieces = (cp.size() - 1) / d;
    for (std::size_t j = 0; j < pieces; ++j) {
        chain.pieces.push_back({{cp.begin() + j * d, cp.begin() + j * d + d + 1}, {}});
        chain.breaks.push_back(static_cast<double>(j));
    }
    chain.breaks.push_back(static_cast<double>(pieces));
    return chain;
}

}  // namespace swept
