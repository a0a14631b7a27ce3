// Rotation-minimizing frames by the double reflection method.
//
// W. Wang, B. Jüttler, D. Zheng, Y. Liu, "Computation of Rotation Minimizing
// Frames", ACM Transactions on Graphics 27(1), article 2, 2008.
#pragma once

#include <optional>
#include <vector>

#include "swept/frame/frame.h"

namespace swept {

/// How the first normal of rotationMinimizingFrames was chosen.
enum class InitialFrameRule {
    Given,            ///< from RmfParams::initialNormal (the model's up=)
    PlanarXY,         ///< the curve lies in the plane z = 0: N = z × T, so B = +z
    PrincipalNormal,  ///< the principal normal where the curve first bends, carried back
    AxisFallback,     ///< a straight line: see axisPerpendicular()
};

/// Parameters of rotationMinimizingFrames.
struct RmfParams {
    /// Direction for the first normal (made perpendicular to the first tangent).
    std::optional<Vec3> initialNormal;
    /// For a curve that closes smoothly (closesSmoothly() within 1e-9 of its
    /// extent in position and 1e-9 in tangent), spread the leftover twist.
    bool closeLoops = true;
};

/// Result of rotationMinimizingFrames.
struct RmfFrames {
    std::vector<Frame> frames;
    InitialFrameRule rule = InitialFrameRule::AxisFallback;
    bool closed = false;     ///< the twist was spread and the last frame equals the first
    double twist = 0.0;      ///< the spread angle, radians (the frame's holonomy on the loop)
    std::size_t anchor = 0;  ///< the sample whose normal the rule fixed (the first bend, or 0)
};

/// Rotation-minimizing frames: the normal is carried from sample to sample
/// with no rotation about the tangent. Each step reflects the frame in the
/// plane bisecting the chord x_{i+1} - x_i, then in the plane that takes the
/// reflected tangent onto t_{i+1} (Wang et al. 2008, Algorithm "double
/// reflection"; fourth-order accurate in the sample spacing).
///
/// The first frame does not depend on how the curve is placed in space: its
/// normal is the principal normal (toward the centre of curvature) at the
/// first sample where the curve bends (curvature above 1e-8 of 1/extent),
/// carried back unchanged along a straight start. Exceptions, in this order:
/// an explicit initial normal; a curve lying in the plane z = 0, which gets
/// B = +z as in the course; a straight line, which has no geometry to choose
/// by and uses axisPerpendicular(T_0).
///
/// On a loop that closes smoothly, the frames of an RMF generally do not
/// meet (the angle between last and first normal is the loop's holonomy).
/// That angle α is spread over the curve by arc length, frame i turned by
/// α·s_i/S, and the last frame is then set equal to the first, exactly.
[[nodiscard]] RmfFrames rotationMinimizingFrames(Span<const CurveSample> samples, const RmfParams& params = {});

/// One double-reflection step: the normal at sample b given the normal r at
/// sample a (positions xa, xb; unit tangents ta, tb).
[[nodiscard]] Vec3 doubleReflect(const Vec3& r, const Point3& xa, const Vec3& ta, const Point3& xb,
                                 const Vec3& tb) noexcept;

}  // namespace swept
