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
    /// How far the profile turns, in full turns: 1 for a whole revolution,
    /// 0.25 for a quarter; negative turns the other way (clockwise about the
    /// axis). A fraction that is a whole number of degrees (turns·360
    /// integral) is placed exactly like cosSinTurn places its angles. Swept's
    /// convention only; the course's always turns once.
    double turns = 1.0;
    /// An axis of any direction through the origin (non-zero; swept's
    /// convention only): the profile is revolved as about z, (ρ, h) = (x,
    /// y), and the whole surface is then turned rigidly so that z goes to
    /// the direction: z -> d, x -> a (x made perpendicular to d, or y where x
    /// is along d), y -> d × a. Zero: `axis` decides.
    Vec3 direction{0.0};
    /// Rise along the axis per full turn (a screw): ring j stands pitch·|θ_j|/2π
    /// higher, whichever way it turns. 0 for a revolution.
    double pitch = 0.0;
    /// Planar caps at both ends where a closed profile turns less than a
    /// whole turn or along a screw: the profile's region (fillContours,
    /// non-zero winding) in the first and the last ring, sharing their
    /// vertices, facing back along the turn and forward, so that the surface
    /// is closed.
    bool caps = false;
};

/// Whether a revolution of these parameters comes back to its first ring (a
/// whole turn without pitch in swept's convention, or the course's).
[[nodiscard]] bool revolutionWraps(const RevolveParams& params) noexcept;

/// The number of rings of a revolution: `steps` for one that wraps, else
/// ceil(steps·|turns|) + 1 (at least 2), saturated at 2^32 - 1.
[[nodiscard]] std::uint64_t revolutionRings(const RevolveParams& params) noexcept;

/// Revolves a profile (the xy of the samples) about an axis through the
/// origin, in `steps` rings at θ_j = 2π·j/steps, j = 0 .. steps-1, the last
/// ring connecting back to the first (no duplicate seam ring). A partial
/// turn or a screw (params.turns, params.pitch) has b = ceil(steps·|turns|)
/// bands instead, rings j = 0 .. b at θ_j = 2π·turns·j/b, raised by
/// pitch·|θ_j|/2π along the axis, open at both ends unless capped.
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
/// Along a screw the surface X(s, θ) rises by c = dh/dθ = ±pitch/2π, and
/// the normal is the exact one, ±(∂X/∂s × ∂X/∂θ) normalised: with (ρ', h')
/// the profile's unit tangent, ρ ρ' axis - c ρ' e_⊥ - ρ h' e_ρ, which
/// for c = 0 is ρ times the turned profile normal. Points on the axis are
/// poles only when nothing rises (a screw's axis points trace a segment).
///
/// Returns `closed` for a closed profile that wraps or is capped, or one
/// that starts and ends on the axis (poles) and wraps; a profile that
/// crosses the axis gives a self-intersecting surface, which the mesh
/// checks report.
template <class Real>
[[nodiscard]] SurfaceMesh<Real> revolveProfile(Span<const CurveSample> profile, const RevolveParams& params);

/// Where revolveProfile places a profile point (its xy) on ring j of
/// `rings`: X(ρ, h, θ_j) above, with (ρ, h) read from the point as the
/// axis says. Ring 0 is where a profile is drawn on its surface.
[[nodiscard]] Point3 placeOnRevolution(const Point3& profilePoint, Axis axis, std::uint32_t ring = 0,
                                       std::uint32_t rings = 1) noexcept;

/// The rotation RevolveParams::direction applies, as its columns (a, d × a,
/// d): where x, y and z of a revolution about z go.
struct AxisTurn {
    Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    [[nodiscard]] Vec3 operator()(const Vec3& v) const noexcept { return v.x * x + v.y * y + v.z * z; }
};
[[nodiscard]] AxisTurn axisTurnTo(const Vec3& direction) noexcept;

/// placeOnRevolution about an axis of any direction (RevolveParams::direction).
[[nodiscard]] Point3 placeOnRevolution(const Point3& profilePoint, const Vec3& direction, std::uint32_t ring = 0,
                                       std::uint32_t rings = 1) noexcept;

/// revolveProfile into an existing mesh, reusing the capacity of its arrays
/// (no allocation and no page faults when it was as large before): for
/// rebuilding a surface again and again, as an editor does while a control
/// point is dragged.
template <class Real>
void revolveProfileInto(Span<const CurveSample> profile, const RevolveParams& params, SurfaceMesh<Real>& out);

}  // namespace swept
