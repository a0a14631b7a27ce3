#include "swept/view/pick.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "swept/view/control_handles.h"

namespace swept {

std::optional<Pick> pickControlPoint(const SwpModel& model, const OrbitCamera& camera, glm::dvec2 pointer,
                                     Viewport viewport, double radiusPixels, const std::vector<bool>* visible,
                                     const PointPlacement& place) {
    // Every point in reach, with its distance and depth.
    std::vector<Pick> candidates;
    double nearest = radiusPixels;
    for (std::size_t o = 0; o < model.objects.size(); ++o) {
        if (visible && o < visible->size() && !(*visible)[o]) continue;
        const std::vector<Point3> points = handlesOf(model.objects[o]);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Point3 drawn = place ? place(o, points[i]) : points[i];
            const ScreenPoint s = projectToScreen(camera, drawn, viewport.width, viewport.height);
            if (!(s.depth > 0.0)) continue;
            const double d = glm::length(s.pixel - pointer);
            if (!(d <= radiusPixels)) continue;
            candidates.push_back({{o, i}, d, s.depth});
            if (d < nearest) nearest = d;
        }
    }
    // Of the (near) ties for the nearest, the one closest to the eye.
    std::optional<Pick> best;
    for (const Pick& c : candidates) {
        if (c.pixelDistance > nearest + kPickTiePixels) continue;
        if (!best || c.depth < best->depth) best = c;
    }
    return best;
}

std::optional<Point3> intersect(const Ray& ray, const Plane& plane) noexcept {
    const double denom = glm::dot(ray.direction, plane.normal);
    if (std::abs(denom) < 1e-12) return std::nullopt;
    const double s = glm::dot(plane.point - ray.origin, plane.normal) / denom;
    if (!(s > 0.0) || !std::isfinite(s)) return std::nullopt;
    return ray.origin + s * ray.direction;
}

namespace {

/// sin(6 degrees) ~ 0.1: below that a plane is seen edge-on and a pixel of
/// pointer motion would move the point arbitrarily far.
constexpr double kMinGrazing = 0.1;

}  // namespace

Plane dragPlane(const OrbitCamera& camera, const Point3& original, bool planar) noexcept {
    const Vec3 forward = camera.forward();
    if (planar && std::abs(forward.z) >= kMinGrazing) return {Point3{original.x, original.y, 0.0}, Vec3{0.0, 0.0, 1.0}};
    return {original, forward};
}

std::optional<Point3> dragPoint(const OrbitCamera& camera, const Point3& original, glm::dvec2 from, glm::dvec2 to,
                                Viewport viewport, bool planar) noexcept {
    const Plane plane = dragPlane(camera, original, planar);
    const auto a = intersect(rayThroughPixel(camera, from.x, from.y, viewport.width, viewport.height), plane);
    const auto b = intersect(rayThroughPixel(camera, to.x, to.y, viewport.width, viewport.height), plane);
    if (!a || !b) return std::nullopt;
    Point3 p = original + (*b - *a);
    if (planar) p.z = 0.0;
    return p;
}

std::optional<Point3> dragPlacedPoint(const OrbitCamera& camera, const Point3& original,
                                      const std::function<Point3(const Point3&)>& place, glm::dvec2 from, glm::dvec2 to,
                                      Viewport viewport) {
    const Point3 drawn = place(original);
    const Vec3 e1 = place(original + Vec3(1.0, 0.0, 0.0)) - drawn, e2 = place(original + Vec3(0.0, 1.0, 0.0)) - drawn;
    const Vec3 normal = glm::cross(e1, e2);
    const double area = glm::length(normal);
    if (!(area > 0.0)) return std::nullopt;
    const Vec3 forward = camera.forward();
    const Plane plane =
        std::abs(glm::dot(forward, normal)) >= kMinGrazing * area ? Plane{drawn, normal / area} : Plane{drawn, forward};
    const auto a = intersect(rayThroughPixel(camera, from.x, from.y, viewport.width, viewport.height), plane);
    const auto b = intersect(rayThroughPixel(camera, to.x, to.y, viewport.width, viewport.height), plane);
    if (!a || !b) return std::nullopt;
    // The motion in the plane's own coordinates: the least-squares solution
    // of u e1 + v e2 = d (exact where the plane is the placement's).
    const Vec3 d = *b - *a;
    const double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2);
    const double det = g11 * g22 - g12 * g12;
    if (!(det > 0.0)) return std::nullopt;
    const double r1 = glm::dot(e1, d), r2 = glm::dot(e2, d);
    Point3 p = original + Vec3((g22 * r1 - g12 * r2) / det, (g11 * r2 - g12 * r1) / det, 0.0);
    p.z = 0.0;
    return p;
}

}  // namespace swept
