// The command line's messages, as a table: a command line, the exit status
// it must give, what its output must contain and what it must not. Each row
// is a papercut a newcomer met (issue 10); the tests after the table cover
// what a row cannot say (order, files left untouched, a terminal).
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "test_support.h"

namespace swept::test {
namespace {

/// Models the rows refer to as {name}.
const std::map<std::string, std::string> kModels = {
    {"torus", "circ profile 16 0.5\ncirc path 32 2\ngcyl torus profile path\n"},
    // Curves and surfaces interleaved: @3 is the unnamed Bézier, the 4th object.
    {"mixed", "circ p 8 0.5\ncirc q 8 2\ngcyl t p q\nbez2 . 2 4 [0 0] [1 0] [1 1] [0 1]\n"},
    {"vase",
     "bsp2 profile 6 8\n[0 -1] [0 -1] [-0.8 -1] [-1 -0.5] [-0.4 0.3] [-0.7 1] [-0.7 1] [-0.7 1]\n"
     "srev vase 24 profile\n"},
    // The same surface name as {vase}, in another model.
    {"vase2", "circ profile 8 0.5\ncirc path 8 2\ngcyl vase profile path\n"},
    // A tube wider than the bend of its path: its check fails.
    {"fold", "circ p 16 1.5\nbez2 s 16 4 [0 0] [2 2] [-2 2] [0 0.001]\ngcyl fold p s\n"},
    {"broken", "bez2 a 4 4\n[0 0]\n[1,0]\n[1 1]\n[0 1]\n"},
};

struct Row {
    std::vector<std::string> args;  ///< {name} is the path of that model, {dir} the row's folder
    int status;
    std::string contains;  ///< in standard output or standard error ("" for nothing to look for)
    std::string absent;    ///< in neither ("" for nothing)
};

const Row kRows[] = {
    // 1. Subcommands: a misspelling, help, nothing at all.
    {{"bulid", "x"}, 2, "swept: unknown subcommand 'bulid' (did you mean 'build'?)", "A subcommand is required"},
    {{"chek", "{torus}"}, 2, "(did you mean 'check'?)", ""},
    {{"inf"}, 2, "(did you mean 'info'?)", ""},
    {{"frobnicate"},
     2,
     "unknown subcommand 'frobnicate'; the subcommands are: build, sample, check, render, demo, info, flatten, svg, "
     "ease, view",
     "did you mean"},
    {{"help"}, 0, "Subcommands:", "A subcommand is required"},
    {{"help"}, 0, "  flatten ", ""},
    {{"help", "build"}, 0, "--prefix", "Subcommands:"},
    {{"help", "--help"}, 0, "Subcommands:", "unknown subcommand"},
    {{"help", "build", "check"}, 2, "swept help: expected at most one COMMAND, got 2", ""},
    {{"help", "bulid"}, 2, "unknown subcommand 'bulid' (did you mean 'build'?)", ""},
    {{}, 2, "usage: swept COMMAND [ARGS...]", "A subcommand is required"},
    {{"build", "{torus}", "--tolerence", "0.1", "-o", "{dir}/t.obj"},
     2,
     "swept build: unknown option '--tolerence' (did you mean '--tolerance'?)",
     "not expected"},
    {{"info", "{torus}", "--frames", "rmf"}, 2, "swept info: unknown option '--frames'; 'swept help info' lists", ""},
    {{"sample", "{torus}", "--curve=path", "--output=-", "extra"}, 2, "not expected: extra", "unknown option"},
    // 2. A command's help lists the options it uses, and only those.
    {{"info", "--help"}, 0, "--tolerance", "--frames"},
    {{"info", "--help"}, 0, "--curve", "--max-memory"},
    {{"info", "--help"}, 0, "MODEL", "--compat"},
    {{"svg", "--help"}, 0, "--max-memory", "--frames"},
    {{"svg", "--help"}, 0, "--controls", "--compat"},
    {{"flatten", "--help"}, 0, "--max-memory", "--frames"},
    {{"flatten", "--help"}, 0, "--curve", "--compat"},
    {{"flatten", "--help"}, 0, "STEPS and tolerance= are ignored", "STEPS remains a minimum"},
    {{"build", "--help"}, 0, "--frames", ""},
    {{"build", "--help"}, 0, "--compat", ""},
    {{"demo", "--help"}, 0, "--no-png", "{false}"},
    {{"demo", "--help"}, 0, "-o,--output", "--frames"},
    {{"ease", "--help"}, 0, "--samples", "--tolerance"},
    {{"view", "--help"}, 0, "--script", "--max-memory"},
    {{"view", "--help"}, 0, "-v,--verbose", "--quiet"},  // the viewer has nothing for -q to hold back
    // 3. Messages: plain numbers, counts, @N, reasons.
    {{"flatten", "{torus}", "--curve", "path", "--tolerance", "0"}, 2, "--tolerance: must be greater than 0", "179769"},
    {{"build", "{torus}", "-o", "{dir}/t.obj", "--tolerance", "-1"}, 2, "--tolerance: must be greater than 0", ""},
    {{"build", "{torus}", "-o", "{dir}/t.obj", "--tolerance", "much"}, 2, "--tolerance: expected a decimal number", ""},
    {{"ease", "0.42", "0", "0.58"},
     2,
     "expected 4 numbers X1 Y1 X2 Y2 (or a preset: ease, ease-in, ease-out, "
     "ease-in-out, linear), got 3",
     "found '0.42'"},
    {{"ease", "eas-in"}, 2, "did you mean 'ease-in'?", ""},
    {{"sample", "{mixed}", "--curve", "@3"}, 0, "i,x,y,z,tx", ""},
    {{"sample", "{mixed}", "--curve", "@4"},
     2,
     "has no curve '@4'; it has 3 curves (@N counts them from 1: @1 to @3); its curves: p q @3",
     ""},
    {{"sample", "{mixed}", "--curve", "t"}, 2, "has no curve 't' (gcyl 't' is a surface)", ""},
    {{"sample", "--help"}, 0, "@N for the N-th curve of the file (counting curves only, from 1)", ""},
    {{"info", "--help"}, 0, "@N for the N-th curve of the file (counting curves only, from 1)", ""},
    {{"flatten", "--help"}, 0, "@N for the N-th curve of the file (counting curves only, from 1)", ""},
    {{"svg", "--help"}, 0, "@N for the N-th curve of the file (counting curves only, from 1)", ""},
    {{"svg", "{mixed}", "-o", "-"}, 0, "id=\"curve-3\"", "curve-4"},  // an unnamed curve's id carries its @N
    {{"info", "{mixed}", "--curve", "@3"}, 0, "bez2 '.' (line 4)", ""},
    {{"view", "nope.swp"}, 1, "swept: cannot open 'nope.swp': No such file or directory", ""},
    {{"info", "nope.swp"}, 1, "swept: cannot open 'nope.swp': No such file or directory", ""},
    {{"check", "{dir}/nope.swp"}, 1, "/nope.swp': No such file or directory", ""},
    {{"view", "{dir}"}, 1, "': it is a directory", "internal error"},
    {{"check", "{dir}"}, 1, "': it is a directory", ""},
    // 4. Several models per call.
    {{"check", "{torus}", "{vase}"}, 0, "2 models checked: all passed", ""},
    {{"check", "{torus}", "{fold}", "{vase}"}, 1, "3 models checked: 1 failed: ", ""},
    {{"info", "{torus}", "{vase}"}, 0, "/torus.swp <==\ncirc 'profile' (line 1)", ""},
    {{"info", "{torus}"}, 0, "circ 'profile' (line 1)", "==>"},
    {{"info", "{torus}", "{dir}/nope.swp"}, 1, "No such file or directory", ""},
    {{"check", "-", "-"}, 2, "standard input (-) can be read only once", ""},
    {{"build", "{vase}", "{vase2}", "-o", "{dir}/out/"}, 1, "would both be written to '", ""},
    {{"build", "{torus}", "{vase}", "-o", "{dir}/both.obj"}, 2, "2 models need a file per surface", ""},
    {{"build", "{torus}", "{vase}", "-o", "{dir}/out/"}, 0, "/out/vase.obj", ""},
    // 5. -q, -v, --color.
    {{"build", "{torus}", "-o", "{dir}/q.obj", "-q"}, 0, "", "wrote"},
    {{"build", "{torus}", "-o", "{dir}/v.obj", "-v"}, 0, "memory: about", ""},
    {{"build", "{torus}", "-o", "{dir}/v.obj", "--verbose"}, 0, "/v.obj (", ""},
    {{"build", "{torus}", "-o", "{dir}/v.obj", "-v"}, 0, "swept build: done in ", ""},
    {{"check", "{torus}", "-v"}, 0, "swept check: read ", ""},
    {{"ease", "ease", "0.5", "-q"}, 0, "0.5,", ""},
    {{"demo", "-o", "{dir}/demo", "-q", "--no-png"}, 0, "", "wrote"},
    {{"check", "{torus}", "-q", "-v"}, 2, "give -q or -v, not both", ""},
    {{"check", "{broken}", "--color", "always"}, 1, "\x1b[1;31merror:\x1b[0m expected y coordinate", ""},
    {{"check", "{broken}"}, 1, "error: expected y coordinate", "\x1b["},
    {{"check", "{broken}", "--color", "never"}, 1, "error:", "\x1b["},
    {{"check", "{torus}", "--color", "sometimes"}, 2, "--color", ""},
};

std::string substitute(const std::string& arg, const std::map<std::string, std::string>& paths) {
    std::string s = arg;
    for (const auto& [name, path] : paths) {
        const std::string key = "{" + name + "}";
        for (std::size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), path);
    }
    return s;
}

TEST(CliMessages, EveryRowOfTheTable) {
    for (const Row& row : kRows) {
        const std::string dir = makeTempDir();
        std::map<std::string, std::string> paths = {{"dir", dir}};
        for (const auto& [name, text] : kModels) paths[name] = writeFile(dir, name + ".swp", text);
        std::vector<std::string> args;
        std::string line = "swept";
        for (const std::string& a : row.args) {
            args.push_back(substitute(a, paths));
            line += " " + a;
        }
        SCOPED_TRACE(line);
        const RunResult r = runSwept(args);
        const std::string both = r.out + r.err;
        EXPECT_EQ(r.status, row.status) << both;
        if (!row.contains.empty()) {
            EXPECT_NE(both.find(row.contains), std::string::npos) << both;
        }
        if (!row.absent.empty()) {
            EXPECT_EQ(both.find(row.absent), std::string::npos) << both;
        }
    }
}

// Errors come in the order of the file, whichever pass of the parser found
// them: the reference to 'nosuch' (line 1) is resolved after the syntax of
// line 3 is read.
TEST(CliMessages, ErrorsAreSortedByLineThenColumn) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp",
                                        "srev s 8 nosuch\n"
                                        "bez2 a 4 4\n[0 0]\n[1,0]\n[1 1]\n[0 1]\n"
                                        "srev t 8 alsonot\n");
    const RunResult r = runSwept({"check", model});
    EXPECT_EQ(r.status, 1);
    std::vector<std::pair<int, int>> places;
    for (std::size_t at = 0; (at = r.err.find(model + ":", at)) != std::string::npos;) {
        at += model.size() + 1;
        int line = 0, column = 0;
        if (std::sscanf(r.err.c_str() + at, "%d:%d:", &line, &column) == 2) places.emplace_back(line, column);
    }
    ASSERT_GE(places.size(), 3u) << r.err;
    EXPECT_TRUE(std::is_sorted(places.begin(), places.end())) << r.err;
}

