// Helpers shared by the tests of patch-set meshes (tests/surface, tests/io).
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "swept/surface/patch_mesh.h"

namespace swept::test {

/// The patches meshed with n × m samples each and the default welding.
template <class Real>
std::optional<PatchMesh<Real>> meshOfPatches(const std::vector<BezierPatch>& patches, std::uint32_t n,
                                             std::uint32_t m) {
    PatchMeshParams p;
    p.samplesU = n;
    p.samplesV = m;
    return meshPatches<Real>(Span<const BezierPatch>(patches.data(), patches.size()), p);
}

/// The smallest distance between two vertices of the mesh (sorted by x, then
/// swept: only pairs closer in x than the best so far are measured).
template <class Real>
double closestVertexPair(const BasicMesh<Real>& mesh) {
    std::vector<glm::dvec3> p(mesh.positions.begin(), mesh.positions.end());
    std::sort(p.begin(), p.end(), [](const glm::dvec3& a, const glm::dvec3& b) { return a.x < b.x; });
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < p.size(); ++a)
        for (std::size_t b = a + 1; b < p.size() && p[b].x - p[a].x < best; ++b)
            best = std::min(best, glm::length(p[b] - p[a]));
    return best;
}

}  // namespace swept::test
