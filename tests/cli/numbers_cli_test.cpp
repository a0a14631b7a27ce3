// Numbers on the command line and in what the commands print: one reader
// for every numeric option (no NaN, infinity or hexadecimal), no NaN or
// infinity in any output, bounded output, and no hang.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <future>
// GCC 12 warns, wrongly, that std::regex's std::function members may be
// used uninitialized when it is built with the sanitizers (-O1 and -Werror
// make that a failed build): the warning is off for this file alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <regex>
#include <string>
#include <vector>

#include "test_support.h"

namespace swept::test {
namespace {

/// runSwept, failing (and ending the program) if it takes over 60 s.
RunResult runBounded(const std::vector<std::string>& args) {
    auto run = std::async(std::launch::async, [&] { return runSwept(args); });
    if (run.wait_for(std::chrono::seconds(60)) != std::future_status::ready) {
        ADD_FAILURE() << "swept " << args.front() << " did not finish within 60 s: a hang";
        std::_Exit(1);
    }
    return run.get();
}

/// "nan", "-inf", "Infinity" as a number, not inside a word ("radius
/// infinite" is info's text for a curvature of 0).
bool hasNonFinite(const std::string& text) {
    static const std::regex kNonFinite("(^|[^A-Za-z])[-+]?(nan|inf(inity)?)([^A-Za-z]|$)", std::regex::icase);
    return std::regex_search(text, kNonFinite);
}

const char* kCurve = "bez2 c 8 4 [0 0] [1 0] [1 1] [0 1]\nsrev s 8 c\n";

TEST(NumbersCli, ToleranceMustBeAPositiveDecimalNumber) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", kCurve);
    // "--tolerance nan" passed CLI::PositiveNumber and spun in the flattener.
    for (const char* bad : {"nan", "inf", "-inf", "0x1p-3", "0", "-1", "1e-31", "1e31", "1e400", "abc", "1,5"}) {
        const RunResult r = runBounded({"flatten", model, "--curve", "c", "--tolerance", bad});
        EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
        EXPECT_NE(r.err.find("--tolerance"), std::string::npos) << bad << ": " << r.err;
        EXPECT_NE(r.err.find(std::string("'") + bad + "'"), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << bad;
    }
    const RunResult svg = runBounded({"svg", model, "-o", dir + "/x.svg", "--tolerance", "nan"});
    EXPECT_EQ(svg.status, 2) << svg.err;
    EXPECT_FALSE(fileExists(dir + "/x.svg"));
    const RunResult build = runBounded({"build", model, "-o", dir + "/x.obj", "--tolerance", "inf"});
    EXPECT_EQ(build.status, 2) << build.err;
    EXPECT_FALSE(fileExists(dir + "/x.obj"));
    const RunResult ok = runBounded({"flatten", model, "--curve", "c", "--tolerance", "1e-3"});
    EXPECT_EQ(ok.status, 0) << ok.err;
}

TEST(NumbersCli, EaseReadsEveryNumberByTheSameRule) {
    // y control values of ±1e308 gave NaN with exit 0.
    RunResult r = runBounded({"ease", "0.42", "1e308", "0.58", "-1e308", "0.5"});
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_FALSE(hasNonFinite(r.out)) << r.out;
    for (const std::vector<std::string>& args :
         std::vector<std::vector<std::string>>{{"ease", "0.42", "nan", "0.58", "1"},
                                               {"ease", "0.42", "0", "0.58", "1", "inf"},
                                               {"ease", "0x1p-1", "0", "0.58", "1"},
                                               {"ease", "ease", "nan"},
                                               {"ease", "ease", "--samples", "0x10"},
                                               {"ease", "ease", "--samples", "1e3"},
                                               {"ease", "ease", "--samples", "1"},
                                               {"ease", "ease", "--samples", "-5"}}) {
        r = runBounded(args);
        EXPECT_EQ(r.status, 2) << args.back() << ": " << r.out << r.err;
        EXPECT_TRUE(r.out.empty()) << args.back();
    }
    r = runBounded({"ease", "0.42", "1e30", "0.58", "-1e30", "0.5", "--samples", "3"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(hasNonFinite(r.out)) << r.out;
    r = runBounded({"ease", "ease", "--samples", "3"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "x,y\n0,0\n0.5,0.8024033875848571\n1,1\n");
}

TEST(NumbersCli, ModelNumbersOutOfRangeAreLocatedErrorsForEveryCommand) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", "bez2 p 8 4 [0 0] [1 0] [1 1] [3.5e38 1]\nsrev s 8 p\n");
    for (const std::vector<std::string>& args :
         std::vector<std::vector<std::string>>{{"build", model, "-o", dir + "/m.obj"},
                                               {"check", model},
                                               {"info", model},
                                               {"sample", model, "--curve", "p"},
                                               {"svg", model, "-o", dir + "/m.svg"}}) {
        const RunResult r = runBounded(args);
        EXPECT_EQ(r.status, 1) << args.front();
        EXPECT_NE(r.err.find("m.swp:1:31: error: number '3.5e38' is out of range"), std::string::npos) << r.err;
        EXPECT_FALSE(hasNonFinite(r.out)) << r.out;
    }
    EXPECT_FALSE(fileExists(dir + "/m.obj"));
    EXPECT_FALSE(fileExists(dir + "/m.svg"));
}

TEST(NumbersCli, TheKnotVectorThatCrashedEveryCommandIsALocatedError) {
    const std::string dir = makeTempDir();
    const std::string model =
        writeFile(dir, "k.swp", "bspline2 p 8 3 4 [1 0] [2 1] [1 2] [2 3] knots=0,0,0,0,1,1,1,1e12\n");
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"info", model}, {"sample", model, "--curve", "p"}, {"svg", model, "-o", dir + "/k.svg"}}) {
        const RunResult r = runBounded(args);
        EXPECT_EQ(r.status, 1) << args.front() << ": " << r.err;  // an abort (-1) before
        EXPECT_NE(r.err.find("k.swp:1:48: error:"), std::string::npos) << r.err;
    }
    // Knots 1 and 1 + 1e-12 differ by just over the tolerance (1e-12 of the
    // range 1) while 1 + tolerance rounds onto the second: the domain was
    // valid for the check and empty for the decomposition, which aborted.
    const std::string edge = writeFile(dir, "e.swp", "bspline2 b 8 1 2 [0 0] [1 1] knots=1,1,1.000000000001,2\n");
    const RunResult r = runBounded({"info", edge});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("1 piece"), std::string::npos) << r.out;
    EXPECT_FALSE(hasNonFinite(r.out)) << r.out;
}

