// OutputSet and the temporaries behind it: all outputs in place together or
// none, one open at a time, fixed-length temporary names, stale ones removed.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <dirent.h>

#include <algorithm>
#include <ctime>
#include <fstream>

#include <gtest/gtest.h>

#include "swept/io/output_set.h"
#include "swept/io/temporary_files.h"
#include "test_support.h"

namespace swept::test {
namespace {

std::vector<std::string> namesIn(const std::string& dir) {
    std::vector<std::string> out;
    if (DIR* d = ::opendir(dir.c_str())) {
        while (const dirent* e = ::readdir(d))
            if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") out.push_back(e->d_name);
        ::closedir(d);
    }
    std::sort(out.begin(), out.end());
    return out;
}

int openDescriptors() { return int(namesIn("/proc/self/fd").size()); }

TEST(OutputSet, CommitsAllTogetherAndOnlyAtTheEnd) {
    const std::string dir = makeTempDir();
    writeFile(dir, "a.txt", "old a\n");
    {
        OutputSet set;
        const auto a = set.add(dir + "/a.txt");
        const auto b = set.add(dir + "/b.txt");
        ASSERT_TRUE(a && b) << set.error();
        ASSERT_TRUE(set.write(*a, [](std::ostream& s) { s << "new a\n"; })) << set.error();
        ASSERT_TRUE(set.write(*b, [](std::ostream& s) { s << "new b\n"; })) << set.error();
        EXPECT_EQ(readFile(dir + "/a.txt").value(), "old a\n");
        EXPECT_FALSE(fileExists(dir + "/b.txt"));
        EXPECT_EQ(namesIn(dir).size(), 3u);  // a.txt and two temporaries
        EXPECT_EQ(registeredTemporaryCount(), 2u);
        ASSERT_TRUE(set.commit()) << set.error();
    }
    EXPECT_EQ(readFile(dir + "/a.txt").value(), "new a\n");
    EXPECT_EQ(readFile(dir + "/b.txt").value(), "new b\n");
    EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"a.txt", "b.txt"}));
    EXPECT_EQ(registeredTemporaryCount(), 0u);
}

TEST(OutputSet, WithoutCommitNothingChanges) {
    const std::string dir = makeTempDir();
    writeFile(dir, "a.txt", "old a\n");
    {
        OutputSet set;
        const auto a = set.add(dir + "/a.txt");
        const auto b = set.add(dir + "/b.txt");
        ASSERT_TRUE(set.write(*a, [](std::ostream& s) { s << "new a\n"; }));
        ASSERT_TRUE(set.write(*b, [](std::ostream& s) { s << "new b\n"; }));
    }
    EXPECT_EQ(namesIn(dir), std::vector<std::string>{"a.txt"});
    EXPECT_EQ(readFile(dir + "/a.txt").value(), "old a\n");
    EXPECT_EQ(registeredTemporaryCount(), 0u);
}

TEST(OutputSet, OneFileOpenAtATime) {
    const std::string dir = makeTempDir();
    OutputSet set;
    std::vector<std::size_t> outputs;
    for (int i = 0; i < 300; ++i) outputs.push_back(*set.add(dir + "/f" + std::to_string(i)));
    const int before = openDescriptors();
    for (std::size_t i : outputs)
        ASSERT_TRUE(set.write(i, [&](std::ostream& s) {
            s << i;
            EXPECT_LE(openDescriptors(), before + 1);
        })) << set.error();
    EXPECT_EQ(openDescriptors(), before);
    ASSERT_TRUE(set.commit());
    EXPECT_EQ(namesIn(dir).size(), 300u);
}

