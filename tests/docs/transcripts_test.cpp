// The docs cannot drift from the program: every command transcript in
// README.md and docs/*.md (a fenced block marked `console`, commands on
// lines that start with "$ swept ", the output below each) is run with the
// built swept on the files of the repository and must print what the
// transcript shows; and every model a doc renders or views is in the
// repository, under examples/.
//
// When the tool's output changes on purpose, regenerate the transcripts:
//   SWEPT_UPDATE_DOCS=1 ctest --test-dir build -R DocTranscripts
// rewrites the output lines of every transcript in the docs with what
// swept prints now (the test still fails that run, naming each one it
// rewrote); review the diff and commit it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"

namespace swept::test {
namespace {

namespace fs = std::filesystem;

/// One command of a transcript and the output it shows.
struct Transcript {
    std::string file;  ///< README.md, docs/cli.md, ...
    int line = 0;      ///< of the "$ swept" line
    std::string command;
    std::string output;  ///< every line after the command up to the next one or the block's end
    std::string indent;  ///< the block's fence indent (a block in a list)
};

/// A fenced code block: its info string ("console", "sh", ""), its lines.
struct Block {
    std::string file;
    std::string info;
    int firstLine = 0;  ///< of the line after the opening fence
    std::vector<std::string> lines;
    std::string indent;  ///< of the fence
};

/// README.md and docs/*.md, relative to the source tree, sorted.
std::vector<std::string> docFiles() {
    std::vector<std::string> files = {"README.md"};
    for (const auto& entry : fs::directory_iterator(fs::path(SWEPT_SOURCE_DIR) / "docs"))
        if (entry.path().extension() == ".md") files.push_back("docs/" + entry.path().filename().string());
    std::sort(files.begin() + 1, files.end());
    return files;
}

/// The fenced blocks of `text`, the contents of `file`.
std::vector<Block> blocksOfText(const std::string& file, const std::string& text) {
    std::vector<Block> blocks;
    std::istringstream in(text);
    bool inside = false;
    std::string fenceIndent;
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        ++number;
        const std::size_t indent = line.find_first_not_of(' ');
        const std::string trimmed = indent == std::string::npos ? "" : line.substr(indent);
        if (!inside && trimmed.rfind("```", 0) == 0) {
            inside = true;
            fenceIndent = line.substr(0, indent);
            blocks.push_back({file, trimmed.substr(3), number + 1, {}, fenceIndent});
        } else if (inside && trimmed.rfind("```", 0) == 0) {
            inside = false;
        } else if (inside) {
            // Lines of an indented block (in a list) lose the fence's indent.
            blocks.back().lines.push_back(line.rfind(fenceIndent, 0) == 0 ? line.substr(fenceIndent.size()) : line);
        }
    }
    EXPECT_FALSE(inside) << file << ": a fenced block is not closed";
    return blocks;
}

/// The fenced blocks of `file` (README.md, docs/cli.md, ...).
std::vector<Block> blocksOf(const std::string& file) {
    const std::optional<std::string> text = readFile(std::string(SWEPT_SOURCE_DIR) + "/" + file);
    EXPECT_TRUE(text.has_value()) << file;
    return blocksOfText(file, text.value_or(""));
}

std::vector<Transcript> transcriptsOf(const Block& block) {
    std::vector<Transcript> out;
    for (std::size_t i = 0; i < block.lines.size(); ++i) {
        const std::string& line = block.lines[i];
        if (line.rfind("$ ", 0) == 0) {
            out.push_back({block.file, block.firstLine + static_cast<int>(i), line.substr(2), {}, block.indent});
        } else {
            EXPECT_FALSE(out.empty()) << block.file << ":" << block.firstLine + static_cast<int>(i)
                                      << ": a console block starts with a \"$ swept ...\" line";
            if (!out.empty()) out.back().output += line + "\n";
        }
    }
    return out;
}

/// Words of a command as a POSIX shell splits them, for the quoting a
/// transcript uses ('...' and "..."); nullopt for what needs a shell
/// (pipes, redirections, variables, globs).
std::optional<std::vector<std::string>> wordsOf(const std::string& command) {
    std::vector<std::string> words;
    std::string word;
    bool inWord = false;
    for (std::size_t i = 0; i < command.size(); ++i) {
        const char c = command[i];
        if (c == ' ' || c == '\t') {
            if (inWord) words.push_back(word), word.clear(), inWord = false;
        } else if (c == '\'' || c == '"') {
            const std::size_t close = command.find(c, i + 1);
            if (close == std::string::npos) return std::nullopt;
            word += command.substr(i + 1, close - i - 1);
            inWord = true;
            i = close;
        } else if (std::string("|<>&;$*?`\\").find(c) != std::string::npos) {
            return std::nullopt;
        } else {
            word += c;
            inWord = true;
        }
    }
    if (inWord) words.push_back(word);
    return words;
}

std::vector<Transcript> allTranscripts() {
    std::vector<Transcript> all;
    for (const std::string& file : docFiles())
        for (const Block& block : blocksOf(file))
            if (block.info == "console")
                for (Transcript& t : transcriptsOf(block)) all.push_back(std::move(t));
    return all;
}

/// The lines of `text` ("a\nb\n" is {"a", "b"}).
std::vector<std::string> linesOf(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

/// Replaces the output lines of each transcript of the file at `path` with
/// what was `printed` (one per transcript, in the order of the file),
/// keeping the block's indent; writes the file back.
void rewriteTranscripts(const std::string& path, const std::vector<std::pair<Transcript, std::string>>& printed) {
    std::vector<std::string> lines = linesOf(readFile(path).value_or(""));
    // From the last transcript up, so that the line numbers above stay valid.
    for (auto it = printed.rbegin(); it != printed.rend(); ++it) {
        const Transcript& t = it->first;
        const auto first = lines.begin() + t.line;  // the line after "$ swept ..." (lines count from 1)
        lines.erase(first, first + static_cast<std::ptrdiff_t>(linesOf(t.output).size()));
        std::vector<std::string> fresh = linesOf(it->second);
        for (std::string& line : fresh) line = t.indent + line;
        lines.insert(lines.begin() + t.line, fresh.begin(), fresh.end());
    }
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    std::ofstream(path, std::ios::binary) << text;
}

TEST(DocTranscripts, EveryTranscriptPrintsWhatTheToolPrints) {
    const std::vector<Transcript> transcripts = allTranscripts();
    // The transcripts the docs have today: at least `swept info`, `swept
    // ease` and `swept check`.
    EXPECT_GE(transcripts.size(), 3u);
    const char* update = std::getenv("SWEPT_UPDATE_DOCS");
    const bool updating = update && std::string(update) == "1";
    // Run in a fresh folder that holds the repository's examples, so that
    // what a command writes lands there.
    const std::string dir = makeTempDir();
    fs::create_directory_symlink(fs::path(SWEPT_SOURCE_DIR) / "examples", fs::path(dir) / "examples");
    const fs::path previous = fs::current_path();
    fs::current_path(dir);
    std::map<std::string, std::vector<std::pair<Transcript, std::string>>> printedByFile;
    for (const Transcript& t : transcripts) {
        SCOPED_TRACE(t.file + ":" + std::to_string(t.line) + ": $ " + t.command);
        const std::optional<std::vector<std::string>> words = wordsOf(t.command);
        ASSERT_TRUE(words.has_value()) << "a transcript runs swept with plain arguments, no shell";
        ASSERT_FALSE(words->empty());
        ASSERT_EQ(words->front(), "swept") << "a transcript runs swept";
        const RunResult r = runSwept(std::vector<std::string>(words->begin() + 1, words->end()));
        // Standard output, then standard error, as the transcript shows them.
        const std::string printed = r.out + r.err;
        EXPECT_EQ(printed, t.output) << "the docs show the output on the left, swept printed the right"
                                     << (updating ? " (rewritten: review and commit the doc)"
                                                  : "; SWEPT_UPDATE_DOCS=1 rewrites the transcripts");
        printedByFile[t.file].emplace_back(t, printed);
    }
    fs::current_path(previous);
    fs::remove_all(dir);
    if (updating)
        for (const auto& [file, printed] : printedByFile)
            rewriteTranscripts(std::string(SWEPT_SOURCE_DIR) + "/" + file, printed);
}

TEST(DocTranscripts, TheSplitterTakesQuotesAndRefusesTheShell) {
    EXPECT_EQ(wordsOf("swept info  'a b.swp' --curve \"x y\""),
              (std::vector<std::string>{"swept", "info", "a b.swp", "--curve", "x y"}));
    EXPECT_FALSE(wordsOf("swept info a.swp | head").has_value());
    EXPECT_FALSE(wordsOf("swept info $HOME/a.swp").has_value());
    EXPECT_FALSE(wordsOf("swept info 'a.swp").has_value());
}

TEST(DocTranscripts, TranscriptsAreFoundWithTheirOutput) {
    const Block block{
        "x.md", "console", 10, {"$ swept ease 0.5", "x,y", "0.5,0.5", "$ swept --version", "swept 0"}, ""};
    const std::vector<Transcript> t = transcriptsOf(block);
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].line, 10);
    EXPECT_EQ(t[0].command, "swept ease 0.5");
    EXPECT_EQ(t[0].output, "x,y\n0.5,0.5\n");
    EXPECT_EQ(t[1].line, 13);
    EXPECT_EQ(t[1].output, "swept 0\n");
}

