// The key=value options of SWP objects (docs/swp-format.md): one row per
// option with its key, how its value is read and what a bad value gets as
// a message. Which kinds take an option is in their rows of the kind table.
// Private to the parser.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swept/math/span.h"
#include "swept/scene/object_kinds.h"
#include "swept/scene/swp_model.h"

namespace swept::swp {

/// Reads an option's value (lowercased unless the option keepsCase) into `object`; the error
/// message when the value is not one the option takes (`label` names the
/// object, as labelOf does).
using ApplyOption = std::optional<std::string> (*)(SwpObject& object, const std::string& label,
                                                   const std::string& value);

struct OptionInfo {
    OptionKey key;
    std::string_view name;  ///< as written before '='
    ApplyOption apply;
    std::string_view example;  ///< a value, for messages: "z" for axis=z
    bool keepsCase = false;    ///< the value is read as written (it may be a name), not lowercased
};

/// Every option, in the order of OptionKey.
[[nodiscard]] Span<const OptionInfo> options() noexcept;

/// The option written `name` (lowercase), if any.
[[nodiscard]] const OptionInfo* optionNamed(std::string_view name) noexcept;

/// "frames=, up= or tolerance=": the options of a set, in table order.
[[nodiscard]] std::string listOptions(OptionSet set);

/// The kinds that take an option, as messages name them: "srev", "curves",
/// "curves and gcyl", "bspline and nurbs".
[[nodiscard]] std::string ownersOf(OptionKey key);

/// Comma-separated finite numbers; nullopt and `problem` ("found 'x'",
/// "number 'x' is out of range") when the text is something else.
[[nodiscard]] std::optional<std::vector<double>> parseList(const std::string& text, std::string& problem);

}  // namespace swept::swp
