// The viewer's drag step (Google Benchmark): what happens on one pointer
// motion while a control point of a wineglass is dragged.
//
//   ViewDragStep        move the point (EditSession::dragTo, through the
//                       drag plane) and rebuild the draw list of the
//                       displayed model: the surface of revolution at
//                       90 x 185 samples built and checked, curves, control
//                       points, grid, selection highlight. No GL.
//   ViewDragStepFrame   the same, then upload the list and draw one
//                       1280x800 frame headless (EGL), ending with glFinish;
//                       skipped when no GL context can be had.
//
// Each at the course's wineglass (33 k triangles) and at six times its
// samples each way (1.19 M). The target is one frame at 60 Hz: 16 ms.
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include "swept/render/headless.h"
#include "swept/render/renderer.h"
#include "swept/scene/swp_parse.h"
#include "swept/view/edit_session.h"
#include "swept/view/viewer_draw.h"
#include "swept/view/viewer_state.h"

namespace {

using namespace swept;

constexpr int kWidth = 1280;
constexpr int kHeight = 800;

// A wineglass profile (the course's wineglass.swp): 26 B-spline points, 23
// pieces of 8 steps = 185 samples, revolved in 90 steps; scaled by s, 8 s
// steps a piece revolved in 90 s steps (s = 6: 1105 x 540 samples, 1.19 M
// triangles).
constexpr const char* kWineglassPoints =
    "[0 -0.459543] [0 -0.459544] [0 -0.459545] [-0.351882 -0.426747] [-0.848656 -0.278898]\n"
    "[-1.112097 0.084005] [-1.164785 1.105511] [-0.991667 2.328629] [-1.029301 2.50336]\n"
    "[-1.0888 2.3456] [-1.278 1.1628] [-1.2148 0.0552] [-0.9156 -0.3812] [-0.3804 -0.622]\n"
    "[-0.144 -0.9684] [-0.0968 -1.48] [-0.1284 -2.1124] [-0.3172 -2.2028] [-0.9944 -2.2628]\n"
    "[-1.2148 -2.3232] [-1.1992 -2.3984] [-1.0576 -2.4588] [-0.7112 -2.4588] [0 -2.4588]\n"
    "[0 -2.458801] [0 -2.458802]\n";

std::string wineglass(int scale) {
    return "bsp2 profile " + std::to_string(8 * scale) + " 26\n" + kWineglassPoints + "srev wineglass " +
           std::to_string(90 * scale) + " profile\n";
}

/// A drag in progress on point 6 of the profile, and the state around it.
struct Drag {
    EditSession session;
    ViewerState state;
    Point3 origin{0.0};
    glm::dvec2 from{0.0};
    int step = 0;

    explicit Drag(int scale) {
        OpenResult opened = openSession("wineglass.swp", wineglass(scale));
        session = std::move(*opened.session);
        state = initialState(session.model(), {double(kWidth), double(kHeight)});
        const PointRef ref{0, 6};
        state.selected = ref;
        origin = session.model().objects[0].points[6];
        from = projectToScreen(state.camera, origin, kWidth, kHeight).pixel;
        session.beginDrag(ref);
        state.gesture = ViewerState::Gesture::DragPoint;  // as the window sets it on the press
    }

    /// One pointer motion: the point follows the pointer around a small circle.
    SceneDraw move() {
        const double a = 0.1 * ++step;
        const glm::dvec2 to = from + 20.0 * glm::dvec2{std::cos(a), std::sin(a)};
        if (const auto p = dragPoint(state.camera, origin, from, to, state.viewport, true)) session.dragTo(*p);
        return viewerSceneDraw(displayModel(session.model(), state), state);
    }
};

void ViewDragStep(benchmark::State& bench) {
    Drag drag(static_cast<int>(bench.range(0)));
    std::size_t triangles = 0;
    for (auto _ : bench) {
        SceneDraw draw = drag.move();
        triangles = statsOf(draw.list).triangles;
        benchmark::DoNotOptimize(draw);
    }
    bench.counters["triangles"] = double(triangles);
}
BENCHMARK(ViewDragStep)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond);

void ViewDragStepFrame(benchmark::State& bench) {
    std::string error;
    auto context = HeadlessContext::create(error);
    if (!context) {
        bench.SkipWithError(("no headless GL context: " + error).c_str());
        return;
    }
    Renderer renderer;
    std::size_t triangles = 0;
    OffscreenTarget target(kWidth, kHeight, 4);
    Drag drag(static_cast<int>(bench.range(0)));
    renderer.upload(drag.move().list);  // first upload creates the buffers
    for (auto _ : bench) {
        const SceneDraw draw = drag.move();
        renderer.upload(draw.list);
        target.bind();
        renderer.draw(viewOf(drag.state.camera, kWidth, kHeight));
        glFinish();
        triangles = statsOf(draw.list).triangles;
    }
    bench.counters["triangles"] = double(triangles);
    bench.SetLabel(context->description());
}
BENCHMARK(ViewDragStepFrame)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