TEST(OutputSet, AFailedWriteNamesTheReasonAndLeavesNoTemporary) {
    const std::string dir = makeTempDir();
    writeFile(dir, "a.txt", "old a\n");
    // A file-size limit in a child process: the second output fails with EFBIG.
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{4096, 4096};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        bool ok = false;
        {
            OutputSet set;
            const auto a = set.add(dir + "/a.txt");
            const auto b = set.add(dir + "/b.txt");
            const bool first = set.write(*a, [](std::ostream& s) { s << "new a\n"; });
            const bool second = set.write(*b, [](std::ostream& s) { s << std::string(100000, 'x'); });
            const bool named = set.error().find("File too large") != std::string::npos &&
                               set.error().find("b.txt") != std::string::npos;
            ok = first && !second && named && !set.commit();
        }  // the set removes its temporaries
        ::_exit(ok ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    EXPECT_EQ(namesIn(dir), std::vector<std::string>{"a.txt"});
    EXPECT_EQ(readFile(dir + "/a.txt").value(), "old a\n");
}

TEST(OutputSet, RefusesInputsFoldersAndTheSameFileTwice) {
    const std::string dir = makeTempDir();
    const std::string input = writeFile(dir, "in.swp", "model\n");
    ASSERT_EQ(::symlink("in.swp", (dir + "/link").c_str()), 0);
    {
        OutputSet set;
        set.protect(input);
        EXPECT_FALSE(set.add(dir + "/link"));
        EXPECT_NE(set.error().find("it is the input"), std::string::npos) << set.error();
    }
    {
        OutputSet set;
        EXPECT_FALSE(set.add(dir));
        EXPECT_NE(set.error().find("folder"), std::string::npos) << set.error();
    }
    {
        OutputSet set;
        EXPECT_TRUE(set.add(dir + "/x"));
        EXPECT_FALSE(set.add(dir + "/./x"));
        EXPECT_NE(set.error().find("same file"), std::string::npos) << set.error();
    }
    {
        OutputSet set;
        EXPECT_FALSE(set.add(dir + "/missing/x"));
        EXPECT_NE(set.error().find("does not exist"), std::string::npos) << set.error();
    }
    EXPECT_EQ(readFile(input).value(), "model\n");
}

TEST(OutputSet, ReplacedFilesKeepTheirPermissionsWithoutSetIdBits) {
    const std::string dir = makeTempDir();
    const std::string path = writeFile(dir, "a", "old");
    ASSERT_EQ(::chmod(path.c_str(), 07640), 0);
    OutputSet set;
    ASSERT_TRUE(set.write(*set.add(path), [](std::ostream& s) { s << "new"; }));
    ASSERT_TRUE(set.commit());
    struct stat st {};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
}

TEST(TemporaryFiles, NamesHaveAFixedLengthAndReadBack) {
    for (const std::string& target : {std::string("a"), std::string(255, 'n'), std::string("x.obj")}) {
        const std::string name = temporaryName(target, 12345, 7);
        EXPECT_EQ(name.size(), kTemporaryNameLength) << name;
        const TemporaryNameParts parts = parseTemporaryName(name);
        ASSERT_TRUE(parts.ok) << name;
        EXPECT_EQ(parts.pid, 12345u);
        EXPECT_EQ(parts.counter, 7u);
        EXPECT_EQ(parts.targetHash, targetNameHash(target));
    }
    for (const char* other : {"a.obj", ".swept-zzzzzzzz-00003039-0007.tmp", ".swept-0-0-0.tmp", "a.obj.tmp-ABCDEF"})
        EXPECT_FALSE(parseTemporaryName(other).ok) << other;
}

/// The id of a process that has ended (forked and reaped).
std::uint32_t deadPid() {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return std::uint32_t(pid);
}

std::string makeOld(const std::string& dir, const std::string& name) {
    const std::string path = writeFile(dir, name, "stale");
    const timespec times[2] = {{1000, 0}, {1000, 0}};  // 1970: before any run
    ::utimensat(AT_FDCWD, path.c_str(), times, 0);
    return name;
}

TEST(TemporaryFiles, TheNextRunRemovesOnlyStaleTemporariesOfItsTargets) {
    const std::string dir = makeTempDir();
    const std::uint32_t dead = deadPid();
    const std::string mine = makeOld(dir, temporaryName("t.obj", dead, 1));
    const std::string live = makeOld(dir, temporaryName("t.obj", std::uint32_t(::getppid()), 2));
    const std::string otherTarget = makeOld(dir, temporaryName("u.obj", dead, 3));
    const std::string lookalike = makeOld(dir, "t.obj.tmp-123456");
    // Newer than the run: its time set ahead, since a file's time comes from
    // the kernel's coarse clock and one written just after the run began can
    // carry a time a few milliseconds before it.
    const std::string fresh = writeFile(dir, temporaryName("t.obj", dead, 4), "being written");
    const timespec ahead[2] = {{std::time(nullptr) + 3600, 0}, {std::time(nullptr) + 3600, 0}};
    ::utimensat(AT_FDCWD, fresh.c_str(), ahead, 0);
    OutputSet set;
    ASSERT_TRUE(set.write(*set.add(dir + "/t.obj"), [](std::ostream& s) { s << "new"; }));
    ASSERT_TRUE(set.commit());
    std::vector<std::string> expected = {"t.obj", live, otherTarget, lookalike, temporaryName("t.obj", dead, 4)};
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(namesIn(dir), expected);
    (void)mine;
    (void)fresh;
}

TEST(TemporaryFiles, ASignalRemovesEveryRegisteredTemporary) {
    const std::string dir = makeTempDir();
    const pid_t pid = ::fork();
    if (pid == 0) {
        OutputSet set;
        for (int i = 0; i < 3; ++i)
            set.write(*set.add(dir + "/f" + std::to_string(i)), [](std::ostream& s) { s << 1; });
        ::raise(SIGTERM);
        ::_exit(3);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
    EXPECT_TRUE(namesIn(dir).empty());
}

TEST(TemporaryFiles, ExitWithoutUnwindingRemovesThemToo) {
    const std::string dir = makeTempDir();
    const pid_t pid = ::fork();
    if (pid == 0) {
        auto* set = new OutputSet;  // never destroyed
        set->write(*set->add(dir + "/f"), [](std::ostream& s) { s << 1; });
        std::exit(4);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 4);
    EXPECT_TRUE(namesIn(dir).empty());
}

}  // namespace
}  // namespace swept::test
