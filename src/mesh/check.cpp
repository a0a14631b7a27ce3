#include "swept/mesh/check.h"

#include <glm/glm.hpp>

#include "swept/math/parallel.h"
#include "swept/math/saturating.h"
#include "swept/math/vec.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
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

// The edges are counted in buckets, one per vertex: each corner's edge goes
// to the bucket of its lower vertex as (higher vertex, direction). A bucket
// holds a handful of entries, so sorting each is cheap, and the buckets are
// filled a range of vertices at a time, so that the table never holds more
// than `budget` bytes (beyond one count per vertex) however large the mesh
// (two keys of 8 bytes a corner before, as large as the mesh itself).
//
// Each pass reads only the blocks of triangles that touch its vertices: a
// builder's triangles run through the vertices in order, so the passes
// together read the indices about once. Within a pass every thread fills
// and sorts the buckets of its own range of vertices, with no other
// thread's writes among them, and the counts are sums of whole numbers: the
// same whatever the number of threads.
constexpr std::size_t kTrianglesPerBlock = 4096;

/// The edges' counts of one range of buckets.
struct EdgeTally {
    std::size_t boundary = 0, nonManifold = 0, misoriented = 0;
};

template <class Entry, class Count>
void countEdges(const std::uint32_t* indices, std::size_t corners, std::size_t vertices, std::size_t budget,
                MeshCheck& c) {
    const std::size_t triangles = corners / 3;
    const std::size_t blocks = (triangles + kTrianglesPerBlock - 1) / kTrianglesPerBlock;
    // The least and greatest vertex of each block of triangles.
    std::vector<std::uint32_t> least(blocks), greatest(blocks);
    parallelFor(blocks, 16, [&](std::size_t begin, std::size_t end) {
        for (std::size_t b = begin; b < end; ++b) {
            const std::uint32_t* i = indices + 3 * b * kTrianglesPerBlock;
            const std::uint32_t* last = indices + 3 * std::min(triangles, (b + 1) * kTrianglesPerBlock);
            const auto range = std::minmax_element(i, last);
            least[b] = *range.first;
            greatest[b] = *range.second;
        }
    });
    // body(low, high, from > to) for every corner's edge (from, to) whose
    // lower vertex is in [a, b).
    auto forEachEdgeIn = [&](std::size_t a, std::size_t b, auto&& body) {
        for (std::size_t k = 0; k < blocks; ++k) {
            if (greatest[k] < a || least[k] >= b) continue;
            const std::size_t last = 3 * std::min(triangles, (k + 1) * kTrianglesPerBlock);
            for (std::size_t i = 3 * k * kTrianglesPerBlock; i < last; i += 3) {
                const std::uint32_t t[3] = {indices[i], indices[i + 1], indices[i + 2]};
                for (int e = 0; e < 3; ++e) {
                    const std::uint32_t from = t[e], to = t[e == 2 ? 0 : e + 1];
                    const std::uint32_t low = std::min(from, to);
                    if (low >= a && low < b) body(low, std::max(from, to), from > to);
                }
            }
        }
    };
    constexpr std::size_t kGrain = std::size_t(1) << 15;  // vertices a thread takes at least
    // How many edges each vertex's bucket gets.
    std::vector<Count, UninitializedAllocator<Count>> counts(vertices);
    parallelFor(vertices, kGrain, [&](std::size_t a, std::size_t b) {
        std::fill(counts.begin() + std::ptrdiff_t(a), counts.begin() + std::ptrdiff_t(b), Count(0));
        forEachEdgeIn(a, b, [&](std::uint32_t low, std::uint32_t, bool) { ++counts[low]; });
    });
    // The passes: as many buckets as fit the budget, one at least, with
    // counts[v] turned into the start of v's bucket in its pass.
    const std::size_t perPass = std::max<std::size_t>(budget / sizeof(Entry), 1);
    std::vector<std::pair<std::size_t, std::size_t>> passes;
    std::size_t largest = 0;
    for (std::size_t a = 0; a < vertices;) {
        std::size_t b = a, total = 0;
        while (b < vertices && (b == a || total + counts[b] <= perPass)) {
            const Count n = counts[b];
            counts[b] = static_cast<Count>(total);
            total += n;
            ++b;
        }
        passes.emplace_back(a, b);
        largest = std::max(largest, total);
        a = b;
    }
    std::vector<Entry, UninitializedAllocator<Entry>> entries(largest);
    std::vector<EdgeTally> tallies(rangeCount(vertices, kGrain));
    for (const std::pair<std::size_t, std::size_t>& pass : passes) {
        const std::size_t a = pass.first, b = pass.second;  // named, for the lambda to capture (C++17)
        const unsigned ranges = std::min(rangeCount(b - a, kGrain), static_cast<unsigned>(tallies.size()));
        parallelForRanges(b - a, ranges, [&](unsigned r, std::size_t begin, std::size_t end) {
            const std::size_t first = a + begin, last = a + end;
            const Count start = counts[first];
            forEachEdgeIn(first, last, [&](std::uint32_t low, std::uint32_t high, bool backwards) {
                entries[counts[low]++] = static_cast<Entry>(Entry(high) << 1 | (backwards ? 1 : 0));
            });
            // counts[v] is now the end of v's bucket, and its start the end of the one before.
            EdgeTally& tally = tallies[r];
            for (std::size_t v = first; v < last; ++v) {
                Entry* entry = entries.data() + (v == first ? start : counts[v - 1]);
                Entry* const stop = entries.data() + counts[v];
                std::sort(entry, stop);
                while (entry != stop) {
                    const Entry high = *entry >> 1;
                    std::size_t uses[2] = {0, 0};
                    for (; entry != stop && (*entry >> 1) == high; ++entry) ++uses[*entry & 1];
                    // A directed edge used twice: two triangles run the same way along it.
                    tally.misoriented += (uses[0] >= 2 ? 1 : 0) + (uses[1] >= 2 ? 1 : 0);
                    if (high == v) continue;  // a loop (a repeated vertex) is no edge between triangles
                    const std::size_t all = uses[0] + uses[1];
                    if (all == 1)
                        ++tally.boundary;
                    else if (all > 2)
                        ++tally.nonManifold;
                }
            }
        });
    }
    for (const EdgeTally& t : tallies) {
        c.boundaryEdges += t.boundary;
        c.nonManifoldEdges += t.nonManifold;
        c.misorientedEdges += t.misoriented;
    }
}

