#include "swept/surface/cap.h"

#include <GL/glu.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <unordered_map>

namespace swept {

namespace {

/// What the tessellator's callbacks build.
struct FillState {
    PlanarFill fill;
    std::deque<std::uint32_t> ids;  ///< one per point, at addresses libtess keeps
    std::deque<std::array<GLdouble, 3>> coords;
    std::uint32_t corner[3] = {0, 0, 0};
    int corners = 0;
    bool failed = false;
    /// In boundary mode (GLU_TESS_BOUNDARY_ONLY) the loops, one per begin.
    std::vector<std::vector<std::uint32_t>>* loops = nullptr;

    std::uint32_t* addPoint(const Point2& p) {
        ids.push_back(static_cast<std::uint32_t>(fill.points.size()));
        fill.points.push_back(p);
        coords.push_back({p.x, p.y, 0.0});
        return &ids.back();
    }
};

// The callbacks take the polygon data last (the *_DATA forms), so no state
// is global. GLU declares them as void (*)(), which the casts below name.
void GLAPIENTRY onBegin(GLenum, void* data) {
    FillState& s = *static_cast<FillState*>(data);
    s.corners = 0;
    if (s.loops) s.loops->emplace_back();
}

void GLAPIENTRY onVertex(void* vertex, void* data) {
    FillState& s = *static_cast<FillState*>(data);
    if (s.loops) {
        s.loops->back().push_back(*static_cast<const std::uint32_t*>(vertex));
        return;
    }
    s.corner[s.corners++] = *static_cast<const std::uint32_t*>(vertex);
    if (s.corners < 3) return;
    s.corners = 0;
    const Point2& a = s.fill.points[s.corner[0]];
    const Point2& b = s.fill.points[s.corner[1]];
    const Point2& c = s.fill.points[s.corner[2]];
    const double turn = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const bool counterClockwise = turn >= 0.0;
    s.fill.triangles.insert(s.fill.triangles.end(), {s.corner[0], counterClockwise ? s.corner[1] : s.corner[2],
                                                     counterClockwise ? s.corner[2] : s.corner[1]});
}

// Registering an edge-flag callback makes libtess emit separate triangles
// only (no fans or strips); the flags themselves are not needed.
void GLAPIENTRY onEdgeFlag(GLboolean, void*) {}

void GLAPIENTRY onCombine(GLdouble where[3], void* [4], GLfloat[4], void** out, void* data) {
    *out = static_cast<FillState*>(data)->addPoint({where[0], where[1]});
}

void GLAPIENTRY onError(GLenum, void* data) { static_cast<FillState*>(data)->failed = true; }

template <class F>
_GLUfuncptr callback(F f) {
    return reinterpret_cast<_GLUfuncptr>(f);
}

struct TessDeleter {
    void operator()(GLUtesselator* t) const { gluDeleteTess(t); }
};

/// Whether triangle t of the fill has no area: |e1 × e2| at most 1e-12 of
/// its longest edge squared (checkMesh's test for a degenerate triangle).
bool isFlat(const PlanarFill& fill, std::size_t t) {
    const Point2& a = fill.points[fill.triangles[3 * t]];
    const Point2& b = fill.points[fill.triangles[3 * t + 1]];
    const Point2& c = fill.points[fill.triangles[3 * t + 2]];
    const double turn = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const auto length2 = [](const Point2& u, const Point2& v) {
        return (u.x - v.x) * (u.x - v.x) + (u.y - v.y) * (u.y - v.y);
    };
    const double longest2 = std::max({length2(a, b), length2(b, c), length2(c, a)});
    return !(std::abs(turn) > 1e-12 * longest2);
}

/// libtess leaves triangles of no area where three points of the contours
/// lie on one line and it joins them (an "H": the stem's inner side and the
/// bar's ends). Each such triangle (p, m, q), m between p and q on the
/// line, is removed by splitting its neighbour across p q, (p, q, x), at m
/// into (p, m, x) and (m, q, x): the same region, on the same points, with
/// every edge still shared by the same two triangles. A flat triangle whose
/// long edge has no single neighbour is left as it is; a neighbour that is
/// flat too is split again on the next pass.
void removeFlatTriangles(PlanarFill& fill) {
    std::vector<std::uint32_t>& tri = fill.triangles;
    const std::size_t count = tri.size() / 3;
    std::vector<std::size_t> flat;
    for (std::size_t t = 0; t < count; ++t)
        if (isFlat(fill, t)) flat.push_back(t);
    if (flat.empty()) return;
    // The triangles on each undirected edge (at most two are kept; a third
    // marks the edge as not splittable).
    constexpr std::uint32_t kNone = 0xffffffffu;
    const auto key = [](std::uint32_t a, std::uint32_t b) {
        return std::uint64_t(std::min(a, b)) << 32 | std::max(a, b);
    };
    std::unordered_map<std::uint64_t, std::array<std::uint32_t, 3>> edges;
    const auto attach = [&](std::uint32_t a, std::uint32_t b, std::uint32_t t) {
        auto& slots = edges.try_emplace(key(a, b), std::array<std::uint32_t, 3>{kNone, kNone, kNone}).first->second;
        for (std::uint32_t& s : slots)
            if (s == kNone) {
                s = t;
                return;
            }
    };
    const auto replace = [&](std::uint32_t a, std::uint32_t b, std::uint32_t from, std::uint32_t to) {
        for (std::uint32_t& s : edges[key(a, b)])
            if (s == from) s = to;
    };
    for (std::size_t t = 0; t < count; ++t)
        for (std::size_t k = 0; k < 3; ++k)
            attach(tri[3 * t + k], tri[3 * t + (k + 1) % 3], static_cast<std::uint32_t>(t));
    const auto length2 = [&](std::uint32_t u, std::uint32_t v) {
        const Point2 d = fill.points[u] - fill.points[v];
        return d.x * d.x + d.y * d.y;
    };
    for (int pass = 0; pass < 8 && !flat.empty(); ++pass) {
        std::vector<std::size_t> again;
        for (const std::size_t d : flat) {
            if (!isFlat(fill, d)) continue;
            // m: the corner opposite the longest edge p q.
            std::size_t mid = 0;
            double longest = -1.0;
            for (std::size_t k = 0; k < 3; ++k) {
                const double l = length2(tri[3 * d + (k + 1) % 3], tri[3 * d + (k + 2) % 3]);
                if (l > longest) longest = l, mid = k;
            }
            const std::uint32_t m = tri[3 * d + mid], p = tri[3 * d + (mid + 1) % 3], q = tri[3 * d + (mid + 2) % 3];
            // A flat triangle that cannot be split now is tried again on the
            // next pass, after its neighbours have been.
            const std::array<std::uint32_t, 3>& onPq = edges[key(p, q)];
            if (onPq[2] != kNone || onPq[0] == kNone || onPq[1] == kNone) {
                again.push_back(d);
                continue;
            }
            const std::uint32_t n = onPq[0] == d ? onPq[1] : onPq[0];
            if (n == d) continue;
            // A neighbour that is flat too is split later, from its own side.
            if (isFlat(fill, n) && pass + 1 < 8) {
                again.push_back(d);
                continue;
            }
            // The neighbour as (u, v, x), counter-clockwise, {u, v} = {p, q};
            // skipped when m and x are joined already.
            std::size_t at = 3;
            for (std::size_t k = 0; k < 3; ++k)
                if (tri[3 * n + k] != p && tri[3 * n + k] != q) at = k;
            if (at == 3 || m == p || m == q || p == q) continue;
            const std::uint32_t x = tri[3 * n + at], u = tri[3 * n + (at + 1) % 3], v = tri[3 * n + (at + 2) % 3];
            if (x == m || edges.count(key(m, x)) != 0) {
                again.push_back(d);
                continue;
            }
            const auto dd = static_cast<std::uint32_t>(d);
            // d becomes (u, m, x), n becomes (m, v, x).
            edges.erase(key(p, q));
            replace(m, v, dd, n);
            replace(x, u, n, dd);
            attach(m, x, dd);
            attach(m, x, n);
            tri[3 * d] = u, tri[3 * d + 1] = m, tri[3 * d + 2] = x;
            tri[3 * n] = m, tri[3 * n + 1] = v, tri[3 * n + 2] = x;
            if (isFlat(fill, d)) again.push_back(d);
            if (isFlat(fill, n)) again.push_back(n);
        }
        flat = std::move(again);
    }
}

/// Runs libtess over the contours into `state`: triangles, or with
/// state.loops the region's boundary. False where it fails.
bool tessellate(Span<const std::vector<Point2>> contours, FillRule rule, FillState& state) {
    for (const std::vector<Point2>& contour : contours) {
        if (contour.size() > (std::size_t(1) << 31)) return false;
        for (const Point2& p : contour)
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    }
    const std::unique_ptr<GLUtesselator, TessDeleter> tess(gluNewTess());
    if (!tess) return false;
    gluTessCallback(tess.get(), GLU_TESS_BEGIN_DATA, callback(onBegin));
    gluTessCallback(tess.get(), GLU_TESS_VERTEX_DATA, callback(onVertex));
    if (!state.loops) gluTessCallback(tess.get(), GLU_TESS_EDGE_FLAG_DATA, callback(onEdgeFlag));
    gluTessCallback(tess.get(), GLU_TESS_COMBINE_DATA, callback(onCombine));
    gluTessCallback(tess.get(), GLU_TESS_ERROR_DATA, callback(onError));
    gluTessProperty(tess.get(), GLU_TESS_WINDING_RULE,
                    rule == FillRule::NonZero ? GLU_TESS_WINDING_NONZERO : GLU_TESS_WINDING_ODD);
    if (state.loops) gluTessProperty(tess.get(), GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    gluTessNormal(tess.get(), 0.0, 0.0, 1.0);
    gluTessBeginPolygon(tess.get(), &state);
    for (const std::vector<Point2>& contour : contours) {
        gluTessBeginContour(tess.get());
        for (const Point2& p : contour) {
            std::uint32_t* id = state.addPoint(p);
            gluTessVertex(tess.get(), state.coords.back().data(), id);
        }
        gluTessEndContour(tess.get());
    }
    gluTessEndPolygon(tess.get());
    return !state.failed;
}

}  // namespace

std::optional<PlanarFill> fillContours(Span<const std::vector<Point2>> contours, FillRule rule) {
    FillState state;
    if (!tessellate(contours, rule, state)) return std::nullopt;
    removeFlatTriangles(state.fill);
    return std::move(state.fill);
}

std::optional<PlanarBoundary> regionBoundary(Span<const std::vector<Point2>> contours, FillRule rule) {
    FillState state;
    PlanarBoundary out;
    state.loops = &out.loops;
    if (!tessellate(contours, rule, state)) return std::nullopt;
    out.points = std::move(state.fill.points);
    return out;
}

double signedArea(Span<const Point2> contour) noexcept {
    const std::size_t n = contour.size();
    double twice = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Point2& a = contour[i];
        const Point2& b = contour[(i + 1) % n];
        twice += (a.x - contour[0].x) * (b.y - contour[0].y) - (b.x - contour[0].x) * (a.y - contour[0].y);
    }
    return 0.5 * twice;
}

}  // namespace swept
