// The edit distance of two words, for "did you mean ...?" hints.
#pragma once

#include <cstddef>
#include <string_view>

namespace swept {

/// Edit distance of `a` and `b` counting insertions, deletions,
/// substitutions and swaps of neighbouring letters, one each (optimal
/// string alignment: "bulid" is one swap from "build"). O(|a| |b|) time,
/// O(|b|) memory.
[[nodiscard]] std::size_t editDistance(std::string_view a, std::string_view b);

}  // namespace swept
