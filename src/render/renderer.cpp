#include "swept/render/renderer.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <epoxy/gl.h>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "swept/render/gpu_mesh.h"

namespace swept {

RenderView viewOf(const OrbitCamera& camera, int width, int height) noexcept {
    RenderView v;
    v.width = width > 0 ? width : 1;
    v.height = height > 0 ? height : 1;
    v.view = camera.view();
    v.projection = camera.projection(double(v.width) / double(v.height));
    return v;
}

namespace {

// Surfaces: smooth shading with a key light that moves with the camera and a
// headlight fill. Two-sided: a face seen from behind is lit with its normal
// turned towards the eye, in the back colour (the draw list's choice: the
// front colour, or orange where orientation is to be shown).
constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uView;
uniform mat4 uProjection;
out vec3 vNormal;
out vec3 vEye;
void main() {
    vec4 eye = uView * vec4(aPosition, 1.0);
    // The direction to the eye is -vEye: from the point to the eye in
    // perspective, along the view everywhere in an orthographic projection
    // (whose last row is (0, 0, 0, 1)).
    vEye = uProjection[3][3] == 1.0 ? vec3(0.0, 0.0, -1.0) : eye.xyz;
    vNormal = mat3(uView) * aNormal;
    gl_Position = uProjection * eye;
}
)";

constexpr const char* kMeshFragment = R"(#version 330 core
in vec3 vNormal;
in vec3 vEye;
uniform vec4 uFront;
uniform vec4 uBack;
uniform vec3 uLight;
uniform float uAmbient;
out vec4 fragColor;
void main() {
    vec3 n = normalize(vNormal);
    vec3 toEye = normalize(-vEye);
    vec4 base = uFront;
    if (!gl_FrontFacing) {
        // Lit from the side seen: the inside of an open surface (normals
        // pointing away) and a face whose winding is against its normals
        // (normals pointing here) alike.
        if (dot(n, toEye) < 0.0) n = -n;
        base = uBack;
    }
    float key = max(dot(n, uLight), 0.0);
    float fill = max(dot(n, toEye), 0.0);
    vec3 h = normalize(uLight + toEye);
    float specular = key > 0.0 ? pow(max(dot(n, h), 0.0), 48.0) : 0.0;
    vec3 color = base.rgb * (uAmbient + 0.62 * key + 0.30 * fill) + vec3(0.22 * specular);
    fragColor = vec4(min(color, vec3(1.0)), base.a);
}
)";

// Lines and wireframes: a colour per vertex (or one constant attribute).
constexpr const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;
uniform mat4 uView;
uniform mat4 uProjection;
out vec4 vColor;
void main() {
    vColor = aColor;
    gl_Position = uProjection * (uView * vec4(aPosition, 1.0));
}
)";

constexpr const char* kFlatFragment = R"(#version 330 core
in vec4 vColor;
out vec4 fragColor;
void main() { fragColor = vColor; }
)";

// Points: squares or discs of a fixed size in pixels with a dark rim.
constexpr const char* kPointVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;
uniform mat4 uView;
uniform mat4 uProjection;
uniform float uSize;
out vec4 vColor;
void main() {
    vColor = aColor;
    gl_Position = uProjection * (uView * vec4(aPosition, 1.0));
    gl_PointSize = uSize;
}
)";

constexpr const char* kPointFragment = R"(#version 330 core
in vec4 vColor;
uniform int uDisc;
uniform float uSize;
out vec4 fragColor;
void main() {
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    float r = uDisc != 0 ? length(p) : max(abs(p.x), abs(p.y));
    if (r > 1.0) discard;
    float rim = 1.0 - 2.0 / max(uSize, 2.0);
    fragColor = r > rim ? vec4(0.05, 0.05, 0.06, 1.0) : vColor;
}
)";

GLuint compile(GLenum type, const char* source) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[2048] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        throw RenderError(std::string("shader does not compile: ") + log);
    }
    return shader;
}

