#include "swept/scene/exact_form.h"

#include "swept/mesh/mesh_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "swept/curve/circle.h"
#include "swept/curve/knot_vector.h"
#include "swept/frame/course_frames.h"
#include "swept/frame/frenet.h"
#include "swept/frame/rotation_minimizing.h"
#include "swept/math/constants.h"
#include "swept/math/number_text.h"
#include "swept/sampling/chain_sampling.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/scene/object_kinds.h"
#include "swept/surface/nurbs_revolution.h"
#include "swept/surface/path_fit.h"
#include "swept/surface/revolve.h"

namespace swept {

Nurbs exactCurveOf(const SwpObject& curve) {
    const KindFamily family = familyOf(curve.kind);
    if (family == KindFamily::BSpline || family == KindFamily::Nurbs) return nurbsOfObject(curve);
    return nurbsOfChain(chainOfObject(curve));
}

namespace {

/// Samples per interpolated step of a fitted path: the fit interpolates
/// every kCheckEvery-th and is measured at all of them.
constexpr std::size_t kCheckEvery = 8;
/// The most path points (samples times control points) a fit may sample.
constexpr std::size_t kMostPathPoints = std::size_t(1) << 21;

/// p turned by angle θ about the unit axis k through the origin (Rodrigues).
Point3 turnedAbout(const Point3& p, const Vec3& k, double c, double s) noexcept {
    return c * p + s * glm::cross(k, p) + (1.0 - c) * glm::dot(k, p) * k;
}

/// Fits the paths that `sampled(steps)` samples (steps per piece, a
/// multiple of kCheckEvery), doubling the steps until every path is within
/// half the tolerance at every sample (the other half left for what lies
/// between samples), or until the samples would pass kMostPathPoints.
/// `sampled` returns one PathSamples per surface; empty if it cannot.
template <class Sampler>
std::optional<std::vector<PathFit>> fitWithin(double tolerance, std::size_t paths, const Sampler& sampled,
                                              std::size_t pieces, double& deviation) {
    deviation = 0.0;
    for (std::size_t steps = 4 * kCheckEvery; (pieces * steps + 1) * paths <= kMostPathPoints; steps *= 2) {
        const std::vector<PathSamples> samples = sampled(static_cast<std::uint32_t>(steps));
        if (samples.empty()) return std::nullopt;
        std::vector<PathFit> fits;
        double worst = 0.0;
        for (const PathSamples& s : samples) {
            std::optional<PathFit> fit = fitPaths(s, kCheckEvery);
            if (!fit) return std::nullopt;
            worst = std::max(worst, fit->deviation);
            fits.push_back(std::move(*fit));
        }
        deviation = worst;
        if (worst <= tolerance / 2) return fits;
    }
    return std::nullopt;
}

/// Sets the form's tolerance and deviation, or its reason for having none.
bool approximated(ExactForm& form, const char* what, double tolerance, double deviation, bool fitted) {
    if (fitted) {
        form.tolerance = tolerance;
        form.deviation = deviation;
        return true;
    }
    form.none = std::string(what) + " could not be approximated within " + threeDigits(tolerance) +
                (deviation > 0.0 ? " (the closest fit tried strays " + threeDigits(deviation) + ")" : "");
    form.surfaces.clear();
    return false;
}

/// A screw: the profile (placed in space) turned about `axis` through the
/// origin by srev.turns whole turns, rising pitch= along it per turn, as
/// revolveProfile's rings do: control point i follows the helix
///   Q_i(θ) = turn(±axis, θ) P_i + pitch θ/2π axis,  θ in [0, 2π |turns|],
/// about the reversed axis for negative turns; v is θ.
bool screwForm(const Nurbs& profile, const Vec3& axis, const SwpObject& srev, double tolerance, ExactForm& form) {
    const double sweep = kTwoPi * std::abs(srev.turns);
    const Vec3 spin = srev.turns < 0.0 ? -axis : axis;
    const std::size_t m = profile.points.size();
    const auto sampled = [&](std::uint32_t steps) {
        PathSamples s;
        s.paths = m;
        s.breaks = {0, steps};
        for (std::uint32_t j = 0; j <= steps; ++j) {
            const double theta = sweep * j / steps;
            const double c = std::cos(theta), sn = std::sin(theta);
            s.t.push_back(theta);
            for (const Point3& p : profile.points)
                s.points.push_back(turnedAbout(p, spin, c, sn) + (srev.pitch * theta / kTwoPi) * axis);
        }
        return std::vector<PathSamples>{std::move(s)};
    };
    double deviation = 0.0;
    std::optional<std::vector<PathFit>> fits = fitWithin(tolerance, m, sampled, 1, deviation);
    if (fits) form.surfaces.push_back(surfaceOfPaths(profile, fits->front()));
    // A figure's paths screw one by one: the form strays as far as the worst.
    return approximated(form, "the screw", tolerance, std::max(form.deviation, deviation), fits.has_value());
}

/// A sweep's curve sampled `steps` times per piece, with the frames its mesh
/// converges to as its samples grow dense (see sweepForm).
struct SweepTrack {
    std::vector<CurveSample> samples;
    std::vector<Frame> frames;         ///< leaving each sample
    std::vector<std::size_t> breaks;   ///< the pieces' ends, first and last sample included
    std::vector<std::size_t> corners;  ///< the breaks where the tangent turns
    std::vector<Frame> arriving;       ///< at each corner, the frame arriving
    std::vector<SweepShape> shape;     ///< one per sample, or none
    std::size_t pieces = 1;
};

SweepTrack trackOf(const SwpModel& model, const SwpObject& gcyl, const BuildOptions& options, std::uint32_t steps) {
    const SwpObject& curve = model.objects[gcyl.sweep.object];
    SweepTrack track;
    if (familyOf(curve.kind) == KindFamily::Circle) {
        track.samples = sampleCircle(Circle{curve.center, curve.radius}, 4 * steps);
        track.breaks = {0, track.samples.size() - 1};
    } else {
        const BezierChain chain = chainOfObject(curve);
        track.samples = sampleChain(chain, steps);
        track.pieces = chain.pieceCount();
        for (std::size_t k = 0; k <= track.pieces; ++k) track.breaks.push_back(k * steps);
    }
    const std::vector<CurveSample>& x = track.samples;
    const std::size_t n = x.size();
    const std::optional<Vec3> up = gcyl.up ? gcyl.up : curve.up;
    const FrameMode mode = frameModeFor(model, gcyl.sweep.object, &gcyl, options);
    if (mode == FrameMode::Frenet) {
        track.frames = frenetFrames(x, up).frames;
    } else {
        // The double reflection step from sample to sample, as the mesh's
        // frames are carried, and across a corner the frame arriving turned
        // the least way onto the leaving tangent (the limit of the reflection
        // step that spans a corner in the mesh). The course's recursion
        // converges to the same frames from its own first one.
        bool closes = false;
        if (mode == FrameMode::Rmf) {
            RmfParams p;
            p.initialNormal = up;
            const RmfFrames rmf = rotationMinimizingFrames(x, p);
            track.frames.push_back(rmf.frames.front());
            closes = rmf.closed;
        } else {
            CourseFrameParams p;
            p.initialNormal = up;
            const CourseFrames course = courseFrames(x, p);
            track.frames.push_back(course.frames.front());
            closes = course.closed;
        }
        std::size_t nextBreak = 1;
        for (std::size_t j = 1; j < n; ++j) {
            const Frame& prev = track.frames.back();
            const bool isBreak = nextBreak + 1 < track.breaks.size() && track.breaks[nextBreak] == j;
            if (isBreak) ++nextBreak;
            const bool corner = isBreak && glm::dot(x[j].tangentIn, x[j].tangent) < 1.0 - 1e-12;
            const Vec3 arrivingTangent = corner ? x[j].tangentIn : x[j].tangent;
            const Vec3 normal = doubleReflect(prev.normal, prev.origin, prev.tangent, x[j].position, arrivingTangent);
            if (!corner) {
                track.frames.push_back(frameFromNormal(x[j].position, x[j].tangent, normal));
                continue;
            }
            track.corners.push_back(j);
            track.arriving.push_back(frameFromNormal(x[j].position, arrivingTangent, normal));
            const Vec3 a = arrivingTangent, b = x[j].tangent, v = glm::cross(a, b);
            const double c = glm::dot(a, b);
            const Vec3 turned =
                c > -1.0 + 1e-12 ? c * normal + glm::cross(v, normal) + glm::dot(v, normal) / (1.0 + c) * v : normal;
            const std::optional<Vec3> leaving = perpendicularUnit(turned, b);
            track.frames.push_back(frameFromNormal(x[j].position, b, leaving ? *leaving : axisPerpendicular(b)));
        }
        if (closes && n > 1) {
            // The loop's leftover turn spread along it, by arc length for
            // rotation-minimizing frames, by sample for the course's.
            std::vector<double> along(n, 0.0);
            for (std::size_t j = 1; j < n; ++j)
                along[j] =
                    along[j - 1] + (mode == FrameMode::Rmf ? glm::length(x[j].position - x[j - 1].position) : 1.0);
            const double alpha =
                signedAngle(track.frames.back().normal, track.frames.front().normal, track.frames.front().tangent);
            for (std::size_t j = 1; j + 1 < n; ++j)
                track.frames[j] = rotateAboutTangent(track.frames[j], alpha * along[j] / along.back());
            track.frames.back() = track.frames.front();
        }
    }
    if (options.convention == Convention::Swept && shapesProfile(gcyl)) track.shape = shapeAlong(model, gcyl, x).shape;
    return track;
}

/// The profile point (x, y) scaled and turned by the shape, placed in a
/// frame as sweepAlong places it.
Point3 placeShaped(const Point3& p, const Frame& f, const SweepShape* shape) noexcept {
    const Point2 q = shape ? shapePoint(Point2(p), *shape) : Point2(p);
    return placeInFrame(Point3(q, 0.0), f);
}

/// ∫ (x y' - y x') du over the profile: positive where its right normal,
/// the normal of the surfaces fitted to it, points away from its origin
/// (outward for a closed profile running counter-clockwise).
double turning(const Nurbs& profile) {
    double sum = 0.0;
    const std::vector<double> breaks = domainBreakpoints(profile.degree, profile.knots);
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k)
        for (int i = 0; i < 64; ++i) {
            const double u = breaks[k] + (breaks[k + 1] - breaks[k]) * (i + 0.5) / 64.0;
            const Point3 p = profile.eval(u);
            const Vec3 d = profile.derivative(u);
            sum += (p.x * d.y - p.y * d.x) * (breaks[k + 1] - breaks[k]);
        }
    return sum;
}

/// A sweep (gcyl): its profile (and each hole) carried along its curve by
/// the frames its mesh's converge to, scaled and twisted as the mesh is.
/// One surface per stretch of the curve between corners, and at each
/// corner the ruled band the mesh spans there; each fitted within the
/// tolerance (see fitWithin), v the curve's parameter.
bool sweepForm(const SwpModel& model, const SwpObject& gcyl, const BuildOptions& options, double tolerance,
               ExactForm& form) {
    const bool swept = options.convention == Convention::Swept;
    // The profiles, oriented as the mesh faces: outward, the holes' tubes
    // into the holes (the course's faces the right normal's way always).
    std::vector<Nurbs> profiles{exactCurveOf(model.objects[gcyl.profile.object])};
    for (const NameRef& hole : gcyl.holes) profiles.push_back(exactCurveOf(model.objects[hole.object]));
    for (std::size_t k = 0; k < profiles.size() && swept; ++k)
        if ((turning(profiles[k]) < 0.0) == (k == 0)) profiles[k] = reversed(profiles[k]);
    std::size_t paths = 0;
    for (const Nurbs& p : profiles) paths = std::max(paths, p.points.size());

    SweepTrack track;
    const auto sampled = [&](std::uint32_t steps) {
        track = trackOf(model, gcyl, options, steps);
        std::vector<std::size_t> ends{0};
        ends.insert(ends.end(), track.corners.begin(), track.corners.end());
        ends.push_back(track.samples.size() - 1);
        std::vector<PathSamples> out;
        for (const Nurbs& profile : profiles)
            for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
                PathSamples s;
                s.paths = profile.points.size();
                for (std::size_t b : track.breaks)
                    if (b >= ends[k] && b <= ends[k + 1]) s.breaks.push_back(b - ends[k]);
                for (std::size_t j = ends[k]; j <= ends[k + 1]; ++j) {
                    const bool arriving = j == ends[k + 1] && k + 2 < ends.size();
                    const Frame& f = arriving ? track.arriving[k] : track.frames[j];
                    const SweepShape* shape = track.shape.empty() ? nullptr : &track.shape[j];
                    s.t.push_back(track.samples[j].u);
                    for (const Point3& p : profile.points) s.points.push_back(placeShaped(p, f, shape));
                }
                out.push_back(std::move(s));
            }
        return out;
    };
    const SwpObject& curve = model.objects[gcyl.sweep.object];
    const std::size_t pieces = familyOf(curve.kind) == KindFamily::Circle ? 1 : chainOfObject(curve).pieceCount();
    double deviation = 0.0;
    const std::optional<std::vector<PathFit>> fits = fitWithin(tolerance, paths, sampled, pieces, deviation);
    if (fits) {
        const std::size_t stretches = track.corners.size() + 1;
        for (std::size_t k = 0; k < profiles.size(); ++k)
            for (std::size_t s = 0; s < stretches; ++s) {
                form.surfaces.push_back(surfaceOfPaths(profiles[k], (*fits)[k * stretches + s]));
                if (s + 1 == stretches) continue;
                // The band at corner s: the ring arriving, the ring leaving.
                const std::size_t j = track.corners[s];
                const SweepShape* shape = track.shape.empty() ? nullptr : &track.shape[j];
                std::vector<Point3> from, to;
                for (const Point3& p : profiles[k].points) {
                    from.push_back(placeShaped(p, track.arriving[s], shape));
                    to.push_back(placeShaped(p, track.frames[j], shape));
                }
                form.surfaces.push_back(ruledBetween(profiles[k], from, to));
            }
    }
    return approximated(form, "the sweep", tolerance, deviation, fits.has_value());
}

