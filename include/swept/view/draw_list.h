// What the renderer draws: meshes, lines and points as float data ready to
// upload. No GL here and no curve math: the view layer's output, built from a
// model by view/scene_draw.h (or by hand) and consumed by render/, which sits
// above view, so the includes run one way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "swept/math/box.h"
#include "swept/mesh/mesh.h"

namespace swept {

/// A colour with straight (not premultiplied) alpha, components in [0, 1].
using Rgba = glm::vec4;

/// The object a draw item came from (an index into SwpModel::objects), or none.
inline constexpr std::size_t kNoObject = std::numeric_limits<std::size_t>::max();

/// A shaded triangle mesh. Its normals may be indexed apart from its
/// positions (mesh/mesh.h); the renderer expands such a mesh into one GPU
/// vertex per distinct (position, normal) pair.
struct DrawMesh {
    std::size_t object = kNoObject;
    Mesh mesh;
    Rgba front{0.70f, 0.76f, 0.86f, 1.0f};  ///< faces seen from the side their normals point to
    /// Faces seen from behind, lit alike (their normal turned to the eye):
    /// the front colour, or orange where orientation is to be shown.
    Rgba back{0.70f, 0.76f, 0.86f, 1.0f};
    bool filled = true;                     ///< draw the shaded faces
    bool wireframe = false;                 ///< draw the triangle edges over them
    Rgba wire{0.06f, 0.06f, 0.08f, 0.45f};  ///< blended over the faces
};

/// Straight line pieces with a colour per vertex, drawn one pixel wide.
struct DrawLines {
    enum class Topology {
        Strip,     ///< a polyline through all points
        Segments,  ///< independent pieces: points 2k and 2k+1
    };
    std::size_t object = kNoObject;
    Topology topology = Topology::Strip;
    std::vector<glm::vec3> points;
    /// One colour per point, or a single colour for all of them.
    std::vector<Rgba> colors;
    bool onTop = false;  ///< drawn without depth test (over the surfaces)
};

/// Points drawn as squares or discs of a fixed size in pixels, whatever
/// their distance.
struct DrawPoints {
    enum class Shape { Square, Disc };
    std::size_t object = kNoObject;
    std::vector<glm::vec3> points;
    /// One colour per point, or a single colour for all of them.
    std::vector<Rgba> colors;
    float sizePixels = 7.0f;
    Shape shape = Shape::Square;
    bool onTop = true;  ///< drawn without depth test, so hidden control points stay grabbable
};

/// Unlit triangles with a colour per vertex, blended, tested against depth
/// but not writing it, drawn before everything else: a soft shadow on the
/// ground, which lines on the ground (the grid) and the model still cover.
struct DrawShade {
    std::vector<glm::vec3> points;  ///< triangles: points 3k, 3k+1, 3k+2
    std::vector<Rgba> colors;       ///< one per point
};

/// The world axes as a small gizmo in a corner of the picture, in its own
/// viewport: it turns with the camera and never crosses the model.
struct AxesGizmo {
    bool shown = false;
    Rgba x{0.90f, 0.25f, 0.25f, 1.0f};
    Rgba y{0.30f, 0.85f, 0.30f, 1.0f};
    Rgba z{0.30f, 0.45f, 0.95f, 1.0f};
};

/// Everything one frame shows. Shades are drawn first, then meshes, lines
/// and points; items marked onTop after all others, the gizmo last.
struct DrawList {
    std::vector<DrawShade> shades;
    std::vector<DrawMesh> meshes;
    std::vector<DrawLines> lines;
    std::vector<DrawPoints> points;
    AxesGizmo gizmo;
    /// Box of the model's geometry (surfaces, curves and control points),
    /// without grid and axes: what a camera frames.
    Box3 bounds;
};

/// Counts of what a draw list holds, for tests and status lines.
struct DrawListStats {
    std::size_t meshes = 0;
    std::size_t triangles = 0;
    std::size_t lineItems = 0;
    std::size_t lineSegments = 0;  ///< pieces of all line items together
    std::size_t pointItems = 0;
    std::size_t points = 0;
};

[[nodiscard]] inline DrawListStats statsOf(const DrawList& list) noexcept {
    DrawListStats s;
    s.meshes = list.meshes.size();
    for (const DrawMesh& m : list.meshes) s.triangles += m.mesh.triangleCount();
    s.lineItems = list.lines.size();
    for (const DrawLines& l : list.lines) {
        const std::size_t n = l.points.size();
        s.lineSegments += l.topology == DrawLines::Topology::Strip ? (n > 0 ? n - 1 : 0) : n / 2;
    }
    s.pointItems = list.points.size();
    for (const DrawPoints& p : list.points) s.points += p.points.size();
    return s;
}

}  // namespace swept
