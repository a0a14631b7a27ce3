// `swept build A.swp B.swp ... -j N`: each model a job of its own, built on N
// threads; the same bytes whatever N is, a failing model leaving the others
// written, the memory budget held for the models built at once, the
// progress line on a terminal and the summary line elsewhere.
#include <gtest/gtest.h>

#include <cstdlib>
// GCC 12 warns, wrongly, that std::regex's std::function members may be
// used uninitialized when it is built with the sanitizers (-O1 and -Werror
// make that a failed build): the warning is off for this file alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <regex>
#include <string>
#include <vector>

#include "process_control.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// Models of a few surfaces each, of different sizes, so that with several
/// threads they end in another order than they start.
std::vector<std::string> writeModels(const std::string& dir) {
    std::vector<std::string> paths;
    for (int k = 0; k < 7; ++k) {
        const int around = 8 + 24 * (k % 3), along = 16 + 40 * ((k + 1) % 4);
        const std::string n = std::to_string(k);
        const std::string text = "circ profile" + n + " " + std::to_string(around) + " 0.5\n" + "circ path" + n + " " +
                                 std::to_string(along) + " 2\n" + "gcyl torus" + n + " profile" + n + " path" + n +
                                 "\n" + "bsp2 vase-profile" + n + " 6 8\n" +
                                 "[0 -1] [0 -1] [-0.8 -1] [-1 -0.5] [-0.4 0.3] [-0.7 1] [-0.7 1] [-0.7 1]\n" +
                                 "srev vase" + n + " " + std::to_string(around) + " vase-profile" + n + "\n";
        paths.push_back(writeFile(dir, "m" + n + ".swp", text));
    }
    return paths;
}

/// `text` with every `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

/// `text` less its last line.
std::string withoutLastLine(const std::string& text) {
    const std::size_t end = text.size() > 0 && text.back() == '\n' ? text.size() - 1 : text.size();
    const std::size_t at = text.rfind('\n', end == 0 ? 0 : end - 1);
    return at == std::string::npos ? std::string() : text.substr(0, at + 1);
}

/// The last line of `text`, without its newline.
std::string lastLine(const std::string& text) {
    const std::string rest = withoutLastLine(text);
    std::string line = text.substr(rest.size());
    if (!line.empty() && line.back() == '\n') line.pop_back();
    return line;
}

/// The summary line's shape: models, written, failed, triangles, time.
const std::regex kSummary(R"(swept build: (\d+) models, (\d+) written, (\d+) failed, \d+(\.\d+)?( [kMGTPE])? )"
                          R"(triangles in \d+(\.\d+)? m?s)");

/// The progress line's shape.
const std::regex kProgress(R"(swept build: \[=* *\] \d+/\d+ models, \d+(\.\d+)?( [kMGTPE])? triangles)"
                           R"((, \d+(\.\d+)?( [kMGTPE])? triangles/s)?(, about \d+(\.\d+)? m?s left)?)");

std::vector<std::string> args(std::vector<std::string> head, const std::vector<std::string>& models,
                              std::vector<std::string> tail) {
    head.insert(head.end(), models.begin(), models.end());
    head.insert(head.end(), tail.begin(), tail.end());
    return head;
}

