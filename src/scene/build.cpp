#include "swept/scene/build.h"

#include "sweep_within.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

#include "swept/curve/bspline.h"
#include "swept/curve/catmull_rom.h"
#include "swept/curve/hermite.h"
#include "swept/curve/knot_vector.h"
#include "swept/curve/natural_spline.h"
#include "swept/curve/nurbs.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/frame/course_frames.h"
#include "swept/frame/frenet.h"
#include "swept/frame/rotation_minimizing.h"
#include "swept/math/constants.h"
#include "swept/math/number_text.h"
#include "swept/math/saturating.h"
#include "swept/mesh/combine.h"
#include "swept/sampling/chain_sampling.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/scene/object_kinds.h"
#include "swept/surface/boundary_caps.h"
#include "swept/surface/extrude.h"
#include "swept/surface/loft.h"
#include "swept/surface/revolve.h"
#include "swept/surface/sweep.h"

namespace swept {

FrameMode frameModeFor(const SwpModel& model, std::size_t curve, const SwpObject* gcyl, const BuildOptions& options) {
    if (options.frames) return *options.frames;
    if (gcyl && gcyl->frames) return *gcyl->frames;
    if (model.objects[curve].frames) return *model.objects[curve].frames;
    return options.convention == Convention::Mit6837 ? FrameMode::Mit : FrameMode::Rmf;
}

Nurbs nurbsOfObject(const SwpObject& o) {
    const int p = static_cast<int>(o.degree);
    Nurbs curve;
    curve.degree = p;
    switch (o.knotMode) {
        case KnotMode::Clamped: {
            curve.points = o.points;
            curve.knots = clampedUniformKnots(o.points.size(), p);
            const double spans = static_cast<double>(o.points.size()) - p;
            for (double& u : curve.knots) u *= spans;
            break;
        }
        case KnotMode::Uniform:
            curve.points = o.points;
            curve.knots = uniformKnots(o.points.size(), p);
            break;
        case KnotMode::Closed: {
            const std::optional<BSpline> loop = periodicBSpline(o.points, p);
            assert(loop);
            curve.points = loop->points;
            curve.knots = loop->knots;
            break;
        }
        case KnotMode::Explicit:
            curve.points = o.points;
            curve.knots = snapKnots(o.knots);  // knots that count as one, made one
            break;
    }
    if (!o.weights.empty()) {
        curve.weights = o.weights;
        if (o.knotMode == KnotMode::Closed)  // the wrapped points keep their weights
            for (std::size_t i = o.weights.size(); i < curve.points.size(); ++i)
                curve.weights.push_back(o.weights[i % o.weights.size()]);
    } else {
        curve.weights.assign(curve.points.size(), 1.0);
    }
    return curve;
}

namespace {

/// The cubic pieces of a hermite, catmull or interp object.
PiecewiseCubic cubicOfObject(const SwpObject& o) {
    std::optional<PiecewiseCubic> curve;
    switch (familyOf(o.kind)) {
        case KindFamily::Hermite: {
            std::vector<Point3> points;
            std::vector<Vec3> tangents;
            for (std::size_t i = 0; i + 1 < o.points.size(); i += 2) {
                points.push_back(o.points[i]);
                tangents.push_back(o.points[i + 1]);
            }
            curve = hermiteSpline(points, tangents);
            break;
        }
        case KindFamily::CatmullRom:
            curve = catmullRomSpline(o.points, o.param, o.closed);
            break;
        default:
            assert(familyOf(o.kind) == KindFamily::Interpolating);
            curve = o.closed ? periodicCubicSpline(o.points) : naturalCubicSpline(o.points);
            break;
    }
    assert(curve);
    return std::move(*curve);
}

BezierChain circleChain(const SwpObject& o) {
    // Four rational quadratic quarters, piece k on [k π/2, (k + 1) π/2]
    // (u is close to, not exactly, the angle), in the direction of travel
    // sampleCircle uses.
    const double r = o.radius;
    const double w = std::sqrt(0.5);
    const Point3 c{o.center, 0.0};
    const Point3 corner[4] = {{1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}, {1, -1, 0}};
    const Point3 axis[5] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {1, 0, 0}};
    BezierChain chain;
    for (int k = 0; k < 4; ++k) {
        chain.pieces.push_back({{c + r * axis[k], c + r * corner[k], c + r * axis[k + 1]}, {1.0, w, 1.0}});
        chain.breaks.push_back(k * M_PI / 2);
    }
    chain.breaks.push_back(2 * M_PI);
    return chain;
}

}  // namespace

BezierChain chainOfObject(const SwpObject& o) {
    switch (familyOf(o.kind)) {
        case KindFamily::CourseBezier:
            return chainOf(*piecewiseBezier(o.points));
        case KindFamily::CourseBSpline:
            return chainOf(*uniformCubicBSpline(o.points));
        case KindFamily::Circle:
            return circleChain(o);
        case KindFamily::Bezier:
            return bezierChainThrough(o.points, static_cast<int>(o.degree));
        case KindFamily::BSpline:
        case KindFamily::Nurbs: {
            const Nurbs curve = nurbsOfObject(o);
            const std::vector<BezierPiece> pieces = decomposeToBezier(curve);
            BezierChain chain;
            chain.breaks = domainBreakpoints(curve.degree, curve.knots);
            const bool rational = familyOf(o.kind) == KindFamily::Nurbs && !o.weights.empty();
            for (const BezierPiece& b : pieces)
                chain.pieces.push_back({b.cp, rational ? b.weights : std::vector<double>{}});
            assert(chain.breaks.size() == chain.pieces.size() + 1);
            return chain;
        }
        case KindFamily::Hermite:
        case KindFamily::CatmullRom:
        case KindFamily::Interpolating:
            return chainOf(cubicOfObject(o));
        case KindFamily::Conic: {
            // One quadratic rational Bézier piece on [0, 1], weights 1, w, 1.
            BezierChain chain;
            chain.pieces.push_back({o.points, o.weights.empty() ? std::vector<double>{1.0, 1.0, 1.0} : o.weights});
            chain.breaks = {0.0, 1.0};
            return chain;
        }
        case KindFamily::Revolution:
        case KindFamily::Cylinder:
        case KindFamily::PatchSet:
        case KindFamily::SplineSurface:
        case KindFamily::PatchFile:
        case KindFamily::Lofted:
        case KindFamily::Extruded:
        case KindFamily::TextFigure:
        case KindFamily::SvgFigure:
            break;
    }
    assert(false && "chainOfObject needs a curve");
    return {};
}

