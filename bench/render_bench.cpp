// Headless rendering benchmarks (Google Benchmark):
//
//   WineglassEditFrame   what the viewer does when a control point moves: build
//                        the wineglass's draw list (90 x 185 samples, built and
//                        checked), upload it and draw one 1280x960 frame
//   WineglassBuildDrawList  the draw list alone (no GL)
//   DrawTriangles/N      drawing an N-triangle mesh already uploaded, one
//                        1280x960 frame (N up to 10 million)
//
// Each iteration ends with glFinish, so the time is the GPU's (llvmpipe's) too.
// The wineglass is the course's reference file: $SWEPT_REFERENCE_DIR/swp/wineglass.swp.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include "swept/render/headless.h"
#include "swept/scene/swp_parse.h"
#include "swept/view/scene_draw.h"

namespace {

using namespace swept;

constexpr int kWidth = 1280;
constexpr int kHeight = 960;

struct Gl {
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<OffscreenTarget> target;
    std::string error;
};

Gl& gl() {
    static Gl g = [] {
        Gl out;
        out.context = HeadlessContext::create(out.error);
        if (out.context) {
            out.renderer = std::make_unique<Renderer>();
            out.target = std::make_unique<OffscreenTarget>(kWidth, kHeight, 4);
            std::cerr << "renderer: " << out.context->description() << '\n';
        }
        return out;
    }();
    return g;
}

std::string referenceDir() {
    const char* env = std::getenv("SWEPT_REFERENCE_DIR");
    return env ? env : SWEPT_BENCH_REFERENCE_DIR;
}

/// The course's wineglass model; when it cannot be read or parsed, the
/// benchmark is skipped with that error and nullopt returned.
std::optional<SwpModel> wineglassOrSkip(benchmark::State& state) {
    const std::string path = referenceDir() + "/swp/wineglass.swp";
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ParseResult parsed = parseSwp(text, path);
    if (!parsed.model) state.SkipWithError(("cannot read " + path).c_str());
    return std::move(parsed.model);
}

void WineglassEditFrame(benchmark::State& state) {
    Gl& g = gl();
    if (!g.renderer) {
        state.SkipWithError(g.error.c_str());
        return;
    }
    std::optional<SwpModel> wineglass = wineglassOrSkip(state);
    if (!wineglass) return;
    SwpModel& model = *wineglass;
    const std::size_t profile = 0;
    DrawOptions options;
    options.show.controls = true;
    options.selectedObject = profile;
    options.selectedPoint = 3;
    const OrbitCamera camera =
        frameBox(buildSceneDraw(model, {}, options).list.bounds, 30.0, 20.0, double(kWidth) / kHeight);
    std::size_t triangles = 0;
    int k = 0;
    for (auto _ : state) {
        model.objects[profile].points[3].x += (k++ % 2 == 0) ? 0.01 : -0.01;  // the drag
        const SceneDraw scene = buildSceneDraw(model, {}, options);
        g.renderer->upload(scene.list);
        g.target->bind();
        g.renderer->draw(viewOf(camera, kWidth, kHeight));
        glFinish();
        triangles = g.renderer->uploadedTriangles();
    }
    state.counters["triangles"] = double(triangles);
}
BENCHMARK(WineglassEditFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void WineglassBuildDrawList(benchmark::State& state) {
    const std::optional<SwpModel> model = wineglassOrSkip(state);
    if (!model) return;
    DrawOptions options;
    options.show.controls = true;
    for (auto _ : state) benchmark::DoNotOptimize(buildSceneDraw(*model, {}, options));
}
BENCHMARK(WineglassBuildDrawList)->Unit(benchmark::kMillisecond);

/// A flat n x n grid of quads in the xz-plane, wavy so that it is lit unevenly.
Mesh gridMesh(std::uint32_t n) {
    Mesh m;
    m.positions.reserve(std::size_t(n + 1) * (n + 1));
    m.normals.reserve(m.positions.capacity());
    for (std::uint32_t i = 0; i <= n; ++i)
        for (std::uint32_t j = 0; j <= n; ++j) {
            const float x = float(i) / float(n) - 0.5f, z = float(j) / float(n) - 0.5f;
            m.positions.push_back({x, 0.02f * std::sin(40.0f * x), z});
            m.normals.push_back(glm::normalize(glm::vec3(-0.8f * std::cos(40.0f * x), 1.0f, 0.0f)));
        }
    m.indices.reserve(std::size_t(6) * n * n);
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < n; ++j) {
            const std::uint32_t a = i * (n + 1) + j, b = a + n + 1;
            m.indices.insert(m.indices.end(), {a, a + 1, b, b, a + 1, b + 1});
        }
    return m;
}

void DrawTriangles(benchmark::State& state) {
    Gl& g = gl();
    if (!g.renderer) {
        state.SkipWithError(g.error.c_str());
        return;
    }
    const auto n = std::uint32_t(std::lround(std::sqrt(double(state.range(0)) / 2.0)));
    DrawList list;
    list.meshes.emplace_back();
    list.meshes[0].mesh = gridMesh(n);
    list.bounds.include({-0.5, -0.1, -0.5});
    list.bounds.include({0.5, 0.1, 0.5});
    g.renderer->upload(list);
    const OrbitCamera camera = frameBox(list.bounds, 30.0, 35.0, double(kWidth) / kHeight);
    for (auto _ : state) {
        g.target->bind();
        g.renderer->draw(viewOf(camera, kWidth, kHeight));
        glFinish();
    }
    state.counters["triangles"] = double(g.renderer->uploadedTriangles());
    state.counters["Mtri/s"] = benchmark::Counter(double(g.renderer->uploadedTriangles()) / 1e6,
                                                  benchmark::Counter::kIsIterationInvariantRate);
    g.renderer->upload(DrawList{});  // free the big buffers
}
BENCHMARK(DrawTriangles)->Arg(100000)->Arg(1000000)->Arg(10000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
