#include "swept/surface/patch_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <tuple>
#include <type_traits>
#include <utility>

#include "surface_grid_points.h"
#include "swept/math/box.h"
#include "swept/math/parallel.h"
#include "swept/mesh/check.h"

namespace swept {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// Welds points within `distance` of each other: each point asked for
/// becomes the lowest-numbered vertex within reach, or none (and the caller
/// adds it as a new vertex). A spatial hash of cells of kCellsPerDistance
/// times the distance: each vertex is entered in every cell that the cube
/// of twice the distance about it meets (nearly always one), so a point
/// looks in its own cell only, and every vertex within reach is there
/// (the margin covers the rounding of the cell coordinates).
class Welder {
public:
    Welder() = default;
    /// `expected`: about how many vertices will be added (sizes the table once).
    Welder(const Box3& box, double distance, std::size_t expected) { reset(box, distance, expected); }

    /// Empties the welder for a new set of points (keeping its arrays).
    void reset(const Box3& box, double distance, std::size_t expected) {
        lo_ = box.lo;
        distance_ = distance;
        inverseCell_ = 1.0 / (distance * kCellsPerDistance);
        if (!std::isfinite(inverseCell_)) inverseCell_ = 0.0;  // one cell for all
        std::size_t capacity = 16;
        while (capacity < 2 * expected + 2) capacity *= 2;
        slots_.assign(capacity, Slot{});
        mask_ = capacity - 1;
        used_ = 0;
        points_.clear();
        ids_.clear();
        nodes_.clear();
        points_.reserve(expected);
        ids_.reserve(expected);
        nodes_.reserve(expected + expected / 4);
    }

    /// The first added of the vertices within reach of p (its number in
    /// this welder, 0, 1, ... in the order of add; id gives its own), or kNone.
    [[nodiscard]] std::uint32_t find(const Point3& p) const noexcept {
        const Cell c = cellOf(p);
        std::uint32_t best = kNone;
        for (std::size_t s = slotOf(c); slots_[s].head != kNone; s = (s + 1) & mask_) {
            if (!(slots_[s].cell == c)) continue;
            for (std::uint32_t n = slots_[s].head; n != kNone; n = nodes_[n].next) {
                const std::uint32_t v = nodes_[n].vertex;
                if (v < best && glm::length(points_[v] - p) <= distance_) best = v;
            }
            break;
        }
        return best;
    }
    /// Adds p as the vertex numbered `id` (ids must increase from one call to the next).
    void add(const Point3& p, std::uint32_t id) {
        const auto v = static_cast<std::uint32_t>(points_.size());
        points_.push_back(p);
        ids_.push_back(id);
        const double margin = 2.0 * distance_;
        const Cell a = cellOf(p - Vec3(margin)), b = cellOf(p + Vec3(margin));
        for (std::int64_t x = a.x; x <= b.x; ++x)
            for (std::int64_t y = a.y; y <= b.y; ++y)
                for (std::int64_t z = a.z; z <= b.z; ++z) enter({x, y, z}, v);
    }
    /// find, or else add (with its number in this welder as its id).
    std::uint32_t weld(const Point3& p) {
        const std::uint32_t v = find(p);
        if (v != kNone) return v;
        add(p, static_cast<std::uint32_t>(ids_.size()));
        return ids_.back();
    }
    [[nodiscard]] std::size_t size() const noexcept { return points_.size(); }
    [[nodiscard]] std::uint32_t id(std::size_t v) const noexcept { return ids_[v]; }
    [[nodiscard]] const Point3& point(std::size_t v) const noexcept { return points_[v]; }

private:
    static constexpr double kCellsPerDistance = 64.0;
    struct Cell {
        std::int64_t x = 0, y = 0, z = 0;
        bool operator==(const Cell& o) const noexcept { return x == o.x && y == o.y && z == o.z; }
    };
    struct Slot {
        Cell cell;
        std::uint32_t head = kNone;
    };
    struct Node {
        std::uint32_t vertex, next;
    };

    [[nodiscard]] Cell cellOf(const Point3& p) const noexcept {
        const Point3 q = (p - lo_) * inverseCell_;
        return {static_cast<std::int64_t>(std::floor(q.x)), static_cast<std::int64_t>(std::floor(q.y)),
                static_cast<std::int64_t>(std::floor(q.z))};
    }
    [[nodiscard]] std::size_t slotOf(const Cell& c) const noexcept {
        // Three large odd multipliers (as in Teschner et al. 2003's spatial
        // hash), mixed by xor, then spread by a multiplicative hash.
        const std::uint64_t h = (static_cast<std::uint64_t>(c.x) * 73856093u) ^
                                (static_cast<std::uint64_t>(c.y) * 19349663u) ^
                                (static_cast<std::uint64_t>(c.z) * 83492791u);
        return static_cast<std::size_t>((h * 0x9E3779B97F4A7C15ull) >> 20) & mask_;
    }
    void enter(const Cell& c, std::uint32_t v) {
        if (2 * (used_ + 1) > slots_.size()) grow();
        std::size_t s = slotOf(c);
        while (slots_[s].head != kNone && !(slots_[s].cell == c)) s = (s + 1) & mask_;
        if (slots_[s].head == kNone) {
            slots_[s].cell = c;
            ++used_;
        }
        // Appended at the front: the list runs from the newest vertex.
        nodes_.push_back({v, slots_[s].head});
        slots_[s].head = static_cast<std::uint32_t>(nodes_.size() - 1);
    }
    void grow() {
        std::vector<Slot> old = std::move(slots_);
        slots_.assign(2 * old.size(), Slot{});
        mask_ = slots_.size() - 1;
        for (const Slot& o : old) {
            if (o.head == kNone) continue;
            std::size_t s = slotOf(o.cell);
            while (slots_[s].head != kNone) s = (s + 1) & mask_;
            slots_[s] = o;
        }
    }

    Point3 lo_{0.0};
    double distance_ = 0.0, inverseCell_ = 0.0;
    std::vector<Point3> points_;
    std::vector<std::uint32_t> ids_;
    std::vector<Slot> slots_;
    std::vector<Node> nodes_;
    std::size_t mask_ = 0, used_ = 0;
};

/// One use of a welded edge by a triangle of a patch.
struct EdgeUse {
    std::uint32_t lo = 0, hi = 0;  ///< the vertices, lo < hi
    std::uint32_t patch = 0;
    bool forward = false;  ///< the triangle runs lo -> hi
};

/// i/(n-1), exactly 1 at the end.
double gridParameter(std::size_t i, std::size_t n) {
    return i + 1 == n ? 1.0 : static_cast<double>(i) / static_cast<double>(n - 1);
}

/// One patch's samples, as parameters, and its triangles, as local sample
/// numbers, counter-clockwise in (u, v) (so about S_u × S_v).
struct PatchLayout {
    /// For gridLayout, its N × M, and uv and triangles are left empty: its
    /// samples are the grid, (i/(N-1), j/(M-1)) row by row, its triangles
    /// those of the quads in order. 0 × 0 for other layouts.
    std::size_t gridN = 0, gridM = 0;
    /// For stitchedLayout, its core's coreN × coreM = (N - 2) × (M - 2) of the
    /// N × M it was made for, and its edges' counts (v = 0, v = 1, u = 0,
    /// u = 1): the first samples and triangles are the core's, laid out as
    /// gridLayout's, and not in uv and triangles, which hold the edges'
    /// samples (in that order) and the triangles after the core's.
    std::size_t coreN = 0, coreM = 0;
    std::array<std::size_t, 4> edges{};
    std::vector<Point2> uv;
    std::vector<std::array<std::uint32_t, 3>> triangles;