std::optional<double> toleranceFor(const SwpObject& curve, const BuildOptions& options) noexcept {
    if (options.tolerance) return options.tolerance;
    return curve.tolerance;
}

std::vector<CurveSample> sampleObject(const SwpObject& o, const BuildOptions& options) {
    assert(isCurve(o.kind));
    const KindFamily family = familyOf(o.kind);
    const std::optional<double> tolerance = toleranceFor(o, options);
    if (tolerance) {
        if (family == KindFamily::Circle)
            return sampleCircle(Circle{o.center, o.radius},
                                static_cast<std::uint32_t>(std::min<std::uint64_t>(
                                    circleStepsWithin(o.radius, *tolerance, o.steps), 0xffffffffu)));
        const BezierChain chain = chainOfObject(o);
        return sampleChainAt(chain, flattenParams(chain, o.steps, *tolerance));
    }
    switch (family) {
        case KindFamily::CourseBezier:
            return sampleUniform(*piecewiseBezier(o.points), o.steps);
        case KindFamily::CourseBSpline:
            return sampleUniform(*uniformCubicBSpline(o.points), o.steps);
        case KindFamily::Circle:
            return sampleCircle(Circle{o.center, o.radius}, o.steps);
        case KindFamily::Hermite:
        case KindFamily::CatmullRom:
        case KindFamily::Interpolating:
            return sampleUniform(cubicOfObject(o), o.steps);
        default:
            return sampleChain(chainOfObject(o), o.steps);
    }
}

