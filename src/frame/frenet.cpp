#include "swept/frame/frenet.h"

namespace swept {

namespace {

std::optional<Vec3> principalNormal(const CurveSample& s, double extent) {
    const double speed = glm::length(s.d1);
    if (!(speed > 1e-12 * extent)) return std::nullopt;
    const double kappa = glm::length(glm::cross(s.d1, s.d2)) / (speed * speed * speed);
    if (!(kappa * extent > 1e-8)) return std::nullopt;
    return perpendicularUnit(s.d2, s.tangent);
}

Vec3 carried(const Vec3& previous, const Vec3& t) {
    const auto n = perpendicularUnit(previous, t);
    return n ? *n : axisPerpendicular(t);
}

}  // namespace

FrenetFrames frenetFrames(Span<const CurveSample> samples, std::optional<Vec3> initialNormal) {
    FrenetFrames out;
    const std::size_t n = samples.size();
    out.frames.resize(n);
    if (n == 0) return out;
    const double extent = sampleExtent(samples);

    std::vector<std::optional<Vec3>> normals(n);
    std::size_t first = n;
    for (std::size_t i = 0; i < n; ++i) {
        normals[i] = principalNormal(samples[i], extent);
        if (normals[i] && first == n) first = i;
    }
    Vec3 seed;
    if (first < n) {
        seed = *normals[first];
    } else if (initialNormal && perpendicularUnit(*initialNormal, samples[0].tangent)) {
        seed = *perpendicularUnit(*initialNormal, samples[0].tangent);
    } else {
        seed = axisPerpendicular(samples[0].tangent);
    }
    // Samples before the first bend take its normal, carried backward.
    const std::size_t start = first < n ? first : 0;
    Vec3 previous = seed;
    for (std::size_t i = start + 1; i-- > 0;) {
        const Vec3 nrm = (i == start && normals[i]) ? *normals[i] : carried(previous, samples[i].tangent);
        if (!normals[i]) ++out.fallbacks;
        out.frames[i] = frameFromNormal(samples[i].position, samples[i].tangent, nrm);
        previous = nrm;
    }
    previous = out.frames[start].normal;
    for (std::size_t i = start + 1; i < n; ++i) {
        Vec3 nrm;
        if (normals[i]) {
            nrm = *normals[i];
        } else {
            nrm = carried(previous, samples[i].tangent);
            ++out.fallbacks;
        }
        out.frames[i] = frameFromNormal(samples[i].position, samples[i].tangent, nrm);
        previous = nrm;
    }
    return out;
}

}  // namespace swept
