#include "swept/curve/bezier_piece.h"

#include <array>
#include <cassert>
#include <cstddef>

#include <glm/vec4.hpp>

namespace swept {

Point3 BezierPiece::eval(double t) const noexcept {
    assert(!cp.empty() && (weights.empty() || weights.size() == cp.size()));
    // Homogeneous points in a stack buffer for the usual degrees.
    constexpr std::size_t kStackPoints = 16;
    std::array<glm::dvec4, kStackPoints> stack;
    std::vector<glm::dvec4> heap;
    const std::size_t count = cp.size();
    glm::dvec4* b = stack.data();
    if (count > kStackPoints) {
        heap.resize(count);
        b = heap.data();
    }
    for (std::size_t i = 0; i < count; ++i) {
        const double w = rational() ? weights[i] : 1.0;
        b[i] = glm::dvec4(w * cp[i], w);
    }
    for (std::size_t r = 1; r < count; ++r)
        for (std::size_t i = 0; i + r < count; ++i) b[i] = (1.0 - t) * b[i] + t * b[i + 1];
    return Point3(b[0]) / b[0].w;
}

}  // namespace swept
