#include "swept/surface/sweep.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>
#include <vector>

#include "grid.h"
#include "profile.h"
#include "swept/surface/cap.h"

namespace swept {

using detail::leftNormal;
using detail::Profile;

namespace {

bool framesMeet(const Frame& a, const Frame& b, double extent) {
    return maxAbs(a.origin - b.origin) <= 1e-9 * extent && maxAbs(a.tangent - b.tangent) <= 1e-9 &&
           maxAbs(a.normal - b.normal) <= 1e-9 && maxAbs(a.binormal - b.binormal) <= 1e-9;
}

/// Appends the two end caps of a sweep of r >= 2 rings of the closed
/// profile's q points (vertex j q + i): the profile's region in the first
/// frame, facing -T, and in the last, facing +T (a counter-clockwise
/// triangle of the profile's plane faces N × B = T). Points the fill adds
/// where the profile crosses itself become new vertices of both caps. The
/// caps' uvs are the profile's coordinates from its lower left corner (in
/// model units, or as fractions of its larger side for UvMode::Unit).
/// Returns false, leaving the mesh as it was, where the fill fails.
template <class Real>
bool appendCaps(const Profile& profile, Span<const Frame> sweep, bool withUvs, UvMode uvMode, BasicMesh<Real>& mesh) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    using V2 = typename BasicMesh<Real>::Vec2R;
    const std::size_t q = profile.points.size(), r = sweep.size();
    std::vector<std::vector<Point2>> contour(1);
    contour[0].reserve(q);
    for (const auto& p : profile.points) contour[0].push_back(p.position);
    const std::optional<PlanarFill> fill = fillContours(contour);
    if (!fill) return false;

    const std::size_t added = fill->points.size() - q;
    const auto startExtra = static_cast<std::uint32_t>(mesh.positions.size());
    const auto endExtra = static_cast<std::uint32_t>(startExtra + added);
    for (const Frame* f : {&sweep[0], &sweep[r - 1]})
        for (std::size_t k = q; k < fill->points.size(); ++k)
            mesh.positions.push_back(V3(placeInFrame(Point3(fill->points[k], 0.0), *f)));
    const auto startNormal = static_cast<std::uint32_t>(mesh.normals.size());
    mesh.normals.push_back(V3(-sweep[0].tangent));
    mesh.normals.push_back(V3(sweep[r - 1].tangent));
    const auto uvBase = static_cast<std::uint32_t>(mesh.uvs.size());
    if (withUvs) {
        Point2 low = fill->points[0], high = fill->points[0];
        for (const Point2& p : fill->points) low = glm::min(low, p), high = glm::max(high, p);
        const double side = std::max(high.x - low.x, high.y - low.y);
        const double scale = uvMode == UvMode::Unit && side > 0.0 ? 1.0 / side : 1.0;
        for (const Point2& p : fill->points) mesh.uvs.push_back(V2(scale * (p - low)));
    }

    auto vertex = [&](std::uint32_t k, bool end) {
        if (k < q) return static_cast<std::uint32_t>((end ? (r - 1) * q : 0) + k);
        return static_cast<std::uint32_t>((end ? endExtra : startExtra) + (k - q));
    };
    const std::vector<std::uint32_t>& t = fill->triangles;
    for (const bool end : {false, true})
        for (std::size_t c = 0; c < t.size(); c += 3) {
            // The start cap faces -T: its triangles run the other way.
            const std::uint32_t corners[3] = {t[c], end ? t[c + 1] : t[c + 2], end ? t[c + 2] : t[c + 1]};
            for (const std::uint32_t k : corners) {
                mesh.indices.push_back(vertex(k, end));
                mesh.normalIndices.push_back(startNormal + (end ? 1u : 0u));
                if (withUvs) mesh.uvIndices.push_back(uvBase + k);
            }
        }
    return true;
}

}  // namespace

