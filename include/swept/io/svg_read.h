// Reading SVG: the shapes of a drawing as exact Bézier figures.
//
// Path data (the whole grammar of SVG 1.1 / SVG 2: M L H V C S Q T A Z in
// both cases, implicit repeats, every number form) and the basic shapes
// (rect, circle, ellipse, line, polyline, polygon) become the pieces of
// Figure paths: lines, quadratic and cubic Béziers as they are written, and
// elliptical arcs as exact rational quadratics (or, on request, cubics
// within a stated tolerance). docs/svg-import.md describes what is read.
#pragma once

#include <string_view>
#include <vector>

#include "swept/scene/swp_model.h"
#include "swept/surface/figure.h"

namespace swept {

struct SvgReadOptions {
    /// false: every elliptical arc (path A commands, circles, ellipses,
    /// rounded corners) is exact, split into n = ceil(|Δθ| / 90°) rational
    /// quadratic pieces of equal parametric angle δ = Δθ / n, each with
    /// end weights 1 and middle weight cos(δ/2) (The NURBS Book, §7.3),
    /// mapped from the unit circle by the ellipse's affine map.
    /// true: each such arc is n cubic pieces instead, the affine image of the
    /// unit-circle cubic with handles k = 4/3 tan(δ/4) (tangent at both ends,
    /// exact at them and at the middle), with the fewest n >= ceil(|Δθ| /
    /// 90°) such that
    ///   e(δ) = 2 sin^6(δ/4) / (27 cos^2(δ/4)) <= arcTolerance,
    /// a bound on the radial error ||B(t)| - 1| of that unit-circle cubic
    /// (2.7257e-4 for δ = 90°). So every point of the cubics lies within
    /// arcTolerance · max(rx, ry) of the ellipse, in the element's user units
    /// before its transforms; n is at most 4096.
    bool arcsAsCubics = false;
    double arcTolerance = 1e-6;
};

/// What readSvg found.
struct SvgRead {
    /// One figure per drawn element (path, rect, circle, ellipse, line,
    /// polyline, polygon, and those a <use> draws), in document order, named
    /// by its id ("" without one), with its fill-rule (attribute or style
    /// property, inherited from the enclosing groups). Each subpath with at
    /// least one piece is a FigurePath, piece k on [k, k + 1].
    std::vector<Figure> figures;
    /// Each a Diagnostic at the line and column (1-based, bytes) of the
    /// attribute at fault, or of the XML error; path data errors also name
    /// the offset (0-based, bytes, in the attribute's value) of the fault.
    /// An element with an error draws what was read before it (path data,
    /// as SVG's error rule says) or nothing (a bad transform or length).
    std::vector<Diagnostic> errors;
    std::vector<Diagnostic> warnings;
    /// The drawing's size in the units of `figures`: with a viewBox and both
    /// width and height, those (in CSS px); with a viewBox alone, its size;
    /// without one, width and height in px (0 where absent).
    double width = 0.0;
    double height = 0.0;
};

/// Reads an SVG document. A point (x, y) of an element's user space goes
/// to the model point (X, -Y, 0), where (X, Y) = V · M (x, y): M composes
/// the transform attributes of the element and of its ancestors (the
/// outermost first), V maps the root's viewBox onto its width × height as
/// preserveAspectRatio says (default xMidYMid meet), or is the identity
/// without a viewBox or without both of width and height. The flip makes y
/// point up, as in writeSvg's drawings. Affine maps are applied to control
/// points, exactly also for rational pieces (weights unchanged).
///
/// Never throws: malformed XML, a root that is not <svg>, bad path data
/// (an unknown command, a missing number, an arc flag other than 0 or 1),
/// a bad transform, a length with an unknown unit, a negative size and a
/// <use> of an id that does not exist are errors; a zero arc radius (drawn
/// as a line, as SVG says) and an odd count of polygon coordinates are
/// warnings.
[[nodiscard]] SvgRead readSvg(std::string_view text, std::string_view fileName, const SvgReadOptions& options = {});

}  // namespace swept