namespace {

/// Samples with the frames of a mode, the first normal toward `up` if given.
SampledCurve framed(std::vector<CurveSample> samples, FrameMode mode, const std::optional<Vec3>& up) {
    SampledCurve out;
    out.samples = std::move(samples);
    out.mode = mode;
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

}  // namespace

SampledCurve sampleCurve(const SwpModel& model, std::size_t index, const BuildOptions& options, const SwpObject* gcyl) {
    const SwpObject& o = model.objects[index];
    return framed(sampleObject(o, options), frameModeFor(model, index, gcyl, options),
                  (gcyl && gcyl->up) ? gcyl->up : o.up);
}

std::vector<SampledPath> sampleFigure(const SwpObject& figure, const BuildOptions& options) {
    assert(isFigure(figure.kind));
    const std::optional<double> tolerance = toleranceFor(figure, options);
    std::vector<SampledPath> out;
    out.reserve(figure.figure.paths.size());
    for (const FigurePath& path : figure.figure.paths) {
        SampledPath sampled;
        sampled.closed = path.closed;
        sampled.samples = tolerance ? sampleChainAt(path.chain, flattenParams(path.chain, figure.steps, *tolerance))
                                    : sampleChain(path.chain, figure.steps);
        out.push_back(std::move(sampled));
    }
    return out;
}

std::optional<double> surfaceTolerance(const SwpObject& surface, const BuildOptions& options) noexcept {
    if (options.tolerance) return options.tolerance;
    return surface.tolerance;
}

BuildOptions curveOptionsFor(const SwpObject& surface, const BuildOptions& options) {
    BuildOptions out = options;
    const std::optional<double> t = surfaceTolerance(surface, options);
    if (!t) return out;
    // A revolution shares its tolerance between the profile's polyline and
    // the rings' polygons; a sweep's curves each get all of it.
    out.tolerance = familyOf(surface.kind) == KindFamily::Revolution ? *t / 2 : *t;
    return out;
}

namespace {

/// A profile point's signed distance from the axis of a revolution about
/// `axis`: its y about x, its x about any other (the profile is revolved
/// about y and turned onto the axis).
double acrossAxis(const Point3& p, Axis axis) noexcept { return axis == Axis::X ? p.y : p.x; }

/// body(chain) for each Bézier chain of a profile that is not a circle: its
/// own, or each of a figure's paths.
template <class Body>
void forEachProfileChain(const SwpObject& profile, const Body& body) {
    if (isFigure(profile.kind))
        for (const FigurePath& path : profile.figure.paths) body(path.chain);
    else
        body(chainOfObject(profile));
}

}  // namespace

double largestRadius(const SwpObject& profile, Axis axis) {
    // A Bézier piece lies in the hull of its control points (weights > 0), so
    // the largest distance of a control point from the axis bounds the
    // curve's; a circle's is its centre's distance plus its radius.
    if (familyOf(profile.kind) == KindFamily::Circle)
        return std::abs(acrossAxis(Point3(profile.center, 0.0), axis)) + std::abs(profile.radius);
    double widest = 0.0;
    forEachProfileChain(profile, [&](const BezierChain& chain) {
        for (const BezierPiece& piece : chain.pieces)
            for (const Point3& p : piece.cp) widest = std::max(widest, std::abs(acrossAxis(p, axis)));
    });
    return widest;
}

RevolveParams revolveParamsOf(const SwpModel& model, std::size_t index, const BuildOptions& options) {
    const SwpObject& srev = model.objects[index];
    RevolveParams p;
    p.steps = srev.steps;
    if (const std::optional<double> t = surfaceTolerance(srev, options); t && options.convention == Convention::Swept) {
        const double widest = largestRadius(model.objects[srev.profile.object], srev.axis);
        std::uint64_t steps = srev.steps;
        if (srev.pitch == 0.0) {
            // A chord of angle Δθ at radius ρ is ρ (1 - cos(Δθ/2)) from its
            // arc (circleStepsWithin): the widest within t/2.
            steps = circleStepsWithin(widest, *t / 2, srev.steps);
        } else if (widest > 0.0 && std::isfinite(widest)) {
            // ρ Δθ²/8 <= t/4: Δθ <= sqrt(2t/ρ).
            const double turn = 2.0 * M_PI / std::sqrt(2.0 * *t / widest);
            steps = std::max(steps, saturatingCount(std::ceil(std::min(turn, 4294967295.0))));
        }
        p.steps = static_cast<std::uint32_t>(std::min<std::uint64_t>(steps, 0x7fffffffu));
    }
    p.axis = srev.axis;
    p.direction = srev.axisDirection.value_or(Vec3(0.0));
    p.convention = options.convention;
    p.uvMode = srev.uv;
    p.turns = srev.turns;
    p.pitch = srev.pitch;
    p.caps = srev.caps;
    return p;
}

double screwSegmentReach(const SwpModel& model, std::size_t index, const BuildOptions& options) {
    const SwpObject& srev = model.objects[index];
    const std::optional<double> t = surfaceTolerance(srev, options);
    if (familyOf(srev.kind) != KindFamily::Revolution || srev.pitch == 0.0 || !t ||
        options.convention != Convention::Swept)
        return std::numeric_limits<double>::infinity();
    // D Δθ/4 <= t/4 with Δθ = 2π/steps.
    return *t * double(revolveParamsOf(model, index, options).steps) / (2.0 * M_PI);
}

std::uint64_t screwExtraPoints(const SwpModel& model, std::size_t index, const BuildOptions& options) {
    const double reach = screwSegmentReach(model, index, options);
    if (!(reach < std::numeric_limits<double>::infinity())) return 0;
    // A polyline through points of the curve varies across the axis no more
    // than the curve does, and a Bézier or rational piece (positive weights)
    // no more than its control polygon: a segment that varies by L gains at
    // most L / reach points.
    const SwpObject& srev = model.objects[index];
    const SwpObject& profile = model.objects[srev.profile.object];
    double variation = 0.0;
    if (familyOf(profile.kind) == KindFamily::Circle)
        variation = 4.0 * std::abs(profile.radius);
    else
        forEachProfileChain(profile, [&](const BezierChain& chain) {
            for (const BezierPiece& piece : chain.pieces)
                for (std::size_t k = 1; k < piece.cp.size(); ++k)
                    variation += std::abs(acrossAxis(piece.cp[k] - piece.cp[k - 1], srev.axis));
        });
    return saturatingCount(std::ceil(variation / reach));
}

std::vector<CurveSample> screwProfile(std::vector<CurveSample> profile, Axis axis, double reach) {
    if (!(reach < std::numeric_limits<double>::infinity()) || profile.size() < 2) return profile;
    std::vector<CurveSample> out;
    out.reserve(profile.size());
    out.push_back(profile.front());
    for (std::size_t k = 1; k < profile.size(); ++k) {
        const CurveSample& a = profile[k - 1];
        const CurveSample& b = profile[k];
        const Vec3 d = b.position - a.position;
        const double parts = std::ceil(std::abs(acrossAxis(d, axis)) / reach);
        const std::size_t n = parts > 1.0 ? static_cast<std::size_t>(std::min(parts, 1e7)) : 1;
        for (std::size_t i = 1; i < n; ++i) {
            const double f = double(i) / double(n);
            CurveSample c;
            c.u = a.u + f * (b.u - a.u);
            c.position = a.position + f * d;
            c.d1 = d;
            c.d2 = Vec3(0.0);
            const Vec3 blend = (1.0 - f) * a.tangent + f * b.tangentIn;
            c.tangent = c.tangentIn = glm::length(blend) > 0.0 ? glm::normalize(blend) : a.tangent;
            out.push_back(c);
        }
        out.push_back(b);
    }
    return out;
}

bool shapesProfile(const SwpObject& gcyl) noexcept {
    return !gcyl.scale.empty() || !gcyl.scaleCurve.name.empty() || gcyl.twist != 0.0 || gcyl.twistRate != 0.0;
}

namespace {

/// A scale law of a gcyl as a function of the fraction f of the sweep:
/// the value and its derivative by f.
struct ScaleLaw {
    enum class Kind { One, Constant, Spline, Graph } kind = Kind::One;
    double constant = 1.0;
    PiecewiseCubic spline;  // through (k/(n-1), v_k), piece k on [k, k+1]
    BezierChain graph;      // y over x
    double x0 = 0.0, x1 = 1.0;

