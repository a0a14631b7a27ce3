// swept: SWP models to meshes from the command line.
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "subcommand.h"
#include "swept/io/fd_output.h"
#include "swept/version.h"

namespace {

using namespace swept::cli;

/// Every subcommand, in the order --help lists them. Adding one is a row
/// here and its cmd_NAME.cpp.
const Subcommand kSubcommands[] = {
    {"build", "build the named surfaces of a model and write them as OBJ", setUpBuild},
    {"sample", "print the samples and frames of one curve as CSV", setUpSample},
    {"check", "build every surface and check its mesh; exit 1 if any check fails", setUpCheck},
    {"render", "render a model to a PNG image without a display (OpenGL through EGL)", setUpRender},
    {"demo", "build the built-in demo model and write it with its source", setUpDemo},
    {"info",
     "describe each curve: type, degree, pieces, continuity at every joint, arc length, tight bounding box, "
     "largest curvature",
     setUpInfo},
    {"flatten", "print one curve as a polyline within --tolerance of it (CSV of u, x, y, z)", setUpFlatten},
    {"svg", "write the model's 2D curves as SVG paths", setUpSvg},
    {"ease", "evaluate a CSS cubic-bezier() timing function: print x,y pairs", setUpEase},
    {"view", "open a model in the interactive viewer; drag control points, save with Ctrl+S", setUpView},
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

}  // namespace

int main(int argc, char** argv) {
    StandardOutput standardOutput;
    CLI::App app{
        "swept: parametric curves and the surfaces swept from them.\n"
        "Reads SWP models (the MIT 6.837 format, extended; see docs/swp-format.md)."};
    app.set_version_flag("--version", std::string("swept ") + SWEPT_VERSION_STRING);
    app.require_subcommand(1);

    CLI::App* commands[kSubcommandCount];
    RunCommand runs[kSubcommandCount];
    for (std::size_t i = 0; i < kSubcommandCount; ++i) {
        commands[i] = app.add_subcommand(kSubcommands[i].name, kSubcommands[i].description);
        runs[i] = kSubcommands[i].setUp(*commands[i]);
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return standardOutput.finish(code == 0 ? kOk : kBadUsage);
    }
    for (std::size_t i = 0; i < kSubcommandCount; ++i)
        if (*commands[i]) return standardOutput.finish(runGuarded(kSubcommands[i].name, runs[i]));
    return kBadUsage;
}