    [[nodiscard]] std::size_t coreSamples() const noexcept { return coreN * coreM; }
    [[nodiscard]] std::size_t coreTriangles() const noexcept {
        return coreN > 0 && coreM > 0 ? 2 * (coreN - 1) * (coreM - 1) : 0;
    }
    [[nodiscard]] std::size_t sampleCount() const noexcept {
        return gridN > 0 ? gridN * gridM : coreSamples() + uv.size();
    }
    [[nodiscard]] std::size_t triangleCount() const noexcept {
        return gridN > 0 ? 2 * (gridN - 1) * (gridM - 1) : coreTriangles() + triangles.size();
    }
    /// The rows and columns of the part laid out as a grid: the whole grid,
    /// or a stitched layout's core.
    [[nodiscard]] std::array<std::size_t, 2> gridPart() const noexcept {
        return gridN > 0 ? std::array<std::size_t, 2>{gridN, gridM} : std::array<std::size_t, 2>{coreN, coreM};
    }
    /// The parameters of sample k.
    [[nodiscard]] Point2 uvOf(std::size_t k) const {
        if (k >= coreSamples()) return uv[k - coreSamples()];
        return {gridParameter(k / coreM + 1, coreN + 2), gridParameter(k % coreM + 1, coreM + 2)};
    }
};

/// t = gridParameter(i, n) for i = 0 .. n-1 (t kept when it already has n).
void gridParameters(std::vector<double>& t, std::size_t n) {
    if (t.size() == n) return;
    t.resize(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = gridParameter(i, n);
}

/// The N × M grid, sample (i, j) numbered i M + j, quad (i, j) cut into
/// (P_ij, P_i+1,j, P_i+1,j+1) and (P_ij, P_i+1,j+1, P_i,j+1).
PatchLayout gridLayout(std::size_t N, std::size_t M) {
    PatchLayout layout;
    layout.gridN = N;
    layout.gridM = M;
    return layout;
}

/// The triangle counter-clockwise in (u, v).
std::array<std::uint32_t, 3> counterClockwise(const PatchLayout& layout, std::array<std::uint32_t, 3> t) {
    const Point2 a = layout.uvOf(t[0]), b = layout.uvOf(t[1]), c = layout.uvOf(t[2]);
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
        const bool alongOuter = j + 1 == inner.size() || (i + 1 < outer.size() && layout.uvOf(outer[i + 1])[axis] <=
                                                                                      layout.uvOf(inner[j + 1])[axis]);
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
    layout.coreN = coreN;
    layout.coreM = coreM;
    layout.edges = edge;
    const auto core = [coreM](std::size_t i, std::size_t j) { return static_cast<std::uint32_t>(i * coreM + j); };
    std::array<std::vector<std::uint32_t>, 4> outer, inner;
    for (int side = 0; side < 4; ++side) {
        for (std::size_t k = 0; k < edge[side]; ++k) {
            outer[side].push_back(static_cast<std::uint32_t>(layout.coreSamples() + layout.uv.size()));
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
/// meshPatches), or nullopt. `least`: per patch the fewest samples each way
/// (empty: params' for all); `bound`: the patches' bounds, computed here
/// when it does not hold one a patch.
struct ToleranceCounts {
    std::vector<std::array<std::size_t, 2>> grid;  // (N, M)
    std::vector<std::array<std::size_t, 4>> edge;  // per side
};
std::optional<ToleranceCounts> countsForTolerance(Span<const BezierPatch> patches, const PatchMeshParams& params,
                                                  double floatRounding,
                                                  const std::vector<std::array<std::uint32_t, 2>>& least,
                                                  std::vector<SecondDerivativeBound>& bound) {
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
    // The bounds on every thread (each patch's its own), then the counts.
    if (bound.size() != P) {
        bound.resize(P);
        parallelFor(P, 4, [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p) bound[p] = secondDerivativeBound(patches[p]);
        });
    }
    for (std::size_t p = 0; p < P; ++p) {
        const std::uint32_t minU = least.empty() ? params.samplesU : std::max(params.samplesU, least[p][0]);
        const std::uint32_t minV = least.empty() ? params.samplesV : std::max(params.samplesV, least[p][1]);
        const auto counts = samplesForTolerance(bound[p], tolerance, minU, minV);
        if (!counts) return std::nullopt;
        out.grid[p] = {(*counts)[0], (*counts)[1]};
    }

    // Shared edges: the same control polygon (either way) on two sides,
    // found through their welded end points. A collapsed side (one point)
    // is no edge: it keeps its patch's count, its samples one vertex.
    const std::size_t sides = 4 * P;
    std::vector<EdgePolygon> polygon(sides);
    std::vector<char> collapsed(sides, 0);
    Welder ends(box, diagonal > 0.0 ? weldBound : 1.0, 2 * sides);
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> byEnds;
    for (std::size_t e = 0; e < sides; ++e) {
        polygon[e] = edgePolygon(patches[e / 4], static_cast<int>(e % 4));
        const std::vector<Point3>& q = polygon[e].points;
        collapsed[e] =
            std::all_of(q.begin(), q.end(), [&](const Point3& x) { return glm::length(x - q[0]) <= weldBound; });
        if (collapsed[e]) continue;
        const std::uint32_t a = ends.weld(q.front()), b = ends.weld(q.back());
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

/// Samples a side of the blocks (tiles) that decide which samples inside a
/// patch go through the welder.
constexpr std::size_t kTile = 8;

/// The first look at a patch's samples: the box of all of them, and the
/// smallest squared distance between two samples next to each other along
/// u or v of which one at least is inside (off the patch's sides: a grid's
/// rows and columns 1 .. N-2, 1 .. M-2).
struct PatchLook {
    Box3 all;
    double closest = std::numeric_limits<double>::infinity();
};

/// A block of kTile × kTile samples of a grid (fewer at its far ends): the
/// box of all its samples, and of those inside the patch (empty if none).
struct Tile {
    Box3 all, inside;
    Point3 insideSum{0.0};  ///< the sum of its samples inside the patch
    std::size_t insideCount = 0;
    std::uint32_t patch = 0;
};

double distance2(const Point3& a, const Point3& b) {
    const Vec3 d = a - b;
    return glm::dot(d, d);
}

/// The look at patch p's N × M grid of samples, its tiles appended to
/// `tiles` (by rows of tiles); false if a sample is not finite.
bool lookAtGrid(const Point3* pos, std::size_t N, std::size_t M, std::uint32_t p, PatchLook& look,
                std::vector<Tile>& tiles) {
    const std::size_t rowsOfTiles = (N + kTile - 1) / kTile, columnsOfTiles = (M + kTile - 1) / kTile;
    const std::size_t firstTile = tiles.size();
    for (std::size_t ti = 0; ti < rowsOfTiles; ++ti)
        for (std::size_t tj = 0; tj < columnsOfTiles; ++tj) tiles.push_back({Box3{}, Box3{}, Point3(0.0), 0, p});
    const bool hasInside = N >= 3 && M >= 3;
    double closest = std::numeric_limits<double>::infinity();
    double notFinite = 0.0;  // stays 0 while every x + y + z is finite
    for (std::size_t i = 0; i < N; ++i) {
        const Point3* row = pos + i * M;
        Tile* tileRow = tiles.data() + firstTile + (i / kTile) * columnsOfTiles;
        const bool insideRow = i > 0 && i + 1 < N;
        for (std::size_t j0 = 0; j0 < M; j0 += kTile) {
            const std::size_t j1 = std::min(M, j0 + kTile);
            Point3 lo = row[j0], hi = row[j0];
            for (std::size_t j = j0; j < j1; ++j) {
                const double sum = row[j].x + row[j].y + row[j].z;
                notFinite += sum - sum;
                lo = glm::min(lo, row[j]);
                hi = glm::max(hi, row[j]);
            }
            Tile& tile = tileRow[j0 / kTile];
            tile.all.include(lo);
            tile.all.include(hi);
            if (insideRow && hasInside) {
                const std::size_t k0 = std::max<std::size_t>(j0, 1), k1 = std::min(j1, M - 1);
                if (k0 < k1) {
                    Point3 a = row[k0], b = row[k0], sum(0.0);
                    for (std::size_t j = k0; j < k1; ++j) {
                        a = glm::min(a, row[j]);
                        b = glm::max(b, row[j]);
                        sum += row[j];
                    }
                    tile.inside.include(a);
                    tile.inside.include(b);
                    tile.insideSum += sum;
                    tile.insideCount += k1 - k0;
                }
            }
        }
        if (!(notFinite == 0.0)) return false;
        if (!hasInside || i + 1 == N) continue;
        const Point3* next = row + M;
        if (i >= 1)
            for (std::size_t j = 0; j + 1 < M; ++j) closest = std::min(closest, distance2(row[j], row[j + 1]));
        for (std::size_t j = 1; j + 1 < M; ++j) closest = std::min(closest, distance2(row[j], next[j]));
    }
    for (std::size_t t = firstTile; t < tiles.size(); ++t) look.all.merge(tiles[t].all);
    look.closest = closest;
    return true;
}

bool overlap(const Box3& a, const Box3& b) {
    return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
           b.lo.z <= a.hi.z;
}

/// Which tiles' inside samples go through the welder (see meshPatches,
/// welding): those whose inside box, grown by the reach, meets the box of a
/// tile of another patch. (Twice the reach, for the rounding of these
/// tests: welding more samples than needed changes nothing.) First the
/// patches whose boxes meet, by a sweep along x; then their tiles.
/// `order` is a working array.
void tilesToWeld(const std::vector<Tile>& tiles, const std::vector<std::size_t>& firstTile,
                 const std::vector<PatchLook>& look, double reach, std::vector<std::uint8_t>& weld,
                 std::vector<std::uint32_t>& order) {
    const std::size_t P = look.size();
    weld.assign(tiles.size(), 0);
    const double margin = 2.0 * reach;
    const auto grown = [margin](Box3 b) {
        b.lo -= Vec3(margin);
        b.hi += Vec3(margin);
        return b;
    };
    order.resize(P);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return look[a].all.lo.x < look[b].all.lo.x; });
    double widest = 0.0;
    for (std::size_t q = 0; q < P; ++q) widest = std::max(widest, look[q].all.hi.x - look[q].all.lo.x);
    for (std::size_t p = 0; p < P; ++p) {
        Box3 inside;
        for (std::size_t t = firstTile[p]; t < firstTile[p + 1]; ++t) inside.merge(tiles[t].inside);
        if (inside.empty()) continue;
        const Box3 a = grown(inside);
        // The patches q by the low x of their boxes: from a.lo.x - widest on.
        std::size_t lo = 0, hi = P;
        while (lo < hi) {
            const std::size_t mid = (lo + hi) / 2;
            if (look[order[mid]].all.lo.x < a.lo.x - widest)
                lo = mid + 1;
            else
                hi = mid;
        }
        for (std::size_t k = lo; k < P && look[order[k]].all.lo.x <= a.hi.x; ++k) {
            const std::uint32_t q = order[k];
            if (q == p || !overlap(a, look[q].all)) continue;
            for (std::size_t t = firstTile[p]; t < firstTile[p + 1]; ++t) {
                if (weld[t] || tiles[t].inside.empty()) continue;
                const Box3 x = grown(tiles[t].inside);
                if (!overlap(x, look[q].all)) continue;
                for (std::size_t u = firstTile[q]; u < firstTile[q + 1] && !weld[t]; ++u)
                    if (overlap(x, tiles[u].all)) weld[t] = 1;
            }
        }
    }
}

/// The uses of one edge, in the hash of meshPatches: the edge (lo << 32 |
/// hi), how many uses, and the first two.
struct EdgeUses {
    std::uint64_t key = 0;
    std::uint32_t count = 0;
    std::array<std::uint32_t, 2> use{};
};

/// A sample that went through the welder: its number, its welded vertex
/// (the welder's own number) and its patch.
struct HashedSample {
    std::uint32_t sample, local, patch;
};

/// A group of normals at a welded vertex: its first normal, their sum, the
/// next group at the vertex, and its number among the mesh's normals.
struct WeldedGroup {
    Vec3 first, sum;
    std::uint32_t next, group;
};

/// Adds normal n of a sample to the groups of its vertex (the list from
/// `head`): the first group whose first normal is within the smoothing angle
/// (cosSmooth), or a new one, which takes the mesh's next normal slot. A
/// zero normal joins the first group. Returns the group's normal slot.
template <class Real>
std::uint32_t groupNormal(std::vector<WeldedGroup>& welded, std::uint32_t& head, const Vec3& n, double cosSmooth,
                          BasicMesh<Real>& mesh) {
    constexpr std::uint32_t kEnd = 0xffffffffu;
    const bool zero = n == Vec3(0.0);
    std::uint32_t g = head, last = kEnd;
    for (; g != kEnd; last = g, g = welded[g].next) {
        if (zero) break;  // a normal with no direction joins the first group
        if (welded[g].first == Vec3(0.0)) {
            welded[g].first = n;
            break;
        }
        if (glm::dot(welded[g].first, n) >= cosSmooth) break;
    }
    if (g == kEnd) {
        g = static_cast<std::uint32_t>(welded.size());
        welded.push_back({n, Vec3(0.0), kEnd, static_cast<std::uint32_t>(mesh.normals.size())});
        mesh.normals.push_back(typename BasicMesh<Real>::Vec3R(0.0));
        (last == kEnd ? head : welded[last].next) = g;
    }
    welded[g].sum += n;
    return welded[g].group;
}

/// Appends points (or uvs) to an array of the mesh's precision.
template <class To, class From>
void appendPoints(MeshArray<To>& to, const From* from, std::size_t n) {
    if constexpr (std::is_same_v<To, From>)
        to.insert(to.end(), from, from + n);
    else
        for (std::size_t k = 0; k < n; ++k) to.push_back(To(from[k]));
}

/// Writes triangles into a mesh (indices, normalIndices, uvIndices) and
/// their patches, a batch at a time.
template <class Real>
class TriangleWriter {
public:
    TriangleWriter(BasicMesh<Real>& mesh, std::vector<std::uint32_t>& patchOf, bool uvs)
        : mesh_(mesh), patchOf_(patchOf), uvs_(uvs) {}
    ~TriangleWriter() { flush(); }
    TriangleWriter(const TriangleWriter&) = delete;
    TriangleWriter& operator=(const TriangleWriter&) = delete;

    /// The triangle of samples s0, s1, s2 (its corners' vertices and normals
    /// vertexOf[s] and normalOf[s]; turned: s0, s2, s1), unless two of its
    /// vertices are one.
    [[gnu::always_inline]] void add(const std::uint32_t* vertexOf, const std::uint32_t* normalOf, std::uint32_t s0,
                                    std::uint32_t s1, std::uint32_t s2, std::uint32_t patch, bool turned) {
        std::uint32_t v0 = vertexOf[s0], v1 = vertexOf[s1], v2 = vertexOf[s2];
        if (v0 == v1 || v1 == v2 || v0 == v2) return;
        if (turned) {
            std::swap(s1, s2);
            std::swap(v1, v2);
        }
        std::uint32_t* v = vertices_.data() + 3 * count_;
        std::uint32_t* n = normals_.data() + 3 * count_;
        std::uint32_t* t = samples_.data() + 3 * count_;
        v[0] = v0, v[1] = v1, v[2] = v2;
        n[0] = normalOf[s0], n[1] = normalOf[s1], n[2] = normalOf[s2];
        t[0] = s0, t[1] = s1, t[2] = s2;
        patches_[count_] = patch;
        if (++count_ == kBatch) flush();
    }
    /// The same for grid points g0, g1, g2 (vertexOf[g], normalOf[g]) whose
    /// uv indices are s0, s1, s2.
    [[gnu::always_inline]] void addAt(const std::uint32_t* vertexOf, const std::uint32_t* normalOf, std::size_t g0,
                                      std::size_t g1, std::size_t g2, std::uint32_t s0, std::uint32_t s1,
                                      std::uint32_t s2, std::uint32_t patch, bool turned) {
        std::uint32_t v0 = vertexOf[g0], v1 = vertexOf[g1], v2 = vertexOf[g2];
        if (v0 == v1 || v1 == v2 || v0 == v2) return;
        std::uint32_t n0 = normalOf[g0], n1 = normalOf[g1], n2 = normalOf[g2];
        if (turned) {
            std::swap(v1, v2);
            std::swap(n1, n2);
            std::swap(s1, s2);
        }
        std::uint32_t* v = vertices_.data() + 3 * count_;
        std::uint32_t* n = normals_.data() + 3 * count_;
        std::uint32_t* t = samples_.data() + 3 * count_;
        v[0] = v0, v[1] = v1, v[2] = v2;
        n[0] = n0, n[1] = n1, n[2] = n2;
        t[0] = s0, t[1] = s1, t[2] = s2;
        patches_[count_] = patch;
        if (++count_ == kBatch) flush();
    }
    void flush() {
        mesh_.indices.insert(mesh_.indices.end(), vertices_.begin(), vertices_.begin() + 3 * count_);
        mesh_.normalIndices.insert(mesh_.normalIndices.end(), normals_.begin(), normals_.begin() + 3 * count_);
        if (uvs_) mesh_.uvIndices.insert(mesh_.uvIndices.end(), samples_.begin(), samples_.begin() + 3 * count_);
        patchOf_.insert(patchOf_.end(), patches_.begin(), patches_.begin() + count_);
        count_ = 0;
    }

private:
    static constexpr std::ptrdiff_t kBatch = 256;
    BasicMesh<Real>& mesh_;
    std::vector<std::uint32_t>& patchOf_;
    bool uvs_;
    std::ptrdiff_t count_ = 0;
    std::array<std::uint32_t, 3 * kBatch> vertices_{}, normals_{}, samples_{};
    std::array<std::uint32_t, kBatch> patches_{};
};

/// The uvs of P patches of N × M samples each: each patch's own (u, v).
template <class Array>
void gridUvs(Array& uvs, std::size_t P, std::size_t N, std::size_t M) {
    using V2 = typename Array::value_type;
    std::vector<V2> block;  // one patch's: every patch has the same
    block.reserve(N * M);
    for (std::size_t i = 0; i < N; ++i)
        for (std::size_t j = 0; j < M; ++j) block.push_back(V2(gridParameter(i, N), gridParameter(j, M)));
    uvs.reserve(P * N * M);
    for (std::size_t p = 0; p < P; ++p) uvs.insert(uvs.end(), block.begin(), block.end());
}

/// The normals of the welded groups: their normalised mean (negated when
/// `negate`); a group without a direction (its samples' normals all zero,
/// and those in `directionless`) takes that of its triangles, and (0, 0, 1)
/// if they have none either.
template <class Real>
void finishNormals(BasicMesh<Real>& mesh, const std::vector<WeldedGroup>& welded,
                   const std::vector<std::uint32_t>& directionless, bool negate) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    std::vector<std::uint32_t> needFaces;
    for (const WeldedGroup& w : welded)
        if (!(glm::length(w.sum) > 0.0)) needFaces.push_back(w.group);
    needFaces.insert(needFaces.end(), directionless.begin(), directionless.end());
    std::vector<Vec3> faceSum;
    std::vector<std::uint32_t> slot;
    if (!needFaces.empty()) {
        slot.assign(mesh.normals.size(), kNone);
        faceSum.assign(needFaces.size(), Vec3(0.0));
        for (std::size_t s = 0; s < needFaces.size(); ++s) slot[needFaces[s]] = static_cast<std::uint32_t>(s);
        for (std::size_t f = 0; f < mesh.indices.size() / 3; ++f) {
            const std::uint32_t* t = &mesh.indices[3 * f];
            const Point3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), d(mesh.positions[t[2]]);
            const Vec3 cross = glm::cross(b - a, d - a);
            for (std::size_t c = 0; c < 3; ++c)
                if (const std::uint32_t s = slot[mesh.normalIndices[3 * f + c]]; s != kNone) faceSum[s] += cross;
        }
    }
    const auto finish = [](Vec3 n, const Vec3& faces) {
        if (!(glm::length(n) > 0.0)) n = faces;
        const double length = glm::length(n);
        return length > 0.0 && std::isfinite(length) ? V3(n / length) : V3(0, 0, 1);
    };
    for (const WeldedGroup& w : welded) {
        const bool none = !(glm::length(w.sum) > 0.0);
        mesh.normals[w.group] = finish(negate ? -w.sum : w.sum, none ? faceSum[slot[w.group]] : Vec3(0.0));
    }
    for (const std::uint32_t g : directionless) mesh.normals[g] = finish(Vec3(0.0), faceSum[slot[g]]);
}

/// An array of at least n elements, left uninitialised, kept from one use
/// to the next (no allocation, no page faults, once it was as large).
template <class T>
class Buffer {
public:
    T* ensure(std::size_t n) {
        if (n > capacity_) {
            data_.reset(new T[n]);
            capacity_ = n;
        }
        return data_.get();
    }

private:
    std::unique_ptr<T[]> data_;
    std::size_t capacity_ = 0;
};

}  // namespace

/// The working arrays of meshPatchesInto (see PatchMeshWorkspace).
struct detail::PatchMeshWork {
    Buffer<Point3> position;
    Buffer<Vec3> normal;
    Buffer<std::uint8_t> welds;
    Buffer<std::uint32_t> vertexOf, groupOf;
    std::vector<PatchLook> look;
    std::vector<Tile> tiles;
    std::vector<std::size_t> firstTile;
    std::vector<double> tu, tv;
    std::vector<std::uint32_t> order, componentOf;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> members;
    std::vector<std::uint8_t> tileWelds, severalPatches, shareable;
    Welder welder;
    std::vector<HashedSample> hashed;
    std::vector<std::uint32_t> owner, firstGroup, directionless;
    std::vector<Point3> points;
    std::vector<EdgeUse> uses;
    std::vector<EdgeUses> edges;
    std::vector<std::pair<EdgeUse, EdgeUse>> shared;
    std::vector<WeldedGroup> welded;
};

PatchMeshWorkspace::PatchMeshWorkspace() noexcept = default;
PatchMeshWorkspace::~PatchMeshWorkspace() = default;
PatchMeshWorkspace::PatchMeshWorkspace(const PatchMeshWorkspace&) noexcept {}
PatchMeshWorkspace& PatchMeshWorkspace::operator=(const PatchMeshWorkspace&) noexcept { return *this; }
PatchMeshWorkspace::PatchMeshWorkspace(PatchMeshWorkspace&&) noexcept = default;
PatchMeshWorkspace& PatchMeshWorkspace::operator=(PatchMeshWorkspace&&) noexcept = default;
detail::PatchMeshWork& PatchMeshWorkspace::work() {
    if (!work_) work_ = std::make_unique<detail::PatchMeshWork>();
    return *work_;
}

namespace {

/// Empties a result, keeping the capacity of its arrays; false.
template <class Real>
bool clear(PatchMesh<Real>& out) {
    BasicMesh<Real>& m = out.mesh;
    for (auto* v : {&m.positions, &m.normals}) v->clear();
    for (auto* v : {&m.indices, &m.normalIndices, &m.uvIndices}) v->clear();
    for (auto* v : {&out.trianglePatch, &out.component}) v->clear();
    m.uvs.clear();
    out.turned.clear();
    out.outwardDecided.clear();
    out.grid.clear();
    out.components = 0;
    out.orientationConflicts = 0;
    out.weldDistance = 0.0;
    return false;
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

namespace {

/// meshPatchesInto once, with a tolerance `least` samples a patch at least
/// (see countsForTolerance) and the patches' bounds kept in `bound`.
template <class Real>
bool meshPatchesOnce(Span<const BezierPatch> patches, const PatchMeshParams& params, PatchMesh<Real>& out,
                     const std::vector<std::array<std::uint32_t, 2>>& least,
                     std::vector<SecondDerivativeBound>& bound) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    using V2 = typename BasicMesh<Real>::Vec2R;
    const std::size_t P = patches.size();
    if (params.samplesU < 2 || params.samplesV < 2 || std::isnan(params.weldTolerance) ||
        std::isnan(params.smoothAngle))
        return clear(out);
    for (const BezierPatch& s : patches)
        if (!validate(s).ok()) return clear(out);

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
        const std::optional<ToleranceCounts> counts = countsForTolerance(patches, params, floatRounding, least, bound);
        if (!counts) return clear(out);
        for (std::size_t p = 0; p < P; ++p) {
            const std::array<std::size_t, 2> nm = counts->grid[p];
            const std::array<std::size_t, 4>& edge = counts->edge[p];
            const bool plain = edge[0] == nm[0] && edge[1] == nm[0] && edge[2] == nm[1] && edge[3] == nm[1];
            if (plain) {
                grid[p] = {static_cast<std::uint32_t>(nm[0]), static_cast<std::uint32_t>(nm[1])};
                if (nm[0] * nm[1] > std::numeric_limits<std::uint32_t>::max()) return clear(out);
                const auto [it, added] = gridLayouts.try_emplace({nm[0], nm[1]}, layouts.size());
                if (added) layouts.push_back(gridLayout(nm[0], nm[1]));
                layoutOf[p] = it->second;
            } else {
                const std::size_t N = std::max<std::size_t>(nm[0], 3), M = std::max<std::size_t>(nm[1], 3);
                if (N * M + edge[0] + edge[1] + edge[2] + edge[3] > std::numeric_limits<std::uint32_t>::max())
                    return clear(out);
                grid[p] = {static_cast<std::uint32_t>(N), static_cast<std::uint32_t>(M)};
                layoutOf[p] = layouts.size();
                layouts.push_back(stitchedLayout(N, M, edge));
            }
        }
    } else if (P > 0) {
        const std::size_t perPatch = std::size_t{params.samplesU} * params.samplesV;
        if (perPatch > std::numeric_limits<std::uint32_t>::max() / P) return clear(out);
        layouts.push_back(gridLayout(params.samplesU, params.samplesV));
    }
    const auto layout = [&](std::size_t p) -> const PatchLayout& { return layouts[layoutOf[p]]; };
    std::vector<std::size_t> firstSample(P + 1, 0);
    std::size_t triangleCount = 0;
    for (std::size_t p = 0; p < P; ++p) {
        firstSample[p + 1] = firstSample[p] + layout(p).sampleCount();
        if (firstSample[p + 1] > std::numeric_limits<std::uint32_t>::max()) return clear(out);
        triangleCount += layout(p).triangleCount();
    }
    const std::size_t samples = firstSample[P];
    detail::PatchMeshWork& work = out.workspace.work();

    // Sample every patch: positions and normals (limits at collapsed edges),
    // a grid through the grid evaluator, a stitched layout point by point.
    // A first look at each patch's samples: their boxes, and how close two
    // neighbours on its grid come (see meshPatches, welding).
    Point3* const position = work.position.ensure(samples);
    Vec3* const normal = work.normal.ensure(samples);
    std::vector<PatchLook>& look = work.look;
    look.assign(P, PatchLook{});
    std::vector<Tile>& tiles = work.tiles;
    tiles.clear();
    std::vector<std::size_t>& firstTile = work.firstTile;
    firstTile.assign(P + 1, 0);
    // The samples on every thread, each range of patches writing its own;
    // then, in order, the look at them. Evaluation is the same whatever the
    // thread, so the mesh is too.
    const unsigned ranges = std::min<unsigned>(static_cast<unsigned>(std::min<std::size_t>(P, 1024)),
                                               rangeCount(samples, std::size_t(1) << 15));
    parallelForRanges(P, std::max(1u, ranges), [&](unsigned k, std::size_t begin, std::size_t end) {
        std::vector<double> ownU, ownV, edgeU;  // the calling thread's are the workspace's
        std::vector<double>& tu = k == 0 ? work.tu : ownU;
        std::vector<double>& tv = k == 0 ? work.tv : ownV;
        for (std::size_t p = begin; p < end; ++p) {
            const PatchLayout& l = layout(p);
            Point3* pos = position + firstSample[p];
            Vec3* nrm = normal + firstSample[p];
            if (l.gridN > 0) {
                gridParameters(tu, l.gridN);
                gridParameters(tv, l.gridM);
                detail::evalGridPoints(patches[p], tu, tv, pos, nrm);
                continue;
            }
            // A stitched layout: the core grid, then each edge's row.
            gridParameters(tu, l.coreN + 2);
            gridParameters(tv, l.coreM + 2);
            const Span<const double> coreU(tu.data() + 1, l.coreN), coreV(tv.data() + 1, l.coreM);
            detail::evalGridPoints(patches[p], coreU, coreV, pos, nrm);
            std::size_t at = l.coreSamples();
            for (int side = 0; side < 4; ++side) {
                const std::size_t n = l.edges[side];
                edgeU.resize(n);
                for (std::size_t e = 0; e < n; ++e) edgeU[e] = gridParameter(e, n);
                const double across1[1] = {side == 0 || side == 2 ? 0.0 : 1.0};
                const Span<const double> along(edgeU.data(), n), across(across1, 1);
                if (side < 2)
                    detail::evalGridPoints(patches[p], along, across, pos + at, nrm + at);
                else
                    detail::evalGridPoints(patches[p], across, along, pos + at, nrm + at);
                at += n;
            }
        }
    });
    Box3 box;
    for (std::size_t p = 0; p < P; ++p) {
        const PatchLayout& l = layout(p);
        const Point3* pos = position + firstSample[p];
        if (l.gridN > 0) {
            if (!lookAtGrid(pos, l.gridN, l.gridM, static_cast<std::uint32_t>(p), look[p], tiles)) return clear(out);
        } else {
            // The core as a grid (its outer rows the grid's sides), then
            // each edge's samples as tiles with nothing inside.
            if (!lookAtGrid(pos, l.coreN, l.coreM, static_cast<std::uint32_t>(p), look[p], tiles)) return clear(out);
            for (std::size_t k = l.coreSamples(); k < l.sampleCount(); k += kTile) {
                Tile edge{Box3{}, Box3{}, Point3(0.0), 0, static_cast<std::uint32_t>(p)};
                for (std::size_t e = k; e < std::min(l.sampleCount(), k + kTile); ++e) {
                    if (!std::isfinite(pos[e].x + pos[e].y + pos[e].z)) return clear(out);
                    edge.all.include(pos[e]);
                }
                look[p].all.merge(edge.all);
                tiles.push_back(edge);
            }
        }
        box.merge(look[p].all);
        firstTile[p + 1] = tiles.size();
    }

    clear(out);
    out.turned.assign(P, 0);
    out.component.assign(P, 0);
    out.grid = grid;
    if (P == 0) return true;

    // Weld within a distance relative to the model's size.
    const double diagonal = glm::length(box.extent());
    if (!std::isfinite(diagonal)) return clear(out);
    const double tolerance = std::max(params.weldTolerance, 1e-14);
    out.weldDistance = diagonal > 0.0 ? tolerance * diagonal : 0.0;
    const double reach = diagonal > 0.0 ? out.weldDistance : 1.0;

    // Which samples go through the welder (see meshPatches, welding): those
    // on a patch's sides, all of a stitched patch or of one with two
    // neighbouring samples within reach, and those of the tiles whose inside
    // comes within reach of another tile. The others are vertices of their own.
    std::uint8_t* const welds = work.welds.ensure(samples);
    std::vector<std::uint8_t>& tileWelds = work.tileWelds;
    tilesToWeld(tiles, firstTile, look, reach, tileWelds, work.order);
    // Per patch, its own vertices (the samples inside it of the tiles that
    // do not weld): their sum, count and box.
    std::vector<Point3> ownSum(P, Point3(0.0));
    std::vector<std::size_t> ownCount(P, 0);
    std::vector<Box3> ownBox(P);
    std::size_t expected = 0;
    for (std::size_t p = 0; p < P; ++p) {
        const PatchLayout& l = layout(p);
        std::uint8_t* w = welds + firstSample[p];
        const double margin = 2.0 * reach;
        if (look[p].closest <= margin * margin) {
            std::fill(w, w + l.sampleCount(), std::uint8_t{1});
            expected += l.sampleCount();
            continue;
        }
        // A grid, or a stitched patch's core (its edges weld).
        const auto [N, M] = l.gridPart();
        const std::size_t columnsOfTiles = (M + kTile - 1) / kTile;
        for (std::size_t i = 0; i < N; ++i) {
            const std::uint8_t* tileRow = tileWelds.data() + firstTile[p] + (i / kTile) * columnsOfTiles;
            const bool sideRow = i == 0 || i + 1 == N;
            for (std::size_t j = 0; j < M; ++j)
                w[i * M + j] = sideRow || j == 0 || j + 1 == M || tileRow[j / kTile] ? 1 : 0;
        }
        std::fill(w + N * M, w + l.sampleCount(), std::uint8_t{1});
        for (std::size_t k = 0; k < l.sampleCount(); ++k) expected += w[k];
        for (std::size_t t = firstTile[p]; t < firstTile[p + 1]; ++t)
            if (!tileWelds[t]) {
                ownSum[p] += tiles[t].insideSum;
                ownCount[p] += tiles[t].insideCount;
                ownBox[p].merge(tiles[t].inside);
            }
    }
    Welder& welder = work.welder;
    welder.reset(box, reach, expected);
    BasicMesh<Real>& mesh = out.mesh;
    mesh.positions.reserve(samples);
    std::uint32_t* const vertexOf = work.vertexOf.ensure(samples);
    std::vector<HashedSample>& hashed = work.hashed;  // in the order of the samples
    hashed.clear();
    hashed.reserve(expected);
    std::uint32_t vertexCount = 0;
    std::vector<std::uint32_t>& owner = work.owner;  // per welded vertex: the patch of its first sample,
    std::vector<std::uint8_t>& severalPatches = work.severalPatches;  // and whether others welded into it
    owner.clear();
    severalPatches.clear();
    owner.reserve(expected);
    severalPatches.reserve(expected);
    const auto weldOne = [&](std::size_t k, std::size_t p) {
        std::uint32_t local = welder.find(position[k]);
        if (local == kNone) {
            local = static_cast<std::uint32_t>(welder.size());
            welder.add(position[k], vertexCount++);
            mesh.positions.push_back(V3(position[k]));
            owner.push_back(static_cast<std::uint32_t>(p));
            severalPatches.push_back(0);
        } else if (owner[local] != p) {
            severalPatches[local] = 1;
        }
        vertexOf[k] = welder.id(local);
        position[k] = welder.point(local);  // the sample now stands at its vertex
        hashed.push_back({static_cast<std::uint32_t>(k), local, static_cast<std::uint32_t>(p)});
    };
    for (std::size_t p = 0; p < P; ++p) {
        for (std::size_t k = firstSample[p]; k < firstSample[p + 1];) {
            if (welds[k]) {
                weldOne(k++, p);
                continue;
            }
            // A run of samples of their own: new vertices.
            std::size_t end = k + 1;
            while (end < firstSample[p + 1] && !welds[end]) ++end;
            for (std::size_t r = k; r < end; ++r) vertexOf[r] = vertexCount++;
            appendPoints(mesh.positions, position + k, end - k);
            k = end;
        }
    }

    // The layouts' triangles, counter-clockwise about S_u × S_v, less those
    // that welding turns into a line (at a collapsed edge): per patch how
    // many, its signed volume about the box's centre o and its area vector
    // (to move the volume to any other centre, below), and the uses of the
    // edges that can be shared by two patches: both ends vertices that
    // samples of several patches welded into.
    std::vector<std::uint8_t>& shareable = work.shareable;  // per vertex: of several patches
    shareable.assign(vertexCount, 0);
    for (std::size_t v = 0; v < welder.size(); ++v) shareable[welder.id(v)] = severalPatches[v];
    const Point3 o = box.center();
    std::vector<std::size_t> kept(P, 0);
    std::vector<double> patchVolume(P, 0.0);
    std::vector<Vec3> patchArea(P, Vec3(0.0));
    std::vector<EdgeUse>& uses = work.uses;
    uses.clear();
    const auto addTriangle = [&](std::size_t p, std::uint32_t s0, std::uint32_t s1, std::uint32_t s2) {
        const std::uint32_t v0 = vertexOf[s0], v1 = vertexOf[s1], v2 = vertexOf[s2];
        if (v0 == v1 || v1 == v2 || v0 == v2) return;
        const bool hashed0 = shareable[v0] != 0, hashed1 = shareable[v1] != 0, hashed2 = shareable[v2] != 0;
        ++kept[p];
        const Vec3 a = position[s0] - o, b = position[s1] - o, d = position[s2] - o;
        patchVolume[p] += glm::dot(a, glm::cross(b, d));
        patchArea[p] += glm::cross(b - a, d - a);
        const auto patch = static_cast<std::uint32_t>(p);
        if (hashed0 && hashed1) uses.push_back({std::min(v0, v1), std::max(v0, v1), patch, v0 < v1});
        if (hashed1 && hashed2) uses.push_back({std::min(v1, v2), std::max(v1, v2), patch, v1 < v2});
        if (hashed2 && hashed0) uses.push_back({std::min(v2, v0), std::max(v2, v0), patch, v2 < v0});
    };
    for (std::size_t p = 0; p < P; ++p) {
        const PatchLayout& l = layout(p);
        const auto first = static_cast<std::uint32_t>(firstSample[p]);
        // A grid, or a stitched patch's core and then its other triangles.
        const auto [N, M] = l.gridPart();
        for (const std::array<std::uint32_t, 3>& t : l.triangles)
            addTriangle(p, first + t[0], first + t[1], first + t[2]);
        const std::uint8_t* w = welds;
        for (std::size_t i = 0; i + 1 < N; ++i) {
            for (std::size_t j = 0; j + 1 < M; ++j) {
                const auto k00 = static_cast<std::uint32_t>(first + i * M + j),
                           k10 = k00 + static_cast<std::uint32_t>(M);
                const std::uint32_t k11 = k10 + 1, k01 = k00 + 1;
                const bool h00 = w[k00] != 0, h10 = w[k10] != 0, h11 = w[k11] != 0, h01 = w[k01] != 0;
                if (!(h00 || h10 || h11 || h01)) {
                    // A quad of the patch's own vertices: both triangles,
                    // (A, B, C) and (A, C, D), at once.
                    const Vec3 A = position[k00] - o, B = position[k10] - o, C = position[k11] - o,
                               D = position[k01] - o;
                    patchVolume[p] += glm::dot(A, glm::cross(C, D - B));
                    patchArea[p] += glm::cross(C - A, D - B);
                    kept[p] += 2;
                    continue;
                }
                addTriangle(p, k00, k10, k11);
                addTriangle(p, k00, k11, k01);
            }
        }
    }

    // The edges that two triangles of different patches share (each pair
    // in the order of (patch, forward)), found through a hash of the edges.
    std::vector<EdgeUses>& table = work.edges;
    std::size_t capacity = 16;
    while (capacity < 2 * uses.size()) capacity *= 2;
    table.assign(capacity, EdgeUses{});
    for (std::size_t e = 0; e < uses.size(); ++e) {
        const std::uint64_t key = std::uint64_t{uses[e].lo} << 32 | uses[e].hi;
        std::size_t slot = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & (capacity - 1);
        while (table[slot].count > 0 && table[slot].key != key) slot = (slot + 1) & (capacity - 1);
        EdgeUses& t = table[slot];
        t.key = key;
        if (t.count < 2) t.use[t.count] = static_cast<std::uint32_t>(e);
        ++t.count;
    }
    std::vector<std::pair<EdgeUse, EdgeUse>>& shared = work.shared;  // manifold edges between two patches
    shared.clear();
    for (const EdgeUses& t : table) {
        if (t.count != 2) continue;
        EdgeUse x = uses[t.use[0]], y = uses[t.use[1]];
        if (x.patch == y.patch) continue;
        if (std::tie(y.patch, y.forward) < std::tie(x.patch, x.forward)) std::swap(x, y);
        shared.emplace_back(x, y);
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

    // Each set outward: the sign of its signed volume about its centroid c,
    // the mean of its vertices (each once). About c each triangle adds
    // (a-c)·((b-c)×(d-c)) = (a-o)·((b-o)×(d-o)) - (c-o)·((b-a)×(d-a)), so
    // the patches' sums about o give it.
    out.outwardDecided.assign(out.components, 0);
    if (params.orient) {
        std::vector<Point3> centroid(out.components, Point3(0.0));
        std::vector<std::size_t> count(out.components, 0);
        std::vector<Box3> extent(out.components);
        for (std::size_t p = 0; p < P; ++p) {
            const std::uint32_t c = out.component[p];
            centroid[c] += ownSum[p];
            count[c] += ownCount[p];
            extent[c].merge(ownBox[p]);
        }
        // Each welded vertex once per set: the set of its first sample, and
        // (rarely: sets touching at a vertex) the others, sorted.
        std::vector<std::uint32_t>& firstSet = work.componentOf;
        firstSet.assign(welder.size(), kNone);
        std::vector<std::pair<std::uint32_t, std::uint32_t>>& members = work.members;  // (set, welded vertex)
        members.clear();
        const auto addMember = [&](std::uint32_t c, std::uint32_t local) {
            centroid[c] += welder.point(local);
            ++count[c];
            extent[c].include(welder.point(local));
        };
        for (const HashedSample& h : hashed) {
            const std::uint32_t c = out.component[h.patch];
            if (firstSet[h.local] == kNone) {
                firstSet[h.local] = c;
                addMember(c, h.local);
            } else if (firstSet[h.local] != c) {
                members.emplace_back(c, h.local);
            }
        }
        std::sort(members.begin(), members.end());
        members.erase(std::unique(members.begin(), members.end()), members.end());
        for (const auto& [c, local] : members) addMember(c, local);
        for (std::size_t c = 0; c < out.components; ++c) centroid[c] /= static_cast<double>(count[c]);
        std::vector<double> volume(out.components, 0.0);
        for (std::size_t p = 0; p < P; ++p) {
            const std::uint32_t c = out.component[p];
            const double v = (patchVolume[p] - glm::dot(centroid[c] - o, patchArea[p])) / 6.0;
            volume[c] += out.turned[p] ? -v : v;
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
    // patch) within smoothAngle of the group's first. A vertex of a patch's
    // own has one sample, so one group: its normal.
    const double cosSmooth = std::cos(params.smoothAngle);
    std::uint32_t* const groupOf = work.groupOf.ensure(samples);
    std::vector<std::uint32_t>& firstGroup = work.firstGroup;  // per welded vertex
    firstGroup.assign(welder.size(), kNone);
    std::vector<WeldedGroup>& welded = work.welded;  // groups at welded vertices
    welded.clear();
    std::vector<std::uint32_t>& directionless = work.directionless;  // groups whose normal is zero
    directionless.clear();
    mesh.normals.reserve(samples);
    std::size_t next = 0;  // the next of `hashed`
    for (std::size_t p = 0; p < P; ++p) {
        const bool turned = out.turned[p] != 0;
        for (std::size_t k = firstSample[p]; k < firstSample[p + 1]; ++k) {
            const Vec3 n = turned ? -normal[k] : normal[k];
            const auto fresh = static_cast<std::uint32_t>(mesh.normals.size());
            if (!welds[k]) {
                // A run of samples of their own: a group each, in order.
                std::size_t end = k + 1;
                while (end < firstSample[p + 1] && !welds[end]) ++end;
                for (std::size_t r = k; r < end; ++r) {
                    groupOf[r] = fresh + static_cast<std::uint32_t>(r - k);
                    if (normal[r] == Vec3(0.0)) directionless.push_back(groupOf[r]);
                }
                if (turned) {
                    std::array<Vec3, 64> negated;  // a batch at a time
                    for (std::size_t r = k; r < end; r += negated.size()) {
                        const std::size_t count = std::min(negated.size(), end - r);
                        for (std::size_t q = 0; q < count; ++q) negated[q] = -normal[r + q];
                        appendPoints(mesh.normals, negated.data(), count);
                    }
                } else {
                    appendPoints(mesh.normals, normal + k, end - k);
                }
                k = end - 1;
                continue;
            }
            const std::uint32_t v = hashed[next++].local;
            groupOf[k] = groupNormal(welded, firstGroup[v], n, cosSmooth, mesh);
        }
    }

    // The triangles, turned with their patch: vertices, normals, uvs.
    std::size_t triangles = 0;
    for (std::size_t p = 0; p < P; ++p) triangles += kept[p];
    mesh.indices.reserve(3 * triangles);
    mesh.normalIndices.reserve(3 * triangles);
    if (params.uvs) mesh.uvIndices.reserve(3 * triangles);
    out.trianglePatch.reserve(triangles);
    TriangleWriter<Real> writer(mesh, out.trianglePatch, params.uvs);
    for (std::size_t p = 0; p < P; ++p) {
        const PatchLayout& l = layout(p);
        const auto first = static_cast<std::uint32_t>(firstSample[p]);
        const bool turned = out.turned[p] != 0;
        const auto patch = static_cast<std::uint32_t>(p);
        // A grid, or a stitched patch's core and then its other triangles.
        const auto [N, M] = l.gridPart();
        for (std::size_t i = 0; i + 1 < N; ++i) {
            for (std::size_t j = 0; j + 1 < M; ++j) {
                const auto k00 = static_cast<std::uint32_t>(first + i * M + j),
                           k10 = k00 + static_cast<std::uint32_t>(M);
                writer.add(vertexOf, groupOf, k00, k10, k10 + 1, patch, turned);
                writer.add(vertexOf, groupOf, k00, k10 + 1, k00 + 1, patch, turned);
            }
            writer.flush();
        }
        for (const std::array<std::uint32_t, 3>& t : l.triangles)
            writer.add(vertexOf, groupOf, first + t[0], first + t[1], first + t[2], patch, turned);
        writer.flush();
    }

    finishNormals(mesh, welded, directionless, false);

    if (params.uvs) {
        mesh.uvs.reserve(samples);
        std::vector<V2> block;
        std::size_t blockM = 0;
        for (std::size_t p = 0; p < P; ++p) {
            const PatchLayout& l = layout(p);
            if (l.gridN == 0) {
                for (std::size_t i = 1; i <= l.coreN; ++i)
                    for (std::size_t j = 1; j <= l.coreM; ++j)
                        mesh.uvs.push_back(V2(Point2(gridParameter(i, l.coreN + 2), gridParameter(j, l.coreM + 2))));
                appendPoints(mesh.uvs, l.uv.data(), l.uv.size());
                continue;
            }
            if (block.size() != l.gridN * l.gridM || blockM != l.gridM) {  // one patch's uvs, shared by its size
                block.clear();
                gridUvs(block, 1, l.gridN, l.gridM);
                blockM = l.gridM;
            }
            mesh.uvs.insert(mesh.uvs.end(), block.begin(), block.end());
        }
    }
    return true;
}

/// Times a tolerance mesh is refined at most (see meshPatches).
constexpr int kFoldRefinements = 4;

/// The patches of a mesh with a triangle whose winding disagrees with the
/// mean of its corners' normals (checkMesh's inverted faces); none if none.
/// The triangles are split across threads, each marking patches of its own.
template <class Real>
std::vector<std::uint32_t> patchesWithInvertedTriangles(const PatchMesh<Real>& out) {
    const BasicMesh<Real>& mesh = out.mesh;
    const std::uint32_t* corner = mesh.indices.data();
    const auto* position = mesh.positions.data();
    const unsigned ranges = rangeCount(mesh.triangleCount(), std::size_t(1) << 15);
    std::vector<std::vector<std::uint8_t>> inverted(std::max(ranges, 1u));
    parallelForRanges(mesh.triangleCount(), ranges, [&](unsigned k, std::size_t begin, std::size_t end) {
        std::vector<std::uint8_t>& marked = inverted[k];
        marked.assign(out.grid.size(), 0);
        for (std::size_t f = begin; f < end; ++f) {
            const std::uint32_t* c = corner + 3 * f;
            const Point3 a(position[c[0]]);
            const Vec3 ab = Point3(position[c[1]]) - a, ad = Point3(position[c[2]]) - a;
            if (detail::facesAwayFromNormals(mesh, f, glm::cross(ab, ad))) marked[out.trianglePatch[f]] = 1;
        }
    });
    std::vector<std::uint32_t> patches;
    for (std::size_t p = 0; p < out.grid.size(); ++p)
        for (const std::vector<std::uint8_t>& marked : inverted)
            if (!marked.empty() && marked[p]) {
                patches.push_back(static_cast<std::uint32_t>(p));
                break;
            }
    return patches;
}

}  // namespace

template <class Real>
bool meshPatchesInto(Span<const BezierPatch> patches, const PatchMeshParams& params, PatchMesh<Real>& out) {
    std::vector<std::array<std::uint32_t, 2>> least;
    std::vector<SecondDerivativeBound> bound;
    double firstSamples = 0.0;
    for (int round = 0;; ++round) {
        if (!meshPatchesOnce(patches, params, out, least, bound)) return false;
        if (!params.tolerance || round == kFoldRefinements) return true;
        // A triangle across a fold sharper than its patch's samples (a
        // coarse tolerance at the teapot's spout lip) faces away from its
        // corners' normals: its patch is sampled twice as finely each way,
        // while the samples stay within twice the first mesh's.
        const std::vector<std::uint32_t> folded = patchesWithInvertedTriangles(out);
        if (folded.empty()) return true;
        double samples = 0.0;
        for (const std::array<std::uint32_t, 2>& nm : out.grid) samples += double(nm[0]) * double(nm[1]);
        if (round == 0) firstSamples = samples;
        least.resize(patches.size(), {0, 0});
        for (const std::uint32_t p : folded) {
            const std::array<std::uint32_t, 2> nm = out.grid[p];
            samples += double(2 * nm[0] - 1) * double(2 * nm[1] - 1) - double(nm[0]) * double(nm[1]);
            least[p] = {2 * nm[0] - 1, 2 * nm[1] - 1};
        }
        if (samples > 2.0 * firstSamples) return true;  // the mesh of this round stands
    }
}

template <class Real>
std::optional<PatchMesh<Real>> meshPatches(Span<const BezierPatch> patches, const PatchMeshParams& params) {
    PatchMesh<Real> out;
    if (!meshPatchesInto(patches, params, out)) return std::nullopt;
    return out;
}

namespace {

/// The ends of the knot spans of one direction (its distinct knots within
/// the domain: meshSurface's patches are the span pairs), or nothing when
/// an interior knot has multiplicity of the degree or more (the surface may
/// crease there, and meshPatches' grouping of normals decides).
std::vector<double> smoothSpanEnds(int degree, const std::vector<double>& knots, const Interval& domain) {
    std::vector<double> ends;
    for (std::size_t k = 0; k < knots.size();) {
        std::size_t e = k;
        while (e < knots.size() && knots[e] == knots[k]) ++e;
        const double t = knots[k];
        if (t >= domain.lo && t <= domain.hi) {
            if (t > domain.lo && t < domain.hi && e - k >= static_cast<std::size_t>(degree)) return {};
            ends.push_back(t);
        }
        k = e;
    }
    return ends;
}

/// t: the n samples of each span between consecutive ends,
/// ends[a] + (ends[a+1] - ends[a]) i/(n-1), the ends exactly, each shared
/// end once.
void spreadOverSpans(std::vector<double>& t, const std::vector<double>& ends, std::size_t n) {
    t.resize((ends.size() - 1) * (n - 1) + 1);
    for (std::size_t a = 0; a + 1 < ends.size(); ++a)
        for (std::size_t i = 0; i + 1 < n; ++i)
            t[a * (n - 1) + i] = i == 0 ? ends[a] : ends[a] + (ends[a + 1] - ends[a]) * gridParameter(i, n);
    t.back() = ends.back();
}

/// Calls quad(g00, g10, k00, k10) for every quad of patch (a, b), row by
/// row, on a surface grid of patches of N × M samples, SV of them along v
/// (rows of WV = SV (M - 1) + 1 points): g00 is the grid point (I, J) of the quad's first
/// corner (at I·WV + J), g10 the next along u, k00 and k10 their samples'
/// numbers (the patch's samples numbered from patch·N·M, row by row).
template <class Quad>
void forEachGridQuad(std::size_t a, std::size_t b, std::size_t SV, std::size_t N, std::size_t M, const Quad& quad) {
    const std::size_t WV = SV * (M - 1) + 1;
    const auto first = static_cast<std::uint32_t>((a * SV + b) * N * M);
    for (std::size_t i = 0; i + 1 < N; ++i) {
        const std::size_t g0 = (a * (N - 1) + i) * WV + b * (M - 1);
        const auto k0 = static_cast<std::uint32_t>(first + i * M);
        for (std::size_t j = 0; j + 1 < M; ++j) {
            const std::size_t g00 = g0 + j;
            const auto k00 = k0 + static_cast<std::uint32_t>(j);
            quad(g00, g00 + WV, k00, k00 + static_cast<std::uint32_t>(M));
        }
    }
}

/// The triangles of the SU × SV patches of N × M samples on a surface grid
/// (point (I, J) is vertex id[I·WV + J], its normal gid[...]), patch by
/// patch as meshPatches writes them, turned if `turned`; uv index: the
/// sample's number, patch by patch.
template <class Real>
void emitGridTriangles(BasicMesh<Real>& mesh, std::vector<std::uint32_t>& trianglePatch, bool uvs, std::size_t SU,
                       std::size_t SV, std::size_t N, std::size_t M, const std::uint32_t* id, const std::uint32_t* gid,
                       bool turned) {
    const std::size_t P = SU * SV;
    const std::size_t triangles = 2 * P * (N - 1) * (M - 1);
    mesh.indices.reserve(3 * triangles);
    mesh.normalIndices.reserve(3 * triangles);
    if (uvs) mesh.uvIndices.reserve(3 * triangles);
    trianglePatch.reserve(triangles);
    TriangleWriter<Real> writer(mesh, trianglePatch, uvs);
    for (std::size_t a = 0; a < SU; ++a)
        for (std::size_t b = 0; b < SV; ++b) {
            const auto patch = static_cast<std::uint32_t>(a * SV + b);
            forEachGridQuad(a, b, SV, N, M,
                            [&](std::size_t g00, std::size_t g10, std::uint32_t k00, std::uint32_t k10) {
                                writer.addAt(id, gid, g00, g10, g10 + 1, k00, k10, k10 + 1, patch, turned);
                                writer.addAt(id, gid, g00, g10 + 1, g00 + 1, k00, k10 + 1, k00 + 1, patch, turned);
                            });
            writer.flush();
        }
}

/// What meshSurfaceStrips learns from one strip's samples: their box, sum
/// and finiteness, the closest two neighbours (see meshSurfaceStrips), the
/// strip's signed volume about o and area vector, and its directionless and
/// border vertices, in order.
struct StripLook {
    Point3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()}, sum{0.0};
    double notFinite = 0.0, closest = std::numeric_limits<double>::infinity(), volume = 0.0;
    Vec3 area{0.0};
    std::vector<std::uint32_t> directionless, border;
    std::vector<Point3> borderPoint;
};

/// meshSurfaceStrips' triangles: those of the SU × SV patches of N × M
/// samples, patch by patch as emitGridTriangles writes them (point (I, J)
/// is vertex and normal id[I·WV + J], the uv index the sample's number),
/// none skipped (no sample welds), each strip of patches on a thread of its
/// own at its place.
template <class Real>
void emitStripTriangles(BasicMesh<Real>& mesh, std::vector<std::uint32_t>& trianglePatch, bool uvs, std::size_t SU,
                        std::size_t SV, std::size_t N, std::size_t M, const std::uint32_t* id, bool turned) {
    const std::size_t perPatch = 2 * (N - 1) * (M - 1), triangles = SU * SV * perPatch;
    mesh.indices.resize(3 * triangles);
    mesh.normalIndices.resize(3 * triangles);
    mesh.uvIndices.resize(uvs ? 3 * triangles : 0);
    trianglePatch.resize(triangles);
    parallelFor(SU, 1, [&](std::size_t a0, std::size_t a1) {
        for (std::size_t a = a0; a < a1; ++a)
            for (std::size_t b = 0; b < SV; ++b) {
                const auto patch = static_cast<std::uint32_t>(a * SV + b);
                std::uint32_t* v = mesh.indices.data() + 3 * perPatch * patch;
                std::uint32_t* n = mesh.normalIndices.data() + 3 * perPatch * patch;
                std::uint32_t* t = uvs ? mesh.uvIndices.data() + 3 * perPatch * patch : nullptr;
                std::fill(trianglePatch.begin() + static_cast<std::ptrdiff_t>(perPatch * patch),
                          trianglePatch.begin() + static_cast<std::ptrdiff_t>(perPatch * (patch + 1)), patch);
                const auto triangle = [&](std::size_t g0, std::size_t g1, std::size_t g2, std::uint32_t s0,
                                          std::uint32_t s1, std::uint32_t s2) {
                    if (turned) std::swap(g1, g2), std::swap(s1, s2);
                    v[0] = n[0] = id[g0], v[1] = n[1] = id[g1], v[2] = n[2] = id[g2];
                    v += 3, n += 3;
                    if (t) t[0] = s0, t[1] = s1, t[2] = s2, t += 3;
                };
                forEachGridQuad(a, b, SV, N, M,
                                [&](std::size_t g00, std::size_t g10, std::uint32_t k00, std::uint32_t k10) {
                                    triangle(g00, g10, g10 + 1, k00, k10, k10 + 1);
                                    triangle(g00, g10 + 1, g00 + 1, k00, k10 + 1, k00 + 1);
                                });
            }
    });
}

/// meshSurfaceGrid for an open surface, a strip of patches at a time: the
/// rows of one strip (a knot span along u) are evaluated into a small
/// buffer, and its vertices, normals, box and signed volume taken from
/// there while it is in the cache, straight into the mesh. Every border
/// point is taken as a vertex of its own; when one turns out to weld
/// (a seam, a pole) this gives up (false) and meshSurfaceGrid decides.
///
/// The strips run on every thread, each writing its vertices at their
/// places (known from the counts) and keeping what it learns apart; those
/// are then joined in the strips' order, and the triangles and uvs are
/// written a strip or a patch at a time on every thread. So the mesh is
/// the same whatever the number of threads.
template <class Real>
bool meshSurfaceStrips(const NurbsSurface& surface, const PatchMeshParams& params, PatchMesh<Real>& out) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    using V2 = typename BasicMesh<Real>::Vec2R;
    if (params.tolerance || params.samplesU < 3 || params.samplesV < 3 || std::isnan(params.weldTolerance) ||
        std::isnan(params.smoothAngle))
        return false;
    const std::vector<double> endsU = smoothSpanEnds(surface.degreeU, surface.knotsU, surface.domainU());
    const std::vector<double> endsV = smoothSpanEnds(surface.degreeV, surface.knotsV, surface.domainV());
    if (endsU.size() < 2 || endsV.size() < 2) return false;
    const std::size_t SU = endsU.size() - 1, SV = endsV.size() - 1, N = params.samplesU, M = params.samplesV;
    const std::size_t P = SU * SV, WU = SU * (N - 1) + 1, WV = SV * (M - 1) + 1;
    if (N * M > std::numeric_limits<std::uint32_t>::max() / P) return false;
    const std::size_t points = WU * WV, stripSamples = N * WV;

    detail::PatchMeshWork& work = out.workspace.work();
    std::vector<double>&gu = work.tu, &gv = work.tv;
    spreadOverSpans(gu, endsU, N);
    spreadOverSpans(gv, endsV, M);
    const detail::SurfaceGridRows grid(surface, gu, gv);
    std::uint32_t* const id = work.vertexOf.ensure(points);
    Point3* const firstPosition = work.position.ensure(stripSamples);  // one strip's rows, the calling thread's
    Vec3* const firstNormal = work.normal.ensure(stripSamples);

    clear(out);
    BasicMesh<Real>& mesh = out.mesh;
    mesh.positions.resize(points);
    mesh.normals.resize(points);
    // The signed volume about a point near the surface (its first control
    // point; the box's centre is not known yet) and the area vector: moved
    // to the centroid below.
    const Point3 o(surface.points.front());
    // Strip a's vertices start after the rows of the strips before it (the
    // first has N, each other N - 1: it shares its first row); inside a
    // strip, patch b's columns after those of the patches before it (M for
    // the first, M - 1 for each other).
    const auto stripBase = [&](std::size_t a) { return (a == 0 ? 0 : N + (a - 1) * (N - 1)) * WV; };
    const auto columnBase = [&](std::size_t b) { return b == 0 ? 0 : M + (b - 1) * (M - 1); };
    const auto onBorder = [&](std::size_t I, std::size_t J) { return I == 0 || I + 1 == WU || J == 0 || J + 1 == WV; };
    std::vector<StripLook> strips(SU);
    const unsigned ranges = rangeCount(SU, std::max<std::size_t>(1, (std::size_t(1) << 15) / stripSamples));
    parallelForRanges(SU, std::max(1u, ranges), [&](unsigned k, std::size_t begin, std::size_t end) {
        std::vector<Point3> ownPosition;
        std::vector<Vec3> ownNormal;
        if (k > 0) {
            ownPosition.resize(stripSamples);
            ownNormal.resize(stripSamples);
        }
        Point3* const position = k == 0 ? firstPosition : ownPosition.data();
        Vec3* const normal = k == 0 ? firstNormal : ownNormal.data();
        for (std::size_t a = begin; a < end; ++a) {
            StripLook& look = strips[a];
            const std::size_t r0 = a * (N - 1);
            grid.rows(r0, r0 + N, position, normal);
            for (std::size_t i = a > 0 ? 1 : 0; i < N; ++i) {
                const Point3* row = position + i * WV;
                for (std::size_t J = 0; J < WV; ++J) {
                    const double sum = row[J].x + row[J].y + row[J].z;
                    look.notFinite += sum - sum;
                    look.lo = glm::min(look.lo, row[J]);
                    look.hi = glm::max(look.hi, row[J]);
                }
                const std::size_t I = r0 + i;
                if (I > 0 && I + 1 < WU)
                    for (std::size_t J = 0; J + 1 < WV; ++J)
                        look.closest = std::min(look.closest, distance2(row[J], row[J + 1]));
            }
            if (!(look.notFinite == 0.0)) continue;  // the join gives up
            for (std::size_t i = 0; i + 1 < N; ++i) {
                const Point3* row = position + i * WV;
                for (std::size_t J = 1; J + 1 < WV; ++J)
                    look.closest = std::min(look.closest, distance2(row[J], row[J + WV]));
                // Every quad of the strip: no point welds, so no triangle is lost.
                for (std::size_t J = 0; J + 1 < WV; ++J) {
                    const Vec3 A = row[J] - o, B = row[J + WV] - o, C = row[J + WV + 1] - o, D = row[J + 1] - o;
                    look.volume += glm::dot(A, glm::cross(C, D - B));
                    look.area += glm::cross(C - A, D - B);
                }
            }
            // The strip's patches in order, each its new points row by row.
            const std::size_t i0 = a > 0 ? 1 : 0, rows = N - i0;
            for (std::size_t b = 0; b < SV; ++b) {
                const std::size_t J0 = b * (M - 1) + (b > 0 ? 1 : 0), J1 = (b + 1) * (M - 1) + 1, width = J1 - J0;
                for (std::size_t i = i0; i < N; ++i) {
                    const std::size_t I = r0 + i;
                    const Point3* row = position + i * WV;
                    const Vec3* rowNormal = normal + i * WV;
                    const std::size_t v0 = stripBase(a) + rows * columnBase(b) + (i - i0) * width;
                    for (std::size_t J = J0; J < J1; ++J) {
                        const auto v = static_cast<std::uint32_t>(v0 + (J - J0));
                        id[I * WV + J] = v;
                        look.sum += row[J];
                        mesh.positions[v] = V3(row[J]);
                        mesh.normals[v] = V3(rowNormal[J]);
                        if (rowNormal[J] == Vec3(0.0)) look.directionless.push_back(v);
                        if (onBorder(I, J)) {
                            look.border.push_back(v);
                            look.borderPoint.push_back(row[J]);
                        }
                    }
                }
            }
        }
    });

    // The strips' looks joined in order.
    Point3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity()), sum(0.0);
    double closest = std::numeric_limits<double>::infinity(), volume = 0.0;
    Vec3 area(0.0);
    std::vector<std::uint32_t>& directionless = work.directionless;
    directionless.clear();
    std::vector<std::uint32_t>& border = work.owner;  // the border's vertices, in order
    border.clear();
    std::vector<Point3>& borderPoint = work.points;  // and where they are
    borderPoint.clear();
    for (const StripLook& look : strips) {
        if (!(look.notFinite == 0.0)) return false;
        lo = glm::min(lo, look.lo);
        hi = glm::max(hi, look.hi);
        sum += look.sum;
        closest = std::min(closest, look.closest);
        volume += look.volume;
        area += look.area;
        directionless.insert(directionless.end(), look.directionless.begin(), look.directionless.end());
        border.insert(border.end(), look.border.begin(), look.border.end());
        borderPoint.insert(borderPoint.end(), look.borderPoint.begin(), look.borderPoint.end());
    }

    // Now the box and the weld distance: no two neighbours and no two
    // border points may be within reach, else meshSurfaceGrid decides.
    Box3 box;
    box.include(lo);
    box.include(hi);
    const double diagonal = glm::length(box.extent());
    if (!std::isfinite(diagonal)) return false;
    out.weldDistance = diagonal > 0.0 ? std::max(params.weldTolerance, 1e-14) * diagonal : 0.0;
    const double reach = diagonal > 0.0 ? out.weldDistance : 1.0;
    if (closest <= 4.0 * reach * reach) return false;
    Welder& welder = work.welder;
    welder.reset(box, reach, border.size());
    for (std::size_t k = 0; k < border.size(); ++k) {
        if (welder.find(borderPoint[k]) != kNone) return false;
        welder.add(borderPoint[k], border[k]);
    }

    out.turned.assign(P, 0);
    out.component.assign(P, 0);
    out.grid.assign(P, {static_cast<std::uint32_t>(N), static_cast<std::uint32_t>(M)});
    out.components = 1;
    out.outwardDecided.assign(1, 0);
    bool turned = false;
    if (params.orient) {
        const Point3 centroid = sum / static_cast<double>(mesh.positions.size());
        const double v = (volume - glm::dot(centroid - o, area)) / 6.0;
        const double size = diagonal;  // the vertices are the samples: the same box
        if (std::abs(v) > 1e-9 * size * size * size) {
            out.outwardDecided[0] = 1;
            turned = v < 0.0;
        }
    }
    std::fill(out.turned.begin(), out.turned.end(), static_cast<std::uint8_t>(turned ? 1 : 0));
    if (turned)
        parallelFor(points, std::size_t(1) << 15, [&](std::size_t v0, std::size_t v1) {
            for (std::size_t v = v0; v < v1; ++v) mesh.normals[v] = -mesh.normals[v];
        });
    emitStripTriangles(mesh, out.trianglePatch, params.uvs, SU, SV, N, M, id, turned);
    finishNormals(mesh, std::vector<WeldedGroup>{}, directionless, turned);
    if (params.uvs) {
        // Each patch's own (u, v), the same block for every patch.
        mesh.uvs.resize(P * N * M);
        std::vector<V2> block;
        gridUvs(block, 1, N, M);
        parallelFor(P, std::max<std::size_t>(1, (std::size_t(1) << 15) / (N * M)), [&](std::size_t p0, std::size_t p1) {
            for (std::size_t p = p0; p < p1; ++p)
                std::copy(block.begin(), block.end(), mesh.uvs.begin() + static_cast<std::ptrdiff_t>(p * N * M));
        });
    }
    return true;
}

/// meshSurface on the surface's own sample grid (see meshSurface): the
/// grid point (I, J) at (u_I, v_J) is one vertex of every patch it lies
/// in, and only the points on the grid's border go through the welder.
/// False, with nothing promised about `out`, where this does not apply
/// and meshPatches of the surface's patches decides: with a tolerance,
/// fewer than 3 samples a side, a knot of multiplicity >= the degree
/// inside, a sample that is not finite, two neighbouring samples within the
/// weld distance, or a seam whose patches run the same way along it.
template <class Real>
bool meshSurfaceGrid(const NurbsSurface& surface, const PatchMeshParams& params, PatchMesh<Real>& out) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    if (params.tolerance || params.samplesU < 3 || params.samplesV < 3 || std::isnan(params.weldTolerance) ||
        std::isnan(params.smoothAngle))
        return false;
    const std::vector<double> endsU = smoothSpanEnds(surface.degreeU, surface.knotsU, surface.domainU());
    const std::vector<double> endsV = smoothSpanEnds(surface.degreeV, surface.knotsV, surface.domainV());
    if (endsU.size() < 2 || endsV.size() < 2) return false;
    const std::size_t SU = endsU.size() - 1, SV = endsV.size() - 1, N = params.samplesU, M = params.samplesV;
    const std::size_t P = SU * SV, WU = SU * (N - 1) + 1, WV = SV * (M - 1) + 1;
    if (N * M > std::numeric_limits<std::uint32_t>::max() / P) return false;
    const std::size_t points = WU * WV;

