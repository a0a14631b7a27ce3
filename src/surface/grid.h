// Private to the surface generators: the triangles of a grid of rings.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include <vector>

#include "profile.h"
#include "swept/math/parallel.h"
#include "swept/mesh/mesh.h"

namespace swept::detail {

/// The elements a thread takes at least when a builder splits its rings
/// across threads (math/parallel.h): less stays on the calling thread.
inline constexpr std::size_t kElementsPerThread = std::size_t(1) << 15;

/// parallelFor's grain for rings of `perRing` elements: the rings that
/// make kElementsPerThread, at least 1.
inline std::size_t ringGrain(std::size_t perRing) {
    return std::max<std::size_t>(1, kElementsPerThread / (perRing + 1));
}

/// A grid of `rings` copies of a profile of `points` points. Quad (j, i)
/// joins ring j to ring j + 1 and point i to point i + 1; with wrapRings the
/// last ring joins ring 0, with wrapPoints the last point joins point 0.
struct QuadGrid {
    std::size_t rings = 0;
    std::size_t points = 0;
    bool wrapRings = false;
    bool wrapPoints = false;
    /// Winding: forward emits (a, b, c), (b, d, c) for a = (j, i),
    /// b = (j, i+1), c = (j+1, i), d = (j+1, i+1) (the course's order);
    /// otherwise (a, c, b), (b, c, d).
    bool forward = true;
    /// Columns per row of the uv grid (points, plus one when wrapPoints);
    /// 0 for no uv indices.
    std::size_t uvColumns = 0;
    /// Whether vertexId(j, i) is j·points + i: then a grid without
    /// separate normals or uvs is written by a loop of its own.
    bool plainIds = false;
};

/// How writeQuadGrid fills mesh.normalIndices: not at all (normals are
/// per vertex), or from normalId (creases give a point several normals).
enum class NormalIndexing { None, Separate };

/// Writes the triangles of the grid, ring by ring with the point index
/// fastest, into mesh.indices (and normalIndices as `normals` says,
/// uvIndices when grid.uvColumns > 0). vertexId(ring, point) and
/// normalId(ring, point, arriving) give the indices of a corner; `arriving`
/// is true at the corner where a quad's edge ends (point i + 1). Triangles
/// with a repeated vertex (a ring collapsed into a pole) are skipped when
/// kMayCollapse. Arrays are sized once for the largest count (reusing their
/// capacity) and cut back at the end.
///
/// The rings are split across threads (math/parallel.h), each writing its
/// bands where they would lie with nothing skipped; where triangles were
/// skipped the parts are then moved together, in order. So the result is
/// the same for any thread count, and the ids must be pure functions.
template <bool kMayCollapse, class Real, class VertexId, class NormalId>
void writeQuadGrid(const QuadGrid& g, VertexId vertexId, NormalId normalId, NormalIndexing normals,
                   BasicMesh<Real>& mesh) {
    const bool separateNormals = normals == NormalIndexing::Separate;
    const bool normalIndices = normals != NormalIndexing::None;
    const std::size_t ringBands = g.wrapRings ? g.rings : (g.rings > 0 ? g.rings - 1 : 0);
    const std::size_t pointBands = g.wrapPoints ? g.points : (g.points > 0 ? g.points - 1 : 0);
    const std::size_t bandCorners = 6 * pointBands;
    const std::size_t maxCorners = bandCorners * ringBands;
    // The grid owns all three index arrays: the unused ones are left empty.
    mesh.indices.resize(maxCorners);
    mesh.normalIndices.resize(normalIndices ? maxCorners : 0);
    mesh.uvIndices.resize(g.uvColumns > 0 ? maxCorners : 0);

    struct Corner {
        std::uint32_t v, normal, uv;
    };
    // Bands [j0, j1) from corner 6 pointBands j0 on; returns the corners written.
    auto writeBands = [&](std::size_t j0, std::size_t j1) {
        std::uint32_t* vi = mesh.indices.data();
        std::uint32_t* ni = mesh.normalIndices.data();
        std::uint32_t* ti = mesh.uvIndices.data();
        std::size_t n = bandCorners * j0;
        auto triangle = [&](const Corner& c0, const Corner& c1, const Corner& c2) {
            if (kMayCollapse && (c0.v == c1.v || c1.v == c2.v || c0.v == c2.v)) return;
            vi[n] = c0.v, vi[n + 1] = c1.v, vi[n + 2] = c2.v;
            if (separateNormals) ni[n] = c0.normal, ni[n + 1] = c1.normal, ni[n + 2] = c2.normal;
            if (g.uvColumns > 0) ti[n] = c0.uv, ti[n + 1] = c1.uv, ti[n + 2] = c2.uv;
            n += 3;
        };
        for (std::size_t j = j0; j < j1; ++j) {
            const std::size_t j1Ring = (j + 1 == g.rings) ? 0 : j + 1;
            for (std::size_t i = 0; i < pointBands; ++i) {
                const std::size_t i1 = (i + 1 == g.points) ? 0 : i + 1;
                auto uv = [&](std::size_t ring, std::size_t column) {
                    return static_cast<std::uint32_t>(ring * g.uvColumns + column);
                };
                const Corner a{vertexId(j, i), separateNormals ? normalId(j, i, false) : 0u, uv(j, i)};
                const Corner b{vertexId(j, i1), separateNormals ? normalId(j, i1, true) : 0u, uv(j, i + 1)};
                const Corner c{vertexId(j1Ring, i), separateNormals ? normalId(j1Ring, i, false) : 0u, uv(j + 1, i)};
                const Corner d{vertexId(j1Ring, i1), separateNormals ? normalId(j1Ring, i1, true) : 0u,
                               uv(j + 1, i + 1)};
                if (g.forward) {
                    triangle(a, b, c);
                    triangle(b, d, c);
                } else {
                    triangle(a, c, b);
                    triangle(b, c, d);
                }
            }
        }
        return n - bandCorners * j0;
    };
    // Ring-major vertices and nothing else: six indices a quad by
    // arithmetic.
    const bool plain = g.plainIds && !kMayCollapse && !separateNormals && g.uvColumns == 0;
    auto writePlainBands = [&](std::size_t j0, std::size_t j1) {
        std::uint32_t* vi = mesh.indices.data() + bandCorners * j0;
        const auto P = static_cast<std::uint32_t>(g.points);
        for (std::size_t j = j0; j < j1; ++j) {
            const auto a0 = static_cast<std::uint32_t>(j * g.points);
            const auto c0 = static_cast<std::uint32_t>((j + 1 == g.rings ? 0 : j + 1) * g.points);
            auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
                if (g.forward)
                    vi[0] = a, vi[1] = b, vi[2] = c, vi[3] = b, vi[4] = d, vi[5] = c;
                else
                    vi[0] = a, vi[1] = c, vi[2] = b, vi[3] = b, vi[4] = c, vi[5] = d;
                vi += 6;
            };
            for (std::uint32_t i = 0; i + 1 < P; ++i) quad(a0 + i, a0 + i + 1, c0 + i, c0 + i + 1);
            if (g.wrapPoints && P > 0) quad(a0 + P - 1, a0, c0 + P - 1, c0);
        }
        return bandCorners * (j1 - j0);
    };
    // About 43 k triangles a range at least (6 corners each).
    const unsigned ranges = rangeCount(ringBands, ringGrain(bandCorners / 4));
    std::vector<std::size_t> start(ranges + 1), written(ranges);
    parallelForRanges(ringBands, ranges, [&](unsigned k, std::size_t j0, std::size_t j1) {
        start[k] = bandCorners * j0;
        written[k] = plain ? writePlainBands(j0, j1) : writeBands(j0, j1);
    });
    std::size_t n = ranges > 0 ? written[0] : 0;
    for (unsigned k = 1; k < ranges; ++k) {
        if (start[k] != n) {
            for (MeshArray<std::uint32_t>* a : {&mesh.indices, &mesh.normalIndices, &mesh.uvIndices})
                if (!a->empty()) std::memmove(a->data() + n, a->data() + start[k], written[k] * sizeof(std::uint32_t));
        }
        n += written[k];
    }
    mesh.indices.resize(n);
    if (normalIndices) mesh.normalIndices.resize(n);
    if (g.uvColumns > 0) mesh.uvIndices.resize(n);
}

