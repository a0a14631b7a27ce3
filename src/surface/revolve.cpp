#include "swept/surface/revolve.h"

#include <algorithm>
#include <cassert>
#include <cmath>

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
        case Axis::X: return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        case Axis::Z: return {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
        default: return {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}};
    }
}

}  // namespace

std::uint64_t revolveBytes(std::uint64_t profileSamples, std::uint64_t steps, std::uint64_t realSize) {
    const std::uint64_t v = profileSamples * steps;
    const std::uint64_t corners = 6 * profileSamples * steps;
    // positions + normals (up to two per point at creases) + uvs + three index arrays
    return v * 3 * realSize * 3 + (profileSamples + 1) * (steps + 1) * 2 * realSize + corners * 4 * 3 +
           profileSamples * 64;
}

template <class Real>
SurfaceMesh<Real> revolveProfile(Span<const CurveSample> samples, const RevolveParams& params) {
    using V3 = typename BasicMesh<Real>::Vec3R;
    using V2 = typename BasicMesh<Real>::Vec2R;
    assert(params.steps >= 1);
    const bool swept = params.convention == Convention::Swept;
    const Profile profile = detail::makeProfile(samples, swept);
    const std::size_t q = profile.points.size();
    const std::uint32_t rings = params.steps;
    const AxisBasis basis = basisOf(params.axis);

    SurfaceMesh<Real> out;
    if (q == 0) return out;

    // Profile in (ρ, h) with the normals of both sides of every point.
    std::vector<Vec2> rh(q), mIn(q), mOut(q);
    std::vector<char> pole(q, 0);
    for (std::size_t i = 0; i < q; ++i) {
        const auto& p = profile.points[i];
        rh[i] = toRadiusHeight(p.position, params.axis);
        mIn[i] = leftNormal(toRadiusHeight(p.tangentIn, params.axis));
        mOut[i] = leftNormal(toRadiusHeight(p.tangentOut, params.axis));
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

    // Vertex numbering: ring-major j·cols + column for ordinary points, then
    // one vertex per pole.
    std::vector<std::uint32_t> column(q, 0);
    std::uint32_t cols = 0, poles = 0;
    for (std::size_t i = 0; i < q; ++i) column[i] = pole[i] ? poles++ : cols++;
    const std::uint32_t poleBase = rings * cols;
    auto vid = [&](std::uint32_t j, std::size_t i) -> std::uint32_t {
        return pole[i] ? poleBase + column[i] : j * cols + column[i];
    };

    std::vector<CosSin> turn(rings);
    for (std::uint32_t j = 0; j < rings; ++j) turn[j] = cosSinTurn(j, rings);

    auto& mesh = out.mesh;
    mesh.positions.resize(static_cast<std::size_t>(poleBase) + poles);
    for (std::uint32_t j = 0; j < rings; ++j) {
        const Vec3 er = turn[j].cos * basis.a + turn[j].sin * basis.b;
        for (std::size_t i = 0; i < q; ++i)
            if (!pole[i]) mesh.positions[vid(j, i)] = V3(rh[i].y * basis.axis + rh[i].x * er);
    }
    for (std::size_t i = 0; i < q; ++i)
        if (pole[i]) mesh.positions[vid(0, i)] = V3(rh[i].y * basis.axis);

    // Normals: one slot per (ring, point) for the leaving side, one more for
    // the arriving side of creased points; poles have one set, not per ring.
    bool anyCrease = false;
    for (const auto& p : profile.points) anyCrease = anyCrease || p.crease;
    auto normalAt = [&](std::uint32_t j, const Vec2& m, std::size_t i, bool arriving) -> V3 {
        if (pole[i]) {
            // On the axis the ring collapses; only the axial part survives.
            double mh = m.y;
            if (std::abs(mh) <= 1e-9) {
                const std::size_t k = arriving ? (i + q - 1) % q : (i + 1) % q;
                const Vec2 chord = arriving ? rh[i] - rh[k] : rh[k] - rh[i];
                mh = chord.x;  // left normal's h-part of the chord direction
            }
            return V3((sigma * (mh >= 0.0 ? 1.0 : -1.0)) * basis.axis);
        }
        const Vec3 er = turn[j].cos * basis.a + turn[j].sin * basis.b;
        const Vec3 n = sigma * (m.x * er + m.y * basis.axis);
        return V3(n / glm::length(n));
    };
    // Normal numbering like the vertices: ring-major slots for ordinary
    // points (a second slot at creases), then the slots of the poles.
    std::vector<std::uint32_t> slotOut(q), slotIn(q);
    std::uint32_t ringSlots = 0, poleSlots = 0;
    for (std::size_t i = 0; i < q; ++i) {
        std::uint32_t& counter = pole[i] ? poleSlots : ringSlots;
        slotOut[i] = counter++;
        slotIn[i] = profile.points[i].crease ? counter++ : slotOut[i];
    }
    const std::uint32_t poleSlotBase = rings * ringSlots;
    auto nid = [&](std::uint32_t j, std::size_t i, bool arriving) -> std::uint32_t {
        const std::uint32_t slot = arriving ? slotIn[i] : slotOut[i];
        return pole[i] ? poleSlotBase + slot : j * ringSlots + slot;
    };
    if (anyCrease) {
        mesh.normals.resize(static_cast<std::size_t>(poleSlotBase) + poleSlots);
        for (std::uint32_t j = 0; j < rings; ++j)
            for (std::size_t i = 0; i < q; ++i) {
                if (pole[i] && j > 0) continue;
                mesh.normals[nid(j, i, false)] = normalAt(j, mOut[i], i, false);
                if (profile.points[i].crease) mesh.normals[nid(j, i, true)] = normalAt(j, mIn[i], i, true);
            }
    } else {
        mesh.normals.resize(mesh.positions.size());
        for (std::uint32_t j = 0; j < rings; ++j)
            for (std::size_t i = 0; i < q; ++i)
                if (!pole[i] || j == 0) mesh.normals[vid(j, i)] = normalAt(j, mOut[i], i, false);
    }

    // Texture coordinates: u = arc length fraction along the profile, v =
    // angle fraction; one extra column and row for the seams.
    const bool withUvs = swept && params.uvs;
    const std::size_t uvCols = profile.closed ? q + 1 : q;
    if (withUvs) {
        mesh.uvs.resize(uvCols * (static_cast<std::size_t>(rings) + 1));
        const double length = profile.length > 0.0 ? profile.length : 1.0;
        for (std::uint32_t j = 0; j <= rings; ++j)
            for (std::size_t i = 0; i < uvCols; ++i) {
                const double u = i < q ? profile.points[i].arcLength / length : 1.0;
                mesh.uvs[j * uvCols + i] = V2(u, static_cast<double>(j) / rings);
            }
    }

    // Triangles, ring by ring, band i fastest (the course's order).
    const std::size_t maxTriangles = 2 * bands * rings;
    mesh.indices.reserve(3 * maxTriangles);
    if (anyCrease) mesh.normalIndices.reserve(3 * maxTriangles);
    if (withUvs) mesh.uvIndices.reserve(3 * maxTriangles);
    struct Corner {
        std::uint32_t ring;  // unwrapped ring, rings for the seam copy
        std::size_t point;
        std::size_t uvColumn;
        bool arriving;
    };
    auto emit = [&](const Corner& c0, const Corner& c1, const Corner& c2) {
        const Corner* c[3] = {&c0, &c1, &c2};
        std::uint32_t v[3];
        for (int k = 0; k < 3; ++k) v[k] = vid(c[k]->ring % rings, c[k]->point);
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) return;  // collapsed at a pole
        for (int k = 0; k < 3; ++k) {
            mesh.indices.push_back(v[k]);
            if (anyCrease) mesh.normalIndices.push_back(nid(c[k]->ring % rings, c[k]->point, c[k]->arriving));
            if (withUvs)
                mesh.uvIndices.push_back(static_cast<std::uint32_t>(c[k]->ring * uvCols + c[k]->uvColumn));
        }
    };
    for (std::uint32_t j = 0; j < rings; ++j) {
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
    }
    out.closed = swept && (profile.closed || (pole.front() && pole.back()));
    return out;
}

template SurfaceMesh<float> revolveProfile<float>(Span<const CurveSample>, const RevolveParams&);
template SurfaceMesh<double> revolveProfile<double>(Span<const CurveSample>, const RevolveParams&);

}  // namespace swept
