// Pictures that tell the truth: back faces lit like front faces, orange only
// where a face is wrongly oriented (or asked for), a shadow on the ground,
// the axes in a corner, and the camera options of `swept render`.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "gl_fixture.h"
#include "test_support.h"

namespace swept::test {
namespace {

std::string example(const std::string& name) { return std::string(SWEPT_SOURCE_DIR) + "/examples/" + name; }

/// `swept render ARGS -o DIR/out.png`, read back.
Image renderCli(std::vector<std::string> args) {
    const std::string out = makeTempDir() + "/out.png";
    args.insert(args.begin(), "render");
    args.push_back("-o");
    args.push_back(out);
    const RunResult r = runSwept(args);
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    std::string error;
    const Image image = readPng(out, error);
    EXPECT_FALSE(image.empty()) << error;
    return image;
}

TEST(RenderLayers, CurveKindsByDefaultHaveNoOrange) {
    SWEPT_REQUIRE_GL(gl);
    // The vase is open at the top: its inside, seen from above, is a back
    // face, lit like the outside.
    for (const char* view : {"30,20", "30,60", "iso", "top", "200,-30"}) {
        const Image image = renderCli({example("curve-kinds.swp"), "--size", "320x240", "--view", view});
        EXPECT_EQ(countOrange(image), 0) << "--view " << view;
    }
    // Asked for, the orientation layer shows those back faces in orange.
    const Image shown = renderCli(
        {example("curve-kinds.swp"), "--size", "320x240", "--view", "30,60", "--show", "surfaces,orientation"});
    EXPECT_GT(countOrange(shown), 100);
}

// A unit sphere about y.
constexpr const char* kSphere = R"(bez2 profile 12 7
[0 1] [-0.5523 1] [-1 0.5523] [-1 0] [-1 -0.5523] [-0.5523 -1] [0 -1]
srev sphere 24 profile
)";

ShowLayers surfacesOnly() {
    ShowLayers show;
    show.curves = show.grid = show.axes = show.shadow = false;
    return show;
}

TEST(RenderLayers, AnInvertedPatchIsOrangeExactlyThere) {
    SWEPT_REQUIRE_GL(gl);
    const SwpModel model = parseOrFail(kSphere, "sphere.swp");
    DrawOptions options;
    options.show = surfacesOnly();
    SceneDraw scene = buildSceneDraw(model, BuildOptions{}, options);
    ASSERT_EQ(scene.list.meshes.size(), 1u);
    CameraSetup setup;
    setup.azimuthDeg = 10.0;
    setup.elevationDeg = 10.0;
    const OrbitCamera camera = placeCamera(setup, scene.list.bounds, 4.0 / 3.0);
    // A patch of the side that faces the camera: the faces whose centre lies
    // within about 30 degrees of the direction to the eye, flipped (winding
    // reversed, normals kept), as a broken mesh would have them.
    Mesh& mesh = scene.list.meshes[0].mesh;
    const glm::dvec3 toEye = -camera.forward();
    std::vector<std::size_t> patch;
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        glm::dvec3 centre(0.0);
        for (std::size_t k = 0; k < 3; ++k) centre += glm::dvec3(mesh.positions[mesh.indices[3 * f + k]]);
        if (glm::dot(glm::normalize(centre), toEye) < 0.87) continue;
        patch.push_back(f);
        std::swap(mesh.indices[3 * f + 1], mesh.indices[3 * f + 2]);
        if (!mesh.normalIndices.empty()) std::swap(mesh.normalIndices[3 * f + 1], mesh.normalIndices[3 * f + 2]);
    }
    ASSERT_GT(patch.size(), 10u);
    ASSERT_EQ(orientationFaults(mesh), patch);
    markOrientationFaults(scene.list, 0, orientationFaults(mesh), options.palette);
    const Image picture = renderImage(*gl.renderer, scene.list, camera, 320, 240);

