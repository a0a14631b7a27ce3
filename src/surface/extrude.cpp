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
    mesh.positions.reserve(2 * total);
    const auto depth = static_cast<Real>(params.depth);

    for (std::size_t k = 0; k < loops.size(); ++k) {
        const std::vector<CurveSample>& loop = loops[k];
        const std::vector<Point2>& polygon = polygons[k];
        const std::size_t n = loop.size();
        // Which side the material is on: just left of the middle of the
        // contour's longest edge, under the rule.
        std::size_t longest = 0;
        double length = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double d = glm::length(polygon[(i + 1) % n] - polygon[i]);
            if (d > length) length = d, longest = i;
        }
        const Point2 a = polygon[longest], b = polygon[(longest + 1) % n];
        const Point2 left = Point2(a.y - b.y, b.x - a.x) / length;
        const Point2 probe = 0.5 * (a + b) + (1e-4 * length) * left;
        const bool facesRight = filledBy(params.rule, windingNumber(all, probe));
        // The wall's normal at a tangent: the side it faces.
        const auto wallNormal = [&](const Vec3& t) {
            const Vec3 right(t.y, -t.x, 0.0);
            return V3(facesRight ? right : -right);
        };

        const auto bottom = static_cast<std::uint32_t>(mesh.positions.size());
        const auto top = static_cast<std::uint32_t>(bottom + n);
        for (const CurveSample& s : loop) mesh.positions.push_back(V3(Real(s.position.x), Real(s.position.y), Real(0)));
        for (const CurveSample& s : loop) mesh.positions.push_back(V3(Real(s.position.x), Real(s.position.y), depth));
        // A normal leaving each sample and one arriving (the same one unless
        // the contour turns a corner there).
        std::vector<std::uint32_t> leaving(n), arriving(n);
        for (std::size_t i = 0; i < n; ++i) {
            leaving[i] = static_cast<std::uint32_t>(mesh.normals.size());
            mesh.normals.push_back(wallNormal(loop[i].tangent));
            arriving[i] = leaving[i];
            if (loop[i].tangentIn != loop[i].tangent) {
                arriving[i] = static_cast<std::uint32_t>(mesh.normals.size());
                mesh.normals.push_back(wallNormal(loop[i].tangentIn));
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t j = (i + 1) % n;
            const std::uint32_t bi = bottom + std::uint32_t(i), bj = bottom + std::uint32_t(j);
            const std::uint32_t ti = top + std::uint32_t(i), tj = top + std::uint32_t(j);
            const std::uint32_t ni = leaving[i], nj = arriving[j];
            if (facesRight) {
                mesh.indices.insert(mesh.indices.end(), {bi, bj, tj, bi, tj, ti});
                mesh.normalIndices.insert(mesh.normalIndices.end(), {ni, nj, nj, ni, nj, ni});
            } else {
                mesh.indices.insert(mesh.indices.end(), {bi, tj, bj, bi, ti, tj});
                mesh.normalIndices.insert(mesh.normalIndices.end(), {ni, nj, nj, ni, ni, nj});
            }
        }
    }

    if (!params.caps || loops.empty()) return out;
    const std::optional<PlanarFill> fill = fillContours(all, params.rule);
    if (!fill) return out;
    // The fill's points: every contour's in order (the walls' rings), then
    // any crossing, which gets a vertex of its own at both ends.
    std::vector<std::uint32_t> atBottom(fill->points.size()), atTop(fill->points.size());
    std::uint32_t ring = 0;
    std::size_t p = 0;
    for (const auto& loop : loops) {
        for (std::size_t i = 0; i < loop.size(); ++i, ++p) {
            atBottom[p] = ring + std::uint32_t(i);
            atTop[p] = ring + std::uint32_t(loop.size() + i);
        }
        ring += std::uint32_t(2 * loop.size());
    }
    for (; p < fill->points.size(); ++p) {
        const Point2& q = fill->points[p];
        atBottom[p] = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(V3(Real(q.x), Real(q.y), Real(0)));
        atTop[p] = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(V3(Real(q.x), Real(q.y), depth));
    }
    const auto down = static_cast<std::uint32_t>(mesh.normals.size());
    mesh.normals.push_back(V3(Real(0), Real(0), Real(-1)));
    const auto up = static_cast<std::uint32_t>(mesh.normals.size());
    mesh.normals.push_back(V3(Real(0), Real(0), Real(1)));
    for (std::size_t t = 0; t + 2 < fill->triangles.size(); t += 3) {
        const std::uint32_t a = fill->triangles[t], b = fill->triangles[t + 1], c = fill->triangles[t + 2];
        mesh.indices.insert(mesh.indices.end(), {atBottom[a], atBottom[c], atBottom[b], atTop[a], atTop[b], atTop[c]});
        mesh.normalIndices.insert(mesh.normalIndices.end(), {down, down, down, up, up, up});
    }
    out.closed = fill->points.size() == total;
    return out;
}

template SurfaceMesh<float> extrudeContours<float>(Span<const std::vector<CurveSample>>, const ExtrudeParams&);
template SurfaceMesh<double> extrudeContours<double>(Span<const std::vector<CurveSample>>, const ExtrudeParams&);

}  // namespace swept
