#include "swept/view/de_casteljau.h"

#include "swept/curve/piecewise_cubic.h"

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

std::size_t bezierPieceCount(const SwpObject& object) noexcept {
    const std::size_t n = object.points.size();
    switch (object.kind) {
        case ObjectKind::Bez2:
        case ObjectKind::Bez3:
            return n >= 4 ? (n - 1) / 3 : 0;
        case ObjectKind::Bsp2:
        case ObjectKind::Bsp3:
            return n >= 4 ? n - 3 : 0;
        default:
            return 0;
    }
}

std::optional<std::array<Point3, 4>> bezierPiece(const SwpObject& object, std::size_t piece) {
    if (piece >= bezierPieceCount(object)) return std::nullopt;
    const std::vector<Point3>& p = object.points;
    if (object.kind == ObjectKind::Bez2 || object.kind == ObjectKind::Bez3) {
        const std::size_t j = 3 * piece;
        return std::array<Point3, 4>{p[j], p[j + 1], p[j + 2], p[j + 3]};
    }
    const CubicBezier<Point3> b = uniformBSplineSegment(p[piece], p[piece + 1], p[piece + 2], p[piece + 3]);
    return b.cp;
}

}  // namespace swept
