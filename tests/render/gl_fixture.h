// A headless GL context shared by the render tests, and model rendering helpers.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "swept/render/headless.h"
#include "swept/scene/swp_parse.h"
#include "swept/view/scene_draw.h"

namespace swept::test {

/// The process's headless context and renderer, created on first use;
/// nullptr (with the reason) when EGL offers no GL 3.3 context.
struct GlEnvironment {
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<Renderer> renderer;
    std::string error;
};
GlEnvironment& glEnvironment();

/// Skips the test when there is no headless GL, unless SWEPT_REQUIRE_GL=1
/// makes that a failure.
#define SWEPT_REQUIRE_GL(envVar)                                                             \
    ::swept::test::GlEnvironment& envVar = ::swept::test::glEnvironment();                   \
    if (!envVar.renderer) {                                                                  \
        if (::swept::test::glRequired()) FAIL() << "no headless GL: " << envVar.error;       \
        GTEST_SKIP() << "no headless GL (" << envVar.error << "); SWEPT_REQUIRE_GL=1 fails"; \
    }
bool glRequired();

/// Parses a model; fails the test (and returns an empty model) on errors.
SwpModel parseOrFail(const std::string& text, const std::string& name);

/// Renders a model framed on its box from (azimuth, elevation).
Image renderModel(const SwpModel& model, const ShowLayers& show, double azimuthDeg, double elevationDeg, int width,
                  int height, const BuildOptions& build = {});

/// Renders a model as `swept render` does, with this camera set-up.
Image renderModel(const SwpModel& model, const ShowLayers& show, const CameraSetup& setup, int width, int height,
                  const BuildOptions& build = {});

/// The orange of wrongly oriented faces, however lit: red well above green,
/// green above blue (which tells it from the red of the x axis and of
/// frames, whose green and blue are equal).
bool isOrange(const std::uint8_t* rgba);
/// Pixels of the image that are orange.
int countOrange(const Image& image);

/// Compares with tests/golden/render/NAME.png under the tolerance; with
/// SWEPT_UPDATE_GOLDEN=1 writes the golden instead. On failure the expected,
/// actual and difference images are written to a directory the message names.
void expectMatchesGolden(const Image& actual, const std::string& name);

}  // namespace swept::test
