// PNG files and the render command.

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "swept/render/image.h"
#include "test_support.h"

namespace swept::test {
namespace {

TEST(Png, WrittenAndReadBack) {
    Image image;
    image.width = 3;
    image.height = 2;
    for (int k = 0; k < 6; ++k) image.rgba.insert(image.rgba.end(), {std::uint8_t(40 * k), 7, 200, 255});
    const std::string path = makeTempDir() + "/a.png";
    std::string error;
    ASSERT_TRUE(writePng(path, image, error)) << error;
    const Image back = readPng(path, error);
    EXPECT_EQ(back.width, 3);
    EXPECT_EQ(back.height, 2);
    EXPECT_EQ(back.rgba, image.rgba);
}

TEST(Png, FailedWriteLeavesNothing) {
    Image image;
    image.width = image.height = 1;
    image.rgba = {1, 2, 3, 255};
    std::string error;
    EXPECT_FALSE(writePng(makeTempDir() + "/missing/dir/a.png", image, error));
    EXPECT_FALSE(error.empty());
    EXPECT_FALSE(writePng(makeTempDir() + "/empty.png", Image{}, error));
}

TEST(Png, ComparisonStatistics) {
    Image a;
    a.width = 10;
    a.height = 10;
    a.rgba.assign(400, 100);
    Image b = a;
    b.rgba[0] = 200;  // one pixel off by 100 in red
    const ImageDiff d = compareImages(a, b, 24);
    ASSERT_TRUE(d.sameSize);
    EXPECT_EQ(d.maxDiff, 100);
    EXPECT_DOUBLE_EQ(d.fractionOver, 0.01);
    EXPECT_DOUBLE_EQ(d.meanAbsDiff, 100.0 / 300.0);
    EXPECT_EQ(d.difference.pixel(0, 0)[0], 255);
    Image c = a;
    c.width = 20;
    c.height = 5;
    EXPECT_FALSE(compareImages(a, c).sameSize);
}

TEST(RenderCommand, WritesAPngOfTheRequestedSize) {
    SWEPT_REQUIRE_GL(gl);
    const std::string out = makeTempDir() + "/demo.png";
    const RunResult r = runSwept({"render", std::string(SWEPT_SOURCE_DIR) + "/examples/demo.swp", "-o", out, "--size",
                                  "64x48", "--view", "10,5", "--show", "surfaces,wireframe,frames,controls"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::string error;
    const Image image = readPng(out, error);
    EXPECT_EQ(image.width, 64) << error;
    EXPECT_EQ(image.height, 48);
}

TEST(RenderCommand, BadArgumentsWriteNothing) {
    const std::string dir = makeTempDir();
    const std::string model = std::string(SWEPT_SOURCE_DIR) + "/examples/demo.swp";
    for (const char* size : {"12x", "0x10", "axb", "10x10x", "99999x10"}) {
        const RunResult r = runSwept({"render", model, "-o", dir + "/a.png", "--size", size});
        EXPECT_EQ(r.status, 2) << size;
        EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
    }
    for (const char* view : {"30", "30,95", "x,1"}) {
        const RunResult r = runSwept({"render", model, "-o", dir + "/a.png", "--view", view});
        EXPECT_EQ(r.status, 2) << view;
    }
    const RunResult show = runSwept({"render", model, "-o", dir + "/a.png", "--show", "surfaces,teapots"});
    EXPECT_EQ(show.status, 2);
    EXPECT_NE(show.err.find("teapots"), std::string::npos) << show.err;
    EXPECT_FALSE(fileExists(dir + "/a.png"));
}

TEST(RenderCommand, ABrokenModelIsReportedAtItsPlace) {
    const std::string dir = makeTempDir();
    const RunResult r = runSwept({"render", "-", "-o", dir + "/a.png"}, "bez2 a 4 3\n[0 0]\n");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("<stdin>:3:1: error"), std::string::npos) << r.err;
    EXPECT_FALSE(fileExists(dir + "/a.png"));
}

TEST(RenderCommand, NoEglIsAClearErrorAndWritesNothing) {
    // SWEPT_EGL_PLATFORM names one kind of display; an unknown name leaves none.
    const std::string dir = makeTempDir();
    ::setenv("SWEPT_EGL_PLATFORM", "none", 1);
    const RunResult r =
        runSwept({"render", std::string(SWEPT_SOURCE_DIR) + "/examples/demo.swp", "-o", dir + "/a.png"});
    ::unsetenv("SWEPT_EGL_PLATFORM");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("no headless OpenGL"), std::string::npos) << r.err;
    EXPECT_FALSE(fileExists(dir + "/a.png"));
}

TEST(DemoCommand, WritesAPictureBesideTheObj) {
    SWEPT_REQUIRE_GL(gl);
    const std::string dir = makeTempDir();
    const RunResult r = runSwept({"demo", "-o", dir, "-q"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::string error;
    const Image image = readPng(dir + "/swept-demo.png", error);
    EXPECT_EQ(image.width, 1280) << error;
    EXPECT_EQ(image.height, 960);
    EXPECT_TRUE(fileExists(dir + "/swept-demo.obj"));
}

}  // namespace
}  // namespace swept::test
