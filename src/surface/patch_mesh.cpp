#include "swept/surface/patch_mesh.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "swept/math/box.h"

namespace swept {

namespace {

/// A cell of the spatial hash: floor((p - lo) / h) per coordinate.
struct Cell {
    std::int64_t x = 0, y = 0, z = 0;
    bool operator==(const Cell& o) const noexcept { return x == o.x && y == o.y && z == o.z; }
};

struct CellHash {
    std::size_t operator()(const Cell& c) const noexcept {
        // Three large odd multipliers (as in Teschner et al. 2003's spatial
        // hash), mixed by xor.
        const auto h = static_cast<std::uint64_t>(c.x) * 73856093u ^ static_cast<std::uint64_t>(c.y) * 19349663u ^
                       static_cast<std::uint64_t>(c.z) * 83492791u;
        return static_cast<std::size_t>(h);
    }
};

/// Welds points within `distance` of each other: each new point becomes the
/// lowest-numbered vertex within reach, or a new vertex.
class Welder {
public:
    Welder(const Box3& box, double distance) : lo_(box.lo), distance_(distance), cell_(distance) {}

    std::uint32_t add(const Point3& p) {
        const Cell c = cellOf(p);
        std::uint32_t best = std::numeric_limits<std::uint32_t>::max();
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
                for (std::int64_t dz = -1; dz <= 1; ++dz) {
                    const auto it = cells_.find({c.x + dx, c.y + dy, c.z + dz});
                    if (it == cells_.end()) continue;
                    for (const std::uint32_t v : it->second)
                        if (v < best && glm::length(vertices_[v] - p) <= distance_) best = v;
                }
        if (best != std::numeric_limits<std::uint32_t>::max()) return best;
        const auto v = static_cast<std::uint32_t>(vertices_.size());
        vertices_.push_back(p);
        cells_[c].push_back(v);
        return v;
    }
    [[nodiscard]] const std::vector<Point3>& vertices() const noexcept { return vertices_; }

private:
    [[nodiscard]] Cell cellOf(const Point3& p) const noexcept {
        const Point3 q = (p - lo_) / cell_;
        return {static_cast<std::int64_t>(std::floor(q.x)), static_cast<std::int64_t>(std::floor(q.y)),
                static_cast<std::int64_t>(std::floor(q.z))};
    }

    Point3 lo_;
    double distance_, cell_;
    std::vector<Point3> vertices_;
    std::unordered_map<Cell, std::vector<std::uint32_t>, CellHash> cells_;
};

/// One use of a welded edge by a triangle of a patch.
struct EdgeUse {
    std::uint32_t lo = 0, hi = 0;  ///< the vertices, lo < hi
    std::uint32_t patch = 0;
    bool forward = false;  ///< the triangle runs lo -> hi
};

/// A triangle: its three samples (global sample numbers) and its patch.
struct Triangle {
    std::array<std::uint32_t, 3> sample;
    std::uint32_t patch;
};

}  // namespace

BezierPatch reversedU(const BezierPatch& s) {
    BezierPatch r = s;
    const std::size_t rows = s.countU(), cols = s.countV();
    for (std::size_t i = 0; i < rows; ++i)
        for (std::size_t j = 0; j < cols; ++j) {
            r.points[i * cols + j] = s.points[(rows - 1 - i) * cols + j];
            if (s.rational()) r.weights[i * cols + j] = s.weights[(rows - 1 - i) * cols + j];
        }
    return r;
}

template <class Real>
std::optional<PatchMesh<Real>> meshPatches(Span<const BezierPatch> patches, const PatchMeshParams& params) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    using V2 = typename BasicMesh<Real>::Vec2R;
    const std::size_t N = params.samplesU, M = params.samplesV, P = patches.size();
    if (N < 2 || M < 2 || std::isnan(params.weldTolerance) || std::isnan(params.smoothAngle)) return std::nullopt;
    for (const BezierPatch& s : patches)
        if (!validate(s).ok()) return std::nullopt;
    const std::size_t perPatch = N * M;
    if (P > 0 && perPatch > std::numeric_limits<std::uint32_t>::max() / P) return std::nullopt;
    const std::size_t samples = P * perPatch;
    const auto sampleOf = [&](std::size_t p, std::size_t i, std::size_t j) {
        return static_cast<std::uint32_t>(p * perPatch + i * M + j);
    };

