#include "picture.h"

#if SWEPT_HAVE_RENDER
#include <memory>
#include <ostream>
#include <string>

namespace swept::cli {

std::optional<Image> renderPicture(const Loaded& m, const ShowLayers& show, double azimuthDeg, double elevationDeg,
                                   int width, int height, std::ostream& err, bool quiet) {
    DrawOptions options;
    options.show = show;
    const SceneDraw scene = buildSceneDraw(m.model, m.options, options);
    for (const SurfaceReport& r : scene.surfaces) {
        const std::string label = labelOf(m.model.objects[r.object]);
        if (!r.error.empty()) {
            err << m.name << ": " << label << ": not drawn: " << r.error << '\n';
        } else if (!r.verdict.ok && !quiet) {
            err << m.name << ": " << label << ": warning: mesh check failed:";
            for (std::size_t k = 0; k < r.verdict.failures.size(); ++k)
                err << (k ? ", " : " ") << r.verdict.failures[k];
            err << '\n';
        }
    }
    std::string error;
    const std::unique_ptr<HeadlessContext> context = HeadlessContext::create(error);
    if (!context) {
        err << "swept: " << error << '\n';
        return std::nullopt;
    }
    try {
        Renderer renderer;
        const OrbitCamera camera =
            frameBox(scene.list.bounds, azimuthDeg, elevationDeg, double(width) / double(height));
        return renderImage(renderer, scene.list, camera, width, height);
    } catch (const RenderError& e) {
        err << "swept: rendering failed: " << e.what() << '\n';
        return std::nullopt;
    }
}
}  // namespace swept::cli
#endif
