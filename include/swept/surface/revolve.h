// Surfaces of revolution: a 2D profile turned about a coordinate axis.
#pragma once

#include <cstdint>

#include "swept/math/span.h"
#include "swept/sampling/curve_sample.h"
#include "swept/surface/surface.h"

namespace swept {

/// The axis a profile is revolved about.
enum class Axis { X, Y, Z };

/// Parameters of revolveProfile.
struct RevolveParams {
    std::uint32_t steps = 64;  ///< rings per full turn (>= 3 for a solid; >= 1 accepted)
    Axis axis = Axis::Y;
    Convention convention = Convention::Swept;
    bool uvs = true;  ///< texture coordinates (swept's convention only)
    UvMode uvMode = UvMode::ArcLength;
};

/// Revolves a profile (the xy of the samples) about an axis through the
/// origin, in `steps` rings at θ_j = 2π·j/steps, j = 0 .. steps-1, the last
/// ring connecting back to the first (no duplicate seam ring).
///
/// The profile's coordinates are read as (radius ρ, height h) and placed at
///   X(ρ, h, θ) = h·axis + ρ·(cos θ·a + sin θ·b),
/// a right-handed turn about the axis:
///   axis = y: (a, b) = (x, -z); the course's rule x' = x cos θ, z' = -x sin θ,
///             ρ = x, h = y (ring 0 is the profile itself);
///   axis = x: (a, b) = (y, z), ρ = y, h = x (ring 0 is the profile itself);
///   axis = z: (a, b) = (x, y), ρ = x, h = y (ring 0 is the profile turned up
///             into the xz-plane, so a profile drawn as (radius, height)
///             stands along z).
///
/// Normals are the profile's normals (the left normal of the tangent in the
/// (ρ, h) plane) turned with the ring. Swept's convention orients them out of
/// the enclosed volume: their sign makes sum ρ·(n·e_ρ) ds positive, which by
/// the divergence theorem (field (ρ e_ρ)/2, divergence 1) is the sign of
/// the volume for a closed profile, and "away from the axis" for an open one.
/// The course's convention always negates the left normal, which is outward
/// for its profiles (at negative x, running downward).
///
/// Returns `closed` for a closed profile or one that starts and ends on the
/// axis (poles); a profile that crosses the axis gives a self-intersecting
/// surface, which the mesh checks report.
template <class Real>
[[nodiscard]] SurfaceMesh<Real> revolveProfile(Span<const CurveSample> profile, const RevolveParams& params);

/// Where revolveProfile places a profile point (its xy) on ring j of
/// `rings`: X(ρ, h, θ_j) above, with (ρ, h) read from the point as the
/// axis says. Ring 0 is where a profile is drawn on its surface.
[[nodiscard]] Point3 placeOnRevolution(const Point3& profilePoint, Axis axis, std::uint32_t ring = 0,
                                       std::uint32_t rings = 1) noexcept;

/// revolveProfile into an existing mesh, reusing the capacity of its arrays
/// (no allocation and no page faults when it was as large before): for
/// rebuilding a surface again and again, as an editor does while a control
/// point is dragged.
template <class Real>
void revolveProfileInto(Span<const CurveSample> profile, const RevolveParams& params, SurfaceMesh<Real>& out);

}  // namespace swept
