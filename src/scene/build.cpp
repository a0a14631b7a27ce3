#include "swept/scene/build.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

#include "swept/curve/piecewise_cubic.h"
#include "swept/frame/course_frames.h"
#include "swept/frame/frenet.h"
#include "swept/frame/rotation_minimizing.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/surface/revolve.h"
#include "swept/surface/sweep.h"

namespace swept {

FrameMode frameModeFor(const SwpModel& model, std::size_t curve, const SwpObject* gcyl, const BuildOptions& options) {
    if (options.frames) return *options.frames;
    if (gcyl && gcyl->frames) return *gcyl->frames;
    if (model.objects[curve].frames) return *model.objects[curve].frames;
    return options.convention == Convention::Mit6837 ? FrameMode::Mit : FrameMode::Rmf;
}

std::vector<CurveSample> sampleObject(const SwpObject& o) {
    switch (o.kind) {
        case ObjectKind::Bez2:
        case ObjectKind::Bez3: {
            const auto curve = piecewiseBezier(o.points);
            assert(curve);
            return sampleUniform(*curve, o.steps);
        }
        case ObjectKind::Bsp2:
        case ObjectKind::Bsp3: {
            const auto curve = uniformCubicBSpline(o.points);
            assert(curve);
            return sampleUniform(*curve, o.steps);
        }
        case ObjectKind::Circ:
            return sampleCircle(Circle{o.center, o.radius}, o.steps);
        default:
            break;
    }
    assert(false && "not a curve");
    return {};
}

SampledCurve sampleCurve(const SwpModel& model, std::size_t index, const BuildOptions& options, const SwpObject* gcyl) {
    const SwpObject& o = model.objects[index];
    SampledCurve out;
    out.samples = sampleObject(o);
    out.mode = frameModeFor(model, index, gcyl, options);
    const std::optional<Vec3> up = (gcyl && gcyl->up) ? gcyl->up : o.up;
    switch (out.mode) {
        case FrameMode::Mit: {
            CourseFrameParams p;
            p.initialNormal = up;
            CourseFrames f = courseFrames(out.samples, p);
            out.frames = std::move(f.frames);
            out.frameFallbacks = f.fallbacks;
            break;
        }
        case FrameMode::Rmf: {
            RmfParams p;
            p.initialNormal = up;
            RmfFrames f = rotationMinimizingFrames(out.samples, p);
            out.frames = std::move(f.frames);
            break;
        }
        case FrameMode::Frenet: {
            FrenetFrames f = frenetFrames(out.samples, up);
            out.frames = std::move(f.frames);
            out.frameFallbacks = f.fallbacks;
            break;
        }
    }
    return out;
}

template <class Real>
SurfaceMesh<Real> buildSurface(const SwpModel& model, std::size_t index, const BuildOptions& options) {
    const SwpObject& s = model.objects[index];
    const std::vector<CurveSample> profile = sampleObject(model.objects[s.profile.object]);
    if (s.kind == ObjectKind::Srev) {
        RevolveParams p;
        p.steps = s.steps;
        p.axis = s.axis;
        p.convention = options.convention;
        return revolveProfile<Real>(profile, p);
    }
    assert(s.kind == ObjectKind::Gcyl);
    const SampledCurve sweep = sampleCurve(model, s.sweep.object, options, &s);
    SweepParams p;
    p.convention = options.convention;
    return sweepAlong<Real>(profile, sweep.frames, p);
}

template SurfaceMesh<float> buildSurface<float>(const SwpModel&, std::size_t, const BuildOptions&);
template SurfaceMesh<double> buildSurface<double>(const SwpModel&, std::size_t, const BuildOptions&);

std::uint64_t sampleCountOf(const SwpObject& o) noexcept {
    switch (o.kind) {
        case ObjectKind::Bez2:
        case ObjectKind::Bez3:
            return uniformSampleCount(o.points.size() < 4 ? 0 : (o.points.size() - 1) / 3, o.steps);
        case ObjectKind::Bsp2:
        case ObjectKind::Bsp3:
            return uniformSampleCount(o.points.size() < 4 ? 0 : o.points.size() - 3, o.steps);
        case ObjectKind::Circ:
            return std::uint64_t(o.steps) + 1;
        default:
            return 0;
    }
}

std::uint64_t estimatedBytes(const SwpModel& model, std::size_t index) noexcept {
    constexpr std::uint64_t kPerSample = sizeof(CurveSample) + sizeof(Frame);
    const SwpObject& o = model.objects[index];
    if (isCurve(o.kind)) return sampleCountOf(o) * kPerSample;
    const std::uint64_t profile = sampleCountOf(model.objects[o.profile.object]);
    if (o.kind == ObjectKind::Srev) return profile * kPerSample + revolveBytes(profile, o.steps, sizeof(float));
    const std::uint64_t rings = sampleCountOf(model.objects[o.sweep.object]);
    return (profile + rings) * kPerSample + sweepBytes(profile, rings, sizeof(float));
}

std::string formatBytes(std::uint64_t bytes) {
    char buf[64];
    if (bytes >= (std::uint64_t(1) << 30))
        std::snprintf(buf, sizeof buf, "%.2f GiB", static_cast<double>(bytes) / double(1 << 30));
    else if (bytes >= (std::uint64_t(1) << 20))
        std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / double(1 << 20));
    else
        std::snprintf(buf, sizeof buf, "%llu bytes", static_cast<unsigned long long>(bytes));
    return buf;
}

