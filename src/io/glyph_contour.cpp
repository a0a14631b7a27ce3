#include "glyph_contour.h"

#include <vector>

namespace swept {

namespace {

using Kind = OutlinePoint::Kind;

OutlinePoint midpoint(const OutlinePoint& a, const OutlinePoint& b) noexcept {
    return {(a.x + b.x) * 0.5, (a.y + b.y) * 0.5, Kind::On};  // halves of integers: exact
}

}  // namespace

std::optional<BezierChain> contourChain(Span<const OutlinePoint> points, const GlyphPlacement& place) {
    const std::size_t n = points.size();
    BezierChain chain;
    if (n == 0) return chain;
    // The points from an on-curve one round to it again.
    std::vector<OutlinePoint> q;
    std::size_t s = 0;
    while (s < n && points[s].kind != Kind::On) ++s;
    if (s < n) {
        for (std::size_t i = 0; i <= n; ++i) q.push_back(points[(s + i) % n]);
    } else {
        if (points[0].kind != Kind::Conic) return std::nullopt;
        const OutlinePoint start = midpoint(points[n - 1], points[0]);
        q.push_back(start);
        q.insert(q.end(), points.begin(), points.end());
        q.push_back(start);
    }
    auto add = [&](std::initializer_list<OutlinePoint> cp) {
        BezierPiece piece;
        for (const OutlinePoint& p : cp) piece.cp.push_back(place(p.x, p.y));
        if (chain.breaks.empty()) chain.breaks.push_back(0.0);
        chain.breaks.push_back(static_cast<double>(chain.pieces.size() + 1));
        chain.pieces.push_back(std::move(piece));
    };
    OutlinePoint current = q[0];
    std::size_t i = 1;
    while (i < q.size()) {
        const OutlinePoint& p = q[i];
        if (p.kind == Kind::On) {
            if (p.x != current.x || p.y != current.y) add({current, p});
            current = p;
            i += 1;
        } else if (p.kind == Kind::Cubic) {
            if (i + 2 >= q.size() || q[i + 1].kind != Kind::Cubic || q[i + 2].kind != Kind::On) return std::nullopt;
            add({current, p, q[i + 1], q[i + 2]});
            current = q[i + 2];
            i += 3;
        } else {
            const OutlinePoint& next = q[i + 1];  // there is one: q ends on an on-curve point
            if (next.kind == Kind::Cubic) return std::nullopt;
            const OutlinePoint end = next.kind == Kind::Conic ? midpoint(p, next) : next;
            add({current, p, end});
            current = end;
            i += next.kind == Kind::On ? 2 : 1;
        }
    }
    return chain;
}

}  // namespace swept
