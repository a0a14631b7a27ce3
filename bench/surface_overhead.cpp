// swept-surface-overhead: what caps and tolerance-driven tessellation cost
// over the plain uniform mesh of about the same triangle count, measured in
// one run so that the ratios are fair on a shared machine.
//
//   C1  a closed 200-sample star swept along an open B-spline path of 1000
//       frames: caps = true against caps = false
//   C2  the same star turned 2.5 times along a screw (RevolveParams turns,
//       pitch, 400 rings a turn): caps = true against caps = false
//   C3  the Utah teapot (teapot.bpt): meshPatches with a tolerance of 1e-4
//       of its control points' diagonal against meshPatches on a uniform
//       N × N grid a patch, N searched so that the triangle counts are as
//       close as they come
//
// Timing as in ../shared/bench/WORKLOADS.md: 3 repetitions in this process,
// the median steady_clock wall time, one thread; the two variants of a
// workload alternate repetition by repetition, so that a slower moment of
// the machine falls on both. So that a repetition lasts long enough to
// time, it builds kBatch meshes (C3: kPatchBatch), and the times printed
// are per mesh. C1 and C2 build either into one mesh kept across the builds
// (the *Into functions, as an editor rebuilds a surface: rows -uvs and
// -no-uvs) or a new mesh from cold pages each time (rows -fresh: the old
// mesh is freed and its pages given back to the kernel outside the timed
// region, so that both variants pay for all their first touches). Reading
// the data is outside the timed region.
//
// stdout: one line per row,
//   RESULT <W> <row> triangles/s <rate at median> <median s> <t1,t2,t3> <triangles> <note>
// with the note of the second row of a workload holding its time per
// triangle over the first row's (per_triangle=) and its whole time over the
// first row's (absolute=), and whether the per-triangle ratio is within 1.2.
// Human notes go to stderr. The exit status is 2 when the teapot cannot be
// read or a mesh fails.
//
// Environment:
//   SWEPT_DATA_DIR   folder of teapot.bpt (default: ../shared/data beside the
//                    source tree, set at build time)

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "bench_support.h"
#include "swept/frame/rotation_minimizing.h"
#include "swept/io/bpt.h"
#include "swept/math/parallel.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/surface/patch_mesh.h"
#include "swept/surface/revolve.h"
#include "swept/surface/sweep.h"

#ifndef SWEPT_BENCH_DEFAULT_DATA_DIR
#define SWEPT_BENCH_DEFAULT_DATA_DIR "../shared/data"
#endif

namespace {

using namespace swept;
using bench::Clock;
using bench::secondsSince;
using bench::Timing;

constexpr int kBatch = 20;      // C1, C2: builds per repetition
constexpr int kPatchBatch = 3;  // C3: meshes per repetition
constexpr double kLimit = 1.2;  // the bound on the ratio

/// How C1 and C2 build their meshes: with or without uvs, into one mesh kept
/// across the builds (the *Into functions) or into a new one each time.
struct Variant {
    bool uvs;
    bool fresh;
    const char* suffix;  ///< of the row names; after its '-', the note's tag
};
constexpr Variant kVariants[] = {{true, false, "-uvs"}, {false, false, "-no-uvs"}, {true, true, "-fresh"}};

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "swept-surface-overhead: %s\n", message.c_str());
    std::exit(2);
}

/// A smooth five-pointed star about `centre`: the closed uniform cubic
/// B-spline of 10 points at radii `outer` and `inner` in turn, 20 samples a
/// piece (200 distinct samples; the last repeats the first).
std::vector<CurveSample> starProfile(Point2 centre, double outer, double inner) {
    std::vector<Point3> points;
    for (int k = 0; k < 10; ++k) {
        const double angle = 2.0 * M_PI * k / 10.0;
        const double radius = k % 2 == 0 ? outer : inner;
        points.emplace_back(centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle), 0.0);
    }
    std::vector<Point3> loop(points);
    loop.insert(loop.end(), points.begin(), points.begin() + 3);
    return sampleUniform(*uniformCubicBSpline(loop), 20);
}

/// An open path: the uniform cubic B-spline of 114 points on a wide helix
/// (111 pieces), 9 steps a piece: 1000 samples.
std::vector<CurveSample> helixPath() {
    std::vector<Point3> points;
    for (int k = 0; k < 114; ++k) {
        const double angle = 0.25 * k;
        points.emplace_back(5.0 * std::cos(angle), 5.0 * std::sin(angle), 0.2 * k);
    }
    return sampleUniform(*uniformCubicBSpline(points), 9);
}

