// A mesh as the GPU takes it: one vertex per distinct (position, normal) pair.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "swept/mesh/mesh.h"

namespace swept {

/// One interleaved GPU vertex.
struct GpuVertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
};

/// Vertices and triangle indices ready for glBufferData.
struct GpuMesh {
    std::vector<GpuVertex> vertices;
    std::vector<std::uint32_t> indices;  ///< 3 per triangle, same order as the source mesh
};

/// Expands a mesh for the GPU. A mesh whose normals are per position (no
/// normalIndices) keeps its vertices one to one; a mesh with separate normal
/// indices (seams, creases) gets one vertex per distinct (position index,
/// normal index) pair used by a corner, so that a crease keeps both of its
/// normals. A mesh without normals gets the area-weighted mean of its face
/// normals per position. Triangles and their winding are unchanged.
[[nodiscard]] GpuMesh expandForGpu(const Mesh& mesh);

/// Same as expandForGpu, writing into `out` and reusing its storage.
void expandForGpu(const Mesh& mesh, GpuMesh& out);

/// Memory of expandForGpu for a mesh of these counts, in bytes, for a
/// budget computed before the mesh exists: what its result holds (at most
/// one vertex per normal when normals are indexed apart) and the most it
/// holds besides while it runs (the tables of first normals, the vertex
/// array outgrowing its reserve, the map of crease vertices).
struct GpuMeshBytes {
    std::uint64_t result = 0;
    std::uint64_t expanding = 0;
};
[[nodiscard]] GpuMeshBytes gpuMeshBytes(std::uint64_t positions, std::uint64_t normals, std::uint64_t corners,
                                        bool separateNormals) noexcept;

}  // namespace swept
