#include "swept/surface/revolve.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>

#include "end_caps.h"
#include "grid.h"
#include "profile.h"
#include "swept/math/constants.h"
#include "swept/math/parallel.h"
#include "swept/math/turn.h"

namespace swept {

using detail::leftNormal;
using detail::Profile;

namespace {

/// Profile coordinates (x, y) as (ρ, h) for the axis.
Vec2 toRadiusHeight(const Vec2& v, Axis axis) { return axis == Axis::X ? Vec2{v.y, v.x} : v; }

struct AxisBasis {
    Vec3 axis, a, b;  // right-handed: a × b = axis
};

AxisBasis basisOf(Axis axis) {
    switch (axis) {
        case Axis::X:
            return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        case Axis::Z:
            return {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
        default:
            return {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}};
    }
}

/// cos and sin of the angle of ring j of b bands over `turns` turns: exact
/// like cosSinTurn where turns·360 is a whole number of degrees.
CosSin ringAngle(double turns, std::uint64_t j, std::uint64_t b) {
    const double degrees = turns * 360.0;
    if (degrees == std::nearbyint(degrees) && std::abs(degrees) <= 1e12 && j <= (std::uint64_t(1) << 32))
        return cosSinTurn(static_cast<std::int64_t>(degrees) * static_cast<std::int64_t>(j),
                          360 * static_cast<std::int64_t>(b));
    const double theta = kTwoPi * turns * static_cast<double>(j) / static_cast<double>(b);
    return {std::cos(theta), std::sin(theta)};
}

}  // namespace

AxisTurn axisTurnTo(const Vec3& direction) noexcept {
    AxisTurn t;
    const double length = glm::length(direction);
    if (!(length > 0.0)) return t;
    t.z = direction / length;
    const Vec3 seed = std::abs(t.z.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    t.x = glm::normalize(seed - glm::dot(seed, t.z) * t.z);
    t.y = glm::cross(t.z, t.x);
    if (t.z == Vec3{0, 0, 1}) t.x = {1, 0, 0}, t.y = {0, 1, 0};  // exactly axis=z
    return t;
}

Point3 placeOnRevolution(const Point3& profilePoint, const Vec3& direction, std::uint32_t ring,
                         std::uint32_t rings) noexcept {
    return axisTurnTo(direction)(placeOnRevolution(profilePoint, Axis::Z, ring, rings));
}

bool revolutionWraps(const RevolveParams& params) noexcept {
    return params.convention == Convention::Mit6837 || (params.turns == 1.0 && params.pitch == 0.0);
}

std::uint64_t revolutionRings(const RevolveParams& params) noexcept {
    if (revolutionWraps(params)) return params.steps;
    const double bands = std::ceil(static_cast<double>(params.steps) * std::abs(params.turns));
    if (!(bands < 4294967294.0)) return 0xffffffffu;
    return std::max<std::uint64_t>(static_cast<std::uint64_t>(bands), 1) + 1;
}

Point3 placeOnRevolution(const Point3& profilePoint, Axis axis, std::uint32_t ring, std::uint32_t rings) noexcept {
    const AxisBasis basis = basisOf(axis);
    const Vec2 rh = toRadiusHeight(Vec2(profilePoint), axis);
    const CosSin t = cosSinTurn(ring, rings > 0 ? rings : 1);
    return rh.y * basis.axis + rh.x * (t.cos * basis.a + t.sin * basis.b);
}

namespace {
/// revolveProfileInto about params.axis, a coordinate axis.
template <class Real>
void revolveAboutAxisInto(Span<const CurveSample> samples, const RevolveParams& params, SurfaceMesh<Real>& out);
}  // namespace

template <class Real>
void revolveProfileInto(Span<const CurveSample> samples, const RevolveParams& params, SurfaceMesh<Real>& out) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    if (params.direction == Vec3(0.0) || params.convention != Convention::Swept) {
        revolveAboutAxisInto(samples, params, out);
        return;
    }
    // About z, then turned rigidly onto the direction (positions and
    // normals alike: a rotation keeps normals unit and outward).
    RevolveParams aboutZ = params;
    aboutZ.axis = Axis::Z;
    aboutZ.direction = Vec3(0.0);
    revolveAboutAxisInto(samples, aboutZ, out);
    const AxisTurn turn = axisTurnTo(params.direction);
    if (turn.z == Vec3{0, 0, 1}) return;  // z itself: nothing to turn (and no -0 from multiplying by 0)
    for (auto* points : {&out.mesh.positions, &out.mesh.normals})
        parallelFor(points->size(), detail::kElementsPerThread, [&](std::size_t k0, std::size_t k1) {
            for (std::size_t k = k0; k < k1; ++k) (*points)[k] = V3(turn(Vec3((*points)[k])));
        });
}

namespace {

template <class Real>
void revolveAboutAxisInto(Span<const CurveSample> samples, const RevolveParams& params, SurfaceMesh<Real>& out) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    assert(params.steps >= 1);
    const bool swept = params.convention == Convention::Swept;
    const Profile profile = detail::makeProfile(samples, swept);
    const std::size_t q = profile.points.size();
    const bool wraps = revolutionWraps(params);
    const std::uint64_t ringCount = revolutionRings(params);
    assert(ringCount <= 0xffffffffu);
    const auto rings = static_cast<std::uint32_t>(ringCount);
    const std::uint32_t ringBands = wraps ? rings : rings - 1;
    const double turns = wraps ? 1.0 : params.turns;
    const double turnSign = turns < 0.0 ? -1.0 : 1.0;
    const double pitch = wraps ? 0.0 : params.pitch;
    // dh/dθ along the screw.
    const double rise = turnSign * pitch / kTwoPi;
    const AxisBasis basis = basisOf(params.axis);
    auto& mesh = out.mesh;
    out.closed = false;
    if (q == 0) {
        mesh = {};
        return;
    }

