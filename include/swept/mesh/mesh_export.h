// What the file writers do to a mesh before they write it: turn it to the
// target's up axis and units, and give every corner one vertex with all its
// attributes (the layout of PLY and glTF, which index only vertices).
#pragma once

#include <cstdint>
#include <vector>

#include "swept/math/span.h"
#include "swept/math/up_axis.h"
#include "swept/mesh/mesh.h"

namespace swept {

/// A mesh drawn with `drawnUp` up, for a program where `targetUp` is up:
/// the same axis keeps it as drawn; y-up to z-up turns it +90° about x,
/// (x, y, z) -> (x, -z, y); z-up to y-up turns it back, (x, y, z) ->
/// (x, z, -y). Positions are then scaled by `scale` (> 0); normals are
/// turned the same way: a rotation and a positive scale keep the winding,
/// the volume's sign and unit normals.
void orientForExport(Mesh& mesh, UpAxis drawnUp, UpAxis targetUp, double scale) noexcept;

/// The turn orientForExport gives a point or a direction.
template <class V>
[[nodiscard]] constexpr V turnForExport(const V& v, UpAxis drawnUp, UpAxis targetUp) noexcept {
    if (drawnUp == targetUp) return v;
    return targetUp == UpAxis::Z ? V(v.x, -v.z, v.y) : V(v.x, v.z, -v.y);
}

/// A mesh whose normals and uvs are indexed by `indices` (normalIndices
/// and uvIndices empty): position v stays vertex v, with the normal and uv
/// of the first corner that uses it, and each other (position, normal, uv)
/// triple a corner uses becomes a vertex after them, in the order first
/// used (a crease, a seam). `source[v]` is the position index each vertex
/// copies. Normals that are not unit or finite are replaced by the unit
/// normal of the first triangle using them (its winding), or by +z where
/// that is degenerate too or no corner uses the position.
struct PerVertexMesh {
    Mesh mesh;
    std::vector<std::uint32_t> source;
};
[[nodiscard]] PerVertexMesh perVertexAttributes(const Mesh& mesh);

/// Whether `mesh` already has that layout: no separate normal or uv
/// indices, and every normal unit and finite (so that a writer can take it
/// as it is, without the copy perVertexAttributes makes). Both halves of
/// the test are below, for a writer that splits the second among threads.
[[nodiscard]] bool hasPerVertexAttributes(const Mesh& mesh) noexcept;

/// The first half: the normals and uvs, if any, are per position, indexed
/// by `indices` (no normalIndices or uvIndices).
[[nodiscard]] bool attributesFollowPositions(const Mesh& mesh) noexcept;

/// The second: every normal is of unit length within 1e-5 (so finite).
[[nodiscard]] bool unitLength(Span<const glm::vec3> normals) noexcept;

/// The unit normal of triangle f from its winding (counter-clockwise seen
/// from the side it points to), computed in double; zero for a triangle of
/// no area.
[[nodiscard]] glm::vec3 faceNormal(const Mesh& mesh, std::size_t f) noexcept;

}  // namespace swept
