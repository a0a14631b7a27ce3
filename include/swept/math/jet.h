// A point of a curve with its derivatives: what continuity tests, frames and
// curvature read at one parameter.
#pragma once

#include "swept/math/vec.h"

namespace swept {

/// The point C(u) of a curve with its first two derivatives C'(u), C''(u)
/// with respect to the curve parameter u (at a joint, a limit from one side).
struct Jet {
    Point3 position{0.0};
    Vec3 d1{0.0};
    Vec3 d2{0.0};
};

/// A Jet with the third derivative C'''(u), which torsion needs.
struct Jet3 : Jet {
    Vec3 d3{0.0};
};

}  // namespace swept
