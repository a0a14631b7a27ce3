// Front faces face the camera: in the orientation layer the back-face
// colour shows only where a surface is seen from behind.
#include <cmath>
#include <cstdlib>
#include <utility>

#include <gtest/gtest.h>

#include "gl_fixture.h"

namespace swept::test {
namespace {

// A unit sphere: a semicircle at negative x from the north pole down, turned about y.
constexpr const char* kSphere = R"(bez2 profile 12 7
[0 1] [-0.5523 1] [-1 0.5523] [-1 0] [-1 -0.5523] [-0.5523 -1] [0 -1]
srev sphere 24 profile
)";

/// Pixels in the back-face colour (a red-orange, far from the bluish front
/// colour and the grey background), and pixels in the front colour.
struct Coverage {
    int back = 0;
    int front = 0;
};

/// Whether a pixel is the default background, untouched.
bool isBackground(const Image& image, int x, int y) {
    const Rgba bg = RenderStyle{}.background;
    const std::uint8_t* p = image.pixel(x, y);
    for (int k = 0; k < 3; ++k)
        if (std::abs(int(p[k]) - int(std::lround(255.0f * bg[k]))) > 3) return false;
    return true;
}

/// Counts pixels off the silhouette: a pixel next to the background mixes
/// the samples of faces that meet at the outline (front and back faces of a
/// closed surface share its silhouette edges) and is left out.
Coverage coverage(const Image& image) {
    Coverage c;
    for (int y = 1; y + 1 < image.height; ++y)
        for (int x = 1; x + 1 < image.width; ++x) {
            bool edge = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) edge = edge || isBackground(image, x + dx, y + dy);
            if (edge) continue;
            const std::uint8_t* p = image.pixel(x, y);
            const int r = p[0], g = p[1], b = p[2];
            if (r >= 40 && 2 * r > 3 * g && 2 * r > 3 * b) ++c.back;
            if (b > 70 && b >= r) ++c.front;
        }
    return c;
}

ShowLayers surfacesOnly() {
    ShowLayers show;
    show.curves = show.grid = show.axes = show.shadow = false;
    show.orientation = true;
    return show;
}

TEST(Orientation, SphereShowsOnlyFrontFacesFromEveryView) {
    SWEPT_REQUIRE_GL(gl);
    const SwpModel model = parseOrFail(kSphere, "sphere.swp");
    const std::pair<double, double> views[] = {{0, 0}, {90, 45}, {200, -30}, {315, 80}, {45, -85}};
    for (const auto& [az, el] : views) {
        const Coverage c = coverage(renderModel(model, surfacesOnly(), az, el, 160, 120));
        EXPECT_EQ(c.back, 0) << "back faces seen from azimuth " << az << ", elevation " << el;
        EXPECT_GT(c.front, 160 * 120 / 8) << "the sphere should fill much of the view";
    }
}

TEST(Orientation, ReversedWindingShowsTheBackColourInTheOrientationLayer) {
    SWEPT_REQUIRE_GL(gl);
    const SwpModel model = parseOrFail(kSphere, "sphere.swp");
    DrawOptions options;
    options.show = surfacesOnly();
    options.show.orientation = true;
    SceneDraw scene = buildSceneDraw(model, BuildOptions{}, options);
    ASSERT_EQ(scene.list.meshes.size(), 1u);
    Mesh& mesh = scene.list.meshes[0].mesh;
    for (std::size_t c = 0; c + 2 < mesh.indices.size(); c += 3) {
        std::swap(mesh.indices[c + 1], mesh.indices[c + 2]);
        if (!mesh.normalIndices.empty()) std::swap(mesh.normalIndices[c + 1], mesh.normalIndices[c + 2]);
    }
    const OrbitCamera camera = frameBox(scene.list.bounds, 30.0, 20.0, 160.0 / 120.0);
    const Coverage c = coverage(renderImage(*gl.renderer, scene.list, camera, 160, 120));
    EXPECT_EQ(c.front, 0);
    EXPECT_GT(c.back, 160 * 120 / 8);
}

}  // namespace
}  // namespace swept::test
