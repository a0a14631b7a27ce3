// The memory a run needs, estimated from counts alone before any work, and
// the budget (--max-memory) it is held to.
//
// The estimate models what is allocated and touched, array by array, so
// that it is an honest bound of the run's peak resident memory: what the
// run holds until its end (every surface of a picture) plus the largest of
// what it holds for a while (one surface built, checked, written and
// dropped; the edge arrays of a mesh check; the GPU copy of a mesh being
// uploaded), plus the process's own baseline.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swept/scene/build.h"
#include "swept/scene/swp_model.h"

namespace swept {

/// One part of a run's memory: what it is, for a message ("srev 'vase'",
/// "the picture"), and the object it comes from, for the message's location.
struct MemoryPart {
    std::string what;
    std::optional<std::size_t> object;
    std::uint64_t bytes = 0;
};

/// The peak memory of a run: baseline + the sum of the parts held to the end
/// + the largest part held for a while. Sums saturate at 2^64 - 1.
class MemoryEstimate {
public:
    explicit MemoryEstimate(std::uint64_t baselineBytes = 0) : baseline_(baselineBytes) {}

    /// A part held from when it is made to the end of the run.
    void hold(MemoryPart part);
    /// A part held for a while and released before the next one is made;
    /// only the largest of them counts.
    void peak(MemoryPart part);
    /// Adds the process's baseline (the program, its libraries).
    void addBaseline(std::uint64_t bytes);

    /// The estimated peak resident memory of the run, in bytes.
    [[nodiscard]] std::uint64_t bytes() const noexcept;
    /// The part that needs the most (held or for a while); empty `what`
    /// when there is none.
    [[nodiscard]] const MemoryPart& largest() const noexcept { return largest_; }
    /// The largest part that comes from an object of the model (where a
    /// message points); empty `what` when there is none.
    [[nodiscard]] const MemoryPart& largestObject() const noexcept { return largestObject_; }

private:
    void consider(const MemoryPart& part);

    std::uint64_t baseline_ = 0;
    std::uint64_t held_ = 0;
    MemoryPart peak_;
    MemoryPart largest_;
    MemoryPart largestObject_;
};

/// What building and checking one surface needs, from the counts of its
/// curves' samples (no sampling). All in bytes of a float mesh, except the
/// counts.
struct SurfaceMemory {
    std::uint64_t vertices = 0;  ///< positions of the mesh (at most)
    std::uint64_t normals = 0;   ///< normals (one per vertex, two at creases)
    std::uint64_t corners = 0;   ///< triangle corners (3 per triangle), at most
    bool separateNormals = false;
    std::uint64_t mesh = 0;       ///< the finished mesh's arrays
    std::uint64_t building = 0;   ///< besides the mesh, while it is built: samples, frames, profile
    std::uint64_t checking = 0;   ///< besides the mesh, while it is checked: the edge arrays
    std::uint64_t searching = 0;  ///< besides the mesh, while it is searched for self-intersections (swept check)
    /// The mesh and the larger of building and checking: one surface's peak.
    [[nodiscard]] std::uint64_t peak() const noexcept;
    /// The peak when the mesh is also searched for self-intersections.
    [[nodiscard]] std::uint64_t peakWhenSearched() const noexcept;
};

/// The memory of surface object `surface` (srev or gcyl) of the model.
[[nodiscard]] SurfaceMemory surfaceMemory(const SwpModel& model, std::size_t surface, const BuildOptions& options);

/// Bytes of a curve object's samples (sampleObject), with its frames
/// (sampleCurve) when `withFrames`.
[[nodiscard]] std::uint64_t curveBytes(const SwpObject& curve, const BuildOptions& options, bool withFrames);

/// Bytes of the parsed model itself (objects, points, knots, names).
[[nodiscard]] std::uint64_t modelBytes(const SwpModel& model);

/// Errors for what a run is about to do, at the location of the object that
/// needs the most (the start of the file when no object's part is large): a surface of `surfaces` with more vertices than 32-bit
/// indices reach, and an estimate above options.maxMemoryBytes ("would need
/// about 2.31 GiB (srev 'vase': 2.20 GiB of it), more than the memory budget
/// of 2.00 GiB"). Empty when the run fits.
[[nodiscard]] std::vector<Diagnostic> checkRunMemory(const SwpModel& model, const std::string& file,
                                                     const BuildOptions& options,
                                                     const std::vector<std::size_t>& surfaces,
                                                     const MemoryEstimate& estimate);

}  // namespace swept
