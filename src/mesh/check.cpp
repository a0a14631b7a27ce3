#include "swept/mesh/check.h"

#include <glm/glm.hpp>

#include "swept/math/vec.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace swept {

namespace {

template <class V>
bool finite(const V& v) {
    for (int k = 0; k < V::length(); ++k)
        if (!std::isfinite(static_cast<double>(v[k]))) return false;
    return true;
}

std::string plural(std::size_t n, const char* what) { return std::to_string(n) + " " + what; }

}  // namespace

template <class Real>
MeshCheck checkMesh(const BasicMesh<Real>& mesh) {
    MeshCheck c;
    c.vertices = mesh.positions.size();
    c.triangles = mesh.triangleCount();

    for (const auto& p : mesh.positions) c.nonFinite += finite(p) ? 0 : 1;
    for (const auto& n : mesh.normals) {
        if (!finite(n)) {
            ++c.nonFinite;
            continue;
        }
        const double len = std::sqrt(glm::dot(glm::dvec3(n), glm::dvec3(n)));
        if (std::abs(len - 1.0) > 1e-3) ++c.nonUnitNormals;
    }
    for (const auto& t : mesh.uvs) c.nonFinite += finite(t) ? 0 : 1;

    const std::size_t nv = mesh.positions.size();
    for (std::uint32_t i : mesh.indices) c.badIndices += i < nv ? 0 : 1;
    if (!mesh.normalIndices.empty() && mesh.normalIndices.size() != mesh.indices.size()) ++c.badIndices;
    for (std::uint32_t i : mesh.normalIndices) c.badIndices += i < mesh.normals.size() ? 0 : 1;
    if (mesh.normalIndices.empty() && mesh.normals.size() != nv) ++c.badIndices;
    if (c.badIndices > 0) return c;

    std::vector<std::uint64_t> edges;  // directed edge (from << 32 | to)
    edges.reserve(mesh.indices.size());
    for (std::size_t f = 0; f < c.triangles; ++f) {
        const std::uint32_t i0 = mesh.indices[3 * f], i1 = mesh.indices[3 * f + 1], i2 = mesh.indices[3 * f + 2];
        const glm::dvec3 a(mesh.positions[i0]), b(mesh.positions[i1]), d(mesh.positions[i2]);
        const glm::dvec3 cr = glm::cross(b - a, d - a);
        const double twiceArea = glm::length(cr);
        c.area += 0.5 * twiceArea;
        c.signedVolume += glm::dot(a, glm::cross(b, d)) / 6.0;
        // Degenerate: a repeated vertex, or an area that vanishes against the
        // triangle's own size (|e1 x e2| <= 1e-12 longest edge^2: collinear
        // or coincident corners, not merely small).
        const double longest2 = std::max({lengthSquared(b - a), lengthSquared(d - b), lengthSquared(a - d)});
        if (i0 == i1 || i1 == i2 || i0 == i2 || !(twiceArea > 1e-12 * longest2)) {
            ++c.degenerate;
        } else {
            const double reach = std::max({maxAbs(a), maxAbs(b), maxAbs(d)});
            if (twiceArea <= 0x1p-22 * reach * std::sqrt(longest2)) ++c.slivers;
            const glm::dvec3 mean = glm::dvec3(mesh.normals[mesh.normalIndex(3 * f)]) +
                                    glm::dvec3(mesh.normals[mesh.normalIndex(3 * f + 1)]) +
                                    glm::dvec3(mesh.normals[mesh.normalIndex(3 * f + 2)]);
            if (glm::dot(cr, mean) < 0.0) ++c.invertedFaces;
        }
        edges.push_back(std::uint64_t(i0) << 32 | i1);
        edges.push_back(std::uint64_t(i1) << 32 | i2);
        edges.push_back(std::uint64_t(i2) << 32 | i0);
    }

    // Each undirected edge: how many triangles use it, and in which directions.
    std::vector<std::uint64_t> undirected(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
        const std::uint32_t from = std::uint32_t(edges[e] >> 32), to = std::uint32_t(edges[e]);
        // low bit records the direction; the key is (min, max)
        const std::uint64_t key = (std::uint64_t(std::min(from, to)) << 32 | std::max(from, to));
        undirected[e] = key;
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t e = 1; e < edges.size(); ++e)
        if (edges[e] == edges[e - 1] && (e < 2 || edges[e - 2] != edges[e])) ++c.misorientedEdges;
    std::sort(undirected.begin(), undirected.end());
    for (std::size_t e = 0; e < undirected.size();) {
        std::size_t k = e;
        while (k < undirected.size() && undirected[k] == undirected[e]) ++k;
        const std::size_t uses = k - e;
        const bool loop = std::uint32_t(undirected[e] >> 32) == std::uint32_t(undirected[e]);
        if (!loop) {
            if (uses == 1)
                ++c.boundaryEdges;
            else if (uses > 2)
                ++c.nonManifoldEdges;
        }
        e = k;
    }
    return c;
}

template MeshCheck checkMesh<float>(const BasicMesh<float>&);
template MeshCheck checkMesh<double>(const BasicMesh<double>&);

MeshVerdict judge(const MeshCheck& c, bool expectClosed) {
    MeshVerdict v;
    auto fail = [&](std::size_t n, const char* what) {
        if (n > 0) v.failures.push_back(plural(n, what));
    };
    fail(c.nonFinite, "non-finite numbers");
    fail(c.badIndices, "bad indices");
    fail(c.nonUnitNormals, "normals of non-unit length");
    fail(c.degenerate, "degenerate triangles");
    fail(c.nonManifoldEdges, "edges shared by more than two triangles");
    fail(c.misorientedEdges, "edges with inconsistent winding");
    fail(c.invertedFaces, "inverted faces (winding against the normals)");
    if (c.slivers > 0) v.warnings.push_back(plural(c.slivers, "slivers thinner than float precision"));
    if (c.triangles == 0) v.failures.push_back("no triangles");
    if (expectClosed) {
        fail(c.boundaryEdges, "boundary edges on a surface that should be closed");
        if (c.boundaryEdges == 0 && c.triangles > 0 && !(c.signedVolume > 0.0))
            v.failures.push_back("non-positive volume (normals point inward)");
    }
    v.ok = v.failures.empty();
    return v;
}

}  // namespace swept
