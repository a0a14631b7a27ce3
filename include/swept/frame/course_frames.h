// The frames of the MIT 6.837 course: a recursion seeded with binormal +z.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "swept/frame/frame.h"

namespace swept {

/// Parameters of courseFrames.
struct CourseFrameParams {
    /// The "previous binormal" of the first sample (the course uses +z).
    Vec3 seedBinormal{0.0, 0.0, 1.0};
    /// When set (the model's up=), the first normal is this direction made
    /// perpendicular to the first tangent, instead of coming from the seed.
    std::optional<Vec3> initialNormal;
    /// Spread the closing rotation of a loop along it (the course's extra credit).
    bool closeLoops = true;
};

/// Result of courseFrames.
struct CourseFrames {
    std::vector<Frame> frames;
    bool closed = false;        ///< the loop test passed and the correction was applied
    double closureAngle = 0.0;  ///< α, the rotation spread along a closed curve (radians)
    std::size_t fallbacks = 0;  ///< samples where B_{i-1} × T_i vanished (the course gives NaN)
};

/// Frames by the course's recursion (handout §4.2; reference README §8.3, §8.5):
///   N_i = normalize(B_{i-1} × T_i),  B_i = normalize(T_i × N_i),
/// with B_{-1} = seedBinormal. For curves in the xy-plane this keeps B = +z
/// and N = z × T, the left normal.
///
/// Loops: when the first and last samples agree in position and unit tangent
/// to the course's test (squared difference below 1e-8, its `approx`
/// helper), the mismatch α = atan2(N_0·B_{n-1}, N_0·N_{n-1}) is spread
/// linearly in sample index, frame i turned by α·i/(n-1) about its tangent, so
/// that the last frame equals the first.
///
/// Where the recursion breaks down (B_{i-1} parallel to T_i, e.g. a first
/// tangent along z, where the course's program writes NaN), the normal is
/// taken instead from seed +y, then +x for the first sample, and from the
/// previous normal made perpendicular to T_i later on; `fallbacks` counts
/// those samples. No frame is ever NaN.
[[nodiscard]] CourseFrames courseFrames(Span<const CurveSample> samples, const CourseFrameParams& params = {});

}  // namespace swept
