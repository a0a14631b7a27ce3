#include "swept/view/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "swept/math/constants.h"

namespace swept {

namespace {

constexpr double kMaxElevationDeg = 89.9;

double radians(double degrees) noexcept { return degrees * (kPi / 180.0); }

/// A direction of the +y-up camera in the world of `up`: with +z up, the
/// rotation (x, y, z) -> (x, -z, y) takes +y to +z, +z (the default eye) to
/// -y and keeps +x.
Vec3 toWorld(const Vec3& v, UpAxis up) noexcept { return up == UpAxis::Z ? Vec3{v.x, -v.z, v.y} : v; }

}  // namespace

Vec3 OrbitCamera::forward() const noexcept {
    // The eye sits at target - distance * forward.
    const double az = radians(azimuthDeg);
    const double el = radians(elevationDeg);
    return toWorld(-Vec3{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)}, upAxis);
}

Vec3 OrbitCamera::right() const noexcept {
    // Independent of the elevation, so straight down (top view) is defined too.
    const double az = radians(azimuthDeg);
    return toWorld({std::cos(az), 0.0, -std::sin(az)}, upAxis);
}

Vec3 OrbitCamera::up() const noexcept { return glm::cross(right(), forward()); }

Point3 OrbitCamera::eye() const noexcept { return target - distance * forward(); }

glm::dmat4 OrbitCamera::view() const noexcept { return glm::lookAt(eye(), target, up()); }

double OrbitCamera::halfHeightAtTarget() const noexcept { return distance * std::tan(0.5 * radians(fovyDeg)); }

glm::dmat4 OrbitCamera::projection(double aspect) const noexcept {
    const bool planes = farPlane > nearPlane && (orthographic || nearPlane > 0.0);
    if (orthographic) {
        const double h = halfHeightAtTarget(), w = h * aspect;
        return planes ? glm::ortho(-w, w, -h, h, nearPlane, farPlane)
                      : glm::ortho(-w, w, -h, h, -distance * 100.0, distance * 100.0);
    }
    return planes ? glm::perspective(radians(fovyDeg), aspect, nearPlane, farPlane)
                  : glm::perspective(radians(fovyDeg), aspect, distance / 100.0, distance * 100.0);
}

void orbit(OrbitCamera& camera, double deltaAzimuthDeg, double deltaElevationDeg) noexcept {
    camera.azimuthDeg = std::fmod(camera.azimuthDeg + deltaAzimuthDeg, 360.0);
    if (camera.azimuthDeg < 0.0) camera.azimuthDeg += 360.0;
    camera.elevationDeg = std::clamp(camera.elevationDeg + deltaElevationDeg, -kMaxElevationDeg, kMaxElevationDeg);
    camera.nearPlane = camera.farPlane = 0.0;  // fitted to the old view
}

void pan(OrbitCamera& camera, double dxPixels, double dyPixels, double viewportHeight) noexcept {
    if (!(viewportHeight > 0.0)) return;
    // World units per pixel at the target's depth.
    const double scale = 2.0 * camera.distance * std::tan(0.5 * radians(camera.fovyDeg)) / viewportHeight;
    // Dragging right moves the scene right: the camera moves left.
    camera.target += scale * (-dxPixels * camera.right() + dyPixels * camera.up());
    camera.nearPlane = camera.farPlane = 0.0;
}

void zoom(OrbitCamera& camera, double factor) noexcept {
    if (!(factor > 0.0) || !std::isfinite(factor)) return;
    camera.distance = std::clamp(camera.distance / factor, 1e-9, 1e12);
    camera.nearPlane = camera.farPlane = 0.0;
}

void zoomLens(OrbitCamera& camera, double factor) noexcept {
    if (!(factor > 0.0) || !std::isfinite(factor)) return;
    const double t = std::tan(0.5 * radians(camera.fovyDeg)) / factor;
    camera.fovyDeg = std::clamp(2.0 * std::atan(t) * (180.0 / kPi), 1e-6, 179.0);
}

