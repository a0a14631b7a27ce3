// The course's circle primitive, generalised with a centre.
#pragma once

#include "swept/math/vec.h"

namespace swept {

/// Circle in the xy-plane, C(θ) = center + r (cos θ, sin θ, 0), θ in [0, 2π],
/// counter-clockwise seen from +z. A radius of 0 is allowed (a point that
/// still carries the circle's frame, as the course's probe circles use) and a
/// negative radius starts the same circle half a turn later.
struct Circle {
    Point2 center{0.0, 0.0};
    double radius = 1.0;
};

}  // namespace swept
