// Sweeps (gcyl) meshed within a tolerance, guaranteed (scene/sweep_within.h):
// measured against the true surface C(s) + F(s) q(t), with F the exact
// rotation-minimizing frame taken as double reflection 8 times finer than
// the mesh's (its error falls as the fourth power of the step: 4096 times
// smaller). At 8 × 8 points of every cell of the mesh, on both of the
// cell's triangles whichever way its diagonal runs, the mesh is within the
// tolerance of the surface point of the same parameters; dense points of
// the surface are within it of the mesh (a distance independent of how
// the mesh is laid out); and the mesh's vertices are the ring points the
// measure assumes. The same measure of the sampling that the curves' own
// tolerance gives (no guarantee for the surface) is printed beside it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "patch_mesh_support.h"
#include "scene/sweep_within.h"
#include "swept/curve/arc_length.h"
#include "swept/curve/circle.h"
#include "swept/curve/natural_spline.h"
#include "swept/frame/rotation_minimizing.h"
#include "swept/mesh/check.h"
#include "swept/scene/budget.h"
#include "swept/scene/build.h"
#include "swept/scene/object_kinds.h"
#include "swept/scene/swp_parse.h"
#include "swept/surface/sweep.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr int kFiner = 8;

SwpModel parsed(const std::string& text) {
    ParseResult r = parseSwp(text, "m.swp");
    EXPECT_TRUE(r.model) << (r.errors.empty() ? "" : r.errors.front().message);
    return r.model ? *r.model : SwpModel{};
}

/// A curve object's point at a parameter (a circle's by its angle).
struct CurveOf {
    bool circle = false;
    Circle round;
    BezierChain chain;
    explicit CurveOf(const SwpObject& o) {
        circle = familyOf(o.kind) == KindFamily::Circle;
        if (circle)
            round = Circle{o.center, o.radius};
        else
            chain = chainOfObject(o);
    }
    [[nodiscard]] Point3 at(double u) const {
        if (circle) return Point3(round.center + round.radius * Point2(std::cos(u), std::sin(u)), 0.0);
        return chain.eval(u);
    }
};

/// The parameters of `kFiner` equal parts of each step between samples
/// (each step lies in one piece, so equal in u is equal in its local t).
std::vector<double> finerParams(const std::vector<CurveSample>& samples, const CurveOf& curve, bool wraps) {
    std::vector<double> u;
    for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
        double a = samples[i].u, b = samples[i + 1].u;
        if (curve.circle && wraps && b < a) b += 2.0 * M_PI;
        if (!curve.circle) {
            // The sample at a piece's end is its next piece's start.
            const ChainParam p = locate(curve.chain, a);
            b = std::min(b, curve.chain.breaks[p.piece + 1]);
        }
        for (int k = 0; k < kFiner; ++k) u.push_back(a + (b - a) * k / kFiner);
    }
    u.push_back(samples.back().u);
    return u;
}

/// The true sweep at the finer parameters: its curve's samples (position,
/// tangent) and the exact frames there (double reflection from the same
/// start, spread on a loop as the mesh's are).
std::vector<Frame> exactFrames(const CurveOf& curve, const std::vector<double>& u, const std::optional<Vec3>& up) {
    std::vector<CurveSample> fine;
    for (double x : u) {
        CurveSample s;
        s.u = x;
        if (curve.circle) {
            s.position = curve.at(x);
            s.d1 = curve.round.radius * Vec3(-std::sin(x), std::cos(x), 0.0);
            s.d2 = -curve.round.radius * Vec3(std::cos(x), std::sin(x), 0.0);
        } else {
            const ChainParam p = locate(curve.chain, x);
            const Jet3 j = pieceJet(curve.chain, p.piece, p.t);
            s.position = j.position;
            s.d1 = j.d1;
            s.d2 = j.d2;
        }
        s.tangent = s.tangentIn = glm::normalize(s.d1);
        fine.push_back(s);
    }
    // The last sample of a loop is its first.
    if (glm::length(fine.back().position - fine.front().position) < 1e-12) fine.back().position = fine.front().position;
    RmfParams p;
    p.initialNormal = up;
    return rotationMinimizingFrames(fine, p).frames;
}