    // The grid's parameters: span a's samples u_a + (u_a+1 - u_a) i/(N-1),
    // its ends exactly the knots.
    detail::PatchMeshWork& work = out.workspace.work();
    std::vector<double>&gu = work.tu, &gv = work.tv;
    spreadOverSpans(gu, endsU, N);
    spreadOverSpans(gv, endsV, M);
    Point3* const position = work.position.ensure(points);
    Vec3* const normal = work.normal.ensure(points);
    detail::evalGridPoints(surface, gu, gv, position, normal);
    // Its box, and how close two neighbouring points come (one inside).
    Point3 lo = position[0], hi = position[0];
    double notFinite = 0.0;  // stays 0 while every x + y + z is finite
    double closest = std::numeric_limits<double>::infinity();
    for (std::size_t I = 0; I < WU; ++I) {
        const Point3* row = position + I * WV;
        for (std::size_t J = 0; J < WV; ++J) {
            const double sum = row[J].x + row[J].y + row[J].z;
            notFinite += sum - sum;
            lo = glm::min(lo, row[J]);
            hi = glm::max(hi, row[J]);
        }
        if (!(notFinite == 0.0)) return false;
        if (I + 1 == WU) continue;
        if (I > 0)
            for (std::size_t J = 0; J + 1 < WV; ++J) closest = std::min(closest, distance2(row[J], row[J + 1]));
        for (std::size_t J = 1; J + 1 < WV; ++J) closest = std::min(closest, distance2(row[J], row[J + WV]));
    }
    Box3 box;
    box.include(lo);
    box.include(hi);
    clear(out);
    out.turned.assign(P, 0);
    out.component.assign(P, 0);
    out.grid.assign(P, {static_cast<std::uint32_t>(N), static_cast<std::uint32_t>(M)});
    const double diagonal = glm::length(box.extent());
    if (!std::isfinite(diagonal)) return false;
    out.weldDistance = diagonal > 0.0 ? std::max(params.weldTolerance, 1e-14) * diagonal : 0.0;
    const double reach = diagonal > 0.0 ? out.weldDistance : 1.0;
    // Two neighbouring points within reach, one inside: a degenerate
    // parametrisation, which meshPatches welds.
    if (closest <= 4.0 * reach * reach) return false;

