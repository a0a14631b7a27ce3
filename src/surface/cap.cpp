#include "swept/surface/cap.h"

#include <GL/glu.h>

#include <array>
#include <cmath>
#include <deque>
#include <memory>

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

    std::uint32_t* addPoint(const Point2& p) {
        ids.push_back(static_cast<std::uint32_t>(fill.points.size()));
        fill.points.push_back(p);
        coords.push_back({p.x, p.y, 0.0});
        return &ids.back();
    }
};

// The callbacks take the polygon data last (the *_DATA forms), so no state
// is global. GLU declares them as void (*)(), which the casts below name.
void GLAPIENTRY onBegin(GLenum, void* data) { static_cast<FillState*>(data)->corners = 0; }

void GLAPIENTRY onVertex(void* vertex, void* data) {
    FillState& s = *static_cast<FillState*>(data);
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

}  // namespace

std::optional<PlanarFill> fillContours(Span<const std::vector<Point2>> contours, FillRule rule) {
    for (const std::vector<Point2>& contour : contours) {
        if (contour.size() > (std::size_t(1) << 31)) return std::nullopt;
        for (const Point2& p : contour)
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
    }
    const std::unique_ptr<GLUtesselator, TessDeleter> tess(gluNewTess());
    if (!tess) return std::nullopt;
    FillState state;
    gluTessCallback(tess.get(), GLU_TESS_BEGIN_DATA, callback(onBegin));
    gluTessCallback(tess.get(), GLU_TESS_VERTEX_DATA, callback(onVertex));
    gluTessCallback(tess.get(), GLU_TESS_EDGE_FLAG_DATA, callback(onEdgeFlag));
    gluTessCallback(tess.get(), GLU_TESS_COMBINE_DATA, callback(onCombine));
    gluTessCallback(tess.get(), GLU_TESS_ERROR_DATA, callback(onError));
    gluTessProperty(tess.get(), GLU_TESS_WINDING_RULE,
                    rule == FillRule::NonZero ? GLU_TESS_WINDING_NONZERO : GLU_TESS_WINDING_ODD);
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
    if (state.failed) return std::nullopt;
    return std::move(state.fill);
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
