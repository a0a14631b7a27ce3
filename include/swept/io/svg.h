// Planar curves as an SVG drawing: exact path commands where SVG has them.
#pragma once

#include <string>
#include <vector>

#include "swept/curve/bezier_chain.h"

namespace swept {

/// One curve to draw: its pieces, and optionally its control polygon (the
/// points as the model gives them) and its samples.
struct SvgCurve {
    std::string name;
    BezierChain chain;
    std::vector<Point3> controlPolygon;
    std::vector<Point3> samples;
};

struct SvgOptions {
    bool controls = false;  ///< draw the control polygons and points
    bool samples = false;   ///< draw the samples as dots
    /// Pieces SVG has no command for (degree above 3, rational) become
    /// polylines within this distance of the curve, in model units.
    double tolerance = 1e-3;
    double widthPixels = 800.0;  ///< the drawing's width; the height follows the aspect
};

/// An SVG document of the curves' xy-projection, y up as in the model (the
/// drawing flips SVG's downward y). Lines, quadratic and cubic polynomial
/// pieces are written exactly as L, Q and C commands, with shortest
/// round-trip numbers; other pieces as polylines within the tolerance. Each
/// curve is one <path> with id = its name, so editors keep the pieces
/// together. The view box holds every curve, control point and sample with
/// a 5 % margin. Styles are presentation attributes, with widths in
/// view-box units sized for widthPixels, so every SVG reader draws alike.
[[nodiscard]] std::string writeSvg(const std::vector<SvgCurve>& curves, const SvgOptions& options);

}  // namespace swept
