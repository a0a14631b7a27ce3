// Golden images: headless renders of the course's models and the demo,
// compared with tests/golden/render/*.png under a tolerance.
//
// After a deliberate change to the picture, rewrite the goldens with
//   SWEPT_UPDATE_GOLDEN=1 ctest -L render
// and look at them before committing.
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

TEST(GoldenRender, Torus) {
    SWEPT_REQUIRE_GL(gl);
    SWEPT_REQUIRE_REFERENCE(dir);
    const SwpModel model = referenceModel(dir, "tor.swp");
    expectMatchesGolden(renderModel(model, ShowLayers{}, 30.0, 20.0, kWidth, kHeight), "torus");
}

TEST(GoldenRender, WineglassWithWireframe) {
    SWEPT_REQUIRE_GL(gl);
    SWEPT_REQUIRE_REFERENCE(dir);
    const SwpModel model = referenceModel(dir, "wineglass.swp");
    expectMatchesGolden(renderModel(model, layers("surfaces,wireframe,curves,grid,axes"), 30.0, 20.0, kWidth, kHeight),
                        "wineglass");
}

TEST(GoldenRender, WeirderSweepWithFrames) {
    SWEPT_REQUIRE_GL(gl);
    SWEPT_REQUIRE_REFERENCE(dir);
    const SwpModel model = referenceModel(dir, "weirder.swp");
    expectMatchesGolden(renderModel(model, layers("surfaces,frames,grid,axes"), 40.0, 25.0, kWidth, kHeight),
                        "weirder");
}

TEST(GoldenRender, CourseFramesOfTheWeirderSweep) {
    SWEPT_REQUIRE_GL(gl);
    SWEPT_REQUIRE_REFERENCE(dir);
    const SwpModel model = referenceModel(dir, "weirder.swp");
    BuildOptions build;
    build.convention = Convention::Mit6837;
    build.frames = FrameMode::Mit;
    expectMatchesGolden(renderModel(model, layers("surfaces,frames"), 40.0, 25.0, kWidth, kHeight, build),
                        "weirder-mit6837");
}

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
