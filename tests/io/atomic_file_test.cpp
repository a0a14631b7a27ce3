// AtomicFile: a file is replaced whole or left untouched.
#include <dirent.h>
#include <sys/stat.h>

#include <fstream>

#include <gtest/gtest.h>

#include "swept/io/atomic_file.h"
#include "test_support.h"

namespace swept::test {
namespace {

std::size_t entries(const std::string& dir) {
    std::size_t n = 0;
    if (DIR* d = ::opendir(dir.c_str())) {
        while (const dirent* e = ::readdir(d))
            if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") ++n;
        ::closedir(d);
    }
    return n;
}

TEST(AtomicFile, CommitReplacesTheWholeFile) {
    const std::string dir = makeTempDir();
    const std::string path = dir + "/out.obj";
    { std::ofstream(path) << "old content that is longer than the new one\n"; }
    {
        AtomicFile f(path);
        ASSERT_TRUE(f.ok()) << f.error();
        f.stream() << "new\n";
        // Before the commit the old file is still there, unchanged.
        EXPECT_EQ(readFile(path).value(), "old content that is longer than the new one\n");
        EXPECT_TRUE(f.commit()) << f.error();
    }
    EXPECT_EQ(readFile(path).value(), "new\n");
    EXPECT_EQ(entries(dir), 1u) << "no temporary left behind";
}

TEST(AtomicFile, WithoutCommitTheFileIsUntouchedAndTheTemporaryRemoved) {
    const std::string dir = makeTempDir();
    const std::string path = dir + "/keep.obj";
    { std::ofstream(path) << "precious\n"; }
    {
        AtomicFile f(path);
        ASSERT_TRUE(f.ok());
        f.stream() << "half a mesh";
        EXPECT_EQ(entries(dir), 2u);
    }
    EXPECT_EQ(readFile(path).value(), "precious\n");
    EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, NewFileIsNotCreatedWithoutCommit) {
    const std::string dir = makeTempDir();
    { AtomicFile f(dir + "/new.obj"); }
    EXPECT_EQ(entries(dir), 0u);
}

TEST(AtomicFile, KeepsThePermissionsOfTheFileItReplaces) {
    const std::string dir = makeTempDir();
    const std::string path = dir + "/mode.obj";
    { std::ofstream(path) << "x"; }
    ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
    {
        AtomicFile f(path);
        f.stream() << "y";
        ASSERT_TRUE(f.commit());
    }
    struct stat st {};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(AtomicFile, ReportsAnUnwritableDirectory) {
    AtomicFile f("/nonexistent-dir-for-swept-tests/out.obj");
    EXPECT_FALSE(f.ok());
    EXPECT_NE(f.error().find("/nonexistent-dir-for-swept-tests/out.obj"), std::string::npos) << f.error();
    EXPECT_FALSE(f.commit());
}

}  // namespace
}  // namespace swept::test
