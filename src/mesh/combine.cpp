#include "swept/mesh/combine.h"

#include <utility>

namespace swept {

namespace {

/// Indices of corners: `indices` itself where `own` is empty (they index
/// per position), else `own`.
MeshArray<std::uint32_t> cornerIndices(const MeshArray<std::uint32_t>& own, const MeshArray<std::uint32_t>& indices) {
    return own.empty() ? indices : own;
}

void appendShifted(MeshArray<std::uint32_t>& into, const MeshArray<std::uint32_t>& from, std::size_t shift) {
    into.reserve(into.size() + from.size());
    for (const std::uint32_t i : from) into.push_back(static_cast<std::uint32_t>(i + shift));
}

}  // namespace

template <class Real>
void appendMesh(BasicMesh<Real>& into, BasicMesh<Real>&& part) {
    if (into.positions.empty() && into.indices.empty()) {
        into = std::move(part);
        return;
    }
    const std::size_t positions = into.positions.size(), normals = into.normals.size(), uvs = into.uvs.size();
    // Normals: one array of corner indices for both unless both index per position.
    const bool normalsApart = !into.normalIndices.empty() || !part.normalIndices.empty();
    if (normalsApart) {
        indexEveryNormal(into);
        indexEveryNormal(part);
        appendShifted(into.normalIndices, part.normalIndices, normals);
    }
    const bool keepUvs = !into.uvs.empty() && !part.uvs.empty();
    if (keepUvs && (!into.uvIndices.empty() || !part.uvIndices.empty())) {
        into.uvIndices = cornerIndices(into.uvIndices, into.indices);
        appendShifted(into.uvIndices, cornerIndices(part.uvIndices, part.indices), uvs);
    }
    if (keepUvs) {
        into.uvs.insert(into.uvs.end(), part.uvs.begin(), part.uvs.end());
    } else {
        into.uvs.clear();
        into.uvIndices.clear();
    }
    appendShifted(into.indices, part.indices, positions);
    into.positions.insert(into.positions.end(), part.positions.begin(), part.positions.end());
    into.normals.insert(into.normals.end(), part.normals.begin(), part.normals.end());
}

template <class Real>
void flipOrientation(BasicMesh<Real>& mesh) {
    for (MeshArray<std::uint32_t>* corners : {&mesh.indices, &mesh.normalIndices, &mesh.uvIndices})
        for (std::size_t t = 0; t + 2 < corners->size(); t += 3) std::swap((*corners)[t + 1], (*corners)[t + 2]);
    for (auto& n : mesh.normals) n = -n;
}

template void appendMesh<float>(BasicMesh<float>&, BasicMesh<float>&&);
template void appendMesh<double>(BasicMesh<double>&, BasicMesh<double>&&);
template void flipOrientation<float>(BasicMesh<float>&);
template void flipOrientation<double>(BasicMesh<double>&);

}  // namespace swept