    // The profile in (ρ, h); points on the axis become poles.
    std::vector<Vec2> rh(q);
    std::vector<char> pole(q, 0);
    for (std::size_t i = 0; i < q; ++i) {
        rh[i] = toRadiusHeight(profile.points[i].position, params.axis);
        if (swept && pitch == 0.0 && std::abs(rh[i].x) <= 1e-12 * profile.extent) {
            pole[i] = 1;
            rh[i].x = 0.0;
        }
    }
    const std::size_t bands = profile.closed ? q : q - 1;

    // Orientation: sigma chooses the normal's sign, `forward` the winding.
    double outward = 0.0, side = 0.0;
    for (std::size_t i = 0; i < bands; ++i) {
        const Vec2& a = rh[i];
        const Vec2& b = rh[(i + 1) % q];
        const double rhoMid = 0.5 * (a.x + b.x);
        outward += rhoMid * -(b.y - a.y);
        side += rhoMid * glm::length(b - a);
    }
    const double sigma = swept ? (outward >= 0.0 ? 1.0 : -1.0) : -1.0;
    // A ring-major quad (A, B, C) has face normal along ρ·m (m the left
    // normal); it agrees with sigma·m where sigma·ρ > 0.
    // Turning the other way reverses the rings, and the winding with them.
    const double sideSign = side >= 0.0 ? 1.0 : -1.0;
    const bool forward = swept ? sigma * sideSign * turnSign > 0.0 : true;

    // Unit normals in the (ρ, h) plane, for the leaving and the arriving side.
    std::vector<Vec2> nOut(q), nIn(q);
    for (std::size_t i = 0; i < q; ++i) {
        const auto& p = profile.points[i];
        nOut[i] = sigma * leftNormal(toRadiusHeight(p.tangentOut, params.axis));
        nIn[i] = sigma * leftNormal(toRadiusHeight(p.tangentIn, params.axis));
        if (!pole[i]) continue;
        // On the axis the ring collapses into one vertex and only the axial
        // part of the normal survives; where it vanishes (the profile runs
        // along the axis), the chord to the neighbour decides.
        for (const bool arriving : {false, true}) {
            Vec2& n = arriving ? nIn[i] : nOut[i];
            double h = n.y;
            if (std::abs(h) <= 1e-9) {
                const std::size_t k = arriving ? (i + q - 1) % q : (i + 1) % q;
                const Vec2 chord = arriving ? rh[i] - rh[k] : rh[k] - rh[i];
                h = sigma * chord.x;
            }
            n = {0.0, h >= 0.0 ? 1.0 : -1.0};
        }
    }

    // Vertex numbering: ring-major j·cols + column for ordinary points, then
    // one vertex per pole.
    std::vector<std::uint32_t> column(q, 0);
    std::vector<std::size_t> ordinary, poleList;
    for (std::size_t i = 0; i < q; ++i) {
        column[i] = static_cast<std::uint32_t>(pole[i] ? poleList.size() : ordinary.size());
        (pole[i] ? poleList : ordinary).push_back(i);
    }
    const std::uint32_t cols = static_cast<std::uint32_t>(ordinary.size());
    const std::uint32_t poleBase = rings * cols;

