// The SWP parser: text in, a checked model or located errors out.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "swept/scene/swp_model.h"

namespace swept {

/// What parseSwp found.
struct ParseResult {
    std::optional<SwpModel> model;  ///< set exactly when there are no errors
    std::vector<Diagnostic> errors;
    std::vector<Diagnostic> warnings;
    /// Uses of swept's extensions (comments, keyword case, options), which
    /// the course's own program rejects; worth showing in --compat mode.
    std::vector<Diagnostic> extensions;
};

/// Most errors reported for one file; the parser stops after that.
inline constexpr std::size_t kMaxParseErrors = 100;

/// Most warnings (and notes of extensions) kept for one file; the rest are
/// counted, in one last warning ("N more warnings from here on, not shown")
/// or note.
inline constexpr std::size_t kMaxParseWarnings = 100;

/// Parses SWP text (reference README §6; extensions in docs/swp-format.md).
///
/// Every file the course's program accepts gives the same objects here.
/// What it rejects, silently truncates or crashes on is an error with
/// file, line and column. The parser does not stop at the first error: it
/// resumes at the next object keyword and reports all it finds (up to
/// kMaxParseErrors) and up to kMaxParseWarnings warnings. It never throws and never reads outside `text`.
[[nodiscard]] ParseResult parseSwp(std::string_view text, std::string_view fileName);

}  // namespace swept
