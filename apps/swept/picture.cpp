#include "picture.h"

#if SWEPT_HAVE_RENDER
#include <algorithm>
#include <memory>
#include <ostream>
#include <string>

#include "swept/math/saturating.h"
#include "swept/render/gpu_mesh.h"
#include "swept/scene/object_kinds.h"

namespace swept::cli {

std::vector<std::size_t> addPictureMemory(const Loaded& m, const ShowLayers& show, int width, int height,
                                          MemoryEstimate& estimate) {
    // What buildSceneDraw makes and Renderer::upload copies into GL, one
    // item per object, as the layers shown ask for.
    std::vector<std::size_t> surfaces;
    const bool meshes = show.surfaces || show.wireframe || show.normals;
    const bool curves = show.curves || show.frames || show.controls;
    for (std::size_t i = 0; i < m.model.objects.size(); ++i) {
        const SwpObject& o = m.model.objects[i];
        const std::string label = labelOf(o);
        if (!isSurface(o.kind)) {  // a curve, or a figure's paths
            if (!curves) continue;
            // Samples and frames, then a polyline (float points) and the
            // frames' segments (six points and colours per sample), each
            // with its GL copy.
            const std::uint64_t samples = sampleCountOf(o, m.options);
            std::uint64_t bytes = curveBytes(o, m.options, true);
            if (show.curves) bytes = saturatingAdd(bytes, saturatingMul(samples, 2 * 12));
            if (show.frames) bytes = saturatingAdd(bytes, saturatingMul(samples, 2 * 6 * (12 + 16)));
            if (show.controls) bytes = saturatingAdd(bytes, saturatingMul(o.points.size(), 4 * (12 + 16)));
            estimate.hold({label, i, bytes});
            continue;
        }
        if (!meshes) continue;
        surfaces.push_back(i);
        const SurfaceMemory s = surfaceMemory(m.model, i, m.options);
        const GpuMeshBytes gpu = gpuMeshBytes(s.vertices, s.normals, s.corners, s.separateNormals);
        // Held: the mesh, its vertices and indices in GL, what drawing it
        // takes in llvmpipe; vertex normals drawn as segments (two float
        // points per distinct pair) with theirs.
        std::uint64_t held = saturatingAdd(saturatingAdd(s.mesh, gpu.result), meshDrawBytes(s.corners / 3));
        if (show.normals) held = saturatingAdd(held, saturatingMul(s.normals, 2 * 2 * 12));
        estimate.hold({label, i, held});
        // For a while: building or checking it, or expanding it for the GPU
        // (the renderer keeps the largest expansion as scratch to the end),
        // or sorting its pairs for the normals layer.
        std::uint64_t passing = std::max({s.building, s.checking, saturatingAdd(gpu.result, gpu.expanding)});
        if (show.normals) passing = std::max(passing, saturatingMul(s.corners, 8));
        estimate.peak({label, i, passing});
    }
    estimate.addBaseline(kHeadlessContextBytes);
    if (!surfaces.empty()) estimate.addBaseline(kMeshShaderBytes);
    // The PNG is encoded after the context, its framebuffers and the meshes
    // are gone: only the image is left, and the larger of the two counts.
    const std::uint64_t image = 4 * std::uint64_t(width) * std::uint64_t(height);
    estimate.hold({"the picture (" + std::to_string(width) + "x" + std::to_string(height) + ")", std::nullopt,
                   std::max(offscreenBytes(width, height), saturatingAdd(image, pngEncodeBytes(width, height)))});
    return surfaces;
}

std::optional<Image> renderPicture(const Loaded& m, const ShowLayers& show, double azimuthDeg, double elevationDeg,
                                   int width, int height, std::ostream& err, bool quiet) {
    CameraSetup camera;
    camera.azimuthDeg = azimuthDeg;
    camera.elevationDeg = elevationDeg;
    return renderPicture(m, show, camera, width, height, err, quiet);
}

std::optional<Image> renderPicture(const Loaded& m, const ShowLayers& show, const CameraSetup& setup, int width,
                                   int height, std::ostream& err, bool quiet) {
    DrawOptions options;
    options.show = show;
    options.up = setup.up;
    options.placeProfiles = true;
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
        const OrbitCamera camera = placeCamera(setup, scene.list.bounds, double(width) / double(height));
        return renderImage(renderer, scene.list, camera, width, height);
    } catch (const RenderError& e) {
        err << "swept: rendering failed: " << e.what() << '\n';
        return std::nullopt;
    }
}
}  // namespace swept::cli
#endif
