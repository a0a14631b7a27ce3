// Where outputs go: devices, FIFOs and standard output written in place,
// symbolic links followed, inputs and folders refused, modes without
// set-ID bits, names mapped to files one to one, messages and OBJ lines
// without raw control characters, write errors on standard output reported.
#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "process_control.h"
#include "test_support.h"

namespace swept::test {
namespace {

const char* kModel =
    "circ profile 8 0.5\n"
    "circ path 16 2\n"
    "gcyl torus profile path\n";

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// Reads a FIFO on another thread, from before the writer starts until
/// get() (called once the writer has ended): never blocks, even when the
/// writer never opens the FIFO (a writer that replaced it instead).
class FifoReader {
public:
    explicit FifoReader(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK)) {
        thread_ = std::thread([this] {
            char buffer[65536];
            for (;;) {
                pollfd p{fd_, POLLIN, 0};
                ::poll(&p, 1, 20);
                const ssize_t n = fd_ >= 0 ? ::read(fd_, buffer, sizeof buffer) : 0;
                if (n > 0) {
                    text_.append(buffer, std::size_t(n));
                    continue;
                }
                if (stop_.load()) return;
                std::this_thread::sleep_for(std::chrono::milliseconds(2));  // no writer yet, or gone
            }
        });
    }
    FifoReader(const FifoReader&) = delete;
    FifoReader& operator=(const FifoReader&) = delete;
    ~FifoReader() {
        if (thread_.joinable()) get();
    }
    /// What was read; the writer must have ended.
    std::string get() {
        stop_.store(true);
        thread_.join();
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
        return text_;
    }

private:
    int fd_;
    std::atomic<bool> stop_{false};
    std::string text_;
    std::thread thread_;
};

/// Every command that takes -o with a file, as arguments with OUT where the target goes.
std::vector<std::vector<std::string>> commandsWithOutput(const std::string& model) {
    // --format: the model's own extension, .swp, is no mesh format.
    return {{"build", model, "--format", "obj", "-o", "OUT"},
            {"sample", model, "--curve", "path", "-o", "OUT"},
            {"flatten", model, "--curve", "path", "--tolerance", "0.01", "-o", "OUT"},
            {"svg", model, "-o", "OUT"}};
}

std::vector<std::string> withTarget(std::vector<std::string> args, const std::string& target) {
    for (std::string& a : args)
        if (a == "OUT") a = target;
    return args;
}

TEST(OutputSafety, FifoAndLinkToFifoAreWrittenInPlace) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", kModel);
    const std::string fifo = dir + "/pipe", link = dir + "/link";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    ASSERT_EQ(::symlink("pipe", link.c_str()), 0);
    for (const auto& command : commandsWithOutput(model))
        for (const std::string& target : {fifo, link}) {
            SCOPED_TRACE(command[0] + " -o " + target);
            FifoReader read(fifo);
            const RunResult r = runSwept(withTarget(command, target));
            EXPECT_EQ(r.status, 0) << r.err;
            EXPECT_FALSE(read.get().empty());
            EXPECT_EQ(fileType(fifo), S_IFIFO);
            EXPECT_EQ(fileType(link), S_IFLNK);
            EXPECT_TRUE(temporariesIn(dir).empty());
        }
}

TEST(OutputSafety, DevNullStaysACharacterDevice) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", kModel);
    // The in-place path first, on a FIFO of our own: never risk the real /dev/null.
    const std::string fifo = dir + "/pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    for (const auto& command : commandsWithOutput(model)) {
        FifoReader read(fifo);
        ASSERT_EQ(runSwept(withTarget(command, fifo)).status, 0);
        read.get();
        ASSERT_EQ(fileType(fifo), S_IFIFO) << command[0] << " replaced a FIFO: not trying /dev/null";
    }
    ASSERT_EQ(fileType("/dev/null"), S_IFCHR);
    for (const auto& command : commandsWithOutput(model)) {
        SCOPED_TRACE(command[0]);
        const RunResult r = runSwept(withTarget(command, "/dev/null"));
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(fileType("/dev/null"), S_IFCHR);
    }
    const RunResult demo = runSwept({"demo", "-o", dir + "/d", "--no-png", "-q"});
    EXPECT_EQ(demo.status, 0) << demo.err;
}

