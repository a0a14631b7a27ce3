// A sweep (gcyl) sampled so that its mesh is within its tolerance of the
// true surface, guaranteed (docs/swp-format.md, "Sampling by distance").
//
// The true surface is S(s, t) = C(s) + F(s) Σ(s) q(t): the profile q
// carried along the sweep curve C in its exact rotation-minimizing frame F
// (fixed at the same sample as the mesh's frames, and on a loop with its
// holonomy spread by arc length), scaled and turned by Σ = σ(f) R(θ) as
// scale= and twist= say, f and θ by the curve's exact arc length (or its
// parameter). The mesh places ring i at C(s_i) in the double
// reflection frame D_i, and its two triangles a cell linearly interpolate
// the ring points. So at every (s, t) the mesh is within
//
//   (h² |S_ss| + 2 h b |S_st| + b² |S_tt|) / 8 + ε_i |q|
//
// of S(s, t) (the linear interpolation bound of Filip, Magedson and Markot,
// with ε_i the frames' error: frame/rmf_error.h). The profile's steps get
// 0.45 T (b² max|q''| / 8), the frames' error times the profile's reach
// at most a third of the rest, and each step of the sweep what is left
// beside its own frames' error. The bounds on S's
// derivatives come from the curves' own (curve/derivative_bounds.h): with
// the unit tangent's |T'| <= |C''| / v and |T''| <= |C'''| / v + 3 |C''|² / v²
// (v the least speed), the frame's vectors turn at most |T'| and |T''| +
// |T'|² (plus the loop's spread rate).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "swept/scene/build.h"

namespace swept {

/// A gcyl's curves, sampled within its tolerance.
struct SweepWithin {
    std::vector<ProfileRegion> regions;
    std::vector<SampledCurve> sweeps;
    /// The bound the samples meet, at most the tolerance.
    double bound = 0.0;
};

/// The most vertices sampleSweepWithin may plan for under the options'
/// memory limit: a vertex with its normal, uv and share of the triangles
/// takes at least 64 bytes (the mesh's own limit is then checked on the
/// counts it gives, scene/budget.h).
[[nodiscard]] std::uint64_t sweepSamplesAtMost(const BuildOptions& options) noexcept;

/// Whether gcyl `index` gets a guaranteed tolerance: it has one, the
/// swept convention, rotation-minimizing frames, and a sweep curve without
/// corners (decided when sampled).
[[nodiscard]] bool sweepHasGuarantee(const SwpModel& model, std::size_t index, const BuildOptions& options);

/// The samples of gcyl `index` under its guarantee; nullopt where it has
/// none (sweepHasGuarantee, or a sweep curve with corners or a point where
/// it stops), and `tooFine` set where the rings would need more than
/// `mostSamples` vertices, or one curve more than a sixteenth of that many
/// samples.
[[nodiscard]] std::optional<SweepWithin> sampleSweepWithin(const SwpModel& model, std::size_t index,
                                                           const BuildOptions& options, std::uint64_t mostSamples,
                                                           bool* tooFine = nullptr);

}  // namespace swept
