#include "swept/surface/boundary_caps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "swept/math/box.h"
#include "swept/surface/cap.h"
#include "swept/surface/extrude.h"

namespace swept {

template <class Real>
BoundaryCaps capPlanarBoundaries(BasicMesh<Real>& mesh, double flatness) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    using V2 = typename BasicMesh<Real>::Vec2R;
    BoundaryCaps result;
    if (mesh.normalIndices.empty() && mesh.normals.size() != mesh.positions.size()) return result;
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
    // Float positions of a plane turned off the axes stray from it by their
    // rounding: a few units of float's epsilon, whatever `flatness` asks.
    const double tolerance = std::max(flatness, 8.0 * double(std::numeric_limits<Real>::epsilon()));
    const double reach = tolerance * (box.empty() ? 0.0 : glm::length(box.extent()));

    // Every simple flat loop with its plane.
    struct Loop {
        std::vector<std::uint32_t> vertices;
        Point3 centre{0.0};
        Vec3 normal{0.0};  ///< Newell's, of the loop as the cap runs it
        double area = 0.0;
    };
    std::vector<Loop> loops;
    std::map<std::uint32_t, bool> used;
    for (const auto& [start, unused] : next) {
        (void)unused;
        if (used[start]) continue;
        // Follow the loop; a vertex with two boundary edges out is a pinch.
        Loop loop;
        bool simple = true;
        std::uint32_t v = start;
        do {
            if (used[v] || outgoing[v] != 1) simple = false;
            used[v] = true;
            loop.vertices.push_back(v);
            const auto it = next.find(v);
            if (it == next.end()) {
                simple = false;
                break;
            }
            v = it->second;
        } while (v != start && loop.vertices.size() <= next.size());
        ++result.loops;
        const std::size_t n = loop.vertices.size();
        if (!simple || v != start || n < 3) continue;
        for (std::size_t i = 0; i < n; ++i) {
            const Point3 a(mesh.positions[loop.vertices[i]]), b(mesh.positions[loop.vertices[(i + 1) % n]]);
            loop.centre += a;
            loop.normal += Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
        }
        loop.centre /= static_cast<double>(n);
        loop.area = glm::length(loop.normal);
        if (!(loop.area > 0.0)) continue;
        loop.normal /= loop.area;
        bool flat = true;
        for (const std::uint32_t i : loop.vertices)
            flat = flat && std::abs(glm::dot(Point3(mesh.positions[i]) - loop.centre, loop.normal)) <= reach;
        if (flat) loops.push_back(std::move(loop));
    }
    // Loops in one plane are one cap: an outline and the holes in it (which
    // run the other way about the plane's normal) filled together.
    std::vector<bool> grouped(loops.size(), false);
    for (std::size_t g = 0; g < loops.size(); ++g) {
        if (grouped[g]) continue;
        std::vector<std::size_t> group{g};
        grouped[g] = true;
        for (std::size_t h = g + 1; h < loops.size(); ++h) {
            if (grouped[h] || std::abs(glm::dot(loops[h].normal, loops[g].normal)) < 1.0 - 1e-9) continue;
            bool inPlane = true;
            for (const std::uint32_t i : loops[h].vertices)
                inPlane = inPlane &&
                          std::abs(glm::dot(Point3(mesh.positions[i]) - loops[g].centre, loops[g].normal)) <= reach;
            if (!inPlane) continue;
            group.push_back(h);
            grouped[h] = true;
        }
        // The plane's normal: the largest loop's. Coordinates in the plane,
        // (e1, e2, normal) right-handed: a loop running with the normal is
        // counter-clockwise.
        std::size_t largest = group.front();
        for (const std::size_t k : group)
            if (loops[k].area > loops[largest].area) largest = k;
        const Vec3 normal = loops[largest].normal;
        const Point3 centre = loops[largest].centre;
        const Vec3 helper = std::abs(normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        const Vec3 e1 = glm::normalize(glm::cross(helper, normal)), e2 = glm::cross(normal, e1);
        std::vector<std::vector<Point2>> contours;
        std::vector<std::uint32_t> vertexOf;
        bool mixed = false;
        for (const std::size_t k : group) {
            mixed = mixed || glm::dot(loops[k].normal, normal) < 0.0;
            contours.emplace_back();
            for (const std::uint32_t i : loops[k].vertices) {
                const Vec3 d = Point3(mesh.positions[i]) - centre;
                contours.back().push_back({glm::dot(d, e1), glm::dot(d, e2)});
                vertexOf.push_back(i);
            }
        }
        const std::optional<PlanarFill> fill = fillContours(contours);
        if (!fill || fill->points.size() != vertexOf.size()) continue;  // no crossings added
        const auto normalSlot = static_cast<std::uint32_t>(mesh.normals.size());
        mesh.normals.push_back(V3(normal));
        std::optional<std::uint32_t> backSlot;
        const bool withUvs = !mesh.uvIndices.empty();
        const auto uvBase = static_cast<std::uint32_t>(mesh.uvs.size());
        if (withUvs)
            for (const Point2& p : fill->points) mesh.uvs.push_back(V2(p));
        for (std::size_t t = 0; t + 2 < fill->triangles.size(); t += 3) {
            std::array<std::uint32_t, 3> corner{fill->triangles[t], fill->triangles[t + 1], fill->triangles[t + 2]};
            // Where the loops wind the other way about the normal (a loop
            // alone, facing back), the cap there faces back too.
            bool back = false;
            if (mixed) {
                const Point2 inside =
                    (fill->points[corner[0]] + fill->points[corner[1]] + fill->points[corner[2]]) / 3.0;
                back = windingNumber(Span<const std::vector<Point2>>(contours.data(), contours.size()), inside) < 0;
            }
            if (back) {
                std::swap(corner[1], corner[2]);
                if (!backSlot) {
                    backSlot = static_cast<std::uint32_t>(mesh.normals.size());
                    mesh.normals.push_back(V3(-normal));
                }
            }
            for (const std::uint32_t k : corner) {
                mesh.indices.push_back(vertexOf[k]);
                mesh.normalIndices.push_back(back ? *backSlot : normalSlot);
                if (withUvs) mesh.uvIndices.push_back(uvBase + k);
            }
        }
        result.capped += group.size();
    }
    return result;
}

template BoundaryCaps capPlanarBoundaries<float>(BasicMesh<float>&, double);
template BoundaryCaps capPlanarBoundaries<double>(BasicMesh<double>&, double);

}  // namespace swept
