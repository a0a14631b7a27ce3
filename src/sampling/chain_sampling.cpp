#include "swept/sampling/chain_sampling.h"

#include <algorithm>
#include <cassert>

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

}  // namespace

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
        const CurveJet jet = pieceJet(chain, k, t);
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
                const CurveJet end = pieceJet(chain, k - 1, 1.0);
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
