// Reading a whole file, and what is said when it cannot be read.
#include "swept/io/read_file.h"

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "test_support.h"

namespace swept {
namespace {

TEST(ReadFile, ReturnsEveryByteUnchanged) {
    const std::string dir = test::makeTempDir();
    const std::string bytes = std::string("a\r\nb\0c\n\xff", 8) + std::string(100000, 'x');
    std::ofstream(dir + "/f.bin", std::ios::binary) << bytes;
    const Expected<std::string, ReadError> text = readFile(dir + "/f.bin");
    ASSERT_TRUE(text.ok()) << text.error().message;
    EXPECT_EQ(*text, bytes);
}

TEST(ReadFile, AnEmptyFileIsEmptyText) {
    const std::string dir = test::makeTempDir();
    std::ofstream(dir + "/empty", std::ios::binary).flush();
    const Expected<std::string, ReadError> text = readFile(dir + "/empty");
    ASSERT_TRUE(text.ok());
    EXPECT_EQ(*text, "");
}

TEST(ReadFile, AMissingFileSaysWhichAndWhy) {
    const std::string path = test::makeTempDir() + "/nosuch.swp";
    const Expected<std::string, ReadError> text = readFile(path);
    ASSERT_FALSE(text.ok());
    EXPECT_FALSE(bool(text));
    EXPECT_FALSE(text.error().opened);
    EXPECT_EQ(text.error().message, "cannot read '" + path + "': No such file or directory");
}

TEST(ReadFile, ReadAllTakesWhatIsLeftInAStream) {
    std::istringstream in("first\nrest of it\n");
    std::string first;
    std::getline(in, first);
    const Expected<std::string, ReadError> text = readAll(in, "standard input");
    ASSERT_TRUE(text.ok());
    EXPECT_EQ(*text, "rest of it\n");
}

TEST(ReadFile, ReadAllReportsAFailedStream) {
    std::istringstream in("never read");
    in.setstate(std::ios::badbit);
    const Expected<std::string, ReadError> text = readAll(in, "standard input");
    ASSERT_FALSE(text.ok());
    EXPECT_TRUE(text.error().opened);
    EXPECT_EQ(text.error().message, "cannot read standard input");
}

TEST(Expected, HoldsAValueOrAnError) {
    const Expected<int> value = 7;
    ASSERT_TRUE(value.ok());
    EXPECT_EQ(*value, 7);
    const Expected<int> error = Error{"no number here"};
    ASSERT_FALSE(error.ok());
    EXPECT_EQ(error.error().message, "no number here");
}

}  // namespace
}  // namespace swept
