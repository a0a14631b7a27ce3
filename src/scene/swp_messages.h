// The wording helpers of the SWP parser's messages: quoting input, counting
// nouns, listing choices, "did you mean". Private to the parser.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swept/scene/swp_model.h"

namespace swept::swp {

/// The edit distance (math/edit_distance.h) for "did you mean" hints, only
/// between short words of similar length (anything else is no useful hint
/// and would cost length² per pair); nullopt for such pairs.
[[nodiscard]] std::optional<std::size_t> editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` by editDistance, if one is within 2
/// edits; the first of equally close ones.
[[nodiscard]] std::optional<std::string_view> closestWord(std::string_view word,
                                                          const std::vector<std::string_view>& candidates);

/// A byte of input as a message shows it: printable ASCII as itself,
/// control and non-ASCII bytes as \xNN.
[[nodiscard]] std::string printableByte(char c);

/// A piece of input shown in a message: 'abc', each byte a printableByte,
/// long words cut.
[[nodiscard]] std::string quoted(std::string_view text);

/// "1 control point", "3 control points".
[[nodiscard]] std::string count(std::size_t n, const std::string& noun);

/// "swept takes 0 or a magnitude from 1e-30 to 1e30": the rule of
/// swept/math/number_range.h, for messages about a number outside it.
[[nodiscard]] std::string acceptedRange();

/// "line:column".
[[nodiscard]] std::string at(SourceLoc loc);

/// "a", "a or b", "a, b or c" (`conjunction` "or" or "and").
[[nodiscard]] std::string listOf(const std::vector<std::string_view>& items, std::string_view conjunction);

}  // namespace swept::swp
