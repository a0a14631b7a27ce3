#include "swept/view/pick.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "swept/view/control_handles.h"

namespace swept {

std::optional<Pick> pickControlPoint(const SwpModel& model, const OrbitCamera& camera, glm::dvec2 pointer,
                                     Viewport viewport, double radiusPixels, const std::vector<bool>* visible) {
    // Every point in reach, with its distance and depth.
    std::vector<Pick> candidates;
    double nearest = radiusPixels;
    for (std::size_t o = 0; o < model.objects.size(); ++o) {
        if (visible && o < visible->size() && !(*visible)[o]) continue;
        const std::vector<Point3> points = handlesOf(model.objects[o]);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const ScreenPoint s = projectToScreen(camera, points[i], viewport.width, viewport.height);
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

Plane dragPlane(const OrbitCamera& camera, const Point3& original, bool planar) noexcept {
    // sin(6 degrees) ~ 0.1: below that the z = 0 plane is seen edge-on and a
    // pixel of pointer motion would move the point arbitrarily far.
    constexpr double kMinGrazing = 0.1;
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

}  // namespace swept
