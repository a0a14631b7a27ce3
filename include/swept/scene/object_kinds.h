// The object kinds of the SWP format, one row each: everything the parser,
// the builder, the formatter and `swept info` need to know about a kind.
//
// Adding a kind is one row of kObjectKinds (src/scene/object_kinds.cpp), an
// ObjectKind value, and, for a new family, its evaluation where the family
// is dispatched (src/scene/build.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "swept/math/span.h"
#include "swept/scene/swp_model.h"

namespace swept {

/// How an object's curve is evaluated (or which surface it is): the builder
/// dispatches on this, never on lists of kinds.
enum class KindFamily {
    CourseBezier,   ///< bez2, bez3: the course's piecewise cubic Bézier
    CourseBSpline,  ///< bsp2, bsp3: the course's uniform cubic B-spline
    Circle,         ///< circ
    Bezier,         ///< piecewise Bézier of any degree
    BSpline,        ///< B-spline of any degree and knot vector
    Nurbs,          ///< rational B-spline
    Hermite,        ///< cubic Hermite spline: points with their tangents
    CatmullRom,     ///< Catmull-Rom spline through the points
    Interpolating,  ///< natural (or periodic) cubic spline through the points
    Conic,          ///< quadratic rational Bézier: a conic arc
    Revolution,     ///< srev
    Cylinder,       ///< gcyl
    PatchSet,       ///< patch: Bézier patches written in the model
    SplineSurface,  ///< nsurf: a B-spline or NURBS surface
    PatchFile,      ///< bpt: Bézier patches read from a file
    Lofted,         ///< loft: a surface through section curves
    Extruded,       ///< extrude: closed 2D curves extruded along z
    TextFigure,     ///< text: a string's glyph outlines in a font
    SvgFigure,      ///< svg: the shapes of an SVG file
};

/// The key=value options of the format, in the order messages list them.
enum class OptionKey {
    Frames,
    Up,
    Axis,
    Center,
    Tolerance,
    Knots,
    Weights,
    Param,
    Closed,
    W,
    Uv,
    Caps,
    Angle,
    Turns,
    Pitch,
    Scale,
    Twist,
    TwistRate,
    Along,
    KnotsU,
    KnotsV,
    Holes,
    Font,
    Size,
    Align,
    Spacing,
    Line,
    Id,
    Z,
    Bevel,
};

/// A set of options, one bit per OptionKey.
using OptionSet = std::uint32_t;
[[nodiscard]] constexpr OptionSet optionBit(OptionKey key) noexcept { return OptionSet(1) << static_cast<int>(key); }
[[nodiscard]] constexpr bool contains(OptionSet set, OptionKey key) noexcept { return (set & optionBit(key)) != 0; }

/// What COUNT (the number of control points) a kind allows.
enum class PointRule {
    None,                   ///< no control points (circ, the surfaces)
    CubicBezier,            ///< 3k + 1 with k >= 1
    CubicBSpline,           ///< at least 4
    BezierOfDegree,         ///< p k + 1 with k >= 1, p the DEGREE
    BSplineOfDegree,        ///< at least p + 1, p the DEGREE
    HermitePairs,           ///< point-tangent pairs: even, at least 4
    ThroughPoints,          ///< at least 2
    ThroughDistinctPoints,  ///< at least 2, and 2 distinct ones once repeats are skipped (Catmull-Rom, interp)
};

/// One row of the table.
struct ObjectKindInfo {
    ObjectKind kind;
    std::string_view keyword;  ///< as written, lowercase
    KindFamily family;
    int dimension;      ///< 2 (points [x y], a possible profile; a figure) or 3; 0 for surfaces
    bool course;        ///< one of the course's seven (reference README §6.1)
    bool hasDegree;     ///< a DEGREE field follows STEPS
    int fixedPoints;    ///< how many control points a kind always has (no COUNT field); 0: COUNT says
    OptionSet options;  ///< the options it accepts
    PointRule pointRule;
    std::string_view stem;         ///< how messages name the pair of kinds: "bspline" for bspline2/bspline3
    std::string_view description;  ///< what it is, in words (`swept info`; see describeKind)
};

/// Every kind, in the order of ObjectKind (the course's seven first).
[[nodiscard]] Span<const ObjectKindInfo> objectKinds() noexcept;

/// The row of a kind.
[[nodiscard]] const ObjectKindInfo& kindInfo(ObjectKind kind) noexcept;

/// The row whose keyword is `word`, ignoring ASCII case.
[[nodiscard]] const ObjectKindInfo* kindOfKeyword(std::string_view word) noexcept;

/// The length of the longest keyword.
[[nodiscard]] std::size_t maxKeywordLength() noexcept;

[[nodiscard]] inline KindFamily familyOf(ObjectKind kind) noexcept { return kindInfo(kind).family; }

/// What a curve object is, in words, with the options that change it:
/// "B-spline, clamped knots", "closed Catmull-Rom spline, uniform parameter".
[[nodiscard]] std::string describeKind(const SwpObject& object);

}  // namespace swept
