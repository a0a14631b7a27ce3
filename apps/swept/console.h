// How the program talks to its user: how much it says (-q, -v) and whether
// "error:" and "warning:" are coloured (--color, NO_COLOR), the options
// every subcommand takes (view all but -q).
#pragma once

#include <chrono>
#include <cstdint>
#include <initializer_list>
#include <iosfwd>
#include <memory>
#include <streambuf>
#include <string>

namespace CLI {
class App;
}

namespace swept::cli {

/// --color: auto colours a terminal unless NO_COLOR is set to a non-empty
/// value (https://no-color.org); always and never are what they say.
enum class ColorWhen { Auto, Always, Never };

/// The options every subcommand takes, and the run's clock.
struct Console {
    bool quiet = false;    ///< -q: only errors
    bool verbose = false;  ///< -v: also timings, sizes and what was written
    std::string colorText = "auto";
    std::string command;  ///< the subcommand being run, for messages
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

/// The program's one Console: set while the command line is read, and only
/// read once a command runs (the jobs of `swept build -j` read it from
/// several threads at once, which is safe as long as nothing writes it).
Console& console();

/// Adds -q/--quiet (when `quiet`), -v/--verbose and --color to `cmd`,
/// stored in console().
void addConsoleOptions(CLI::App& cmd, bool quiet = true);

/// Whether standard error gets colour: `when` with the terminal and the
/// environment (NO_COLOR) as given.
bool wantColor(ColorWhen when, bool isTerminal, const char* noColor);

/// --color's text read; nullopt-like false when it is none of auto, always, never.
bool parseColorWhen(const std::string& text, ColorWhen& when);

/// A stream buffer over another that colours, in each line it passes on,
/// the first "error:", "warning:" or "note:" that starts the line or
/// follows ": " (the place formatDiagnostic and the commands put them):
/// bold red, bold magenta and bold cyan, as GCC colours them.
class ColorLines : public std::streambuf {
public:
    explicit ColorLines(std::streambuf* target) : target_(target) {}
    ColorLines(const ColorLines&) = delete;
    ColorLines& operator=(const ColorLines&) = delete;
    ~ColorLines() override { sync(); }

    /// `line` with its severity word coloured (the line as it is when it has none).
    static std::string colored(const std::string& line);

protected:
    int_type overflow(int_type c) override;
    int sync() override;

private:
    std::streambuf* target_;
    std::string line_;
};

/// A duration for people: "0.0863 ms", "12.3 ms", "1.25 s".
std::string secondsText(double seconds);

/// The time since the run started, as secondsText.
std::string elapsedText();

/// A byte count for people: "812 bytes", "12.3 KiB", "4.1 MiB", "2.0 GiB".
std::string bytesText(std::uint64_t bytes);

/// `value` divided by `step` once for each unit of `units` it passes
/// (while at least `carry` and units are left), printed with `format`
/// ("%.1f %s": the number, then the unit): what bytesText and the progress
/// line's counts share.
std::string unitText(double value, double step, double carry, std::initializer_list<const char*> units,
                     const char* format);

/// Writes "swept COMMAND: TEXT" on `err` when -v was given.
void verboseNote(std::ostream& err, const std::string& text);

}  // namespace swept::cli
