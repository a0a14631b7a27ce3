// One sample of a curve: where it is and how it moves there.
#pragma once

#include "swept/math/vec.h"

namespace swept {

/// A point of a curve with its exact derivatives and unit tangents.
///
/// At a joint between two pieces the derivatives are those of the following
/// piece (the course's convention, reference README §8.1); `tangentIn` keeps
/// the direction of arrival from the previous piece, so that a corner (a
/// joint without tangent continuity) is visible to surface builders. Both
/// tangents are unit length and never NaN: where the first derivative
/// vanishes (repeated control points) the direction of the next
/// non-vanishing derivative is taken, with the sign that points along the
/// direction of travel.
struct CurveSample {
    double u = 0.0;                 ///< curve parameter (global piece parameter, or angle for circles)
    Point3 position{0.0};           ///< C(u)
    Vec3 d1{0.0};                   ///< C'(u), leaving side
    Vec3 d2{0.0};                   ///< C''(u), leaving side
    Vec3 tangent{1.0, 0.0, 0.0};    ///< unit direction of travel leaving the sample
    Vec3 tangentIn{1.0, 0.0, 0.0};  ///< unit direction of travel arriving at the sample
};

}  // namespace swept
