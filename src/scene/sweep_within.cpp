#include "sweep_within.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "swept/curve/arc_length.h"
#include "swept/curve/circle.h"
#include "swept/curve/derivative_bounds.h"
#include "swept/curve/natural_spline.h"
#include "swept/frame/rmf_error.h"
#include "swept/math/constants.h"
#include "swept/sampling/chain_sampling.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/scene/object_kinds.h"

namespace swept {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Rounds of refinement of the sweep curve at most (each halves a step
/// whose speed bound fails, or every step where the frames stray).
constexpr int kMostRounds = 24;

/// A curve as the guarantee samples it: a circle by equal angles, anything
/// else as its chain by local parameters (sampleChainAt).
struct Traced {
    bool circle = false;
    Circle round;
    BezierChain chain;
};

Traced tracedOf(const SwpObject& o) {
    Traced t;
    if (familyOf(o.kind) == KindFamily::Circle) {
        t.circle = true;
        t.round = Circle{o.center, o.radius};
    } else {
        t.chain = chainOfObject(o);
    }
    return t;
}

/// The bounds of one step of a circle by its angle: |C| <= |centre| + r,
/// every derivative r.
DerivativeBounds circleBounds(const Circle& c) noexcept {
    DerivativeBounds b;
    const double r = std::abs(c.radius);
    b.at = {glm::length(c.center) + r, r, r, r};
    b.leastSpeed = r;
    return b;
}

/// Local parameters per piece (as flattenParams gives them), each step cut
/// into equal parts until its chord is within `share` by the parameter,
/// h² max|C''| / 8 <= share; the steps' bounds are kept in `bounds`.
/// nullopt where that would take more than `most` samples (or flattening
/// alone would, as flattenedSegmentBound estimates it).
std::optional<std::vector<std::vector<double>>> paramsWithin(const BezierChain& chain, std::uint32_t steps,
                                                             double share, std::uint64_t most,
                                                             std::vector<DerivativeBounds>* bounds) {
    if (flattenedSegmentBound(chain, steps, share) > most) return std::nullopt;
    std::vector<std::vector<double>> params = flattenParams(chain, steps, share), out(params.size());
    double total = 1.0;
    for (std::size_t k = 0; k < params.size(); ++k) {
        std::vector<double> ends = params[k];
        ends.push_back(1.0);
        for (std::size_t i = 0; i + 1 < ends.size(); ++i) {
            const double a = ends[i], b = ends[i + 1], h = b - a;
            const DerivativeBounds d = pieceDerivativeBounds(chain.pieces[k], a, b);
            const double parts = d.at[2] > 0.0 ? std::ceil(h * std::sqrt(d.at[2] / (8.0 * share))) : 1.0;
            total += std::max(parts, 1.0);
            if (!(total <= double(most))) return std::nullopt;
            const std::size_t count = parts > 1.0 ? static_cast<std::size_t>(parts) : 1;
            for (std::size_t j = 0; j < count; ++j) {
                out[k].push_back(a + h * double(j) / double(count));
                if (bounds) bounds->push_back(d);
            }
        }
    }
    return out;
}

std::uint64_t paramCount(const std::vector<std::vector<double>>& params) {
    std::uint64_t n = 1;
    for (const std::vector<double>& p : params) n += p.size();
    return n;
}

/// What the sweep's bound needs of the profile: its reach max|q| and the
/// largest b · max|q'| of a step.
struct ProfileReach {
    double reach = 0.0;
    double step = 0.0;
};

/// A profile curve sampled within `share` by the parameter.
std::optional<std::vector<CurveSample>> profileWithin(const Traced& curve, std::uint32_t steps, double share,
                                                      ProfileReach& reach, std::uint64_t most, bool& tooFine) {
    if (curve.circle) {
        const double r = std::abs(curve.round.radius);
        const double n = std::max<double>(steps, r > 0.0 ? std::ceil(kTwoPi * std::sqrt(r / (8.0 * share))) : 1.0);
        if (!(n <= double(most))) {
            tooFine = true;
            return std::nullopt;
        }
        const DerivativeBounds b = circleBounds(curve.round);
        reach.reach = std::max(reach.reach, b.at[0]);
        reach.step = std::max(reach.step, kTwoPi / n * b.at[1]);
        return sampleCircle(curve.round, static_cast<std::uint32_t>(n));
    }
    std::vector<DerivativeBounds> bounds;
    const std::optional<std::vector<std::vector<double>>> within =
        paramsWithin(curve.chain, steps, share, most, &bounds);
    if (!within) {
        tooFine = true;
        return std::nullopt;
    }
    const std::vector<std::vector<double>>& params = *within;
    std::size_t step = 0;
    for (const std::vector<double>& piece : params)
        for (std::size_t i = 0; i < piece.size(); ++i, ++step) {
            const double h = (i + 1 < piece.size() ? piece[i + 1] : 1.0) - piece[i];
            reach.reach = std::max(reach.reach, bounds[step].at[0]);
            reach.step = std::max(reach.step, h * bounds[step].at[1]);
        }
    return sampleChainAt(curve.chain, params);
}

/// Whether every control point of the chain lies in one plane (within
/// 1e-12 of its extent): its tangents then keep to one great circle.
bool planar(const BezierChain& chain) {
    std::vector<Point3> points;
    for (const BezierPiece& p : chain.pieces) points.insert(points.end(), p.cp.begin(), p.cp.end());
    if (points.size() < 3) return true;
    Point3 centre(0.0);
    for (const Point3& p : points) centre += p;
    centre /= double(points.size());
    double extent = 0.0;
    Vec3 normal(0.0);
    for (std::size_t i = 0; i < points.size(); ++i) {
        extent = std::max(extent, glm::length(points[i] - centre));
        normal += glm::cross(points[i] - centre, points[(i + 1) % points.size()] - centre);
    }
    // Where the points are collinear any plane through them serves; else
    // the best plane's normal: the largest of the pairs' cross products.
    if (!(glm::length(normal) > 1e-24 * extent * extent)) {
        Vec3 best(0.0);
        for (std::size_t i = 0; i < points.size(); ++i)
            for (std::size_t j = i + 1; j < points.size(); ++j) {
                const Vec3 c = glm::cross(points[i] - centre, points[j] - centre);
                if (glm::length(c) > glm::length(best)) best = c;
            }
        if (!(glm::length(best) > 1e-24 * extent * extent)) return true;
        normal = best;
    }
    normal = glm::normalize(normal);
    for (const Point3& p : points)
        if (std::abs(glm::dot(p - centre, normal)) > 1e-12 * extent) return false;
    return true;
}

/// The sweep curve's samples, by local parameters per piece or by a
/// circle's equal steps, with the frames the mesh takes and the bound.
struct PathTry {
    std::vector<CurveSample> samples;
    std::vector<DerivativeBounds> bounds;  ///< per step
    std::vector<double> lengths;           ///< per step, in the bounds' parameter
};

PathTry pathSamples(const Traced& curve, const std::vector<std::vector<double>>& params, std::uint64_t circleSteps) {
    PathTry t;
    if (curve.circle) {
        t.samples = sampleCircle(curve.round, static_cast<std::uint32_t>(circleSteps));
        t.bounds.assign(circleSteps, circleBounds(curve.round));
        t.lengths.assign(circleSteps, kTwoPi / double(circleSteps));
        return t;
    }
    t.samples = sampleChainAt(curve.chain, params);
    for (std::size_t k = 0; k < params.size(); ++k)
        for (std::size_t i = 0; i < params[k].size(); ++i) {
            const double a = params[k][i], b = i + 1 < params[k].size() ? params[k][i + 1] : 1.0;
            t.bounds.push_back(pieceDerivativeBounds(curve.chain.pieces[k], a, b));
            t.lengths.push_back(b - a);
        }
    return t;
}

/// How a gcyl scales and twists its profile along the sweep (shapeAlong),
/// as its bound needs it: f the fraction of the sweep (by arc length, or
/// by parameter with `alongParameter`), the profile scaled by σ(f) and
/// turned by θ = twist f or θ = rate · (arc length).
struct Shaping {
    bool byArc = true;
    double scale = 1.0;   ///< >= |σ| over [0, 1]
    double scale1 = 0.0;  ///< >= |dσ/df|
    double scale2 = 0.0;  ///< >= |d²σ/df²|
    double twist = 0.0;   ///< radians over the whole sweep
    double rate = 0.0;    ///< radians per unit of arc length
};

/// Stretches of each piece of a graph's chain that its bound looks at.
constexpr int kGraphStretches = 16;

/// Bounds of y(x) and its first two derivatives by x over a chain whose x
/// runs one way: per stretch, |dy/dx| <= |y'| / |x'| and |d²y/dx²| <=
/// (|y''| |x'| + |y'| |x''|) / |x'|³, with the least |x'| from its
/// bound (x' = 0 anywhere leaves it without one: nullopt).
std::optional<std::array<double, 3>> graphBounds(const BezierChain& graph) {
    std::array<double, 3> out{};
    for (const BezierPiece& piece : graph.pieces) {
        BezierPiece xs = piece, ys = piece;
        for (Point3& c : xs.cp) c = Point3(c.x, 0.0, 0.0);
        for (Point3& c : ys.cp) c = Point3(0.0, c.y, 0.0);
        for (int k = 0; k < kGraphStretches; ++k) {
            const double a = double(k) / kGraphStretches, b = double(k + 1) / kGraphStretches;
            const DerivativeBounds x = pieceDerivativeBounds(xs, a, b), y = pieceDerivativeBounds(ys, a, b);
            const double slowest = x.leastSpeed;
            if (!(slowest > 0.0)) return std::nullopt;
            out[0] = std::max(out[0], y.at[0]);
            out[1] = std::max(out[1], y.at[1] / slowest);
            out[2] = std::max(out[2], (y.at[2] * x.at[1] + y.at[1] * x.at[2]) / (slowest * slowest * slowest));
        }
    }
    return out;
}

/// The shaping of a gcyl; nullopt for a scale that follows a graph whose
/// slope has no bound (its x stops somewhere).
std::optional<Shaping> shapingOf(const SwpModel& model, const SwpObject& gcyl) {
    Shaping out;
    out.byArc = !gcyl.alongParameter;
    out.twist = std::abs(gcyl.twistRate != 0.0 ? 0.0 : gcyl.twist) * kDegree;
    out.rate = std::abs(gcyl.twistRate) * kDegree;
    if (!gcyl.scaleCurve.name.empty()) {
        // σ(f) = y at x = x0 + f (x1 - x0) (the law of shapeAlong).
        const BezierChain graph = chainOfObject(model.objects[gcyl.scaleCurve.object]);
        const std::optional<std::array<double, 3>> b = graphBounds(graph);
        if (!b) return std::nullopt;
        const double width = std::abs(graph.eval(graph.domain().hi).x - graph.eval(graph.domain().lo).x);
        out.scale = (*b)[0];
        out.scale1 = (*b)[1] * width;
        out.scale2 = (*b)[2] * width * width;
    } else if (gcyl.scale.size() == 1) {
        out.scale = std::abs(gcyl.scale[0]);
    } else if (gcyl.scale.size() >= 2) {
        // The natural spline through (k, v_k), f = k / n: its y alone, bounded
        // piece by piece, with dσ/df = n dy/dx.
        std::vector<Point3> points;
        for (std::size_t k = 0; k < gcyl.scale.size(); ++k) points.push_back({double(k), gcyl.scale[k], 0.0});
        const std::optional<PiecewiseCubic> spline = naturalCubicSpline(points);
        if (!spline) return std::nullopt;
        const BezierChain chain = chainOf(*spline);
        const double n = double(spline->pieceCount());
        out.scale = 0.0;
        for (BezierPiece piece : chain.pieces) {
            for (Point3& c : piece.cp) c = Point3(0.0, c.y, 0.0);
            const DerivativeBounds d = pieceDerivativeBounds(piece, 0.0, 1.0);
            out.scale = std::max(out.scale, d.at[0]);
            out.scale1 = std::max(out.scale1, n * d.at[1]);
            out.scale2 = std::max(out.scale2, n * n * d.at[2]);
        }
    }
    return out;
}

/// The sweep curve sampled so that, with the profile's share and reach,
/// every cell of the mesh is within `tolerance`: nullopt where it has a
/// corner or a point where it stops, or needs more than `most` samples.
/// What the profile leaves is the sweep's: its frames (and where the
/// profile is shaped by arc length, the polyline's length against the
/// curve's) may take a third of it (else every step is halved), each
/// step's interpolation the rest less its own rings' error.
std::optional<SampledCurve> sweepWithin(const Traced& curve, std::uint32_t steps, const std::optional<Vec3>& up,
                                        double tolerance, double profileShare, const ProfileReach& profile,
                                        const Shaping& shaping, std::uint64_t most, bool& tooFine, double& bound) {
    const double rest = tolerance - profileShare, framing = rest / 3.0;
    const double Q0 = profile.reach, S1 = profile.step, sigma = shaping.scale;
    const bool flat = curve.circle || planar(curve.chain);
    const bool arcShaped = (shaping.byArc && (shaping.scale1 > 0.0 || shaping.twist > 0.0)) || shaping.rate > 0.0;
    std::vector<std::vector<double>> params;
    std::uint64_t circleSteps = 0;
    if (curve.circle) {
        circleSteps = std::max<std::uint64_t>(circleStepsWithin(curve.round.radius, rest / 2.0, steps), 3);
    } else {
        if (flattenedSegmentBound(curve.chain, steps, rest / 2.0) > most) {
            tooFine = true;
            return std::nullopt;
        }
        params = flattenParams(curve.chain, steps, rest / 2.0);
    }
    for (int round = 0; round < kMostRounds; ++round) {
        if ((curve.circle ? circleSteps + 1 : paramCount(params)) > most) {
            tooFine = true;
            return std::nullopt;
        }
        PathTry t = pathSamples(curve, params, circleSteps);
        const std::size_t n = t.samples.size();
        if (n < 2) return std::nullopt;
        for (const CurveSample& s : t.samples)
            if (glm::dot(s.tangentIn, s.tangent) < 1.0 - 1e-12) return std::nullopt;  // a corner
        // Steps where the speed may vanish are halved, down to 1e-4 of a
        // piece: a curve that stops there (a cusp, or a point) has no bound.
        std::vector<bool> halve(n - 1, false);
        bool any = false;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            if (t.bounds[i].leastSpeed > 0.0) continue;
            if (!(t.lengths[i] > (curve.circle ? kTwoPi : 1.0) * 1e-4)) return std::nullopt;
            halve[i] = any = true;
        }
        std::vector<StepBounds> stepBounds(n - 1);
        for (std::size_t i = 0; i + 1 < n && !any; ++i) {
            const DerivativeBounds& b = t.bounds[i];
            const double v = b.leastSpeed;
            stepBounds[i] = {t.lengths[i], b.at[2] / v, b.at[3] / v + 3.0 * b.at[2] * b.at[2] / (v * v), b.at[1]};
        }
        RmfParams rp;
        rp.initialNormal = up;
        RmfFrames frames = rotationMinimizingFrames(t.samples, rp);
        // A loop spreads its holonomy by arc length, and a shaping by arc
        // length follows it: each step's, known within 1e-12 of itself.
        for (std::size_t i = 0; i + 1 < n && !any && (frames.closed || arcShaped); ++i) {
            const double reach = t.lengths[i] * t.bounds[i].at[1];
            if (curve.circle) {
                stepBounds[i].arc = std::abs(curve.round.radius) * t.lengths[i];
                stepBounds[i].arcError = 1e-14 * stepBounds[i].arc;
                continue;
            }
            const ArcLengthEstimate a =
                arcLengthEstimate(curve.chain, t.samples[i].u, t.samples[i + 1].u, 1e-12 * reach);
            if (!a.converged) return std::nullopt;
            stepBounds[i].arc = a.length;
            stepBounds[i].arcError = 1e-12 * reach;
        }
        RmfError error;
        if (!any) {
            const auto tangentAt = [&](std::size_t i, double f) {
                if (curve.circle) {
                    const double a = t.samples[i].u + f * t.lengths[i];
                    return Vec3(-std::sin(a), std::cos(a), 0.0) * (curve.round.radius < 0.0 ? -1.0 : 1.0);
                }
                const ChainParam at = locate(curve.chain, t.samples[i].u);
                const double local = at.t + f * t.lengths[i];
                const Vec3 d = pieceJet(curve.chain, at.piece, local).d1;
                return d / glm::length(d);
            };
            const double fanBudget = Q0 * sigma > 0.0 ? framing / (2.0 * Q0 * sigma) : kInfinity;
            error = rmfErrorBound(t.samples, frames, stepBounds, tangentAt, fanBudget, flat);
        } else {
            error.angle.assign(n, 0.0);
        }
        // Where the mesh places each ring's profile against the true
        // surface: the frames' error, and a shaping by arc length read
        // from the polyline's (λ̂ its share of length, λ the curve's).
        std::vector<double> ringError(n, 0.0), along(n, 0.0), arcs(n, 0.0);
        double arcError = 0.0;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            along[i + 1] = along[i] + glm::length(t.samples[i + 1].position - t.samples[i].position);
            arcs[i + 1] = arcs[i] + std::max(stepBounds[i].arc, 0.0);  // used only where every arc is known
            arcError += stepBounds[i].arcError;
        }
        const double C = along.back(), L = arcs.back();
        if (arcShaped && !any && !(L > arcError && C > 0.0)) return std::nullopt;
        for (std::size_t k = 0; k < n; ++k) {
            double shape = 0.0;
            if (arcShaped && !any) {
                const double apart = std::abs(along[k] / C - arcs[k] / L) + 2.0 * arcError / (L - arcError);
                const double longer = std::abs(along[k] - arcs[k]) + arcError;
                shape = (shaping.byArc ? (shaping.scale1 + sigma * shaping.twist) * apart : 0.0) +
                        sigma * shaping.rate * longer;
            }
            ringError[k] = (error.angle[k] * sigma + shape) * Q0;
        }
        // Rings that stray too far halve every step; else each step's
        // interpolation bound, cut into as many parts as meet it.
        const double ringWorst = *std::max_element(ringError.begin(), ringError.end());
        if (!any && ringWorst > framing) {
            std::fill(halve.begin(), halve.end(), true);
            any = true;
        }
        const double span = t.samples.back().u - t.samples.front().u;
        bool cut = any;
        double worst = 0.0;
        std::vector<std::size_t> parts(n - 1, 1);
        for (std::size_t i = 0; i + 1 < n && !any; ++i) {
            const DerivativeBounds& b = t.bounds[i];
            const StepBounds& s = stepBounds[i];
            // The loop's spread turns the frame at α v / L, its rate α v' / L.
            const double w1 =
                frames.closed && error.chordLength > 0.0 ? error.spread * b.at[1] / error.chordLength : 0.0;
            const double w2 =
                frames.closed && error.chordLength > 0.0 ? error.spread * b.at[2] / error.chordLength : 0.0;
            // f' and f'' by the step's parameter: v / L and v' / L by arc
            // length (L at least the polyline's C), du/dt / span by parameter.
            double f1 = 0.0, f2 = 0.0;
            if (shaping.byArc && C > 0.0) {
                f1 = b.at[1] / C;
                f2 = b.at[2] / C;
            } else if (span > 0.0) {
                double width = 1.0;  // a circle's u is its angle, the steps' own parameter
                if (!curve.circle) {
                    const std::size_t piece = locate(curve.chain, t.samples[i].u).piece;
                    width = curve.chain.breaks[piece + 1] - curve.chain.breaks[piece];
                }
                f1 = width / span;
            }
            const double theta1 = shaping.twist * f1 + shaping.rate * b.at[1];
            const double theta2 = shaping.twist * f2 + shaping.rate * b.at[2];
            // |Σ'| and |Σ''| of Σ = σ(f) R(θ), by the step's parameter.
            const double G1 = shaping.scale1 * f1 + sigma * theta1;
            const double G2 = shaping.scale2 * f1 * f1 + shaping.scale1 * f2 + 2.0 * shaping.scale1 * f1 * theta1 +
                              sigma * (theta2 + theta1 * theta1);
            const double turn = s.turn + w1;
            const double Mss = b.at[2] + ((s.bend + turn * turn + w2) * sigma + 2.0 * turn * G1 + G2) * Q0;
            const double A = Mss / 8.0, B = (turn * sigma + G1) * S1 / 4.0;
            const double h = s.length;
            const double e = A * h * h + B * h;
            if (!std::isfinite(e)) return std::nullopt;
            const double ring = std::max(ringError[i], ringError[i + 1]);
            const double interpolation = rest - ring;
            if (e > interpolation) {
                // The largest step within: A h² + B h = interpolation.
                const double within = 2.0 * interpolation / (B + std::sqrt(B * B + 4.0 * A * interpolation));
                parts[i] = static_cast<std::size_t>(std::min(std::ceil(h / within), 1e18));
                cut = true;
            }
            worst = std::max(worst, e + ring);
        }
        if (!cut) {
            bound = worst + profileShare;
            SampledCurve out;
            out.samples = std::move(t.samples);
            out.frames = std::move(frames.frames);
            out.mode = FrameMode::Rmf;
            return out;
        }
        // Refine: each step into its parts (or halves).
        double refined = 1.0;
        for (std::size_t i = 0; i + 1 < n; ++i)
            refined += halve[i] ? std::max<double>(2.0, double(parts[i])) : double(parts[i]);
        if (!(refined <= double(most))) {
            tooFine = true;
            return std::nullopt;
        }
        if (curve.circle) {
            std::size_t finest = 1;
            for (std::size_t i = 0; i + 1 < n; ++i) finest = std::max(finest, halve[i] ? std::size_t(2) : parts[i]);
            circleSteps *= finest;
            continue;
        }
        std::size_t step = 0;
        for (std::vector<double>& piece : params) {
            std::vector<double> next;
            for (std::size_t i = 0; i < piece.size(); ++i, ++step) {
                const double a = piece[i], b = i + 1 < piece.size() ? piece[i + 1] : 1.0;
                const std::size_t count = halve[step] ? std::max<std::size_t>(2, parts[step]) : parts[step];
                for (std::size_t j = 0; j < count; ++j) next.push_back(a + (b - a) * double(j) / double(count));
            }
            piece = std::move(next);
        }
    }
    return std::nullopt;
}

}  // namespace

