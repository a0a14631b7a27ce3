#include "swept/scene/swp_model.h"

namespace swept {

// ---------------------------------------------------------------------------
// Model helpers

std::string formatDiagnostic(const Diagnostic& d) {
    const char* severity = d.severity == Diagnostic::Severity::Error     ? "error"
                           : d.severity == Diagnostic::Severity::Warning ? "warning"
                                                                         : "note";
    return d.file + ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) + ": " + severity + ": " +
           d.message;
}

std::string_view keywordOf(ObjectKind kind) noexcept {
    switch (kind) {
        case ObjectKind::Bez2:
            return "bez2";
        case ObjectKind::Bez3:
            return "bez3";
        case ObjectKind::Bsp2:
            return "bsp2";
        case ObjectKind::Bsp3:
            return "bsp3";
        case ObjectKind::Circ:
            return "circ";
        case ObjectKind::Srev:
            return "srev";
        case ObjectKind::Gcyl:
            return "gcyl";
        case ObjectKind::Bezier2:
            return "bezier2";
        case ObjectKind::Bezier3:
            return "bezier3";
        case ObjectKind::BSpline2:
            return "bspline2";
        case ObjectKind::BSpline3:
            return "bspline3";
        case ObjectKind::Nurbs2:
            return "nurbs2";
        case ObjectKind::Nurbs3:
            return "nurbs3";
        case ObjectKind::Hermite2:
            return "hermite2";
        case ObjectKind::Hermite3:
            return "hermite3";
        case ObjectKind::Catmull2:
            return "catmull2";
        case ObjectKind::Catmull3:
            return "catmull3";
        case ObjectKind::Interp2:
            return "interp2";
        case ObjectKind::Interp3:
            return "interp3";
    }
    return "?";
}

std::string_view nameOf(KnotMode mode) noexcept {
    switch (mode) {
        case KnotMode::Clamped:
            return "clamped";
        case KnotMode::Uniform:
            return "uniform";
        case KnotMode::Closed:
            return "closed";
        case KnotMode::Explicit:
            return "explicit";
    }
    return "?";
}

std::string_view nameOf(SplineParam param) noexcept {
    switch (param) {
        case SplineParam::Uniform:
            return "uniform";
        case SplineParam::Chordal:
            return "chordal";
        case SplineParam::Centripetal:
            return "centripetal";
    }
    return "?";
}

std::string_view nameOf(FrameMode mode) noexcept {
    switch (mode) {
        case FrameMode::Rmf:
            return "rmf";
        case FrameMode::Mit:
            return "mit";
        case FrameMode::Frenet:
            return "frenet";
    }
    return "?";
}

std::optional<FrameMode> parseFrameMode(std::string_view text) noexcept {
    if (text == "rmf") return FrameMode::Rmf;
    if (text == "mit") return FrameMode::Mit;
    if (text == "frenet") return FrameMode::Frenet;
    return std::nullopt;
}

bool isCurve(ObjectKind kind) noexcept { return kind != ObjectKind::Srev && kind != ObjectKind::Gcyl; }

bool isPlanarCurve(ObjectKind kind) noexcept {
    switch (kind) {
        case ObjectKind::Bez2:
        case ObjectKind::Bsp2:
        case ObjectKind::Circ:
        case ObjectKind::Bezier2:
        case ObjectKind::BSpline2:
        case ObjectKind::Nurbs2:
        case ObjectKind::Hermite2:
        case ObjectKind::Catmull2:
        case ObjectKind::Interp2:
            return true;
        default:
            return false;
    }
}

bool isCourseKind(ObjectKind kind) noexcept { return kind <= ObjectKind::Gcyl; }

bool hasDegree(ObjectKind kind) noexcept {
    return kind == ObjectKind::Bezier2 || kind == ObjectKind::Bezier3 || kind == ObjectKind::BSpline2 ||
           kind == ObjectKind::BSpline3 || kind == ObjectKind::Nurbs2 || kind == ObjectKind::Nurbs3;
}

std::string labelOf(const SwpObject& object) { return std::string(keywordOf(object.kind)) + " '" + object.name + "'"; }

std::optional<std::size_t> SwpModel::find(std::string_view name) const noexcept {
    if (name == ".") return std::nullopt;
    for (std::size_t i = 0; i < objects.size(); ++i)
        if (objects[i].name == name) return i;
    return std::nullopt;
}

}  // namespace swept
