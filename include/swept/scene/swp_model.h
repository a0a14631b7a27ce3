// The scene of an SWP model: named curves and surfaces in file order.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swept/curve/catmull_rom.h"
#include "swept/math/vec.h"
#include "swept/surface/bezier_patch.h"
#include "swept/surface/figure.h"
#include "swept/surface/revolve.h"

namespace swept {

/// A position in a model's text, 1-based; columns count bytes.
struct SourceLoc {
    int line = 1;
    int column = 1;
};

/// A message about a model, at a place in it.
struct Diagnostic {
    enum class Severity { Error, Warning, Note };
    Severity severity = Severity::Error;
    std::string file;
    SourceLoc loc;
    std::string message;
};

/// "file:line:column: error: message", the format compilers use.
[[nodiscard]] std::string formatDiagnostic(const Diagnostic& d);

/// The object types of the format: the course's seven (reference README
/// §6.1), then swept's curve families, each in a 2D and a 3D form. What each
/// one is and takes is its row in swept/scene/object_kinds.h.
enum class ObjectKind {
    Bez2,
    Bez3,
    Bsp2,
    Bsp3,
    Circ,
    Srev,
    Gcyl,
    Bezier2,  ///< piecewise Bézier of any degree
    Bezier3,
    BSpline2,  ///< B-spline of any degree and knot vector
    BSpline3,
    Nurbs2,  ///< rational B-spline: a B-spline with weights
    Nurbs3,
    Hermite2,  ///< cubic Hermite spline: points with their tangents
    Hermite3,
    Catmull2,  ///< Catmull-Rom spline through the points
    Catmull3,
    Interp2,  ///< natural cubic spline through the points (C2)
    Interp3,
    Conic2,   ///< quadratic rational Bézier: three points and the middle one's weight
    Patch,    ///< Bézier patches of any degrees, their control points in the model
    Nsurf,    ///< B-spline or NURBS surface: a net of control points, knots in u and v
    Bpt,      ///< Bézier patches read from a file in Newell's BPT format
    Loft,     ///< the surface through a list of section curves
    Extrude,  ///< closed 2D curves and the region they bound, extruded along z
    Text,     ///< the outlines of a text in a font: a figure of closed contours
    Svg,      ///< the shapes of an SVG file: a figure of paths
};

/// How a text lines up about x = 0 (option align=).
enum class TextAlign { Left, Center, Right };

/// Where the knots of a bspline/nurbs come from (option knots=).
enum class KnotMode {
    Clamped,   ///< p + 1 equal knots at each end, uniform inside: the curve meets its end points
    Uniform,   ///< 0, 1, ..., n + p + 1: the curve starts and ends inside the control polygon
    Closed,    ///< a periodic loop through the control polygon (the first p points wrap around)
    Explicit,  ///< the list given in knots=
};

/// How the frames of a sweep are computed (see frame/).
enum class FrameMode {
    Rmf,     ///< rotation-minimizing (double reflection), swept's default
    Mit,     ///< the course's recursion with binormal seed +z and loop correction
    Frenet,  ///< the classical Frenet frame
};

[[nodiscard]] std::string_view keywordOf(ObjectKind kind) noexcept;
[[nodiscard]] std::string_view nameOf(FrameMode mode) noexcept;
[[nodiscard]] std::optional<FrameMode> parseFrameMode(std::string_view text) noexcept;
[[nodiscard]] std::string_view nameOf(KnotMode mode) noexcept;
/// How a Catmull-Rom spline spaces its knots (option param=): "uniform",
/// "chordal", "centripetal".
[[nodiscard]] std::string_view nameOf(CatmullRomParam param) noexcept;
// Lookups in the table of kinds (swept/scene/object_kinds.h):
/// A curve: neither a figure nor a surface.
[[nodiscard]] bool isCurve(ObjectKind kind) noexcept;
/// The 2D curve kinds (bez2, bsp2, circ, bezier2, ...): curves of the
/// xy-plane, valid profiles.
[[nodiscard]] bool isPlanarCurve(ObjectKind kind) noexcept;
/// A figure (text, svg): several paths of the xy-plane, read from a font or
/// a file when the model is loaded, usable where a profile is (and as the
/// paths of a sweep).
[[nodiscard]] bool isFigure(ObjectKind kind) noexcept;
/// A surface: what a model builds into a mesh.
[[nodiscard]] bool isSurface(ObjectKind kind) noexcept;
/// One of the course's seven kinds.
[[nodiscard]] bool isCourseKind(ObjectKind kind) noexcept;
/// Kinds with a DEGREE field: bezier, bspline, nurbs.
[[nodiscard]] bool hasDegree(ObjectKind kind) noexcept;

/// A run of bytes of a model's text: [offset, offset + length).
struct TextSpan {
    std::size_t offset = 0;
    std::size_t length = 0;
};

/// Where the coordinates of one control point are written in the text:
/// x, y and, for the 3D kinds, z (dims says how many are used).
struct PointSpan {
    std::array<TextSpan, 3> coords{};
    int dims = 2;
};

/// A reference from a surface to a curve defined earlier.
struct NameRef {
    std::string name;
    SourceLoc loc;
    std::size_t object = 0;  ///< index into SwpModel::objects once resolved
};

/// One object of the model. Fields that a kind does not have stay at
/// their defaults.
struct SwpObject {
    ObjectKind kind = ObjectKind::Bez2;
    SourceLoc loc;     ///< of the keyword
    std::string name;  ///< "." for an anonymous object
    SourceLoc nameLoc;
    std::uint32_t steps = 0;     ///< curves except circ: per piece; circ: per turn; srev: rings
    std::uint32_t degree = 3;    ///< bezier, bspline, nurbs
    std::vector<Point3> points;  ///< control points (z = 0 for 2D kinds); hermite: point, tangent, point, ...
    /// Where each control point's numbers stand in the parsed text (one per
    /// point); empty for models not read from text.
    std::vector<PointSpan> pointText;
    double radius = 0.0;                     ///< circ
    NameRef profile;                         ///< srev, gcyl
    NameRef sweep;                           ///< gcyl
    std::uint32_t degreeV = 3;               ///< patch, nsurf: the degree in v (degree is the one in u)
    std::uint32_t countU = 0;                ///< nsurf: control points along u (rows of the net)
    std::uint32_t countV = 0;                ///< nsurf: control points along v (points of a row)
    KnotMode knotModeU = KnotMode::Clamped;  ///< nsurf
    KnotMode knotModeV = KnotMode::Clamped;  ///< nsurf
    std::vector<double> knotsU;              ///< nsurf with knots_u=LIST
    std::vector<double> knotsV;              ///< nsurf with knots_v=LIST
    std::string file;                        ///< bpt, svg: the file, as written (relative to the model's folder)
    SourceLoc fileLoc;                       ///< bpt, svg: where its name is written
    std::vector<BezierPatch> patches;        ///< bpt: the file's patches, once read (loadModelFiles, io/model_files.h)
    std::vector<NameRef> sections;           ///< loft: its section curves in order; extrude: its contours
    double depth = 0.0;                      ///< extrude: how far along +z
    std::vector<NameRef> holes;              ///< gcyl: closed 2D curves cut out of its profile (holes=)
    std::string text;                        ///< text: the string, escapes resolved ('\n' separates lines)
    SourceLoc textLoc;                       ///< text: where its opening quote stands
    std::string font = "sans";               ///< text: a font file or a fontconfig name (font=)
    double size = 1.0;                       ///< text: the em, in model units (size=)
    TextAlign align = TextAlign::Left;       ///< text (align=)
    double spacing = 0.0;                    ///< text: extra advance between glyphs, in em (spacing=)
    double lineSpacing = 1.2;                ///< text: baseline to baseline, in em (line=)
    std::string id;                          ///< svg: the element to take (id=); "" for every element
    double base = 0.0;                       ///< extrude: the z its bottom stands at (z=)
    double bevel = 0.0;                      ///< extrude: the chamfer round its top edge (bevel=); 0 for none
    /// text, svg: the paths, once read (loadModelFiles, io/model_files.h),
    /// in model units: a text's glyphs, an svg's elements (y up, times
    /// scale=).
    Figure figure;
    std::string fontFile;    ///< text: the font file used, once found
    std::size_t glyphs = 0;  ///< text: the glyphs HarfBuzz gave it, blanks included, once outlined
    // Options (key=value after the fields; docs/swp-format.md).
    std::optional<FrameMode> frames;                       ///< curves, gcyl
    std::optional<Vec3> up;                                ///< curves, gcyl: direction of the first normal
    Axis axis = Axis::Y;                                   ///< srev
    std::optional<Vec3> axisDirection;                     ///< srev: axis=dx,dy,dz (then axis is Z, turned onto it)
    UvMode uv = UvMode::ArcLength;                         ///< srev, gcyl: uv=arclength or uv=unit
    Point2 center{0.0, 0.0};                               ///< circ
    std::optional<double> tolerance;                       ///< curves: adaptive sampling within this distance
    KnotMode knotMode = KnotMode::Clamped;                 ///< bspline, nurbs
    std::vector<double> knots;                             ///< bspline, nurbs with knots=LIST
    std::vector<double> weights;                           ///< nurbs, conic2 (1, w, 1); empty = all 1
    CatmullRomParam param = CatmullRomParam::Centripetal;  ///< catmull
    bool closed = false;                                   ///< catmull, interp
    bool caps = true;    ///< gcyl, srev: cap the ends of a closed profile on an open sweep or turn (swept's convention)
    double turns = 1.0;  ///< srev: how far it turns (angle= / 360, or turns=)
    double pitch = 0.0;  ///< srev: rise along the axis per turn (a screw)
    /// gcyl: the profile's scale along the sweep: empty for 1, one value for
    /// a constant, several for a natural spline through them at even steps.
    /// svg: one value, the factor from its user units to model units.
    std::vector<double> scale;
    NameRef scaleCurve;           ///< gcyl: scale=NAME, the y of that 2D curve over its x (name empty if unused)
    double twist = 0.0;           ///< gcyl: degrees over the whole sweep (twist=)
    double twistRate = 0.0;       ///< gcyl: degrees per unit of arc length (twist_rate=)
    bool alongParameter = false;  ///< gcyl: scale and twist follow the sweep's parameter, not its arc length

    [[nodiscard]] bool anonymous() const noexcept { return name == "."; }
};

/// "bez2 'profile'": an object as messages name it (the name as
/// printableText() shows it, io/printable.h: never a control character).
[[nodiscard]] std::string labelOf(const SwpObject& object);

/// A parsed, checked model: every reference resolves to an earlier curve,
/// names are unique, counts are valid.
struct SwpModel {
    std::vector<SwpObject> objects;

    /// Index of the object with this name, if any (never for ".").
    [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const noexcept;
};

}  // namespace swept
