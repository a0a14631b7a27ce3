#include "swept/scene/object_kinds.h"

#include <array>
#include <cassert>

namespace swept {

namespace {

constexpr OptionSet kSweepOptions = optionBit(OptionKey::Frames) | optionBit(OptionKey::Up);
constexpr OptionSet kCurveOptions = kSweepOptions | optionBit(OptionKey::Tolerance);
constexpr OptionSet kKnotOptions = kCurveOptions | optionBit(OptionKey::Knots);
constexpr OptionSet kThroughOptions = kCurveOptions | optionBit(OptionKey::Closed);
constexpr OptionSet kRevolutionOptions = optionBit(OptionKey::Axis) | optionBit(OptionKey::Uv) |
                                         optionBit(OptionKey::Tolerance) | optionBit(OptionKey::Caps) |
                                         optionBit(OptionKey::Angle) | optionBit(OptionKey::Turns) |
                                         optionBit(OptionKey::Pitch);
constexpr OptionSet kPatchOptions = optionBit(OptionKey::Tolerance);
constexpr OptionSet kCylinderOptions = kSweepOptions | optionBit(OptionKey::Uv) | optionBit(OptionKey::Tolerance) |
                                       optionBit(OptionKey::Caps) | optionBit(OptionKey::Scale) |
                                       optionBit(OptionKey::Twist) | optionBit(OptionKey::TwistRate) |
                                       optionBit(OptionKey::Along) | optionBit(OptionKey::Holes);

using F = KindFamily;
using R = PointRule;

// clang-format off
constexpr OptionSet kTextOptions = optionBit(OptionKey::Tolerance) | optionBit(OptionKey::Font) |
                                   optionBit(OptionKey::Size) | optionBit(OptionKey::Align) |
                                   optionBit(OptionKey::Spacing) | optionBit(OptionKey::Line);
constexpr OptionSet kSvgOptions = optionBit(OptionKey::Tolerance) | optionBit(OptionKey::Id) | optionBit(OptionKey::Scale);

constexpr std::array<ObjectKindInfo, 27> kObjectKinds = {{
    // kind                  keyword     family            dim course degree fixed options                                        points             stem        description
    {ObjectKind::Bez2,     "bez2",     F::CourseBezier,  2, true,  false, 0, kCurveOptions,                                   R::CubicBezier,    "bez2",     "piecewise cubic Bezier"},
    {ObjectKind::Bez3,     "bez3",     F::CourseBezier,  3, true,  false, 0, kCurveOptions,                                   R::CubicBezier,    "bez3",     "piecewise cubic Bezier"},
    {ObjectKind::Bsp2,     "bsp2",     F::CourseBSpline, 2, true,  false, 0, kCurveOptions,                                   R::CubicBSpline,   "bsp2",     "uniform cubic B-spline"},
    {ObjectKind::Bsp3,     "bsp3",     F::CourseBSpline, 3, true,  false, 0, kCurveOptions,                                   R::CubicBSpline,   "bsp3",     "uniform cubic B-spline"},
    {ObjectKind::Circ,     "circ",     F::Circle,        2, true,  false, 0, kSweepOptions | optionBit(OptionKey::Center) | optionBit(OptionKey::Tolerance),
                                                                                                                           R::None,           "circ",     "circle (exact: rational quadratic quarter arcs)"},
    {ObjectKind::Srev,     "srev",     F::Revolution,    0, true,  false, 0, kRevolutionOptions, R::None,    "srev",     "surface"},
    {ObjectKind::Gcyl,     "gcyl",     F::Cylinder,      0, true,  false, 0, kCylinderOptions,
                                                                                                                           R::None,           "gcyl",     "surface"},
    {ObjectKind::Bezier2,  "bezier2",  F::Bezier,        2, false, true, 0,  kCurveOptions,                                   R::BezierOfDegree, "bezier",   "piecewise Bezier"},
    {ObjectKind::Bezier3,  "bezier3",  F::Bezier,        3, false, true, 0,  kCurveOptions,                                   R::BezierOfDegree, "bezier",   "piecewise Bezier"},
    {ObjectKind::BSpline2, "bspline2", F::BSpline,       2, false, true, 0,  kKnotOptions,                                    R::BSplineOfDegree, "bspline", "B-spline"},
    {ObjectKind::BSpline3, "bspline3", F::BSpline,       3, false, true, 0,  kKnotOptions,                                    R::BSplineOfDegree, "bspline", "B-spline"},
    {ObjectKind::Nurbs2,   "nurbs2",   F::Nurbs,         2, false, true, 0,  kKnotOptions | optionBit(OptionKey::Weights),    R::BSplineOfDegree, "nurbs",   "NURBS"},
    {ObjectKind::Nurbs3,   "nurbs3",   F::Nurbs,         3, false, true, 0,  kKnotOptions | optionBit(OptionKey::Weights),    R::BSplineOfDegree, "nurbs",   "NURBS"},
    {ObjectKind::Hermite2, "hermite2", F::Hermite,       2, false, false, 0, kCurveOptions,                                   R::HermitePairs,   "hermite",  "cubic Hermite spline"},
    {ObjectKind::Hermite3, "hermite3", F::Hermite,       3, false, false, 0, kCurveOptions,                                   R::HermitePairs,   "hermite",  "cubic Hermite spline"},
    {ObjectKind::Catmull2, "catmull2", F::CatmullRom,    2, false, false, 0, kThroughOptions | optionBit(OptionKey::Param),   R::ThroughDistinctPoints, "catmull",  "Catmull-Rom spline"},
    {ObjectKind::Catmull3, "catmull3", F::CatmullRom,    3, false, false, 0, kThroughOptions | optionBit(OptionKey::Param),   R::ThroughDistinctPoints, "catmull",  "Catmull-Rom spline"},
    {ObjectKind::Interp2,  "interp2",  F::Interpolating, 2, false, false, 0, kThroughOptions,                                 R::ThroughDistinctPoints, "interp",   "cubic spline through the points"},
    {ObjectKind::Interp3,  "interp3",  F::Interpolating, 3, false, false, 0, kThroughOptions,                                 R::ThroughDistinctPoints, "interp",   "cubic spline through the points"},
    {ObjectKind::Conic2,   "conic2",   F::Conic,         2, false, false, 3, kCurveOptions | optionBit(OptionKey::W),      R::None,           "conic2",   "conic arc (rational quadratic Bezier)"},
    {ObjectKind::Patch,    "patch",    F::PatchSet,      0, false, false, 0, kPatchOptions | optionBit(OptionKey::Weights), R::None,          "patch",    "Bezier patches"},
    {ObjectKind::Nsurf,    "nsurf",    F::SplineSurface, 0, false, false, 0, kPatchOptions | optionBit(OptionKey::Weights) | optionBit(OptionKey::KnotsU) | optionBit(OptionKey::KnotsV),
                                                                                                                           R::None,           "nsurf",    "B-spline surface"},
    {ObjectKind::Bpt,      "bpt",      F::PatchFile,     0, false, false, 0, kPatchOptions,                                   R::None,           "bpt",      "Bezier patches from a BPT file"},
    {ObjectKind::Loft,     "loft",     F::Lofted,        0, false, false, 0, kPatchOptions | optionBit(OptionKey::Closed) | optionBit(OptionKey::Caps), R::None, "loft",     "surface through section curves"},
    {ObjectKind::Extrude,  "extrude",  F::Extruded,      0, false, false, 0, kPatchOptions | optionBit(OptionKey::Caps) | optionBit(OptionKey::Z) | optionBit(OptionKey::Bevel), R::None, "extrude",  "closed curves extruded along z"},
    {ObjectKind::Text,     "text",     F::TextFigure,    2, false, false, 0, kTextOptions,                                    R::None,           "text",     "text outlined in a font"},
    {ObjectKind::Svg,      "svg",      F::SvgFigure,     2, false, false, 0, kSvgOptions,                                     R::None,           "svg",      "shapes of an SVG file"},
}};
// clang-format on

/// Row i describes the kind whose value is i.
constexpr bool rowsInOrder() {
    for (std::size_t i = 0; i < kObjectKinds.size(); ++i)
        if (static_cast<std::size_t>(kObjectKinds[i].kind) != i) return false;
    return true;
}
static_assert(rowsInOrder(), "kObjectKinds lists the kinds in the order of ObjectKind");

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

}  // namespace

Span<const ObjectKindInfo> objectKinds() noexcept { return {kObjectKinds.data(), kObjectKinds.size()}; }

const ObjectKindInfo& kindInfo(ObjectKind kind) noexcept {
    const auto i = static_cast<std::size_t>(kind);
    assert(i < kObjectKinds.size());
    return kObjectKinds[i];
}

const ObjectKindInfo* kindOfKeyword(std::string_view word) noexcept {
    for (const ObjectKindInfo& row : kObjectKinds) {
        if (row.keyword.size() != word.size()) continue;
        bool same = true;
        for (std::size_t i = 0; i < word.size() && same; ++i) same = lower(word[i]) == row.keyword[i];
        if (same) return &row;
    }
    return nullptr;
}

std::size_t maxKeywordLength() noexcept {
    std::size_t longest = 0;
    for (const ObjectKindInfo& row : kObjectKinds) longest = std::max(longest, row.keyword.size());
    return longest;
}

std::string describeKind(const SwpObject& o) {
    const ObjectKindInfo& row = kindInfo(o.kind);
    const std::string what(row.description);
    switch (row.family) {
        case KindFamily::BSpline:
        case KindFamily::Nurbs:
            return what + ", " + std::string(nameOf(o.knotMode)) + " knots";
        case KindFamily::CatmullRom:
            return (o.closed ? "closed " : "") + what + ", " + std::string(nameOf(o.param)) + " parameter";
        case KindFamily::Interpolating:
            return (o.closed ? "periodic " : "natural ") + what;
        case KindFamily::Conic: {
            const double w = o.weights.empty() ? 1.0 : o.weights[1];
            return what + ": " + (w == 1.0 ? "a parabola" : w < 1.0 ? "an ellipse" : "a hyperbola");
        }
        default:
            return what;
    }
}

}  // namespace swept