/// The scale and twist of a gcyl as its options define them, on the true
/// curve: f the share of arc length (or of the parameter), σ(f) a
/// constant, the natural spline through the scale= values or the y of a
/// graph at x = x0 + f (x1 - x0), θ the twist= times f or the twist_rate=
/// times the arc length.
struct TrueShape {
    bool shaped = false, byArc = true;
    double constant = 1.0, twist = 0.0, rate = 0.0;
    std::optional<PiecewiseCubic> spline;
    std::optional<BezierChain> graph;
    TrueShape(const SwpModel& model, const SwpObject& gcyl) {
        if (!gcyl.scaleCurve.name.empty()) graph = chainOfObject(model.objects[gcyl.scaleCurve.object]);
        shaped = shapesProfile(gcyl);
        byArc = !gcyl.alongParameter;
        if (gcyl.twistRate != 0.0)
            rate = gcyl.twistRate * M_PI / 180.0;
        else
            twist = gcyl.twist * M_PI / 180.0;
        if (gcyl.scale.size() == 1) constant = gcyl.scale[0];
        if (gcyl.scale.size() >= 2) {
            std::vector<Point3> points;
            for (std::size_t k = 0; k < gcyl.scale.size(); ++k) points.emplace_back(double(k), gcyl.scale[k], 0.0);
            spline = naturalCubicSpline(points);
        }
    }
    /// The frame at f, arc length `arc`, with the scale and twist there
    /// (its normal and binormal scaled and turned).
    [[nodiscard]] Frame frameAt(const Frame& frame, double f, double arc) const {
        Frame out = frame;
        out.normal = place(Point3(1, 0, 0), frame, f, arc) - frame.origin;
        out.binormal = place(Point3(0, 1, 0), frame, f, arc) - frame.origin;
        return out;
    }
    /// The profile point q placed in the frame at f, arc length `arc`.
    [[nodiscard]] Point3 place(const Point3& q, const Frame& frame, double f, double arc) const {
        double sigma = spline ? spline->eval(f * double(spline->pieceCount())).y : constant;
        if (graph) {
            const double x0 = graph->eval(graph->domain().lo).x, x1 = graph->eval(graph->domain().hi).x;
            double lo = graph->domain().lo, hi = graph->domain().hi;
            for (int k = 0; k < 100; ++k) {
                const double mid = 0.5 * (lo + hi);
                ((graph->eval(mid).x < x0 + f * (x1 - x0)) == (x1 > x0) ? lo : hi) = mid;
            }
            sigma = graph->eval(0.5 * (lo + hi)).y;
        }
        const double theta = rate != 0.0 ? rate * arc : twist * f;
        const Point2 p = sigma * Point2(std::cos(theta) * q.x - std::sin(theta) * q.y,
                                        std::sin(theta) * q.x + std::cos(theta) * q.y);
        return placeInFrame(Point3(p, 0.0), frame);
    }
};

/// The arc length of the curve from its start to each parameter of u.
std::vector<double> arcsAt(const CurveOf& curve, const std::vector<double>& u) {
    std::vector<double> arcs(u.size(), 0.0);
    for (std::size_t k = 1; k < u.size(); ++k) {
        double step = 0.0;
        if (curve.circle) {
            step = std::abs(curve.round.radius) * (u[k] - u[k - 1]);
        } else {
            const ArcLengthEstimate a = arcLengthEstimate(curve.chain, u[k - 1], u[k], 1e-13);
            EXPECT_TRUE(a.converged);
            step = a.length;
        }
        arcs[k] = arcs[k - 1] + step;
    }
    return arcs;
}

struct Measured {
    double worst = 0.0;         ///< mesh to surface, at the same parameters
    std::size_t triangles = 0;  ///< 2 per cell
};

