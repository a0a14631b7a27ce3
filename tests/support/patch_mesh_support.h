// Helpers shared by the tests of patch-set meshes (tests/surface, tests/io).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "swept/io/bpt.h"
#include "swept/math/box.h"
#include "swept/surface/patch_mesh.h"
#include "test_support.h"

namespace swept::test {

/// The patches of DIR/teapot.bpt, or none when it cannot be read.
inline std::vector<BezierPatch> readTeapot(const std::string& dir) {
    const std::optional<std::string> text = readFile(dir + "/teapot.bpt");
    if (!text) return {};
    BptResult r = readBpt(*text, "teapot.bpt");
    return std::move(r.patches);
}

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

/// The patches meshed within `tolerance` (model units), samplesU =
/// samplesV = 2 so that the tolerance alone decides.
template <class Real>
std::optional<PatchMesh<Real>> meshWithin(const std::vector<BezierPatch>& patches, double tolerance) {
    PatchMeshParams p;
    p.samplesU = 2;
    p.samplesV = 2;
    p.tolerance = tolerance;
    return meshPatches<Real>(Span<const BezierPatch>(patches.data(), patches.size()), p);
}

/// The diagonal of the box of the patches' control points.
inline double sizeOf(const std::vector<BezierPatch>& patches) {
    Box3 box;
    for (const BezierPatch& s : patches)
        for (const Point3& p : s.points) box.include(p);
    return glm::length(box.extent());
}

/// The point of triangle (a, b, c) closest to p (Ericson, Real-Time
/// Collision Detection, §5.1.5: by the Voronoi regions of the corners and
/// edges).
inline glm::dvec3 closestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                    const glm::dvec3& c) {
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double denominator = 1.0 / (va + vb + vc);
    return a + ab * (vb * denominator) + ac * (vc * denominator);
}

/// The triangles of a mesh in the cells of a uniform grid, each in every
/// cell that its box grown by `reach` meets: the distance from a point to the
/// mesh, when at most `reach`, is that to a triangle of the point's cell.
class TriangleGrid {
public:
    template <class Real>
    TriangleGrid(const BasicMesh<Real>& mesh, double reach) : reach_(reach) {
        positions_.assign(mesh.positions.begin(), mesh.positions.end());
        indices_.assign(mesh.indices.begin(), mesh.indices.end());
        double size = 0.0;
        std::vector<Box3> boxes(indices_.size() / 3);
        for (std::size_t f = 0; f < boxes.size(); ++f) {
            for (int c = 0; c < 3; ++c) boxes[f].include(positions_[indices_[3 * f + c]]);
            const glm::dvec3 e = boxes[f].extent();
            size += std::max({e.x, e.y, e.z});
            lo_ = glm::min(lo_, boxes[f].lo);
        }
        cell_ = std::max(2.0 * reach, boxes.empty() ? 1.0 : size / static_cast<double>(boxes.size()));
        for (std::size_t f = 0; f < boxes.size(); ++f) {
            const std::array<std::int64_t, 3> a = cellOf(boxes[f].lo - reach), b = cellOf(boxes[f].hi + reach);
            for (std::int64_t x = a[0]; x <= b[0]; ++x)
                for (std::int64_t y = a[1]; y <= b[1]; ++y)
                    for (std::int64_t z = a[2]; z <= b[2]; ++z)
                        cells_[key({x, y, z})].push_back(static_cast<std::uint32_t>(f));
        }
    }
    /// The distance from p to the mesh, or infinity when more than reach.
    [[nodiscard]] double distance(const glm::dvec3& p) const {
        const auto it = cells_.find(key(cellOf(p)));
        double best = std::numeric_limits<double>::infinity();
        if (it == cells_.end()) return best;
        for (const std::uint32_t f : it->second) {
            const glm::dvec3 q = closestOnTriangle(p, positions_[indices_[3 * f]], positions_[indices_[3 * f + 1]],
                                                   positions_[indices_[3 * f + 2]]);
            best = std::min(best, glm::length(q - p));
        }
        return best <= reach_ ? best : std::numeric_limits<double>::infinity();
    }

private:
    [[nodiscard]] std::array<std::int64_t, 3> cellOf(const glm::dvec3& p) const {
        const glm::dvec3 q = glm::floor((p - lo_) / cell_);
        return {static_cast<std::int64_t>(q.x), static_cast<std::int64_t>(q.y), static_cast<std::int64_t>(q.z)};
    }
    [[nodiscard]] static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
        return (static_cast<std::uint64_t>(c[0] + (1 << 20)) << 42) ^
               (static_cast<std::uint64_t>(c[1] + (1 << 20)) << 21) ^ static_cast<std::uint64_t>(c[2] + (1 << 20));
    }
    double reach_, cell_ = 1.0;
    glm::dvec3 lo_{std::numeric_limits<double>::infinity()};
    std::vector<glm::dvec3> positions_;
    std::vector<std::uint32_t> indices_;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

