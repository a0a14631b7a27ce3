// Planar figures: the outlines of a glyph or of an SVG element, as exact
// Bézier chains in the plane z = 0, with the rule that says which points
// they enclose.
#pragma once

#include <string>
#include <vector>

#include "swept/curve/bezier_chain.h"
#include "swept/surface/cap.h"

namespace swept {

/// One path of a figure: a glyph's contour, an SVG subpath.
struct FigurePath {
    BezierChain chain;    ///< in the plane z = 0; its pieces meet end to start
    bool closed = false;  ///< it ends where it starts (a contour, an SVG subpath closed by Z or a closed shape)
};

/// The paths of one thing drawn (a glyph, a line of text, an SVG element),
/// and how its closed paths bound a region: a hole is a closed path inside
/// another, wound so that the rule leaves it out.
struct Figure {
    std::string name;  ///< the SVG id, the text; "" where there is none
    std::vector<FigurePath> paths;
    FillRule rule = FillRule::NonZero;
};

}  // namespace swept