std::vector<Diagnostic> checkMemoryBudget(const SwpModel& model, const std::string& file, const BuildOptions& options) {
    std::vector<Diagnostic> out;
    for (std::size_t i = 0; i < model.objects.size(); ++i) {
        const SwpObject& o = model.objects[i];
        const std::uint64_t bytes = estimatedBytes(model, i);
        // Meshes index vertices with 32 bits.
        std::uint64_t vertices = 0;
        if (o.kind == ObjectKind::Srev) vertices = sampleCountOf(model.objects[o.profile.object]) * o.steps;
        if (o.kind == ObjectKind::Gcyl)
            vertices = sampleCountOf(model.objects[o.profile.object]) * sampleCountOf(model.objects[o.sweep.object]);
        const std::string label = labelOf(o);
        if (vertices > 0xffffffffull) {
            out.push_back({Diagnostic::Severity::Error, file, o.nameLoc,
                           label + " would have " + std::to_string(vertices) +
                               " vertices, more than a mesh can index (2^32 - 1); use fewer steps"});
        } else if (bytes > options.maxMemoryBytes) {
            out.push_back({Diagnostic::Severity::Error, file, o.nameLoc,
                           label + " would need about " + formatBytes(bytes) + ", more than the memory budget of " +
                               formatBytes(options.maxMemoryBytes) + " (--max-memory); use fewer steps"});
        }
    }
    return out;
}

std::vector<std::string> explainSurface(const SwpModel& model, std::size_t index, const BuildOptions& options,
                                        const MeshCheck& check) {
    std::vector<std::string> out;
    const SwpObject& s = model.objects[index];
    if (check.triangles == 0) {
        out.push_back(s.kind == ObjectKind::Gcyl
                          ? "its profile or its sweep collapses to a single point (a circle of radius 0?)"
                          : "its profile collapses to a single point");
        return out;
    }
    const std::vector<CurveSample> profile = sampleObject(model.objects[s.profile.object]);
    if (s.kind == ObjectKind::Srev) {
        bool negative = false, positive = false, onAxis = false;
        for (const CurveSample& c : profile) {
            const double rho = s.axis == Axis::X ? c.position.y : c.position.x;
            negative = negative || rho < 0.0;
            positive = positive || rho > 0.0;
            onAxis = onAxis || rho == 0.0;
        }
        if (negative && positive)
            out.push_back("its profile crosses the axis of revolution, so the surface passes through itself");
        if (onAxis && check.degenerate > 0 && options.convention == Convention::Mit6837)
            out.push_back(
                "profile points on the axis give zero-area triangles in the course's layout "
                "(swept's default convention welds them into a pole)");
    } else {
        // Folding: the profile reaches past the sweep's radius of curvature.
        double reach = 0.0;
        for (const CurveSample& c : profile) reach = std::max(reach, std::hypot(c.position.x, c.position.y));
        const std::vector<CurveSample> sweep = sampleObject(model.objects[s.sweep.object]);
        double kappa = 0.0;
        for (const CurveSample& c : sweep) {
            const double speed = glm::length(c.d1);
            if (speed > 0.0) kappa = std::max(kappa, glm::length(glm::cross(c.d1, c.d2)) / (speed * speed * speed));
        }
        if (reach * kappa > 1.0 && check.invertedFaces > 0) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "the sweep bends tighter (radius of curvature %.3g) than the profile reaches (%.3g), so "
                          "the tube folds over itself there",
                          1.0 / kappa, reach);
            out.push_back(buf);
        }
        if (options.convention == Convention::Mit6837 && check.boundaryEdges > 0)
            out.push_back("the course's layout leaves duplicate seam vertices (open edges where the surface closes)");
    }
    return out;
}

}  // namespace swept