    // Vertices in the order meshPatches makes them: patch by patch, row by
    // row, each point at its first patch (the one where it is not on the
    // first row or column, unless that is the grid's own); the border
    // through the welder, each vertex's normals grouped as meshPatches does.
    Welder& welder = work.welder;
    welder.reset(box, reach, 2 * (WU + WV));
    std::uint32_t* const id = work.vertexOf.ensure(points);
    std::uint32_t* const gid = work.groupOf.ensure(points);
    std::vector<std::uint32_t>& firstGroup = work.firstGroup;  // per welded vertex
    firstGroup.clear();
    std::vector<WeldedGroup>& welded = work.welded;
    welded.clear();
    std::vector<std::uint32_t>& directionless = work.directionless;
    directionless.clear();
    BasicMesh<Real>& mesh = out.mesh;
    mesh.positions.reserve(points);
    mesh.normals.reserve(points);
    const double cosSmooth = std::cos(params.smoothAngle);
    Point3 sum(0.0);
    Box3 extent;
    const auto border = [&](std::size_t I, std::size_t J) { return I == 0 || I + 1 == WU || J == 0 || J + 1 == WV; };
    const auto weldBorder = [&](std::size_t g) {
        const Vec3& n = normal[g];
        std::uint32_t local = welder.find(position[g]);
        if (local == kNone) {
            local = static_cast<std::uint32_t>(welder.size());
            welder.add(position[g], static_cast<std::uint32_t>(mesh.positions.size()));
            mesh.positions.push_back(V3(position[g]));
            sum += position[g];
            extent.include(position[g]);
            firstGroup.push_back(kNone);
        }
        id[g] = welder.id(local);
        position[g] = welder.point(local);  // the point now stands at its vertex
        gid[g] = groupNormal(welded, firstGroup[local], n, cosSmooth, mesh);
    };
    for (std::size_t a = 0; a < SU; ++a)
        for (std::size_t b = 0; b < SV; ++b)
            for (std::size_t I = a * (N - 1) + (a > 0 ? 1 : 0); I <= (a + 1) * (N - 1); ++I) {
                std::size_t J = b * (M - 1) + (b > 0 ? 1 : 0);
                const std::size_t end = (b + 1) * (M - 1) + 1;
                if (I == 0 || I + 1 == WU) {
                    for (; J < end; ++J) weldBorder(I * WV + J);
                    continue;
                }
                if (J == 0) weldBorder(I * WV + J++);
                // A run of points inside: vertices and normals of their own.
                const std::size_t stop = end == WV ? end - 1 : end, g0 = I * WV + J, count = stop - J;
                const auto v0 = static_cast<std::uint32_t>(mesh.positions.size());
                const auto n0 = static_cast<std::uint32_t>(mesh.normals.size());
                for (std::size_t k = 0; k < count; ++k) {
                    id[g0 + k] = v0 + static_cast<std::uint32_t>(k);
                    gid[g0 + k] = n0 + static_cast<std::uint32_t>(k);
                    sum += position[g0 + k];
                    extent.include(position[g0 + k]);
                    if (normal[g0 + k] == Vec3(0.0)) directionless.push_back(n0 + static_cast<std::uint32_t>(k));
                }
                appendPoints(mesh.positions, position + g0, count);
                appendPoints(mesh.normals, normal + g0, count);
                if (stop < end) weldBorder(I * WV + stop);
            }