/// A linked program with the uniforms all three programs share.
struct Program {
    GLuint name = 0;
    GLint view = -1, projection = -1;

    void build(const char* vertex, const char* fragment) {
        const GLuint vs = compile(GL_VERTEX_SHADER, vertex);
        const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment);
        name = glCreateProgram();
        glAttachShader(name, vs);
        glAttachShader(name, fs);
        glLinkProgram(name);
        glDeleteShader(vs);
        glDeleteShader(fs);
        GLint ok = GL_FALSE;
        glGetProgramiv(name, GL_LINK_STATUS, &ok);
        if (ok != GL_TRUE) {
            char log[2048] = {};
            glGetProgramInfoLog(name, sizeof log, nullptr, log);
            throw RenderError(std::string("shader program does not link: ") + log);
        }
        view = glGetUniformLocation(name, "uView");
        projection = glGetUniformLocation(name, "uProjection");
    }
    [[nodiscard]] GLint uniform(const char* n) const { return glGetUniformLocation(name, n); }
};

/// A buffer object that keeps its name across uploads.
struct Buffer {
    GLuint name = 0;
    GLsizeiptr bytes = -1;

    /// Fills the buffer bound to `target`: same size, orphan and refill;
    /// other size, reallocate the storage (the name stays).
    void fill(GLenum target, const void* data, std::size_t size, std::size_t& created) {
        if (name == 0) {
            glGenBuffers(1, &name);
            ++created;
        }
        glBindBuffer(target, name);
        const auto n = GLsizeiptr(size);
        if (n == bytes) {
            glBufferData(target, n, nullptr, GL_DYNAMIC_DRAW);
            if (n > 0) glBufferSubData(target, 0, n, data);
        } else {
            glBufferData(target, n, n > 0 ? data : nullptr, GL_DYNAMIC_DRAW);
            bytes = n;
        }
    }
    void release() {
        if (name) glDeleteBuffers(1, &name);
        name = 0;
        bytes = -1;
    }
};

struct VertexArray {
    GLuint name = 0;
    void ensure() {
        if (name == 0) glGenVertexArrays(1, &name);
    }
    void release() {
        if (name) glDeleteVertexArrays(1, &name);
        name = 0;
    }
};

struct MeshSlot {
    VertexArray vao;
    Buffer vertices, indices;
    GLsizei indexCount = 0;
    std::size_t triangles = 0;
    Rgba front{1.0f}, back{1.0f}, wire{0.0f, 0.0f, 0.0f, 1.0f};
    bool filled = true, wireframe = false;
};

/// Lines or points: positions, and colours per vertex unless there is one.
struct StreamSlot {
    VertexArray vao;
    Buffer positions, colors;
    GLsizei count = 0;
    bool perVertexColor = false;
    Rgba color{1.0f};
    GLenum mode = GL_LINE_STRIP;
    bool onTop = false;
    float size = 1.0f;
    bool disc = false;
};

void uploadStream(StreamSlot& slot, const std::vector<glm::vec3>& points, const std::vector<Rgba>& colors,
                  std::size_t& created) {
    slot.vao.ensure();
    glBindVertexArray(slot.vao.name);
    slot.positions.fill(GL_ARRAY_BUFFER, points.data(), points.size() * sizeof(glm::vec3), created);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    slot.count = GLsizei(points.size());
    slot.perVertexColor = colors.size() == points.size() && colors.size() > 1;
    slot.color = colors.empty() ? Rgba(1.0f) : colors.front();
    if (slot.perVertexColor) {
        slot.colors.fill(GL_ARRAY_BUFFER, colors.data(), colors.size() * sizeof(Rgba), created);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Rgba), nullptr);
    } else {
        glDisableVertexAttribArray(1);
    }
    glBindVertexArray(0);
}

void bindStream(const StreamSlot& slot) {
    glBindVertexArray(slot.vao.name);
    if (!slot.perVertexColor) glVertexAttrib4fv(1, glm::value_ptr(slot.color));
}

