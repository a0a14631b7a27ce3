// Golden images: headless renders of the course's models and the demo,
// compared with tests/golden/render/*.png under a tolerance.
//
// After a deliberate change to the picture, rewrite the goldens with
//   SWEPT_UPDATE_GOLDEN=1 ctest -L render
// and look at them before committing.
#include <algorithm>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

SwpModel referenceModel(const std::string& dir, const std::string& file) {
    const std::optional<std::string> text = readFile(dir + "/swp/" + file);
    EXPECT_TRUE(text) << "cannot read " << file;
    return text ? parseOrFail(*text, file) : SwpModel{};
}

ShowLayers layers(const std::string& text) {
    std::string error;
    const std::optional<ShowLayers> show = parseShowLayers(text, error);
    EXPECT_TRUE(show) << error;
    return show.value_or(ShowLayers{});
}

/// A course model rendered and compared with its golden image.
struct ReferenceGolden {
    const char* golden;  ///< tests/golden/render/GOLDEN.png
    const char* file;    ///< under the reference folder's swp/
    const char* layers;  ///< empty: the default layers
    double azimuthDeg, elevationDeg;
    bool course = false;  ///< built with the course's conventions and frames
};

const ReferenceGolden kReferenceGoldens[] = {
    {"torus", "tor.swp", "", 30.0, 20.0},
    {"wineglass", "wineglass.swp", "surfaces,wireframe,curves,grid,axes", 30.0, 20.0},
    {"weirder", "weirder.swp", "surfaces,frames,grid,axes", 40.0, 25.0},
    {"weirder-mit6837", "weirder.swp", "surfaces,frames", 40.0, 25.0, true},
};

/// The row's golden name in test listings (instead of its bytes).
void PrintTo(const ReferenceGolden& row, std::ostream* os) { *os << row.golden; }

class CourseGolden : public ::testing::TestWithParam<ReferenceGolden> {};

TEST_P(CourseGolden, Matches) {
    SWEPT_REQUIRE_GL(gl);
    SWEPT_REQUIRE_REFERENCE(dir);
    const ReferenceGolden& c = GetParam();
    const SwpModel model = referenceModel(dir, c.file);
    BuildOptions build;
    if (c.course) {
        build.convention = Convention::Mit6837;
        build.frames = FrameMode::Mit;
    }
    const ShowLayers show = *c.layers ? layers(c.layers) : ShowLayers{};
    expectMatchesGolden(renderModel(model, show, c.azimuthDeg, c.elevationDeg, kWidth, kHeight, build), c.golden);
}

INSTANTIATE_TEST_SUITE_P(GoldenRender, CourseGolden, ::testing::ValuesIn(kReferenceGoldens),
                         [](const ::testing::TestParamInfo<ReferenceGolden>& row) {
                             std::string name = row.param.golden;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

TEST(GoldenRender, DemoModel) {
    SWEPT_REQUIRE_GL(gl);
    const std::optional<std::string> text = readFile(std::string(SWEPT_SOURCE_DIR) + "/examples/demo.swp");
    ASSERT_TRUE(text);
    const SwpModel model = parseOrFail(*text, "demo.swp");
    expectMatchesGolden(renderModel(model, ShowLayers{}, 30.0, 20.0, kWidth, kHeight), "demo");
}

TEST(GoldenRender, CurveWithControlsAndFrames) {
    SWEPT_REQUIRE_GL(gl);
    const SwpModel model =
        parseOrFail("bez3 c 16 7\n[0 0 0] [1 2 0] [2 2 1] [3 0 1] [4 -2 1] [5 -1 -1] [6 1 0]\n", "curve.swp");
    expectMatchesGolden(renderModel(model, layers("curves,frames,controls,grid,axes"), 20.0, 30.0, kWidth, kHeight),
                        "curve-controls");
}

}  // namespace
}  // namespace swept::test
