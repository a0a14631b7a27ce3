// Validity checks of a triangle mesh.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "swept/mesh/mesh.h"

namespace swept {

/// What checkMesh measured. Counts are of offending elements; a clean mesh
/// has all of them 0.
struct MeshCheck {
    std::size_t vertices = 0;
    std::size_t triangles = 0;
    std::size_t nonFinite = 0;         ///< non-finite coordinates (positions, normals, uvs)
    std::size_t badIndices = 0;        ///< indices out of range
    std::size_t nonUnitNormals = 0;    ///< normals whose length is off 1 by more than 1e-3
    std::size_t degenerate = 0;        ///< triangles with a repeated vertex or (near) zero area
    std::size_t slivers = 0;           ///< other triangles thinner than float resolution (a warning)
    std::size_t nonManifoldEdges = 0;  ///< edges shared by more than two triangles
    std::size_t misorientedEdges = 0;  ///< edges whose two triangles run the same way along it
    std::size_t boundaryEdges = 0;     ///< edges of exactly one triangle
    std::size_t invertedFaces = 0;     ///< winding disagrees with the vertex normals
    double area = 0.0;                 ///< total area
    double signedVolume = 0.0;         ///< sum of signed tetrahedra (a·(b×c))/6; > 0 when outward

    /// No boundary edges (and at least one triangle).
    [[nodiscard]] bool watertight() const noexcept { return triangles > 0 && boundaryEdges == 0; }
};

/// Measures a mesh: finite numbers, valid indices, unit normals, degenerate
/// triangles (a repeated vertex, or |e1 × e2| at most 1e-12 of the longest
/// edge squared: corners that coincide or lie on one line), slivers (a
/// height over the longest edge below 2^-22 of the corners' largest
/// coordinate, two float ulps: their orientation is rounding noise once the
/// mesh is stored in float),
/// edge manifoldness and consistent orientation (each directed edge used
/// once), boundary edges, faces whose geometric normal points against the
/// mean of their vertex normals, area and signed volume (in double).
/// O(F) time but for a sort of each vertex's few edges; the triangles are
/// measured on every thread (the same sums to the last bit whatever the
/// count), and the edges are counted in a table of at most
/// detail::edgeTableBudget bytes besides 4 bytes a vertex.
template <class Real>
[[nodiscard]] MeshCheck checkMesh(const BasicMesh<Real>& mesh);

namespace detail {
/// The edge table's bytes for a mesh of `corners` corners: a byte a corner,
/// 16 MiB at least. Beyond it the edges are counted in more passes.
[[nodiscard]] std::size_t edgeTableBudget(std::size_t corners) noexcept;
/// The bytes of one entry (higher vertex << 1 | direction) and of one
/// vertex's count in the edge table of a mesh of this size; with `wide`,
/// 8 and 8 whatever the size.
struct EdgeTableWidths {
    unsigned entry = 4;
    unsigned count = 4;
};
[[nodiscard]] EdgeTableWidths edgeTableWidths(double vertices, double corners, bool wide) noexcept;
/// What checkMesh holds besides the mesh, for a memory estimate: a count a
/// vertex, and the table of the corners' edges, all of them or
/// edgeTableBudget bytes of them a pass (and the edges of one vertex more,
/// allowed for here up to 64 Ki of them). In doubles, so that absurd sizes
/// stay absurdly large.
[[nodiscard]] double checkScratchBytes(double vertices, double corners) noexcept;
/// checkMesh with the edge table held to `edgeBudget` bytes (one vertex's
/// edges at least), and with `wide` the 64-bit table that meshes of more
/// than 2^31 vertices or 2^32 corners take: for the tests of both.
template <class Real>
[[nodiscard]] MeshCheck checkMesh(const BasicMesh<Real>& mesh, std::size_t edgeBudget, bool wide);
/// Whether triangle f, of corner cross product `cross` ((b - a) × (c - a)),
/// faces away from the mean of its corners' normals: what checkMesh counts
/// as an inverted face (it leaves degenerate triangles out first).
template <class Real>
[[nodiscard]] inline bool facesAwayFromNormals(const BasicMesh<Real>& mesh, std::size_t f, glm::dvec3 cross) {
    const glm::dvec3 mean = glm::dvec3(mesh.normals[mesh.normalIndex(3 * f)]) +
                            glm::dvec3(mesh.normals[mesh.normalIndex(3 * f + 1)]) +
                            glm::dvec3(mesh.normals[mesh.normalIndex(3 * f + 2)]);
    return glm::dot(cross, mean) < 0.0;
}
}  // namespace detail

/// The verdict for a surface: what failed, in words, or nothing.
struct MeshVerdict {
    bool ok = true;
    /// Failures then warnings, each a short phrase ("12 degenerate triangles").
    std::vector<std::string> failures;
    std::vector<std::string> warnings;
};

/// Judges a MeshCheck. Failures: non-finite numbers, bad indices, non-unit
/// normals, degenerate triangles, non-manifold or misoriented edges, and for
/// a surface meant to be closed: boundary edges, or a volume that is not
/// positive (normals inward). Inverted faces are a failure too: they show a
/// surface that folds through itself. Slivers are a warning.
[[nodiscard]] MeshVerdict judge(const MeshCheck& check, bool expectClosed);

}  // namespace swept