/// The largest distance between the linear interpolation of the ring
/// points and the true surface over every cell, both diagonals.
Measured measure(const std::vector<CurveSample>& path, const std::vector<Frame>& frames,
                 const std::vector<CurveSample>& profile, const CurveOf& sweepCurve, const CurveOf& profileCurve,
                 const std::optional<Vec3>& up, bool pathWraps, bool profileWraps, const SwpModel& model,
                 const SwpObject& gcyl) {
    const std::vector<double> u = finerParams(path, sweepCurve, pathWraps);
    const std::vector<Frame> exact = exactFrames(sweepCurve, u, up);
    const std::vector<double> arcs = arcsAt(sweepCurve, u);
    const TrueShape shape(model, gcyl);
    const std::vector<double> t = finerParams(profile, profileCurve, profileWraps);
    std::vector<Point3> q;
    for (double x : t) q.push_back(profileCurve.at(x));
    // The rings as the mesh places them: shapeAlong on its own samples.
    const SweepShaping shaping = shape.shaped ? shapeAlong(model, gcyl, path) : SweepShaping{};
    Measured m;
    const auto ring = [&](std::size_t i, std::size_t j) {
        const Point2 p(profile[j].position.x, profile[j].position.y);
        return placeInFrame(Point3(shape.shaped ? shapePoint(p, shaping.shape[i]) : p, 0.0), frames[i]);
    };
    std::vector<Frame> shaped;  // the exact frames with the scale and twist there
    for (std::size_t i = 0; i < u.size(); ++i) {
        const double f = shape.byArc ? arcs[i] / arcs.back() : (u[i] - u.front()) / (u.back() - u.front());
        shaped.push_back(shape.frameAt(exact[i], f, arcs[i]));
    }
    const auto surface = [&](std::size_t i, std::size_t j) {
        return placeInFrame(Point3(q[j].x, q[j].y, 0.0), shaped[i]);
    };
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        for (std::size_t j = 0; j + 1 < profile.size(); ++j) {
            m.triangles += 2;
            const Point3 v00 = ring(i, j), v10 = ring(i + 1, j), v01 = ring(i, j + 1), v11 = ring(i + 1, j + 1);
            for (int a = 0; a <= kFiner; ++a)
                for (int b = 0; b <= kFiner; ++b) {
                    const double f = double(a) / kFiner, g = double(b) / kFiner;
                    const Point3 s = surface(i * kFiner + a, j * kFiner + b);
                    const Point3 first =
                        f >= g ? v00 + f * (v10 - v00) + g * (v11 - v10) : v00 + g * (v01 - v00) + f * (v11 - v01);
                    const Point3 second = f + g <= 1.0 ? v00 + f * (v10 - v00) + g * (v01 - v00)
                                                       : v11 + (1.0 - f) * (v01 - v11) + (1.0 - g) * (v10 - v11);
                    m.worst = std::max({m.worst, glm::length(first - s), glm::length(second - s)});
                }
        }
    return m;
}

struct Case {
    std::string name, text;
    double size;
};

