// The README's pictures: scripts/gallery.sh renders them with `swept
// render`; the committed docs/images/*.png must be what it makes today,
// under the tolerance of the golden renders (tests/render/gl_fixture.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "gl_fixture.h"
#include "swept/render/image.h"
#include "test_support.h"

namespace swept::test {
namespace {

namespace fs = std::filesystem;

const fs::path kImages = fs::path(SWEPT_SOURCE_DIR) / "docs" / "images";

/// The committed pictures' names (without .png), sorted.
std::set<std::string> committedPictures() {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(kImages))
        if (entry.path().extension() == ".png") names.insert(entry.path().stem().string());
    return names;
}

TEST(DocGallery, TheCommittedPicturesAreWhatTheScriptMakesToday) {
    SWEPT_REQUIRE_GL(gl);
    const std::string out = makeTempDir();
    const std::string command = "SWEPT='" + std::string(SWEPT_CLI_PATH) + "' '" + std::string(SWEPT_SOURCE_DIR) +
                                "/scripts/gallery.sh' '" + out + "' > '" + out + "/log' 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << readFile(out + "/log").value_or("");
    std::set<std::string> made;
    for (const auto& entry : fs::directory_iterator(out))
        if (entry.path().extension() == ".png") made.insert(entry.path().stem().string());
    EXPECT_GE(made.size(), 5u);
    EXPECT_EQ(made, committedPictures()) << "scripts/gallery.sh makes other pictures than docs/images holds";
    // The golden renders' tolerance: a few pixels along silhouettes may
    // change a lot between rasterizers, the picture as a whole may not.
    constexpr double kMaxMeanAbsDiff = 2.0;
    constexpr int kPixelThreshold = 48;
    constexpr double kMaxFractionOver = 0.01;
    bool keep = false;
    for (const std::string& name : made) {
        SCOPED_TRACE(name);
        std::string error;
        const Image expected = readPng((kImages / (name + ".png")).string(), error);
        ASSERT_FALSE(expected.empty()) << error;
        const Image actual = readPng(out + "/" + name + ".png", error);
        ASSERT_FALSE(actual.empty()) << error;
        const ImageDiff diff = compareImages(expected, actual, kPixelThreshold);
        const bool same = diff.sameSize && diff.meanAbsDiff <= kMaxMeanAbsDiff && diff.fractionOver <= kMaxFractionOver;
        if (same) continue;
        // Keep the fresh picture and the difference beside it.
        if (diff.sameSize) (void)writePng(out + "/" + name + "-difference.png", diff.difference, error);
        ADD_FAILURE() << "docs/images/" << name
                      << ".png differs from what scripts/gallery.sh makes: " << (diff.sameSize ? "" : "sizes differ; ")
                      << "mean abs diff " << diff.meanAbsDiff << " (max " << kMaxMeanAbsDiff << "), "
                      << 100.0 * diff.fractionOver << " % of pixels over " << kPixelThreshold << " (max "
                      << 100.0 * kMaxFractionOver << " %); the fresh picture and the "
                      << "difference are in " << out
                      << " (after a deliberate change: ./scripts/gallery.sh, then commit docs/images/)";
        keep = true;
    }
    if (!keep) fs::remove_all(out);
}

TEST(DocGallery, ThePicturesAreSmallAndTheReadmeShowsEachOfThem) {
    const std::string readme = readFile(std::string(SWEPT_SOURCE_DIR) + "/README.md").value_or("");
    const std::set<std::string> names = committedPictures();
    EXPECT_GE(names.size(), 5u);
    for (const std::string& name : names) {
        std::string error;
        const Image picture = readPng((kImages / (name + ".png")).string(), error);
        EXPECT_EQ(picture.width, 480) << name << ".png " << error;
        EXPECT_EQ(picture.height, 360) << name << ".png " << error;
        EXPECT_LE(fs::file_size(kImages / (name + ".png")), 128u * 1024) << name << ".png is over 128 KiB";
        EXPECT_NE(readme.find("(docs/images/" + name + ".png)"), std::string::npos)
            << "README.md does not show docs/images/" << name << ".png";
    }
}

}  // namespace
}  // namespace swept::test
