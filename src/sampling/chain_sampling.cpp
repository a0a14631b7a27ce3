#include "swept/sampling/chain_sampling.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <glm/vec4.hpp>

#include "swept/math/saturating.h"
#include "swept/sampling/flatten.h"
#include "swept/sampling/uniform_sampling.h"

namespace swept {

namespace {

/// Below this a derivative is no direction: 1e-12 of the control polygon's
/// extent per unit of parameter, and the rounding noise of coordinates far
/// from the origin (see sampleUniform).
double vanishingThreshold(const BezierChain& chain) {
    const Point3 origin = chain.pieces.front().cp.front();
    double extent = 0.0, magnitude = 0.0;
    for (const BezierPiece& piece : chain.pieces)
        for (const Point3& p : piece.cp) {
            extent = std::max(extent, maxAbs(p - origin));
            magnitude = std::max(magnitude, maxAbs(p));
        }
    const double length = chain.breaks.back() - chain.breaks.front();
    return std::max(1e-12 * extent / (length > 0.0 ? length : 1.0), 1e-13 * magnitude);
}

/// The piece restricted to t in [a, b], as a piece of its own on [0, 1]
/// (two de Casteljau splits of the homogeneous points).
BezierPiece restrictPiece(const BezierPiece& piece, double a, double b) {
    const std::size_t count = piece.cp.size();
    std::vector<glm::dvec4> w(count);
    for (std::size_t i = 0; i < count; ++i) {
        const double wi = piece.rational() ? piece.weights[i] : 1.0;
        w[i] = glm::dvec4(wi * piece.cp[i], wi);
    }
    std::vector<glm::dvec4> right(count);
    {
        std::vector<glm::dvec4> t = w;
        for (std::size_t r = 0; r < count; ++r) {
            right[count - 1 - r] = t[count - 1 - r];
            for (std::size_t i = 0; i + r + 1 < count; ++i) t[i] = (1.0 - a) * t[i] + a * t[i + 1];
        }
    }
    // The right part covers [a, 1]; b maps to s = (b - a) / (1 - a) in it.
    const double s = a < 1.0 ? (b - a) / (1.0 - a) : 1.0;
    std::vector<glm::dvec4> left(count);
    {
        std::vector<glm::dvec4> t = right;
        for (std::size_t r = 0; r < count; ++r) {
            left[r] = t[0];
            for (std::size_t i = 0; i + r + 1 < count; ++i) t[i] = (1.0 - s) * t[i] + s * t[i + 1];
        }
    }
    BezierPiece out;
    out.cp.resize(count);
    if (piece.rational()) out.weights.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        out.cp[i] = Point3(left[i]) / left[i].w;
        if (piece.rational()) out.weights[i] = left[i].w;
    }
    return out;
}

/// Appends to `ts` the local parameters in [a, b) of a polyline within tol
/// of the piece on [a, b].
void flattenStep(const BezierPiece& piece, double a, double b, double tol, std::vector<double>& ts) {
    const BezierPiece sub = (a == 0.0 && b == 1.0) ? piece : restrictPiece(piece, a, b);
    auto sink = [&](double t, const Point3&) {
        if (t < 1.0) ts.push_back(a + t * (b - a));
    };
    if (!sub.rational() && sub.cp.size() == 4) {
        flattenCubic(CubicBezier<Point3>{{sub.cp[0], sub.cp[1], sub.cp[2], sub.cp[3]}}, tol, sink);
    } else if (!sub.rational() && sub.cp.size() == 3) {
        flattenQuadratic(QuadraticBezier<Point3>{{sub.cp[0], sub.cp[1], sub.cp[2]}}, tol, sink);
    } else if (sub.cp.size() == 2) {
        ts.push_back(a);
    } else {
        flattenByHull(Span<const Point3>(sub.cp), Span<const double>(sub.weights), tol, sink);
    }
}

}  // namespace

