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
#include <type_traits>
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

/// One patch's samples, as parameters, and its triangles, as local sample
/// numbers, counter-clockwise in (u, v) (so about S_u × S_v).
struct PatchLayout {
    std::vector<Point2> uv;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// i/(n-1), exactly 1 at the end.
double gridParameter(std::size_t i, std::size_t n) {
    return i + 1 == n ? 1.0 : static_cast<double>(i) / static_cast<double>(n - 1);
}

/// The N × M grid, sample (i, j) numbered i M + j, quad (i, j) cut into
/// (P_ij, P_i+1,j, P_i+1,j+1) and (P_ij, P_i+1,j+1, P_i,j+1).
PatchLayout gridLayout(std::size_t N, std::size_t M) {
    PatchLayout layout;
    layout.uv.reserve(N * M);
    for (std::size_t i = 0; i < N; ++i)
        for (std::size_t j = 0; j < M; ++j) layout.uv.emplace_back(gridParameter(i, N), gridParameter(j, M));
    layout.triangles.reserve(2 * (N - 1) * (M - 1));
    const auto at = [M](std::size_t i, std::size_t j) { return static_cast<std::uint32_t>(i * M + j); };
    for (std::size_t i = 0; i + 1 < N; ++i)
        for (std::size_t j = 0; j + 1 < M; ++j) {
            layout.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            layout.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return layout;
}

/// The triangle counter-clockwise in (u, v).
std::array<std::uint32_t, 3> counterClockwise(const PatchLayout& layout, std::array<std::uint32_t, 3> t) {
    const Point2 a = layout.uv[t[0]], b = layout.uv[t[1]], c = layout.uv[t[2]];
    if ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) < 0.0) std::swap(t[1], t[2]);
    return t;
}

/// Triangulates the strip between two rows of samples, each ordered by
/// coordinate `axis` (0: u, 1: v) and starting and ending on a common edge,
/// by a zipper: each step joins the row whose next sample comes first. A
/// triangle then spans no more along the rows than the larger step of the
/// two rows (a sample of one row lies between the current and the next of
/// the other), and across them the distance between the rows.
void zip(PatchLayout& layout, const std::vector<std::uint32_t>& outer, const std::vector<std::uint32_t>& inner,
         int axis) {
    std::size_t i = 0, j = 0;
    while (i + 1 < outer.size() || j + 1 < inner.size()) {
        const bool alongOuter = j + 1 == inner.size() || (i + 1 < outer.size() && layout.uv[outer[i + 1]][axis] <=
                                                                                      layout.uv[inner[j + 1]][axis]);
        const std::array<std::uint32_t, 3> t = alongOuter
                                                   ? std::array<std::uint32_t, 3>{outer[i], outer[i + 1], inner[j]}
                                                   : std::array<std::uint32_t, 3>{outer[i], inner[j], inner[j + 1]};
        layout.triangles.push_back(counterClockwise(layout, t));
        (alongOuter ? i : j) += 1;
    }
}

/// The core of the N × M grid (N, M >= 3: samples 1..N-2 × 1..M-2), and the
/// four edges with their own counts (edge[0]: v = 0, [1]: v = 1, [2]: u = 0,
/// [3]: u = 1), each joined to the core's outer row by zip. The four strips
/// meet on the diagonals from the corners to the core's corners, and with
/// the core they tile [0, 1]².
PatchLayout stitchedLayout(std::size_t N, std::size_t M, const std::array<std::size_t, 4>& edge) {
    PatchLayout layout;
    const std::size_t coreN = N - 2, coreM = M - 2;
    for (std::size_t i = 1; i + 1 < N; ++i)
        for (std::size_t j = 1; j + 1 < M; ++j) layout.uv.emplace_back(gridParameter(i, N), gridParameter(j, M));
    const auto core = [coreM](std::size_t i, std::size_t j) { return static_cast<std::uint32_t>(i * coreM + j); };
    for (std::size_t i = 0; i + 1 < coreN; ++i)
        for (std::size_t j = 0; j + 1 < coreM; ++j) {
            layout.triangles.push_back({core(i, j), core(i + 1, j), core(i + 1, j + 1)});
            layout.triangles.push_back({core(i, j), core(i + 1, j + 1), core(i, j + 1)});
        }
    std::array<std::vector<std::uint32_t>, 4> outer, inner;
    for (int side = 0; side < 4; ++side) {
        for (std::size_t k = 0; k < edge[side]; ++k) {
            outer[side].push_back(static_cast<std::uint32_t>(layout.uv.size()));
            const double t = gridParameter(k, edge[side]);
            layout.uv.push_back(side < 2 ? Point2(t, side == 0 ? 0.0 : 1.0) : Point2(side == 2 ? 0.0 : 1.0, t));
        }
        if (side < 2)
            for (std::size_t i = 0; i < coreN; ++i) inner[side].push_back(core(i, side == 0 ? 0 : coreM - 1));
        else
            for (std::size_t j = 0; j < coreM; ++j) inner[side].push_back(core(side == 2 ? 0 : coreN - 1, j));
        zip(layout, outer[side], inner[side], side < 2 ? 0 : 1);
    }
    return layout;
}