    // Sample every patch: positions and normals (limits at collapsed edges).
    std::vector<Point3> position(samples);
    std::vector<Vec3> normal(samples);
    Box3 box;
    for (std::size_t p = 0; p < P; ++p)
        for (std::size_t i = 0; i < N; ++i)
            for (std::size_t j = 0; j < M; ++j) {
                const double u = i + 1 == N ? 1.0 : static_cast<double>(i) / static_cast<double>(N - 1);
                const double v = j + 1 == M ? 1.0 : static_cast<double>(j) / static_cast<double>(M - 1);
                const std::uint32_t k = sampleOf(p, i, j);
                position[k] = patches[p].eval(u, v);
                normal[k] = normalAt(patches[p], u, v).normal;
                if (!std::isfinite(position[k].x + position[k].y + position[k].z)) return std::nullopt;
                box.include(position[k]);
            }

    PatchMesh<Real> out;
    out.turned.assign(P, 0);
    out.component.assign(P, 0);
    if (P == 0) return out;

    // Weld within a distance relative to the model's size.
    const double diagonal = glm::length(box.extent());
    if (!std::isfinite(diagonal)) return std::nullopt;
    const double tolerance = std::max(params.weldTolerance, 1e-14);
    out.weldDistance = diagonal > 0.0 ? tolerance * diagonal : 0.0;
    Welder welder(box, diagonal > 0.0 ? out.weldDistance : 1.0);
    std::vector<std::uint32_t> vertexOf(samples);
    for (std::size_t k = 0; k < samples; ++k) vertexOf[k] = welder.add(position[k]);
    const std::vector<Point3>& vertices = welder.vertices();

    // Triangles of every quad, counter-clockwise about S_u × S_v, without
    // those that a collapsed edge turns into a line.
    std::vector<Triangle> triangles;
    triangles.reserve(2 * P * (N - 1) * (M - 1));
    for (std::size_t p = 0; p < P; ++p)
        for (std::size_t i = 0; i + 1 < N; ++i)
            for (std::size_t j = 0; j + 1 < M; ++j) {
                const std::uint32_t a = sampleOf(p, i, j), b = sampleOf(p, i, j + 1), c = sampleOf(p, i + 1, j),
                                    d = sampleOf(p, i + 1, j + 1);
                for (const std::array<std::uint32_t, 3>& t : {std::array<std::uint32_t, 3>{a, c, d}, {a, d, b}}) {
                    const std::uint32_t v0 = vertexOf[t[0]], v1 = vertexOf[t[1]], v2 = vertexOf[t[2]];
                    if (v0 != v1 && v1 != v2 && v0 != v2) triangles.push_back({t, static_cast<std::uint32_t>(p)});
                }
            }