TEST(OutputSafety, DevFullIsAnErrorNamingTheReason) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", kModel);
    const std::string fifo = dir + "/pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    FifoReader read(fifo);
    ASSERT_EQ(runSwept({"build", model, "-o", fifo}).status, 0);
    read.get();
    ASSERT_EQ(fileType(fifo), S_IFIFO) << "not in place: not trying /dev/full";
    for (const auto& command : commandsWithOutput(model)) {
        SCOPED_TRACE(command[0]);
        const RunResult r = runSwept(withTarget(command, "/dev/full"));
        EXPECT_EQ(r.status, 1);
        EXPECT_TRUE(contains(r.err, "/dev/full")) << r.err;
        EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
        EXPECT_EQ(fileType("/dev/full"), S_IFCHR);
    }
}

TEST(OutputSafety, WriteErrorsOnStandardOutputAreErrors) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", kModel);
    const std::vector<std::vector<std::string>> commands = {
        {"info", model},
        {"check", model},
        {"ease", "0.42", "0", "0.58", "1"},
        {"sample", model, "--curve", "path"},
        {"flatten", model, "--curve", "path", "--tolerance", "0.01"},
        {"svg", model, "-o", "-"},
        {"build", model, "-o", "-"},
        {"build", model, "-o", dir + "/ok.obj"},  // "wrote ..." is lost: an error too
    };
    for (const auto& command : commands) {
        SCOPED_TRACE(command[0]);
        SpawnOptions options;
        options.stdoutPath = "/dev/full";
        const Ended e = runWith(command, options);
        EXPECT_EQ(e.exitCode, 1) << e.err;
        EXPECT_TRUE(contains(e.err, "standard output")) << e.err;
        EXPECT_TRUE(contains(e.err, "No space left on device")) << e.err;
    }
}

TEST(OutputSafety, AnOutputNeverReplacesAnInput) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", kModel);
    ASSERT_EQ(::symlink("m.swp", (dir + "/link.swp").c_str()), 0);
    ASSERT_EQ(::link(model.c_str(), (dir + "/hard.swp").c_str()), 0);
    for (const std::string& target : {model, dir + "/link.swp", dir + "/hard.swp", dir + "/./m.swp"})
        for (const auto& command : commandsWithOutput(model)) {
            SCOPED_TRACE(command[0] + " -o " + target);
            const RunResult r = runSwept(withTarget(command, target));
            EXPECT_EQ(r.status, 1);
            EXPECT_TRUE(contains(r.err, "it is the input")) << r.err;
            EXPECT_EQ(readFile(model).value_or(""), kModel);
        }
    // Standard input read from the file.
    SpawnOptions options;
    options.stdinPath = model;
    const Ended e = runWith({"build", "-", "--format", "obj", "-o", model}, options);
    EXPECT_EQ(e.exitCode, 1);
    EXPECT_TRUE(contains(e.err, "it is the input")) << e.err;
    EXPECT_EQ(readFile(model).value_or(""), kModel);
    EXPECT_EQ(temporariesIn(dir), std::vector<std::string>{});
}

TEST(OutputSafety, SymbolicLinksAreFollowedAndStayLinks) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", kModel);
    writeFile(dir, "real.obj", "old\n");
    ASSERT_EQ(::symlink("real.obj", (dir + "/link.obj").c_str()), 0);
    ASSERT_EQ(::symlink("sub/new.obj", (dir + "/dangling.obj").c_str()), 0);
    ASSERT_EQ(::mkdir((dir + "/sub").c_str(), 0700), 0);
    ASSERT_EQ(runSwept({"build", model, "-o", dir + "/link.obj"}).status, 0);
    EXPECT_EQ(fileType(dir + "/link.obj"), S_IFLNK);
    EXPECT_TRUE(readObj(dir + "/real.obj"));
    ASSERT_EQ(runSwept({"build", model, "-o", dir + "/dangling.obj"}).status, 0);
    EXPECT_EQ(fileType(dir + "/dangling.obj"), S_IFLNK);
    EXPECT_TRUE(readObj(dir + "/sub/new.obj"));
    EXPECT_TRUE(temporariesIn(dir).empty());
    EXPECT_TRUE(temporariesIn(dir + "/sub").empty());
}

