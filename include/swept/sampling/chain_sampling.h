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

/// Local parameters (for sampleChainAt) whose polyline stays within `tol`
/// of the chain, guaranteed: every piece is cut into `steps` equal parameter
/// steps, and each step is flattened on its own (sampling/flatten.h: cubic
/// pieces by Levien's method, other degrees and rational pieces by convex
/// hull subdivision), so each stretch of polyline is within tol of its own
/// stretch of curve. steps >= 1, tol > 0.
[[nodiscard]] std::vector<std::vector<double>> flattenParams(const BezierChain& chain, std::uint32_t steps, double tol);

/// A circle of radius r sampled in n equal steps strays at most
/// |r| (1 - cos(π/n)) from its chords: the smallest n >= steps for which
/// that is at most tol.
[[nodiscard]] std::uint64_t circleStepsWithin(double radius, double tol, std::uint32_t steps) noexcept;

/// An estimate, meant to be generous, of how many polyline segments
/// flattenParams gives: per piece, the count uniform subdivision provably
/// needs, n(n-1)/8 · max|Δ²b| / m² <= tol, doubled, plus steps.
[[nodiscard]] std::uint64_t flattenedSegmentBound(const BezierChain& chain, std::uint32_t steps, double tol) noexcept;

}  // namespace swept
