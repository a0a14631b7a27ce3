// Private to the surface generators: the planar caps that close a closed
// profile swept or turned along an open path.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "profile.h"
#include "swept/mesh/mesh.h"
#include "swept/surface/cap.h"
#include "swept/surface/surface.h"

namespace swept::detail {

/// One end of a capped surface.
struct CapEnd {
    Vec3 normal{0.0};  ///< unit, out of the solid
    /// Counter-clockwise triangles of the profile's plane, placed at this
    /// end, face `normal` (else their corners are taken in reverse).
    bool keepOrder = true;
};

/// The region of a closed profile (fillContours of its points, non-zero
/// winding) that both caps of appendEndCaps triangulate; nullopt where the
/// fill fails. Made before the surface, so that the mesh's arrays can be
/// sized once for the caps too (reserveEndCaps).
inline std::optional<PlanarFill> fillProfile(const Profile& profile) {
    std::vector<std::vector<Point2>> contour(1);
    contour[0].reserve(profile.points.size());
    for (const auto& p : profile.points) contour[0].push_back(p.position);
    return fillContours(contour);
}

/// Reserves room in the mesh for the caps of `fill` beyond what the surface
/// of `positions` vertices, `normals` normals, `uvs` uvs and `corners`
/// triangle corners takes (with normal indices of its own where
/// `sideNormalIndices`: creases), so that neither writing the surface nor
/// appending the caps reallocates an array (a reallocation copies all that
/// was written and touches fresh pages: for a new mesh it cost more than
/// the surface itself).
template <class Real>
void reserveEndCaps(const PlanarFill& fill, std::size_t q, bool withUvs, std::size_t positions, std::size_t normals,
                    std::size_t uvs, std::size_t corners, bool sideNormalIndices, BasicMesh<Real>& mesh) {
    const std::size_t capCorners = 2 * fill.triangles.size();
    mesh.positions.reserve(positions + 2 * (fill.points.size() - q));
    mesh.normals.reserve(normals + 2);
    if (withUvs) mesh.uvs.reserve(uvs + fill.points.size());
    mesh.indices.reserve(corners + capCorners);
    mesh.normalIndices.reserve((sideNormalIndices ? corners : 0) + capCorners);
    if (withUvs) mesh.uvIndices.reserve(corners + capCorners);
}

/// Appends the two planar caps of a closed profile of q points: its region
/// `fill` (fillProfile) at the start and at the end of the surface, sharing
/// the end rings' vertices. place(end, p) is where profile point p (its xy)
/// stands at that end (false: start), ringVertex(end, k) the mesh vertex of
/// profile point k there. Points the fill adds where the profile crosses
/// itself become new vertices of both caps. The caps' uvs are the profile's
/// coordinates from its lower left corner (model units, or fractions of its
/// larger side for UvMode::Unit). The caps' corners index their two
/// normals (normalIndices); the surface's before them may take theirs by
/// position or index them too.
template <class Real, class Place, class RingVertex>
void appendEndCaps(const Profile& profile, const PlanarFill& fill, const CapEnd (&ends)[2], bool withUvs, UvMode uvMode,
                   Place place, RingVertex ringVertex, BasicMesh<Real>& mesh) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    using V2 = typename BasicMesh<Real>::Vec2R;
    const std::size_t q = profile.points.size();
    const std::size_t added = fill.points.size() - q;
    const auto startExtra = static_cast<std::uint32_t>(mesh.positions.size());
    const auto endExtra = static_cast<std::uint32_t>(startExtra + added);
    for (const bool end : {false, true})
        for (std::size_t k = q; k < fill.points.size(); ++k) mesh.positions.push_back(V3(place(end, fill.points[k])));
    const auto startNormal = static_cast<std::uint32_t>(mesh.normals.size());
    mesh.normals.push_back(V3(ends[0].normal));
    mesh.normals.push_back(V3(ends[1].normal));
    const auto uvBase = static_cast<std::uint32_t>(mesh.uvs.size());
    if (withUvs) {
        Point2 low = fill.points[0], high = fill.points[0];
        for (const Point2& p : fill.points) low = glm::min(low, p), high = glm::max(high, p);
        const double side = std::max(high.x - low.x, high.y - low.y);
        const double scale = uvMode == UvMode::Unit && side > 0.0 ? 1.0 / side : 1.0;
        for (const Point2& p : fill.points) mesh.uvs.push_back(V2(scale * (p - low)));
    }

    auto vertex = [&](std::uint32_t k, bool end) -> std::uint32_t {
        if (k < q) return ringVertex(end, k);
        return static_cast<std::uint32_t>((end ? endExtra : startExtra) + (k - q));
    };
    const std::vector<std::uint32_t>& t = fill.triangles;
    for (const bool end : {false, true}) {
        const bool keep = ends[end ? 1 : 0].keepOrder;
        for (std::size_t c = 0; c < t.size(); c += 3) {
            const std::uint32_t corners[3] = {t[c], keep ? t[c + 1] : t[c + 2], keep ? t[c + 2] : t[c + 1]};
            for (const std::uint32_t k : corners) {
                mesh.indices.push_back(vertex(k, end));
                mesh.normalIndices.push_back(startNormal + (end ? 1u : 0u));
                if (withUvs) mesh.uvIndices.push_back(uvBase + k);
            }
        }
    }
}

}  // namespace swept::detail
