// The memory budget is a bound: one estimate for the whole run, made before
// any work, that the run's measured peak resident memory stays within; what
// exceeds it is refused, what runs out of memory anyway is an error, not an
// abort; and standard input that cannot be read is an error.
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <dirent.h>
#include <gtest/gtest.h>

#include "test_support.h"

extern char** environ;

namespace swept::test {
namespace {

/// What the program's standard input is.
enum class Input { Empty, Closed, Directory };

struct MeasuredRun {
    int status = -1;  ///< exit status, -1 when killed by a signal
    int signal = 0;
    std::string err;
    double peakMiB = 0.0;  ///< the child's peak resident memory (wait4)
};

struct RunSetup {
    Input input = Input::Empty;
    /// RLIMIT_AS for the child, 0 for none (then the child is started with
    /// posix_spawn, which shares the parent's memory until exec, so that
    /// its peak is its own).
    rlim_t addressSpace = 0;
};

/// Runs swept with standard output discarded and standard error kept.
MeasuredRun runMeasured(const std::vector<std::string>& args, const RunSetup& setup = {}) {
    const std::string dir = makeTempDir();
    const std::string errPath = dir + "/err", inPath = dir + "/in";
    {
        const int fd = ::open(inPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        ::close(fd);
    }
    std::vector<std::string> argv = {SWEPT_CLI_PATH};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    const char* inputPath = setup.input == Input::Directory ? "/" : inPath.c_str();

    pid_t pid = -1;
    if (setup.addressSpace == 0) {
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        if (setup.input == Input::Closed)
            posix_spawn_file_actions_addclose(&actions, 0);
        else
            posix_spawn_file_actions_addopen(&actions, 0, inputPath, O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (posix_spawn(&pid, cargv[0], &actions, nullptr, cargv.data(), environ) != 0) pid = -1;
        posix_spawn_file_actions_destroy(&actions);
    } else {
        pid = ::fork();
        if (pid == 0) {
            const rlimit limit{setup.addressSpace, setup.addressSpace};
            ::setrlimit(RLIMIT_AS, &limit);
            const int in = setup.input == Input::Closed ? -1 : ::open(inputPath, O_RDONLY);
            ::close(0);
            if (in >= 0) ::dup2(in, 0);
            const int out = ::open("/dev/null", O_WRONLY);
            ::dup2(out, 1);
            const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
            ::dup2(err, 2);
            ::execv(cargv[0], cargv.data());
            ::_exit(127);
        }
    }
    MeasuredRun r;
    if (pid > 0) {
        int status = 0;
        rusage usage{};
        ::wait4(pid, &status, 0, &usage);
        r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
        r.peakMiB = double(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
    }
    r.err = readFile(errPath).value_or("");
    std::remove(errPath.c_str());
    std::remove(inPath.c_str());
    ::rmdir(dir.c_str());
    return r;
}

/// The estimate of a run, in MiB, read from the refusal of a budget of one
/// byte ("the run would need about 290.4 MiB ...").
std::optional<double> estimateMiB(std::vector<std::string> args) {
    args.push_back("--max-memory");
    args.push_back("1");
    const RunResult r = runSwept(args);
    const std::string key = "would need about ";
    const std::size_t at = r.err.find(key);
    if (r.status != 1 || at == std::string::npos) return std::nullopt;
    char* end = nullptr;
    const double value = std::strtod(r.err.c_str() + at + key.size(), &end);
    const std::string unit(end, std::min<std::size_t>(4, std::strlen(end)));
    if (unit == " GiB") return value * 1024.0;
    if (unit == " MiB") return value;
    return value / (1024.0 * 1024.0);  // " bytes"
}

/// The files in `dir` (used by the RLIMIT_AS test, which sanitizer builds skip).
[[maybe_unused]] std::vector<std::string> filesIn(const std::string& dir) {
    std::vector<std::string> names;
    if (DIR* d = ::opendir(dir.c_str())) {
        while (const dirent* e = ::readdir(d))
            if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) names.push_back(e->d_name);
        ::closedir(d);
    }
    return names;
}

/// A tube: a circle of `ring` steps swept along a circle of `path` steps,
/// (ring + 1) (path + 1) vertices.
std::string tube(int ring, int path) {
    return "circ ring " + std::to_string(ring) + " 0.2\ncirc path " + std::to_string(path) +
           " 2\ngcyl tube ring path\n";
}

/// A vase whose profile has three cubic pieces meeting at corners (creases:
/// a second normal per ring and separate normal indices).
std::string vase(int steps, int rings) {
    return "bez2 profile " + std::to_string(steps) +
           " 10 [0 -1] [0.8 -1] [1 -0.5] [0.4 0] [0.3 0.3] [0.6 0.8] [0.7 1] [0.6 1] [0.5 0.9] [0.4 0.9]\n"
           "srev vase " +
           std::to_string(rings) + " profile\n";
}

bool renderUnavailable(const MeasuredRun& r) {
    return r.status != 0 && (r.err.find("EGL") != std::string::npos || r.err.find("OpenGL") != std::string::npos ||
                             r.err.find("without the renderer") != std::string::npos);
}

// The estimate is an honest model of the run's memory: the measured peak is
// never above it (but for 1 MiB: the estimate is printed to 0.1 MiB, and
// pages and the allocator's arenas round up), and, on runs large enough that
// the fixed part does not dominate, not below 90 % of it (80 % for a
// picture, whose GL driver touches more or less of its share with the load). The estimates
// include the program's baseline (12.5 MiB) and, for pictures, the GL
// context's (90 MiB); see docs/cli.md, --max-memory.
TEST(MemoryBudget, PeakResidentMemoryIsWithinTenPercentOfTheEstimate) {
#ifdef SWEPT_ADDRESS_SANITIZER
    GTEST_SKIP() << "peak memory is the sanitizer's there, not swept's";
#endif
    const std::string dir = makeTempDir();
    const std::string tubeModel = writeFile(dir, "tube.swp", tube(400, 1000));
    const std::string vaseModel = writeFile(dir, "vase.swp", vase(1000, 150));
    const std::string small = writeFile(dir, "small.swp", "bez2 p 4 4 [0 0] [1 1] [2 -1] [3 0]\n");
    std::string fourText = "circ r 200 0.2\ncirc p 300 2\n";
    for (const char* name : {"a", "b", "c", "d"}) fourText += std::string("gcyl ") + name + " r p\n";
    const std::string four = writeFile(dir, "four.swp", fourText);
    // The teapot's patches meshed within a tolerance: the patch mesher's
    // working arrays; as STL, every mesh held until the file is written.
    std::string teapot;
    if (const std::optional<std::string> dataDirectory = dataDir()) {
        writeFile(dir, "teapot.bpt", readFile(*dataDirectory + "/teapot.bpt").value_or(""));
        teapot = writeFile(dir, "teapot.swp", "bpt teapot 4 teapot.bpt tolerance=0.0004\n");
    }
    struct Case {
        std::vector<std::string> args;
        bool picture;
    };
    const std::vector<Case> cases = {
        {{"check", tubeModel}, false},
        {{"build", tubeModel, "-o", dir + "/tube.obj"}, false},
        {{"check", vaseModel}, false},
        {{"build", vaseModel, "-o", dir + "/vase/"}, false},
        {{"build", vaseModel, "-o", dir + "/vase.stl"}, false},
        {{"build", vaseModel, "-o", dir + "/vase.3mf"}, false},
        {{"render", small, "-o", dir + "/big.png", "--size", "2048x2048"}, true},
        // Four surfaces held at once, each with its GL copy and llvmpipe's share.
        {{"render", four, "-o", dir + "/four.png"}, true},
    };
    std::vector<Case> all = cases;
    if (!teapot.empty()) all.push_back({{"build", teapot, "-o", dir + "/teapot.obj"}, false});
    for (const Case& c : all) {
        std::string line;
        for (const std::string& a : c.args) line += a + " ";
        SCOPED_TRACE(line);
        const std::optional<double> estimate = estimateMiB(c.args);
        ASSERT_TRUE(estimate) << "no estimate in the refusal of --max-memory 1";
        const MeasuredRun r = runMeasured(c.args);
        if (c.picture && renderUnavailable(r) && !std::getenv("SWEPT_REQUIRE_GL")) {
            std::cout << "[ skipped ] no GL context: " << r.err;
            continue;
        }
        ASSERT_EQ(r.status, 0) << r.err;
        std::cout << "[ memory  ] " << line << ": estimate " << *estimate << " MiB, measured " << r.peakMiB
                  << " MiB, ratio " << r.peakMiB / *estimate << '\n';
        EXPECT_LE(r.peakMiB, *estimate + 1.0);
        // A picture's GL share is llvmpipe's, and how much of it is touched
        // depends on timing: four.swp measured 274 MiB alone and 252 MiB
        // beside a parallel test run (estimate 291 MiB).
        EXPECT_GE(r.peakMiB, (c.picture ? 0.8 : 0.9) * *estimate);
    }
}

// The budget bounds the peak: a run the estimate lets through stays within
// it. The check's edge arrays (16 bytes a triangle corner) were not counted,
// so a tube estimated at 46 MiB took 77 MiB and passed a budget of 60M.
TEST(MemoryBudget, ARunThatPassesTheBudgetStaysWithinIt) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "tube.swp", tube(400, 1000));
    const MeasuredRun r = runMeasured({"check", model, "--max-memory", "60M"});
    if (r.status == 0) {
        EXPECT_LE(r.peakMiB, 60.0) << "the budget let through a run that exceeded it";
    } else {
        EXPECT_EQ(r.status, 1) << r.err;
        EXPECT_NE(r.err.find("tube.swp:3:6: error: the run would need about"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("(gcyl 'tube': "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("more than the memory budget of 60.0 MiB (--max-memory)"), std::string::npos) << r.err;
    }
}

// A refusal comes before any work: nothing is written and the run's peak is
// the program's own.
TEST(MemoryBudget, ARefusalComesBeforeAnyWorkAndWritesNothing) {
#ifdef SWEPT_ADDRESS_SANITIZER
    GTEST_SKIP() << "peak memory is the sanitizer's there, not swept's";
#endif
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "tube.swp", tube(2000, 4000));
    const MeasuredRun r = runMeasured({"build", model, "-o", dir + "/out/tube.obj", "--max-memory", "512M"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("tube.swp:3:6: error: the run would need about 701.9 MiB"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("more than the memory budget of 512.0 MiB"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
    EXPECT_FALSE(fileExists(dir + "/out"));
    EXPECT_LT(r.peakMiB, 32.0);
}

// A picture holds every surface at once (with its copy in GL's buffers), so
// four surfaces that each fit a budget can together exceed it: the budget
// was per surface, and render used four times --max-memory.
TEST(MemoryBudget, RenderCountsEverySurfaceItHolds) {
    const std::string dir = makeTempDir();
    const std::string curves = "circ r 200 0.2\ncirc p 300 2\n";
    const std::string one = writeFile(dir, "one.swp", curves + "gcyl a r p\n");
    std::string text = curves;
    for (const char* name : {"a", "b", "c", "d"}) text += std::string("gcyl ") + name + " r p\n";
    const std::string four = writeFile(dir, "four.swp", text);
    const RunResult build = runSwept({"build", four, "-o", dir + "/four.obj", "--max-memory", "240M"});
    EXPECT_EQ(build.status, 0) << build.err;
    const RunResult single = runSwept({"render", one, "-o", dir + "/one.png", "--max-memory", "240M"});
    if (single.status != 0 && !std::getenv("SWEPT_REQUIRE_GL") &&
        single.err.find("the run would need") == std::string::npos)
        GTEST_SKIP() << "no GL context: " << single.err;
    EXPECT_EQ(single.status, 0) << single.err;
    const RunResult render = runSwept({"render", four, "-o", dir + "/four.png", "--max-memory", "240M"});
    EXPECT_EQ(render.status, 1) << render.err;
    EXPECT_NE(render.err.find("four.swp:3:6: error: the run would need about"), std::string::npos) << render.err;
    EXPECT_NE(render.err.find("more than the memory budget of 240.0 MiB"), std::string::npos) << render.err;
    EXPECT_FALSE(fileExists(dir + "/four.png"));
}

// Only what the command computes counts: a surface far beyond the budget
// (and past 2^32 vertices) does not stop flattening or describing a curve
// beside it, while building it is refused.
TEST(MemoryBudget, AnUnrelatedLargeSurfaceDoesNotStopACurveCommand) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp",
                                        "bezier2 c 1 5 6 [0 0] [1 2] [2 -2] [3 2] [4 -2] [5 0]\n"
                                        "circ big 3000000 1\n"
                                        "srev huge 100000 big\n");
    const RunResult flatten = runSwept({"flatten", model, "--curve", "c", "--tolerance", "1e-3"});
    EXPECT_EQ(flatten.status, 0) << flatten.err;
    EXPECT_EQ(flatten.out.rfind("i,u,x,y,z\n", 0), 0u) << flatten.out;
    for (const char* command : {"info", "sample"}) {
        const RunResult r = runSwept({command, model, "--curve", "c"});
        EXPECT_EQ(r.status, 0) << command << ": " << r.err;
    }
    const RunResult build = runSwept({"build", model, "-o", dir + "/m.obj"});
    EXPECT_EQ(build.status, 1);
    EXPECT_NE(build.err.find("m.swp:3:6: error: srev 'huge' would have"), std::string::npos) << build.err;
    EXPECT_FALSE(fileExists(dir + "/m.obj"));
}

// svg is budgeted too: a circle of radius 1e9 drawn within 1e-3 is
// millions of segments (a 156 MB drawing, held while it is made).
TEST(MemoryBudget, SvgCountsItsSegmentsAndText) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "c.swp", "circ c 8 1e9\n");
    const RunResult r = runSwept({"svg", model, "-o", dir + "/c.svg", "--tolerance", "1e-3", "--max-memory", "256M"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("c.swp:1:6: error: the run would need about"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(circ 'c': "), std::string::npos) << r.err;
    EXPECT_FALSE(fileExists(dir + "/c.svg"));
    const RunResult small = runSwept({"svg", writeFile(dir, "s.swp", "circ c 8 1\n"), "-o", dir + "/s.svg"});
    EXPECT_EQ(small.status, 0) << small.err;
}

// `ease --samples N` writes its rows as it computes them: its memory does
// not grow with N (it held every x and the whole text: 5.8 GB for the
// documented maximum of 100000000).
TEST(MemoryBudget, EaseStreamsItsSamples) {
#ifdef SWEPT_ADDRESS_SANITIZER
    GTEST_SKIP() << "peak memory is the sanitizer's there, not swept's";
#endif
    const MeasuredRun r = runMeasured({"ease", "ease-in-out", "--samples", "1000000"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_LT(r.peakMiB, 16.0);
}

// Out of memory below the budget (an address-space limit here) is an error
// with a message and exit status 1, not an abort, and the unwinding removes
// the output's temporary: the folder stays empty.
TEST(MemoryBudget, RunningOutOfMemoryIsAnErrorThatWritesNothing) {
#ifdef SWEPT_ADDRESS_SANITIZER
    GTEST_SKIP() << "AddressSanitizer reserves more address space than any limit the test could set";
#else
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "tube.swp", tube(1000, 3000));
    const std::string out = makeTempDir();
    RunSetup setup;
    setup.addressSpace = rlim_t(256) << 20;
    const MeasuredRun r = runMeasured({"build", model, "-o", out + "/tube.obj", "--max-memory", "100G"}, setup);
    EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << ": " << r.err;
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("swept build: out of memory"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
    EXPECT_TRUE(filesIn(out).empty()) << filesIn(out).front();
#endif
}

// A size past what a vector can hold (std::length_error, here from knots
// 1e12 apart that the range-relative tolerance merged) is an error with a
// message, never an abort: nothing escapes the command.
TEST(MemoryBudget, NoExceptionEscapesACommand) {
    const std::string dir = makeTempDir();
    const std::string model =
        writeFile(dir, "k.swp", "bspline2 p 8 3 4 [1 0] [2 1] [1 2] [2 3] knots=0,0,0,0,1,1,1,1e12\n");
    for (const char* command : {"info", "sample", "svg"}) {
        SCOPED_TRACE(command);
        std::vector<std::string> args = {command, model};
        if (std::string(command) == "sample") args.insert(args.end(), {"--curve", "p"});
        if (std::string(command) == "svg") args.insert(args.end(), {"-o", dir + "/k.svg"});
        const MeasuredRun r = runMeasured(args);
        EXPECT_EQ(r.signal, 0) << r.err;
        EXPECT_FALSE(r.err.empty());
        EXPECT_FALSE(fileExists(dir + "/k.svg"));
    }
}

// MODEL '-' with standard input closed (`<&-`) or a directory (`< /`) is an
// error naming the reason; both read as an empty model. An empty standard
// input is still an empty model.
TEST(StandardInput, ClosedOrADirectoryIsAnError) {
    RunSetup closed;
    closed.input = Input::Closed;
    const MeasuredRun c = runMeasured({"info", "-"}, closed);
    EXPECT_EQ(c.status, 1);
    EXPECT_EQ(c.err, "swept: cannot read standard input: Bad file descriptor; nothing written\n");
    RunSetup directory;
    directory.input = Input::Directory;
    for (const char* command : {"info", "check"}) {
        const MeasuredRun d = runMeasured({command, "-"}, directory);
        EXPECT_EQ(d.status, 1);
        EXPECT_EQ(d.err, "swept: cannot read standard input: it is a directory; nothing written\n");
    }
    const MeasuredRun empty = runMeasured({"info", "-"});
    EXPECT_EQ(empty.err, "<stdin>: the model has no curves\n");
}

}  // namespace
}  // namespace swept::test