template <class Slot>
void releaseFrom(std::vector<Slot>& slots, std::size_t keep);

template <>
void releaseFrom(std::vector<MeshSlot>& slots, std::size_t keep) {
    for (std::size_t i = keep; i < slots.size(); ++i) {
        slots[i].vao.release();
        slots[i].vertices.release();
        slots[i].indices.release();
    }
    if (slots.size() > keep) slots.resize(keep);
}

template <>
void releaseFrom(std::vector<StreamSlot>& slots, std::size_t keep) {
    for (std::size_t i = keep; i < slots.size(); ++i) {
        slots[i].vao.release();
        slots[i].positions.release();
        slots[i].colors.release();
    }
    if (slots.size() > keep) slots.resize(keep);
}

void setMatrices(const Program& p, const glm::mat4& view, const glm::mat4& projection) {
    glUseProgram(p.name);
    glUniformMatrix4fv(p.view, 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(p.projection, 1, GL_FALSE, glm::value_ptr(projection));
}

}  // namespace

struct Renderer::Impl {
    Program mesh, flat, point;
    GLint front = -1, back = -1, light = -1, ambient = -1;
    GLint pointSize = -1, pointDisc = -1, pointSizeFs = -1;
    std::vector<MeshSlot> meshes;
    std::vector<StreamSlot> lines, points, shades;
    StreamSlot gizmoLines, gizmoTips;
    AxesGizmo gizmo;
    GpuMesh scratch;
    std::size_t buffersCreated = 0;

    ~Impl() {
        releaseFrom(meshes, 0);
        releaseFrom(lines, 0);
        releaseFrom(points, 0);
        releaseFrom(shades, 0);
        gizmoLines.vao.release();
        gizmoLines.positions.release();
        gizmoLines.colors.release();
        gizmoTips.vao.release();
        gizmoTips.positions.release();
        gizmoTips.colors.release();
        if (mesh.name) glDeleteProgram(mesh.name);
        if (flat.name) glDeleteProgram(flat.name);
        if (point.name) glDeleteProgram(point.name);
    }

    /// The axes gizmo in the bottom-left corner, in its own viewport: the
    /// camera's rotation only, seen orthographically, over everything.
    void drawGizmo(const RenderView& view) const {
        const int side = std::clamp(std::min(view.width, view.height) / 6, 24, 160);
        const int margin = std::max(side / 10, 2);
        glViewport(margin, margin, side, side);
        glm::mat4 rotation(glm::mat3(glm::mat4(view.view)));
        rotation[3] = glm::vec4(0.0f, 0.0f, -3.0f, 1.0f);
        const glm::mat4 ortho = glm::ortho(-1.35f, 1.35f, -1.35f, 1.35f, 0.5f, 5.5f);
        setMatrices(flat, rotation, ortho);
        bindStream(gizmoLines);
        glDrawArrays(GL_LINES, 0, gizmoLines.count);
        setMatrices(point, rotation, ortho);
        const float size = std::max(4.0f, float(side) / 9.0f);
        glUniform1f(pointSize, size);
        glUniform1f(pointSizeFs, size);
        glUniform1i(pointDisc, 1);
        bindStream(gizmoTips);
        glDrawArrays(GL_POINTS, 0, gizmoTips.count);
        glViewport(0, 0, view.width, view.height);
    }

    void drawStreams(const std::vector<StreamSlot>& slots, bool onTop, bool arePoints) const {
        for (const StreamSlot& s : slots) {
            if (s.onTop != onTop || s.count == 0) continue;
            bindStream(s);
            if (arePoints) {
                glUniform1f(pointSize, s.size);
                glUniform1f(pointSizeFs, s.size);
                glUniform1i(pointDisc, s.disc ? 1 : 0);
            }
            glDrawArrays(s.mode, 0, s.count);
        }
    }
};

