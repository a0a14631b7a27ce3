// The version: set once by project() in CMakeLists.txt (passed to this test
// as SWEPT_PROJECT_VERSION), generated into swept/version.h, printed by
// `swept --version`.
#include <string>

#include <gtest/gtest.h>

#include "swept/version.h"
#include "test_support.h"

namespace swept::test {
namespace {

TEST(Version, HeaderIsTheProjectVersion) {
    EXPECT_STREQ(SWEPT_VERSION_STRING, SWEPT_PROJECT_VERSION);
    EXPECT_STREQ(kVersionString, SWEPT_PROJECT_VERSION);
    const std::string numbers =
        std::to_string(kVersionMajor) + "." + std::to_string(kVersionMinor) + "." + std::to_string(kVersionPatch);
    EXPECT_EQ(numbers, SWEPT_PROJECT_VERSION);
    EXPECT_EQ(kVersionMajor, SWEPT_VERSION_MAJOR);
    EXPECT_EQ(kVersionMinor, SWEPT_VERSION_MINOR);
    EXPECT_EQ(kVersionPatch, SWEPT_VERSION_PATCH);
}

TEST(Version, SweptVersionPrintsTheProjectVersion) {
    const RunResult r = runSwept({"--version"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, std::string("swept ") + SWEPT_PROJECT_VERSION + "\n");
    EXPECT_EQ(r.err, "");
}

}  // namespace
}  // namespace swept::test
