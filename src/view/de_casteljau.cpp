#include "swept/view/de_casteljau.h"

#include <glm/vec4.hpp>

#include "swept/curve/piecewise_cubic.h"
#include "swept/scene/build.h"

namespace swept {

std::vector<std::vector<Point3>> deCasteljauLevels(Span<const Point3> cp, double t) {
    std::vector<std::vector<Point3>> levels;
    if (cp.empty()) return levels;
    levels.reserve(cp.size());
    levels.emplace_back(cp.begin(), cp.end());
    while (levels.back().size() > 1) {
        const std::vector<Point3>& above = levels.back();
        std::vector<Point3> next(above.size() - 1);
        for (std::size_t i = 0; i + 1 < above.size(); ++i) next[i] = above[i] + t * (above[i + 1] - above[i]);
        levels.push_back(std::move(next));
    }
    return levels;
}

std::vector<std::vector<Point3>> deCasteljauLevels(Span<const Point3> cp, Span<const double> weights, double t) {
    if (weights.empty()) return deCasteljauLevels(cp, t);
    std::vector<std::vector<Point3>> levels;
    if (cp.empty() || weights.size() != cp.size()) return levels;
    std::vector<glm::dvec4> level(cp.size());
    for (std::size_t i = 0; i < cp.size(); ++i) level[i] = glm::dvec4(weights[i] * cp[i], weights[i]);
    while (!level.empty()) {
        std::vector<Point3> shown(level.size());
        for (std::size_t i = 0; i < level.size(); ++i) shown[i] = Point3(level[i]) / level[i].w;
        levels.push_back(std::move(shown));
        for (std::size_t i = 0; i + 1 < level.size(); ++i) level[i] = level[i] + t * (level[i + 1] - level[i]);
        level.pop_back();
    }
    return levels;
}

std::size_t bezierPieceCount(const SwpObject& object) {
    if (!isCurve(object.kind) || object.kind == ObjectKind::Circ) return 0;
    const std::size_t n = object.points.size();
    switch (object.kind) {
        case ObjectKind::Bez2:
        case ObjectKind::Bez3:
            return n >= 4 ? (n - 1) / 3 : 0;
        case ObjectKind::Bsp2:
        case ObjectKind::Bsp3:
            return n >= 4 ? n - 3 : 0;
        default:
            return chainOfObject(object).pieceCount();
    }
}

std::optional<BezierPiece> bezierPiece(const SwpObject& object, std::size_t piece) {
    if (piece >= bezierPieceCount(object)) return std::nullopt;
    const std::vector<Point3>& p = object.points;
    if (object.kind == ObjectKind::Bez2 || object.kind == ObjectKind::Bez3) {
        const std::size_t j = 3 * piece;
        return BezierPiece{{p[j], p[j + 1], p[j + 2], p[j + 3]}, {}};
    }
    if (object.kind == ObjectKind::Bsp2 || object.kind == ObjectKind::Bsp3) {
        const CubicBezier<Point3> b = uniformBSplineSegment(p[piece], p[piece + 1], p[piece + 2], p[piece + 3]);
        return BezierPiece{{b.cp.begin(), b.cp.end()}, {}};
    }
    return chainOfObject(object).pieces[piece];
}

}  // namespace swept
