// "Did you mean ...?": the names close to what was typed.
#pragma once

#include <string>
#include <vector>

namespace swept::cli {

/// The names of `names` that `typed` may have meant, closest first: those
/// within an edit distance (math/edit_distance.h) of 1 (2 for words of 5 or more letters, at most
/// a third of the word), and those that start with it.
std::vector<std::string> closeMatches(const std::string& typed, const std::vector<std::string>& names);

/// "'a'", "'a' or 'b'", "'a', 'b' or 'c'".
std::string quotedAlternatives(const std::vector<std::string>& names);

}  // namespace swept::cli
