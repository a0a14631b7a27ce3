// Reading a model for a command: parse, report, check the memory budget
// (what a command writes: command_outputs.h).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "options.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_model.h"

namespace swept::cli {

/// A model read, parsed and checked against the memory budget.
struct Loaded {
    std::string name;  ///< as shown in messages
    SwpModel model;
    BuildOptions options;
};

/// Reads MODEL (a path, or - for standard input), parses it with the
/// command's options and checks the memory budget; diagnostics go to `err`.
std::optional<Loaded> load(const ModelArgs& args, std::ostream& err);

/// The model read from text named `name` in messages.
std::optional<Loaded> loadText(const std::string& text, const std::string& name, const ModelArgs& args,
                               std::ostream& err);

/// The curve named `spec` (a name, or @N for the N-th object of the file);
/// otherwise a message that lists the model's curves.
std::optional<std::size_t> findCurve(const Loaded& m, const std::string& spec, const char* command, std::ostream& err);

}  // namespace swept::cli