// -j 1, -j 2 and -j 7 print the same report, in the models' order, and
// write the same files, byte for byte, in OBJ and in a format that holds
// every mesh (PLY).
TEST(CliBatchBuild, EveryJobCountGivesTheSameBytes) {
    const std::string dir = makeTempDir();
    const std::vector<std::string> models = writeModels(dir);
    for (const char* format : {"obj", "ply"}) {
        SCOPED_TRACE(format);
        std::string firstOut, firstErr;
        std::vector<std::string> firstFiles;
        for (const char* jobs : {"1", "2", "7"}) {
            SCOPED_TRACE(jobs);
            const std::string out = dir + "/out-" + format + "-" + jobs;
            const RunResult r = runSwept(args({"build"}, models, {"-o", out + "/", "--format", format, "-j", jobs}));
            ASSERT_EQ(r.status, 0) << r.err;
            const std::vector<std::string> files = entriesOf(out);
            ASSERT_EQ(files.size(), 2 * models.size());
            const std::string report = replaced(r.out, out, "OUT");
            // Every model's lines, in the order of the command line.
            std::size_t at = 0;
            for (int k = 0; k < 7; ++k) {
                const std::size_t line = report.find("m" + std::to_string(k) + ".swp: gcyl 'torus", at);
                ASSERT_NE(line, std::string::npos) << report;
                at = line;
            }
            // The summary line is all of standard error here.
            EXPECT_TRUE(std::regex_match(lastLine(r.err), kSummary)) << r.err;
            EXPECT_EQ(withoutLastLine(r.err), "");
            if (firstOut.empty()) {
                firstOut = report, firstErr = withoutLastLine(r.err), firstFiles = files;
                continue;
            }
            EXPECT_EQ(report, firstOut);
            EXPECT_EQ(withoutLastLine(r.err), firstErr);
            ASSERT_EQ(files, firstFiles);
            const std::string first = dir + "/out-" + format + "-1";
            for (const std::string& f : files)
                EXPECT_EQ(readFile(out + "/" + f).value(), readFile(first + "/" + f).value()) << f;
        }
    }
}

// A model that cannot be read, between two that can: they are written, it
// is not, the run exits 1 and lists it with the first line of its reason;
// the messages are the same whatever -j is.
TEST(CliBatchBuild, AFailingModelLeavesTheOthersWritten) {
    const std::string dir = makeTempDir();
    const std::vector<std::string> models = writeModels(dir);
    const std::string broken = writeFile(dir, "broken.swp", "circ sides 16 0.5\nbogus line\nsrev lost 8 sides\n");
    const std::vector<std::string> three = {models[0], broken, models[1]};
    std::string firstErr;
    for (const char* jobs : {"1", "3"}) {
        SCOPED_TRACE(jobs);
        const std::string out = dir + "/out-" + jobs;
        const RunResult r = runSwept(args({"build"}, three, {"-o", out + "/", "-j", jobs}));
        EXPECT_EQ(r.status, 1) << r.err;
        EXPECT_TRUE(fileExists(out + "/torus0.obj"));
        EXPECT_TRUE(fileExists(out + "/vase1.obj"));
        EXPECT_FALSE(fileExists(out + "/lost.obj"));
        EXPECT_TRUE(temporariesIn(out).empty());
        EXPECT_NE(r.err.find("swept build: 1 of 3 models failed:\n  " + broken + ": " + broken +
                             ":2:1: error: unknown object type 'bogus'"),
                  std::string::npos)
            << r.err;
        std::smatch m;
        const std::string summary = lastLine(r.err);
        ASSERT_TRUE(std::regex_match(summary, m, kSummary)) << r.err;
        EXPECT_EQ(m[1], "3");
        EXPECT_EQ(m[2], "2");
        EXPECT_EQ(m[3], "1");
        if (firstErr.empty())
            firstErr = withoutLastLine(r.err);
        else
            EXPECT_EQ(withoutLastLine(r.err), firstErr);
    }
}