    // Ring j: the radial direction e_ρ, the direction of turning e_⊥ and
    // the height the screw has risen to.
    std::vector<Vec3> radial(rings), around(rings);
    std::vector<double> lift(rings, 0.0);
    for (std::uint32_t j = 0; j < rings; ++j) {
        const CosSin t = wraps ? cosSinTurn(j, rings) : ringAngle(turns, j, ringBands);
        radial[j] = t.cos * basis.a + t.sin * basis.b;
        around[j] = -t.sin * basis.a + t.cos * basis.b;
        if (pitch != 0.0) lift[j] = pitch * std::abs(turns) * static_cast<double>(j) / ringBands;
    }

    // Caps: their region is filled first, so that every array is sized
    // once for the surface and the caps (the bounds below hold for poles and
    // creases); a fill that fails leaves the surface uncapped.
    std::size_t creases = 0;
    for (const auto& p : profile.points) creases += p.crease ? 1 : 0;
    const bool anyCrease = creases > 0;
    const bool withUvs = swept && params.uvs;
    std::optional<PlanarFill> fill;
    if (swept && params.caps && !wraps && profile.closed && q >= 3) fill = detail::fillProfile(profile);
    const bool capped = fill.has_value();
    if (capped)
        detail::reserveEndCaps(*fill, q, withUvs, std::size_t(rings) * q, std::size_t(rings) * (q + creases),
                               std::size_t(rings) * detail::uvColumnsOf(profile), 6 * (std::size_t(rings) - 1) * q,
                               anyCrease, mesh);

    // Rings are split across threads, each writing its own rings' vertices
    // and normals (math/parallel.h: the first touch of a fresh array).
    const std::size_t grain = detail::ringGrain(q);
    mesh.positions.resize(static_cast<std::size_t>(poleBase) + poleList.size());
    parallelFor(rings, grain, [&](std::size_t j0, std::size_t j1) {
        V3* position = mesh.positions.data() + j0 * cols;
        for (std::size_t j = j0; j < j1; ++j)
            for (const std::size_t i : ordinary)
                *position++ = V3((rh[i].y + lift[j]) * basis.axis + rh[i].x * radial[j]);
    });
    V3* position = mesh.positions.data() + poleBase;
    for (const std::size_t i : poleList) *position++ = V3(rh[i].y * basis.axis);

    // Normals, numbered like the vertices: ring-major slots for ordinary
    // points (a second slot at creases), then the slots of the poles. n is
    // unit and e_ρ is a unit vector perpendicular to the axis, so the
    // normals are unit without renormalising.
    std::vector<std::uint32_t> slotOut(q), slotIn(q);
    std::uint32_t ringSlots = 0, poleSlots = 0;
    for (std::size_t i = 0; i < q; ++i) {
        std::uint32_t& counter = pole[i] ? poleSlots : ringSlots;
        slotOut[i] = counter++;
        slotIn[i] = (anyCrease && profile.points[i].crease) ? counter++ : slotOut[i];
    }
    const std::uint32_t poleSlotBase = rings * ringSlots;
    mesh.normals.resize(static_cast<std::size_t>(poleSlotBase) + poleSlots);
    // Along a screw, ±(∂X/∂s × ∂X/∂θ) = ρ ρ' axis - c ρ' e_⊥ - ρ h' e_ρ for
    // the unit tangent (ρ', h'), its sign that of the turned profile normal
    // (sigma times the side the profile lies on).
    auto screwNormal = [&](const Vec2& tangent, double rho, std::uint32_t j) {
        const Vec3 n = rho * tangent.x * basis.axis - rise * tangent.x * around[j] - rho * tangent.y * radial[j];
        const double length = glm::length(n);
        return length > 0.0 ? (sigma * sideSign / length) * n : Vec3(sigma * sideSign * basis.axis);
    };
    parallelFor(rings, grain, [&](std::size_t j0, std::size_t j1) {
        V3* normal = mesh.normals.data() + j0 * ringSlots;
        for (std::size_t jj = j0; jj < j1; ++jj) {
            const auto j = static_cast<std::uint32_t>(jj);
            for (const std::size_t i : ordinary) {
                if (pitch != 0.0) {
                    const auto& p = profile.points[i];
                    *normal++ = V3(screwNormal(toRadiusHeight(p.tangentOut, params.axis), rh[i].x, j));
                    if (slotIn[i] != slotOut[i])
                        *normal++ = V3(screwNormal(toRadiusHeight(p.tangentIn, params.axis), rh[i].x, j));
                    continue;
                }
                *normal++ = V3(nOut[i].x * radial[j] + nOut[i].y * basis.axis);
                if (slotIn[i] != slotOut[i]) *normal++ = V3(nIn[i].x * radial[j] + nIn[i].y * basis.axis);
            }
        }
    });
    V3* normal = mesh.normals.data() + poleSlotBase;
    for (const std::size_t i : poleList) {
        *normal++ = V3(nOut[i].y * basis.axis);
        if (slotIn[i] != slotOut[i]) *normal++ = V3(nIn[i].y * basis.axis);
    }

