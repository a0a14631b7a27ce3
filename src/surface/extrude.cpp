#include "swept/surface/extrude.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

namespace swept {

int windingNumber(Span<const std::vector<Point2>> contours, const Point2& p) noexcept {
    // Crossings of the ray from p along +x, signed by the edge's direction
    // (Sunday's form: an upward edge with p on its left counts +1, a
    // downward one with p on its right -1).
    int w = 0;
    for (const std::vector<Point2>& c : contours)
        for (std::size_t i = 0; i < c.size(); ++i) {
            const Point2& a = c[i];
            const Point2& b = c[(i + 1) % c.size()];
            const double side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
            if (a.y <= p.y) {
                if (b.y > p.y && side > 0.0) ++w;
            } else if (b.y <= p.y && side < 0.0) {
                --w;
            }
        }
    return w;
}

namespace {

/// A contour without repeated points, its closing sample or the samples
/// inside straight stretches: where a sample repeats the one before, the
/// two become one that arrives as the first did and leaves as the second
/// does.
std::vector<CurveSample> distinctLoop(const std::vector<CurveSample>& contour) {
    std::vector<CurveSample> loop;
    for (const CurveSample& s : contour) {
        if (!loop.empty() && loop.back().position == s.position) {
            loop.back().tangent = s.tangent;
            continue;
        }
        loop.push_back(s);
    }
    if (loop.size() > 1 && loop.back().position == loop.front().position) {
        loop.front().tangentIn = loop.back().tangentIn;
        loop.pop_back();
    }
    // Samples inside a straight stretch (a line piece sampled STEPS times)
    // add nothing to the wall and give the caps' triangulation three points
    // on a line, which it may join into a triangle of no area: dropped.
    const auto straight = [&](std::size_t i) {
        const std::size_t n = loop.size();
        const Vec3 a = loop[i].position - loop[(i + n - 1) % n].position;
        const Vec3 b = loop[(i + 1) % n].position - loop[i].position;
        const double cross = a.x * b.y - a.y * b.x;
        return std::abs(cross) <= 1e-12 * glm::length(a) * glm::length(b) && glm::dot(a, b) > 0.0 &&
               loop[i].tangentIn == loop[i].tangent;
    };
    std::vector<CurveSample> kept;
    for (std::size_t i = 0; i < loop.size(); ++i)
        if (loop.size() <= 3 || !straight(i)) kept.push_back(loop[i]);
    return kept.size() >= 3 ? kept : loop;
}

bool filledBy(FillRule rule, int winding) noexcept {
    return rule == FillRule::NonZero ? winding != 0 : (winding % 2) != 0;
}

/// The crossing of two of the contours' edges nearest to `near` (a point
/// the tessellator found there), computed from those edges: libtess's
/// points stray from them by up to about 1e-8 of their size, enough to
/// turn a point on an axis-parallel edge into a sliver's corner once
/// rounded to float. An edge along an axis keeps its coordinate exactly.
Point2 exactCrossing(const std::vector<std::vector<Point2>>& contours, const Point2& near) {
    struct Edge {
        Point2 a, b;
        double distance;
    };
    Edge best[2] = {{near, near, INFINITY}, {near, near, INFINITY}};
    for (const std::vector<Point2>& c : contours)
        for (std::size_t i = 0; i < c.size(); ++i) {
            const Point2 a = c[i], b = c[(i + 1) % c.size()];
            const Point2 d = b - a;
            const double length2 = glm::dot(d, d);
            if (!(length2 > 0.0)) continue;
            const double t = std::clamp(glm::dot(near - a, d) / length2, 0.0, 1.0);
            const double distance = glm::length(a + t * d - near);
            if (distance < best[0].distance) {
                best[1] = best[0];
                best[0] = {a, b, distance};
            } else if (distance < best[1].distance) {
                best[1] = {a, b, distance};
            }
        }
    if (!(best[1].distance < INFINITY)) return near;
    const Point2 d0 = best[0].b - best[0].a, d1 = best[1].b - best[1].a;
    const double det = d0.x * d1.y - d0.y * d1.x;
    const double size = std::max({glm::length(d0), glm::length(d1), 1e-300});
    if (!(std::abs(det) > 1e-12 * size * size)) return near;  // parallel: keep libtess's point
    const Point2 w = best[1].a - best[0].a;
    const double t = (w.x * d1.y - w.y * d1.x) / det;
    Point2 q = best[0].a + t * d0;
    // Along an axis the line's own coordinate, exactly.
    if (d0.x == 0.0) q.x = best[0].a.x;
    if (d0.y == 0.0) q.y = best[0].a.y;
    if (d1.x == 0.0) q.x = best[1].a.x;
    if (d1.y == 0.0) q.y = best[1].a.y;
    return glm::length(q - near) <= 1e-6 * size ? q : near;
}

/// Where contours of one cluster cross or overlap (two glyphs kerned into
/// each other, an accent on its letter), their walls would pass through
/// each other: such a cluster's contours are replaced by the outline of
/// the region they fill (regionBoundary), each of its points the sample it
/// was, turned to run the way the outline does, and each crossing a corner
/// between the two edges that meet there. Clusters without crossings stay
/// as they are.
/// Returns whether any cluster (`members`: the contours of each) was
/// replaced.
bool mergeCrossings(std::vector<std::vector<CurveSample>>& loops, std::vector<std::vector<Point2>>& polygons,
                    const std::vector<std::vector<std::size_t>>& members, FillRule rule) {
    std::vector<bool> replaced(loops.size(), false);
    std::vector<std::vector<CurveSample>> added;
    std::vector<std::vector<Point2>> group;
    std::vector<const CurveSample*> sampleOf;
    std::vector<std::uint32_t> successor, predecessor;  // of each point on its own contour
    for (const std::vector<std::size_t>& m : members) {
        if (m.size() < 2) continue;
        group.clear();
        sampleOf.clear();
        successor.clear();
        predecessor.clear();
        for (const std::size_t k : m) {
            group.push_back(polygons[k]);
            const auto first = static_cast<std::uint32_t>(sampleOf.size());
            const auto n = static_cast<std::uint32_t>(loops[k].size());
            for (std::uint32_t i = 0; i < n; ++i) {
                sampleOf.push_back(&loops[k][i]);
                successor.push_back(first + (i + 1) % n);
                predecessor.push_back(first + (i + n - 1) % n);
            }
        }
        const std::optional<PlanarBoundary> boundary =
            regionBoundary(Span<const std::vector<Point2>>(group.data(), group.size()), rule);
        if (!boundary) continue;
        // Nothing crosses, touches or overlaps where the outline is the
        // contours themselves: as many loops, every point on one, none added.
        std::size_t onLoops = 0;
        for (const std::vector<std::uint32_t>& ids : boundary->loops) onLoops += ids.size();
        if (boundary->points.size() == sampleOf.size() && boundary->loops.size() == m.size() &&
            onLoops == sampleOf.size())
            continue;
        for (const std::size_t k : m) replaced[k] = true;
        for (const std::vector<std::uint32_t>& loopIds : boundary->loops) {
            // Points the outline passes twice in a row (a crossing at a
            // contour's own point) count once.
            std::vector<std::uint32_t> ids;
            for (const std::uint32_t id : loopIds)
                if (ids.empty() || boundary->points[id] != boundary->points[ids.back()]) ids.push_back(id);
            while (ids.size() > 1 && boundary->points[ids.back()] == boundary->points[ids.front()]) ids.pop_back();
            // Points on a straight stretch of the outline (where it runs
            // along another contour's side past a corner of it) add nothing
            // to a wall, and give the caps three points on a line.
            for (bool dropped = true; dropped && ids.size() > 3;) {
                dropped = false;
                for (std::size_t i = 0; i < ids.size() && ids.size() > 3; ++i) {
                    const Point2 a = boundary->points[ids[(i + ids.size() - 1) % ids.size()]];
                    const Point2 b = boundary->points[ids[i]], c = boundary->points[ids[(i + 1) % ids.size()]];
                    const Point2 u = b - a, v = c - b;
                    const double cross = u.x * v.y - u.y * v.x;
                    if (std::abs(cross) > 1e-12 * glm::length(u) * glm::length(v) || glm::dot(u, v) <= 0.0) continue;
                    ids.erase(ids.begin() + std::ptrdiff_t(i));
                    dropped = true;
                }
            }
            const std::size_t n = ids.size();
            if (n < 3) continue;
            std::vector<CurveSample> loop;
            for (std::size_t i = 0; i < n; ++i) {
                const Point2 p = boundary->points[ids[i]];
                const Point2 before = boundary->points[ids[(i + n - 1) % n]],
                             after = boundary->points[ids[(i + 1) % n]];
                CurveSample c;
                if (ids[i] < sampleOf.size()) {
                    c = *sampleOf[ids[i]];
                    // Whether the outline runs the contour's way here: by
                    // its neighbours on the contour, else (between two
                    // crossings) by the tangents.
                    const std::uint32_t next = ids[(i + 1) % n], previous = ids[(i + n - 1) % n];
                    bool backwards = glm::dot(Vec3(after - before, 0.0), c.tangent + c.tangentIn) < 0.0;
                    if (next == successor[ids[i]] || previous == predecessor[ids[i]]) backwards = false;
                    if (next == predecessor[ids[i]] || previous == successor[ids[i]]) backwards = true;
                    if (backwards) {  // the outline runs the other way
                        const Vec3 in = c.tangentIn;
                        c.tangentIn = -c.tangent;
                        c.tangent = -in;
                    }
                    // Where the outline leaves the contour here (onto
                    // another one lying along it), the edge's own direction
                    // is the tangent on that side: a corner.
                    const Vec3 in = Vec3(glm::normalize(p - before), 0.0), out = Vec3(glm::normalize(after - p), 0.0);
                    if (glm::dot(in, c.tangentIn) < 0.5) c.tangentIn = in;
                    if (glm::dot(out, c.tangent) < 0.5) c.tangent = out;
                } else {
                    const Point2 q = exactCrossing(group, p);
                    c.position = Point3(q, 0.0);
                    c.tangentIn = Vec3(glm::normalize(q - before), 0.0);
                    c.tangent = Vec3(glm::normalize(after - q), 0.0);
                }
                loop.push_back(c);
            }
            added.push_back(std::move(loop));
        }
    }
    if (added.empty()) return false;
    std::vector<std::vector<CurveSample>> keptLoops;
    std::vector<std::vector<Point2>> keptPolygons;
    for (std::size_t k = 0; k < loops.size(); ++k) {
        if (replaced[k]) continue;
        keptLoops.push_back(std::move(loops[k]));
        keptPolygons.push_back(std::move(polygons[k]));
    }
    for (std::vector<CurveSample>& loop : added) {
        std::vector<Point2> polygon;
        for (const CurveSample& c : loop) polygon.emplace_back(c.position.x, c.position.y);
        keptLoops.push_back(std::move(loop));
        keptPolygons.push_back(std::move(polygon));
    }
    loops = std::move(keptLoops);
    polygons = std::move(keptPolygons);
    return true;
}

/// The contours of each cluster of the index (WindingIndex::clusters), in
/// the order of their numbers.
std::vector<std::vector<std::size_t>> clusterMembers(const WindingIndex& index) {
    const std::vector<std::uint32_t> cluster = index.clusters();
    std::vector<std::vector<std::size_t>> members;
    for (std::size_t k = 0; k < cluster.size(); ++k) {
        if (cluster[k] >= members.size()) members.resize(cluster[k] + 1);
        members[cluster[k]].push_back(k);
    }
    return members;
}

}  // namespace

WindingIndex::WindingIndex(Span<const std::vector<Point2>> contours) : contours_(contours) {
    bounds_.reserve(contours.size());
    Point2 lo(INFINITY), hi(-INFINITY);
    for (const std::vector<Point2>& c : contours) {
        Bounds b{Point2(INFINITY), Point2(-INFINITY)};
        for (const Point2& p : c) b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
        if (!c.empty()) lo = glm::min(lo, b.lo), hi = glm::max(hi, b.hi);
        bounds_.push_back(b);
    }
    if (contours.size() == 0 || !(hi.x >= lo.x) || !(hi.y >= lo.y)) return;
    // About as many cells as contours, square ones over the whole box.
    const Point2 extent = hi - lo;
    const double area = std::max(extent.x * extent.y, 1e-300);
    cell_ = std::max({std::sqrt(area / double(contours.size())), extent.x / 4096.0, extent.y / 4096.0, 1e-300});
    columns_ = std::size_t(extent.x / cell_) + 1;
    rows_ = std::size_t(extent.y / cell_) + 1;
    origin_ = lo;
    const auto cellsOf = [&](const Bounds& b, auto&& visit) {
        const std::size_t x0 = std::size_t((b.lo.x - lo.x) / cell_), x1 = std::size_t((b.hi.x - lo.x) / cell_);
        const std::size_t y0 = std::size_t((b.lo.y - lo.y) / cell_), y1 = std::size_t((b.hi.y - lo.y) / cell_);
        for (std::size_t y = y0; y <= std::min(y1, rows_ - 1); ++y)
            for (std::size_t x = x0; x <= std::min(x1, columns_ - 1); ++x) visit(y * columns_ + x);
    };
    // Counted, then filled: each cell's contours in one array.
    start_.assign(columns_ * rows_ + 1, 0);
    for (const Bounds& b : bounds_)
        if (b.lo.x <= b.hi.x) cellsOf(b, [&](std::size_t c) { ++start_[c + 1]; });
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    entries_.resize(start_.back());
    std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < bounds_.size(); ++k)
        if (bounds_[k].lo.x <= bounds_[k].hi.x)
            cellsOf(bounds_[k], [&](std::size_t c) { entries_[next[c]++] = static_cast<std::uint32_t>(k); });
}

