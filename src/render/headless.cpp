#include "swept/render/headless.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include "swept/math/saturating.h"

namespace swept {

namespace {

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

std::string eglErrorText(EGLint code) {
    switch (code) {
        case EGL_NOT_INITIALIZED:
            return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS:
            return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC:
            return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE:
            return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG:
            return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT:
            return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY:
            return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH:
            return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER:
            return "EGL_BAD_PARAMETER";
        default:
            return "EGL error " + std::to_string(code);
    }
}

/// A display to try, and what to call it in messages.
struct Candidate {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string name;
};

/// Displays in the order they are tried: hardware EGL devices (an NVIDIA
/// GPU, a DRM render node), then surfaceless Mesa (llvmpipe when there is
/// no GPU), then the default display. SWEPT_EGL_PLATFORM=device,
/// surfaceless or default keeps only that kind.
std::vector<Candidate> candidates() {
    const char* only = std::getenv("SWEPT_EGL_PLATFORM");
    const std::string want = only ? only : "";
    std::vector<Candidate> out;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const bool platformBase = hasExtension(client, "EGL_EXT_platform_base");
    if (platformBase && (want.empty() || want == "device") && hasExtension(client, "EGL_EXT_device_enumeration") &&
        hasExtension(client, "EGL_EXT_platform_device")) {
        EGLint count = 0;
        if (eglQueryDevicesEXT(0, nullptr, &count) && count > 0) {
            std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
            if (eglQueryDevicesEXT(count, devices.data(), &count)) {
                for (EGLint i = 0; i < count; ++i) {
                    const char* ext = eglQueryDeviceStringEXT(devices[std::size_t(i)], EGL_EXTENSIONS);
                    if (hasExtension(ext, "EGL_MESA_device_software") && want.empty()) continue;
                    const EGLDisplay d =
                        eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[std::size_t(i)], nullptr);
                    if (d != EGL_NO_DISPLAY) out.push_back({d, "EGL device " + std::to_string(i)});
                }
            }
        }
    }
    if (platformBase && (want.empty() || want == "surfaceless") &&
        hasExtension(client, "EGL_MESA_platform_surfaceless")) {
        const EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY) out.push_back({d, "surfaceless Mesa"});
    }
    if (want.empty() || want == "default") {
        const EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        if (d != EGL_NO_DISPLAY) out.push_back({d, "default display"});
    }
    return out;
}

/// A GL 3.3 core context on `display`, or EGL_NO_CONTEXT with `why`.
EGLContext createContext(EGLDisplay display, std::string& why) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        why = "eglInitialize failed (" + eglErrorText(eglGetError()) + ")";
        return EGL_NO_CONTEXT;
    }
    const char* ext = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(ext, "EGL_KHR_surfaceless_context")) {
        why = "no EGL_KHR_surfaceless_context";
        return EGL_NO_CONTEXT;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why = "no desktop OpenGL API";
        return EGL_NO_CONTEXT;
    }
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &configs) || configs < 1) {
        if (!hasExtension(ext, "EGL_KHR_no_config_context")) {
            why = "no OpenGL config";
            return EGL_NO_CONTEXT;
        }
        config = EGL_NO_CONFIG_KHR;
    }
    const EGLint contextAttribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    const EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT) {
        why = "no OpenGL 3.3 core context (" + eglErrorText(eglGetError()) + ")";
        return EGL_NO_CONTEXT;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        why = "cannot make the context current (" + eglErrorText(eglGetError()) + ")";
        eglDestroyContext(display, context);
        return EGL_NO_CONTEXT;
    }
    return context;
}

}  // namespace

struct HeadlessContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
};

std::unique_ptr<HeadlessContext> HeadlessContext::create(std::string& error) {
    std::string tried;
    for (const Candidate& c : candidates()) {
        std::string why;
        const EGLContext context = createContext(c.display, why);
        if (context == EGL_NO_CONTEXT) {
            tried += (tried.empty() ? "" : "; ") + c.name + ": " + why;
            continue;
        }
        if (epoxy_gl_version() < 33) {
            tried += (tried.empty() ? "" : "; ") + c.name + ": OpenGL " + std::to_string(epoxy_gl_version()) +
                     " is older than 3.3";
            eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroyContext(c.display, context);
            continue;
        }
        std::unique_ptr<HeadlessContext> out(new HeadlessContext());
        out->impl_ = std::make_unique<Impl>();
        out->impl_->display = c.display;
        out->impl_->context = context;
        return out;
    }
    error = "no headless OpenGL 3.3 context: " + (tried.empty() ? std::string("no EGL display found") : tried);
    return nullptr;
}

