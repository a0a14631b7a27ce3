// The shell completions and the man page that swept generates from its own
// command-line definitions: the bash script, sourced in bash, completes what
// a user types; zsh and fish load theirs when those shells are installed;
// the man page lists every subcommand and option that --help does.
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "test_support.h"

namespace swept::test {
namespace {

/// The output of a shell command line (its standard output), or nullopt when it fails.
std::optional<std::string> shellOutput(const std::string& command) {
    const std::string dir = makeTempDir();
    const std::string out = dir + "/out";
    if (std::system((command + " > " + out + " 2>&1").c_str()) != 0) return std::nullopt;
    return readFile(out).value_or("");
}

bool haveProgram(const char* name) {
    return std::system(("command -v " + std::string(name) + " >/dev/null").c_str()) == 0;
}

/// The generated script for `shell` in a file; its path.
std::string generated(const std::string& shell, const std::string& file) {
    const RunResult r = runSwept({"--generate-completions", shell});
    EXPECT_EQ(r.status, 0) << r.err;
    return writeFile(makeTempDir(), file, r.out);
}

/// What bash completes for the words typed so far (the last one being completed).
std::string bashCompletes(const std::string& script, const std::string& words) {
    const std::string probe = writeFile(makeTempDir(), "probe.sh",
                                        "source '" + script +
                                            "'\n"
                                            "COMP_WORDS=(" +
                                            words +
                                            ")\n"
                                            "COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))\n"
                                            "COMP_LINE=\"${COMP_WORDS[*]}\"\n"
                                            "_swept\n"
                                            "(( ${#COMPREPLY[@]} )) && printf '%s\\n' \"${COMPREPLY[@]}\"\n"
                                            "exit 0\n");
    return shellOutput("bash " + probe).value_or("<bash failed>");
}

TEST(Completions, BashCompletesSubcommandsOptionsAndValues) {
    if (!haveProgram("bash")) GTEST_SKIP() << "bash is not installed";
    const std::string script = generated("bash", "swept.bash");
    EXPECT_EQ(bashCompletes(script, "swept bu"), "build\n");
    EXPECT_EQ(bashCompletes(script, "swept build --to"), "--tolerance\n");
    EXPECT_EQ(bashCompletes(script, "swept build m.swp --fr"), "--frames\n");
    EXPECT_EQ(bashCompletes(script, "swept build m.swp --frames ''"), "rmf\nmit\nfrenet\n");
    EXPECT_EQ(bashCompletes(script, "swept check --color a"), "auto\nalways\n");
    EXPECT_EQ(bashCompletes(script, "swept help fl"), "flatten\n");
    // Only what the command takes: info has no --frames.
    EXPECT_EQ(bashCompletes(script, "swept info --fr"), "");
    EXPECT_EQ(bashCompletes(script, "swept demo --no"), "--no-png\n");
}

// The build generates the same files and installs them (tests/install
// checks they land in the prefix).
TEST(Completions, TheBuildGeneratesWhatTheProgramPrints) {
    const std::string build = std::string(SWEPT_CLI_PATH).substr(0, std::string(SWEPT_CLI_PATH).rfind('/'));
    const std::string bash = runSwept({"--generate-completions", "bash"}).out;
    EXPECT_EQ(readFile(build + "/share/bash-completion/completions/swept").value_or(""), bash);
    EXPECT_EQ(readFile(build + "/share/man/man1/swept.1").value_or(""), runSwept({"--generate-man"}).out);
}

TEST(Completions, ZshAndFishLoadTheirScripts) {
    if (haveProgram("zsh")) {
        const std::string script = generated("zsh", "_swept");
        EXPECT_TRUE(shellOutput("zsh -n '" + script + "'")) << "zsh cannot parse " << script;
    }
    if (haveProgram("fish")) {
        const std::string script = generated("fish", "swept.fish");
        EXPECT_TRUE(shellOutput("fish --no-execute '" + script + "'")) << "fish cannot parse " << script;
        // The first word of each completion fish offers (its description follows a tab).
        const auto completes = [&](const std::string& typed) {
            const auto got = shellOutput("fish -c \"source '" + script + "'; complete -C '" + typed + "'\"");
            if (!got) return std::string("<fish failed>");
            std::string words;
            std::istringstream lines(*got);
            for (std::string line; std::getline(lines, line);) words += line.substr(0, line.find('\t')) + "\n";
            return words;
        };
        EXPECT_EQ(completes("swept bu"), "build\n");
        EXPECT_EQ(completes("swept build --fr"), "--frames\n");
        EXPECT_EQ(completes("swept info --fr"), "") << "info takes no --frames";
        EXPECT_EQ(completes("swept build m.swp --frames "), "frenet\nmit\nrmf\n");
        EXPECT_EQ(completes("swept help fl"), "flatten\n");
    }
    if (!haveProgram("zsh") && !haveProgram("fish")) GTEST_SKIP() << "neither zsh nor fish is installed";
}

TEST(Completions, GeneratorRefusesAnUnknownShell) {
    const RunResult r = runSwept({"--generate-completions", "csh"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("expected --generate-completions bash|zsh|fish"), std::string::npos) << r.err;
}

TEST(ManPage, ListsEverySubcommandAndItsOptions) {
    const RunResult man = runSwept({"--generate-man"});
    ASSERT_EQ(man.status, 0) << man.err;
    EXPECT_EQ(man.out.rfind(".\\\"", 0), 0u);
    EXPECT_NE(man.out.find(".TH SWEPT 1"), std::string::npos);
    for (const char* command :
         {"build", "sample", "check", "render", "demo", "info", "flatten", "svg", "ease", "view"}) {
        SCOPED_TRACE(command);
        EXPECT_NE(man.out.find(std::string(".SS \"swept ") + command + " "), std::string::npos);
    }
    // An option in roff: bold, with its minus signs escaped.
    EXPECT_NE(man.out.find("\\fB\\-\\-tolerance\\fR"), std::string::npos);
    EXPECT_NE(man.out.find("\\fB\\-\\-no\\-png\\fR\n"), std::string::npos) << "a flag takes no value";
    EXPECT_NE(man.out.find("\\fB\\-\\-tolerance\\fR \\fIVALUE\\fR\n"), std::string::npos);
    EXPECT_NE(man.out.find("\\fB\\-\\-frames\\fR \\fIrmf|mit|frenet\\fR\n"), std::string::npos);
    if (haveProgram("man")) {
        const std::string page = writeFile(makeTempDir(), "swept.1", man.out);
        const auto text = shellOutput("MANWIDTH=100 man -l '" + page + "' | col -b");
        ASSERT_TRUE(text);
        EXPECT_NE(text->find("--max-memory"), std::string::npos) << *text;
        // What troff says of the page (an undefined macro, a bad escape), alone.
        const auto warnings = shellOutput("{ MANWIDTH=100 man --warnings -l '" + page + "' 2>&1 >/dev/null; }");
        ASSERT_TRUE(warnings);
        EXPECT_EQ(*warnings, "");
    }
}

}  // namespace
}  // namespace swept::test
