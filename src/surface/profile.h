// Private to the surface generators: a profile curve made ready for meshing.
#pragma once

#include <vector>

#include "swept/math/span.h"
#include "swept/math/vec.h"
#include "swept/sampling/curve_sample.h"

namespace swept::detail {

/// A profile point with the two directions of travel through it.
struct ProfilePoint {
    Point2 position{0.0};
    Vec2 tangentIn{1.0, 0.0};
    Vec2 tangentOut{1.0, 0.0};
    double arcLength = 0.0;  ///< polyline length from the first point
    bool crease = false;     ///< tangentIn and tangentOut differ: two normals here
};

/// A 2D profile (xy of the samples) ready for meshing.
struct Profile {
    std::vector<ProfilePoint> points;
    bool closed = false;  ///< the last point connects back to the first
    double length = 0.0;  ///< total polyline length (including the closing edge)
    double extent = 0.0;  ///< infinity-norm size, for relative tolerances
};

/// Builds the profile. With `clean` (swept's convention) samples that repeat
/// the previous one are merged, a profile that ends where it starts is
/// closed (its last point dropped) and joints whose tangents differ are
/// marked as creases; without it every sample is kept as the course keeps it.
[[nodiscard]] Profile makeProfile(Span<const CurveSample> samples, bool clean);

/// Left normal (-t.y, t.x) of a direction, normalised.
[[nodiscard]] Vec2 leftNormal(const Vec2& t) noexcept;

}  // namespace swept::detail
