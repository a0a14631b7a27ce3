// Vector types of swept: glm's double-precision vectors, named by what they hold.
//
// The core computes in double precision; float appears only at the mesh/GPU
// boundary (see mesh/mesh.h). A point, a direction and a normal share one
// type here (glm::dvec3); the names of variables and members carry the
// meaning (`origin`, `tangent`, `normal`), as STYLE.md section 2 asks.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace swept {

using Point2 = glm::dvec2;
using Vec2 = glm::dvec2;
using Point3 = glm::dvec3;
using Vec3 = glm::dvec3;

/// Squared Euclidean length, |v|^2.
template <class V>
[[nodiscard]] constexpr double lengthSquared(const V& v) noexcept {
    return glm::dot(v, v);
}

/// Largest absolute coordinate, max_k |v_k| (the infinity norm).
[[nodiscard]] inline double maxAbs(const Vec3& v) noexcept {
    double m = v.x < 0 ? -v.x : v.x;
    const double ay = v.y < 0 ? -v.y : v.y;
    const double az = v.z < 0 ? -v.z : v.z;
    if (ay > m) m = ay;
    if (az > m) m = az;
    return m;
}

/// Lifts a point of the xy-plane to 3D with z = 0.
[[nodiscard]] constexpr Point3 lift(const Point2& p) noexcept { return {p.x, p.y, 0.0}; }

}  // namespace swept
