#include "profile.h"

#include <algorithm>
#include <cmath>

namespace swept::detail {

Vec2 leftNormal(const Vec2& t) noexcept {
    const Vec2 m{-t.y, t.x};
    const double len = glm::length(m);
    return len > 0.0 ? m / len : Vec2{0.0, 1.0};
}

namespace {

Vec2 planar(const Vec3& v) {
    const Vec2 p{v.x, v.y};
    const double len = glm::length(p);
    return len > 0.0 ? p / len : Vec2{1.0, 0.0};
}

double maxAbs2(const Vec2& v) { return std::max(std::abs(v.x), std::abs(v.y)); }

}  // namespace

Profile makeProfile(Span<const CurveSample> samples, bool clean) {
    Profile out;
    out.points.reserve(samples.size());
    for (const CurveSample& s : samples) {
        ProfilePoint p;
        p.position = {s.position.x, s.position.y};
        p.tangentIn = planar(s.tangentIn);
        p.tangentOut = planar(s.tangent);
        out.extent = std::max(out.extent, maxAbs2(p.position - Point2{samples[0].position}));
        if (!clean) p.tangentIn = p.tangentOut;  // the course uses one tangent per sample
        out.points.push_back(p);
    }
    if (clean && !out.points.empty()) {
        // Merge repeats: the merged point keeps how the first arrives and how
        // the last leaves.
        const double same = 1e-12 * out.extent;
        std::vector<ProfilePoint> kept;
        kept.reserve(out.points.size());
        for (const ProfilePoint& p : out.points) {
            if (!kept.empty() && maxAbs2(p.position - kept.back().position) <= same) {
                kept.back().tangentOut = p.tangentOut;
                continue;
            }
            kept.push_back(p);
        }
        // A profile that returns to its start is a loop; its start then
        // arrives the way the dropped end point did.
        if (kept.size() >= 4 && maxAbs2(kept.back().position - kept.front().position) <= 1e-9 * out.extent) {
            kept.front().tangentIn = kept.back().tangentIn;
            kept.pop_back();
            out.closed = true;
        }
        for (ProfilePoint& p : kept) p.crease = maxAbs2(p.tangentIn - p.tangentOut) > 1e-6;
        out.points = std::move(kept);
    }
    for (std::size_t i = 1; i < out.points.size(); ++i)
        out.points[i].arcLength =
            out.points[i - 1].arcLength + glm::length(out.points[i].position - out.points[i - 1].position);
    out.length = out.points.empty() ? 0.0 : out.points.back().arcLength;
    if (out.closed) out.length += glm::length(out.points.front().position - out.points.back().position);
    return out;
}

}  // namespace swept::detail
