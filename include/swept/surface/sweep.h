// Generalized cylinders: a 2D profile swept along a curve's frames.
#pragma once

#include <cstdint>

#include "swept/frame/frame.h"
#include "swept/math/span.h"
#include "swept/sampling/curve_sample.h"
#include "swept/surface/surface.h"

namespace swept {

/// Parameters of sweepAlong.
struct SweepParams {
    Convention convention = Convention::Swept;
    bool uvs = true;  ///< texture coordinates (swept's convention only)
    UvMode uvMode = UvMode::ArcLength;
    /// Planar caps on both ends where a closed profile is swept along an open
    /// sweep (swept's convention only): the profile's region (fillContours,
    /// non-zero winding) in the first and the last frame, sharing the end
    /// rings' vertices, facing -T and +T, so that the surface is closed.
    bool caps = false;
};

/// Sweeps a profile (the xy of the samples) along a sequence of frames: one
/// ring per frame, profile point (x, y) placed at V + x·N + y·B (the course's
/// matrix [N B T V], reference README §8.7).
///
/// Normal: the profile's left normal (m_x, m_y) placed the same way,
/// ±(m_x N + m_y B). With rotation-minimizing frames this is the exact
/// surface normal wherever the sweep does not fold (the frame turns only
/// about axes perpendicular to T, so ∂S/∂s stays parallel to T); where the
/// profile reaches beyond the sweep's radius of curvature the surface folds
/// and faces invert, which the mesh checks report.
///
/// Swept's convention chooses the sign that points away from the profile's
/// origin (sum p·n ds > 0 over the profile, i.e. outward for a closed profile
/// around the sweep curve, whichever way it runs), joins a closed profile
/// and a closed sweep (whose first and last frames agree) without duplicate
/// vertices, drops repeated rings, and splits normals at profile corners.
/// The course's convention negates the left normal and keeps every ring.
///
/// Returns `closed` when the profile closes and the sweep closes too (a
/// torus) or the ends are capped.
template <class Real>
[[nodiscard]] SurfaceMesh<Real> sweepAlong(Span<const CurveSample> profile, Span<const Frame> sweep,
                                           const SweepParams& params);

/// Where sweepAlong places a profile point (its xy) in a frame:
/// V + x·N + y·B. The first frame's is where a profile is drawn on its surface.
[[nodiscard]] inline Point3 placeInFrame(const Point3& profilePoint, const Frame& frame) noexcept {
    return frame.origin + profilePoint.x * frame.normal + profilePoint.y * frame.binormal;
}

/// sweepAlong into an existing mesh, reusing the capacity of its arrays
/// (see revolveProfileInto).
template <class Real>
void sweepAlongInto(Span<const CurveSample> profile, Span<const Frame> sweep, const SweepParams& params,
                    SurfaceMesh<Real>& out);

}  // namespace swept
