#include "swept/frame/rotation_minimizing.h"

#include <cmath>

namespace swept {

Vec3 doubleReflect(const Vec3& r, const Point3& xa, const Vec3& ta, const Point3& xb, const Vec3& tb) noexcept {
    // Reflection R1 in the plane bisecting the chord v1 = xb - xa. Where the
    // samples coincide, the limit of a short chord along ta: the plane
    // perpendicular to ta. (Skipping R1 there would leave one reflection,
    // which reverses the frame's handedness.)
    Vec3 v1 = xb - xa;
    double c1 = glm::dot(v1, v1);
    if (!(c1 > 0.0)) {
        v1 = ta;
        c1 = glm::dot(ta, ta);
    }
    const Vec3 rL = r - (2.0 / c1) * glm::dot(v1, r) * v1;
    const Vec3 tL = ta - (2.0 / c1) * glm::dot(v1, ta) * v1;
    // Reflection R2 in the plane that maps tL onto tb.
    const Vec3 v2 = tb - tL;
    const double c2 = glm::dot(v2, v2);
    Vec3 next = rL;
    if (c2 > 0.0) next = rL - (2.0 / c2) * glm::dot(v2, rL) * v2;
    // Remove the rounding that leaves next slightly off the normal plane.
    const auto clean = perpendicularUnit(next, tb);
    return clean ? *clean : axisPerpendicular(tb);
}

namespace {

bool liesInPlaneZ0(Span<const CurveSample> samples) {
    for (const CurveSample& s : samples)
        if (s.position.z != 0.0 || s.tangent.z != 0.0 || s.tangentIn.z != 0.0) return false;
    return true;
}

/// Index of the first sample where the curve bends, and its principal normal.
struct Bend {
    std::size_t index = 0;
    Vec3 normal{0.0};
};

std::optional<Bend> firstBend(Span<const CurveSample> samples, double extent) {
    if (!(extent > 0.0)) return std::nullopt;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const CurveSample& s = samples[i];
        const double speed = glm::length(s.d1);
        if (!(speed > 1e-12 * extent)) continue;
        // kappa = |C' x C''| / |C'|^3; bending when kappa * extent > 1e-8.
        const double kappa = glm::length(glm::cross(s.d1, s.d2)) / (speed * speed * speed);
        if (!(kappa * extent > 1e-8)) continue;
        if (const auto n = perpendicularUnit(s.d2, s.tangent)) return Bend{i, *n};
    }
    return std::nullopt;
}

}  // namespace

RmfFrames rotationMinimizingFrames(Span<const CurveSample> samples, const RmfParams& params) {
    RmfFrames out;
    const std::size_t n = samples.size();
    out.frames.resize(n);
    if (n == 0) return out;
    const double extent = sampleExtent(samples);

    // The first normal, by the rule documented in the header.
    const Vec3& t0 = samples[0].tangent;
    std::optional<Vec3> r0;
    if (params.initialNormal) {
        r0 = perpendicularUnit(*params.initialNormal, t0);
        if (r0) out.rule = InitialFrameRule::Given;
    }
    if (!r0 && liesInPlaneZ0(samples)) {
        r0 = glm::cross(Vec3{0.0, 0.0, 1.0}, t0);
        out.rule = InitialFrameRule::PlanarXY;
    }
    const std::optional<Bend> bend = r0 ? std::nullopt : firstBend(samples, extent);
    if (!r0) {
        r0 = axisPerpendicular(t0);
        out.rule = bend ? InitialFrameRule::PrincipalNormal : InitialFrameRule::AxisFallback;
    }

    // Carry the normal along by double reflection.
    out.frames[0] = frameFromNormal(samples[0].position, t0, *r0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const CurveSample& a = samples[i];
        const CurveSample& b = samples[i + 1];
        const Vec3 r = doubleReflect(out.frames[i].normal, a.position, a.tangent, b.position, b.tangent);
        out.frames[i + 1] = frameFromNormal(b.position, b.tangent, r);
    }

    // An RMF is unique up to one rotation about the tangents: choose it so
    // that the normal equals the principal normal at the first bend.
    if (bend) {
        const Frame& f = out.frames[bend->index];
        const double phi = signedAngle(f.normal, bend->normal, f.tangent);
        for (Frame& frame : out.frames) frame = rotateAboutTangent(frame, phi);
        out.anchor = bend->index;
    }

    // On a loop, spread the holonomy by arc length so that the ends meet.
    if (params.closeLoops && closesSmoothly(samples, {1e-9 * extent, 1e-9})) {
        const Frame& first = out.frames.front();
        const double alpha = signedAngle(out.frames.back().normal, first.normal, first.tangent);
        std::vector<double> s(n, 0.0);
        for (std::size_t i = 1; i < n; ++i)
            s[i] = s[i - 1] + glm::length(samples[i].position - samples[i - 1].position);
        const double total = s.back();
        if (total > 0.0)
            for (std::size_t i = 1; i + 1 < n; ++i)
                out.frames[i] = rotateAboutTangent(out.frames[i], alpha * s[i] / total);
        out.frames[n - 1] = out.frames[0];
        out.frames[n - 1].origin = samples[n - 1].position;
        out.closed = true;
        out.twist = alpha;
    }
    return out;
}

}  // namespace swept