TEST(OutputSafety, SetIdBitsAreNotCopied) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", kModel);
    const std::string target = writeFile(dir, "t.obj", "old\n");
    ASSERT_EQ(::chmod(target.c_str(), 06755), 0);
    ASSERT_EQ(runSwept({"build", model, "-o", target}).status, 0);
    struct stat st {};
    ASSERT_EQ(::stat(target.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0755u);
}

TEST(OutputSafety, AFolderWhereAFileGoesIsRefusedWithTheReason) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", kModel);
    ASSERT_EQ(::mkdir((dir + "/folder").c_str(), 0700), 0);
    for (const auto& command : commandsWithOutput(model)) {
        if (command[0] == "build") continue;  // -o DIR is a folder of OBJs there
        SCOPED_TRACE(command[0]);
        for (const std::string& target : {dir + "/folder", dir + "/folder/"}) {
            const RunResult r = runSwept(withTarget(command, target));
            EXPECT_EQ(r.status, 1);
            EXPECT_TRUE(contains(r.err, "folder")) << r.err;
            EXPECT_EQ(fileType(dir + "/folder"), S_IFDIR);
        }
    }
    // demo -o names a folder: a file there is refused.
    writeFile(dir, "file", "x");
    const RunResult r = runSwept({"demo", "-o", dir + "/file", "--no-png"});
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(contains(r.err, "not a folder")) << r.err;
    EXPECT_EQ(readFile(dir + "/file").value_or(""), "x");
}

