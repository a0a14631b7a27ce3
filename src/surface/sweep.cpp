#include "swept/surface/sweep.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "profile.h"

namespace swept {

using detail::leftNormal;
using detail::Profile;

std::uint64_t sweepBytes(std::uint64_t profileSamples, std::uint64_t rings, std::uint64_t realSize) {
    const std::uint64_t v = profileSamples * rings;
    const std::uint64_t corners = 6 * profileSamples * rings;
    return v * 3 * realSize * 3 + (profileSamples + 1) * (rings + 1) * 2 * realSize + corners * 4 * 3 +
           rings * 96 + profileSamples * 64;
}

namespace {

bool framesMeet(const Frame& a, const Frame& b, double extent) {
    return maxAbs(a.origin - b.origin) <= 1e-9 * extent && maxAbs(a.tangent - b.tangent) <= 1e-9 &&
           maxAbs(a.normal - b.normal) <= 1e-9 && maxAbs(a.binormal - b.binormal) <= 1e-9;
}

}  // namespace

template <class Real>
SurfaceMesh<Real> sweepAlong(Span<const CurveSample> samples, Span<const Frame> sweep,
                             const SweepParams& params) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    using V2 = typename BasicMesh<Real>::Vec2R;
    const bool swept = params.convention == Convention::Swept;
    const Profile profile = detail::makeProfile(samples, swept);
    const std::size_t q = profile.points.size();

    // Rings: in swept's convention repeated frames are dropped and a sweep
    // whose last frame meets its first wraps around.
    std::vector<Frame> rings(sweep.begin(), sweep.end());
    bool closedSweep = false;
    if (swept && !rings.empty()) {
        double extent = 0.0;
        for (const Frame& f : rings) extent = std::max(extent, maxAbs(f.origin - rings.front().origin));
        std::vector<Frame> kept;
        kept.reserve(rings.size());
        for (const Frame& f : rings)
            if (kept.empty() || maxAbs(f.origin - kept.back().origin) > 1e-12 * extent) kept.push_back(f);
        if (kept.size() >= 4 && framesMeet(kept.front(), kept.back(), extent)) {
            kept.pop_back();
            closedSweep = true;
        }
        rings = std::move(kept);
    }
    const std::size_t r = rings.size();
    SurfaceMesh<Real> out;
    if (q == 0 || r == 0) return out;

    // Orientation: sigma = sign of sum p·m over the profile's chords.
    const std::size_t bands = profile.closed ? q : q - 1;
    double outward = 0.0;
    for (std::size_t i = 0; i < bands; ++i) {
        const Point2& a = profile.points[i].position;
        const Point2& b = profile.points[(i + 1) % q].position;
        const Vec2 chord = b - a;
        outward += glm::dot(0.5 * (a + b), Vec2{-chord.y, chord.x});
    }
    const double sigma = swept ? (outward > 0.0 ? 1.0 : -1.0) : -1.0;
    // A quad (A, A+1, B) along increasing T has face normal along -m, which
    // agrees with sigma·m for sigma = -1.
    const bool forward = sigma < 0.0;

    auto& mesh = out.mesh;
    mesh.positions.resize(r * q);
    for (std::size_t j = 0; j < r; ++j) {
        const Frame& f = rings[j];
        for (std::size_t i = 0; i < q; ++i) {
            const Point2& p = profile.points[i].position;
            mesh.positions[j * q + i] = V3(f.origin + p.x * f.normal + p.y * f.binormal);
        }
    }

    bool anyCrease = false;
    for (const auto& p : profile.points) anyCrease = anyCrease || p.crease;
    std::vector<std::uint32_t> slotOut(q), slotIn(q);
    std::uint32_t slots = 0;
    for (std::size_t i = 0; i < q; ++i) {
        slotOut[i] = slots++;
        slotIn[i] = profile.points[i].crease ? slots++ : slotOut[i];
    }
    auto placeNormal = [&](const Frame& f, const Vec2& tangent) {
        const Vec2 m = leftNormal(tangent);
        const Vec3 n = sigma * (m.x * f.normal + m.y * f.binormal);
        return V3(n / glm::length(n));
    };
    mesh.normals.resize(r * slots);
    for (std::size_t j = 0; j < r; ++j)
        for (std::size_t i = 0; i < q; ++i) {
            const auto& p = profile.points[i];
            mesh.normals[j * slots + slotOut[i]] = placeNormal(rings[j], p.tangentOut);
            if (p.crease) mesh.normals[j * slots + slotIn[i]] = placeNormal(rings[j], p.tangentIn);
        }

    // Texture coordinates: arc length fractions of the profile and the sweep.
    const bool withUvs = swept && params.uvs;
    const std::size_t uvCols = profile.closed ? q + 1 : q;
    const std::size_t uvRows = closedSweep ? r + 1 : r;
    if (withUvs) {
        std::vector<double> along(uvRows, 0.0);
        for (std::size_t j = 1; j < uvRows; ++j)
            along[j] = along[j - 1] + glm::length(rings[j % r].origin - rings[j - 1].origin);
        const double total = along.back() > 0.0 ? along.back() : 1.0;
        const double length = profile.length > 0.0 ? profile.length : 1.0;
        mesh.uvs.resize(uvCols * uvRows);
        for (std::size_t j = 0; j < uvRows; ++j)
            for (std::size_t i = 0; i < uvCols; ++i) {
                const double u = i < q ? profile.points[i].arcLength / length : 1.0;
                mesh.uvs[j * uvCols + i] = V2(u, along[j] / total);
            }
    }

    const std::size_t ringBands = closedSweep ? r : r - 1;
    mesh.indices.reserve(6 * bands * ringBands);
    if (anyCrease) mesh.normalIndices.reserve(6 * bands * ringBands);
    if (withUvs) mesh.uvIndices.reserve(6 * bands * ringBands);
    struct Corner {
        std::size_t ring;  // unwrapped: r is the seam copy of ring 0
        std::size_t point;
        std::size_t uvColumn;
        bool arriving;
    };
    auto emit = [&](const Corner& c0, const Corner& c1, const Corner& c2) {
        for (const Corner* c : {&c0, &c1, &c2}) {
            const std::size_t ring = c->ring % r;
            mesh.indices.push_back(static_cast<std::uint32_t>(ring * q + c->point));
            if (anyCrease)
                mesh.normalIndices.push_back(
                    static_cast<std::uint32_t>(ring * slots + (c->arriving ? slotIn : slotOut)[c->point]));
            if (withUvs) mesh.uvIndices.push_back(static_cast<std::uint32_t>(c->ring * uvCols + c->uvColumn));
        }
    };
    for (std::size_t j = 0; j < ringBands; ++j)
        for (std::size_t i = 0; i < bands; ++i) {
            const std::size_t i1 = (i + 1) % q;
            const Corner a{j, i, i, false}, b{j, i1, i + 1, true};
            const Corner c{j + 1, i, i, false}, d{j + 1, i1, i + 1, true};
            if (forward) {
                emit(a, b, c);
                emit(b, d, c);
            } else {
                emit(a, c, b);
                emit(b, c, d);
            }
        }
    out.closed = swept && profile.closed && closedSweep;
    return out;
}

template SurfaceMesh<float> sweepAlong<float>(Span<const CurveSample>, Span<const Frame>, const SweepParams&);
template SurfaceMesh<double> sweepAlong<double>(Span<const CurveSample>, Span<const Frame>, const SweepParams&);

}  // namespace swept
