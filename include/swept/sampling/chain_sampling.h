// Sampling a chain of (rational) Bézier pieces: the curve kinds beyond the
// course's, and any curve when a distance tolerance replaces STEPS.
#pragma once

#include <cstdint>
#include <vector>

#include "swept/curve/bezier_chain.h"
#include "swept/sampling/curve_sample.h"

namespace swept {

/// Samples every piece at t = s/steps, s = 0 .. steps-1, then the end of the
/// last piece: pieces·steps + 1 samples, with the conventions of
/// sampleUniform (a joint is sampled once, with the following piece's
/// derivatives, and tangentIn keeps the arriving direction; where the speed
/// vanishes the next non-vanishing derivative gives the direction).
/// `u` is the chain's parameter. steps >= 1.
[[nodiscard]] std::vector<CurveSample> sampleChain(const BezierChain& chain, std::uint32_t steps);

/// Samples at the given local parameters: params[k] lists, increasing, the
/// t in [0, 1) of piece k (the end of the last piece is added); a joint is
/// sampled once, by the piece that starts there.
[[nodiscard]] std::vector<CurveSample> sampleChainAt(const BezierChain& chain,
                                                     const std::vector<std::vector<double>>& params);

}  // namespace swept