    [[nodiscard]] std::pair<double, double> at(double f) const {
        switch (kind) {
            case Kind::One:
                return {1.0, 0.0};
            case Kind::Constant:
                return {constant, 0.0};
            case Kind::Spline: {
                const double n = static_cast<double>(spline.pieceCount());
                return {spline.eval(f * n).y, spline.derivative(f * n).y * n};
            }
            case Kind::Graph: {
                // The u where x(u) = x0 + f (x1 - x0), by bisection on the
                // chain (its x runs one way: the parser checks its points).
                const double target = x0 + f * (x1 - x0);
                const bool rising = x1 > x0;
                double lo = graph.domain().lo, hi = graph.domain().hi;
                for (int k = 0; k < 200 && lo < hi; ++k) {
                    const double mid = 0.5 * (lo + hi);
                    if (mid <= lo || mid >= hi) break;
                    ((graph.eval(mid).x < target) == rising ? lo : hi) = mid;
                }
                const double u = 0.5 * (lo + hi);
                const Vec3 d = graph.derivative(u);
                return {graph.eval(u).y, d.x != 0.0 ? d.y / d.x * (x1 - x0) : 0.0};
            }
        }
        return {1.0, 0.0};
    }
};

ScaleLaw scaleLawOf(const SwpModel& model, const SwpObject& gcyl) {
    ScaleLaw law;
    if (!gcyl.scaleCurve.name.empty()) {
        law.kind = ScaleLaw::Kind::Graph;
        law.graph = chainOfObject(model.objects[gcyl.scaleCurve.object]);
        law.x0 = law.graph.eval(law.graph.domain().lo).x;
        law.x1 = law.graph.eval(law.graph.domain().hi).x;
    } else if (gcyl.scale.size() == 1) {
        law.kind = ScaleLaw::Kind::Constant;
        law.constant = gcyl.scale[0];
    } else if (gcyl.scale.size() >= 2) {
        std::vector<Point3> points;
        for (std::size_t k = 0; k < gcyl.scale.size(); ++k) points.push_back({double(k), gcyl.scale[k], 0.0});
        std::optional<PiecewiseCubic> spline = naturalCubicSpline(points);
        assert(spline);
        law.kind = ScaleLaw::Kind::Spline;
        law.spline = std::move(*spline);
    }
    return law;
}

}  // namespace

SweepShaping shapeAlong(const SwpModel& model, const SwpObject& gcyl, Span<const CurveSample> samples) {
    SweepShaping out;
    const std::size_t n = samples.size();
    if (n == 0) return out;
    // Arc length along the samples' polyline, and the fraction of the sweep.
    std::vector<double> sigma(n, 0.0);
    for (std::size_t j = 1; j < n; ++j)
        sigma[j] = sigma[j - 1] + glm::length(samples[j].position - samples[j - 1].position);
    const double length = sigma.back();
    const double u0 = samples.front().u, span = samples.back().u - u0;
    const ScaleLaw law = scaleLawOf(model, gcyl);
    out.shape.resize(n);
    out.curvature.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
        const CurveSample& c = samples[j];
        const double speed = glm::length(c.d1);
        // f and df/dσ.
        double f = 0.0, rate = 0.0;
        if (gcyl.alongParameter && span > 0.0) {
            f = (c.u - u0) / span;
            rate = speed > 0.0 ? 1.0 / (span * speed) : 0.0;
        } else if (length > 0.0) {
            f = sigma[j] / length;
            rate = 1.0 / length;
        }
        const auto [scale, dScale] = law.at(std::clamp(f, 0.0, 1.0));
        SweepShape& shape = out.shape[j];
        shape.scale = scale;
        shape.scaleRate = dScale * rate;
        if (gcyl.twistRate != 0.0) {
            shape.twist = gcyl.twistRate * kDegree * sigma[j];
            shape.twistRate = gcyl.twistRate * kDegree;
        } else {
            shape.twist = gcyl.twist * kDegree * f;
            shape.twistRate = gcyl.twist * kDegree * rate;
        }
        // dT/dσ = (C'' - (C''·T) T) / |C'|².
        if (speed > 0.0) {
            const Vec3 t = c.d1 / speed;
            out.curvature[j] = (c.d2 - glm::dot(c.d2, t) * t) / (speed * speed);
        }
    }
    return out;
}

Nurbs nurbsOfChain(const BezierChain& chain) {
    // Every piece raised to the highest degree, then joined with knots of
    // multiplicity p at the breaks (C0 joints: the pieces share their end
    // points and, rational, their end weights).
    int p = 1;
    for (const BezierPiece& piece : chain.pieces) p = std::max(p, static_cast<int>(piece.cp.size()) - 1);
    Nurbs curve;
    curve.degree = p;
    const bool rational = chain.rational();
    for (std::size_t k = 0; k < chain.pieces.size(); ++k) {
        const BezierPiece& piece = chain.pieces[k];
        const int degree = static_cast<int>(piece.cp.size()) - 1;
        Nurbs one;
        one.degree = degree;
        one.points = piece.cp;
        one.weights = rational && !piece.weights.empty() ? piece.weights : std::vector<double>(piece.cp.size(), 1.0);
        one.knots.assign(static_cast<std::size_t>(degree) + 1, 0.0);
        one.knots.resize(2 * static_cast<std::size_t>(degree) + 2, 1.0);
        if (degree < p) {
            const std::optional<Nurbs> raised = elevateDegree(one, p - degree);
            assert(raised);
            one = *raised;
        }
        const std::size_t first = k == 0 ? 0 : 1;  // the joint point is the previous piece's last
        for (std::size_t i = first; i < one.points.size(); ++i) {
            curve.points.push_back(one.points[i]);
            curve.weights.push_back(one.weights[i]);
        }
    }
    const std::vector<double>& b = chain.breaks;
    curve.knots.assign(static_cast<std::size_t>(p) + 1, b.front());
    for (std::size_t k = 1; k + 1 < b.size(); ++k)
        curve.knots.insert(curve.knots.end(), static_cast<std::size_t>(p), b[k]);
    curve.knots.insert(curve.knots.end(), static_cast<std::size_t>(p) + 1, b.back());
    return curve;
}

std::vector<BezierPatch> patchesOfObject(const SwpObject& o) {
    switch (familyOf(o.kind)) {
        case KindFamily::PatchSet: {
            const std::size_t each = (std::size_t(o.degree) + 1) * (std::size_t(o.degreeV) + 1);
            std::vector<BezierPatch> patches(each > 0 ? o.points.size() / each : 0);
            for (std::size_t k = 0; k < patches.size(); ++k) {
                BezierPatch& patch = patches[k];
                patch.degreeU = static_cast<int>(o.degree);
                patch.degreeV = static_cast<int>(o.degreeV);
                patch.points.assign(o.points.begin() + std::ptrdiff_t(k * each),
                                    o.points.begin() + std::ptrdiff_t((k + 1) * each));
                if (!o.weights.empty())
                    patch.weights.assign(o.weights.begin() + std::ptrdiff_t(k * each),
                                         o.weights.begin() + std::ptrdiff_t((k + 1) * each));
            }
            return patches;
        }
        case KindFamily::PatchFile:
            return o.patches;
        case KindFamily::SplineSurface:
            return decomposeToBezierPatches(surfaceOfObject(o));
        default:
            return {};
    }
}

