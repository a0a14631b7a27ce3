// Generalized cylinders: a 2D profile swept along a curve's frames.
#pragma once

#include <cstdint>
#include <vector>

#include "swept/frame/frame.h"
#include "swept/math/span.h"
#include "swept/sampling/curve_sample.h"
#include "swept/surface/surface.h"

namespace swept {

/// How the profile is shaped at one frame of a sweep: scaled about the
/// frame's origin, then turned about its tangent, with the rates at which
/// both change per unit arc length of the sweep (for the exact normal).
struct SweepShape {
    double scale = 1.0;  ///< > 0
    double scaleRate = 0.0;
    double twist = 0.0;  ///< radians, counter-clockwise from N towards B
    double twistRate = 0.0;
};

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
    /// One shape per frame (scale and twist along the sweep); empty for the
    /// profile as it is everywhere. Swept's convention only.
    Span<const SweepShape> shape;
    /// With a shape: the curvature vector dT/dσ of the sweep at each frame
    /// (the derivative of the unit tangent by arc length), which the exact
    /// normal of a scaled or twisted profile needs; empty for a straight
    /// sweep.
    Span<const Vec3> curvature;
};

/// Sweeps a profile (the xy of the samples) along a sequence of frames: one
/// ring per frame, profile point (x, y) placed at V + x·N + y·B (the course's
/// matrix [N B T V], reference README §8.7); with a shape, at V + s (x'·N +
/// y'·B) for (x', y') the point turned by the twist φ.
///
/// Shaped normal: for the surface S(u, σ) = V + s R(φ) p(u) along a
/// rotation-minimizing frame (N' = -κ_N T, B' = -κ_B T), with a = R(φ) p'
/// and r = R(φ) p,
///   ∂S/∂u = s a,   ∂S/∂σ = (1 - s r·κ) T + s' r + s φ' J r   (J r = (-r_y, r_x)),
/// so the normal is ± normalised(left(a) - (s' a×r + s φ' a·r) / (1 - s r·κ) T):
/// the profile's normal tilted along T where the profile grows, shrinks or
/// turns. Where 1 - s r·κ <= 0 the sweep folds and the untilted normal is
/// kept (the faces invert, which the mesh checks report).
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

/// sweepAlong of a profile with holes: the outer profile's tube, and for
/// each closed hole profile (inside it, in the same plane) a tube turned
/// inside out, facing into the hole, all with the same frames, shape and
/// uvs; caps fill the region inside the outer profile and outside the holes
/// (fillContours, even-odd), sharing every tube's end rings, so that a
/// capped tube with holes is closed (a pipe's wall, a profile with
/// windows). Without holes, or in the course's convention, sweepAlong.
template <class Real>
[[nodiscard]] SurfaceMesh<Real> sweepWithHoles(Span<const CurveSample> outer,
                                               Span<const std::vector<CurveSample>> holes, Span<const Frame> sweep,
                                               const SweepParams& params);

/// Where sweepAlong places a profile point (its xy) in a frame:
/// V + x·N + y·B. The first frame's is where a profile is drawn on its surface.
[[nodiscard]] inline Point3 placeInFrame(const Point3& profilePoint, const Frame& frame) noexcept {
    return frame.origin + profilePoint.x * frame.normal + profilePoint.y * frame.binormal;
}

/// The profile point (its xy) scaled and turned as `shape` says, still in
/// the profile's plane: s R(φ) (x, y).
[[nodiscard]] Point2 shapePoint(const Point2& p, const SweepShape& shape) noexcept;

/// sweepAlong into an existing mesh, reusing the capacity of its arrays
/// (see revolveProfileInto).
template <class Real>
void sweepAlongInto(Span<const CurveSample> profile, Span<const Frame> sweep, const SweepParams& params,
                    SurfaceMesh<Real>& out);

}  // namespace swept