    // Where the patch is: the same list with the patch green and the rest dark.
    DrawList mask = scene.list;
    mask.meshes[0].front = mask.meshes[0].back = Rgba(0.1f, 0.1f, 0.1f, 1.0f);
    mask.meshes[1].front = mask.meshes[1].back = Rgba(0.0f, 1.0f, 0.0f, 1.0f);
    const Image where = renderImage(*gl.renderer, mask, camera, 320, 240);
    auto green = [&](int x, int y) {
        const std::uint8_t* p = where.pixel(x, y);
        return p[1] > 60 && p[1] > 2 * p[0];
    };
    // Without the patch marked, the sphere has no orange at all.
    const Image sound = renderModel(model, surfacesOnly(), setup, 320, 240);
    EXPECT_EQ(countOrange(sound), 0);
    int orange = 0, wrong = 0, changed = 0;
    for (int y = 1; y + 1 < 240; ++y)
        for (int x = 1; x + 1 < 320; ++x) {
            // Pixels on the patch's outline mix both and are left out.
            bool edge = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) edge = edge || green(x + dx, y + dy) != green(x, y);
            if (edge) continue;
            const bool isOr = isOrange(picture.pixel(x, y));
            orange += isOr ? 1 : 0;
            wrong += isOr != green(x, y) ? 1 : 0;
            // Off the patch the picture is the sound sphere's.
            if (!green(x, y))
                for (int c = 0; c < 3; ++c) changed += std::abs(picture.pixel(x, y)[c] - sound.pixel(x, y)[c]) > 4;
        }
    EXPECT_GT(orange, 200) << "the patch should show";
    EXPECT_EQ(wrong, 0) << "orange pixels off the patch, or patch pixels not orange";
    EXPECT_EQ(changed, 0) << "the rest of the surface drawn otherwise than without the patch";
}

TEST(RenderLayers, AModelWithInvertedFacesShowsThemInOrange) {
    SWEPT_REQUIRE_GL(gl);
    // The profile crosses the axis of revolution: the part at negative
    // radius is wound against its normals, which check reports and the
    // default render shows.
    const std::string dir = makeTempDir();
    const std::string file = writeFile(dir, "crossing.swp", "bez2 a 4 4 [-1 0] [1 0] [1 1] [-1 1]\nsrev s 16 a\n");
    const RunResult check = runSwept({"check", file});
    EXPECT_EQ(check.status, 1);
    EXPECT_NE(check.out.find("inverted faces"), std::string::npos) << check.out;
    const std::string out = dir + "/out.png";
    const RunResult r = runSwept({"render", file, "--size", "320x240", "-o", out});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("warning: mesh check failed"), std::string::npos) << r.err;
    std::string error;
    const Image image = readPng(out, error);
    ASSERT_FALSE(image.empty()) << error;
    EXPECT_GT(countOrange(image), 500);
}

/// Pixels clearly darker than the background.
int darker(const Image& image) {
    const Rgba bg = RenderStyle{}.background;
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            n += p[0] + 8 < int(255.0f * bg.x) && p[1] + 8 < int(255.0f * bg.y) && p[2] + 8 < int(255.0f * bg.z);
        }
    return n;
}

TEST(RenderLayers, ASoftShadowOnTheGroundUnlessTurnedOff) {
    SWEPT_REQUIRE_GL(gl);
    const SwpModel model = parseOrFail(kSphere, "sphere.swp");
    ShowLayers show = surfacesOnly();
    show.shadow = true;
    const Image shadowed = renderModel(model, show, 30.0, 25.0, 320, 240);
    EXPECT_GT(darker(shadowed), 500);
    EXPECT_EQ(darker(renderModel(model, surfacesOnly(), 30.0, 25.0, 320, 240)), 0);
}

TEST(RenderLayers, AxesAreAGizmoInTheCorner) {
    SWEPT_REQUIRE_GL(gl);
    const SwpModel model = parseOrFail(kSphere, "sphere.swp");
    ShowLayers show = surfacesOnly();
    show.surfaces = false;
    show.axes = true;
    const Image image = renderModel(model, show, 30.0, 25.0, 320, 240);
    const Rgba bg = RenderStyle{}.background;
    int inCorner = 0, elsewhere = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            const bool drawn = std::abs(p[0] - int(std::lround(255.0f * bg.x))) > 3 ||
                               std::abs(p[1] - int(std::lround(255.0f * bg.y))) > 3;
            // The gizmo: a square a sixth of the picture's height, bottom left.
            const bool corner = x < 60 && y > 240 - 60;
            (corner ? inCorner : elsewhere) += drawn ? 1 : 0;
        }
    EXPECT_GT(inCorner, 30);
    EXPECT_EQ(elsewhere, 0);
}