NurbsSurface surfaceOfObject(const SwpObject& o) {
    NurbsSurface surface;
    surface.degreeU = static_cast<int>(o.degree);
    surface.degreeV = static_cast<int>(o.degreeV);
    auto knots = [](KnotMode mode, const std::vector<double>& list, std::size_t count, int p) {
        switch (mode) {
            case KnotMode::Explicit:
                return snapKnots(list);
            case KnotMode::Uniform:
                return uniformKnots(count, p);
            default: {
                // Clamped, each span of unit length, as for curves.
                std::vector<double> U = clampedUniformKnots(count, p);
                const double spans = static_cast<double>(count) - p;
                for (double& u : U) u *= spans;
                return U;
            }
        }
    };
    surface.knotsU = knots(o.knotModeU, o.knotsU, o.countU, surface.degreeU);
    surface.knotsV = knots(o.knotModeV, o.knotsV, o.countV, surface.degreeV);
    surface.points = o.points;
    surface.weights = o.weights;
    return surface;
}

std::optional<Loft> loftOfObject(const SwpModel& model, const SwpObject& o) {
    std::vector<Nurbs> sections;
    sections.reserve(o.sections.size());
    for (const NameRef& ref : o.sections) sections.push_back(nurbsOfChain(chainOfObject(model.objects[ref.object])));
    LoftParams params;
    params.degreeV = static_cast<int>(o.degree);
    params.closed = o.closed;
    return loft(sections, params);
}

namespace {

/// A patch mesh as a surface: closed when every edge has two triangles
/// that run it opposite ways.
template <class Real>
SurfaceMesh<Real> surfaceOfPatchMesh(std::optional<PatchMesh<Real>> patched) {
    SurfaceMesh<Real> out;
    if (!patched) return out;
    out.mesh = std::move(patched->mesh);
    const MeshCheck c = checkMesh(out.mesh);
    out.closed = c.triangles > 0 && c.boundaryEdges == 0 && c.nonManifoldEdges == 0 && c.misorientedEdges == 0;
    return out;
}

}  // namespace

PatchMeshParams patchParamsOf(const SwpObject& o, const BuildOptions& options) {
    PatchMeshParams p;
    p.samplesU = p.samplesV = o.steps < 0xffffffffu ? o.steps + 1 : o.steps;
    p.tolerance = toleranceFor(o, options);  // STEPS remains a minimum
    return p;
}

namespace {

/// The polygons of a figure's closed paths (their samples' xy).
std::vector<std::vector<Point2>> closedPolygons(const std::vector<SampledPath>& paths,
                                                std::vector<std::size_t>& which) {
    std::vector<std::vector<Point2>> polygons;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        if (!paths[i].closed) continue;
        std::vector<Point2> polygon;
        for (const CurveSample& c : paths[i].samples) polygon.emplace_back(c.position.x, c.position.y);
        if (polygon.size() > 1 && polygon.back() == polygon.front()) polygon.pop_back();
        polygons.push_back(std::move(polygon));
        which.push_back(i);
    }
    return polygons;
}

/// Whether the rule fills the inside of closed polygon k (an outline) or
/// leaves it empty (a hole): the material is on its left and it runs
/// counter-clockwise, or on its right and it runs clockwise.
bool enclosesMaterial(const WindingIndex& polygons, std::size_t k, FillRule rule) {
    const std::vector<Point2>& polygon = polygons.contours()[k];
    return filledOnLeft(polygons, k, rule) == (signedArea(Span<const Point2>(polygon.data(), polygon.size())) > 0.0);
}

/// Revolves each path of a figure and puts them together. A revolved
/// closed path faces out of the volume it encloses; where the path bounds
/// a hole of the figure, that volume is empty (a cavity), so its surface
/// is turned to face into it.
template <class Real>
SurfaceMesh<Real> revolveFigure(const std::vector<SampledPath>& paths, FillRule rule, const RevolveParams& params) {
    std::vector<std::size_t> which;
    const std::vector<std::vector<Point2>> polygons = closedPolygons(paths, which);
    const WindingIndex index(Span<const std::vector<Point2>>(polygons.data(), polygons.size()));
    // The ends of a turn short of a whole one are capped for the whole
    // figure at once, each outline with its holes, not path by path.
    const bool capEnds = params.caps && !revolutionWraps(params) && params.convention == Convention::Swept;
    RevolveParams each = params;
    each.caps = params.caps && !capEnds;
    SurfaceMesh<Real> out;
    out.closed = true;
    std::size_t k = 0;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        SurfaceMesh<Real> part = revolveProfile<Real>(paths[i].samples, each);
        if (k < which.size() && which[k] == i) {
            if (params.convention == Convention::Swept && !enclosesMaterial(index, k, rule)) flipOrientation(part.mesh);
            ++k;
        }
        out.closed = out.closed && (part.closed || capEnds);
        appendMesh(out.mesh, std::move(part.mesh));
    }
    if (capEnds && !out.mesh.indices.empty()) {
        const BoundaryCaps caps = capPlanarBoundaries(out.mesh);
        out.closed = out.closed && caps.capped == caps.loops;
    }
    return out;
}

}  // namespace

