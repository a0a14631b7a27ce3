// swept: SWP models to meshes from the command line.
#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "completions.h"
#include "console.h"
#include "subcommand.h"
#include "suggest.h"
#include "swept/io/fd_output.h"
#include "swept/io/printable.h"
#include "swept/version.h"

namespace {

using namespace swept::cli;

/// Every subcommand, in the order --help lists them. Adding one is a row
/// here and its cmd_NAME.cpp.
const Subcommand kSubcommands[] = {
    {"build",
     "build the named surfaces of one or more models and write them as mesh files (OBJ, STL, PLY, glTF, 3MF) or exact "
     "geometry (STEP, IGES)",
     setUpBuild},
    {"sample", "print the samples and frames of one curve as CSV", setUpSample},
    {"check", "build every surface of each model given and check its mesh; exit 1 if any check fails", setUpCheck},
    {"render", "render a model to a PNG image without a display (OpenGL through EGL)", setUpRender},
    {"demo", "build the built-in demo model and write it with its source", setUpDemo},
    {"info",
     "describe each curve of each model given: type, degree, pieces, continuity at every joint, arc length, "
     "tight bounding box, largest curvature",
     setUpInfo},
    {"flatten", "print one curve as a polyline within --tolerance of it (CSV of u, x, y, z)", setUpFlatten},
    {"svg", "write the model's 2D curves as SVG paths", setUpSvg},
    {"ease", "evaluate a CSS cubic-bezier() timing function: print x,y pairs", setUpEase},
    {"view", "open a model in the interactive viewer; drag control points, save with Ctrl+S", setUpView, false},
};

constexpr std::size_t kSubcommandCount = sizeof kSubcommands / sizeof kSubcommands[0];

/// Standard output through a buffer that keeps the reason of the first
/// failed write (flushed after every output on a terminal, so the viewer's
/// messages show at once), restored and flushed when main ends.
class StandardOutput {
public:
    StandardOutput() : previous_(std::cout.rdbuf(&buffer_)) {
        if (::isatty(STDOUT_FILENO)) std::cout.setf(std::ios::unitbuf);
    }
    StandardOutput(const StandardOutput&) = delete;
    StandardOutput& operator=(const StandardOutput&) = delete;
    ~StandardOutput() {
        std::cout.flush();
        std::cout.rdbuf(previous_);
    }