std::vector<BezierPatch> readTeapot(const std::string& dir) {
    const std::string path = dir + "/teapot.bpt";
    std::ifstream in(path);
    if (!in) fail("cannot open " + path + " (set SWEPT_DATA_DIR to the folder of teapot.bpt)");
    std::stringstream text;
    text << in.rdbuf();
    BptResult r = readBpt(text.str(), path);
    if (!r.errors.empty()) fail(path + ": " + r.errors.front().message);
    return std::move(r.patches);
}

/// What one repetition of a variant measured: its timed seconds and the
/// triangles of its mesh.
struct Run {
    double seconds = 0.0;
    std::size_t triangles = 0;
};

/// Times two variants of one workload, alternating: first(), second(), three
/// times each.
template <class First, class Second>
void timePair(First first, Second second, Timing& a, Timing& b, std::size_t& trianglesA, std::size_t& trianglesB) {
    for (int rep = 0; rep < 3; ++rep) {
        const Run ra = first();
        a.seconds[rep] = ra.seconds;
        trianglesA = ra.triangles;
        const Run rb = second();
        b.seconds[rep] = rb.seconds;
        trianglesB = rb.triangles;
    }
}

/// Gives memory freed earlier back to the kernel, so that a new mesh starts
/// from cold pages whatever was freed before it (glibc keeps freed blocks
/// below its trim threshold warm, and whether a block stays depends on the
/// sizes of everything else freed: without this a fresh row measures the
/// allocator's bookkeeping more than the library).
void releaseFreedPages() {
#if defined(__GLIBC__)
    malloc_trim(0);
#endif
}

/// kBatch builds of a variant: `build(mesh)` into one mesh kept across them,
/// or (fresh) into a new one from cold pages each time, the old mesh freed
/// and its pages released outside the timed region.
template <class Real, class Into, class Fresh>
Run buildBatch(bool fresh, SurfaceMesh<Real>& mesh, Into into, Fresh make) {
    Run run;
    for (int k = 0; k < kBatch; ++k) {
        if (fresh) {
            mesh = {};
            releaseFreedPages();
        }
        const Clock::time_point start = Clock::now();
        if (fresh) {
            mesh = make();
        } else {
            into(mesh);
        }
        run.seconds += secondsSince(start);
    }
    run.triangles = mesh.mesh.triangleCount();
    return run;
}

void printResult(const char* workload, const char* row, const Timing& t, double builds, std::size_t triangles,
                 const std::string& note) {
    const double median = t.median() / builds;
    std::printf("RESULT\t%s\t%s\ttriangles/s\t%.6g\t%.6g\t%.6g,%.6g,%.6g\t%zu\t%s\n", workload, row,
                static_cast<double>(triangles) / median, median, t.seconds[0] / builds, t.seconds[1] / builds,
                t.seconds[2] / builds, triangles, note.c_str());
    std::fflush(stdout);
}

/// The second row's cost over the first's: per triangle and whole.
std::string ratioNote(const Timing& base, std::size_t baseTriangles, const Timing& other, std::size_t otherTriangles,
                      const char* what) {
    const double absolute = other.median() / base.median();
    const double perTriangle = absolute * static_cast<double>(baseTriangles) / static_cast<double>(otherTriangles);
    char note[256];
    std::snprintf(note, sizeof note, "per_triangle=%.4f absolute=%.4f within_%.1f=%s %s", perTriangle, absolute, kLimit,
                  perTriangle <= kLimit ? "yes" : "no", what);
    std::fprintf(stderr, "%s: time per triangle %.4f of the baseline's, whole time %.4f (%zu against %zu triangles)\n",
                 what, perTriangle, absolute, otherTriangles, baseTriangles);
    return note;
}

void sweepWorkload() {
    const std::vector<CurveSample> star = starProfile({0.0, 0.0}, 0.3, 0.15);
    const std::vector<CurveSample> path = helixPath();
    RmfParams rmf;
    rmf.initialNormal = Vec3{0.0, 0.0, 1.0};
    const RmfFrames frames = rotationMinimizingFrames(path, rmf);
    for (const Variant& v : kVariants) {
        SweepParams params;
        params.uvs = v.uvs;
        SweepParams capped = params;
        capped.caps = true;
        SurfaceMesh<float> a, b;
        Timing ta, tb;
        std::size_t na = 0, nb = 0;
        auto build = [&](const SweepParams& p, SurfaceMesh<float>& m) {
            return buildBatch(
                v.fresh, m, [&](SurfaceMesh<float>& into) { sweepAlongInto<float>(star, frames.frames, p, into); },
                [&] { return sweepAlong<float>(star, frames.frames, p); });
        };
        timePair([&] { return build(params, a); }, [&] { return build(capped, b); }, ta, tb, na, nb);
        if (!b.closed) fail("the capped sweep is not closed");
        printResult("C1", ("uncapped" + std::string(v.suffix)).c_str(), ta, kBatch, na, v.suffix + 1);
        printResult("C1", ("capped" + std::string(v.suffix)).c_str(), tb, kBatch, nb,
                    ratioNote(ta, na, tb, nb, ("C1 sweep caps " + std::string(v.suffix + 1)).c_str()));
    }
}

