#include "swept/frame/course_frames.h"

#include <cmath>

namespace swept {

namespace {

/// The course's approx(): squared distance below 1e-8.
bool courseApprox(const Vec3& a, const Vec3& b) { return lengthSquared(a - b) < 1e-8; }

std::optional<Vec3> normalFromBinormal(const Vec3& previousBinormal, const Vec3& t) {
    const Vec3 n = glm::cross(previousBinormal, t);
    const double len = glm::length(n);
    if (!(len > 1e-12)) return std::nullopt;
    return n / len;
}

}  // namespace

CourseFrames courseFrames(Span<const CurveSample> samples, const CourseFrameParams& params) {
    CourseFrames out;
    out.frames.resize(samples.size());
    Vec3 previousB = params.seedBinormal;
    Vec3 previousN{0.0};
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Vec3& t = samples[i].tangent;
        std::optional<Vec3> n;
        if (i == 0 && params.initialNormal) n = perpendicularUnit(*params.initialNormal, t);
        if (!n) n = normalFromBinormal(previousB, t);
        if (!n) {
            ++out.fallbacks;
            if (i == 0) {
                n = normalFromBinormal({0.0, 1.0, 0.0}, t);
                if (!n) n = normalFromBinormal({1.0, 0.0, 0.0}, t);
            } else {
                n = perpendicularUnit(previousN, t);
                if (!n) n = axisPerpendicular(t);
            }
        }
        Vec3 b = glm::cross(t, *n);
        b /= glm::length(b);
        out.frames[i] = {samples[i].position, t, *n, b};
        previousB = b;
        previousN = *n;
    }

    const std::size_t count = samples.size();
    if (params.closeLoops && count >= 2 && courseApprox(samples[0].position, samples[count - 1].position) &&
        courseApprox(samples[0].tangent, samples[count - 1].tangent)) {
        const Frame& first = out.frames.front();
        const Frame& last = out.frames.back();
        const double alpha = std::atan2(glm::dot(first.normal, last.binormal), glm::dot(first.normal, last.normal));
        for (std::size_t i = 0; i < count; ++i)
            out.frames[i] =
                rotateAboutTangent(out.frames[i], alpha * static_cast<double>(i) / static_cast<double>(count - 1));
        out.closed = true;
        out.closureAngle = alpha;
    }
    return out;
}

}  // namespace swept
