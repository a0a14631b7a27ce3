#include "swept/frame/frame.h"

#include <algorithm>
#include <cmath>

namespace swept {

Frame rotateAboutTangent(const Frame& f, double theta) noexcept {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    Frame r = f;
    r.normal = c * f.normal + s * f.binormal;
    r.binormal = -s * f.normal + c * f.binormal;
    return r;
}

double signedAngle(const Vec3& from, const Vec3& to, const Vec3& axis) noexcept {
    return std::atan2(glm::dot(glm::cross(from, to), axis), glm::dot(from, to));
}

std::optional<Vec3> perpendicularUnit(const Vec3& v, const Vec3& t) noexcept {
    const Vec3 p = v - glm::dot(v, t) * t;
    const double len = glm::length(p);
    // Parallel within 1e-9 of |v|: the direction of p would be mostly rounding.
    if (!(len > 1e-9 * glm::length(v))) return std::nullopt;
    return p / len;
}

bool closesSmoothly(Span<const CurveSample> samples, LoopTolerance tol) noexcept {
    if (samples.size() < 3) return false;
    const CurveSample& a = samples.front();
    const CurveSample& b = samples.back();
    return maxAbs(a.position - b.position) <= tol.position && maxAbs(a.tangent - b.tangentIn) <= tol.tangent;
}

double sampleExtent(Span<const CurveSample> samples) noexcept {
    double extent = 0.0;
    if (samples.empty()) return extent;
    for (const CurveSample& s : samples) extent = std::max(extent, maxAbs(s.position - samples.front().position));
    return extent;
}

}  // namespace swept

namespace swept {

Vec3 axisPerpendicular(const Vec3& t) noexcept {
    const Vec3 a = glm::abs(t);
    Vec3 e{1.0, 0.0, 0.0};
    if (a.y < a.x && a.y <= a.z)
        e = {0.0, 1.0, 0.0};
    else if (a.z < a.x && a.z < a.y)
        e = {0.0, 0.0, 1.0};
    // The smallest component is at most 1/sqrt(3), so e is far from parallel.
    const Vec3 p = e - glm::dot(e, t) * t;
    return p / glm::length(p);
}

Frame frameFromNormal(const Point3& o, const Vec3& t, const Vec3& n) noexcept { return {o, t, n, glm::cross(t, n)}; }

}  // namespace swept