/// What one block of triangles adds to the totals.
struct TriangleSums {
    double area = 0.0, signedVolume = 0.0;
    std::size_t degenerate = 0, slivers = 0, invertedFaces = 0;
};

template <class Real>
TriangleSums triangleSums(const BasicMesh<Real>& mesh, std::size_t begin, std::size_t end) {
    TriangleSums s;
    for (std::size_t f = begin; f < end; ++f) {
        const std::uint32_t i0 = mesh.indices[3 * f], i1 = mesh.indices[3 * f + 1], i2 = mesh.indices[3 * f + 2];
        const glm::dvec3 a(mesh.positions[i0]), b(mesh.positions[i1]), d(mesh.positions[i2]);
        const glm::dvec3 cr = glm::cross(b - a, d - a);
        const double twiceArea = glm::length(cr);
        s.area += 0.5 * twiceArea;
        s.signedVolume += glm::dot(a, glm::cross(b, d)) / 6.0;
        // Degenerate: a repeated vertex, or an area that vanishes against the
        // triangle's own size (|e1 x e2| <= 1e-12 longest edge^2: collinear
        // or coincident corners, not merely small).
        const double longest2 = std::max({lengthSquared(b - a), lengthSquared(d - b), lengthSquared(a - d)});
        if (i0 == i1 || i1 == i2 || i0 == i2 || !(twiceArea > 1e-12 * longest2)) {
            ++s.degenerate;
            continue;
        }
        const double reach = std::max({maxAbs(a), maxAbs(b), maxAbs(d)});
        if (twiceArea <= 0x1p-22 * reach * std::sqrt(longest2)) ++s.slivers;
        if (detail::facesAwayFromNormals(mesh, f, cr)) ++s.invertedFaces;
    }
    return s;
}

}  // namespace

