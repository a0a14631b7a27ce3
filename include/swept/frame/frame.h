// A moving frame: an origin on a curve with three orthonormal axes.
#pragma once

#include <cstddef>
#include <optional>

#include "swept/math/span.h"
#include "swept/math/vec.h"
#include "swept/sampling/curve_sample.h"

namespace swept {

/// Right-handed orthonormal frame at a curve point: binormal = tangent ×
/// normal, tangent = normal × binormal. A sweep places profile coordinate x
/// along `normal` and y along `binormal` (the course's matrix [N B T V]).
struct Frame {
    Point3 origin{0.0};
    Vec3 tangent{0.0, 0.0, 1.0};
    Vec3 normal{1.0, 0.0, 0.0};
    Vec3 binormal{0.0, 1.0, 0.0};
};

/// The frame turned by angle θ about its tangent:
///   N' = cos θ N + sin θ B,   B' = -sin θ N + cos θ B.
[[nodiscard]] Frame rotateAboutTangent(const Frame& f, double theta) noexcept;

/// Signed angle that turns unit vector `from` into unit vector `to` about
/// the unit axis `axis` (both assumed perpendicular to it), in (-π, π].
[[nodiscard]] double signedAngle(const Vec3& from, const Vec3& to, const Vec3& axis) noexcept;

/// Unit vector along the part of `v` perpendicular to the unit vector `t`,
/// normalize(v - (v·t) t); nullopt when v is parallel to t within 1e-9 rad.
[[nodiscard]] std::optional<Vec3> perpendicularUnit(const Vec3& v, const Vec3& t) noexcept;

/// How close the two ends of a sampled curve must be for it to count as a loop.
struct LoopTolerance {
    double position = 0.0;  ///< max |C(first) - C(last)| (infinity norm), model units
    double tangent = 0.0;   ///< max |T(first) - T(last)| (infinity norm)
};

/// Whether a sampled curve closes smoothly: the last sample is at the first
/// sample's position and arrives with the direction the first one leaves.
[[nodiscard]] bool closesSmoothly(Span<const CurveSample> samples, LoopTolerance tol) noexcept;

/// Infinity-norm extent of the samples about the first one (0 for < 2 samples).
[[nodiscard]] double sampleExtent(Span<const CurveSample> samples) noexcept;

}  // namespace swept

namespace swept {

/// A unit vector perpendicular to the unit vector t, built from the
/// coordinate axis along which t has its smallest component (ties: x, then
/// y). Depends on how t sits in space; used only where the geometry offers
/// nothing better.
[[nodiscard]] Vec3 axisPerpendicular(const Vec3& t) noexcept;

/// The frame with origin o, unit tangent t and a unit normal n ⟂ t; the
/// binormal is t × n.
[[nodiscard]] Frame frameFromNormal(const Point3& o, const Vec3& t, const Vec3& n) noexcept;

}  // namespace swept
