// Rendering without a display: an EGL context and a multisampled offscreen target.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "swept/render/image.h"
#include "swept/render/renderer.h"
#include "swept/view/draw_list.h"

namespace swept {

/// An OpenGL 3.3+ core context with no window, made current on creation.
///
/// Tries, in order: the surfaceless Mesa platform
/// (eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA): llvmpipe with
/// no display and no GPU), the first EGL device (EGL_PLATFORM_DEVICE_EXT:
/// an NVIDIA GPU), then EGL_DEFAULT_DISPLAY. No pbuffer is needed: drawing
/// goes into framebuffer objects.
class HeadlessContext {
public:
    /// A current context, or nullptr with `error` saying why (no EGL, no
    /// display, no GL 3.3 core).
    [[nodiscard]] static std::unique_ptr<HeadlessContext> create(std::string& error);
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    void makeCurrent();
    /// "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile) Mesa 22.3.6".
    [[nodiscard]] std::string description() const;

private:
    HeadlessContext() = default;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// A multisampled colour + depth framebuffer with a single-sampled one to
/// resolve into. Needs a current context; owns its GL objects.
class OffscreenTarget {
public:
    /// Throws RenderError if the size is not positive, exceeds the GL limit,
    /// or the framebuffer is incomplete. samples <= 1 draws without MSAA.
    OffscreenTarget(int width, int height, int samples = 4);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    /// Binds the multisampled framebuffer for drawing.
    void bind() const;
    /// Resolves the samples and reads the pixels back, rows top to bottom.
    [[nodiscard]] Image read() const;

    [[nodiscard]] int width() const noexcept { return width_; }
    [[nodiscard]] int height() const noexcept { return height_; }

private:
    void release() noexcept;

    int width_ = 0;
    int height_ = 0;
    int samples_ = 0;
    unsigned drawFbo_ = 0, colorRb_ = 0, depthRb_ = 0;
    unsigned resolveFbo_ = 0, resolveRb_ = 0;
};

/// Host memory of a width x height OffscreenTarget with `samples` x MSAA and
/// of reading it back, in bytes, for a budget computed before any GL call:
/// colour and depth at every sample and the resolved colour (on Mesa's
/// software rasteriser, llvmpipe, all of it in host memory, in rows padded to
/// 64 pixels), then the pixels read back and the image flipped from them.
[[nodiscard]] std::uint64_t offscreenBytes(int width, int height, int samples = 4) noexcept;

/// Host memory of a current HeadlessContext that draws lines only: the EGL
/// and GL libraries, llvmpipe's compiler (LLVM), its threads and shaders
/// (peak RSS of `swept render` of a one-curve model at 16x16 on Mesa 22.3
/// llvmpipe, less the program's own: 88.5 MiB).
inline constexpr std::uint64_t kHeadlessContextBytes = std::uint64_t(90) << 20;

/// Host memory llvmpipe takes to draw shaded meshes, besides their buffers,
/// fitted to the peak RSS of pictures at 640x480 to 2560x1920 of one to
/// four meshes of 120 k to 3.4 M triangles (Mesa 22.3) and rounded up: 30
/// MiB once, for the shaders compiled for meshes (kMeshShaderBytes), and
/// per mesh, for its vertex processing and binning, 100 bytes a triangle and
/// as much again up to 8 MiB (meshDrawBytes; 0 for no triangles).
inline constexpr std::uint64_t kMeshShaderBytes = std::uint64_t(30) << 20;
[[nodiscard]] std::uint64_t meshDrawBytes(std::uint64_t triangles) noexcept;

/// One call for a picture: uploads the list into `renderer`, draws it with
/// the camera into a fresh width x height target (`samples` x MSAA) and reads
/// it back. The context must be current. Deterministic for equal inputs.
[[nodiscard]] Image renderImage(Renderer& renderer, const DrawList& list, const OrbitCamera& camera, int width,
                                int height, const RenderStyle& style = {}, int samples = 4);

}  // namespace swept