TEST(NumbersCli, ALargeCircleGivesASmallSvgAtTheRelativeDefaultTolerance) {
    // 14 bytes of model made a 757 MB SVG: the default tolerance was 0.001
    // model units whatever the size.
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "c.swp", "circ c 8 1e30\n");
    RunResult r = runBounded({"svg", model, "-o", dir + "/c.svg"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto svg = readFile(dir + "/c.svg");
    ASSERT_TRUE(svg);
    EXPECT_LT(svg->size(), 100000u);
    EXPECT_FALSE(hasNonFinite(*svg));
    // The same drawing at any scale: as many numbers in the path.
    const std::string unit = writeFile(dir, "u.swp", "circ c 8 1\n");
    r = runBounded({"svg", unit, "-o", dir + "/u.svg"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto small = readFile(dir + "/u.svg");
    ASSERT_TRUE(small);
    const auto spaces = [](const std::string& s) { return std::count(s.begin(), s.end(), ' '); };
    EXPECT_EQ(spaces(*svg), spaces(*small));
}

TEST(NumbersCli, AnSvgBeyondTheSegmentBoundIsRefusedBeforeAnythingIsWritten) {
    const std::string dir = makeTempDir();
    // Weights 1e-300 and 1e300 grew memory until std::bad_alloc; within the
    // accepted ratio the bound still refuses what it cannot promise.
    const std::string model = writeFile(dir, "c.swp", "nurbs2 n 8 2 3 [1 0] [1 1] [0 1] weights=1,1e12,1\n");
    const RunResult r = runBounded({"svg", model, "-o", dir + "/c.svg"});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("polyline segments"), std::string::npos) << r.err;
    EXPECT_FALSE(fileExists(dir + "/c.svg"));
}

TEST(NumbersCli, NoCommandPrintsNanOrInfinityAtTheEdgesOfTheRange) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "e.swp",
                                        "circ ring 8 1e-30\n"
                                        "bez3 path 8 4 [0 0 0] [1e30 0 0] [1e30 1e30 0] [0 1e30 1e30]\n"
                                        "nurbs2 heavy 8 2 3 [1e30 0] [1e30 1e30] [0 1e30] weights=1,1e15,1\n"
                                        "circ big 8 1e30 center=-1e30,1e30\n"
                                        "gcyl tube ring path\nsrev lathe 8 heavy\n");
    for (const char* frames : {"rmf", "mit", "frenet"}) {
        RunResult r = runBounded({"sample", model, "--curve", "path", "--frames", frames});
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_FALSE(hasNonFinite(r.out)) << frames;
        r = runBounded({"build", model, "-o", dir + "/e.obj", "--frames", frames});
        EXPECT_FALSE(hasNonFinite(r.out + r.err)) << r.out << r.err;
        const auto obj = readFile(dir + "/e.obj");
        if (obj) {
            EXPECT_FALSE(hasNonFinite(*obj)) << frames;
        }
    }
    RunResult r = runBounded({"info", model});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(hasNonFinite(r.out)) << r.out;
    // svg's segment bound counts the weights' spread squared (it refuses
    // 1e15): the planar curves at the edges, with a milder weight.
    const std::string planar = writeFile(dir, "p.swp",
                                         "circ ring 8 1e-30\n"
                                         "nurbs2 heavy 8 2 3 [1e30 0] [1e30 1e30] [0 1e30] weights=1,1e3,1\n"
                                         "circ big 8 1e30 center=-1e30,1e30\n");
    r = runBounded({"svg", planar, "-o", dir + "/e.svg"});
    EXPECT_EQ(r.status, 0) << r.err;
    const auto svg = readFile(dir + "/e.svg");
    ASSERT_TRUE(svg);
    EXPECT_FALSE(hasNonFinite(*svg));
}

TEST(NumbersCli, RenderAnglesAndSizesUseTheCheckedReaders) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", kCurve);
    for (const char* view : {"nan,0", "0,inf", "0x10,0", "30,"})
        EXPECT_EQ(runBounded({"render", model, "-o", dir + "/m.png", "--view", view}).status, 2) << view;
    for (const char* size : {"0x10x10", "+5x5", "5x5x", "1e3x10"})
        EXPECT_EQ(runBounded({"render", model, "-o", dir + "/m.png", "--size", size}).status, 2) << size;
    EXPECT_FALSE(fileExists(dir + "/m.png"));
}

}  // namespace
}  // namespace swept::test