    // Along a seam (the border welded to itself) the patches must run
    // opposite ways, as they do across the knot lines inside: else
    // meshPatches decides. The uses of the edges between welded vertices
    // of two patches, paired through a hash as in meshPatches.
    std::vector<EdgeUse>& uses = work.uses;
    uses.clear();
    const auto patchOf = [&](std::size_t I, std::size_t J) {
        return static_cast<std::uint32_t>(std::min(I / (N - 1), SU - 1) * SV + std::min(J / (M - 1), SV - 1));
    };
    const auto borderUse = [&](std::size_t g0, std::size_t g1, bool b0, bool b1, std::uint32_t p) {
        if (!b0 || !b1) return;
        const std::uint32_t v0 = id[g0], v1 = id[g1];
        if (v0 != v1) uses.push_back({std::min(v0, v1), std::max(v0, v1), p, v0 < v1});
    };
    const Point3 o = box.center();
    double volume = 0.0;
    Vec3 area(0.0);
    for (std::size_t I = 0; I + 1 < WU; ++I)
        for (std::size_t J = 0; J + 1 < WV; ++J) {
            const std::size_t g00 = I * WV + J, g10 = g00 + WV, g11 = g10 + 1, g01 = g00 + 1;
            const bool b00 = border(I, J), b10 = border(I + 1, J), b11 = border(I + 1, J + 1), b01 = border(I, J + 1);
            if (!(b00 || b10 || b11 || b01)) {
                // Four vertices of their own: both triangles at once (see meshPatches).
                const Vec3 A = position[g00] - o, B = position[g10] - o, C = position[g11] - o, D = position[g01] - o;
                volume += glm::dot(A, glm::cross(C, D - B));
                area += glm::cross(C - A, D - B);
                continue;
            }
            const std::uint32_t p = patchOf(I, J);
            for (const std::array<std::size_t, 3>& t :
                 {std::array<std::size_t, 3>{g00, g10, g11}, std::array<std::size_t, 3>{g00, g11, g01}}) {
                const std::uint32_t v0 = id[t[0]], v1 = id[t[1]], v2 = id[t[2]];
                if (v0 == v1 || v1 == v2 || v0 == v2) continue;
                const Vec3 x = position[t[0]] - o, y = position[t[1]] - o, z = position[t[2]] - o;
                volume += glm::dot(x, glm::cross(y, z));
                area += glm::cross(y - x, z - x);
                const auto on = [&](std::size_t g) { return border(g / WV, g % WV); };
                borderUse(t[0], t[1], on(t[0]), on(t[1]), p);
                borderUse(t[1], t[2], on(t[1]), on(t[2]), p);
                borderUse(t[2], t[0], on(t[2]), on(t[0]), p);
            }
        }
    std::vector<EdgeUses>& table = work.edges;
    std::size_t capacity = 16;
    while (capacity < 2 * uses.size()) capacity *= 2;
    table.assign(capacity, EdgeUses{});
    for (std::size_t e = 0; e < uses.size(); ++e) {
        const std::uint64_t key = std::uint64_t{uses[e].lo} << 32 | uses[e].hi;
        std::size_t slot = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & (capacity - 1);
        while (table[slot].count > 0 && table[slot].key != key) slot = (slot + 1) & (capacity - 1);
        EdgeUses& t = table[slot];
        t.key = key;
        if (t.count < 2) t.use[t.count] = static_cast<std::uint32_t>(e);
        ++t.count;
    }
    for (const EdgeUses& t : table)
        if (t.count == 2 && uses[t.use[0]].patch != uses[t.use[1]].patch &&
            uses[t.use[0]].forward == uses[t.use[1]].forward)
            return false;

