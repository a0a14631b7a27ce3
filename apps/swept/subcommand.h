// The subcommands of the swept program. Each is one row of kSubcommands
// (main.cpp) and one file, cmd_NAME.cpp, that defines its options and what
// it does; main.cpp walks the table to set up the command line.
#pragma once

#include <functional>
#include <iosfwd>

namespace CLI {
class App;
}

namespace swept::cli {

/// Exit statuses of the program.
enum Exit : int { kOk = 0, kBadInput = 1, kBadUsage = 2 };

/// What a subcommand does once the command line is parsed; returns the
/// program's exit status.
using RunCommand = std::function<int(std::ostream& out, std::ostream& err)>;

/// One subcommand: its name and one-line description (as --help lists
/// them), and the function that defines its options on `cmd` and returns
/// how to run it (the options' values live in that function's state).
struct Subcommand {
    const char* name;
    const char* description;
    RunCommand (*setUp)(CLI::App& cmd);
    bool hasQuiet = true;  ///< takes -q: it prints reports or warnings that -q can hold back
};

RunCommand setUpBuild(CLI::App& cmd);
RunCommand setUpSample(CLI::App& cmd);
RunCommand setUpCheck(CLI::App& cmd);
RunCommand setUpRender(CLI::App& cmd);
RunCommand setUpDemo(CLI::App& cmd);
RunCommand setUpInfo(CLI::App& cmd);
RunCommand setUpFlatten(CLI::App& cmd);
RunCommand setUpSvg(CLI::App& cmd);
RunCommand setUpEase(CLI::App& cmd);
RunCommand setUpView(CLI::App& cmd);

}  // namespace swept::cli