Renderer::Renderer() {
    if (epoxy_gl_version() < 33) throw RenderError("an OpenGL 3.3 core context is needed");
    impl_ = std::make_unique<Impl>();
    impl_->mesh.build(kMeshVertex, kMeshFragment);
    impl_->flat.build(kFlatVertex, kFlatFragment);
    impl_->point.build(kPointVertex, kPointFragment);
    impl_->front = impl_->mesh.uniform("uFront");
    impl_->back = impl_->mesh.uniform("uBack");
    impl_->light = impl_->mesh.uniform("uLight");
    impl_->ambient = impl_->mesh.uniform("uAmbient");
    impl_->pointSize = impl_->point.uniform("uSize");
    impl_->pointSizeFs = impl_->pointSize;
    impl_->pointDisc = impl_->point.uniform("uDisc");
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::upload(const DrawList& list) {
    Impl& r = *impl_;
    releaseFrom(r.meshes, list.meshes.size());
    r.meshes.resize(list.meshes.size());
    for (std::size_t i = 0; i < list.meshes.size(); ++i) {
        const DrawMesh& m = list.meshes[i];
        MeshSlot& slot = r.meshes[i];
        expandForGpu(m.mesh, r.scratch);
        slot.vao.ensure();
        glBindVertexArray(slot.vao.name);
        slot.vertices.fill(GL_ARRAY_BUFFER, r.scratch.vertices.data(), r.scratch.vertices.size() * sizeof(GpuVertex),
                           r.buffersCreated);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(GpuVertex),
                              reinterpret_cast<const void*>(offsetof(GpuVertex, position)));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(GpuVertex),
                              reinterpret_cast<const void*>(offsetof(GpuVertex, normal)));
        slot.indices.fill(GL_ELEMENT_ARRAY_BUFFER, r.scratch.indices.data(),
                          r.scratch.indices.size() * sizeof(std::uint32_t), r.buffersCreated);
        glBindVertexArray(0);
        slot.indexCount = GLsizei(r.scratch.indices.size());
        slot.triangles = m.mesh.triangleCount();
        slot.front = m.front;
        slot.back = m.back;
        slot.wire = m.wire;
        slot.filled = m.filled;
        slot.wireframe = m.wireframe;
    }

    releaseFrom(r.lines, list.lines.size());
    r.lines.resize(list.lines.size());
    for (std::size_t i = 0; i < list.lines.size(); ++i) {
        const DrawLines& l = list.lines[i];
        StreamSlot& slot = r.lines[i];
        uploadStream(slot, l.points, l.colors, r.buffersCreated);
        slot.mode = l.topology == DrawLines::Topology::Strip ? GL_LINE_STRIP : GL_LINES;
        slot.onTop = l.onTop;
    }

    releaseFrom(r.shades, list.shades.size());
    r.shades.resize(list.shades.size());
    for (std::size_t i = 0; i < list.shades.size(); ++i) {
        uploadStream(r.shades[i], list.shades[i].points, list.shades[i].colors, r.buffersCreated);
        r.shades[i].mode = GL_TRIANGLES;
    }

    // The gizmo: three unit axes from the origin with a disc at each tip,
    // drawn in a corner by draw().
    r.gizmo = list.gizmo;
    if (list.gizmo.shown) {
        const glm::vec3 o(0.0f), x(1.0f, 0.0f, 0.0f), y(0.0f, 1.0f, 0.0f), z(0.0f, 0.0f, 1.0f);
        const Rgba &cx = list.gizmo.x, &cy = list.gizmo.y, &cz = list.gizmo.z;
        uploadStream(r.gizmoLines, {o, x, o, y, o, z}, {cx, cx, cy, cy, cz, cz}, r.buffersCreated);
        r.gizmoLines.mode = GL_LINES;
        uploadStream(r.gizmoTips, {x, y, z}, {cx, cy, cz}, r.buffersCreated);
        r.gizmoTips.mode = GL_POINTS;
        r.gizmoTips.disc = true;
    }

    releaseFrom(r.points, list.points.size());
    r.points.resize(list.points.size());
    for (std::size_t i = 0; i < list.points.size(); ++i) {
        const DrawPoints& p = list.points[i];
        StreamSlot& slot = r.points[i];
        uploadStream(slot, p.points, p.colors, r.buffersCreated);
        slot.mode = GL_POINTS;
        slot.onTop = p.onTop;
        slot.size = p.sizePixels;
        slot.disc = p.shape == DrawPoints::Shape::Disc;
    }
}