    // Texture coordinates: u = arc length along the profile, v = angle
    // times the largest radius (or both as fractions); one extra column and
    // row for the seams.
    mesh.uvs.clear();
    if (withUvs) {
        double widest = 0.0;
        for (const Vec2& p : rh) widest = std::max(widest, std::abs(p.x));
        const double turn = params.uvMode == UvMode::Unit || widest == 0.0 ? 1.0 : kTwoPi * widest;
        // A whole turn has a seam row at 2π; a partial one ends at its last ring.
        std::vector<double> v(static_cast<std::size_t>(ringBands) + 1);
        for (std::uint32_t j = 0; j <= ringBands; ++j)
            v[j] = turn * std::abs(turns) * static_cast<double>(j) / ringBands;
        detail::writeGridUvs(profile, params.uvMode, v, mesh);
    }

    // Creases give a point several normals, indexed apart; otherwise the
    // grid's normals are numbered like its vertices (ordinary points
    // ring-major, then the poles), and only the caps' corners (appended
    // last) index theirs.

    // Triangles, ring by ring, band i fastest (the course's order).
    detail::QuadGrid grid = detail::profileGrid(profile, rings, withUvs);
    grid.wrapRings = wraps;
    grid.forward = forward;
    grid.plainIds = poleList.empty();  // then column[i] = i and cols = q
    auto normalId = [&](std::size_t j, std::size_t i, bool arriving) -> std::uint32_t {
        const std::uint32_t slot = arriving ? slotIn[i] : slotOut[i];
        return pole[i] ? poleSlotBase + slot : static_cast<std::uint32_t>(j) * ringSlots + slot;
    };
    auto vertexId = [&](std::size_t j, std::size_t i) {
        return pole[i] ? poleBase + column[i] : static_cast<std::uint32_t>(j) * cols + column[i];
    };
    const detail::NormalIndexing normalIndexing =
        anyCrease ? detail::NormalIndexing::Separate : detail::NormalIndexing::None;
    if (poleList.empty())
        detail::writeQuadGrid<false>(grid, vertexId, normalId, normalIndexing, mesh);
    else
        detail::writeQuadGrid<true>(grid, vertexId, normalId, normalIndexing, mesh);

    if (capped) {
        // Out of the solid: back along the turn at the first ring, forward at
        // the last (the turn runs along turnSign·sideSign·e_⊥ through the
        // profile's plane). A counter-clockwise triangle of the profile's
        // plane faces e_ρ × axis = -e_⊥ where (ρ, h) = (x, y), axis × e_ρ =
        // e_⊥ where (ρ, h) = (y, x).
        const double travel = turnSign * sideSign;
        const double ccw = params.axis == Axis::X ? 1.0 : -1.0;
        const detail::CapEnd ends[2] = {{-travel * around[0], ccw == -travel},
                                        {travel * around[rings - 1], ccw == travel}};
        detail::appendEndCaps(
            profile, *fill, ends, withUvs, params.uvMode,
            [&](bool end, const Point2& p) {
                const std::uint32_t j = end ? rings - 1 : 0;
                const Vec2 at = toRadiusHeight(p, params.axis);
                return (at.y + lift[j]) * basis.axis + at.x * radial[j];
            },
            [&](bool end, std::uint32_t k) { return vertexId(end ? rings - 1 : 0, k); }, mesh);
    }
    out.closed = swept && ((profile.closed && (wraps || capped)) || (wraps && pole.front() && pole.back()));
}

}  // namespace

template <class Real>
SurfaceMesh<Real> revolveProfile(Span<const CurveSample> samples, const RevolveParams& params) {
    SurfaceMesh<Real> out;
    revolveProfileInto(samples, params, out);
    return out;
}

template SurfaceMesh<float> revolveProfile<float>(Span<const CurveSample>, const RevolveParams&);
template SurfaceMesh<double> revolveProfile<double>(Span<const CurveSample>, const RevolveParams&);
template void revolveProfileInto<float>(Span<const CurveSample>, const RevolveParams&, SurfaceMesh<float>&);
template void revolveProfileInto<double>(Span<const CurveSample>, const RevolveParams&, SurfaceMesh<double>&);

}  // namespace swept