std::vector<ProfileRegion> regionsOf(const std::vector<SampledPath>& paths, FillRule rule,
                                     std::vector<std::vector<CurveSample>> extraHoles) {
    std::vector<std::size_t> which;
    const std::vector<std::vector<Point2>> polygons = closedPolygons(paths, which);
    const WindingIndex index(Span<const std::vector<Point2>>(polygons.data(), polygons.size()));
    std::vector<ProfileRegion> regions;
    std::vector<std::size_t> outlineOf;  // regions[r] is the outline of closed path outlineOf[r]
    std::vector<std::size_t> holes;
    for (std::size_t k = 0; k < polygons.size(); ++k) {
        if (enclosesMaterial(index, k, rule)) {
            regions.push_back({paths[which[k]].samples, {}});
            outlineOf.push_back(k);
        } else {
            holes.push_back(k);
        }
    }
    // Each hole goes to the smallest outline around its first point.
    const auto place = [&](const Point2& at, std::vector<CurveSample> hole) {
        std::optional<std::size_t> best;
        double bestArea = 0.0;
        for (std::size_t r = 0; r < regions.size(); ++r) {
            const std::vector<Point2>& outline = polygons[outlineOf[r]];
            if (windingNumber(Span<const std::vector<Point2>>(&outline, 1), at) == 0) continue;
            const double area = std::abs(signedArea(Span<const Point2>(outline.data(), outline.size())));
            if (!best || area < bestArea) best = r, bestArea = area;
        }
        if (best) regions[*best].holes.push_back(std::move(hole));
    };
    for (const std::size_t k : holes) place(polygons[k].front(), paths[which[k]].samples);
    for (std::vector<CurveSample>& hole : extraHoles)
        if (!hole.empty()) {
            const Point2 at(hole.front().position.x, hole.front().position.y);
            place(at, std::move(hole));
        }
    for (const SampledPath& path : paths)
        if (!path.closed) regions.push_back({path.samples, {}});
    return regions;
}

template <class Real>
SurfaceMesh<Real> buildSurface(const SwpModel& model, std::size_t index, const BuildOptions& options) {
    const SwpObject& s = model.objects[index];
    switch (familyOf(s.kind)) {
        case KindFamily::PatchSet:
        case KindFamily::PatchFile:
            return surfaceOfPatchMesh(meshPatches<Real>(patchesOfObject(s), patchParamsOf(s, options)));
        case KindFamily::SplineSurface:
            return surfaceOfPatchMesh(meshSurface<Real>(surfaceOfObject(s), patchParamsOf(s, options)));
        case KindFamily::Extruded: {
            // Each contour sampled STEPS times per piece (per turn for a
            // circle), or within the tolerance; a figure's closed paths.
            std::vector<std::vector<CurveSample>> contours;
            const BuildOptions curves = curveOptionsFor(s, options);
            std::optional<FillRule> figureRule;
            bool curvesToo = false, rulesDiffer = false;
            for (const NameRef& ref : s.sections) {
                SwpObject contour = model.objects[ref.object];
                contour.steps = s.steps;
                // A figure keeps its own tolerance where the extrusion gives none.
                if (s.tolerance || !isFigure(contour.kind)) contour.tolerance = s.tolerance;
                if (!isFigure(contour.kind)) {
                    curvesToo = true;
                    contours.push_back(sampleObject(contour, curves));
                    continue;
                }
                if (figureRule && *figureRule != contour.figure.rule) rulesDiffer = true;
                figureRule = contour.figure.rule;
                for (SampledPath& path : sampleFigure(contour, curves))
                    if (path.closed) contours.push_back(std::move(path.samples));
            }
            // Figures alone fill by their own rule; otherwise even-odd: a
            // contour inside another is a hole, whichever way either runs
            // (a circ always runs counter-clockwise).
            ExtrudeParams p;
            p.depth = s.depth;
            p.base = s.base;
            p.bevel = s.bevel;
            p.caps = s.caps;
            p.rule = (figureRule && !curvesToo && !rulesDiffer) ? *figureRule : FillRule::EvenOdd;
            return extrudeContours<Real>(contours, p);
        }
        case KindFamily::Lofted: {
            const std::optional<Loft> lofted = loftOfObject(model, s);
            if (!lofted) return {};
            std::optional<PatchMesh<Real>> patched = meshSurface<Real>(lofted->surface, patchParamsOf(s, options));
            // Flat closed end sections get caps (caps=, the default).
            if (patched && s.caps && !s.closed && options.convention == Convention::Swept)
                (void)capPlanarBoundaries(patched->mesh);
            return surfaceOfPatchMesh(std::move(patched));
        }
        default:
            break;
    }
    const BuildOptions curves = curveOptionsFor(s, options);
    const SwpObject& profileObject = model.objects[s.profile.object];
    if (familyOf(s.kind) == KindFamily::Revolution) {
        const RevolveParams params = revolveParamsOf(model, index, options);
        const double reach = screwSegmentReach(model, index, options);
        if (!isFigure(profileObject.kind))
            return revolveProfile<Real>(screwProfile(sampleObject(profileObject, curves), s.axis, reach), params);
        std::vector<SampledPath> paths = sampleFigure(profileObject, curves);
        for (SampledPath& path : paths) path.samples = screwProfile(std::move(path.samples), s.axis, reach);
        return revolveFigure<Real>(paths, profileObject.figure.rule, params);
    }
    assert(familyOf(s.kind) == KindFamily::Cylinder);
    // The profile: a curve with the holes= curves, or a figure's closed
    // paths each with the holes it encloses, and its open paths.
    // Under a tolerance with a guarantee, both as sampleSweepWithin chooses.
    std::optional<SweepWithin> within;
    if (sweepHasGuarantee(model, index, options))
        within = sampleSweepWithin(model, index, options, sweepSamplesAtMost(options));
    std::vector<ProfileRegion> regions;
    std::vector<SampledCurve> sweeps;
    const SwpObject& sweepObject = model.objects[s.sweep.object];
    if (within) {
        regions = std::move(within->regions);
        sweeps = std::move(within->sweeps);
    } else {
        std::vector<std::vector<CurveSample>> holes;
        for (const NameRef& hole : s.holes) holes.push_back(sampleObject(model.objects[hole.object], curves));
        if (!isFigure(profileObject.kind))
            regions.push_back({sampleObject(profileObject, curves), std::move(holes)});
        else
            regions = regionsOf(sampleFigure(profileObject, curves), profileObject.figure.rule, std::move(holes));
    }
    // The sweep: a curve, or every path of a figure (in the plane z = 0).
    if (!within && !isFigure(sweepObject.kind)) {
        sweeps.push_back(sampleCurve(model, s.sweep.object, curves, &s));
    } else if (!within) {
        const FrameMode mode = frameModeFor(model, s.sweep.object, &s, options);
        for (SampledPath& path : sampleFigure(sweepObject, curves))
            sweeps.push_back(framed(std::move(path.samples), mode, s.up));
    }
    SurfaceMesh<Real> out;
    bool first = true;
    for (const SampledCurve& sweep : sweeps) {
        SweepParams p;
        p.convention = options.convention;
        p.uvMode = s.uv;
        p.caps = s.caps;
        SweepShaping shaping;
        if (shapesProfile(s) && sweep.samples.size() == sweep.frames.size()) {
            shaping = shapeAlong(model, s, sweep.samples);
            p.shape = shaping.shape;
            p.curvature = shaping.curvature;
        }
        for (const ProfileRegion& region : regions) {
            SurfaceMesh<Real> part = region.holes.empty()
                                         ? sweepAlong<Real>(region.outline, sweep.frames, p)
                                         : sweepWithHoles<Real>(region.outline, region.holes, sweep.frames, p);
            out.closed = (first || out.closed) && part.closed;
            first = false;
            appendMesh(out.mesh, std::move(part.mesh));
        }
    }
    return out;
}

