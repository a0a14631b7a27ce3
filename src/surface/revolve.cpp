#include "swept/surface/revolve.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "grid.h"
#include "profile.h"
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

}  // namespace

Point3 placeOnRevolution(const Point3& profilePoint, Axis axis, std::uint32_t ring, std::uint32_t rings) noexcept {
    const AxisBasis basis = basisOf(axis);
    const Vec2 rh = toRadiusHeight(Vec2(profilePoint), axis);
    const CosSin t = cosSinTurn(ring, rings > 0 ? rings : 1);
    return rh.y * basis.axis + rh.x * (t.cos * basis.a + t.sin * basis.b);
}

template <class Real>
void revolveProfileInto(Span<const CurveSample> samples, const RevolveParams& params, SurfaceMesh<Real>& out) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    assert(params.steps >= 1);
    const bool swept = params.convention == Convention::Swept;
    const Profile profile = detail::makeProfile(samples, swept);
    const std::size_t q = profile.points.size();
    const std::uint32_t rings = params.steps;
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
        if (swept && std::abs(rh[i].x) <= 1e-12 * profile.extent) {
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
    const bool forward = swept ? sigma * (side >= 0.0 ? 1.0 : -1.0) > 0.0 : true;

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

    std::vector<Vec3> radial(rings);
    for (std::uint32_t j = 0; j < rings; ++j) {
        const CosSin t = cosSinTurn(j, rings);
        radial[j] = t.cos * basis.a + t.sin * basis.b;
    }

    mesh.positions.resize(static_cast<std::size_t>(poleBase) + poleList.size());
    V3* position = mesh.positions.data();
    for (std::uint32_t j = 0; j < rings; ++j)
        for (const std::size_t i : ordinary) *position++ = V3(rh[i].y * basis.axis + rh[i].x * radial[j]);
    for (const std::size_t i : poleList) *position++ = V3(rh[i].y * basis.axis);

    // Normals, numbered like the vertices: ring-major slots for ordinary
    // points (a second slot at creases), then the slots of the poles. n is
    // unit and e_ρ is a unit vector perpendicular to the axis, so the
    // normals are unit without renormalising.
    bool anyCrease = false;
    for (const auto& p : profile.points) anyCrease = anyCrease || p.crease;
    std::vector<std::uint32_t> slotOut(q), slotIn(q);
    std::uint32_t ringSlots = 0, poleSlots = 0;
    for (std::size_t i = 0; i < q; ++i) {
        std::uint32_t& counter = pole[i] ? poleSlots : ringSlots;
        slotOut[i] = counter++;
        slotIn[i] = (anyCrease && profile.points[i].crease) ? counter++ : slotOut[i];
    }
    const std::uint32_t poleSlotBase = rings * ringSlots;
    mesh.normals.resize(static_cast<std::size_t>(poleSlotBase) + poleSlots);
    V3* normal = mesh.normals.data();
    for (std::uint32_t j = 0; j < rings; ++j)
        for (const std::size_t i : ordinary) {
            *normal++ = V3(nOut[i].x * radial[j] + nOut[i].y * basis.axis);
            if (slotIn[i] != slotOut[i]) *normal++ = V3(nIn[i].x * radial[j] + nIn[i].y * basis.axis);
        }
    for (const std::size_t i : poleList) {
        *normal++ = V3(nOut[i].y * basis.axis);
        if (slotIn[i] != slotOut[i]) *normal++ = V3(nIn[i].y * basis.axis);
    }

    // Texture coordinates: u = arc length along the profile, v = angle
    // times the largest radius (or both as fractions); one extra column and
    // row for the seams.
    const bool withUvs = swept && params.uvs;
    mesh.uvs.clear();
    if (withUvs) {
        constexpr double kTwoPi = 6.283185307179586476925286766559;
        double widest = 0.0;
        for (const Vec2& p : rh) widest = std::max(widest, std::abs(p.x));
        const double turn = params.uvMode == UvMode::Unit || widest == 0.0 ? 1.0 : kTwoPi * widest;
        std::vector<double> v(static_cast<std::size_t>(rings) + 1);
        for (std::uint32_t j = 0; j <= rings; ++j) v[j] = turn * static_cast<double>(j) / rings;
        detail::writeGridUvs(profile, params.uvMode, v, mesh);
    }

    // Triangles, ring by ring, band i fastest (the course's order).
    detail::QuadGrid grid = detail::profileGrid(profile, rings, withUvs);
    grid.wrapRings = true;
    grid.forward = forward;
    auto normalId = [&](std::size_t j, std::size_t i, bool arriving) -> std::uint32_t {
        const std::uint32_t slot = arriving ? slotIn[i] : slotOut[i];
        return pole[i] ? poleSlotBase + slot : static_cast<std::uint32_t>(j) * ringSlots + slot;
    };
    if (poleList.empty()) {
        detail::writeQuadGrid<false>(
            grid, [&](std::size_t j, std::size_t i) { return static_cast<std::uint32_t>(j * cols + i); }, normalId,
            anyCrease, mesh);
    } else {
        detail::writeQuadGrid<true>(
            grid,
            [&](std::size_t j, std::size_t i) {
                return pole[i] ? poleBase + column[i] : static_cast<std::uint32_t>(j) * cols + column[i];
            },
            normalId, anyCrease, mesh);
    }
    out.closed = swept && (profile.closed || (pole.front() && pole.back()));
}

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
