// Picking control points under the pointer and dragging them: pure math over
// the orbit camera, no GL.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>

#include "swept/scene/swp_model.h"
#include "swept/view/camera.h"

namespace swept {

/// One control point of a model: objects[object].points[point].
struct PointRef {
    std::size_t object = 0;
    std::size_t point = 0;

    [[nodiscard]] friend bool operator==(const PointRef& a, const PointRef& b) noexcept {
        return a.object == b.object && a.point == b.point;
    }
    [[nodiscard]] friend bool operator!=(const PointRef& a, const PointRef& b) noexcept { return !(a == b); }
};

/// A viewport in pixels (y down, pixel centres at half-integers).
struct Viewport {
    double width = 1.0;
    double height = 1.0;
};

/// What pickControlPoint found.
struct Pick {
    PointRef ref;
    double pixelDistance = 0.0;  ///< from the pointer to the point's projection
    double depth = 0.0;          ///< along the view direction
};

/// Two projections closer than this (pixels) to the pointer count as a tie,
/// which the point nearer the eye wins.
inline constexpr double kPickTiePixels = 0.5;

/// Where an object's point is drawn, for the points not drawn where they
/// are (a profile on its surface: view/scene_draw.h profilePlacement).
using PointPlacement = std::function<Point3(std::size_t object, const Point3& point)>;

/// The control point whose projection is nearest to `pointer`, within
/// `radiusPixels`; of those whose distances are within kPickTiePixels of the
/// nearest, the one with the smallest depth. Points behind the eye are never
/// picked. `visible` (optional, one flag per object) leaves hidden objects
/// out; `place` (optional) says where each point is drawn. nullopt when no
/// point is close enough.
[[nodiscard]] std::optional<Pick> pickControlPoint(const SwpModel& model, const OrbitCamera& camera, glm::dvec2 pointer,
                                                   Viewport viewport, double radiusPixels,
                                                   const std::vector<bool>* visible = nullptr,
                                                   const PointPlacement& place = {});

/// A plane through `point` with unit `normal`.
struct Plane {
    Point3 point{0.0};
    Vec3 normal{0.0, 0.0, 1.0};
};

/// Where the ray meets the plane: origin + s·direction with s > 0; nullopt
/// when the ray is parallel to the plane or points away from it.
[[nodiscard]] std::optional<Point3> intersect(const Ray& ray, const Plane& plane) noexcept;

/// The plane a point is dragged in: for 3D points the plane through
/// `original` facing the camera (normal = the view direction); for points
/// of planar curves (`planar`), z = 0, unless the view looks at that plane
/// almost edge-on (less than about 6 degrees), where the view plane is used
/// and the result projected onto z = 0.
[[nodiscard]] Plane dragPlane(const OrbitCamera& camera, const Point3& original, bool planar) noexcept;

/// The new position of a point grabbed at pixel `from` and moved to pixel
/// `to`: original + (hit(to) - hit(from)), with both hits on dragPlane, so
/// the point keeps its offset from the pointer. Planar points keep z = 0
/// exactly. nullopt when either ray misses the plane (the caller keeps the
/// last position).
[[nodiscard]] std::optional<Point3> dragPoint(const OrbitCamera& camera, const Point3& original, glm::dvec2 from,
                                              glm::dvec2 to, Viewport viewport, bool planar) noexcept;

/// dragPoint for a point of a planar curve drawn through an affine map
/// `place` of its plane (a profile on its surface): the drawn point moves in
/// the plane `place` maps z = 0 to (the view plane where that is seen
/// almost edge-on), and the point by the map's inverse, so it stays under
/// the pointer and keeps z = 0 exactly.
[[nodiscard]] std::optional<Point3> dragPlacedPoint(const OrbitCamera& camera, const Point3& original,
                                                    const std::function<Point3(const Point3&)>& place, glm::dvec2 from,
                                                    glm::dvec2 to, Viewport viewport);

}  // namespace swept