/// The exact surface of an srev, as revolveProfile places its rings; a
/// screw's approximated within `tolerance` (none if it is 0).
ExactForm revolutionForm(const SwpModel& model, const SwpObject& srev, const BuildOptions& options, double tolerance,
                         ExactForm form) {
    const bool swept = options.convention == Convention::Swept;
    const bool screw = swept && srev.pitch != 0.0;
    if (screw && !(tolerance > 0.0)) {
        form.none =
            "a screw (pitch=) has no exact NURBS form (a helix is not a rational curve), and no tolerance "
            "to approximate it within was given";
        return form;
    }
    const SwpObject& profileObject = model.objects[srev.profile.object];
    // A figure's paths each revolve as a curve profile does.
    std::vector<Nurbs> profiles;
    bool closes = false;
    if (isFigure(profileObject.kind)) {
        for (const FigurePath& path : profileObject.figure.paths) {
            profiles.push_back(nurbsOfChain(path.chain));
            closes = closes || path.closed;
        }
    } else {
        profiles.push_back(exactCurveOf(profileObject));
        closes = curveCloses(profileObject);
    }
    // The profile's (x, y) is (ρ, h) for axis y, (h, ρ) for axis x, both in
    // place; about z (and a direction, turned from z) it stands up into the
    // xz-plane first (revolveProfile's ring 0).
    Vec3 axis{0.0, 1.0, 0.0};
    if (srev.axis == Axis::X) axis = {1.0, 0.0, 0.0};
    if (srev.axis == Axis::Z) {
        const AxisTurn turn = axisTurnTo(swept && srev.axisDirection ? *srev.axisDirection : Vec3{0.0, 0.0, 1.0});
        for (Nurbs& profile : profiles)
            for (Point3& p : profile.points) p = turn(Vec3{p.x, 0.0, p.y});
        axis = turn.z;
    }
    // The course always turns once; swept turns by `turns`, the other way
    // about the axis when negative, and more than once over the same surface.
    const bool wraps = !swept || (srev.turns == 1.0 && !screw);
    const double turns = wraps ? 1.0 : std::min(std::abs(srev.turns), 1.0);
    if (!screw && !wraps && srev.turns < 0.0) axis = -axis;
    for (const Nurbs& profile : profiles) {
        if (screw) {
            if (!screwForm(profile, axis, srev, tolerance, form)) return form;
            continue;
        }
        std::optional<NurbsSurface> surface = revolveNurbs(profile, Point3(0.0), axis, kTwoPi * turns);
        if (!surface) {
            form.none = "its profile " + labelOf(profileObject) + " cannot be revolved";
            return form;
        }
        form.surfaces.push_back(std::move(*surface));
    }
    if (swept && srev.caps && !wraps && closes) form.omitted = "the planar caps of its ends";
    return form;
}

}  // namespace

