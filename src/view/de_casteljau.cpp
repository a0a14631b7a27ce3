#include "swept/view/de_casteljau.h"

#include <utility>

#include <glm/vec4.hpp>

#include "swept/scene/build.h"
#include "swept/scene/object_kinds.h"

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

namespace {

/// Curves drawn from control points: all but the surfaces and the circle,
/// which has no control polygon to show.
bool hasBezierPieces(const SwpObject& object) {
    return isCurve(object.kind) && familyOf(object.kind) != KindFamily::Circle;
}

}  // namespace

std::size_t bezierPieceCount(const SwpObject& object) {
    if (!hasBezierPieces(object)) return 0;
    return chainOfObject(object).pieceCount();
}

std::optional<BezierPiece> bezierPiece(const SwpObject& object, std::size_t piece) {
    if (!hasBezierPieces(object)) return std::nullopt;
    BezierChain chain = chainOfObject(object);
    if (piece >= chain.pieceCount()) return std::nullopt;
    return std::move(chain.pieces[piece]);
}

}  // namespace swept