namespace {

/// The box's corners relative to the target in view coordinates: x right,
/// y up, z along the view direction (away from the eye).
struct ViewCorners {
    glm::dvec3 c[8];
};

ViewCorners viewCorners(const OrbitCamera& camera, const Box3& box) noexcept {
    ViewCorners out;
    const Vec3 r = camera.right(), u = camera.up(), f = camera.forward();
    for (int k = 0; k < 8; ++k) {
        const Point3 p{(k & 1) ? box.hi.x : box.lo.x, (k & 2) ? box.hi.y : box.lo.y, (k & 4) ? box.hi.z : box.lo.z};
        const Vec3 rel = p - camera.target;
        out.c[k] = {glm::dot(rel, r), glm::dot(rel, u), glm::dot(rel, f)};
    }
    return out;
}

/// The largest |ndc| of the corners, in x or y, for a camera `d` from the
/// target along the view (orthographic: the view's size follows d).
double reachAt(const ViewCorners& v, double d, double tanX, double tanY, bool ortho) noexcept {
    double reach = 0.0;
    for (const glm::dvec3& c : v.c) {
        const double depth = ortho ? d : d + c.z;
        reach = std::max({reach, std::abs(c.x) / (depth * tanX), std::abs(c.y) / (depth * tanY)});
    }
    return reach;
}

/// Perspective, one axis of the view: the eye's offset e across it and its
/// depth z (both relative to the target) that put the corners' extreme
/// rays on the planes at slope +-t through the eye, the tightest frustum of
/// half-slope t: corner i lies inside where v_i - t z_i <= e - t z and
/// -v_i - t z_i <= -e - t z; equality for the extremes A = max(v - t z),
/// B = max(-v - t z) gives z = -(A + B) / 2t, e = (A - B) / 2.
glm::dvec2 tightest(const ViewCorners& v, int axis, double t) noexcept {
    double A = -1e300, B = -1e300;
    for (const glm::dvec3& c : v.c) {
        A = std::max(A, c[axis] - t * c.z);
        B = std::max(B, -c[axis] - t * c.z);
    }
    return {0.5 * (A - B), -(A + B) / (2.0 * t)};
}

/// The offset across `axis` that centres the corners' projection for an eye
/// at depth z (relative to the target): where the largest and the smallest
/// of (v_i - e) / (z_i - z) are opposite; their sum falls as e grows.
double centred(const ViewCorners& v, int axis, double z) noexcept {
    auto imbalance = [&](double e) {
        double hi = -1e300, lo = 1e300;
        for (const glm::dvec3& c : v.c) {
            const double slope = (c[axis] - e) / (c.z - z);
            hi = std::max(hi, slope);
            lo = std::min(lo, slope);
        }
        return hi + lo;
    };
    double lo = 1e300, hi = -1e300;
    for (const glm::dvec3& c : v.c) {
        lo = std::min(lo, c[axis]);
        hi = std::max(hi, c[axis]);
    }
    for (int k = 0; k < 200 && hi - lo > 1e-15 * (std::abs(lo) + std::abs(hi)); ++k) {
        const double mid = 0.5 * (lo + hi);
        (imbalance(mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

void fitBox(OrbitCamera& camera, const Box3& box, double aspect, double fill, bool keepTarget) noexcept {
    Box3 b = box;
    if (b.empty()) {
        b.lo = Point3{-1.0};
        b.hi = Point3{1.0};
    }
    if (!(fill > 0.0)) fill = 0.85;
    if (!(aspect > 0.0)) aspect = 1.0;
    if (!keepTarget) camera.target = b.center();
    const double tanY = std::tan(0.5 * radians(camera.fovyDeg)), tanX = tanY * aspect;
    const ViewCorners v = viewCorners(camera, b);
    const double size = std::max(glm::length(b.hi - b.lo), 1e-12);
    glm::dvec2 shift{0.0};  // of the target across the view
    double d = 1.0;
    if (keepTarget) {
        // The distance at which the farthest corner reaches `fill`, by
        // bisection: the projection shrinks as the eye backs away.
        double behind = 0.0;  // the eye must stay in front of every corner
        for (const glm::dvec3& c : v.c) behind = std::max(behind, -c.z);
        double lo = camera.orthographic ? 0.0 : behind + 1e-9 * size, hi = std::max(2.0 * lo, size);
        while (reachAt(v, hi, tanX, tanY, camera.orthographic) > fill && hi < 1e30) hi *= 2.0;
        for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
            const double mid = 0.5 * (lo + hi);
            (reachAt(v, mid, tanX, tanY, camera.orthographic) > fill ? lo : hi) = mid;
        }
        d = hi;
    } else if (camera.orthographic) {
        // Centred on the projected box; the view's half height from the
        // limiting dimension.
        glm::dvec2 lo{1e300}, hi{-1e300};
        for (const glm::dvec3& c : v.c) {
            lo = glm::min(lo, glm::dvec2(c));
            hi = glm::max(hi, glm::dvec2(c));
        }
        shift = 0.5 * (lo + hi);
        const double half = std::max(0.5 * (hi.x - lo.x) / aspect, 0.5 * (hi.y - lo.y)) / fill;
        d = std::max(half, 1e-9 * size) / tanY;
    } else {
        // The tightest frustum for each axis; the one that backs away
        // farther limits, and the other axis is centred at that depth.
        const glm::dvec2 x = tightest(v, 0, fill * tanX), y = tightest(v, 1, fill * tanY);
        const double z = std::min(x.y, y.y);
        shift = {x.y <= y.y ? x.x : centred(v, 0, z), y.y < x.y ? y.x : centred(v, 1, z)};
        d = -z;  // the target stays at the box centre's depth
    }
    camera.target += shift.x * camera.right() + shift.y * camera.up();
    camera.distance = d;
    double nearest = 1e300, farthest = -1e300;
    for (const glm::dvec3& c : v.c) {
        nearest = std::min(nearest, d + c.z);
        farthest = std::max(farthest, d + c.z);
    }
    if (camera.orthographic) {
        camera.nearPlane = nearest - 0.1 * size;
        camera.farPlane = farthest + 0.1 * size;
    } else {
        camera.nearPlane = 0.5 * nearest;
        camera.farPlane = 2.0 * farthest;
    }
}

OrbitCamera placeCamera(const CameraSetup& setup, const Box3& box, double aspect) noexcept {
    OrbitCamera camera;
    camera.upAxis = setup.up;
    camera.orthographic = setup.orthographic;
    camera.azimuthDeg = std::isfinite(setup.azimuthDeg) ? std::fmod(setup.azimuthDeg, 360.0) : 0.0;
    camera.elevationDeg = std::isfinite(setup.elevationDeg) ? std::clamp(setup.elevationDeg, -90.0, 90.0) : 0.0;
    if (setup.target) camera.target = *setup.target;
    fitBox(camera, box, aspect, setup.fill, setup.target.has_value());
    zoomLens(camera, setup.zoom);
    return camera;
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
