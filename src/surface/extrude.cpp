#include "swept/surface/extrude.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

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

}  // namespace

bool filledOnLeft(Span<const std::vector<Point2>> contours, std::size_t k, FillRule rule) noexcept {
    // Just left of the middle of the contour's longest edge.
    const std::vector<Point2>& polygon = contours[k];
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
    return filledBy(rule, windingNumber(contours, probe));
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
        const bool facesRight = filledOnLeft(all, k, params.rule);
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
    const auto cap = [&](const std::vector<std::vector<Point2>>& outlines,
                         const std::vector<std::vector<std::uint32_t>>& rings, Real z, bool up) {
        const std::optional<PlanarFill> fill =
            fillContours(Span<const std::vector<Point2>>(outlines.data(), outlines.size()), params.rule);
        if (!fill) return false;
        std::vector<std::uint32_t> at;
        for (const std::vector<std::uint32_t>& r : rings) at.insert(at.end(), r.begin(), r.end());
        const std::size_t given = at.size();
        for (std::size_t p = given; p < fill->points.size(); ++p) {
            at.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
            mesh.positions.push_back(V3(Real(fill->points[p].x), Real(fill->points[p].y), z));
        }
        const auto normal = static_cast<std::uint32_t>(mesh.normals.size());
        mesh.normals.push_back(V3(Real(0), Real(0), Real(up ? 1 : -1)));
        for (std::size_t t = 0; t + 2 < fill->triangles.size(); t += 3) {
            const std::uint32_t a = fill->triangles[t], b = fill->triangles[t + 1], c = fill->triangles[t + 2];
            if (up)
                mesh.indices.insert(mesh.indices.end(), {at[a], at[b], at[c]});
            else
                mesh.indices.insert(mesh.indices.end(), {at[a], at[c], at[b]});
            mesh.normalIndices.insert(mesh.normalIndices.end(), {normal, normal, normal});
        }
        return fill->points.size() == given;
    };
    const bool bottomClosed = cap(polygons, bottomRings, bottomZ, false);
    const bool topClosed = cap(bevel > 0.0 ? insets : polygons, capRings, topZ, true);
    out.closed = bottomClosed && topClosed;
    return out;
}

template SurfaceMesh<float> extrudeContours<float>(Span<const std::vector<CurveSample>>, const ExtrudeParams&);
template SurfaceMesh<double> extrudeContours<double>(Span<const std::vector<CurveSample>>, const ExtrudeParams&);

}  // namespace swept
