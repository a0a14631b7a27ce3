#include "swept/surface/sweep.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>
#include <vector>

#include "end_caps.h"
#include "grid.h"
#include "profile.h"
#include "swept/math/constants.h"
#include "swept/math/parallel.h"
#include "swept/mesh/combine.h"

namespace swept {

using detail::leftNormal;
using detail::Profile;

namespace {

bool framesMeet(const Frame& a, const Frame& b, double extent) {
    return maxAbs(a.origin - b.origin) <= 1e-9 * extent && maxAbs(a.tangent - b.tangent) <= 1e-9 &&
           maxAbs(a.normal - b.normal) <= 1e-9 && maxAbs(a.binormal - b.binormal) <= 1e-9;
}

/// Shapes at the ends of a closed sweep that join without a seam: the same
/// scale, and twists a whole number of turns apart.
bool shapesMeet(const SweepShape& a, const SweepShape& b) {
    return std::abs(a.scale - b.scale) <= 1e-12 * std::max(a.scale, b.scale) &&
           std::abs(std::remainder(b.twist - a.twist, kTwoPi)) <= 1e-12;
}

Vec2 turned(const Vec2& v, double c, double s) { return {c * v.x - s * v.y, s * v.x + c * v.y}; }

}  // namespace

Point2 shapePoint(const Point2& p, const SweepShape& shape) noexcept {
    return shape.scale * turned(p, std::cos(shape.twist), std::sin(shape.twist));
}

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
    // Shapes and curvatures follow the frames that are kept.
    const bool shaped = swept && !params.shape.empty();
    assert(!shaped || params.shape.size() == sweep.size());
    assert(!shaped || params.curvature.empty() || params.curvature.size() == sweep.size());
    std::vector<Frame> kept;
    std::vector<SweepShape> shapes;
    std::vector<Vec3> curvatures;
    bool closedSweep = false;
    if (swept && !sweep.empty()) {
        double extent = 0.0;
        for (const Frame& f : sweep) extent = std::max(extent, maxAbs(f.origin - sweep.front().origin));
        kept.reserve(sweep.size());
        for (std::size_t j = 0; j < sweep.size(); ++j) {
            const Frame& f = sweep[j];
            if (!kept.empty() && maxAbs(f.origin - kept.back().origin) <= 1e-12 * extent) continue;
            kept.push_back(f);
            if (!shaped) continue;
            shapes.push_back(params.shape[j]);
            curvatures.push_back(params.curvature.empty() ? Vec3(0.0) : params.curvature[j]);
        }
        if (kept.size() >= 4 && framesMeet(kept.front(), kept.back(), extent) &&
            (!shaped || shapesMeet(shapes.front(), shapes.back()))) {
            kept.pop_back();
            if (shaped) shapes.pop_back(), curvatures.pop_back();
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

    // The profile in each frame's plane: as it is, or scaled and turned.
    auto inPlane = [&](std::size_t j, const Point2& p) { return shaped ? shapePoint(p, shapes[j]) : p; };

    // Caps: their region is filled first, so that every array is sized
    // once for the surface and the caps; a fill that fails leaves the
    // surface uncapped.
    std::size_t creases = 0;
    for (const auto& p : profile.points) creases += p.crease ? 1 : 0;
    const bool anyCrease = creases > 0;
    const bool withUvs = swept && params.uvs;
    std::optional<PlanarFill> fill;
    if (swept && params.caps && profile.closed && !closedSweep && r >= 2 && q >= 3) fill = detail::fillProfile(profile);
    const bool capped = fill.has_value();
    if (capped)
        detail::reserveEndCaps(*fill, q, withUvs, r * q, r * (q + creases), r * detail::uvColumnsOf(profile),
                               6 * (r - 1) * q, anyCrease, mesh);

    // Frames are split across threads, each writing its own rings' vertices
    // and normals (math/parallel.h: the first touch of a fresh array).
    const std::size_t grain = detail::ringGrain(q);
    mesh.positions.resize(r * q);
    parallelFor(r, grain, [&](std::size_t j0, std::size_t j1) {
        V3* position = mesh.positions.data() + j0 * q;
        for (std::size_t j = j0; j < j1; ++j)
            for (const auto& p : profile.points)
                *position++ = V3(placeInFrame(Point3(inPlane(j, p.position), 0.0), sweep[j]));
    });

    // Normals: the profile's unit normal placed in the frame, sigma·(m_x N +
    // m_y B); m is unit and N, B orthonormal, so it is unit as it is. Creased
    // points have a second slot for the arriving side.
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
    parallelFor(r, grain, [&](std::size_t j0, std::size_t j1) {
        V3* normal = mesh.normals.data() + j0 * slots;
        if (!shaped) {
            for (std::size_t j = j0; j < j1; ++j) {
                const Frame& f = sweep[j];
                for (std::size_t i = 0; i < q; ++i) {
                    *normal++ = V3(nOut[i].x * f.normal + nOut[i].y * f.binormal);
                    if (slotIn[i] != slotOut[i]) *normal++ = V3(nIn[i].x * f.normal + nIn[i].y * f.binormal);
                }
            }
            return;
        }
        // sigma·normalised(left(a) - (s' a×r + s φ' a·r)/(1 - s r·κ) T), a and
        // r the turned tangent and point (sweep.h); left(a) = R(φ) m for the
        // profile's unit normal m, which carries sigma already.
        for (std::size_t j = j0; j < j1; ++j) {
            const Frame& f = sweep[j];
            const SweepShape& shape = shapes[j];
            const double c = std::cos(shape.twist), sn = std::sin(shape.twist);
            const Vec2 kappa{glm::dot(curvatures[j], f.normal), glm::dot(curvatures[j], f.binormal)};
            for (std::size_t i = 0; i < q; ++i) {
                const Vec2 rp = turned(profile.points[i].position, c, sn);
                const double along = 1.0 - shape.scale * glm::dot(rp, kappa);
                auto shapedNormal = [&](const Vec2& m) {
                    const Vec2 n = turned(m, c, sn);  // sigma·left(a)
                    const Vec2 a{n.y, -n.x};          // sigma·a
                    const double tilt =
                        shape.scaleRate * (a.x * rp.y - a.y * rp.x) + shape.scale * shape.twistRate * glm::dot(a, rp);
                    const Vec3 in = n.x * f.normal + n.y * f.binormal;
                    if (!(along > 1e-12)) return in;
                    return glm::normalize(in - (tilt / along) * f.tangent);
                };
                *normal++ = V3(shapedNormal(nOut[i]));
                if (slotIn[i] != slotOut[i]) *normal++ = V3(shapedNormal(nIn[i]));
            }
        }
    });

    // Texture coordinates: arc lengths of the profile and the sweep (or
    // their fractions); a closed sweep has a seam row at the whole length.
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

    // Creases give a point several normals, indexed apart; otherwise the
    // grid's normals are numbered like its vertices, and only the caps'
    // corners (appended last) index theirs.
    const detail::NormalIndexing normalIndexing =
        anyCrease ? detail::NormalIndexing::Separate : detail::NormalIndexing::None;
    detail::QuadGrid grid = detail::profileGrid(profile, r, withUvs);
    grid.wrapRings = closedSweep;
    grid.forward = forward;
    grid.plainIds = true;
    detail::writeQuadGrid<false>(
        grid, [&](std::size_t j, std::size_t i) { return static_cast<std::uint32_t>(j * q + i); },
        [&](std::size_t j, std::size_t i, bool arriving) {
            return static_cast<std::uint32_t>(j * slots + (arriving ? slotIn[i] : slotOut[i]));
        },
        normalIndexing, mesh);
    if (capped) {
        // A counter-clockwise triangle of the profile's plane faces N × B = T:
        // the end cap keeps its order, the start cap (facing -T) reverses it.
        const detail::CapEnd ends[2] = {{-sweep[0].tangent, false}, {sweep[r - 1].tangent, true}};
        detail::appendEndCaps(
            profile, *fill, ends, withUvs, params.uvMode,
            [&](bool end, const Point2& p) {
                const std::size_t j = end ? r - 1 : 0;
                return placeInFrame(Point3(inPlane(j, p), 0.0), sweep[j]);
            },
            [&](bool end, std::uint32_t k) { return static_cast<std::uint32_t>((end ? (r - 1) * q : 0) + k); }, mesh);
    }
    out.closed = swept && profile.closed && (closedSweep || capped);
}

template <class Real>
SurfaceMesh<Real> sweepAlong(Span<const CurveSample> samples, Span<const Frame> sweep, const SweepParams& params) {
    SurfaceMesh<Real> out;
    sweepAlongInto(samples, sweep, params, out);
    return out;
}

namespace {

/// The mesh with its uvs indexed (numbered like the vertices where they
/// were per vertex), so that the caps can add uvs of their own.
template <class Real>
void indexUvs(BasicMesh<Real>& mesh) {
    if (!mesh.uvs.empty() && mesh.uvIndices.empty()) mesh.uvIndices = mesh.indices;
}

}  // namespace

template <class Real>
SurfaceMesh<Real> sweepWithHoles(Span<const CurveSample> outer, Span<const std::vector<CurveSample>> holes,
                                 Span<const Frame> sweep, const SweepParams& params) {
    if (holes.empty() || params.convention != Convention::Swept) return sweepAlong<Real>(outer, sweep, params);
    SweepParams tube = params;
    tube.caps = false;
    // Each contour's tube, its vertices ring by ring (vertex j q + i).
    std::vector<Profile> contours;
    contours.push_back(detail::makeProfile(outer, true));
    for (const std::vector<CurveSample>& hole : holes) contours.push_back(detail::makeProfile(hole, true));
    SurfaceMesh<Real> out = sweepAlong<Real>(outer, sweep, tube);
    indexUvs(out.mesh);
    const std::size_t q0 = contours[0].points.size();
    const std::size_t rings = q0 > 0 ? out.mesh.positions.size() / q0 : 0;
    std::vector<std::uint32_t> vertexBase{0};
    bool allClosed = contours[0].closed && q0 >= 3;
    for (std::size_t h = 0; h < holes.size(); ++h) {
        SurfaceMesh<Real> inner = sweepAlong<Real>(holes[h], sweep, tube);
        // A hole's tube faces into the hole: out of the solid.
        indexUvs(inner.mesh);
        flipOrientation(inner.mesh);
        vertexBase.push_back(static_cast<std::uint32_t>(out.mesh.positions.size()));
        const Profile& c = contours[h + 1];
        allClosed =
            allClosed && c.closed && c.points.size() >= 3 && c.points.size() * rings == inner.mesh.positions.size();
        appendMesh(out.mesh, std::move(inner.mesh));
        out.closed = out.closed && inner.closed;
    }
    // Caps: the region between the outer contour and the holes (even-odd:
    // inside the outer one, outside every hole), in the first and the last
    // frame, sharing the tubes' end rings.
    if (!params.caps || !allClosed || out.closed || rings < 2 || sweep.empty()) return out;
    std::vector<std::vector<Point2>> loops;
    Profile joined;
    std::vector<std::size_t> pointBase;
    for (const Profile& c : contours) {
        pointBase.push_back(joined.points.size());
        loops.emplace_back();
        for (const auto& p : c.points) {
            loops.back().push_back(p.position);
            joined.points.push_back(p);
        }
    }
    const std::optional<PlanarFill> fill = fillContours(loops, FillRule::EvenOdd);
    if (!fill) return out;
    const Frame& first = sweep.front();
    const Frame& last = sweep.back();
    const SweepShape none;
    const SweepShape& startShape = params.shape.empty() ? none : params.shape.front();
    const SweepShape& endShape = params.shape.empty() ? none : params.shape.back();
    const detail::CapEnd ends[2] = {{-first.tangent, false}, {last.tangent, true}};
    detail::appendEndCaps(
        joined, *fill, ends, params.uvs, params.uvMode,
        [&](bool end, const Point2& p) {
            return placeInFrame(Point3(shapePoint(p, end ? endShape : startShape), 0.0), end ? last : first);
        },
        [&](bool end, std::uint32_t k) {
            std::size_t c = pointBase.size() - 1;
            while (pointBase[c] > k) --c;
            const std::size_t q = contours[c].points.size();
            return static_cast<std::uint32_t>(vertexBase[c] + (end ? (rings - 1) * q : 0) + (k - pointBase[c]));
        },
        out.mesh);
    out.closed = true;
    return out;
}

template SurfaceMesh<float> sweepWithHoles<float>(Span<const CurveSample>, Span<const std::vector<CurveSample>>,
                                                  Span<const Frame>, const SweepParams&);
template SurfaceMesh<double> sweepWithHoles<double>(Span<const CurveSample>, Span<const std::vector<CurveSample>>,
                                                    Span<const Frame>, const SweepParams&);

template SurfaceMesh<float> sweepAlong<float>(Span<const CurveSample>, Span<const Frame>, const SweepParams&);
template SurfaceMesh<double> sweepAlong<double>(Span<const CurveSample>, Span<const Frame>, const SweepParams&);
template void sweepAlongInto<float>(Span<const CurveSample>, Span<const Frame>, const SweepParams&,
                                    SurfaceMesh<float>&);
template void sweepAlongInto<double>(Span<const CurveSample>, Span<const Frame>, const SweepParams&,
                                     SurfaceMesh<double>&);

}  // namespace swept