/// Disjoint sets (union by smaller root, path halving).
struct DisjointSets {
    std::vector<std::uint32_t> parent;
    explicit DisjointSets(std::size_t n) : parent(n) {
        for (std::size_t k = 0; k < n; ++k) parent[k] = static_cast<std::uint32_t>(k);
    }
    std::uint32_t find(std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void join(std::uint32_t a, std::uint32_t b) {
        a = find(a), b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
};

/// The control polygon of side `side` of a patch (0: v = 0, 1: v = 1, both
/// along u; 2: u = 0, 3: u = 1, along v), with its weights (1 when polynomial).
struct EdgePolygon {
    std::vector<Point3> points;
    std::vector<double> weights;
};
EdgePolygon edgePolygon(const BezierPatch& s, int side) {
    EdgePolygon e;
    const std::size_t rows = s.countU(), cols = s.countV();
    const std::size_t count = side < 2 ? rows : cols;
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = side < 2 ? k : (side == 2 ? 0 : rows - 1);
        const std::size_t j = side < 2 ? (side == 0 ? 0 : cols - 1) : k;
        e.points.push_back(s.points[i * cols + j]);
        e.weights.push_back(s.rational() ? s.weights[i * cols + j] : 1.0);
    }
    return e;
}

/// Whether two edge polygons are one curve with one parametrisation, in the
/// same direction or reversed: points within `distance` and weights in one
/// ratio (to 1e-9), which gives the same points at the same parameters.
bool sameEdge(const EdgePolygon& a, const EdgePolygon& b, bool reversed, double distance) {
    if (a.points.size() != b.points.size()) return false;
    const std::size_t n = a.points.size();
    const double ratio = a.weights[0] / b.weights[reversed ? n - 1 : 0];
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t l = reversed ? n - 1 - k : k;
        if (!(glm::length(a.points[k] - b.points[l]) <= distance)) return false;
        if (!(std::abs(a.weights[k] - ratio * b.weights[l]) <= 1e-9 * a.weights[k])) return false;
    }
    return true;
}

