// The classical Frenet–Serret frame, for teaching and comparison.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "swept/frame/frame.h"

namespace swept {

/// Result of frenetFrames.
struct FrenetFrames {
    std::vector<Frame> frames;
    std::size_t fallbacks = 0;  ///< samples without curvature, whose normal was carried
};

/// Frenet frames: T = C'/|C'|, N = the part of C'' perpendicular to T,
/// normalised (toward the centre of curvature), B = T × N.
///
/// The Frenet frame is undefined where the curvature vanishes (straight
/// pieces, inflection points, cusps) and flips by 180° across an inflection
/// of a planar curve, which is why sweeps default to rotation-minimizing
/// frames. Fallback where the curvature is below 1e-8 of 1/extent: the
/// normal of the nearest earlier sample with curvature, made perpendicular to
/// T (for samples before the first bend, the first bend's normal); a
/// curve without any curvature uses `initialNormal` if given, else
/// axisPerpendicular(T_0), carried along the same way. Never NaN.
[[nodiscard]] FrenetFrames frenetFrames(Span<const CurveSample> samples,
                                        std::optional<Vec3> initialNormal = std::nullopt);

}  // namespace swept
