// The scene of an SWP model: named curves and surfaces in file order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swept/math/vec.h"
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

/// The object types of the format (reference README §6.1).
enum class ObjectKind { Bez2, Bez3, Bsp2, Bsp3, Circ, Srev, Gcyl };

/// How the frames of a sweep are computed (see frame/).
enum class FrameMode {
    Rmf,     ///< rotation-minimizing (double reflection), swept's default
    Mit,     ///< the course's recursion with binormal seed +z and loop correction
    Frenet,  ///< the classical Frenet frame
};

[[nodiscard]] std::string_view keywordOf(ObjectKind kind) noexcept;
[[nodiscard]] std::string_view nameOf(FrameMode mode) noexcept;
[[nodiscard]] std::optional<FrameMode> parseFrameMode(std::string_view text) noexcept;
[[nodiscard]] bool isCurve(ObjectKind kind) noexcept;
/// bez2, bsp2 and circ: curves of the xy-plane, the only valid profiles.
[[nodiscard]] bool isPlanarCurve(ObjectKind kind) noexcept;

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
    std::vector<Point3> points;  ///< control points (z = 0 for 2D kinds)
    double radius = 0.0;         ///< circ
    NameRef profile;             ///< srev, gcyl
    NameRef sweep;               ///< gcyl
    // Options (key=value after the fields; docs/swp-format.md).
    std::optional<FrameMode> frames;  ///< curves, gcyl
    std::optional<Vec3> up;           ///< curves, gcyl: direction of the first normal
    Axis axis = Axis::Y;              ///< srev
    Point2 center{0.0, 0.0};          ///< circ

    [[nodiscard]] bool anonymous() const noexcept { return name == "."; }
};

/// "bez2 'profile'": an object as messages name it.
[[nodiscard]] std::string labelOf(const SwpObject& object);

/// A parsed, checked model: every reference resolves to an earlier curve,
/// names are unique, counts are valid.
struct SwpModel {
    std::vector<SwpObject> objects;

    /// Index of the object with this name, if any (never for ".").
    [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const noexcept;
};

}  // namespace swept
