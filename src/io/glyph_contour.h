// One contour of a glyph, from its points in font units to an exact closed
// Bézier chain. Internal to swept_io (font.cpp); tests/io reads it too.
#pragma once

#include <optional>

#include "swept/curve/bezier_chain.h"
#include "swept/math/span.h"

namespace swept {

/// A point of a glyph's outline, in font units, and what it is to the curve
/// (FreeType's curve tags): on the curve, the control point of a quadratic
/// (TrueType), or one of the two control points of a cubic (CFF).
struct OutlinePoint {
    enum class Kind { On, Conic, Cubic };
    double x = 0.0, y = 0.0;
    Kind kind = Kind::On;
};

/// Where font units land in the model: (origin + p) * scale, one rounding
/// per coordinate, in the plane z = 0.
struct GlyphPlacement {
    double originX = 0.0, originY = 0.0, scale = 1.0;
    [[nodiscard]] Point3 operator()(double x, double y) const noexcept {
        return {(originX + x) * scale, (originY + y) * scale, 0.0};
    }
};

/// The closed chain of one contour, pieces on breaks 0, 1, 2, ..., each
/// ending where the next starts and the last where the first starts. The
/// points are taken from the first on-curve one (from the implied midpoint
/// of the last and the first when all are conic control points): a run of
/// conic points becomes quadratics with the implied on-curve midpoints
/// restored (computed in font units, exact), a pair of cubic points a
/// cubic, a step between on-curve points a line (the closing one too);
/// zero-length lines are left out, so a lone point gives an empty chain.
/// nullopt when the kinds make no contour: a cubic point not in a pair
/// between on-curve points, or all points cubic.
[[nodiscard]] std::optional<BezierChain> contourChain(Span<const OutlinePoint> points, const GlyphPlacement& place);

}  // namespace swept