/// Columns of the uv grid of a profile: its points, plus the seam copy of the
/// first one when it is closed.
inline std::size_t uvColumnsOf(const Profile& profile) {
    return profile.closed ? profile.points.size() + 1 : profile.points.size();
}

/// The grid of `rings` copies of `profile`, wrapping its points when the
/// profile is closed, with uv indices into the rows that writeGridUvs writes
/// when withUvs. Ring wrapping and winding are left to the generator.
inline QuadGrid profileGrid(const Profile& profile, std::size_t rings, bool withUvs) {
    QuadGrid g;
    g.rings = rings;
    g.points = profile.points.size();
    g.wrapPoints = profile.closed;
    g.uvColumns = withUvs ? uvColumnsOf(profile) : 0;
    return g;
}

/// Texture coordinates of a grid: row j holds (u_i, v[j]) with u_i the arc
/// length of profile point i (UvMode::ArcLength) or its fraction of the
/// profile's length (UvMode::Unit), and for a closed profile one more column
/// at the whole length (the seam). Writes mesh.uvs; uvColumns of the grid is
/// then uvColumnsOf(profile).
template <class Real>
void writeGridUvs(const Profile& profile, UvMode mode, const std::vector<double>& v, BasicMesh<Real>& mesh) {
    using V2 = typename BasicMesh<Real>::Vec2R;
    const std::size_t q = profile.points.size();
    const std::size_t columns = uvColumnsOf(profile);
    const double length = mode == UvMode::Unit ? (profile.length > 0.0 ? profile.length : 1.0) : 1.0;
    const double whole = mode == UvMode::Unit ? 1.0 : profile.length;
    mesh.uvs.resize(columns * v.size());
    parallelFor(v.size(), ringGrain(columns), [&](std::size_t j0, std::size_t j1) {
        for (std::size_t j = j0; j < j1; ++j)
            for (std::size_t i = 0; i < columns; ++i)
                mesh.uvs[j * columns + i] = V2(i < q ? profile.points[i].arcLength / length : whole, v[j]);
    });
}

}  // namespace swept::detail
