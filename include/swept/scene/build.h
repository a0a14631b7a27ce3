// From a parsed model to sampled curves, frames and surface meshes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swept/curve/bezier_chain.h"
#include "swept/curve/nurbs.h"
#include "swept/frame/frame.h"
#include "swept/mesh/check.h"
#include "swept/sampling/curve_sample.h"
#include "swept/scene/swp_model.h"
#include "swept/surface/bezier_patch.h"
#include "swept/surface/loft.h"
#include "swept/surface/nurbs_surface.h"
#include "swept/surface/patch_mesh.h"
#include "swept/surface/revolve.h"
#include "swept/surface/surface.h"
#include "swept/surface/sweep.h"

namespace swept {

/// Choices that apply to a whole build.
struct BuildOptions {
    Convention convention = Convention::Swept;
    /// Overrides every frames= of the model (the command line's --frames).
    std::optional<FrameMode> frames;
    /// Largest peak memory a run may need, in bytes (the command line's
    /// --max-memory; scene/budget.h).
    std::uint64_t maxMemoryBytes = std::uint64_t(2) << 30;
    /// Overrides every tolerance= of the model (the command line's
    /// --tolerance): curves are sampled within this distance.
    std::optional<double> tolerance;
};

/// A curve of the model sampled with the course's semantics, with frames.
struct SampledCurve {
    std::vector<CurveSample> samples;
    std::vector<Frame> frames;
    FrameMode mode = FrameMode::Rmf;
    std::size_t frameFallbacks = 0;  ///< samples where the mode had to fall back (see frame/)
};

/// The frame mode for a curve used on its own (sample) or as a gcyl's sweep.
[[nodiscard]] FrameMode frameModeFor(const SwpModel& model, std::size_t curve, const SwpObject* gcyl,
                                     const BuildOptions& options);

/// The curve of a curve object as a chain of Bézier pieces, exactly: the
/// course's cubics piece for piece, B-splines and NURBS by Bézier
/// decomposition (weights kept), the interpolating splines as their cubic
/// pieces, and a circ as four rational quadratic quarter circles.
[[nodiscard]] BezierChain chainOfObject(const SwpObject& curve);

/// The curve of a bspline or nurbs object on its own knots (weights 1 for a
/// bspline): clamped and uniform knots spaced one unit apart, so each
/// non-empty span has unit parameter length like a course piece, a closed
/// one as the periodic loop (periodicBSpline, the wrapped points keeping
/// their weights), a list as given with the knots that count as one made
/// one. chainOfObject cuts this curve into its pieces.
[[nodiscard]] Nurbs nurbsOfObject(const SwpObject& curve);

/// The distance tolerance a curve is sampled within, if any: the options'
/// override, else the object's tolerance=.
[[nodiscard]] std::optional<double> toleranceFor(const SwpObject& curve, const BuildOptions& options) noexcept;

/// Samples of a curve object, without frames: STEPS per piece, or, with a
/// tolerance, at least STEPS per piece and as many more as keep the polyline
/// within the tolerance (docs/swp-format.md).
[[nodiscard]] std::vector<CurveSample> sampleObject(const SwpObject& curve, const BuildOptions& options = {});

/// Samples and frames of a curve object; `gcyl` (optional) supplies its
/// own frames= and up=, which win over the curve's.
[[nodiscard]] SampledCurve sampleCurve(const SwpModel& model, std::size_t curve, const BuildOptions& options,
                                       const SwpObject* gcyl = nullptr);

/// One path of a figure (or a curve), sampled.
struct SampledPath {
    std::vector<CurveSample> samples;
    bool closed = false;  ///< it ends where it starts: its last sample is at its first's position
};

/// The paths of a figure (text, svg) sampled in the plane z = 0: STEPS per
/// piece, or, with a tolerance (the options', else the object's), at least
/// STEPS per piece and as many more as keep each polyline within it.
[[nodiscard]] std::vector<SampledPath> sampleFigure(const SwpObject& figure, const BuildOptions& options = {});

/// A curve's chain as one NURBS curve: its pieces raised to a common degree
/// p and joined with knots of multiplicity p at the breaks (the same
/// parameter, exactly the same curve).
[[nodiscard]] Nurbs nurbsOfChain(const BezierChain& chain);

/// The Bézier patches of a patch, bpt or nsurf object (an nsurf cut into
/// its patches at its knots).
[[nodiscard]] std::vector<BezierPatch> patchesOfObject(const SwpObject& surface);

/// The B-spline or NURBS surface of an nsurf: clamped knots (each span of
/// unit length), uniform ones (0, 1, 2, ...) or the list given, per direction.
[[nodiscard]] NurbsSurface surfaceOfObject(const SwpObject& nsurf);

/// The loft of a loft object through its sections (each as nurbsOfChain),
/// of its DEGREE across them, closed= for a ring; nullopt where loft()
/// refuses the sections.
[[nodiscard]] std::optional<Loft> loftOfObject(const SwpModel& model, const SwpObject& loft);

/// How a patch, nsurf, bpt or loft is meshed: STEPS + 1 samples a patch
/// side, or within its tolerance (tolerance= or --tolerance) as
/// meshPatches does it (the fewest samples the error bound allows).
[[nodiscard]] PatchMeshParams patchParamsOf(const SwpObject& surface, const BuildOptions& options);

/// The tolerance a surface is meshed within, if any: --tolerance, else its
/// own tolerance=.
[[nodiscard]] std::optional<double> surfaceTolerance(const SwpObject& surface, const BuildOptions& options) noexcept;

/// The options a surface samples its curves with: under a tolerance t, an
/// srev's profile within t/2 (the rings take the other half), a gcyl's
/// profile and sweep within t; otherwise the curves' own.
[[nodiscard]] BuildOptions curveOptionsFor(const SwpObject& surface, const BuildOptions& options);

/// The largest distance from the axis of any point of a profile curve,
/// bounded from its control points (exact for a circle).
[[nodiscard]] double largestRadius(const SwpObject& profile, Axis axis);

/// The parameters srev `index` revolves its profile with (steps, axis, uv=,
/// angle= or turns=, pitch=, caps=). Under a tolerance t (swept's
/// convention), STEPS rings per turn at least, and with the profile within
/// t/2 (curveOptionsFor), every point of the mesh is within t of the
/// surface and every point of the surface within t of the mesh:
/// * a revolution: as many rings as keep the widest ring's polygon within
///   t/2 of its circle (a band is a planar trapezoid, as near its cone);
/// * a screw: a band is not planar. Between a profile segment d and the
///   next ring, the surface is Q(λ, θ) = R(θ)(p + λd) + cθ·axis over
///   [0, 1] × [0, Δθ], and its two triangles interpolate Q at the corners,
///   so they are within |Q_λθ| Δθ/4 + |Q_θθ| Δθ²/8 of it (the interpolation
///   error on a triangle, (1/2) Σ λ_k |D²Q[x_k - x, x_k - x]|, with each
///   coordinate's spread over the corners at most half its side), where
///   Q_λλ = 0, |Q_λθ| = |d across the axis| and |Q_θθ| = the distance from
///   the axis, at most ρ, the widest radius. The rings take ρ Δθ²/8 <= t/4
///   and every profile segment is cut (screwProfile) until it reaches at
///   most t/Δθ across the axis, so that the other term is within t/4 too.
[[nodiscard]] RevolveParams revolveParamsOf(const SwpModel& model, std::size_t index, const BuildOptions& options);

/// For a screw meshed within a tolerance (revolveParamsOf): the most a
/// profile segment may reach across the axis, t/Δθ for the screw's angular
/// step Δθ; infinity for anything else (nothing is cut).
[[nodiscard]] double screwSegmentReach(const SwpModel& model, std::size_t index, const BuildOptions& options);

/// How many points screwProfile may add to srev `index`'s profile, at most:
/// for the memory estimate, without sampling.
[[nodiscard]] std::uint64_t screwExtraPoints(const SwpModel& model, std::size_t index, const BuildOptions& options);

/// `profile` with every segment that reaches more than `reach` across the
/// axis of a revolution about `axis` (|Δx|, or |Δy| about x) cut into
/// equal parts that do not, the new points on the segment (their tangents
/// blended from its ends), so that the polyline, and its distance from the
/// curve, stay as they are.
[[nodiscard]] std::vector<CurveSample> screwProfile(std::vector<CurveSample> profile, Axis axis, double reach);

/// Whether a gcyl scales or twists its profile along the sweep.
[[nodiscard]] bool shapesProfile(const SwpObject& gcyl) noexcept;

/// The profile's shape at each sample of a gcyl's sweep, with the sweep's
/// curvature vectors there (SweepParams::shape, ::curvature).
struct SweepShaping {
    std::vector<SweepShape> shape;
    std::vector<Vec3> curvature;
};

/// scale= and twist= of a gcyl at its sweep's samples: functions of the
/// fraction f of the sweep, by the arc length of the samples' polyline or,
/// with along=parameter, by the curve's parameter. scale= is 1, a constant,
/// the natural cubic spline through its values at f = k/(n-1), or the y of
/// its 2D curve where that curve's x is the same fraction of its span;
/// twist= grows linearly in f to its degrees, twist_rate= by its degrees
/// per unit of arc length. Rates are per unit of arc length.
[[nodiscard]] SweepShaping shapeAlong(const SwpModel& model, const SwpObject& gcyl, Span<const CurveSample> samples);

/// A profile of a sweep: an outline and the holes cut out of it.
struct ProfileRegion {
    std::vector<CurveSample> outline;
    std::vector<std::vector<CurveSample>> holes;
};

/// A figure's sampled paths as profiles: each closed path that bounds
/// material (under the rule) with the closed paths it encloses that bound
/// holes, each hole (and each of `extraHoles`) with the smallest outline
/// around its first point; then each open path on its own. A hole inside
/// no outline is left out.
[[nodiscard]] std::vector<ProfileRegion> regionsOf(const std::vector<SampledPath>& paths, FillRule rule,
                                                   std::vector<std::vector<CurveSample>> extraHoles = {});

/// The mesh of a surface object. A figure's paths are built one by one and
/// put together in one mesh: revolved, swept (closed paths as profiles with
/// the holes they enclose, open ones as open profiles), or swept along.
template <class Real>
[[nodiscard]] SurfaceMesh<Real> buildSurface(const SwpModel& model, std::size_t surface, const BuildOptions& options);

/// Whether a curve object ends where it starts (a profile that caps can
/// close), judged on its exact pieces without sampling it.
[[nodiscard]] bool curveCloses(const SwpObject& curve);

/// Sample count of a curve object, computed without sampling; with a
/// tolerance an upper bound (the count uniform subdivision would need).
[[nodiscard]] std::uint64_t sampleCountOf(const SwpObject& curve, const BuildOptions& options = {});

/// Bytes that building object `index` on its own needs at its peak (a
/// curve's samples and frames; a surface's mesh with what building and
/// checking it hold besides), computed from counts alone (scene/budget.h).
[[nodiscard]] std::uint64_t estimatedBytes(const SwpModel& model, std::size_t index, const BuildOptions& options = {});

/// An error for every object that cannot be built on its own: a surface
/// with more vertices than 32-bit indices reach, an object whose estimated
/// size exceeds the budget; at the object's name, empty when every object
/// fits. A command holds the whole run to the budget with checkRunMemory
/// (scene/budget.h).
[[nodiscard]] std::vector<Diagnostic> checkMemoryBudget(const SwpModel& model, const std::string& file,
                                                        const BuildOptions& options);

/// Geometric reasons that explain failed mesh checks of a surface, in words
/// ("its profile crosses the axis of revolution", ...).
[[nodiscard]] std::vector<std::string> explainSurface(const SwpModel& model, std::size_t surface,
                                                      const BuildOptions& options, const MeshCheck& check);

/// Where a revolution or a sweep passes through itself, found from the
/// curves (not from the mesh): the parameter ranges of the profile where it
/// has crossed the axis of revolution, and those of the sweep where its
/// radius of curvature is smaller than the profile reaches (times the
/// scale), each end found by bisection on the exact curve. One sentence
/// each, with the numbers; empty when there is none.
[[nodiscard]] std::vector<std::string> foldingWarnings(const SwpModel& model, std::size_t surface,
                                                       const BuildOptions& options);

/// "1.50 GiB", "12.0 MiB", "512 bytes".
[[nodiscard]] std::string formatBytes(std::uint64_t bytes);

}  // namespace swept