/// The centroid of the pixels of one axis's colour (0 x red, 1 y green,
/// 2 z blue): that channel well above the other two.
glm::dvec2 axisCentroid(const Image& image, int axis) {
    glm::dvec2 sum(0.0);
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            const int c = p[axis], o1 = p[(axis + 1) % 3], o2 = p[(axis + 2) % 3];
            if (c > o1 + 60 && c > o2 + 60) {
                sum += glm::dvec2(x, y);
                ++n;
            }
        }
    EXPECT_GT(n, 0) << "axis " << axis;
    return n > 0 ? sum / double(n) : glm::dvec2(-1e9);
}

TEST(RenderLayers, TheAxesGizmoTurnsWithTheCamera) {
    SWEPT_REQUIRE_GL(gl);
    const std::string file = writeFile(makeTempDir(), "s.swp", kSphere);
    auto gizmo = [&](const char* view, const char* up) {
        const Image image = renderCli({file, "--size", "600x600", "--show", "axes", "--view", view, "--up", up});
        return std::vector<glm::dvec2>{axisCentroid(image, 0), axisCentroid(image, 1), axisCentroid(image, 2)};
    };
    // Front with +y up: x to the right, y up, z at the origin towards the eye.
    std::vector<glm::dvec2> c = gizmo("front", "y");
    EXPECT_GT(c[0].x, c[2].x + 10);
    EXPECT_NEAR(c[0].y, c[2].y, 2.0);
    EXPECT_LT(c[1].y, c[2].y - 10);
    EXPECT_NEAR(c[1].x, c[2].x, 2.0);
    // Top with +y up: looking down -y, x to the right and z down the picture.
    // (x's line runs level from the origin, so its centroid is at the
    // origin's height.)
    c = gizmo("top", "y");
    EXPECT_GT(c[0].x, c[1].x + 10);
    EXPECT_NEAR(c[1].y, c[0].y, 2.0);
    EXPECT_GT(c[2].y, c[0].y + 10);
    // Front with +z up: looking along +y, x to the right, z up, y at the
    // origin.
    c = gizmo("front", "z");
    EXPECT_GT(c[0].x, c[1].x + 10);
    EXPECT_NEAR(c[1].y, c[0].y, 2.0);
    EXPECT_LT(c[2].y, c[0].y - 10);
    EXPECT_NEAR(c[2].x, c[1].x, 2.0);
}

TEST(RenderCamera, OptionsAreCheckedAndNamed) {
    SWEPT_REQUIRE_GL(gl);
    const std::string dir = makeTempDir();
    const std::string out = dir + "/x.png";
    const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
        {{"--view", "north"}, "--view: expected front, side, top, iso or AZIMUTH,ELEVATION"},
        {{"--up", "x"}, "--up: expected y or z, found 'x'"},
        {{"--target", "1,2"}, "--target: expected X,Y,Z"},
        {{"--fit", "0"}, "--fit: expected a share of the picture in (0, 1]"},
        {{"--zoom", "-2"}, "--zoom: expected a factor in (0, 1000]"},
    };
    for (const auto& [args, message] : bad) {
        std::vector<std::string> all = {"render", example("demo.swp"), "-o", out};
        all.insert(all.end(), args.begin(), args.end());
        const RunResult r = runSwept(all);
        EXPECT_EQ(r.status, 2) << args[0];
        EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
        EXPECT_FALSE(fileExists(out));
    }
}

/// The rows and columns the picture's non-background pixels span.
struct Span2 {
    int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
};

Span2 drawnSpan(const Image& image) {
    const Rgba bg = RenderStyle{}.background;
    Span2 s;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            if (std::abs(p[2] - int(std::lround(255.0f * bg.z))) <= 6) continue;
            s.x0 = std::min(s.x0, x);
            s.x1 = std::max(s.x1, x);
            s.y0 = std::min(s.y0, y);
            s.y1 = std::max(s.y1, y);
        }
    return s;
}