/// The largest distance from points of the patches to the mesh: an n × n
/// grid on each patch (edges included) and `random` random points each;
/// infinity if one is farther than reach.
template <class Real>
double surfaceToMesh(const std::vector<BezierPatch>& patches, const BasicMesh<Real>& mesh, double reach, int n = 40,
                     int random = 200) {
    const TriangleGrid grid(mesh, reach);
    Rng rng(9090);
    double worst = 0.0;
    for (const BezierPatch& s : patches) {
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) worst = std::max(worst, grid.distance(s.eval(i / (n - 1.0), j / (n - 1.0))));
        for (int k = 0; k < random; ++k)
            worst = std::max(worst, grid.distance(s.eval(rng.uniform(0, 1), rng.uniform(0, 1))));
    }
    return worst;
}

/// The distance from x to the patch near (u, v): Gauss-Newton steps on
/// |S(u, v) - x|² (damped, clamped to [0, 1]², halved until they improve),
/// the smallest distance met. An upper bound on the distance to the patch,
/// and its local minimum when started near it.
inline double distanceToPatch(const BezierPatch& s, const glm::dvec3& x, glm::dvec2 uv) {
    double best = glm::length(s.eval(uv.x, uv.y) - x);
    for (int iteration = 0; iteration < 12 && best > 0.0; ++iteration) {
        const SurfacePartials d = partialDerivatives(s, uv.x, uv.y, 1);
        const glm::dvec3 r = d(0, 0) - x, su = d(1, 0), sv = d(0, 1);
        const double a = glm::dot(su, su), b = glm::dot(su, sv), c = glm::dot(sv, sv);
        const double lambda = 1e-12 * (a + c) + 1e-300;
        const double det = (a + lambda) * (c + lambda) - b * b;
        if (!(det > 0.0)) break;
        const double gu = -glm::dot(su, r), gv = -glm::dot(sv, r);
        glm::dvec2 step((gu * (c + lambda) - gv * b) / det, (gv * (a + lambda) - gu * b) / det);
        bool improved = false;
        for (int halving = 0; halving < 8 && !improved; ++halving, step *= 0.5) {
            const glm::dvec2 next = glm::clamp(uv + step, glm::dvec2(0.0), glm::dvec2(1.0));
            const double distance = glm::length(s.eval(next.x, next.y) - x);
            if (distance < best) best = distance, uv = next, improved = true;
        }
        if (!improved || glm::length(step) < 1e-15) break;
    }
    return best;
}

/// The largest distance from points of the mesh (its triangles' corners,
/// edge midpoints and centroids) to the patch each triangle samples
/// (trianglePatch), by distanceToPatch from the same combination of the
/// corners' (u, v). The mesh must have uvs.
template <class Real>
double meshToSurface(const std::vector<BezierPatch>& patches, const PatchMesh<Real>& result) {
    const BasicMesh<Real>& mesh = result.mesh;
    constexpr std::array<std::array<double, 3>, 7> kPoints = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5, 0.5, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5}, {1.0 / 3, 1.0 / 3, 1.0 / 3}}};
    double worst = 0.0;
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        const BezierPatch& s = patches[result.trianglePatch[f]];
        for (const std::array<double, 3>& w : kPoints) {
            glm::dvec3 x(0.0);
            glm::dvec2 uv(0.0);
            for (std::size_t c = 0; c < 3; ++c) {
                x += w[c] * glm::dvec3(mesh.positions[mesh.indices[3 * f + c]]);
                uv += w[c] * glm::dvec2(mesh.uvs[mesh.uvIndex(3 * f + c)]);
            }
            worst = std::max(worst, distanceToPatch(s, x, uv));
        }
    }
    return worst;
}

/// The smallest N whose uniform N × N grid on every patch brings the surface
/// within `target` of its mesh (surfaceToMesh), searched from `guess`: by
/// steps of a quarter up or down to a bracket, then by bisection (the error
/// falls with N).
inline std::uint32_t uniformReaching(const std::vector<BezierPatch>& patches, double target, std::uint32_t guess) {
    const auto reaches = [&](std::uint32_t n) {
        const auto mesh = meshOfPatches<double>(patches, n, n);
        return mesh && surfaceToMesh(patches, mesh->mesh, target) <= target;
    };
    std::uint32_t lo = 0, hi = 0;  // lo fails (or is below 2), hi reaches
    guess = std::max<std::uint32_t>(guess, 2);
    if (reaches(guess)) {
        hi = guess;
        for (lo = std::max<std::uint32_t>(hi * 3 / 4, 1); lo >= 2 && reaches(lo);
             lo = std::max<std::uint32_t>(lo * 3 / 4, 1))
            hi = lo;
    } else {
        lo = guess;
        for (hi = lo + std::max<std::uint32_t>(lo / 4, 1); !reaches(hi); hi += std::max<std::uint32_t>(hi / 4, 1))
            lo = hi;
    }
    while (hi - lo > 1) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        (reaches(mid) ? hi : lo) = mid;
    }
    return hi;
}

/// The largest of the grid counts that meshPatches chose.
template <class Real>
std::uint32_t largestGrid(const PatchMesh<Real>& result) {
    std::uint32_t n = 2;
    for (const auto& g : result.grid) n = std::max({n, g[0], g[1]});
    return n;
}

}  // namespace swept::test
