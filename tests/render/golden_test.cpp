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

SwpModel exampleModel(const std::string& file) {
    const std::optional<std::string> text = readFile(std::string(SWEPT_SOURCE_DIR) + "/examples/" + file);
    EXPECT_TRUE(text) << "cannot read examples/" << file;
    return text ? parseOrFail(*text, file) : SwpModel{};
}

TEST(GoldenRender, CameraIsoOrthographicZoomed) {
    // The camera's options: a named view, a parallel projection, a zoom into
    // the fitted picture (the knot's tube and the vase cut by the frame).
    SWEPT_REQUIRE_GL(gl);
    CameraSetup setup;
    setup.azimuthDeg = 45.0;  // iso
    setup.elevationDeg = 35.264389682754654;
    setup.orthographic = true;
    setup.zoom = 1.4;
    expectMatchesGolden(renderModel(exampleModel("vase-and-knot.swp"), ShowLayers{}, setup, kWidth, kHeight),
                        "camera-iso-ortho-zoom");
}

TEST(GoldenRender, OrientationLayerShowsBackFaces) {
    // Seen from above, the open vase's inside and the ribbon's underside
    // are back faces: orange in the orientation layer (and only there).
    SWEPT_REQUIRE_GL(gl);
    CameraSetup setup;
    setup.azimuthDeg = 30.0;
    setup.elevationDeg = 60.0;
    expectMatchesGolden(
        renderModel(exampleModel("curve-kinds.swp"), layers("surfaces,orientation,grid"), setup, kWidth, kHeight),
        "orientation-layer");
}

TEST(GoldenRender, ProfileInPlaceAboutZ) {
    // A vase about z, with +z up: its profile and control polygon stand in
    // the xz-plane on the surface (angle 0 about the axis), not in the
    // xy-plane through the solid; the camera's front view with +z up.
    SWEPT_REQUIRE_GL(gl);
    const SwpModel model = parseOrFail(
        "bez2 profile 12 7 [0.3 0] [1 0] [1 0.6] [0.6 1] [0.3 1.4] [0.8 1.8] [0.7 2]\nsrev vase 48 profile axis=z\n",
        "vase.swp");
    CameraSetup setup;
    setup.azimuthDeg = 20.0;
    setup.elevationDeg = 15.0;
    setup.up = UpAxis::Z;
    expectMatchesGolden(renderModel(model, layers("surfaces,curves,controls,grid,axes,shadow"), setup, kWidth, kHeight),
                        "profile-in-place-axis-z");
}

TEST(GoldenRender, ProfileInPlaceOnASweep) {
    // A gcyl's profile on the sweep's first frame, with its control points.
    SWEPT_REQUIRE_GL(gl);
    const SwpModel model = parseOrFail(
        "bez2 section 6 7 [0.3 0] [0.3 0.25] [0 0.3] [-0.3 0.3] [-0.3 0] [-0.3 -0.3] [0.3 0]\n"
        "bez3 path 16 4 [0 0 0] [1 1.5 0] [2 -1 1] [3 0.5 1]\ngcyl tube section path\n",
        "sweep.swp");
    CameraSetup setup;
    setup.azimuthDeg = -50.0;
    setup.elevationDeg = 20.0;
    expectMatchesGolden(renderModel(model, layers("surfaces,curves,controls,grid,axes,shadow"), setup, kWidth, kHeight),
                        "profile-in-place-sweep");
}

}  // namespace
}  // namespace swept::test
