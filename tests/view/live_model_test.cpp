#include "swept/view/live_model.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "test_support.h"

namespace swept {
namespace {

void write(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

constexpr const char* kGood = "bez2 p 4 4 [0 0] [1 0] [1 1] [0 1]\nsrev s 8 p\n";
constexpr const char* kOther = "bez2 p 4 4 [0 0] [2 0] [2 2] [0 2]\nsrev s 8 p\n";
constexpr const char* kBroken = "bez2 p 4 4 [0 0] [2 0] [2 x] [0 2]\nsrev s 8 p\n";

/// The path of m.swp, written with `text`, in a new temporary folder.
std::string freshModelFile(const std::string& text) {
    const std::string path = test::makeTempDir() + "/m.swp";
    write(path, text);
    return path;
}

TEST(FileWatcher, ReportsAChangeOnceItHasSettled) {
    const std::string path = freshModelFile(kGood);
    FileWatcher w(path, 0.5);
    w.accept(kGood);
    EXPECT_FALSE(w.poll(0.0));
    write(path, std::string(kOther) + "\n\n");  // a different size: a sure change of stamp
    EXPECT_FALSE(w.poll(1.0));                  // seen, not yet settled
    EXPECT_FALSE(w.poll(1.2));
    const auto text = w.poll(1.6);
    ASSERT_TRUE(text);
    EXPECT_EQ(*text, std::string(kOther) + "\n\n");
    EXPECT_FALSE(w.poll(5.0));  // reported once
}

TEST(FileWatcher, AChangeDuringTheWaitRestartsIt) {
    const std::string path = freshModelFile(kGood);
    FileWatcher w(path, 0.5);
    w.accept(kGood);
    write(path, "x");
    EXPECT_FALSE(w.poll(1.0));
    write(path, "xyz");
    EXPECT_FALSE(w.poll(1.4));  // changed again: the wait starts over
    EXPECT_FALSE(w.poll(1.7));
    const auto text = w.poll(2.0);
    ASSERT_TRUE(text);
    EXPECT_EQ(*text, "xyz");
}

TEST(FileWatcher, SameBytesAreNoChange) {
    const std::string path = freshModelFile(kGood);
    FileWatcher w(path, 0.0);
    w.accept(kGood);
    // Rewritten with the same bytes, and a later time: the stamp differs, the hash does not.
    write(path, kGood);
    std::filesystem::last_write_time(path, std::filesystem::last_write_time(path) + std::chrono::seconds(5));
    EXPECT_FALSE(w.poll(1.0));
    // The same size, other bytes, a later time again: a change.
    write(path, kOther);
    std::filesystem::last_write_time(path, std::filesystem::last_write_time(path) + std::chrono::seconds(10));
    const auto text = w.poll(2.0);
    ASSERT_TRUE(text);
    EXPECT_EQ(*text, kOther);
}

TEST(FileWatcher, AMissingFileIsWaitedFor) {
    const std::string path = freshModelFile(kGood);
    FileWatcher w(path, 0.0);
    w.accept(kGood);
    std::remove(path.c_str());
    EXPECT_FALSE(w.poll(1.0));
    EXPECT_FALSE(w.poll(2.0));
    write(path, kOther);
    const auto text = w.poll(3.0);
    ASSERT_TRUE(text);
    EXPECT_EQ(*text, kOther);
}

TEST(ContentHash, IsFnv1a) {
    // Published FNV-1a 64 test vectors.
    EXPECT_EQ(contentHash(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(contentHash("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(contentHash("foobar"), 0x85944171f73967e8ull);
}

TEST(LiveModel, ReloadsAndKeepsTheLastGoodModelOnErrors) {
    const std::string path = freshModelFile(kGood);
    std::string error;
    auto live = openLiveModel(path, error, 0.0);
    ASSERT_TRUE(live) << error;
    EXPECT_TRUE(live->errors.empty());
    ASSERT_EQ(live->session.model().objects.size(), 2u);
    EXPECT_EQ(pollReload(*live, 0.0), ReloadStatus::None);

    write(path, kBroken);
    EXPECT_EQ(pollReload(*live, 1.0), ReloadStatus::Failed);
    ASSERT_FALSE(live->errors.empty());
    EXPECT_EQ(live->errors[0].file, path);
    EXPECT_EQ(formatDiagnostic(live->errors[0]).substr(0, path.size() + 6), path + ":1:27:");
    EXPECT_EQ(live->session.model().objects[0].points[1], (Point3{1, 0, 0}));  // the last good model

    write(path, kOther);
    EXPECT_EQ(pollReload(*live, 2.0), ReloadStatus::Reloaded);
    EXPECT_TRUE(live->errors.empty());
    EXPECT_EQ(live->session.model().objects[0].points[1], (Point3{2, 0, 0}));
}

TEST(LiveModel, UnsavedEditsAreNotOverwritten) {
    const std::string path = freshModelFile(kGood);
    std::string error;
    auto live = openLiveModel(path, error, 0.0);
    ASSERT_TRUE(live);
    live->session.movePoint({0, 3}, {5, 5, 0});
    write(path, kOther);
    EXPECT_EQ(pollReload(*live, 1.0), ReloadStatus::Deferred);
    ASSERT_TRUE(live->deferredText);
    EXPECT_EQ(live->session.model().objects[0].points[3], (Point3{5, 5, 0}));
    // Saving overwrites the file with the edits, and is no change to reload.
    ASSERT_TRUE(saveLive(*live).ok);
    EXPECT_FALSE(live->deferredText);
    EXPECT_EQ(pollReload(*live, 2.0), ReloadStatus::None);
    EXPECT_EQ(*test::readFile(path), "bez2 p 4 4 [0 0] [1 0] [1 1] [5 5]\nsrev s 8 p\n");
}

TEST(LiveModel, ABrokenFileOpensWithItsErrors) {
    const std::string path = freshModelFile(kBroken);
    std::string error;
    auto live = openLiveModel(path, error, 0.0);
    ASSERT_TRUE(live);
    EXPECT_FALSE(live->errors.empty());
    EXPECT_TRUE(live->session.model().objects.empty());
    EXPECT_FALSE(openLiveModel(path + ".missing", error));
    EXPECT_NE(error.find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace swept
