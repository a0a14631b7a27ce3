// The indexed triangle mesh: the one structure that writers and the renderer consume.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace swept {

/// An indexed triangle mesh with flat, GPU-ready arrays (the shape of
/// Manifold's MeshGL). `Real` is float for files and the GPU (`Mesh`) and
/// double where a test needs the full precision of the core (`Mesh64`).
///
/// Triangles are counter-clockwise seen from the side their normals point
/// to. Normals and texture coordinates may be indexed separately from the
/// positions, the way OBJ indexes them, so that a closed surface shares
/// one vertex along its seam (and stays watertight) while its uv jumps from
/// 1 back to 0 there, and a crease keeps one position with two normals.
template <class Real>
struct BasicMesh {
    using Vec3R = glm::vec<3, Real, glm::defaultp>;
    using Vec2R = glm::vec<2, Real, glm::defaultp>;

    std::vector<Vec3R> positions;        ///< #V points
    std::vector<std::uint32_t> indices;  ///< 3·#F indices into positions
    std::vector<Vec3R> normals;          ///< #N unit normals
    /// 3·#F indices into normals, or empty: then normals are per position
    /// (#N == #V) and `indices` index them too.
    std::vector<std::uint32_t> normalIndices;
    std::vector<Vec2R> uvs;  ///< #T texture coordinates, may be empty
    /// 3·#F indices into uvs, or empty: then uvs (if any) are per position.
    std::vector<std::uint32_t> uvIndices;

    [[nodiscard]] std::size_t vertexCount() const noexcept { return positions.size(); }
    [[nodiscard]] std::size_t triangleCount() const noexcept { return indices.size() / 3; }

    /// Index into `normals` of triangle corner c (0 <= c < 3·#F).
    [[nodiscard]] std::uint32_t normalIndex(std::size_t c) const noexcept {
        return normalIndices.empty() ? indices[c] : normalIndices[c];
    }
    /// Index into `uvs` of triangle corner c; only meaningful when uvs exist.
    [[nodiscard]] std::uint32_t uvIndex(std::size_t c) const noexcept {
        return uvIndices.empty() ? indices[c] : uvIndices[c];
    }
    /// Bytes held by the arrays (what a memory budget counts).
    [[nodiscard]] std::size_t byteSize() const noexcept {
        return positions.size() * sizeof(Vec3R) + normals.size() * sizeof(Vec3R) + uvs.size() * sizeof(Vec2R) +
               (indices.size() + normalIndices.size() + uvIndices.size()) * sizeof(std::uint32_t);
    }
};

using Mesh = BasicMesh<float>;
using Mesh64 = BasicMesh<double>;

}  // namespace swept
