// What the fuzz targets and the regression tests do with a model: parse it,
// check what the parser says, and, once it is accepted, everything the
// command line would do with it (build, sample, write OBJ and SVG, the
// measures of `swept info`), all in memory, with the outputs checked.
//
// Shared by the libFuzzer targets of this folder and by the normal test
// suite (tests/regressions/), so that a regression file runs the very code
// that found it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "swept/scene/build.h"
#include "swept/scene/swp_model.h"
#include "swept/scene/swp_parse.h"

namespace swept::fuzz {

/// The name every model is parsed under, and that its diagnostics must carry.
inline constexpr std::string_view kModelName = "fuzz.swp";

/// Inputs beyond this many bytes are skipped by the targets: they find
/// nothing a small one does not, only more slowly.
inline constexpr std::size_t kMaxInputBytes = 4096;

/// Budgets that bound the work of one model.
struct PipelineLimits {
    /// BuildOptions::maxMemoryBytes: one surface (or curve) and what it needs.
    std::uint64_t objectBytes = std::uint64_t(1) << 20;
    /// The estimates of all objects together; a model over it is parsed and
    /// measured but not built (it would only be slow, not wrong).
    std::uint64_t totalBytes = std::uint64_t(2) << 20;
};

/// Command-line options a model asks for, on a line of the form
/// `# options: --compat mit6837 --frames mit --tolerance 0.01` anywhere in
/// the text (a comment, so the file stays a valid model for the CLI). Other
/// words, and a tolerance that is not a finite positive number, are ignored.
[[nodiscard]] BuildOptions optionsOfText(std::string_view text, const PipelineLimits& limits);

/// What happened to a model.
struct PipelineReport {
    /// Parsed without errors and within the per-object budget.
    bool accepted = false;
    /// Accepted, but over PipelineLimits::totalBytes: measured, not built.
    bool overTotalBudget = false;
    /// The parse errors, or the budget errors, of a model not accepted.
    std::vector<Diagnostic> errors;
    /// Broken promises, each in words: a non-finite number in an output
    /// (OBJ or SVG text, samples, frames, the measures of `info`), an error
    /// without a place in the text, a model that does not read back the same
    /// after formatSwp. Empty when all is well.
    std::vector<std::string> problems;
};

/// The parser's promises about one parse of `text` (errors exactly when no
/// model, each at a place inside the text, capped at kMaxParseErrors; the
/// model's formatSwp text parses to a model that formats the same); the
/// broken ones are appended to `problems`.
void checkParse(std::string_view text, const ParseResult& parsed, std::vector<std::string>& problems);

/// Parses `text`, then builds and writes everything of an accepted model in
/// memory. Exceptions from the library are not caught: none is documented,
/// so one escaping is a failure for the caller to report.
[[nodiscard]] PipelineReport runPipeline(std::string_view text, const PipelineLimits& limits = {});

/// The body of a fuzz target: skips inputs over kMaxInputBytes (-1: not
/// added to the corpus), runs `check` on the text, and when it reports
/// problems prints them, prefixed by the target's name, and traps.
int fuzzOneInput(const char* target, const std::uint8_t* data, std::size_t size,
                 std::vector<std::string> (*check)(std::string_view text));

/// Non-finite numbers ("nan", "inf", in any case and sign) in the lines of
/// an OBJ text that hold numbers (all but `o` and `#` lines).
[[nodiscard]] std::size_t nonFiniteInObj(std::string_view obj);

/// Non-finite numbers in an SVG text, outside the id and data-name
/// attributes (which hold curve names).
[[nodiscard]] std::size_t nonFiniteInSvg(std::string_view svg);

}  // namespace swept::fuzz