    // The edges that two triangles of different patches share, sorted so
    // that each edge's uses are together (and the order is the input's).
    std::vector<EdgeUse> uses;
    uses.reserve(3 * triangles.size());
    for (const Triangle& t : triangles)
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t from = vertexOf[t.sample[e]], to = vertexOf[t.sample[(e + 1) % 3]];
            uses.push_back({std::min(from, to), std::max(from, to), t.patch, from < to});
        }
    std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
        return std::tie(x.lo, x.hi, x.patch, x.forward) < std::tie(y.lo, y.hi, y.patch, y.forward);
    });
    std::vector<std::pair<EdgeUse, EdgeUse>> shared;  // manifold edges between two patches
    for (std::size_t e = 0; e < uses.size();) {
        std::size_t k = e;
        while (k < uses.size() && uses[k].lo == uses[e].lo && uses[k].hi == uses[e].hi) ++k;
        if (k - e == 2 && uses[e].patch != uses[e + 1].patch) shared.emplace_back(uses[e], uses[e + 1]);
        e = k;
    }

    // Votes per pair of patches: how many shared edges run the same way
    // (asking that one of the two be turned) and how many opposite ways.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::array<std::size_t, 2>> votes;
    for (const auto& [x, y] : shared) ++votes[{x.patch, y.patch}][x.forward == y.forward ? 1 : 0];
    std::vector<std::vector<std::pair<std::uint32_t, std::uint8_t>>> neighbours(P);  // (patch, turn relative)
    for (const auto& [pair, count] : votes) {
        const std::uint8_t parity = count[1] > count[0] ? 1 : 0;
        neighbours[pair.first].emplace_back(pair.second, parity);
        neighbours[pair.second].emplace_back(pair.first, parity);
    }

    // Connected sets, walked from their lowest patch (which keeps its
    // orientation), each patch turned as the majority between it and the
    // patch it was reached from asks.
    std::vector<char> seen(P, 0);
    for (std::size_t start = 0; start < P; ++start) {
        if (seen[start]) continue;
        const auto id = static_cast<std::uint32_t>(out.components++);
        std::deque<std::size_t> queue{start};
        seen[start] = 1;
        while (!queue.empty()) {
            const std::size_t p = queue.front();
            queue.pop_front();
            out.component[p] = id;
            for (const auto& [q, parity] : neighbours[p]) {
                if (seen[q]) continue;
                seen[q] = 1;
                out.turned[q] = params.orient ? static_cast<std::uint8_t>(out.turned[p] ^ parity) : 0;
                queue.push_back(q);
            }
        }
    }

    // Each set outward: the sign of its signed volume about its centroid.
    out.outwardDecided.assign(out.components, 0);
    if (params.orient) {
        std::vector<std::pair<std::uint32_t, std::uint32_t>> members;  // (set, vertex), each once
        members.reserve(samples);
        for (std::size_t k = 0; k < samples; ++k) members.emplace_back(out.component[k / perPatch], vertexOf[k]);
        std::sort(members.begin(), members.end());
        members.erase(std::unique(members.begin(), members.end()), members.end());
        std::vector<Point3> centroid(out.components, Point3(0.0));
        std::vector<std::size_t> count(out.components, 0);
        std::vector<Box3> extent(out.components);
        for (const auto& [c, v] : members) {
            centroid[c] += vertices[v];
            ++count[c];
            extent[c].include(vertices[v]);
        }
        for (std::size_t c = 0; c < out.components; ++c) centroid[c] /= static_cast<double>(count[c]);
        std::vector<double> volume(out.components, 0.0);
        for (const Triangle& t : triangles) {
            const std::uint32_t c = out.component[t.patch];
            const Point3 a = vertices[vertexOf[t.sample[0]]] - centroid[c];
            Point3 b = vertices[vertexOf[t.sample[1]]] - centroid[c], d = vertices[vertexOf[t.sample[2]]] - centroid[c];
            if (out.turned[t.patch]) std::swap(b, d);
            volume[c] += glm::dot(a, glm::cross(b, d)) / 6.0;
        }
        for (std::size_t c = 0; c < out.components; ++c) {
            const double size = glm::length(extent[c].extent());
            if (!(std::abs(volume[c]) > 1e-9 * size * size * size)) continue;
            out.outwardDecided[c] = 1;
            if (volume[c] < 0.0)
                for (std::size_t p = 0; p < P; ++p)
                    if (out.component[p] == c) out.turned[p] ^= 1;
        }
    }
    for (const auto& [x, y] : shared)
        if ((x.forward != (out.turned[x.patch] != 0)) == (y.forward != (out.turned[y.patch] != 0)))
            ++out.orientationConflicts;

    // Normals per vertex: groups of the samples' normals (turned with their
    // patch) within smoothAngle of the group's first.
    const double cosSmooth = std::cos(params.smoothAngle);
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> firstGroup(vertices.size(), kNone), nextGroup, groupOf(samples);
    std::vector<Vec3> groupFirst, groupSum;
    for (std::size_t k = 0; k < samples; ++k) {
        const Vec3 n = out.turned[k / perPatch] ? -normal[k] : normal[k];
        const bool zero = n == Vec3(0.0);
        const std::uint32_t v = vertexOf[k];
        std::uint32_t g = firstGroup[v], last = kNone;
        for (; g != kNone; last = g, g = nextGroup[g]) {
            if (zero) break;  // a normal with no direction joins the first group
            if (groupFirst[g] == Vec3(0.0)) {
                groupFirst[g] = n;
                break;
            }
            if (glm::dot(groupFirst[g], n) >= cosSmooth) break;
        }
        if (g == kNone) {
            g = static_cast<std::uint32_t>(groupFirst.size());
            groupFirst.push_back(n);
            groupSum.push_back(Vec3(0.0));
            nextGroup.push_back(kNone);
            (last == kNone ? firstGroup[v] : nextGroup[last]) = g;
        }
        groupSum[g] += n;
        groupOf[k] = g;
    }

    // The mesh: vertices, normals, uvs, and the triangles turned with their patch.
    BasicMesh<Real>& mesh = out.mesh;
    mesh.positions.resize(vertices.size());
    for (std::size_t v = 0; v < vertices.size(); ++v) mesh.positions[v] = V3(vertices[v]);
    const std::size_t corners = 3 * triangles.size();
    mesh.indices.resize(corners);
    mesh.normalIndices.resize(corners);
    if (params.uvs) mesh.uvIndices.resize(corners);
    std::vector<Vec3> faceSum(groupSum.size(), Vec3(0.0));  // for groups without a direction
    for (std::size_t f = 0; f < triangles.size(); ++f) {
        std::array<std::uint32_t, 3> s = triangles[f].sample;
        if (out.turned[triangles[f].patch]) std::swap(s[1], s[2]);
        const Vec3 cross = glm::cross(vertices[vertexOf[s[1]]] - vertices[vertexOf[s[0]]],
                                      vertices[vertexOf[s[2]]] - vertices[vertexOf[s[0]]]);
        for (std::size_t c = 0; c < 3; ++c) {
            mesh.indices[3 * f + c] = vertexOf[s[c]];
            mesh.normalIndices[3 * f + c] = groupOf[s[c]];
            if (params.uvs) mesh.uvIndices[3 * f + c] = s[c];
            faceSum[groupOf[s[c]]] += cross;
        }
    }
    mesh.normals.resize(groupSum.size());
    for (std::size_t g = 0; g < groupSum.size(); ++g) {
        Vec3 n = groupSum[g];
        if (!(glm::length(n) > 0.0)) n = faceSum[g];
        const double length = glm::length(n);
        mesh.normals[g] = length > 0.0 && std::isfinite(length) ? V3(n / length) : V3(0, 0, 1);
    }
    if (params.uvs) {
        mesh.uvs.resize(samples);
        for (std::size_t p = 0; p < P; ++p)
            for (std::size_t i = 0; i < N; ++i)
                for (std::size_t j = 0; j < M; ++j)
                    mesh.uvs[sampleOf(p, i, j)] = V2(static_cast<double>(i) / static_cast<double>(N - 1),
                                                     static_cast<double>(j) / static_cast<double>(M - 1));
    }
    return out;
}

template <class Real>
std::optional<PatchMesh<Real>> meshSurface(const NurbsSurface& surface, const PatchMeshParams& params) {
    if (!validate(surface).ok()) return std::nullopt;
    const std::vector<BezierPatch> patches = decomposeToBezierPatches(surface);
    return meshPatches<Real>(Span<const BezierPatch>(patches.data(), patches.size()), params);
}

template std::optional<PatchMesh<float>> meshPatches<float>(Span<const BezierPatch>, const PatchMeshParams&);
template std::optional<PatchMesh<double>> meshPatches<double>(Span<const BezierPatch>, const PatchMeshParams&);
template std::optional<PatchMesh<float>> meshSurface<float>(const NurbsSurface&, const PatchMeshParams&);
template std::optional<PatchMesh<double>> meshSurface<double>(const NurbsSurface&, const PatchMeshParams&);

}  // namespace swept