void screwWorkload() {
    const std::vector<CurveSample> star = starProfile({2.0, 0.0}, 0.5, 0.25);
    for (const Variant& v : kVariants) {
        RevolveParams params;
        params.steps = 400;
        params.turns = 2.5;
        params.pitch = 1.5;
        params.uvs = v.uvs;
        RevolveParams capped = params;
        capped.caps = true;
        SurfaceMesh<float> a, b;
        Timing ta, tb;
        std::size_t na = 0, nb = 0;
        auto build = [&](const RevolveParams& p, SurfaceMesh<float>& m) {
            return buildBatch(
                v.fresh, m, [&](SurfaceMesh<float>& into) { revolveProfileInto<float>(star, p, into); },
                [&] { return revolveProfile<float>(star, p); });
        };
        timePair([&] { return build(params, a); }, [&] { return build(capped, b); }, ta, tb, na, nb);
        if (!b.closed) fail("the capped screw is not closed");
        printResult("C2", ("uncapped" + std::string(v.suffix)).c_str(), ta, kBatch, na, v.suffix + 1);
        printResult("C2", ("capped" + std::string(v.suffix)).c_str(), tb, kBatch, nb,
                    ratioNote(ta, na, tb, nb, ("C2 screw caps " + std::string(v.suffix + 1)).c_str()));
    }
}

void teapotWorkload(const std::string& dataDir) {
    // From a trimmed heap, so that the result does not depend on what C1 and
    // C2 left warm (meshPatches allocates as much as it writes).
    releaseFreedPages();
    const std::vector<BezierPatch> patches = readTeapot(dataDir);
    const Span<const BezierPatch> all(patches.data(), patches.size());
    Point3 low = patches[0].points[0], high = low;
    for (const BezierPatch& p : patches)
        for (const Point3& q : p.points) low = glm::min(low, q), high = glm::max(high, q);
    const double diagonal = glm::length(high - low);

    PatchMeshParams tolerant;
    tolerant.samplesU = tolerant.samplesV = 2;
    tolerant.tolerance = 1e-4 * diagonal;
    auto mesh = [&](const PatchMeshParams& p) {
        const std::optional<PatchMesh<double>> m = meshPatches<double>(all, p);
        if (!m) fail("meshPatches failed on the teapot");
        return m->mesh.triangleCount();
    };
    const std::size_t target = mesh(tolerant);

    // The uniform N × N whose triangle count is nearest the tolerance mesh's:
    // counts grow with N, so walk from an estimate (2 (N-1)² a patch).
    auto uniform = [](std::uint32_t n) {
        PatchMeshParams p;
        p.samplesU = p.samplesV = n;
        return p;
    };
    auto n = static_cast<std::uint32_t>(
        std::lround(1.0 + std::sqrt(static_cast<double>(target) / (2.0 * static_cast<double>(patches.size())))));
    n = std::max<std::uint32_t>(n, 2);
    while (n > 2 && mesh(uniform(n)) > target) --n;
    while (mesh(uniform(n + 1)) <= target) ++n;
    const std::size_t below = mesh(uniform(n)), above = mesh(uniform(n + 1));
    if (above - target < target - below) ++n;
    std::fprintf(stderr, "C3: tolerance %.6g (1e-4 of the diagonal %.6g): %zu triangles; uniform N = %u\n",
                 *tolerant.tolerance, diagonal, target, n);

    Timing ta, tb;
    std::size_t na = 0, nb = 0;
    const PatchMeshParams grid = uniform(n);
    auto timed = [&](const PatchMeshParams& p) {
        Run run;
        const Clock::time_point start = Clock::now();
        for (int k = 0; k < kPatchBatch; ++k) run.triangles = mesh(p);
        run.seconds = secondsSince(start);
        return run;
    };
    timePair([&] { return timed(grid); }, [&] { return timed(tolerant); }, ta, tb, na, nb);
    const std::string uniformNote = "N=" + std::to_string(n) + " double";
    printResult("C3", "uniform", ta, kPatchBatch, na, uniformNote);
    printResult("C3", "tolerance", tb, kPatchBatch, nb, ratioNote(ta, na, tb, nb, "C3 teapot tolerance"));
}

}  // namespace

int main() {
    swept::setThreadCount(1);  // one thread, as the peers are run
    std::string dataDir = SWEPT_BENCH_DEFAULT_DATA_DIR;
    if (const char* d = std::getenv("SWEPT_DATA_DIR")) dataDir = d;
    sweepWorkload();
    screwWorkload();
    teapotWorkload(dataDir);
    return 0;
}
