#include "swept/surface/boundary_caps.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include "swept/math/box.h"
#include "swept/surface/cap.h"

namespace swept {

template <class Real>
BoundaryCaps capPlanarBoundaries(BasicMesh<Real>& mesh, double flatness) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    using V2 = typename BasicMesh<Real>::Vec2R;
    BoundaryCaps result;
    if (mesh.normalIndices.size() != mesh.indices.size()) return result;
    // Directed edges of the triangles; a boundary edge has no twin.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t c = 0; c + 2 < mesh.indices.size(); c += 3)
        for (int k = 0; k < 3; ++k) ++directed[{mesh.indices[c + k], mesh.indices[c + (k + 1) % 3]}];
    // A boundary edge a -> b of a triangle: the cap runs b -> a. next[b] = a.
    std::map<std::uint32_t, std::uint32_t> next;
    std::map<std::uint32_t, int> outgoing;
    for (const auto& [edge, count] : directed) {
        if (directed.count({edge.second, edge.first}) > 0) continue;
        next[edge.second] = edge.first;
        ++outgoing[edge.second];
    }
    Box3 box;
    for (const auto& p : mesh.positions) box.include(Point3(p));
    const double reach = flatness * (box.empty() ? 0.0 : glm::length(box.extent()));

    std::map<std::uint32_t, bool> used;
    for (const auto& [start, unused] : next) {
        (void)unused;
        if (used[start]) continue;
        // Follow the loop; a vertex with two boundary edges out is a pinch.
        std::vector<std::uint32_t> loop;
        bool simple = true;
        std::uint32_t v = start;
        do {
            if (used[v] || outgoing[v] != 1) simple = false;
            used[v] = true;
            loop.push_back(v);
            const auto it = next.find(v);
            if (it == next.end()) {
                simple = false;
                break;
            }
            v = it->second;
        } while (v != start && loop.size() <= next.size());
        ++result.loops;
        if (!simple || v != start || loop.size() < 3) continue;
        // The plane: centroid and Newell normal (of the loop as the cap runs it).
        Point3 centre{0.0};
        Vec3 normal{0.0};
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const Point3 a(mesh.positions[loop[i]]), b(mesh.positions[loop[(i + 1) % loop.size()]]);
            centre += a;
            normal += Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
        }
        centre /= static_cast<double>(loop.size());
        const double area = glm::length(normal);
        if (!(area > 0.0)) continue;
        normal /= area;
        bool flat = true;
        for (const std::uint32_t i : loop)
            flat = flat && std::abs(glm::dot(Point3(mesh.positions[i]) - centre, normal)) <= reach;
        if (!flat) continue;
        // Coordinates in the plane, (e1, e2, normal) right-handed: the loop
        // runs counter-clockwise about the normal.
        const Vec3 helper = std::abs(normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        const Vec3 e1 = glm::normalize(glm::cross(helper, normal)), e2 = glm::cross(normal, e1);
        std::vector<std::vector<Point2>> contour(1);
        for (const std::uint32_t i : loop) {
            const Vec3 d = Point3(mesh.positions[i]) - centre;
            contour[0].push_back({glm::dot(d, e1), glm::dot(d, e2)});
        }
        const std::optional<PlanarFill> fill = fillContours(contour);
        if (!fill || fill->points.size() != loop.size()) continue;  // no crossings added
        const auto normalSlot = static_cast<std::uint32_t>(mesh.normals.size());
        mesh.normals.push_back(V3(normal));
        const bool withUvs = !mesh.uvIndices.empty();
        const auto uvBase = static_cast<std::uint32_t>(mesh.uvs.size());
        if (withUvs)
            for (const Point2& p : fill->points) mesh.uvs.push_back(V2(p));
        for (const std::uint32_t k : fill->triangles) {
            mesh.indices.push_back(loop[k]);
            mesh.normalIndices.push_back(normalSlot);
            if (withUvs) mesh.uvIndices.push_back(uvBase + k);
        }
        ++result.capped;
    }
    return result;
}

template BoundaryCaps capPlanarBoundaries<float>(BasicMesh<float>&, double);
template BoundaryCaps capPlanarBoundaries<double>(BasicMesh<double>&, double);

}  // namespace swept
