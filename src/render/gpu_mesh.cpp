#include "swept/render/gpu_mesh.h"

#include <algorithm>
#include <cstddef>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "swept/math/saturating.h"

namespace swept {

namespace {

/// Area-weighted vertex normals from the faces (a mesh without normals).
void faceNormals(const Mesh& mesh, GpuMesh& out) {
    out.vertices.resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) out.vertices[v] = {mesh.positions[v], glm::vec3(0.0f)};
    for (std::size_t c = 0; c + 2 < mesh.indices.size(); c += 3) {
        const std::uint32_t a = mesh.indices[c], b = mesh.indices[c + 1], d = mesh.indices[c + 2];
        const glm::vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[d] - mesh.positions[a]);
        out.vertices[a].normal += n;
        out.vertices[b].normal += n;
        out.vertices[d].normal += n;
    }
    for (GpuVertex& v : out.vertices) {
        const float len = glm::length(v.normal);
        v.normal = len > 0.0f ? v.normal / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    out.indices.assign(mesh.indices.begin(), mesh.indices.end());
}

}  // namespace

void expandForGpu(const Mesh& mesh, GpuMesh& out) {
    out.vertices.clear();
    out.indices.clear();
    if (mesh.normals.empty()) {
        faceNormals(mesh, out);
        return;
    }
    if (mesh.normalIndices.empty()) {
        out.vertices.resize(mesh.positions.size());
        for (std::size_t v = 0; v < mesh.positions.size(); ++v)
            out.vertices[v] = {mesh.positions[v], v < mesh.normals.size() ? mesh.normals[v] : glm::vec3(0.0f)};
        out.indices.assign(mesh.indices.begin(), mesh.indices.end());
        return;
    }
    // One GPU vertex per distinct (position, normal) pair. Most positions
    // carry one normal, so the first pair of each position is kept in a
    // table and only the others (creases) go to a hash map.
    constexpr std::uint32_t kUnset = 0xffffffffu;
    const std::size_t corners = mesh.indices.size();
    std::vector<std::uint32_t> firstNormal(mesh.positions.size(), kUnset);
    std::vector<std::uint32_t> firstVertex(mesh.positions.size(), kUnset);
    std::unordered_map<std::uint64_t, std::uint32_t> extras;  // position << 32 | normal -> vertex
    out.vertices.reserve(mesh.positions.size());
    out.indices.resize(corners);
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t p = mesh.indices[c];
        const std::uint32_t n = mesh.normalIndex(c);
        if (firstNormal[p] == kUnset) {
            firstNormal[p] = n;
            firstVertex[p] = std::uint32_t(out.vertices.size());
            out.vertices.push_back({mesh.positions[p], mesh.normals[n]});
            out.indices[c] = firstVertex[p];
            continue;
        }
        if (firstNormal[p] == n) {
            out.indices[c] = firstVertex[p];
            continue;
        }
        const std::uint64_t key = (std::uint64_t(p) << 32) | n;
        const auto [it, inserted] = extras.try_emplace(key, std::uint32_t(out.vertices.size()));
        if (inserted) out.vertices.push_back({mesh.positions[p], mesh.normals[n]});
        out.indices[c] = it->second;
    }
}

GpuMeshBytes gpuMeshBytes(std::uint64_t positions, std::uint64_t normals, std::uint64_t corners,
                          bool separateNormals) noexcept {
    const double p = double(positions), n = double(normals), c = double(corners);
    const double vertices = separateNormals ? std::max(p, n) : p;
    GpuMeshBytes bytes;
    bytes.result = saturatingCount(double(sizeof(GpuVertex)) * vertices + 4.0 * c);
    if (separateNormals)
        // firstNormal and firstVertex; the reserved vertex array copied once
        // into a larger one when creases add vertices; a hash node and a
        // bucket per crease vertex.
        bytes.expanding = saturatingCount(8.0 * p + (n > p ? double(sizeof(GpuVertex)) * p + 48.0 * (n - p) : 0.0));
    return bytes;
}

GpuMesh expandForGpu(const Mesh& mesh) {
    GpuMesh out;
    expandForGpu(mesh, out);
    return out;
}

}  // namespace swept