template <class Real>
void sweepAlongInto(Span<const CurveSample> samples, Span<const Frame> sweep, const SweepParams& params,
                    SurfaceMesh<Real>& out) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    const bool swept = params.convention == Convention::Swept;
    const Profile profile = detail::makeProfile(samples, swept);
    const std::size_t q = profile.points.size();
    auto& mesh = out.mesh;
    out.closed = false;

    // Rings: in swept's convention repeated frames are dropped and a sweep
    // whose last frame meets its first wraps around.
    std::vector<Frame> kept;
    bool closedSweep = false;
    if (swept && !sweep.empty()) {
        double extent = 0.0;
        for (const Frame& f : sweep) extent = std::max(extent, maxAbs(f.origin - sweep.front().origin));
        kept.reserve(sweep.size());
        for (const Frame& f : sweep)
            if (kept.empty() || maxAbs(f.origin - kept.back().origin) > 1e-12 * extent) kept.push_back(f);
        if (kept.size() >= 4 && framesMeet(kept.front(), kept.back(), extent)) {
            kept.pop_back();
            closedSweep = true;
        }
        sweep = Span<const Frame>(kept.data(), kept.size());
    }
    const std::size_t r = sweep.size();
    if (q == 0 || r == 0) {
        mesh = {};
        return;
    }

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

    mesh.positions.resize(r * q);
    V3* position = mesh.positions.data();
    for (const Frame& f : sweep)
        for (const auto& p : profile.points) *position++ = V3(placeInFrame(Point3(p.position, 0.0), f));

    // Normals: the profile's unit normal placed in the frame, sigma·(m_x N +
    // m_y B); m is unit and N, B orthonormal, so it is unit as it is. Creased
    // points have a second slot for the arriving side.
    bool anyCrease = false;
    for (const auto& p : profile.points) anyCrease = anyCrease || p.crease;
    std::vector<Vec2> nOut(q), nIn(q);
    std::vector<std::uint32_t> slotOut(q), slotIn(q);
    std::uint32_t slots = 0;
    for (std::size_t i = 0; i < q; ++i) {
        const auto& p = profile.points[i];
        nOut[i] = sigma * leftNormal(p.tangentOut);
        nIn[i] = sigma * leftNormal(p.tangentIn);
        slotOut[i] = slots++;
        slotIn[i] = p.crease ? slots++ : slotOut[i];
    }
    mesh.normals.resize(r * slots);
    V3* normal = mesh.normals.data();
    for (const Frame& f : sweep)
        for (std::size_t i = 0; i < q; ++i) {
            *normal++ = V3(nOut[i].x * f.normal + nOut[i].y * f.binormal);
            if (slotIn[i] != slotOut[i]) *normal++ = V3(nIn[i].x * f.normal + nIn[i].y * f.binormal);
        }

    // Texture coordinates: arc lengths of the profile and the sweep (or
    // their fractions); a closed sweep has a seam row at the whole length.
    const bool withUvs = swept && params.uvs;
    mesh.uvs.clear();
    if (withUvs) {
        std::vector<double> along(closedSweep ? r + 1 : r, 0.0);
        for (std::size_t j = 1; j < along.size(); ++j)
            along[j] = along[j - 1] + glm::length(sweep[j % r].origin - sweep[j - 1].origin);
        if (params.uvMode == UvMode::Unit) {
            const double total = along.back() > 0.0 ? along.back() : 1.0;
            for (double& v : along) v /= total;
        }
        detail::writeGridUvs(profile, params.uvMode, along, mesh);
    }

    // Caps need normals of their own, so corners index normals separately.
    const bool capped = swept && params.caps && profile.closed && !closedSweep && r >= 2 && q >= 3;
    detail::QuadGrid grid = detail::profileGrid(profile, r, withUvs);
    grid.wrapRings = closedSweep;
    grid.forward = forward;
    detail::writeQuadGrid<false>(
        grid, [&](std::size_t j, std::size_t i) { return static_cast<std::uint32_t>(j * q + i); },
        [&](std::size_t j, std::size_t i, bool arriving) {
            return static_cast<std::uint32_t>(j * slots + (arriving ? slotIn[i] : slotOut[i]));
        },
        anyCrease || capped, mesh);
    const bool caps = capped && appendCaps(profile, sweep, withUvs, params.uvMode, mesh);
    out.closed = swept && profile.closed && (closedSweep || caps);
}

template <class Real>
SurfaceMesh<Real> sweepAlong(Span<const CurveSample> samples, Span<const Frame> sweep, const SweepParams& params) {
    SurfaceMesh<Real> out;
    sweepAlongInto(samples, sweep, params, out);
    return out;
}

template SurfaceMesh<float> sweepAlong<float>(Span<const CurveSample>, Span<const Frame>, const SweepParams&);
template SurfaceMesh<double> sweepAlong<double>(Span<const CurveSample>, Span<const Frame>, const SweepParams&);
template void sweepAlongInto<float>(Span<const CurveSample>, Span<const Frame>, const SweepParams&,
                                    SurfaceMesh<float>&);
template void sweepAlongInto<double>(Span<const CurveSample>, Span<const Frame>, const SweepParams&,
                                     SurfaceMesh<double>&);

}  // namespace swept