/// The sample counts of every patch's grid and edges for a tolerance (see
/// meshPatches), or nullopt.
struct ToleranceCounts {
    std::vector<std::array<std::size_t, 2>> grid;  // (N, M)
    std::vector<std::array<std::size_t, 4>> edge;  // per side
};
std::optional<ToleranceCounts> countsForTolerance(Span<const BezierPatch> patches, const PatchMeshParams& params,
                                                  double floatRounding) {
    const std::size_t P = patches.size();
    Box3 box;
    for (const BezierPatch& s : patches)
        for (const Point3& q : s.points) box.include(q);
    const double diagonal = P > 0 ? glm::length(box.extent()) : 0.0;
    if (!std::isfinite(diagonal)) return std::nullopt;
    // Samples lie in the box of the control points (the convex hull), so the
    // weld distance is at most this; welding moves a vertex by that much.
    const double weldBound = std::max(params.weldTolerance, 1e-14) * diagonal;
    const double rounding =
        P > 0 && floatRounding > 0.0 ? floatRounding * glm::length(glm::max(glm::abs(box.lo), glm::abs(box.hi))) : 0.0;
    const double tolerance = *params.tolerance - weldBound - rounding;
    if (!(tolerance > 0.0) || !std::isfinite(tolerance)) return std::nullopt;

    ToleranceCounts out;
    out.grid.resize(P);
    out.edge.resize(P);
    for (std::size_t p = 0; p < P; ++p) {
        const auto counts =
            samplesForTolerance(secondDerivativeBound(patches[p]), tolerance, params.samplesU, params.samplesV);
        if (!counts) return std::nullopt;
        out.grid[p] = {(*counts)[0], (*counts)[1]};
    }

    // Shared edges: the same control polygon (either way) on two sides,
    // found through their welded end points. A collapsed side (one point)
    // is no edge: it keeps its patch's count, its samples one vertex.
    const std::size_t sides = 4 * P;
    std::vector<EdgePolygon> polygon(sides);
    std::vector<char> collapsed(sides, 0);
    Welder ends(box, diagonal > 0.0 ? weldBound : 1.0);
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> byEnds;
    for (std::size_t e = 0; e < sides; ++e) {
        polygon[e] = edgePolygon(patches[e / 4], static_cast<int>(e % 4));
        const std::vector<Point3>& q = polygon[e].points;
        collapsed[e] =
            std::all_of(q.begin(), q.end(), [&](const Point3& x) { return glm::length(x - q[0]) <= weldBound; });
        if (collapsed[e]) continue;
        const std::uint32_t a = ends.add(q.front()), b = ends.add(q.back());
        byEnds[{std::min(a, b), std::max(a, b)}].push_back(static_cast<std::uint32_t>(e));
    }
    DisjointSets same(sides);
    for (const auto& [key, group] : byEnds)
        for (std::size_t x = 0; x < group.size(); ++x)
            for (std::size_t y = x + 1; y < group.size(); ++y)
                if (sameEdge(polygon[group[x]], polygon[group[y]], false, weldBound) ||
                    sameEdge(polygon[group[x]], polygon[group[y]], true, weldBound))
                    same.join(group[x], group[y]);
    const auto own = [&](std::size_t e) { return out.grid[e / 4][e % 4 < 2 ? 0 : 1]; };
    std::vector<std::size_t> count(sides, 0);
    for (std::size_t e = 0; e < sides; ++e)
        if (!collapsed[e])
            count[same.find(static_cast<std::uint32_t>(e))] =
                std::max(count[same.find(static_cast<std::uint32_t>(e))], own(e));
    for (std::size_t e = 0; e < sides; ++e)
        out.edge[e / 4][e % 4] = collapsed[e] ? own(e) : count[same.find(static_cast<std::uint32_t>(e))];
    return out;
}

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
    const std::size_t P = patches.size();
    if (params.samplesU < 2 || params.samplesV < 2 || std::isnan(params.weldTolerance) ||
        std::isnan(params.smoothAngle))
        return std::nullopt;
    for (const BezierPatch& s : patches)
        if (!validate(s).ok()) return std::nullopt;

    // Each patch's samples and triangles: the same grid everywhere, or with
    // a tolerance each patch's own, stitched to its edges where they differ.
    // Layouts are shared: one per grid size, one per stitched patch.
    std::vector<PatchLayout> layouts;
    std::vector<std::size_t> layoutOf(P, 0);
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> gridLayouts;
    std::vector<std::array<std::uint32_t, 2>> grid(P, {params.samplesU, params.samplesV});
    if (params.tolerance) {
        // A float mesh rounds each coordinate by at most 2^-24 of it.
        const double floatRounding = std::is_same_v<Real, float> ? 0x1p-24 : 0.0;
        const std::optional<ToleranceCounts> counts = countsForTolerance(patches, params, floatRounding);
        if (!counts) return std::nullopt;
        for (std::size_t p = 0; p < P; ++p) {
            const std::array<std::size_t, 2> nm = counts->grid[p];
            const std::array<std::size_t, 4>& edge = counts->edge[p];
            const bool plain = edge[0] == nm[0] && edge[1] == nm[0] && edge[2] == nm[1] && edge[3] == nm[1];
            if (plain) {
                grid[p] = {static_cast<std::uint32_t>(nm[0]), static_cast<std::uint32_t>(nm[1])};
                if (nm[0] * nm[1] > std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
                const auto [it, added] = gridLayouts.try_emplace({nm[0], nm[1]}, layouts.size());
                if (added) layouts.push_back(gridLayout(nm[0], nm[1]));
                layoutOf[p] = it->second;
            } else {
                const std::size_t N = std::max<std::size_t>(nm[0], 3), M = std::max<std::size_t>(nm[1], 3);
                if (N * M + edge[0] + edge[1] + edge[2] + edge[3] > std::numeric_limits<std::uint32_t>::max())
                    return std::nullopt;
                grid[p] = {static_cast<std::uint32_t>(N), static_cast<std::uint32_t>(M)};
                layoutOf[p] = layouts.size();
                layouts.push_back(stitchedLayout(N, M, edge));
            }
        }
    } else if (P > 0) {
        const std::size_t perPatch = std::size_t{params.samplesU} * params.samplesV;
        if (perPatch > std::numeric_limits<std::uint32_t>::max() / P) return std::nullopt;
        layouts.push_back(gridLayout(params.samplesU, params.samplesV));
    }
    const auto layout = [&](std::size_t p) -> const PatchLayout& { return layouts[layoutOf[p]]; };
    std::vector<std::size_t> firstSample(P + 1, 0);
    std::size_t triangleCount = 0;
    for (std::size_t p = 0; p < P; ++p) {
        firstSample[p + 1] = firstSample[p] + layout(p).uv.size();
        if (firstSample[p + 1] > std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
        triangleCount += layout(p).triangles.size();
    }
    const std::size_t samples = firstSample[P];
    std::vector<std::uint32_t> patchOf(samples);
    for (std::size_t p = 0; p < P; ++p)
        std::fill(patchOf.begin() + static_cast<std::ptrdiff_t>(firstSample[p]),
                  patchOf.begin() + static_cast<std::ptrdiff_t>(firstSample[p + 1]), static_cast<std::uint32_t>(p));

    // Sample every patch: positions and normals (limits at collapsed edges).
    std::vector<Point3> position(samples);
    std::vector<Vec3> normal(samples);
    Box3 box;
    for (std::size_t p = 0; p < P; ++p)
        for (std::size_t l = 0; l < layout(p).uv.size(); ++l) {
            const std::size_t k = firstSample[p] + l;
            const Point2 uv = layout(p).uv[l];
            position[k] = patches[p].eval(uv.x, uv.y);
            normal[k] = normalAt(patches[p], uv.x, uv.y).normal;
            if (!std::isfinite(position[k].x + position[k].y + position[k].z)) return std::nullopt;
            box.include(position[k]);
        }

    PatchMesh<Real> out;
    out.turned.assign(P, 0);
    out.component.assign(P, 0);
    out.grid = grid;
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

    // The layouts' triangles, counter-clockwise about S_u × S_v, without
    // those that welding turns into a line (at a collapsed edge).
    std::vector<Triangle> triangles;
    triangles.reserve(triangleCount);
    for (std::size_t p = 0; p < P; ++p)
        for (const std::array<std::uint32_t, 3>& local : layout(p).triangles) {
            const auto base = static_cast<std::uint32_t>(firstSample[p]);
            const std::array<std::uint32_t, 3> t = {base + local[0], base + local[1], base + local[2]};
            const std::uint32_t v0 = vertexOf[t[0]], v1 = vertexOf[t[1]], v2 = vertexOf[t[2]];
            if (v0 != v1 && v1 != v2 && v0 != v2) triangles.push_back({t, static_cast<std::uint32_t>(p)});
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
        for (std::size_t k = 0; k < samples; ++k) members.emplace_back(out.component[patchOf[k]], vertexOf[k]);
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
        const Vec3 n = out.turned[patchOf[k]] ? -normal[k] : normal[k];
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
            for (std::size_t l = 0; l < layout(p).uv.size(); ++l) mesh.uvs[firstSample[p] + l] = V2(layout(p).uv[l]);
    }
    out.trianglePatch.resize(triangles.size());
    for (std::size_t f = 0; f < triangles.size(); ++f) out.trianglePatch[f] = triangles[f].patch;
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
