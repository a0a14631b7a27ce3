#include "swept/scene/swp_model.h"

#include <array>

#include "swept/io/printable.h"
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

namespace {

// Names of the option values, indexed by the enums' values.
constexpr std::array<std::string_view, 4> kKnotModeNames = {"clamped", "uniform", "closed", "explicit"};
constexpr std::array<std::string_view, 3> kCatmullRomParamNames = {"uniform", "chordal", "centripetal"};
constexpr std::array<std::string_view, 3> kFrameModeNames = {"rmf", "mit", "frenet"};

}  // namespace

std::string_view nameOf(KnotMode mode) noexcept { return kKnotModeNames[static_cast<std::size_t>(mode)]; }

std::string_view nameOf(CatmullRomParam param) noexcept {
    return kCatmullRomParamNames[static_cast<std::size_t>(param)];
}

std::string_view nameOf(FrameMode mode) noexcept { return kFrameModeNames[static_cast<std::size_t>(mode)]; }

std::optional<FrameMode> parseFrameMode(std::string_view text) noexcept {
    for (std::size_t i = 0; i < kFrameModeNames.size(); ++i)
        if (text == kFrameModeNames[i]) return static_cast<FrameMode>(i);
    return std::nullopt;
}

bool isFigure(ObjectKind kind) noexcept {
    const KindFamily family = kindInfo(kind).family;
    return family == KindFamily::TextFigure || family == KindFamily::SvgFigure;
}

bool isSurface(ObjectKind kind) noexcept { return kindInfo(kind).dimension == 0; }

bool isCurve(ObjectKind kind) noexcept { return !isSurface(kind) && !isFigure(kind); }

bool isPlanarCurve(ObjectKind kind) noexcept { return kindInfo(kind).dimension == 2 && !isFigure(kind); }

bool isCourseKind(ObjectKind kind) noexcept { return kindInfo(kind).course; }

bool hasDegree(ObjectKind kind) noexcept { return kindInfo(kind).hasDegree; }

std::string labelOf(const SwpObject& object) {
    return std::string(keywordOf(object.kind)) + " '" + printableText(object.name) + "'";
}

std::optional<std::size_t> SwpModel::find(std::string_view name) const noexcept {
    if (name == ".") return std::nullopt;
    for (std::size_t i = 0; i < objects.size(); ++i)
        if (objects[i].name == name) return i;
    return std::nullopt;
}

}  // namespace swept