ExactForm exactFormOf(const SwpModel& model, std::size_t index, const BuildOptions& options, double tolerance) {
    const SwpObject& o = model.objects[index];
    ExactForm form;
    if (!o.anonymous()) form.name = o.name;
    if (isCurve(o.kind)) {
        form.curves.push_back(exactCurveOf(o));
        return form;
    }
    if (isFigure(o.kind)) {
        for (const FigurePath& path : o.figure.paths) form.curves.push_back(nurbsOfChain(path.chain));
        if (form.curves.empty()) form.none = "its paths have not been read";
        return form;
    }
    switch (familyOf(o.kind)) {
        case KindFamily::Revolution:
            return revolutionForm(model, o, options, tolerance, std::move(form));
        case KindFamily::Cylinder: {
            if (!(tolerance > 0.0)) {
                form.none =
                    "a sweep (gcyl) has no exact NURBS form (its profile follows moving frames), and no "
                    "tolerance to approximate it within was given";
                return form;
            }
            if (isFigure(model.objects[o.profile.object].kind) || isFigure(model.objects[o.sweep.object].kind)) {
                form.none = "a sweep of a figure's paths (text, svg) has no NURBS form yet";
                return form;
            }
            if (!sweepForm(model, o, options, tolerance, form)) return form;
            const SwpObject& path = model.objects[o.sweep.object];
            if (options.convention == Convention::Swept && o.caps && curveCloses(model.objects[o.profile.object]) &&
                !curveCloses(path))
                form.omitted = "the planar caps of its ends";
            return form;
        }
        case KindFamily::PatchSet:
        case KindFamily::PatchFile:
            for (const BezierPatch& patch : patchesOfObject(o)) form.surfaces.push_back(toNurbsSurface(patch));
            if (form.surfaces.empty()) form.none = "its patches have not been read";
            return form;
        case KindFamily::SplineSurface:
            form.surfaces.push_back(surfaceOfObject(o));
            return form;
        case KindFamily::Extruded:
            // Each contour's ruled wall, exact: the curve and its copy at
            // the depth, a line between them.
            for (const NameRef& ref : o.sections) {
                const SwpObject& section = model.objects[ref.object];
                std::vector<Nurbs> contours;
                if (!isFigure(section.kind))
                    contours.push_back(exactCurveOf(section));
                else
                    for (const FigurePath& path : section.figure.paths)
                        if (path.closed) contours.push_back(nurbsOfChain(path.chain));
                for (Nurbs& contour : contours) {
                    for (Point3& p : contour.points) p.z += o.base;
                    std::vector<Point3> top = contour.points;
                    for (Point3& p : top) p.z += o.depth - o.bevel;
                    form.surfaces.push_back(ruledBetween(contour, contour.points, top));
                }
            }
            if (o.bevel > 0.0)  // an offset curve is not rational: the band has no NURBS form
                form.omitted =
                    o.caps ? "the bevel round its top and the planar caps of its ends" : "the bevel round its top";
            else if (o.caps)
                form.omitted = "the planar caps of its ends";
            return form;
        case KindFamily::Lofted: {
            std::optional<Loft> lofted = loftOfObject(model, o);
            if (!lofted) {
                form.none = "its sections could not be lofted";
                return form;
            }
            form.surfaces.push_back(std::move(lofted->surface));
            const bool flatEnds = curveCloses(model.objects[o.sections.front().object]) ||
                                  curveCloses(model.objects[o.sections.back().object]);
            if (o.caps && !o.closed && options.convention == Convention::Swept && flatEnds)
                form.omitted = "the planar caps of its closed flat end sections";
            return form;
        }
        default:
            break;
    }
    form.none = "it is not a surface swept knows the exact form of";
    return form;
}