HeadlessContext::~HeadlessContext() {
    if (!impl_ || impl_->context == EGL_NO_CONTEXT) return;
    // The display is left initialized: other contexts of this process may share it.
    if (eglGetCurrentContext() == impl_->context)
        eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->display, impl_->context);
}

void HeadlessContext::makeCurrent() { eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context); }

std::string HeadlessContext::description() const {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(renderer ? renderer : "?") + " / " + (version ? version : "?");
}

OffscreenTarget::OffscreenTarget(int width, int height, int samples) : width_(width), height_(height) {
    GLint maxSize = 0, maxSamples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (width <= 0 || height <= 0 || width > maxSize || height > maxSize)
        throw RenderError("image size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1.." +
                          std::to_string(maxSize));
    samples_ = std::clamp(samples, 0, maxSamples);
    if (samples_ == 1) samples_ = 0;

    glGenRenderbuffers(1, &colorRb_);
    glBindRenderbuffer(GL_RENDERBUFFER, colorRb_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
    glGenRenderbuffers(1, &depthRb_);
    glBindRenderbuffer(GL_RENDERBUFFER, depthRb_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width, height);
    glGenFramebuffers(1, &drawFbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorRb_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthRb_);
    const GLenum drawStatus = glCheckFramebufferStatus(GL_FRAMEBUFFER);

    glGenRenderbuffers(1, &resolveRb_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolveRb_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenFramebuffers(1, &resolveFbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveRb_);
    const GLenum resolveStatus = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (drawStatus != GL_FRAMEBUFFER_COMPLETE || resolveStatus != GL_FRAMEBUFFER_COMPLETE) {
        release();
        throw RenderError("the offscreen framebuffer is incomplete");
    }
}

OffscreenTarget::~OffscreenTarget() { release(); }

void OffscreenTarget::release() noexcept {
    if (drawFbo_) glDeleteFramebuffers(1, &drawFbo_);
    if (resolveFbo_) glDeleteFramebuffers(1, &resolveFbo_);
    if (colorRb_) glDeleteRenderbuffers(1, &colorRb_);
    if (depthRb_) glDeleteRenderbuffers(1, &depthRb_);
    if (resolveRb_) glDeleteRenderbuffers(1, &resolveRb_);
    drawFbo_ = resolveFbo_ = colorRb_ = depthRb_ = resolveRb_ = 0;
}

void OffscreenTarget::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_); }

Image OffscreenTarget::read() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
    Image image;
    image.width = width_;
    image.height = height_;
    const std::size_t row = 4 * std::size_t(width_);
    std::vector<std::uint8_t> bottomUp(row * std::size_t(height_));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    image.rgba.resize(bottomUp.size());
    for (int y = 0; y < height_; ++y)
        std::memcpy(image.rgba.data() + std::size_t(y) * row, bottomUp.data() + std::size_t(height_ - 1 - y) * row,
                    row);
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // an opaque picture
    return image;
}

std::uint64_t offscreenBytes(int width, int height, int samples) noexcept {
    const auto padded = [](int n) { return double((std::max(n, 1) + 63) / 64 * 64); };
    const double pixels = padded(width) * padded(height);
    const double perSample = std::max(samples, 1);
    // RGBA8 and a 32-bit depth word per sample, the resolved RGBA8, then the
    // bottom-up rows read back and the top-down image made from them.
    return saturatingCount(pixels * (perSample * 8.0 + 4.0) + 8.0 * double(width) * double(height));
}

std::uint64_t meshDrawBytes(std::uint64_t triangles) noexcept {
    const std::uint64_t perTriangle = saturatingMul(triangles, 100);
    return saturatingAdd(perTriangle, std::min(perTriangle, std::uint64_t(8) << 20));
}

Image renderImage(Renderer& renderer, const DrawList& list, const OrbitCamera& camera, int width, int height,
                  const RenderStyle& style, int samples) {
    OffscreenTarget target(width, height, samples);
    renderer.upload(list);
    target.bind();
    renderer.draw(viewOf(camera, width, height), style);
    return target.read();
}

}  // namespace swept
