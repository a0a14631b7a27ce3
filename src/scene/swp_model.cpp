#include "swept/scene/swp_model.h"

#include "swept/scene/object_kinds.h"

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

std::string_view keywordOf(ObjectKind kind) noexcept { return kindInfo(kind).keyword; }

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

std::string_view nameOf(CatmullRomParam param) noexcept {
    switch (param) {
        case CatmullRomParam::Uniform:
            return "uniform";
        case CatmullRomParam::Chordal:
            return "chordal";
        case CatmullRomParam::Centripetal:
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

bool isCurve(ObjectKind kind) noexcept { return kindInfo(kind).dimension != 0; }

bool isPlanarCurve(ObjectKind kind) noexcept { return kindInfo(kind).dimension == 2; }

bool isCourseKind(ObjectKind kind) noexcept { return kindInfo(kind).course; }

bool hasDegree(ObjectKind kind) noexcept { return kindInfo(kind).hasDegree; }

std::string labelOf(const SwpObject& object) { return std::string(keywordOf(object.kind)) + " '" + object.name + "'"; }

std::optional<std::size_t> SwpModel::find(std::string_view name) const noexcept {
    if (name == ".") return std::nullopt;
    for (std::size_t i = 0; i < objects.size(); ++i)
        if (objects[i].name == name) return i;
    return std::nullopt;
}

}  // namespace swept
