// The orbit camera shared by headless renders and the viewer: pure math, no GL.
//
// The camera looks at `target` from a point on a sphere of radius `distance`
// around it. Azimuth turns about the world's up axis (+y by default, the axis
// the course's surfaces of revolution stand on, or +z); elevation tilts
// towards it. With +y up, at azimuth 0 and elevation 0 the camera sits on +z
// looking down -z, the course's default view; with +z up it sits on -y
// looking down +y (the same view turned so that +z is up and +x right).
#pragma once

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "swept/math/box.h"
#include "swept/math/up_axis.h"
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
    double azimuthDeg = 0.0;    ///< about the up axis, counter-clockwise seen from above
    double elevationDeg = 0.0;  ///< in [-90, 90]; orbit() keeps it in [-89.9, 89.9]
    double fovyDeg = 35.0;      ///< vertical field of view
    UpAxis upAxis = UpAxis::Y;
    /// Parallel projection: the view is as high as the perspective view is at
    /// the target's depth, 2 distance tan(fovy / 2), whatever the distance.
    bool orthographic = false;
    /// Clip planes as distances from the eye along the view; both 0 (the
    /// default) brackets the target (see projection()). fitBox sets them
    /// around the box it fits.
    double nearPlane = 0.0, farPlane = 0.0;

    [[nodiscard]] Point3 eye() const noexcept;
    /// Unit vectors of the view: forward (eye to target), right and up.
    [[nodiscard]] Vec3 forward() const noexcept;
    [[nodiscard]] Vec3 right() const noexcept;
    [[nodiscard]] Vec3 up() const noexcept;

    [[nodiscard]] glm::dmat4 view() const noexcept;
    /// Perspective projection; unless nearPlane and farPlane are set, near
    /// and far planes bracket the target's neighbourhood (distance / 100 to
    /// distance * 100). Orthographic: by default from distance * 100 behind
    /// the eye to as far in front of it.
    [[nodiscard]] glm::dmat4 projection(double aspect) const noexcept;
    /// Half the height of the view at the target's depth: distance tan(fovy / 2).
    [[nodiscard]] double halfHeightAtTarget() const noexcept;
};

/// The named views: azimuth and elevation in degrees (the same for either
/// up axis): front (0, 0), side (90, 0: from +x), top (0, 90: straight down
/// the up axis) and iso (45, atan(1/sqrt 2) = 35.26: the cube's diagonal).
struct NamedView {
    const char* name;
    double azimuthDeg, elevationDeg;
};
inline constexpr NamedView kNamedViews[] = {
    {"front", 0.0, 0.0},
    {"side", 90.0, 0.0},
    {"top", 0.0, 90.0},
    {"iso", 45.0, 35.264389682754654},
};

/// Turns the camera about its target by the given angles (degrees); the
/// elevation is clamped, the azimuth wraps to [0, 360). orbit, pan and zoom
/// return the clip planes to their defaults.
void orbit(OrbitCamera& camera, double deltaAzimuthDeg, double deltaElevationDeg) noexcept;

/// Moves target and eye together in the view plane so that a point at the
/// target's depth follows the pointer by (dx, dy) pixels (y down, as window
/// systems count) in a viewport `viewportHeight` pixels high.
void pan(OrbitCamera& camera, double dxPixels, double dyPixels, double viewportHeight) noexcept;

/// Divides the distance by `factor` (> 1 moves closer).
void zoom(OrbitCamera& camera, double factor) noexcept;

/// Magnifies the picture by `factor` (> 1 enlarges) about its centre,
/// exactly: narrows the field of view, tan(fovy'/2) = tan(fovy/2) / factor,
/// so every projected point moves `factor` times as far from the centre
/// (perspective and orthographic alike). Ignores a factor that is not
/// positive and finite.
void zoomLens(OrbitCamera& camera, double factor) noexcept;

/// Moves the camera along its view direction (and, unless `keepTarget`,
/// sideways in the view plane) until the projection of the box's eight
/// corners spans `fill` (0.85 = 85 %) of the picture's limiting dimension,
/// centred in it; with `keepTarget` the target stays at the picture's centre
/// and the farthest corner reaches `fill` of the way to the nearer edge.
/// Orthographic cameras are fitted the same way (their size follows the
/// distance). The clip planes are set around the box (half its nearest
/// corner's depth to twice its farthest's; orthographic, a tenth of its
/// diagonal beyond both). An empty box fits the cube [-1, 1]^3.
void fitBox(OrbitCamera& camera, const Box3& box, double aspect, double fill = 0.85, bool keepTarget = false) noexcept;

/// A camera at the given angles whose view holds the whole box (its bounding
/// sphere fits both the vertical and the horizontal field of view), with
/// `margin` (a fraction, 0.05 = 5 %) to spare. An empty box frames the unit cube.
[[nodiscard]] OrbitCamera frameBox(const Box3& box, double azimuthDeg, double elevationDeg, double aspect,
                                   double margin = 0.05, double fovyDeg = 35.0) noexcept;

/// How a picture is framed: the command line's --view, --up, --ortho,
/// --target, --fit and --zoom.
struct CameraSetup {
    double azimuthDeg = 30.0;
    double elevationDeg = 20.0;  ///< clamped to [-90, 90]
    UpAxis up = UpAxis::Y;
    bool orthographic = false;
    /// The point at the picture's centre; by default the centre of the
    /// box's projection.
    std::optional<Point3> target;
    double fill = 0.85;  ///< share of the limiting dimension the box fills (fitBox)
    double zoom = 1.0;   ///< then magnified this much (zoomLens)
};

/// The camera of a picture of `box` on a viewport of this aspect: set up
/// from the angles, fitted (fitBox, keeping a given target), then zoomed.
[[nodiscard]] OrbitCamera placeCamera(const CameraSetup& setup, const Box3& box, double aspect) noexcept;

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
