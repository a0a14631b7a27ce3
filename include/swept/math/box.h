// Axis-aligned boxes in the plane and in space.
#pragma once

#include <limits>

#include <glm/common.hpp>

#include "swept/math/vec.h"

namespace swept {

/// The axis-aligned box [lo, hi] (per coordinate), P = Point2 or Point3.
/// A default box is empty (lo = +inf, hi = -inf), so that including points
/// into it, or merging boxes, needs no first case.
template <class P>
struct Box {
    P lo{std::numeric_limits<double>::infinity()};
    P hi{-std::numeric_limits<double>::infinity()};

    /// Whether the box holds no point: lo > hi in some coordinate.
    [[nodiscard]] bool empty() const noexcept {
        for (int k = 0; k < P::length(); ++k)
            if (!(lo[k] <= hi[k])) return true;
        return false;
    }
    /// Grows the box to hold p.
    void include(const P& p) noexcept {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    /// Grows the box to hold b (an empty b changes nothing).
    void merge(const Box& b) noexcept {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    [[nodiscard]] P center() const noexcept { return 0.5 * (lo + hi); }
    /// hi - lo: the edge lengths.
    [[nodiscard]] P extent() const noexcept { return hi - lo; }
};

using Box2 = Box<Point2>;
using Box3 = Box<Point3>;

}  // namespace swept