int WindingIndex::operator()(const Point2& p) const noexcept {
    if (columns_ == 0 || !(p.x >= origin_.x) || !(p.y >= origin_.y)) return 0;
    const std::size_t x = std::size_t((p.x - origin_.x) / cell_), y = std::size_t((p.y - origin_.y) / cell_);
    if (x >= columns_ || y >= rows_) return 0;
    // A contour winds about p only if its box holds p, and then the cell
    // of p lists it.
    int w = 0;
    const std::size_t c = y * columns_ + x;
    for (std::uint32_t e = start_[c]; e < start_[c + 1]; ++e) {
        const std::uint32_t k = entries_[e];
        const Bounds& b = bounds_[k];
        if (p.x < b.lo.x || p.x > b.hi.x || p.y < b.lo.y || p.y > b.hi.y) continue;
        w += windingNumber(Span<const std::vector<Point2>>(&contours_[k], 1), p);
    }
    return w;
}

std::vector<std::uint32_t> WindingIndex::clusters() const {
    // Union-find over the pairs of polylines listed in one cell whose boxes
    // overlap: two boxes that overlap share a cell.
    std::vector<std::uint32_t> parent(bounds_.size());
    for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = static_cast<std::uint32_t>(k);
    const auto root = [&](std::uint32_t k) {
        while (parent[k] != k) k = parent[k] = parent[parent[k]];
        return k;
    };
    for (std::size_t c = 0; c + 1 < start_.size(); ++c)
        for (std::uint32_t e = start_[c]; e < start_[c + 1]; ++e)
            for (std::uint32_t f = e + 1; f < start_[c + 1]; ++f) {
                const Bounds &a = bounds_[entries_[e]], &b = bounds_[entries_[f]];
                if (a.hi.x < b.lo.x || b.hi.x < a.lo.x || a.hi.y < b.lo.y || b.hi.y < a.lo.y) continue;
                const std::uint32_t ra = root(entries_[e]), rb = root(entries_[f]);
                if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
            }
    std::vector<std::uint32_t> number(bounds_.size(), 0xffffffffu), out(bounds_.size());
    std::uint32_t next = 0;
    for (std::size_t k = 0; k < bounds_.size(); ++k) {
        const std::uint32_t r = root(static_cast<std::uint32_t>(k));
        if (number[r] == 0xffffffffu) number[r] = next++;
        out[k] = number[r];
    }
    return out;
}

