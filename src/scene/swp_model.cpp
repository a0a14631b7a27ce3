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
    return kind == ObjectKind::Bez2 || kind == ObjectKind::Bsp2 || kind == ObjectKind::Circ;
}

std::string labelOf(const SwpObject& object) { return std::string(keywordOf(object.kind)) + " '" + object.name + "'"; }

std::optional<std::size_t> SwpModel::find(std::string_view name) const noexcept {
    if (name == ".") return std::nullopt;
    for (std::size_t i = 0; i < objects.size(); ++i)
        if (objects[i].name == name) return i;
    return std::nullopt;
}

}  // namespace swept
