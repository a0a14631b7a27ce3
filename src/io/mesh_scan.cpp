#include "mesh_scan.h"

#include <algorithm>
#include <future>
#include <limits>

#include <glm/common.hpp>

#include "swept/mesh/mesh_export.h"

namespace swept::detail {

namespace {

/// Positions from which a second thread pays for its start.
constexpr std::size_t kSplitFrom = std::size_t(1) << 16;

/// The bounds of positions [first, last), in plain arrays of floats so that
/// the loop vectorises: eight lanes a coordinate, folded at the end.
void boundsOf(const glm::vec3* positions, std::size_t count, glm::vec3& lo, glm::vec3& hi) {
    const float* x = &positions->x;
    float l[3][8], h[3][8];
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t k = 0; k < 8; ++k) l[c][k] = std::numeric_limits<float>::max(), h[c][k] = -l[c][k];
    std::size_t v = 0;
    for (; v + 8 <= count; v += 8)
        for (std::size_t k = 0; k < 8; ++k)
            for (std::size_t c = 0; c < 3; ++c) {
                const float q = x[3 * (v + k) + c];
                l[c][k] = q < l[c][k] ? q : l[c][k];
                h[c][k] = q > h[c][k] ? q : h[c][k];
            }
    for (; v < count; ++v)
        for (std::size_t c = 0; c < 3; ++c)
            l[c][0] = std::min(l[c][0], x[3 * v + c]), h[c][0] = std::max(h[c][0], x[3 * v + c]);
    for (int c = 0; c < 3; ++c)
        for (std::size_t k = 0; k < 8; ++k) {
            const auto i = static_cast<std::size_t>(c);
            lo[c] = std::min(lo[c], l[i][k]), hi[c] = std::max(hi[c], h[i][k]);
        }
}

/// The scan of positions and normals [first, last).
MeshScan scanPart(const Mesh& mesh, std::size_t first, std::size_t last, bool follow, bool bounds) {
    MeshScan s;
    s.lo = glm::vec3(std::numeric_limits<float>::max());
    s.hi = -s.lo;
    if (bounds && last > first) boundsOf(mesh.positions.data() + first, last - first, s.lo, s.hi);
    s.perVertex = follow && (mesh.normals.empty() ||
                             unitLength(Span<const glm::vec3>(mesh.normals.data() + first, last - first)));
    return s;
}

}  // namespace

MeshScan scanMesh(const Mesh& mesh, bool bounds) {
    const bool follow = attributesFollowPositions(mesh);
    const std::size_t n = mesh.positions.size();
    // Normals are only read where they follow the positions (one per position).
    if (n < kSplitFrom || (!bounds && !follow)) return scanPart(mesh, 0, n, follow, bounds);
    const std::size_t half = n / 2;
    std::future<MeshScan> first =
        std::async(std::launch::async, [&] { return scanPart(mesh, 0, half, follow, bounds); });
    const MeshScan second = scanPart(mesh, half, n, follow, bounds);
    MeshScan s = first.get();
    s.perVertex = s.perVertex && second.perVertex;
    s.lo = glm::min(s.lo, second.lo);
    s.hi = glm::max(s.hi, second.hi);
    return s;
}

}  // namespace swept::detail