template SurfaceMesh<float> buildSurface<float>(const SwpModel&, std::size_t, const BuildOptions&);
template SurfaceMesh<double> buildSurface<double>(const SwpModel&, std::size_t, const BuildOptions&);

std::uint64_t sampleCountOf(const SwpObject& o, const BuildOptions& options) {
    const std::optional<double> tolerance = toleranceFor(o, options);
    if (isFigure(o.kind)) {  // every path's
        std::uint64_t total = 0;
        for (const FigurePath& path : o.figure.paths)
            total =
                saturatingAdd(total, saturatingAdd(tolerance ? flattenedSegmentBound(path.chain, o.steps, *tolerance)
                                                             : saturatingMul(path.chain.pieceCount(), o.steps),
                                                   1));
        return total;
    }
    if (familyOf(o.kind) == KindFamily::Circle)
        return saturatingAdd(tolerance ? circleStepsWithin(o.radius, *tolerance, o.steps) : std::uint64_t(o.steps), 1);
    if (tolerance) return saturatingAdd(flattenedSegmentBound(chainOfObject(o), o.steps, *tolerance), 1);
    std::uint64_t pieces = 0;
    const std::size_t n = o.points.size();
    switch (familyOf(o.kind)) {
        case KindFamily::CourseBezier:
            pieces = n < 4 ? 0 : (n - 1) / 3;
            break;
        case KindFamily::CourseBSpline:
            pieces = n < 4 ? 0 : n - 3;
            break;
        default:
            pieces = chainOfObject(o).pieceCount();
            break;
    }
    return saturatingAdd(saturatingMul(pieces, o.steps), 1);
}

std::vector<std::string> explainSurface(const SwpModel& model, std::size_t index, const BuildOptions& options,
                                        const MeshCheck& check) {
    std::vector<std::string> out;
    const SwpObject& s = model.objects[index];
    const KindFamily family = familyOf(s.kind);
    if (family != KindFamily::Revolution && family != KindFamily::Cylinder) {
        if (check.triangles == 0)
            out.push_back(
                family == KindFamily::Lofted
                    ? "its sections could not be lofted (equal consecutive sections, or weights that "
                      "interpolate to zero between them)"
                    : "its patches could not be meshed within the tolerance (too fine for the mesh to index?)");
        return out;
    }
    if (check.triangles == 0) {
        out.push_back(familyOf(s.kind) == KindFamily::Cylinder
                          ? "its profile or its sweep collapses to a single point (a circle of radius 0?)"
                          : "its profile collapses to a single point");
        return out;
    }
    // A figure's paths are judged by the mesh checks alone.
    if (isFigure(model.objects[s.profile.object].kind) ||
        (family == KindFamily::Cylinder && isFigure(model.objects[s.sweep.object].kind)))
        return out;
    const std::vector<CurveSample> profile = sampleObject(model.objects[s.profile.object], options);
    if (familyOf(s.kind) == KindFamily::Revolution) {
        bool onAxis = false;
        for (const CurveSample& c : profile)
            onAxis = onAxis || (s.axis == Axis::X ? c.position.y : c.position.x) == 0.0;
        if (onAxis && check.degenerate > 0 && options.convention == Convention::Mit6837)
            out.push_back(
                "profile points on the axis give zero-area triangles in the course's layout "
                "(swept's default convention welds them into a pole)");
    } else {
        if (options.convention == Convention::Mit6837 && check.boundaryEdges > 0)
            out.push_back("the course's layout leaves duplicate seam vertices (open edges where the surface closes)");
    }
    return out;
}

}  // namespace swept