TEST(OutputSafety, SurfaceNamesMapToFilesOneToOne) {
    const std::string dir = makeTempDir();
    std::string model = "circ profile 8 0.5\ncirc path 8 2\n";
    const std::vector<std::pair<std::string, std::string>> names = {
        {"..", "%2E..obj"},       {"__", "__.obj"},   {"a/b", "a%2Fb.obj"},         {"a_b", "a_b.obj"},
        {"a%2Fb", "a%252Fb.obj"}, {"-x", "%2Dx.obj"}, {".hidden", "%2Ehidden.obj"},
    };
    for (const auto& [name, file] : names) model += "gcyl " + name + " profile path\n";
    const std::string path = writeFile(dir, "m.swp", model);
    const RunResult r = runSwept({"build", path, "-o", dir + "/out/", "-q"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::vector<std::string> expected;
    for (const auto& entry : names) expected.push_back(entry.second);
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(entriesOf(dir + "/out"), expected);
    // --prefix: the same mapping after PREFIX_.
    const RunResult p = runSwept({"build", path, "--prefix", dir + "/out/run", "-q"});
    ASSERT_EQ(p.status, 0) << p.err;
    for (const auto& entry : names) EXPECT_TRUE(fileExists(dir + "/out/run_" + entry.second)) << entry.second;
}

TEST(OutputSafety, LongNamesFitAndAreShortenedWithAHash) {
    const std::string dir = makeTempDir();
    const std::string n250(250, 'n'), longA = std::string(300, 'q') + "a", longB = std::string(300, 'q') + "b";
    const std::string path = writeFile(dir, "m.swp",
                                       "circ profile 8 0.5\ncirc path 8 2\ngcyl " + n250 + " profile path\ngcyl " +
                                           longA + " profile path\ngcyl " + longB + " profile path\n");
    const RunResult r = runSwept({"build", path, "-o", dir + "/out/", "-q"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<std::string> files = entriesOf(dir + "/out");
    ASSERT_EQ(files.size(), 3u);
    EXPECT_TRUE(fileExists(dir + "/out/" + n250 + ".obj"));
    for (const std::string& f : files) EXPECT_LE(f.size(), 255u) << f;
    // A 250-byte name replaces an existing file too (the temporary's name is short).
    const RunResult again = runSwept({"build", path, "-o", dir + "/out/", "-q"});
    EXPECT_EQ(again.status, 0) << again.err;
    EXPECT_EQ(entriesOf(dir + "/out"), files);
}

TEST(OutputSafety, TwoSurfacesOntoOneFileIsAnErrorBeforeAnythingIsWritten) {
    const std::string dir = makeTempDir();
    const std::string path =
        writeFile(dir, "m.swp", "circ profile 8 0.5\ncirc path 8 2\ngcyl a profile path\ngcyl b profile path\n");
    ASSERT_EQ(::mkdir((dir + "/out").c_str(), 0700), 0);
    writeFile(dir + "/out", "b.obj", "old b\n");
    ASSERT_EQ(::symlink("b.obj", (dir + "/out/a.obj").c_str()), 0);
    const RunResult r = runSwept({"build", path, "-o", dir + "/out/"});
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(contains(r.err, "same file")) << r.err;
    EXPECT_EQ(readFile(dir + "/out/b.obj").value_or(""), "old b\n");
    EXPECT_EQ(entriesOf(dir + "/out"), (std::vector<std::string>{"a.obj", "b.obj"}));
}

TEST(OutputSafety, TwoThousandSurfacesWithFewOpenFiles) {
    const std::string dir = makeTempDir();
    std::string model = "circ profile 3 0.5\ncirc path 3 2\n";
    for (int i = 0; i < 2000; ++i) model += "gcyl s" + std::to_string(i) + " profile path\n";
    const std::string path = writeFile(dir, "m.swp", model);
    SpawnOptions options;
    options.openFilesLimit = 32;  // far fewer than the outputs
    const Ended e = runWith({"build", path, "-o", dir + "/out/", "-q"}, options);
    ASSERT_EQ(e.exitCode, 0) << e.err;
    EXPECT_EQ(entriesOf(dir + "/out").size(), 2000u);
    EXPECT_TRUE(temporariesIn(dir + "/out").empty());
}

/// No byte of `text` is a control character but a newline.
bool onlyPrintable(const std::string& text) {
    return std::none_of(text.begin(), text.end(),
                        [](char c) { return (static_cast<unsigned char>(c) < 0x20 && c != '\n') || c == 0x7f; });
}

TEST(OutputSafety, NamesAreShownEscapedInMessagesAndObjLines) {
    const std::string dir = makeTempDir();
    // A right-to-left override (valid UTF-8 that would reorder the terminal line).
    const std::string name = "rlo\xe2\x80\xaex";
    const std::string shown = "rlo\\xe2\\x80\\xaex";
    const std::string path =
        writeFile(dir, "m.swp", "circ profile 8 0.5\ncirc path 8 2\ngcyl " + name + " profile path\n");
    const RunResult r = runSwept({"build", path, "-o", dir + "/all.obj"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "gcyl '" + shown + "'")) << r.out;
    EXPECT_FALSE(contains(r.out + r.err, name));
    const std::string obj = readFile(dir + "/all.obj").value_or("");
    EXPECT_TRUE(contains(obj, "\no " + shown + "\n")) << obj.substr(0, 200);
    const RunResult missing = runSwept({"sample", path, "--curve", std::string("no\x1b[2J", 6)});
    EXPECT_EQ(missing.status, 2);
    EXPECT_TRUE(contains(missing.err, "no\\x1b[2J")) << missing.err;
    EXPECT_TRUE(onlyPrintable(missing.err)) << missing.err;
}

TEST(OutputSafety, ControlCharactersAndNulInNamesNeverReachTheTerminalOrTheObj) {
    const std::string dir = makeTempDir();
    const std::string name = std::string("bad\x01\x7f", 5) + std::string(1, '\0') + "x";
    const std::string path =
        writeFile(dir, "m.swp", "circ profile 8 0.5\ncirc path 8 2\ngcyl " + name + " profile path\n");
    const RunResult r = runSwept({"build", path, "-o", dir + "/all.obj"});
    EXPECT_TRUE(onlyPrintable(r.out + r.err)) << r.out << r.err;
    if (r.status == 0) {  // the parser may refuse such a name instead, as a located error
        const std::string obj = readFile(dir + "/all.obj").value_or("");
        EXPECT_TRUE(contains(obj, "\no bad\\x01\\x7f\\x00x\n")) << obj.substr(0, 200);
        EXPECT_TRUE(onlyPrintable(obj));
    }
}

}  // namespace
}  // namespace swept::test
