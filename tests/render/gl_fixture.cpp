#include "gl_fixture.h"

#include <cstdlib>

#include "test_support.h"

namespace swept::test {

GlEnvironment& glEnvironment() {
    static GlEnvironment env = [] {
        GlEnvironment e;
        e.context = HeadlessContext::create(e.error);
        if (e.context) {
            try {
                e.renderer = std::make_unique<Renderer>();
            } catch (const RenderError& err) {
                e.error = err.what();
            }
        }
        return e;
    }();
    if (env.context) env.context->makeCurrent();
    return env;
}

bool glRequired() {
    const char* v = std::getenv("SWEPT_REQUIRE_GL");
    return v && std::string(v) == "1";
}

SwpModel parseOrFail(const std::string& text, const std::string& name) {
    ParseResult parsed = parseSwp(text, name);
    for (const Diagnostic& d : parsed.errors) ADD_FAILURE() << formatDiagnostic(d);
    return parsed.model ? std::move(*parsed.model) : SwpModel{};
}

Image renderModel(const SwpModel& model, const ShowLayers& show, double azimuthDeg, double elevationDeg, int width,
                  int height, const BuildOptions& build) {
    CameraSetup setup;
    setup.azimuthDeg = azimuthDeg;
    setup.elevationDeg = elevationDeg;
    return renderModel(model, show, setup, width, height, build);
}

Image renderModel(const SwpModel& model, const ShowLayers& show, const CameraSetup& setup, int width, int height,
                  const BuildOptions& build) {
    DrawOptions options;
    options.show = show;
    options.up = setup.up;
    options.placeProfiles = true;
    const SceneDraw scene = buildSceneDraw(model, build, options);
    const OrbitCamera camera = placeCamera(setup, scene.list.bounds, double(width) / double(height));
    return renderImage(*glEnvironment().renderer, scene.list, camera, width, height);
}

int countOrange(const Image& image) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) n += isOrange(image.pixel(x, y)) ? 1 : 0;
    return n;
}

bool isOrange(const std::uint8_t* p) {
    const int r = p[0], g = p[1], b = p[2];
    return r > 60 && 5 * r > 8 * g && g > b + 6;
}

void expectMatchesGolden(const Image& actual, const std::string& name) {
    const std::string golden = std::string(SWEPT_SOURCE_DIR) + "/tests/golden/render/" + name + ".png";
    const char* update = std::getenv("SWEPT_UPDATE_GOLDEN");
    std::string error;
    if (update && std::string(update) == "1") {
        ASSERT_TRUE(writePng(golden, actual, error)) << error;
        std::cout << "[ golden   ] rewrote " << golden << '\n';
        return;
    }
    const Image expected = readPng(golden, error);
    ASSERT_FALSE(expected.empty()) << error << " (run the test with SWEPT_UPDATE_GOLDEN=1 to create it)";
    // Tolerances: rasterizers differ in edge coverage and rounding, so a few
    // pixels along silhouettes may change a lot; the picture as a whole may not.
    constexpr double kMaxMeanAbsDiff = 2.0;    // of 255, over all pixels and channels
    constexpr int kPixelThreshold = 48;        // a pixel "differs" above this
    constexpr double kMaxFractionOver = 0.01;  // at most 1 % of the pixels may differ
    const ImageDiff diff = compareImages(expected, actual, kPixelThreshold);
    const bool ok = diff.sameSize && diff.meanAbsDiff <= kMaxMeanAbsDiff && diff.fractionOver <= kMaxFractionOver;
    if (ok) return;
    const char* outDir = std::getenv("SWEPT_RENDER_FAILURES");
    const std::string dir = outDir ? std::string(outDir) : makeTempDir();
    std::string ignored;
    (void)writePng(dir + "/" + name + "-expected.png", expected, ignored);
    (void)writePng(dir + "/" + name + "-actual.png", actual, ignored);
    if (diff.sameSize) (void)writePng(dir + "/" + name + "-difference.png", diff.difference, ignored);
    ADD_FAILURE() << name << ": the render differs from " << golden << ": " << (diff.sameSize ? "" : "sizes differ; ")
                  << "mean abs diff " << diff.meanAbsDiff << " (max " << kMaxMeanAbsDiff << "), "
                  << 100.0 * diff.fractionOver << " % of pixels over " << kPixelThreshold << " (max "
                  << 100.0 * kMaxFractionOver << " %), largest " << diff.maxDiff
                  << "; expected, actual and difference images are in " << dir
                  << " (SWEPT_UPDATE_GOLDEN=1 rewrites the golden after a deliberate change)";
}

}  // namespace swept::test
