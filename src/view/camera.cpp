#include "swept/view/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

namespace swept {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxElevationDeg = 89.9;

double radians(double degrees) noexcept { return degrees * (kPi / 180.0); }

}  // namespace

Vec3 OrbitCamera::forward() const noexcept {
    // The eye sits at target - distance * forward.
    const double az = radians(azimuthDeg);
    const double el = radians(elevationDeg);
    return -Vec3{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}

Vec3 OrbitCamera::right() const noexcept {
    const double az = radians(azimuthDeg);
    return {std::cos(az), 0.0, -std::sin(az)};
}

Vec3 OrbitCamera::up() const noexcept { return glm::cross(right(), forward()); }

Point3 OrbitCamera::eye() const noexcept { return target - distance * forward(); }

glm::dmat4 OrbitCamera::view() const noexcept { return glm::lookAt(eye(), target, up()); }

double OrbitCamera::halfHeightAtTarget() const noexcept { return distance * std::tan(0.5 * radians(fovyDeg)); }

glm::dmat4 OrbitCamera::projection(double aspect) const noexcept {
    if (orthographic) {
        const double h = halfHeightAtTarget(), w = h * aspect;
        return glm::ortho(-w, w, -h, h, -distance * 100.0, distance * 100.0);
    }
    return glm::perspective(radians(fovyDeg), aspect, distance / 100.0, distance * 100.0);
}

void orbit(OrbitCamera& camera, double deltaAzimuthDeg, double deltaElevationDeg) noexcept {
    camera.azimuthDeg = std::fmod(camera.azimuthDeg + deltaAzimuthDeg, 360.0);
    if (camera.azimuthDeg < 0.0) camera.azimuthDeg += 360.0;
    camera.elevationDeg = std::clamp(camera.elevationDeg + deltaElevationDeg, -kMaxElevationDeg, kMaxElevationDeg);
}

void pan(OrbitCamera& camera, double dxPixels, double dyPixels, double viewportHeight) noexcept {
    if (!(viewportHeight > 0.0)) return;
    // World units per pixel at the target's depth.
    const double scale = 2.0 * camera.distance * std::tan(0.5 * radians(camera.fovyDeg)) / viewportHeight;
    // Dragging right moves the scene right: the camera moves left.
    camera.target += scale * (-dxPixels * camera.right() + dyPixels * camera.up());
}

void zoom(OrbitCamera& camera, double factor) noexcept {
    if (!(factor > 0.0) || !std::isfinite(factor)) return;
    camera.distance = std::clamp(camera.distance / factor, 1e-9, 1e12);
}

OrbitCamera frameBox(const Box3& box, double azimuthDeg, double elevationDeg, double aspect, double margin,
                     double fovyDeg) noexcept {
    Box3 b = box;
    if (b.empty()) {
        b.lo = Point3{-1.0};
        b.hi = Point3{1.0};
    }
    OrbitCamera camera;
    camera.target = b.center();
    camera.fovyDeg = fovyDeg;
    orbit(camera, azimuthDeg, elevationDeg);
    double radius = 0.5 * glm::length(b.hi - b.lo);
    if (!(radius > 0.0)) radius = 1.0;  // a single point
    const double halfY = 0.5 * radians(fovyDeg);
    const double halfX = std::atan(std::tan(halfY) * (aspect > 0.0 ? aspect : 1.0));
    const double half = std::min(halfX, halfY);
    camera.distance = radius * (1.0 + margin) / std::sin(half);
    return camera;
}

Ray rayThroughPixel(const OrbitCamera& camera, double x, double y, double width, double height) noexcept {
    const double tanY = std::tan(0.5 * radians(camera.fovyDeg));
    const double aspect = height > 0.0 ? width / height : 1.0;
    // Normalized device coordinates of the pixel, y up.
    const double ndcX = width > 0.0 ? 2.0 * x / width - 1.0 : 0.0;
    const double ndcY = height > 0.0 ? 1.0 - 2.0 * y / height : 0.0;
    if (camera.orthographic) {
        // Parallel rays from the eye's plane.
        const double h = camera.halfHeightAtTarget();
        return {camera.eye() + ndcX * h * aspect * camera.right() + ndcY * h * camera.up(), camera.forward()};
    }
    const Vec3 d = camera.forward() + ndcX * tanY * aspect * camera.right() + ndcY * tanY * camera.up();
    return {camera.eye(), glm::normalize(d)};
}

ScreenPoint projectToScreen(const OrbitCamera& camera, const Point3& p, double width, double height) noexcept {
    const Vec3 rel = p - camera.eye();
    const double depth = glm::dot(rel, camera.forward());
    const double tanY = std::tan(0.5 * radians(camera.fovyDeg));
    const double aspect = height > 0.0 ? width / height : 1.0;
    if (camera.orthographic) {
        const double h = camera.halfHeightAtTarget();
        const double ndcX = glm::dot(rel, camera.right()) / (h * aspect);
        const double ndcY = glm::dot(rel, camera.up()) / h;
        return {{0.5 * (ndcX + 1.0) * width, 0.5 * (1.0 - ndcY) * height}, depth};
    }
    if (depth == 0.0) return {{0.0, 0.0}, 0.0};
    const double ndcX = glm::dot(rel, camera.right()) / (depth * tanY * aspect);
    const double ndcY = glm::dot(rel, camera.up()) / (depth * tanY);
    return {{0.5 * (ndcX + 1.0) * width, 0.5 * (1.0 - ndcY) * height}, depth};
}

}  // namespace swept
