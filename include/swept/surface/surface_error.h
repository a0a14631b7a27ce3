// Why a tensor-product surface (a Bézier patch, a B-spline or NURBS surface)
// is invalid.
#pragma once

#include "swept/curve/bspline.h"
#include "swept/curve/nurbs.h"

namespace swept {

/// The checks of a surface, one field per part. SurfaceError{} (every field
/// None or false) means valid; the validators report the first failure in
/// the order of the fields and leave the later ones at None.
struct SurfaceError {
    BSplineError u = BSplineError::None;  ///< degree and knots in u (validateKnots)
    BSplineError v = BSplineError::None;  ///< degree and knots in v
    bool pointCount = false;              ///< points.size() is not countU · countV
    WeightError weights = WeightError::None;

    [[nodiscard]] constexpr bool ok() const noexcept {
        return u == BSplineError::None && v == BSplineError::None && !pointCount && weights == WeightError::None;
    }
    friend constexpr bool operator==(const SurfaceError& a, const SurfaceError& b) noexcept {
        return a.u == b.u && a.v == b.v && a.pointCount == b.pointCount && a.weights == b.weights;
    }
    friend constexpr bool operator!=(const SurfaceError& a, const SurfaceError& b) noexcept { return !(a == b); }
};

}  // namespace swept