// Two models whose surfaces meet in one file: nothing is written, not even
// the surfaces that do not meet, and an existing file stays as it was.
TEST(CliMessages, TwoModelsIntoOneFolderWriteNothingWhenNamesMeet) {
    const std::string dir = makeTempDir();
    const std::string a = writeFile(dir, "a.swp", kModels.at("vase") + "srev other 8 profile\n");
    const std::string b = writeFile(dir, "b.swp", kModels.at("vase2"));
    const std::string out = dir + "/out";
    ASSERT_EQ(runSwept({"build", a, "-o", out + "/"}).status, 0);
    const std::string before = readFile(out + "/vase.obj").value();
    std::remove((out + "/other.obj").c_str());
    const RunResult r = runSwept({"build", a, b, "-o", out + "/"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("srev 'vase' of " + a + " and gcyl 'vase' of " + b + " would both be written to '" + out +
                         "/vase.obj'"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
    EXPECT_EQ(readFile(out + "/vase.obj").value(), before);
    EXPECT_FALSE(fileExists(out + "/other.obj"));
    // With --prefix as well.
    const RunResult p = runSwept({"build", a, b, "--prefix", dir + "/run"});
    EXPECT_EQ(p.status, 1);
    EXPECT_NE(p.err.find("would both be written to '" + dir + "/run_vase.obj'"), std::string::npos) << p.err;
    EXPECT_FALSE(fileExists(dir + "/run_vase.obj"));
}

/// Standard output and error of a shell command line, run with a terminal
/// as its standard streams (script(1)), or nullopt without script.
std::optional<std::string> onATerminal(const std::string& command) {
    if (std::system("command -v script >/dev/null 2>&1") != 0) return std::nullopt;
    const std::string dir = makeTempDir();
    const std::string out = dir + "/typescript";
    const std::string line = "script -qec '" + command + "' /dev/null > " + out + " 2>&1 < /dev/null";
    if (std::system(line.c_str()) == -1) return std::nullopt;
    return readFile(out).value_or("");
}

// On a terminal "error:" is coloured, unless NO_COLOR is set or --color
// never says otherwise; --color always colours through NO_COLOR, as
// no-color.org asks of an explicit option.
TEST(CliMessages, ColourOnATerminalRespectsNoColor) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "broken.swp", kModels.at("broken"));
    const std::string swept = std::string(SWEPT_CLI_PATH) + " check " + model;
    const auto plain = onATerminal("env -u NO_COLOR " + swept);
    if (!plain) GTEST_SKIP() << "script(1) is not installed";
    EXPECT_NE(plain->find("\x1b[1;31merror:\x1b[0m"), std::string::npos) << *plain;
    const auto noColor = onATerminal("env NO_COLOR=1 " + swept);
    EXPECT_NE(noColor->find("error: expected y coordinate"), std::string::npos) << *noColor;
    EXPECT_EQ(noColor->find("\x1b["), std::string::npos) << *noColor;
    const auto empty = onATerminal("env NO_COLOR= " + swept);
    EXPECT_NE(empty->find("\x1b[1;31merror:"), std::string::npos) << "an empty NO_COLOR does not count: " << *empty;
    const auto never = onATerminal("env -u NO_COLOR " + swept + " --color never");
    EXPECT_EQ(never->find("\x1b["), std::string::npos) << *never;
    const auto always = onATerminal("env NO_COLOR=1 " + swept + " --color always");
    EXPECT_NE(always->find("\x1b[1;31merror:"), std::string::npos) << *always;
}

}  // namespace
}  // namespace swept::test