    /// The command's status, or 1 when what it wrote to standard output did
    /// not all get there (a full disk, /dev/full, a closed descriptor):
    /// checked once for every command, after a last flush.
    int finish(int status) {
        std::cout.flush();
        if (buffer_.error() == 0 && std::cout) return status;
        std::cerr << "swept: cannot write to standard output: "
                  << std::strerror(buffer_.error() != 0 ? buffer_.error() : EIO) << '\n';
        return status == kOk ? kBadInput : status;
    }

private:
    swept::FdOutputBuffer buffer_{STDOUT_FILENO};
    std::streambuf* previous_;
};

/// Runs a subcommand so that nothing escapes it: memory running out (past
/// what --max-memory let through, or under a ulimit) and any other exception
/// become an error message and exit status 1. Catching, rather than letting
/// std::terminate abort, unwinds the stack, so the temporary files of
/// outputs not yet committed are removed by their destructors and no
/// target is touched.
int runGuarded(const char* name, const RunCommand& run) {
    try {
        return run(std::cout, std::cerr);
    } catch (const std::bad_alloc&) {
        std::cerr << "swept " << name << ": out of memory (the system refused memory that --max-memory "
                  << "allowed); nothing written\n";
    } catch (const std::length_error& e) {
        std::cerr << "swept " << name << ": a size beyond what can be allocated (" << e.what()
                  << "); nothing written\n";
    } catch (const std::exception& e) {
        std::cerr << "swept " << name << ": internal error: " << e.what() << "; nothing written\n";
    } catch (...) {
        std::cerr << "swept " << name << ": internal error; nothing written\n";
    }
    return kBadInput;
}

/// The subcommands' names, in the table's order.
std::vector<std::string> subcommandNames() {
    std::vector<std::string> names;
    for (const Subcommand& s : kSubcommands) names.emplace_back(s.name);
    return names;
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

/// What `swept` alone prints: how to go on.
void printShortUsage(std::ostream& err) {
    err << "usage: swept COMMAND [ARGS...]\n"
        << "commands: " << joined(subcommandNames()) << "\n"
        << "'swept help' says what each does; 'swept help COMMAND' (or 'swept COMMAND --help') lists its "
           "options.\n";
}

/// "unknown subcommand 'bulid' (did you mean 'build'?)", or the list of
/// subcommands when none is close.
void reportUnknownSubcommand(const std::string& typed, std::ostream& err) {
    const std::vector<std::string> close = closeMatches(typed, subcommandNames());
    err << "swept: unknown subcommand '" << swept::printableText(typed) << "'";
    if (!close.empty())
        err << " (did you mean " << quotedAlternatives(close) << "?)\n";
    else
        err << "; the subcommands are: " << joined(subcommandNames()) << "\n";
    err << "Run 'swept help' for what each does.\n";
}

/// The subcommand of `app` named `name`; nullptr if there is none.
CLI::App* findSubcommand(CLI::App& app, const std::string& name) {
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
        if (sub->get_name() == name) return sub;
    return nullptr;
}

/// `swept help [COMMAND]`: the program's help (its subcommands), or one
/// subcommand's.
int runHelp(CLI::App& app, const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    if (args.size() == 1 || (args.size() == 2 && (args[1] == "--help" || args[1] == "-h"))) {
        out << app.help();
        return kOk;
    }
    if (args.size() > 2) {
        err << "swept help: expected at most one COMMAND, got " << args.size() - 1 << "\n";
        return kBadUsage;
    }
    CLI::App* sub = findSubcommand(app, args[1]);
    if (!sub) {
        reportUnknownSubcommand(args[1], err);
        return kBadUsage;
    }
    out << sub->help("swept");
    return kOk;
}

/// "swept build: unknown option '--tolerence' (did you mean
/// '--tolerance'?)" for the first long option of `args` that the
/// subcommand args[0] does not have; false (nothing said) when there is
/// none, and CLI11's message stands.
bool reportUnknownOption(CLI::App& app, const std::vector<std::string>& args, std::ostream& err) {
    CLI::App* sub = args.empty() ? nullptr : findSubcommand(app, args[0]);
    if (!sub) return false;
    std::vector<std::string> known;
    for (const CLI::Option* o : sub->get_options())
        for (const std::string& l : o->get_lnames()) known.push_back("--" + l);
    for (std::size_t k = 1; k < args.size(); ++k) {
        if (args[k] == "--") break;  // what follows is positional
        if (args[k].rfind("--", 0) != 0 || args[k].size() == 2) continue;
        const std::string typed = args[k].substr(0, args[k].find('='));
        if (std::find(known.begin(), known.end(), typed) != known.end()) continue;
        err << "swept " << args[0] << ": unknown option '" << swept::printableText(typed) << "'";
        const std::vector<std::string> close = closeMatches(typed, known);
        if (!close.empty())
            err << " (did you mean " << quotedAlternatives(close) << "?)\n";
        else
            err << "; 'swept help " << args[0] << "' lists its options\n";
        return true;
    }
    return false;
}

/// Peak resident memory so far, for -v.
std::string peakMemoryText() {
    rusage usage{};
    if (::getrusage(RUSAGE_SELF, &usage) != 0) return "unknown";
    return bytesText(static_cast<std::uint64_t>(usage.ru_maxrss) * 1024);  // kilobytes on Linux
}

}  // namespace

int main(int argc, char** argv) {
    StandardOutput standardOutput;
    CLI::App app{
        "swept: parametric curves and the surfaces swept from them.\n"
        "Reads SWP models (the MIT 6.837 format, extended; see docs/swp-format.md)."};
    app.name("swept");
    app.set_version_flag("--version", std::string("swept ") + SWEPT_VERSION_STRING);
    app.require_subcommand(1);

    CLI::App* commands[kSubcommandCount];
    RunCommand runs[kSubcommandCount];
    for (std::size_t i = 0; i < kSubcommandCount; ++i) {
        commands[i] = app.add_subcommand(kSubcommands[i].name, kSubcommands[i].description);
        runs[i] = kSubcommands[i].setUp(*commands[i]);
        addConsoleOptions(*commands[i], kSubcommands[i].hasQuiet);
    }
    // Set after the subcommands, which would inherit it.
    app.footer(
        "Run 'swept help COMMAND' or 'swept COMMAND --help' for a command's options (all of them: "
        "docs/cli.md, man swept).");

    // What CLI11 would answer with "A subcommand is required": nothing, a
    // help request, a misspelt subcommand; and the hidden generators of the
    // completions and the man page (docs/cli.md, "Shell completions").
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        printShortUsage(std::cerr);
        return standardOutput.finish(kBadUsage);
    }
    if (args[0] == "help") return standardOutput.finish(runHelp(app, args, std::cout, std::cerr));
    if (args[0] == "--generate-completions" || args[0] == "--generate-man")
        return standardOutput.finish(runGenerator(app, args, std::cout, std::cerr));
    if (args[0].empty() || args[0][0] != '-') {
        if (!findSubcommand(app, args[0])) {
            reportUnknownSubcommand(args[0], std::cerr);
            return standardOutput.finish(kBadUsage);
        }
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (dynamic_cast<const CLI::ExtrasError*>(&e) && reportUnknownOption(app, args, std::cerr))
            return standardOutput.finish(kBadUsage);
        const int code = app.exit(e);
        return standardOutput.finish(code == 0 ? kOk : kBadUsage);
    }
    Console& c = console();
    ColorWhen when = ColorWhen::Auto;
    parseColorWhen(c.colorText, when);  // checked by the option
    std::unique_ptr<ColorLines> colored;
    std::streambuf* plainError = std::cerr.rdbuf();
    if (wantColor(when, ::isatty(STDERR_FILENO) != 0, std::getenv("NO_COLOR"))) {
        colored = std::make_unique<ColorLines>(plainError);
        std::cerr.rdbuf(colored.get());
    }
    int status = kBadUsage;
    for (std::size_t i = 0; i < kSubcommandCount; ++i)
        if (*commands[i]) {
            c.command = kSubcommands[i].name;
            if (c.quiet && c.verbose) {
                std::cerr << "swept " << c.command << ": give -q or -v, not both\n";
                status = kBadUsage;
                break;
            }
            status = runGuarded(kSubcommands[i].name, runs[i]);
            verboseNote(std::cerr, std::string(status == kOk ? "done" : "failed") + " in " + elapsedText() +
                                       ", peak memory " + peakMemoryText());
            break;
        }
    std::cerr.flush();
    std::cerr.rdbuf(plainError);
    return standardOutput.finish(status);
}
