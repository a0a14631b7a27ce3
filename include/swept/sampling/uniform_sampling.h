// Sampling at uniform parameter steps per piece: the course's semantics.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "swept/curve/circle.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/sampling/curve_sample.h"

namespace swept {

/// Number of samples sampleUniform gives: pieces·steps + 1.
[[nodiscard]] constexpr std::uint64_t uniformSampleCount(std::uint64_t pieces, std::uint64_t steps) noexcept {
    return pieces * steps + 1;
}

/// Samples a piecewise cubic at t = s/steps, s = 0 .. steps-1, on each piece,
/// then at the end of the last piece: pieces·steps + 1 samples (reference
/// README §6.4 and §8.1). Joints are not repeated; a joint carries the
/// derivatives of the piece that starts there. steps >= 1.
///
/// Each piece is evaluated from a table of Bernstein weights for the steps
/// parameters, computed once, so the end points of every piece are exact
/// (weights 1, 0, 0, 0 at t = 0) and no sample allocates.
[[nodiscard]] std::vector<CurveSample> sampleUniform(const PiecewiseCubic& curve, std::uint32_t steps);

/// Samples a circle at θ_i = 2π·i/steps, i = 0 .. steps: steps + 1 samples
/// with the first and last exactly equal (the angles are reduced exactly,
/// math/turn.h). The tangent is the direction of travel (-sin θ, cos θ, 0),
/// reversed for a negative radius; a zero radius keeps (-sin θ, cos θ, 0).
[[nodiscard]] std::vector<CurveSample> sampleCircle(const Circle& circle, std::uint32_t steps);

/// Unit direction of travel from derivatives at a point: d1 if it does not
/// vanish, else ±d2 (+ leaving the point, - arriving at it), else d3.
/// A derivative vanishes when its infinity norm is at most `zero`.
/// nullopt when all three vanish (the curve stands still there).
[[nodiscard]] std::optional<Vec3> travelDirection(const Vec3& d1, const Vec3& d2, const Vec3& d3, bool arriving,
                                                  double zero) noexcept;

/// Gives the samples whose tangent could not be determined (known[i] == 0:
/// the curve stood still there) the tangent of the nearest sample that has
/// one, first backward then forward; a curve that never moves keeps +x.
void fillMissingTangents(std::vector<CurveSample>& samples, const std::vector<char>& known);

}  // namespace swept
