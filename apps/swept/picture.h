// A headless picture of a model: what `swept render` and `swept demo` share.
#pragma once

#if SWEPT_HAVE_RENDER
#include <iosfwd>
#include <optional>
#include <vector>

#include "model_input.h"
#include "swept/render/headless.h"
#include "swept/view/scene_draw.h"

namespace swept::cli {

/// The picture of a loaded model, framed on its box; nullopt with a message
/// on `err` when there is no GL context or the renderer fails. Surfaces that
/// cannot be drawn, or (unless quiet) fail their checks, are reported on `err`.
/// The memory of renderPicture and of writing its PNG, added to `estimate`:
/// every surface and curve drawn is held to the end with its copy in GL's
/// buffers (host memory on Mesa's software rasteriser), the framebuffers,
/// the pixels read back and the PNG encoding. Returns the surfaces drawn.
std::vector<std::size_t> addPictureMemory(const Loaded& m, const ShowLayers& show, int width, int height,
                                          MemoryEstimate& estimate);

std::optional<Image> renderPicture(const Loaded& m, const ShowLayers& show, const CameraSetup& camera, int width,
                                   int height, std::ostream& err, bool quiet);
/// The same from (azimuth, elevation), fitted to 85 %, +y up, in perspective.
std::optional<Image> renderPicture(const Loaded& m, const ShowLayers& show, double azimuthDeg, double elevationDeg,
                                   int width, int height, std::ostream& err, bool quiet);

}  // namespace swept::cli
#endif
