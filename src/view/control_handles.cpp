#include "swept/view/control_handles.h"

#include <glm/geometric.hpp>

#include "swept/scene/object_kinds.h"

namespace swept {

bool isTangentItem(const SwpObject& object, std::size_t item) noexcept {
    return familyOf(object.kind) == KindFamily::Hermite && item % 2 == 1;
}

Point3 handleOf(const SwpObject& object, std::size_t item) noexcept {
    const Point3& value = object.points[item];
    return isTangentItem(object, item) ? object.points[item - 1] + value / 3.0 : value;
}

std::vector<Point3> handlesOf(const SwpObject& object) {
    std::vector<Point3> out(object.points.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = handleOf(object, i);
    return out;
}

Point3 itemFromHandle(const SwpObject& object, std::size_t item, const Point3& handle) noexcept {
    return isTangentItem(object, item) ? 3.0 * (handle - object.points[item - 1]) : handle;
}

const char* nameOf(HandleType type) noexcept {
    switch (type) {
        case HandleType::Aligned:
            return "aligned";
        case HandleType::Mirrored:
            return "mirrored";
        case HandleType::Free:
            break;
    }
    return "free";
}

std::optional<std::size_t> jointOf(const SwpObject& object, std::size_t point) noexcept {
    const KindFamily family = familyOf(object.kind);
    const std::size_t p = family == KindFamily::CourseBezier ? 3 : family == KindFamily::Bezier ? object.degree : 0;
    const std::size_t n = object.points.size();
    if (p < 3 || point >= n) return std::nullopt;
    // The nearest multiple of p, if the point is it or next to it.
    const std::size_t joint = (point + 1) / p * p;
    if (joint == 0 || joint + 1 >= n || (point + 1 != joint && point != joint && point != joint + 1))
        return std::nullopt;
    return joint;
}

HandleType handleTypeOf(const SwpObject& object, std::size_t joint) noexcept {
    const Point3 j = object.points[joint];
    const Vec3 in = j - object.points[joint - 1], out = object.points[joint + 1] - j;
    const double a = glm::length(in), b = glm::length(out);
    if (a == 0.0 || b == 0.0) return HandleType::Free;
    if (glm::length(in - out) <= 1e-12 * a) return HandleType::Mirrored;
    if (glm::length(glm::cross(in, out)) <= 1e-12 * a * b && glm::dot(in, out) > 0.0) return HandleType::Aligned;
    return HandleType::Free;
}

std::vector<LinkedMove> linkedMoves(const SwpObject& object, std::size_t joint, std::size_t point, const Point3& from,
                                    const Point3& to, HandleType type) {
    std::vector<LinkedMove> out;
    if (type == HandleType::Free || joint == 0 || joint + 1 >= object.points.size()) return out;
    const Point3 j = object.points[joint];
    if (point == joint) {  // both handles ride along
        const Vec3 d = to - from;
        out.push_back({joint - 1, object.points[joint - 1] + d});
        out.push_back({joint + 1, object.points[joint + 1] + d});
        return out;
    }
    if (point + 1 != joint && point != joint + 1) return out;
    const std::size_t other = point < joint ? joint + 1 : joint - 1;
    const Vec3 away = j - to;  // from the dragged handle through the joint
    if (type == HandleType::Mirrored) {
        out.push_back({other, j + away});
        return out;
    }
    const double length = glm::length(away);
    if (!(length > 0.0)) return out;
    out.push_back({other, j + (glm::length(object.points[other] - j) / length) * away});
    return out;
}

}  // namespace swept
