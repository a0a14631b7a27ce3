// How far the frames of rotationMinimizingFrames may turn from the exact
// rotation-minimizing frame of the curve they sample.
//
// The exact RMF carries its normal along the curve by parallel transport
// on the sphere of tangent directions: from one sample to the next it is
// the least rotation taking T_i to T_{i+1}, turned about T_{i+1} by the
// signed area that the tangent's path between them encloses with the great
// circle arc back (the holonomy of that loop; the sphere's curvature is 1).
// A double reflection step is the same least rotation turned by an angle
// of its own, which the step gives exactly. Their difference, summed along
// the curve, is the frames' error; the area is measured as a fan of
// spherical triangles through tangents inside the step, and what the fan
// leaves out is bounded from the tangent's turning rates.
#pragma once

#include <functional>
#include <vector>

#include "swept/frame/rotation_minimizing.h"

namespace swept {

/// Bounds over one step between samples, by whatever parameter the caller
/// measures the step in.
struct StepBounds {
    double length = 0.0;  ///< the step's parameter length h
    double turn = 0.0;    ///< >= |T'| over the step (T the unit tangent)
    double bend = 0.0;    ///< >= |T''| over the step
    double speed = 0.0;   ///< >= |C'| over the step
    /// The step's arc length, if known, within arcError; where it is not
    /// (arc < 0), a loop bounds it from its chord and turn.
    double arc = -1.0;
    double arcError = 0.0;
};

/// What rmfErrorBound finds.
struct RmfError {
    /// Per sample, a bound in radians on the angle about the tangent
    /// between the frame given and the exact RMF's (fixed at the same
    /// anchor sample, and on a loop spread as the frames spread theirs).
    std::vector<double> angle;
    /// On a loop: a bound on the exact spread angle (the loop's holonomy),
    /// and the polyline's length, which the curve's is at least.
    double spread = 0.0;
    double chordLength = 0.0;
};

/// The bound for `frames`, rotationMinimizingFrames of `samples` (smooth at
/// every sample: tangentIn equal to tangent), with `steps[i]` the bounds of
/// step i and `tangentAt(i, f)` the unit tangent at the fraction f in
/// (0, 1) of step i. `fanBudget` is the angle, in radians, that the fans'
/// neglected areas may add up to along the whole curve; each step gets a
/// share by its length and as many tangents inside it (up to 64) as meet
/// it. A planar curve's tangents keep to one great circle, which encloses
/// no area: `planar` makes those bounds exactly 0.
[[nodiscard]] RmfError rmfErrorBound(Span<const CurveSample> samples, const RmfFrames& frames,
                                     Span<const StepBounds> steps,
                                     const std::function<Vec3(std::size_t, double)>& tangentAt, double fanBudget,
                                     bool planar);

/// The signed solid angle of the spherical triangle of unit vectors a, b, c
/// (positive when they turn counter-clockwise seen from outside).
[[nodiscard]] double sphericalTriangleArea(const Vec3& a, const Vec3& b, const Vec3& c) noexcept;

}  // namespace swept
