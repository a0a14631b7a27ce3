// Shell completions (bash, zsh, fish) and the man page, generated from the
// command line's own definitions (the CLI11 app), so that they list what
// --help lists: `swept --generate-completions bash|zsh|fish` and
// `swept --generate-man`, run by the build (CMakeLists.txt) and installed.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace swept::cli {

/// One option of a subcommand, as the generators see it.
struct OptionSpec {
    std::vector<std::string> shortNames;  ///< "o" for -o
    std::vector<std::string> longNames;   ///< "output" for --output
    std::string positional;               ///< "MODEL" for a positional, else ""
    bool takesValue = false;
    bool repeatable = false;
    std::vector<std::string> choices;  ///< the values an IsMember check allows; empty: any (a file, a number)
    std::string description;
};

/// One subcommand.
struct CommandSpec {
    std::string name, description;
    std::vector<OptionSpec> options;  ///< without -h/--help
};

/// The subcommands of `app` with their options, in definition order.
std::vector<CommandSpec> describeCommands(const CLI::App& app);

std::string bashCompletion(const std::vector<CommandSpec>& commands);
std::string zshCompletion(const std::vector<CommandSpec>& commands);
std::string fishCompletion(const std::vector<CommandSpec>& commands);
/// The man page, swept(1), in roff (man(7) macros).
std::string manPage(const CLI::App& app, const std::vector<CommandSpec>& commands);

/// `swept --generate-completions SHELL` or `swept --generate-man` (args
/// without the program's name); exit status.
int runGenerator(const CLI::App& app, const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace swept::cli