void orientForExport(ExactForm& form, UpAxis drawnUp, UpAxis targetUp, double scale) noexcept {
    const auto place = [&](Point3& p) { p = turnForExport(p, drawnUp, targetUp) * scale; };
    for (Nurbs& c : form.curves)
        for (Point3& p : c.points) place(p);
    for (NurbsSurface& s : form.surfaces)
        for (Point3& p : s.points) place(p);
}

namespace {

/// The diagonal of the box around every control point of the forms.
double sizeOf(const std::vector<ExactForm>& forms) {
    Point3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    const auto add = [&](const std::vector<Point3>& points) {
        for (const Point3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    };
    for (const ExactForm& f : forms) {
        for (const Nurbs& c : f.curves) add(c.points);
        for (const NurbsSurface& s : f.surfaces) add(s.points);
    }
    return lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
}

}  // namespace

std::vector<ExactForm> namedExactForms(const SwpModel& model, const BuildOptions& options) {
    std::vector<ExactForm> forms(model.objects.size());
    for (std::size_t i = 0; i < model.objects.size(); ++i)
        if (!model.objects[i].anonymous()) forms[i] = exactFormOf(model, i, options, 1e300);
    const double defaultTolerance = 1e-6 * sizeOf(forms);
    for (std::size_t i = 0; i < model.objects.size(); ++i)
        if (forms[i].approximated())
            forms[i] =
                exactFormOf(model, i, options, surfaceTolerance(model.objects[i], options).value_or(defaultTolerance));
    return forms;
}

}  // namespace swept
