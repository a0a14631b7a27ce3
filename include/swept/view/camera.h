// The orbit camera shared by headless renders and the viewer: pure math, no GL.
//
// The camera looks at `target` from a point on a sphere of radius `distance`
// around it. Azimuth turns about the world's up axis (+y, the axis the course's
// surfaces of revolution stand on); elevation tilts towards it. At azimuth 0 and
// elevation 0 the camera sits on +z looking down -z, the course's default view.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "swept/math/box.h"
#include "swept/math/vec.h"

namespace swept {

/// A ray origin + s * direction, s >= 0; direction has unit length.
struct Ray {
    Point3 origin{0.0};
    Vec3 direction{0.0, 0.0, -1.0};
};

struct OrbitCamera {
    Point3 target{0.0};
    double distance = 5.0;
    double azimuthDeg = 0.0;    ///< about +y, counter-clockwise seen from above
    double elevationDeg = 0.0;  ///< in [-89.9, 89.9]: never looks straight down the up axis
    double fovyDeg = 35.0;      ///< vertical field of view
    /// Parallel projection: the view is as high as the perspective view is at
    /// the target's depth, 2 distance tan(fovy / 2), whatever the distance.
    bool orthographic = false;

    [[nodiscard]] Point3 eye() const noexcept;
    /// Unit vectors of the view: forward (eye to target), right and up.
    [[nodiscard]] Vec3 forward() const noexcept;
    [[nodiscard]] Vec3 right() const noexcept;
    [[nodiscard]] Vec3 up() const noexcept;

    [[nodiscard]] glm::dmat4 view() const noexcept;
    /// Perspective projection; near and far planes bracket the target's
    /// neighbourhood (distance / 100 to distance * 100). Orthographic: from
    /// distance * 100 behind the eye to as far in front of it.
    [[nodiscard]] glm::dmat4 projection(double aspect) const noexcept;
    /// Half the height of the view at the target's depth: distance tan(fovy / 2).
    [[nodiscard]] double halfHeightAtTarget() const noexcept;
};

/// Turns the camera about its target by the given angles (degrees); the
/// elevation is clamped, the azimuth wraps to [0, 360).
void orbit(OrbitCamera& camera, double deltaAzimuthDeg, double deltaElevationDeg) noexcept;

/// Moves target and eye together in the view plane so that a point at the
/// target's depth follows the pointer by (dx, dy) pixels (y down, as window
/// systems count) in a viewport `viewportHeight` pixels high.
void pan(OrbitCamera& camera, double dxPixels, double dyPixels, double viewportHeight) noexcept;

/// Divides the distance by `factor` (> 1 moves closer).
void zoom(OrbitCamera& camera, double factor) noexcept;

/// A camera at the given angles whose view holds the whole box (its bounding
/// sphere fits both the vertical and the horizontal field of view), with
/// `margin` (a fraction, 0.05 = 5 %) to spare. An empty box frames the unit cube.
[[nodiscard]] OrbitCamera frameBox(const Box3& box, double azimuthDeg, double elevationDeg, double aspect,
                                   double margin = 0.05, double fovyDeg = 35.0) noexcept;

/// The ray from the eye through pixel (x, y) of a width x height viewport
/// (pixel centres at half-integers, y down).
[[nodiscard]] Ray rayThroughPixel(const OrbitCamera& camera, double x, double y, double width, double height) noexcept;

/// Where a world point lands: pixel coordinates (y down) and its distance
/// along the view direction (negative behind the eye).
struct ScreenPoint {
    glm::dvec2 pixel{0.0};
    double depth = 0.0;
};
[[nodiscard]] ScreenPoint projectToScreen(const OrbitCamera& camera, const Point3& p, double width,
                                          double height) noexcept;

}  // namespace swept