std::uint64_t sweepSamplesAtMost(const BuildOptions& options) noexcept {
    return std::max<std::uint64_t>(options.maxMemoryBytes / 64, 1024);
}

bool sweepHasGuarantee(const SwpModel& model, std::size_t index, const BuildOptions& options) {
    const SwpObject& s = model.objects[index];
    return familyOf(s.kind) == KindFamily::Cylinder && options.convention == Convention::Swept &&
           surfaceTolerance(s, options).has_value() && shapingOf(model, s).has_value() &&
           frameModeFor(model, s.sweep.object, &s, options) == FrameMode::Rmf;
}

std::optional<SweepWithin> sampleSweepWithin(const SwpModel& model, std::size_t index, const BuildOptions& options,
                                             std::uint64_t mostSamples, bool* tooFine) {
    bool fine = false;
    if (tooFine) *tooFine = false;
    if (!sweepHasGuarantee(model, index, options)) return std::nullopt;
    const SwpObject& s = model.objects[index];
    const double tolerance = *surfaceTolerance(s, options);
    if (!(tolerance > 0.0) || !std::isfinite(tolerance)) return std::nullopt;
    // The profile's share: as the triangles are the profile's points times
    // the rings, and each grows as one over the root of its share, about
    // half of the tolerance each way makes the fewest.
    // A curve's samples, with their bounds and frames, take some 300 bytes
    // each while they are chosen: at most a sixteenth of the vertices.
    const std::uint64_t perCurve = std::max<std::uint64_t>(mostSamples / 16, 64);
    const double share = 0.45 * tolerance;
    const Shaping shaping = *shapingOf(model, s);
    // The profile is scaled by up to σ: its own share is that much finer.
    const double profileShare = shaping.scale > 0.0 ? share / shaping.scale : share;
    SweepWithin out;
    ProfileReach reach;
    const auto fail = [&]() -> std::optional<SweepWithin> {
        if (tooFine) *tooFine = fine;
        return std::nullopt;
    };
    // The profile and its holes, or a figure's paths.
    const SwpObject& profile = model.objects[s.profile.object];
    std::vector<std::vector<CurveSample>> holes;
    for (const NameRef& hole : s.holes) {
        const SwpObject& h = model.objects[hole.object];
        std::optional<std::vector<CurveSample>> sampled =
            profileWithin(tracedOf(h), h.steps, profileShare, reach, perCurve, fine);
        if (!sampled) return fail();
        holes.push_back(std::move(*sampled));
    }
    if (!isFigure(profile.kind)) {
        std::optional<std::vector<CurveSample>> outline =
            profileWithin(tracedOf(profile), profile.steps, profileShare, reach, perCurve, fine);
        if (!outline) return fail();
        out.regions.push_back({std::move(*outline), std::move(holes)});
    } else {
        std::vector<SampledPath> paths;
        for (const FigurePath& path : profile.figure.paths) {
            Traced traced;
            traced.chain = path.chain;
            std::optional<std::vector<CurveSample>> sampled =
                profileWithin(traced, profile.steps, profileShare, reach, perCurve, fine);
            if (!sampled) return fail();
            paths.push_back({std::move(*sampled), path.closed});
        }
        out.regions = regionsOf(paths, profile.figure.rule, std::move(holes));
    }
    // The sweep: a curve, or each path of a figure.
    const SwpObject& sweep = model.objects[s.sweep.object];
    const std::optional<Vec3> up = s.up ? s.up : sweep.up;
    std::vector<Traced> curves;
    if (!isFigure(sweep.kind)) {
        curves.push_back(tracedOf(sweep));
    } else {
        for (const FigurePath& path : sweep.figure.paths) {
            Traced traced;
            traced.chain = path.chain;
            curves.push_back(std::move(traced));
        }
    }
    // Each ring holds every profile point: the rings are as many as the
    // vertices allowed over those.
    std::uint64_t points = 0;
    for (const ProfileRegion& region : out.regions) {
        points += region.outline.size();
        for (const std::vector<CurveSample>& hole : region.holes) points += hole.size();
    }
    const std::uint64_t rings =
        std::min(perCurve, std::max<std::uint64_t>(mostSamples / std::max<std::uint64_t>(points, 1), 2));
    for (const Traced& curve : curves) {
        double bound = 0.0;
        std::optional<SampledCurve> sampled = sweepWithin(curve, sweep.steps, isFigure(sweep.kind) ? s.up : up,
                                                          tolerance, share, reach, shaping, rings, fine, bound);
        if (!sampled) return fail();
        out.bound = std::max(out.bound, bound);
        out.sweeps.push_back(std::move(*sampled));
    }
    return out;
}

}  // namespace swept