void expectWithin(const Case& c, double share) {
    const double tolerance = share * c.size;
    const SwpModel model = parsed(c.text + " tolerance=" + scientific(tolerance) + "\n");
    const std::size_t index = model.objects.size() - 1;
    const SwpObject& gcyl = model.objects[index];
    ASSERT_TRUE(sweepHasGuarantee(model, index, BuildOptions{}));
    const std::optional<SweepWithin> within = sampleSweepWithin(model, index, BuildOptions{}, 1u << 24);
    ASSERT_TRUE(within.has_value()) << c.name;
    ASSERT_EQ(within->regions.size(), 1u);
    ASSERT_EQ(within->sweeps.size(), 1u);
    EXPECT_LE(within->bound, tolerance);
    const SwpObject& sweep = model.objects[gcyl.sweep.object];
    const SwpObject& profile = model.objects[gcyl.profile.object];
    const CurveOf sweepCurve(sweep), profileCurve(profile);
    const std::optional<Vec3> up = gcyl.up ? gcyl.up : sweep.up;
    const SampledCurve& path = within->sweeps.front();
    const std::vector<CurveSample>& outline = within->regions.front().outline;
    const bool pathWraps = sweepCurve.circle, profileWraps = profileCurve.circle;

    // The mesh is made of these ring points.
    const SurfaceMesh<double> mesh = buildSurface<double>(model, index, BuildOptions{});
    std::set<std::array<double, 3>> vertices;
    for (const auto& p : mesh.mesh.positions) vertices.insert({p.x, p.y, p.z});
    const SweepShaping shaping = shapesProfile(gcyl) ? shapeAlong(model, gcyl, path.samples) : SweepShaping{};
    for (std::size_t i = 0; i < path.samples.size(); ++i)
        for (std::size_t j = 0; j < outline.size(); ++j) {
            const Point2 p(outline[j].position.x, outline[j].position.y);
            const Point3 v =
                placeInFrame(Point3(shapesProfile(gcyl) ? shapePoint(p, shaping.shape[i]) : p, 0.0), path.frames[i]);
            ASSERT_TRUE(vertices.count({v.x, v.y, v.z})) << c.name << " ring " << i << " point " << j;
        }
    EXPECT_TRUE(checkMesh(mesh.mesh).watertight() || !mesh.closed);
    // The memory estimate counts the samples the mesh takes.
    const SurfaceMemory memory = surfaceMemory(model, index, BuildOptions{});
    EXPECT_GE(memory.vertices, mesh.mesh.positions.size()) << c.name;
    EXPECT_GE(memory.corners, mesh.mesh.indices.size()) << c.name;
    EXPECT_LE(memory.vertices, 2 * mesh.mesh.positions.size() + 64) << c.name;

    const Measured m =
        measure(path.samples, path.frames, outline, sweepCurve, profileCurve, up, pathWraps, profileWraps, model, gcyl);
    EXPECT_LE(m.worst, tolerance) << c.name << " at " << share;

    // Dense points of the surface to the mesh.
    const TriangleGrid grid(mesh.mesh, 4.0 * tolerance);
    const std::vector<double> u = finerParams(path.samples, sweepCurve, pathWraps);
    const std::vector<Frame> exact = exactFrames(sweepCurve, u, up);
    const std::vector<double> arcs = arcsAt(sweepCurve, u);
    const TrueShape shape(model, gcyl);
    const std::vector<double> t = finerParams(outline, profileCurve, profileWraps);
    double surfaceToMesh = 0.0;
    Rng rng(5);
    for (int k = 0; k < 4000; ++k) {
        const std::size_t i = std::size_t(rng.uniform(0, double(u.size()) - 1e-9));
        const std::size_t j = std::size_t(rng.uniform(0, double(t.size()) - 1e-9));
        const double f = shape.byArc ? arcs[i] / arcs.back() : (u[i] - u.front()) / (u.back() - u.front());
        surfaceToMesh =
            std::max(surfaceToMesh, grid.distance(shape.place(profileCurve.at(t[j]), exact[i], f, arcs[i])));
    }
    EXPECT_LE(surfaceToMesh, tolerance) << c.name << " at " << share;

    // The curves' own tolerance, for comparison (no guarantee).
    const BuildOptions curves = curveOptionsFor(gcyl, BuildOptions{});
    const SampledCurve old = sampleCurve(model, gcyl.sweep.object, curves, &gcyl);
    const std::vector<CurveSample> oldOutline = sampleObject(profile, curves);
    const Measured before = measure(old.samples, old.frames, oldOutline, sweepCurve, profileCurve, up, pathWraps,
                                    profileWraps, model, gcyl);
    std::printf(
        "%s at %.0e of its size: %zu triangles, within %.2f of the tolerance (bound %.2f); "
        "the curves' own tolerance: %zu triangles, %.2f of it\n",
        c.name.c_str(), share, m.triangles, m.worst / tolerance, within->bound / tolerance, before.triangles,
        before.worst / tolerance);
}