namespace swept {

namespace {

/// The parameter intervals of a chain where f > 0, from the signs of f at
/// the samples' parameters, each end refined by bisection on the chain to
/// 1e-12 of the domain (f is evaluated on the exact curve, not the
/// polyline).
template <class F>
std::vector<Interval> positiveRanges(const std::vector<double>& us, const F& f, double domainLength) {
    std::vector<Interval> out;
    auto crossing = [&](double a, double b) {  // f(a) and f(b) of opposite signs
        const bool aPositive = f(a) > 0.0;
        for (int k = 0; k < 200 && b - a > 1e-12 * domainLength; ++k) {
            const double m = 0.5 * (a + b);
            ((f(m) > 0.0) == aPositive ? a : b) = m;
        }
        return 0.5 * (a + b);
    };
    bool inside = false;
    double start = 0.0;
    for (std::size_t i = 0; i < us.size(); ++i) {
        const bool positive = f(us[i]) > 0.0;
        if (positive && !inside) start = i == 0 ? us[0] : crossing(us[i - 1], us[i]);
        if (!positive && inside) out.push_back({start, crossing(us[i - 1], us[i])});
        inside = positive;
    }
    if (inside) out.push_back({start, us.back()});
    return out;
}

std::string rangesText(const std::vector<Interval>& ranges) {
    std::string text;
    const std::size_t shown = std::min<std::size_t>(ranges.size(), 4);
    for (std::size_t k = 0; k < shown; ++k)
        text += (k == 0                                     ? ""
                 : k + 1 == shown && shown == ranges.size() ? " and "
                                                            : ", ") +
                std::string("[") + threeDigits(ranges[k].lo) + ", " + threeDigits(ranges[k].hi) + "]";
    if (ranges.size() > shown) text += " and " + std::to_string(ranges.size() - shown) + " more";
    return text;
}

}  // namespace

std::vector<std::string> foldingWarnings(const SwpModel& model, std::size_t index, const BuildOptions& options) {
    std::vector<std::string> out;
    const SwpObject& s = model.objects[index];
    const KindFamily family = familyOf(s.kind);
    if (family != KindFamily::Revolution && family != KindFamily::Cylinder) return out;
    // Not yet for a figure's paths (each would be judged on its own).
    if (isFigure(model.objects[s.profile.object].kind) ||
        (family == KindFamily::Cylinder && isFigure(model.objects[s.sweep.object].kind)))
        return out;
    const SwpObject& profileCurve = model.objects[s.profile.object];
    const std::vector<CurveSample> profile = sampleObject(profileCurve, options);
    if (profile.empty()) return out;
    if (family == KindFamily::Revolution) {
        // The profile's distance from the axis, ρ(u), on the exact curve; the
        // side with less of the profile is where it has crossed.
        const BezierChain chain = profileCurve.kind == ObjectKind::Circ ? BezierChain{} : chainOfObject(profileCurve);
        const bool aboutX = s.axis == Axis::X;
        std::vector<double> us;
        double positive = 0.0, negative = 0.0, extent = 0.0;
        for (const CurveSample& c : profile) {
            us.push_back(c.u);
            const double rho = aboutX ? c.position.y : c.position.x;
            (rho > 0.0 ? positive : negative) += rho > 0.0 ? 1.0 : (rho < 0.0 ? 1.0 : 0.0);
            extent = std::max(extent, maxAbs(c.position));
        }
        if (positive == 0.0 || negative == 0.0) return out;
        const double side = positive >= negative ? -1.0 : 1.0;  // the minority's sign
        const double span = us.back() - us.front();
        auto rho = [&](double u) {
            Point3 p;
            if (profileCurve.kind == ObjectKind::Circ)
                p = Point3(profileCurve.center, 0.0) + profileCurve.radius * Point3(std::cos(u), std::sin(u), 0.0);
            else
                p = chain.eval(u);
            const double r = aboutX ? p.y : p.x;
            return std::abs(r) <= 1e-12 * extent ? 0.0 : side * r;
        };
        const std::vector<Interval> ranges = positiveRanges(us, rho, span > 0.0 ? span : 1.0);
        if (ranges.empty()) return out;
        out.push_back("its profile " + labelOf(profileCurve) + " crosses the axis of revolution (to " +
                      std::string(side > 0.0 ? "positive" : "negative") + (aboutX ? " y" : " x") + ") for u in " +
                      rangesText(ranges) + ", so the surface passes through itself there");
        return out;
    }
    // A sweep folds where the profile reaches farther than the radius of
    // curvature 1/κ(u): s(u)·R·κ(u) > 1, R the profile's largest distance
    // from its origin, s the scale there, κ of the exact sweep curve.
    double reach = 0.0;
    for (const CurveSample& c : profile) reach = std::max(reach, std::hypot(c.position.x, c.position.y));
    const SwpObject& sweepCurve = model.objects[s.sweep.object];
    const std::vector<CurveSample> sweep = sampleObject(sweepCurve, options);
    if (sweep.size() < 2 || reach == 0.0) return out;
    const bool circle = familyOf(sweepCurve.kind) == KindFamily::Circle;
    const BezierChain chain = circle ? BezierChain{} : chainOfObject(sweepCurve);
    std::vector<double> us, scales;
    const SweepShaping shaping = shapesProfile(s) ? shapeAlong(model, s, sweep) : SweepShaping{};
    for (std::size_t j = 0; j < sweep.size(); ++j) {
        us.push_back(sweep[j].u);
        scales.push_back(shaping.shape.empty() ? 1.0 : std::abs(shaping.shape[j].scale));
    }
    auto curvature = [&](double u) {
        if (circle) return sweepCurve.radius != 0.0 ? 1.0 / std::abs(sweepCurve.radius) : 0.0;
        const Vec3 d1 = chain.derivative(u), d2 = chain.secondDerivative(u);
        const double speed = glm::length(d1);
        return speed > 0.0 ? glm::length(glm::cross(d1, d2)) / (speed * speed * speed) : 0.0;
    };
    auto scaleAt = [&](double u) {  // linear between the samples' scales
        const auto it = std::upper_bound(us.begin(), us.end(), u);
        if (it == us.begin()) return scales.front();
        if (it == us.end()) return scales.back();
        const std::size_t j = static_cast<std::size_t>(it - us.begin());
        const double t = (u - us[j - 1]) / (us[j] - us[j - 1]);
        return scales[j - 1] + t * (scales[j] - scales[j - 1]);
    };
    const double span = us.back() - us.front();
    const std::vector<Interval> ranges = positiveRanges(
        us, [&](double u) { return scaleAt(u) * reach * curvature(u) - 1.0; }, span > 0.0 ? span : 1.0);
    if (ranges.empty()) return out;
    double tightest = 0.0, at = ranges.front().lo;
    for (const Interval& r : ranges)
        for (int k = 0; k <= 32; ++k) {
            const double u = r.lo + (r.hi - r.lo) * k / 32.0;
            if (curvature(u) > tightest) tightest = curvature(u), at = u;
        }
    out.push_back("its sweep " + labelOf(sweepCurve) + " bends tighter than the profile reaches (" +
                  threeDigits(reach) + (shaping.shape.empty() ? "" : ", times the scale") + ") for u in " +
                  rangesText(ranges) + " (radius of curvature down to " + threeDigits(1.0 / tightest) +
                  " at u = " + threeDigits(at) + "), so the tube folds through itself there");
    return out;
}

}  // namespace swept
