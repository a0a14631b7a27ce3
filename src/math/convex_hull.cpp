#include "swept/math/convex_hull.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace swept {

std::vector<Point2> convexHull(Span<const Point2> points) {
    std::vector<Point2> p(points.begin(), points.end());
    std::sort(p.begin(), p.end(),
              [](const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3) return p;

    // cross((a - o), (b - o)) > 0 for a left turn o -> a -> b.
    const auto cross = [](const Point2& o, const Point2& a, const Point2& b) {
        return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    };
    std::vector<Point2> hull(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {  // lower hull
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0.0) --k;
        hull[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, upperStart = k + 1; i-- > 0;) {  // upper hull
        while (k >= upperStart && cross(hull[k - 2], hull[k - 1], p[i]) <= 0.0) --k;
        hull[k++] = p[i];
    }
    hull.resize(k - 1);  // the last point repeats the first
    return hull;
}

bool convexHullContains(Span<const Point2> hull, const Point2& q, double tol) noexcept {
    if (hull.empty()) return false;
    if (hull.size() == 1) return glm::length(q - hull[0]) <= tol;
    if (hull.size() == 2) {
        const Vec2 d = hull[1] - hull[0];
        const double u = std::clamp(glm::dot(q - hull[0], d) / glm::dot(d, d), 0.0, 1.0);
        return glm::length(q - (hull[0] + u * d)) <= tol;
    }
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const Point2& a = hull[i];
        const Point2& b = hull[(i + 1) % hull.size()];
        const Vec2 e = b - a;
        // Signed distance of q to the left of edge a -> b.
        const double side = (e.x * (q.y - a.y) - e.y * (q.x - a.x)) / glm::length(e);
        if (side < -tol) return false;
    }
    return true;
}

}  // namespace swept