const std::vector<Case>& cases() {
    static const std::vector<Case> all = {
        {"a tube along a space curve",
         "circ ring 8 0.3\nbez3 path 4 4 [0 0 0] [2 0 1] [2 2 2] [0 2 4]\ngcyl tube ring path", 4.6},
        {"a trefoil knot (a loop)",
         "circ section 24 0.3\ncatmull3 trefoil 4 12\n"
         "[0 -1 0] [2.232 -0.134 -1] [2.598 1.5 0] [1 2 1] [-0.866 0.5 0] [-1.232 -1.866 -1]\n"
         "[0 -3 0] [1.232 -1.866 1] [0.866 0.5 0] [-1 2 -1] [-2.598 1.5 0] [-2.232 -0.134 1]\n"
         "closed=yes\ngcyl knot section trefoil",
         6.0},
        {"a wave along a circle",
         "bez2 wave 4 7 [-0.5 0] [-0.3 0.4] [-0.1 -0.4] [0 0] [0.1 0.4] [0.3 -0.4] [0.5 0]\n"
         "circ loop 8 2\ngcyl band wave loop",
         5.0},
        {"a square twisted by 270 degrees and scaled by a spline",
         "bezier2 square 1 1 5 [-0.3 -0.3] [0.3 -0.3] [0.3 0.3] [-0.3 0.3] [-0.3 -0.3]\n"
         "bez3 path 4 4 [0 0 0] [2 0 1] [2 2 2] [0 2 4]\n"
         "gcyl bar square path twist=270 scale=1,1.6,0.7,1.2",
         4.6},
        {"a tube twisted 90 degrees a unit and halved, along its parameter",
         "circ ring 8 0.3\nbez3 path 4 4 [0 0 0] [2 0 1] [2 2 2] [0 2 4]\n"
         "gcyl tube ring path twist_rate=90 scale=0.5 along=parameter",
         4.6},
        {"a tube scaled by a graph",
         "circ ring 8 0.3\nbez2 graph 4 4 [0 1] [1 2] [2 0.5] [3 1]\n"
         "bez3 path 4 4 [0 0 0] [2 0 1] [2 2 2] [0 2 4]\ngcyl tube ring path scale=graph",
         4.6},
        {"a bent B-spline tube with up=",
         "circ ring 8 0.2\nbsp3 path 4 6 [0 0 0] [1 0 0] [1 1 0.5] [0 1 1] [0 0 1.5] [1 0 2]\n"
         "gcyl tube ring path up=0,0,1",
         2.5},
    };
    return all;
}

TEST(SweepTolerance, EverySweepIsWithinItsToleranceBothWays) {
    for (const Case& c : cases())
        for (const double share : {1e-2, 1e-3}) expectWithin(c, share);
}

TEST(SweepTolerance, SweepsWithoutTheGuaranteeKeepTheCurvesOwnTolerance) {
    const std::string curves = "circ ring 8 0.3\nbez3 path 4 4 [0 0 0] [2 0 1] [2 2 2] [0 2 4]\n";
    for (const char* gcyl : {"gcyl tube ring path frames=frenet tolerance=0.01",
                             "gcyl tube ring path frames=mit tolerance=0.01", "gcyl tube ring path"}) {
        const SwpModel model = parsed(curves + gcyl + "\n");
        EXPECT_FALSE(sweepHasGuarantee(model, 2, BuildOptions{})) << gcyl;
        EXPECT_FALSE(sampleSweepWithin(model, 2, BuildOptions{}, 1u << 24).has_value()) << gcyl;
    }
    // A sweep curve with a corner has none either.
    const SwpModel corner = parsed(
        "circ ring 8 0.3\nbez3 path 4 7 [0 0 0] [1 0 0] [2 0 0] [3 0 0] [3 1 0] [3 2 1] "
        "[3 3 1]\ngcyl tube ring path tolerance=0.01\n");
    EXPECT_TRUE(sweepHasGuarantee(corner, 2, BuildOptions{}));
    EXPECT_FALSE(sampleSweepWithin(corner, 2, BuildOptions{}, 1u << 24).has_value());
    // Nor one that stops (here everywhere): it is not taken for one too fine to sample.
    const SwpModel still =
        parsed("circ ring 8 0.3\nbez3 path 4 4 [1 1 1] [1 1 1] [1 1 1] [1 1 1]\ngcyl tube ring path tolerance=0.01\n");
    bool tooFine = true;
    EXPECT_FALSE(sampleSweepWithin(still, 2, BuildOptions{}, 1u << 24, &tooFine).has_value());
    EXPECT_FALSE(tooFine);
}

TEST(SweepTolerance, ASweepTooFineForTheMemoryLimitSaysSo) {
    const SwpModel model =
        parsed("circ ring 8 0.3\nbez3 path 4 4 [0 0 0] [2 0 1] [2 2 2] [0 2 4]\ngcyl tube ring path tolerance=1e-9\n");
    bool tooFine = false;
    EXPECT_FALSE(sampleSweepWithin(model, 2, BuildOptions{}, 160000, &tooFine).has_value());
    EXPECT_TRUE(tooFine);
}

}  // namespace
}  // namespace swept::test