// A model whose file cannot be written (a folder is in the way) fails on
// its own: its other surface is not written either, the models around it are.
TEST(CliBatchBuild, AFailedWriteFailsOnlyItsModel) {
    const std::string dir = makeTempDir();
    const std::vector<std::string> models = writeModels(dir);
    const std::string out = dir + "/out";
    ASSERT_EQ(std::system(("mkdir -p " + out + "/vase1.obj").c_str()), 0);
    const RunResult r = runSwept(args({"build"}, {models[0], models[1], models[2]}, {"-o", out + "/", "-j", "2"}));
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(fileExists(out + "/torus0.obj"));
    EXPECT_TRUE(fileExists(out + "/vase2.obj"));
    EXPECT_FALSE(fileExists(out + "/torus1.obj"));
    EXPECT_NE(r.err.find("swept build: 1 of 3 models failed:\n  " + models[1] + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("wrote " + out + "/torus0.obj"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("torus1.obj"), std::string::npos) << r.out;
}

// What concerns every model still stops everything before anything is
// built: two models writing one file (the other models not written either).
TEST(CliBatchBuild, TwoModelsWritingOneFileStopEverything) {
    const std::string dir = makeTempDir();
    const std::vector<std::string> models = writeModels(dir);
    const std::string twin = writeFile(dir, "twin.swp", "circ a 8 0.5\ncirc b 16 2\ngcyl torus0 a b\n");
    const std::string out = dir + "/out";
    const RunResult r = runSwept(args({"build"}, {models[1], models[0], twin}, {"-o", out + "/", "-j", "3"}));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("would both be written to '" + out + "/torus0.obj'"), std::string::npos) << r.err;
    EXPECT_FALSE(fileExists(out)) << "nothing built, and the folder not made";
    EXPECT_EQ(r.out, "");
    // STEP writes a file per named object, curves too: two models' curves
    // of one name meet as well.
    const std::string a = writeFile(dir, "a.swp", "circ c 8 0.5\ncirc pa 16 2\ngcyl ta c pa\n");
    const std::string b = writeFile(dir, "b.swp", "circ c 8 0.5\ncirc pb 16 2\ngcyl tb c pb\n");
    const RunResult step = runSwept({"build", a, b, "-o", out + "/", "--format", "step"});
    EXPECT_EQ(step.status, 1);
    EXPECT_NE(
        step.err.find("circ 'c' of " + a + " and circ 'c' of " + b + " would both be written to '" + out + "/c.step'"),
        std::string::npos)
        << step.err;
    EXPECT_FALSE(fileExists(out));
}

// -j takes a whole number of at least 1; anything else is a usage error
// before anything is read.
TEST(CliBatchBuild, BadJobCountsAreUsageErrors) {
    const std::string dir = makeTempDir();
    const std::vector<std::string> models = writeModels(dir);
    for (const char* jobs : {"0", "x", "-1", "1.5", ""}) {
        SCOPED_TRACE(jobs);
        const RunResult r = runSwept(args({"build"}, {models[0], models[1]}, {"-o", dir + "/out/", "--jobs", jobs}));
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_FALSE(fileExists(dir + "/out"));
    }
    const RunResult zero = runSwept(args({"build"}, {models[0]}, {"-o", dir + "/out/", "-j", "0"}));
    EXPECT_EQ(zero.status, 2);
    EXPECT_NE(zero.err.find("swept build: -j 0: give the number of models to build at once"), std::string::npos)
        << zero.err;
}

// One model prints what it always printed: no summary line, no list.
TEST(CliBatchBuild, OneModelPrintsNoSummary) {
    const std::string dir = makeTempDir();
    const std::vector<std::string> models = writeModels(dir);
    const RunResult r = runSwept({"build", models[0], "-o", dir + "/out/", "-j", "4"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out.find("swept build:"), std::string::npos) << r.out;
    // -q: neither the summary nor the reports.
    const RunResult q = runSwept(args({"build"}, models, {"-o", dir + "/quiet/", "-q"}));
    ASSERT_EQ(q.status, 0) << q.err;
    EXPECT_EQ(q.err, "");
    EXPECT_EQ(q.out, "");
}

// The memory budget holds for the models built at once: a model that does
// not fit alone fails (the others are built); two that fit alone but not
// together are built one after the other, the run's peak within the budget.
TEST(CliBatchBuild, TheBudgetHoldsForTheModelsBuiltAtOnce) {
    const std::string dir = makeTempDir();
    const std::string small = writeFile(dir, "small.swp", "circ p 16 0.5\ncirc q 32 2\ngcyl small p q\n");
    const std::string big = writeFile(dir, "big.swp", "circ p 400 0.5\ncirc q 4000 2\ngcyl big p q\n");
    const RunResult r = runSwept({"build", small, big, "-o", dir + "/out/", "-j", "2", "--max-memory", "60M"});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(fileExists(dir + "/out/small.obj"));
    EXPECT_FALSE(fileExists(dir + "/out/big.obj"));
    EXPECT_NE(r.err.find("  " + big + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("the memory budget"), std::string::npos) << r.err;

    // About 54 MiB each at the peak (estimated), 60 MiB for both.
    const std::string mid1 = writeFile(dir, "mid1.swp", "circ p 200 0.5\ncirc q 1200 2\ngcyl mid1 p q\n");
    const std::string mid2 = writeFile(dir, "mid2.swp", "circ p 200 0.5\ncirc q 1200 2\ngcyl mid2 p q\n");
    const RunResult both = runSwept({"build", mid1, mid2, "-o", dir + "/mid/", "-j", "2", "--max-memory", "60M", "-v"});
    ASSERT_EQ(both.status, 0) << both.err;
    EXPECT_TRUE(fileExists(dir + "/mid/mid1.obj"));
    EXPECT_TRUE(fileExists(dir + "/mid/mid2.obj"));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(both.err, m, std::regex(R"(peak memory (\d+(\.\d+)?) MiB)"))) << both.err;
#ifndef SWEPT_ADDRESS_SANITIZER  // there the peak is the sanitizer's, not swept's (as in budget_test.cpp)
    EXPECT_LE(std::stod(m[1]), 60.0) << both.err;
#endif
}

/// Standard output and error of a command line run with a terminal as its
/// standard streams (script(1)), or nullopt without script.
std::optional<std::string> onATerminal(const std::string& command) {
    if (std::system("command -v script >/dev/null 2>&1") != 0) return std::nullopt;
    const std::string dir = makeTempDir();
    const std::string out = dir + "/typescript";
    const std::string line = "script -qfec '" + command + "' /dev/null > " + out + " 2>&1 < /dev/null";
    if (std::system(line.c_str()) == -1) return std::nullopt;
    return readFile(out).value_or("");
}

// On a terminal a progress line is drawn with "\r" and taken off again,
// and the summary line ends the run; -q draws none.
TEST(CliBatchBuild, AProgressLineOnATerminal) {
    const std::string dir = makeTempDir();
    const std::vector<std::string> models = writeModels(dir);
    std::string command = std::string(SWEPT_CLI_PATH) + " build";
    for (const std::string& m : models) command += " " + m;
    const auto shown = onATerminal(command + " -o " + dir + "/out/ -j 2 --color never");
    if (!shown) GTEST_SKIP() << "script(1) is not installed";
    EXPECT_NE(shown->find("\rswept build: ["), std::string::npos) << *shown;
    // Every line drawn has the progress line's shape.
    for (std::size_t at = shown->find("\rswept build: ["); at != std::string::npos;
         at = shown->find("\rswept build: [", at + 1)) {
        const std::size_t end = shown->find_first_of("\r\n", at + 1);
        std::string line = shown->substr(at + 1, end == std::string::npos ? std::string::npos : end - at - 1);
        EXPECT_TRUE(std::regex_match(line, kProgress)) << line;
    }
    EXPECT_NE(shown->find("/7 models, "), std::string::npos) << *shown;
    EXPECT_NE(shown->find("swept build: 7 models, 7 written, 0 failed, "), std::string::npos) << *shown;
    const auto quiet = onATerminal(command + " -o " + dir + "/quiet/ -j 2 -q");
    EXPECT_EQ(*quiet, "");
}

// The lines docs/cli.md shows for a run with a failure have the shape swept
// prints.
TEST(CliBatchBuild, DocsShowTheLinesSweptPrints) {
    const std::string doc = readFile(std::string(SWEPT_SOURCE_DIR) + "/docs/cli.md").value();
    std::smatch m;
    ASSERT_TRUE(std::regex_search(doc, m, std::regex(R"(swept build: \d+ models, \d+ written, \d+ failed, [^\n]*)")));
    EXPECT_TRUE(std::regex_match(m.str(), kSummary)) << m.str();
    // The progress line: what progressLine draws for 12 of 40 models.
    ASSERT_TRUE(std::regex_search(doc, m, std::regex(R"(swept build: \[[^\n]*)")));
    EXPECT_TRUE(std::regex_match(m.str(), kProgress)) << m.str();
    EXPECT_NE(m.str().find("[======              ] 12/40 models"), std::string::npos) << m.str();
    EXPECT_NE(doc.find("swept build: 1 of 3 models failed:\n  models/b.swp: models/b.swp:2:1: error: unknown object "
                       "type 'bogus'"),
              std::string::npos);
}

}  // namespace
}  // namespace swept::test
