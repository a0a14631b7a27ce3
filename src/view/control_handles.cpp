#include "swept/view/control_handles.h"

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

}  // namespace swept