// A curve whose control points are the eight corners of the box
// [-2, 2] x [0, 1] x [-1, 1] (and two of them again: a bez3 has 3k + 1):
// drawn as control points only, the picture's drawn pixels span the box's
// projection, plus a control point's size.
constexpr const char* kCorners = R"(bez3 corners 4 10
[-2 0 -1] [2 0 -1] [-2 1 -1] [2 1 -1] [-2 0 1] [2 0 1] [-2 1 1] [2 1 1] [-2 0 -1] [2 1 1]
)";

TEST(RenderCamera, TheModelFillsThePictureFromAnyView) {
    SWEPT_REQUIRE_GL(gl);
    const std::string file = writeFile(makeTempDir(), "corners.swp", kCorners);
    const double disc = DrawOptions{}.controlPointPixels;
    struct Row {
        std::vector<std::string> args;
        double fill;  ///< share of the limiting dimension
    };
    std::vector<Row> rows;
    for (const char* view : {"front", "side", "top", "iso", "123,-40", "300,75"})
        for (const char* up : {"y", "z"})
            for (const bool ortho : {false, true}) {
                Row row{{"--view", view, "--up", up}, 0.85};
                if (ortho) row.args.push_back("--ortho");
                rows.push_back(row);
            }
    rows.push_back({{"--view", "iso", "--fit", "0.5"}, 0.5});
    rows.push_back({{"--view", "iso", "--zoom", "0.5"}, 0.425});
    rows.push_back({{"--view", "30,20", "--ortho", "--fit", "0.6", "--zoom", "1.5"}, 0.9});
    for (const Row& row : rows) {
        std::vector<std::string> args = {file, "--size", "320x240", "--show", "controls"};
        args.insert(args.end(), row.args.begin(), row.args.end());
        std::string label;
        for (const std::string& a : row.args) label += a + " ";
        const Span2 s = drawnSpan(renderCli(args));
        ASSERT_GE(s.x1, 0) << label << ": nothing drawn";
        const double w = s.x1 - s.x0 + 1 - disc, h = s.y1 - s.y0 + 1 - disc;
        EXPECT_NEAR(std::max(w / 320.0, h / 240.0), row.fill, 0.015) << label;
        // Centred: the share to spare is the same on both sides.
        EXPECT_NEAR(0.5 * (s.x0 + s.x1), 159.5, 1.5) << label;
        EXPECT_NEAR(0.5 * (s.y0 + s.y1), 119.5, 1.5) << label;
    }
}

TEST(RenderCamera, TheTargetIsAtThePictureCentre) {
    SWEPT_REQUIRE_GL(gl);
    // A single control point at the target, the rest of the box around it.
    const std::string file = writeFile(makeTempDir(), "corners.swp", kCorners);
    for (const char* ortho : {"", "--ortho"}) {
        std::vector<std::string> args = {file,     "--size", "320x240",  "--show", "controls",
                                         "--view", "30,20",  "--target", "2,1,1"};
        if (*ortho) args.push_back(ortho);
        const Image image = renderCli(args);
        // The corner [2 1 1] is the last control point: its disc is at the
        // picture's centre.
        const std::uint8_t* centre = image.pixel(160, 120);
        const Rgba bg = RenderStyle{}.background;
        EXPECT_GT(std::abs(centre[2] - int(std::lround(255.0f * bg.z))), 6) << ortho;
        const Span2 s = drawnSpan(image);
        // The farthest corner reaches 85 % of the way to the nearer edge.
        const double r = 0.5 * DrawOptions{}.controlPointPixels;
        const double reach = std::max({(160.0 - s.x0 - r) / 160.0, (s.x1 + 1 - 160.0 - r) / 160.0,
                                       (120.0 - s.y0 - r) / 120.0, (s.y1 + 1 - 120.0 - r) / 120.0});
        EXPECT_NEAR(reach, 0.85, 0.015) << ortho;
    }
}

}  // namespace
}  // namespace swept::test