TEST(DocTranscripts, RewritingReplacesTheOutputLinesOnly) {
    const std::string text =
        "text\n\n  ```console\n  $ swept a\n  old\n  old\n  $ swept b\n  kept\n  ```\n\n```console\n$ swept "
        "c\n```\nafter\n";
    const std::string dir = makeTempDir();
    const std::string path = writeFile(dir, "doc.md", text);
    std::vector<std::pair<Transcript, std::string>> printed;
    const std::vector<Block> blocks = blocksOfText("doc.md", text);
    ASSERT_EQ(blocks.size(), 2u);
    const char* const fresh[] = {"new\n", "kept\nand more\n", "c's\n"};
    std::size_t n = 0;
    for (const Block& block : blocks)
        for (const Transcript& t : transcriptsOf(block)) printed.emplace_back(t, fresh[n++]);
    ASSERT_EQ(n, 3u);
    rewriteTranscripts(path, printed);
    EXPECT_EQ(readFile(path).value_or(""),
              "text\n\n  ```console\n  $ swept a\n  new\n  $ swept b\n  kept\n  and more\n  ```\n\n```console\n$ swept "
              "c\nc's\n```\nafter\n");
    fs::remove_all(dir);
}

TEST(DocModels, EveryModelADocRendersOrViewsIsInTheRepository) {
    std::size_t seen = 0;
    for (const std::string& file : docFiles())
        for (const Block& block : blocksOf(file))
            for (std::size_t i = 0; i < block.lines.size(); ++i) {
                const std::string& line = block.lines[i];
                if (line.find("swept render ") == std::string::npos && line.find("swept view ") == std::string::npos &&
                    line.find("swept demo ") == std::string::npos)
                    continue;
                std::istringstream words(line.substr(0, line.find('#')));
                for (std::string w; words >> w;) {
                    if (w.size() < 5 || w.substr(w.size() - 4) != ".swp") continue;
                    if (w == "MODEL.swp") continue;  // a synopsis names no file
                    // A copy the block makes first (`cp examples/a.swp b.swp`,
                    // for a script that saves) stands for its source.
                    for (std::size_t j = 0; j < i; ++j) {
                        std::istringstream earlier(block.lines[j]);
                        std::string cp, from, to;
                        if (earlier >> cp >> from >> to && cp == "cp" && to == w) w = from;
                    }
                    ++seen;
                    EXPECT_EQ(w.rfind("examples/", 0), 0u) << file << ":" << block.firstLine + static_cast<int>(i)
                                                           << ": " << w << " is not under examples/";
                    EXPECT_TRUE(fileExists(std::string(SWEPT_SOURCE_DIR) + "/" + w))
                        << file << ":" << block.firstLine + static_cast<int>(i) << ": " << w
                        << " is not in the repository";
                }
            }
    EXPECT_GE(seen, 2u);
}

}  // namespace
}  // namespace swept::test
