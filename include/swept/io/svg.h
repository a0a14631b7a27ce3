// Planar curves as an SVG drawing: exact path commands where SVG has them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "swept/curve/bezier_chain.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_model.h"

namespace swept {

/// One curve to draw: its pieces, and optionally its control polygon (the
/// points as the model gives them) and its samples.
struct SvgCurve {
    std::string name;  ///< any bytes; "" for an unnamed curve
    /// For an unnamed curve, the number its id carries (`curve-N`; the
    /// command line gives the N of @N); 0 for its place in the list.
    std::size_t number = 0;
    BezierChain chain;
    std::vector<Point3> controlPolygon;
    std::vector<Point3> samples;
};

/// The unit of an SVG drawing's width and height (CSS absolute units:
/// 96 px to the inch, 25.4 mm to the inch).
enum class SvgUnit { Px, Mm, Cm, In };

/// CSS pixels in one `unit`: 1, 96/25.4, 96/2.54, 96.
[[nodiscard]] double pixelsPerUnit(SvgUnit unit) noexcept;

/// The unit as SVG writes it after a length: "px", "mm", "cm", "in".
[[nodiscard]] const char* unitName(SvgUnit unit) noexcept;

struct SvgOptions {
    bool controls = false;  ///< draw the control polygons and points
    bool samples = false;   ///< draw the samples as dots
    /// Pieces SVG has no command for (degree above 3, rational) become
    /// polylines within this distance of the curve, in model units.
    double tolerance = 1e-3;
    /// Without a unit: the drawing is this many CSS pixels wide (width and
    /// height in px), whatever the model's size.
    double widthPixels = 800.0;
    /// With a unit: one model unit is `scale` of it, so width and height are
    /// the view box's times `scale`, in `unit`; line widths and dots keep
    /// their size in CSS pixels.
    std::optional<SvgUnit> unit;
    double scale = 1.0;
};

/// Model units per CSS pixel of the drawing of `chains`: the extent over
/// widthPixels without a unit, 1 / (scale * pixelsPerUnit(unit)) with one;
/// 0 when nothing has an extent and there is no unit.
[[nodiscard]] double svgModelUnitsPerPixel(const std::vector<BezierChain>& chains, const SvgOptions& options);

/// An SVG document of the curves' xy-projection, y up as in the model (the
/// drawing flips SVG's downward y). Lines, quadratic and cubic polynomial
/// pieces are written exactly as L, Q and C commands, rational quadratic
/// pieces whose middle weight is below the geometric mean of the end ones
/// (arcs of ellipses and circles) as A commands (radii, the axis's
/// rotation, large-arc 0, the sweep of their turn), with shortest
/// numbers; other pieces as polylines. Every number is the shortest text
/// within the precision the drawing needs: coordinates within a twentieth
/// of the tolerance, of half a pixel or of a thousandth of the drawing's
/// size, whichever is finest (so with the polylines, flattened within 0.9
/// of the tolerance, everything drawn is within it), line widths and
/// dots within a hundredth of a pixel, and never longer than the shortest
/// text that reads back exactly. Each
/// curve is one <path>, so editors keep the pieces together, with an id
/// that is a valid XML name and unique in the document (svgIds). The
/// document is well-formed XML and valid UTF-8 whatever bytes the names
/// hold. The view box holds every curve, control point and sample with
/// a 5 % margin. Styles are presentation attributes, with widths in
/// view-box units sized for widthPixels, so every SVG reader draws alike.
/// The ids of the curves' paths, in order: a name that is already an XML
/// name of ASCII characters ([A-Za-z_] then [A-Za-z0-9._-]) is its own id,
/// taken first; any other name is escaped (each byte outside those as _XX,
/// two uppercase hex digits, a leading digit, '.' or '-' too), and an
/// unnamed curve is `curve-N`; one of these that an earlier id already
/// holds gets -2, -3, ... appended until it is free. So a curve named
/// `curve-1` keeps its id and an unnamed first curve becomes `curve-1-2`.
/// A path whose id is not its name also carries data-name, the name as
/// printableText() shows it (printable.h).
[[nodiscard]] std::vector<std::string> svgIds(const std::vector<SvgCurve>& curves);

/// Object `index` of `model` (a 2D curve) as `swept svg` draws it: its
/// pieces, its control polygon as the model gives it (a Hermite curve's
/// points, not its tangents; none for a circle), and its samples when
/// `withSamples`; an unnamed curve carries its number in the file (@N).
[[nodiscard]] SvgCurve svgCurveOf(const SwpModel& model, std::size_t index, bool withSamples,
                                  const BuildOptions& options);

[[nodiscard]] std::string writeSvg(const std::vector<SvgCurve>& curves, const SvgOptions& options);

/// The tolerance a drawing of `chains` is flattened within when the user
/// gives none: a fifth of a pixel of the drawing (svgModelUnitsPerPixel), so
/// the same in any units (an absolute default made a circle of radius 1e30
/// a polyline of 10^17 segments); options.tolerance when every chain is a
/// point and there is no unit.
[[nodiscard]] double svgDefaultTolerance(const std::vector<BezierChain>& chains, const SvgOptions& options);

/// Most polyline segments one drawing may have (about 25 bytes each):
/// `swept svg` refuses a drawing that would need more.
inline constexpr double kMaxSvgSegments = 1e7;

/// The polyline segments that the pieces drawn as polylines (rational, or of
/// degree above 3) need at most within `tolerance`: an upper bound computed
/// from the control points, before anything is flattened.
[[nodiscard]] double svgSegmentBound(const std::vector<BezierChain>& chains, double tolerance);

}  // namespace swept