bool filledOnLeft(const WindingIndex& index, std::size_t k, FillRule rule) noexcept {
    // Just left of the middle of the contour's longest edge.
    const std::vector<Point2>& polygon = index.contours()[k];
    const std::size_t n = polygon.size();
    std::size_t longest = 0;
    double length = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = glm::length(polygon[(i + 1) % n] - polygon[i]);
        if (d > length) length = d, longest = i;
    }
    if (!(length > 0.0)) return false;
    const Point2 a = polygon[longest], b = polygon[(longest + 1) % n];
    const Point2 left = Point2(a.y - b.y, b.x - a.x) / length;
    const Point2 probe = 0.5 * (a + b) + (1e-4 * length) * left;
    return filledBy(rule, index(probe));
}

template <class Real>
SurfaceMesh<Real> extrudeContours(Span<const std::vector<CurveSample>> contours, const ExtrudeParams& params) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    SurfaceMesh<Real> out;
    std::vector<std::vector<CurveSample>> loops;
    std::vector<std::vector<Point2>> polygons;
    for (const std::vector<CurveSample>& c : contours) {
        std::vector<CurveSample> loop = distinctLoop(c);
        if (loop.size() < 3) continue;
        std::vector<Point2> polygon;
        for (const CurveSample& s : loop) polygon.emplace_back(s.position.x, s.position.y);
        loops.push_back(std::move(loop));
        polygons.push_back(std::move(polygon));
    }
    // The index and the clusters of the contours, found again only where
    // crossing contours were merged into new ones.
    std::optional<WindingIndex> index(std::in_place, Span<const std::vector<Point2>>(polygons.data(), polygons.size()));
    std::vector<std::vector<std::size_t>> members = clusterMembers(*index);
    if (mergeCrossings(loops, polygons, members, params.rule)) {
        index.emplace(Span<const std::vector<Point2>>(polygons.data(), polygons.size()));
        members = clusterMembers(*index);
    }
    const WindingIndex& winding = *index;
    auto& mesh = out.mesh;
    const Span<const std::vector<Point2>> all(polygons.data(), polygons.size());
    std::size_t total = 0;
    for (const auto& l : loops) total += l.size();
    const double bevel = params.bevel > 0.0 && params.bevel < params.depth ? params.bevel : 0.0;
    mesh.positions.reserve((bevel > 0.0 ? 3 : 2) * total);
    const auto bottomZ = static_cast<Real>(params.base);
    const auto wallTop = static_cast<Real>(params.base + params.depth - bevel);
    const auto topZ = static_cast<Real>(params.base + params.depth);
    // Each loop's rings of vertices, one per sample: the bottom, the wall's
    // top and, with a bevel, the top cap's outline moved into the material
    // (where samples' moved points fold over each other, they share one).
    // The caps' outlines: the polygons, or the moved ones, with their
    // vertices.
    std::vector<std::vector<std::uint32_t>> bottomRings(loops.size()), capRings(loops.size());
    std::vector<std::vector<Point2>> insets(bevel > 0.0 ? loops.size() : 0);

    for (std::size_t k = 0; k < loops.size(); ++k) {
        const std::vector<CurveSample>& loop = loops[k];
        const std::vector<Point2>& polygon = polygons[k];
        const std::size_t n = loop.size();
        const bool facesRight = filledOnLeft(winding, k, params.rule);
        // The wall's outward normal in the plane at a tangent: the side it faces.
        const auto outward = [&](const Vec3& t) {
            const Point2 right = glm::normalize(Point2(t.y, -t.x));
            return facesRight ? right : -right;
        };
        const auto ring = [&](Real z) {
            std::vector<std::uint32_t> r(n);
            for (std::size_t i = 0; i < n; ++i) {
                r[i] = static_cast<std::uint32_t>(mesh.positions.size());
                mesh.positions.push_back(V3(Real(polygon[i].x), Real(polygon[i].y), z));
            }
            return r;
        };
        bottomRings[k] = ring(bottomZ);
        const std::vector<std::uint32_t> top = ring(wallTop);
        capRings[k] = top;
        // A normal leaving each sample and one arriving (the same one unless
        // the contour turns a corner there): the wall's, and the bevel's,
        // which leans 45 degrees up from it.
        const auto slot = [&](const Point2& n2, double up) {
            mesh.normals.push_back(V3(glm::normalize(Vec3(n2, up))));
            return static_cast<std::uint32_t>(mesh.normals.size() - 1);
        };
        std::vector<std::uint32_t> leaving(n), arriving(n), bevelLeaving(n), bevelArriving(n);
        for (std::size_t i = 0; i < n; ++i) {
            const bool corner = loop[i].tangentIn != loop[i].tangent;
            const Point2 away = outward(loop[i].tangent), awayIn = outward(loop[i].tangentIn);
            leaving[i] = slot(away, 0.0);
            arriving[i] = corner ? slot(awayIn, 0.0) : leaving[i];
            if (bevel > 0.0) {
                bevelLeaving[i] = slot(away, 1.0);
                bevelArriving[i] = corner ? slot(awayIn, 1.0) : bevelLeaving[i];
            }
        }
        // Quads between two rings, facing out of the material; where the
        // upper ring's two corners are one vertex, a triangle.
        const auto band = [&](const std::vector<std::uint32_t>& lower, const std::vector<std::uint32_t>& upper,
                              const std::vector<std::uint32_t>& from, const std::vector<std::uint32_t>& to) {
            for (std::size_t i = 0; i < n; ++i) {
                const std::size_t j = (i + 1) % n;
                const std::uint32_t bi = lower[i], bj = lower[j], ti = upper[i], tj = upper[j];
                const std::uint32_t ni = from[i], nj = to[j];
                if (facesRight) {
                    mesh.indices.insert(mesh.indices.end(), {bi, bj, tj});
                    mesh.normalIndices.insert(mesh.normalIndices.end(), {ni, nj, nj});
                    if (ti == tj) continue;
                    mesh.indices.insert(mesh.indices.end(), {bi, tj, ti});
                    mesh.normalIndices.insert(mesh.normalIndices.end(), {ni, nj, ni});
                } else {
                    mesh.indices.insert(mesh.indices.end(), {bi, tj, bj});
                    mesh.normalIndices.insert(mesh.normalIndices.end(), {ni, nj, nj});
                    if (ti == tj) continue;
                    mesh.indices.insert(mesh.indices.end(), {bi, ti, tj});
                    mesh.normalIndices.insert(mesh.normalIndices.end(), {ni, ni, nj});
                }
            }
        };
        band(bottomRings[k], top, leaving, arriving);
        if (bevel == 0.0) continue;
        // The bevel: each sample moved by the bevel into the material, along
        // its normal, or at a corner to where the two sides' offset lines
        // meet (p + b (n1 + n2) / (1 + n1 . n2)), at most 4 b away.
        struct Moved {
            Point2 q;
            std::size_t first, last;  ///< the samples moved here
        };
        std::vector<Moved> moved;
        for (std::size_t i = 0; i < n; ++i) {
            const Point2 n1 = -outward(loop[i].tangentIn), n2 = -outward(loop[i].tangent);
            const Point2 miter = (n1 + n2) / std::max(1.0 + glm::dot(n1, n2), 1.0 / 8.0);
            moved.push_back({polygon[i] + bevel * miter, i, i});
        }
        // Beside a convex corner (or across a narrow part) moved points can
        // pass each other: an edge of the moved outline that runs against
        // its sample's edge has folded, and its two ends become one point,
        // their middle, until no edge runs backwards.
        for (bool folded = true; folded && moved.size() >= 3;) {
            folded = false;
            for (std::size_t a = 0; a < moved.size() && moved.size() >= 3; ++a) {
                const std::size_t b = (a + 1) % moved.size();
                const Point2 along = polygon[moved[b].first] - polygon[moved[a].last];
                if (glm::dot(moved[b].q - moved[a].q, along) > 0.0) continue;
                moved[a].q = 0.5 * (moved[a].q + moved[b].q);
                moved[a].last = moved[b].last;  // across the loop's start where b is 0
                moved.erase(moved.begin() + std::ptrdiff_t(b));
                folded = true;
            }
        }
        std::vector<std::uint32_t> inset(n), outline;
        for (const Moved& m : moved) {
            const auto v = static_cast<std::uint32_t>(mesh.positions.size());
            mesh.positions.push_back(V3(Real(m.q.x), Real(m.q.y), topZ));
            for (std::size_t i = m.first;; i = (i + 1) % n) {
                inset[i] = v;
                if (i == m.last) break;
            }
            insets[k].push_back(m.q);
            outline.push_back(v);
        }
        band(top, inset, bevelLeaving, bevelArriving);
        capRings[k] = std::move(outline);
    }

    if (!params.caps || loops.empty()) return out;
    // The caps share the rings' vertices: the fill's points are every
    // outline's in order, then any crossing, which gets a vertex of its own.
    // Each cluster of contours (boxes overlapping) is filled on its own: a
    // page of letters as many small fills, not one of the whole page.
    const auto cap = [&](const std::vector<std::vector<Point2>>& outlines,
                         const std::vector<std::vector<std::uint32_t>>& rings, Real z, bool up) {
        const auto normal = static_cast<std::uint32_t>(mesh.normals.size());
        mesh.normals.push_back(V3(Real(0), Real(0), Real(up ? 1 : -1)));
        bool closed = true;
        std::vector<std::vector<Point2>> group;
        std::vector<std::uint32_t> at;
        for (const std::vector<std::size_t>& m : members) {
            group.clear();
            at.clear();
            for (const std::size_t k : m) {
                group.push_back(outlines[k]);
                at.insert(at.end(), rings[k].begin(), rings[k].end());
            }
            const std::optional<PlanarFill> fill =
                fillContours(Span<const std::vector<Point2>>(group.data(), group.size()), params.rule);
            if (!fill) {
                closed = false;
                continue;
            }
            const std::size_t given = at.size();
            for (std::size_t p = given; p < fill->points.size(); ++p) {
                at.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
                mesh.positions.push_back(V3(Real(fill->points[p].x), Real(fill->points[p].y), z));
            }
            for (std::size_t t = 0; t + 2 < fill->triangles.size(); t += 3) {
                const std::uint32_t a = fill->triangles[t], b = fill->triangles[t + 1], c = fill->triangles[t + 2];
                if (up)
                    mesh.indices.insert(mesh.indices.end(), {at[a], at[b], at[c]});
                else
                    mesh.indices.insert(mesh.indices.end(), {at[a], at[c], at[b]});
                mesh.normalIndices.insert(mesh.normalIndices.end(), {normal, normal, normal});
            }
            closed = closed && fill->points.size() == given;
        }
        return closed;
    };
    const bool bottomClosed = cap(polygons, bottomRings, bottomZ, false);
    const bool topClosed = cap(bevel > 0.0 ? insets : polygons, capRings, topZ, true);
    out.closed = bottomClosed && topClosed;
    return out;
}

template SurfaceMesh<float> extrudeContours<float>(Span<const std::vector<CurveSample>>, const ExtrudeParams&);
template SurfaceMesh<double> extrudeContours<double>(Span<const std::vector<CurveSample>>, const ExtrudeParams&);

}  // namespace swept