std::size_t detail::edgeTableBudget(std::size_t corners) noexcept {
    return std::max<std::size_t>(std::size_t(16) << 20, corners);
}

detail::EdgeTableWidths detail::edgeTableWidths(double vertices, double corners, bool wide) noexcept {
    EdgeTableWidths w;
    if (wide || vertices > 2147483648.0) w.entry = 8;  // (vertex << 1 | direction) no longer fits 32 bits
    if (w.entry == 8 || corners > 4294967295.0) w.count = 8;
    return w;
}

double detail::checkScratchBytes(double vertices, double corners) noexcept {
    const EdgeTableWidths w = edgeTableWidths(vertices, corners, false);
    const double pass = double(edgeTableBudget(saturatingCount(corners))) + w.entry * 65536.0;
    return w.count * vertices + std::min(w.entry * corners, pass);
}

template <class Real>
MeshCheck detail::checkMesh(const BasicMesh<Real>& mesh, std::size_t edgeBudget, bool wide) {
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
    // Normal indices cover whole triangles, the last ones; the corners
    // before them take their position's normal.
    if (mesh.normalIndices.size() > mesh.indices.size() || mesh.normalIndices.size() % 3 != 0) ++c.badIndices;
    for (std::uint32_t i : mesh.normalIndices) c.badIndices += i < mesh.normals.size() ? 0 : 1;
    if (mesh.normalIndices.empty() && mesh.normals.size() != nv) ++c.badIndices;
    if (c.badIndices == 0 && !mesh.normalIndices.empty())
        for (std::size_t k = 0; k < mesh.normalIndexStart(); ++k)
            c.badIndices += mesh.indices[k] < mesh.normals.size() ? 0 : 1;
    if (c.badIndices > 0) return c;

    // The sums over triangles in blocks of a fixed size, added in order: the
    // same numbers to the last bit whatever the number of threads.
    constexpr std::size_t kBlock = std::size_t(1) << 15;
    std::vector<TriangleSums> blocks((c.triangles + kBlock - 1) / kBlock);
    parallelFor(blocks.size(), 4, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k)
            blocks[k] = triangleSums(mesh, k * kBlock, std::min(c.triangles, (k + 1) * kBlock));
    });
    for (const TriangleSums& s : blocks) {
        c.area += s.area;
        c.signedVolume += s.signedVolume;
        c.degenerate += s.degenerate;
        c.slivers += s.slivers;
        c.invertedFaces += s.invertedFaces;
    }

    const std::size_t corners = 3 * c.triangles;
    const EdgeTableWidths widths = edgeTableWidths(double(nv), double(corners), wide);
    if (widths.count == 4)
        countEdges<std::uint32_t, std::uint32_t>(mesh.indices.data(), corners, nv, edgeBudget, c);
    else if (widths.entry == 4)
        countEdges<std::uint32_t, std::uint64_t>(mesh.indices.data(), corners, nv, edgeBudget, c);
    else
        countEdges<std::uint64_t, std::uint64_t>(mesh.indices.data(), corners, nv, edgeBudget, c);
    return c;
}

template <class Real>
MeshCheck checkMesh(const BasicMesh<Real>& mesh) {
    return detail::checkMesh(mesh, detail::edgeTableBudget(mesh.indices.size()), false);
}

template MeshCheck detail::checkMesh<float>(const BasicMesh<float>&, std::size_t, bool);
template MeshCheck detail::checkMesh<double>(const BasicMesh<double>&, std::size_t, bool);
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
