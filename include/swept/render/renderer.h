// The OpenGL 3.3 core renderer of draw lists, used headless and in a window.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "swept/view/camera.h"
#include "swept/view/draw_list.h"

namespace swept {

/// A failure of the GL side: a shader that does not compile, a missing
/// context, an incomplete framebuffer.
class RenderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Where and how one frame is drawn.
struct RenderView {
    glm::dmat4 view{1.0};        ///< world to eye
    glm::dmat4 projection{1.0};  ///< eye to clip
    int width = 1;               ///< viewport in pixels (point sizes are in these)
    int height = 1;
};

/// The view of an orbit camera on a width x height viewport.
[[nodiscard]] RenderView viewOf(const OrbitCamera& camera, int width, int height) noexcept;

/// Settings that do not belong to the draw list.
struct RenderStyle {
    Rgba background{0.16f, 0.17f, 0.19f, 1.0f};
    /// Direction towards the key light in eye coordinates (a light that moves
    /// with the camera, up and to the left of it); normalized by the renderer.
    glm::vec3 lightDirection{-0.35f, 0.55f, 0.75f};
    float ambient = 0.22f;
    bool clear = true;  ///< clear colour and depth before drawing
};

/// Draws draw lists with the current OpenGL context (3.3 core or later,
/// loaded through libepoxy).
///
/// upload() copies a draw list into GPU buffers; draw() draws what was last
/// uploaded, as often as needed (a window redraws without re-uploading).
/// Buffers belong to slots (the i-th mesh, the i-th line item, ...): uploading
/// a list of the same shape reuses every buffer object and VAO, and a buffer
/// whose byte size is unchanged is orphaned and refilled rather than
/// recreated, so re-uploading an object edited in place is cheap.
///
/// A Renderer must be created, used and destroyed with the same context
/// current; it is neither copyable nor thread-safe.
class Renderer {
public:
    /// Compiles the shaders; throws RenderError if there is no usable context.
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;
    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;

    /// Replaces the uploaded contents with this list.
    void upload(const DrawList& list);

    /// Draws the uploaded contents into the currently bound framebuffer,
    /// setting the viewport to view.width x view.height.
    void draw(const RenderView& view, const RenderStyle& style = {}) const;

    /// Counts of what is uploaded (tests and the viewer's status line).
    [[nodiscard]] std::size_t uploadedTriangles() const noexcept;
    /// Buffer objects created since construction: stays constant while lists
    /// of the same shape are re-uploaded.
    [[nodiscard]] std::size_t buffersCreated() const noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace swept