void Renderer::draw(const RenderView& view, const RenderStyle& style) const {
    const Impl& r = *impl_;
    const glm::mat4 v(view.view);
    const glm::mat4 p(view.projection);
    glViewport(0, 0, view.width, view.height);
    if (style.clear) {
        glClearColor(style.background.x, style.background.y, style.background.z, style.background.w);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_MULTISAMPLE);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glFrontFace(GL_CCW);

    // Shades on the ground: blended, behind whatever is drawn later at their
    // depth, and writing no depth, so that the grid on them still shows.
    setMatrices(r.flat, v, p);
    glDepthMask(GL_FALSE);
    r.drawStreams(r.shades, false, false);
    glDepthMask(GL_TRUE);

    // Faces, pushed back a little so that lines on them (profiles, wires) win.
    setMatrices(r.mesh, v, p);
    const glm::vec3 light = glm::normalize(style.lightDirection);
    glUniform3fv(r.light, 1, glm::value_ptr(light));
    glUniform1f(r.ambient, style.ambient);
    // Front faces first, then back faces pushed back further: where the two
    // meet at a closed surface's silhouette (equal depth, up to rounding) the
    // front face wins, so the back colour shows only where a back face is
    // really in view.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_CULL_FACE);
    for (const GLenum culled : {GLenum(GL_BACK), GLenum(GL_FRONT)}) {
        glCullFace(culled);
        if (culled == GL_BACK)
            glPolygonOffset(1.0f, 1.0f);
        else
            glPolygonOffset(2.0f, 8.0f);
        for (const MeshSlot& m : r.meshes) {
            if (!m.filled || m.indexCount == 0) continue;
            glUniform4fv(r.front, 1, glm::value_ptr(m.front));
            glUniform4fv(r.back, 1, glm::value_ptr(m.back));
            glBindVertexArray(m.vao.name);
            glDrawElements(GL_TRIANGLES, m.indexCount, GL_UNSIGNED_INT, nullptr);
        }
    }
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_OFFSET_FILL);

    // Wireframes: the same vertex arrays as edges, in one colour (attribute 1
    // is the normal there, so it is turned off and held constant).
    setMatrices(r.flat, v, p);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    for (const MeshSlot& m : r.meshes) {
        if (!m.wireframe || m.indexCount == 0) continue;
        glBindVertexArray(m.vao.name);
        glDisableVertexAttribArray(1);
        glVertexAttrib4fv(1, glm::value_ptr(m.wire));
        glDrawElements(GL_TRIANGLES, m.indexCount, GL_UNSIGNED_INT, nullptr);
        glEnableVertexAttribArray(1);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    r.drawStreams(r.lines, false, false);
    setMatrices(r.point, v, p);
    r.drawStreams(r.points, false, true);

    glDisable(GL_DEPTH_TEST);
    setMatrices(r.flat, v, p);
    r.drawStreams(r.lines, true, false);
    setMatrices(r.point, v, p);
    r.drawStreams(r.points, true, true);

    if (r.gizmo.shown) r.drawGizmo(view);

    glBindVertexArray(0);
    glUseProgram(0);
    glEnable(GL_DEPTH_TEST);
}

std::size_t Renderer::uploadedTriangles() const noexcept {
    std::size_t n = 0;
    for (const MeshSlot& m : impl_->meshes) n += m.triangles;
    return n;
}

std::size_t Renderer::buffersCreated() const noexcept { return impl_->buffersCreated; }

}  // namespace swept