    // One connected set (N, M >= 3: neighbouring patches share an edge
    // with an end inside), outward by its signed volume about its centroid.
    out.components = 1;
    out.outwardDecided.assign(1, 0);
    bool turned = false;
    if (params.orient) {
        const Point3 centroid = sum / static_cast<double>(mesh.positions.size());
        const double v = (volume - glm::dot(centroid - o, area)) / 6.0;
        const double size = glm::length(extent.extent());
        if (std::abs(v) > 1e-9 * size * size * size) {
            out.outwardDecided[0] = 1;
            turned = v < 0.0;
        }
    }
    std::fill(out.turned.begin(), out.turned.end(), static_cast<std::uint8_t>(turned ? 1 : 0));
    if (turned)
        for (V3& n : mesh.normals) n = -n;

    emitGridTriangles(mesh, out.trianglePatch, params.uvs, SU, SV, N, M, id, gid, turned);
    finishNormals(mesh, welded, directionless, turned);
    if (params.uvs) gridUvs(mesh.uvs, P, N, M);
    return true;
}

}  // namespace

template <class Real>
bool meshSurfaceInto(const NurbsSurface& surface, const PatchMeshParams& params, PatchMesh<Real>& out) {
    if (!validate(surface).ok()) return clear(out);
    if (meshSurfaceStrips(surface, params, out) || meshSurfaceGrid(surface, params, out)) return true;
    const std::vector<BezierPatch> patches = decomposeToBezierPatches(surface);
    return meshPatchesInto<Real>(Span<const BezierPatch>(patches.data(), patches.size()), params, out);
}

template <class Real>
std::optional<PatchMesh<Real>> meshSurface(const NurbsSurface& surface, const PatchMeshParams& params) {
    PatchMesh<Real> out;
    if (!meshSurfaceInto(surface, params, out)) return std::nullopt;
    return out;
}

template std::optional<PatchMesh<float>> meshPatches<float>(Span<const BezierPatch>, const PatchMeshParams&);
template std::optional<PatchMesh<double>> meshPatches<double>(Span<const BezierPatch>, const PatchMeshParams&);
template std::optional<PatchMesh<float>> meshSurface<float>(const NurbsSurface&, const PatchMeshParams&);
template std::optional<PatchMesh<double>> meshSurface<double>(const NurbsSurface&, const PatchMeshParams&);

template bool meshPatchesInto<float>(Span<const BezierPatch>, const PatchMeshParams&, PatchMesh<float>&);
template bool meshPatchesInto<double>(Span<const BezierPatch>, const PatchMeshParams&, PatchMesh<double>&);
template bool meshSurfaceInto<float>(const NurbsSurface&, const PatchMeshParams&, PatchMesh<float>&);
template bool meshSurfaceInto<double>(const NurbsSurface&, const PatchMeshParams&, PatchMesh<double>&);

}  // namespace swept