std::vector<std::vector<double>> flattenParams(const BezierChain& chain, std::uint32_t steps, double tol) {
    assert(steps >= 1 && tol > 0.0);
    std::vector<std::vector<double>> params(chain.pieces.size());
    for (std::size_t k = 0; k < chain.pieces.size(); ++k) {
        for (std::uint32_t s = 0; s < steps; ++s) {
            const double a = static_cast<double>(s) / steps;
            const double b = s + 1 == steps ? 1.0 : static_cast<double>(s + 1) / steps;
            flattenStep(chain.pieces[k], a, b, tol, params[k]);
        }
    }
    return params;
}

std::uint64_t circleStepsWithin(double radius, double tol, std::uint32_t steps) noexcept {
    const double r = std::abs(radius);
    if (!(r > 0.0) || tol >= 2.0 * r) return steps;
    return std::max<std::uint64_t>(steps, saturatingCount(std::ceil(M_PI / std::acos(1.0 - tol / r))));
}

std::uint64_t flattenedSegmentBound(const BezierChain& chain, std::uint32_t steps, double tol) noexcept {
    double total = 0.0;
    for (const BezierPiece& piece : chain.pieces) {
        const std::size_t n = piece.cp.size() - 1;
        double second = 0.0;
        for (std::size_t i = 0; i + 2 <= n; ++i)
            second = std::max(second, glm::length(piece.cp[i + 2] - 2.0 * piece.cp[i + 1] + piece.cp[i]));
        if (piece.rational()) {
            // The weights bend the parameter: scale by their spread.
            const auto [lo, hi] = std::minmax_element(piece.weights.begin(), piece.weights.end());
            second *= (*hi / *lo) * (*hi / *lo);
        }
        const double m = std::sqrt(static_cast<double>(n * (n > 0 ? n - 1 : 0)) * second / (8.0 * tol));
        total += 2.0 * std::ceil(m) + steps;
    }
    return saturatingCount(total);
}

std::vector<CurveSample> sampleChainAt(const BezierChain& chain, const std::vector<std::vector<double>>& params) {
    assert(!chain.pieces.empty() && params.size() == chain.pieces.size());
    const double zero = vanishingThreshold(chain);
    std::size_t total = 1;
    for (const auto& ts : params) total += ts.size();
    std::vector<CurveSample> samples;
    samples.reserve(total);
    std::vector<char> known;
    known.reserve(total);

    auto add = [&](std::size_t k, double t, bool atEnd) {
        const Jet3 jet = pieceJet(chain, k, t);
        CurveSample c;
        c.u = chain.breaks[k] + t * (chain.breaks[k + 1] - chain.breaks[k]);
        if (t == 1.0) c.u = chain.breaks[k + 1];
        c.position = jet.position;
        c.d1 = jet.d1;
        c.d2 = jet.d2;
        const auto leaving = travelDirection(jet.d1, jet.d2, jet.d3, atEnd, zero);
        known.push_back(leaving ? 1 : 0);
        if (leaving) {
            c.tangent = c.tangentIn = *leaving;
            if (t == 0.0 && k > 0) {
                const Jet3 end = pieceJet(chain, k - 1, 1.0);
                if (const auto arriving = travelDirection(end.d1, end.d2, end.d3, true, zero)) c.tangentIn = *arriving;
            }
        }
        samples.push_back(c);
    };
    for (std::size_t k = 0; k < chain.pieces.size(); ++k)
        for (double t : params[k]) add(k, t, false);
    add(chain.pieces.size() - 1, 1.0, true);
    fillMissingTangents(samples, known);
    return samples;
}

std::vector<CurveSample> sampleChain(const BezierChain& chain, std::uint32_t steps) {
    assert(steps >= 1);
    std::vector<double> ts(steps);
    for (std::uint32_t s = 0; s < steps; ++s) ts[s] = static_cast<double>(s) / static_cast<double>(steps);
    return sampleChainAt(chain, std::vector<std::vector<double>>(chain.pieces.size(), ts));
}

}  // namespace swept
