// swept-bench: microbenchmarks (Google Benchmark) of the operations behind
// the peer workloads of swept-peers, at sizes small enough to repeat many
// times. Counters: items_per_second counts what each benchmark names
// (samples, frames, triangles), bytes_per_second the bytes produced.
//
// The inputs are made here, not read from files: random walks drawn with
// SplitMix64 as in ../shared/bench/data/gen_data.py (u = (z >> 11) 2^-53),
// a (2,3) torus knot for closed paths, and the W3 wineglass profile.
//
//   swept-bench --benchmark_filter=Revolve       one group
//   swept-bench --benchmark_min_time=0.2         shorter runs

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <ostream>
#include <streambuf>
#include <vector>

#include "bench_support.h"
#include "swept/curve/bspline.h"
#include "swept/curve/circle.h"
#include "swept/curve/cubic_polynomial.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/frame/rotation_minimizing.h"
#include "swept/io/obj.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/surface/revolve.h"
#include "swept/surface/sweep.h"

namespace {

using namespace swept;
using bench::SplitMix64;

// ---------------------------------------------------------------------------
// Inputs

/// n points of a random walk with steps in [-1, 1)^3.
std::vector<Point3> randomWalk(std::size_t n, std::uint64_t seed) {
    SplitMix64 g{seed};
    std::vector<Point3> points;
    Point3 p{g.uniform(-1, 1), g.uniform(-1, 1), g.uniform(-1, 1)};
    for (std::size_t i = 0; i < n; ++i) {
        points.push_back(p);
        p += Vec3{g.uniform(-1, 1), g.uniform(-1, 1), g.uniform(-1, 1)};
    }
    return points;
}

/// n control points on a (2,3) torus knot with R = 2, r = 1 (W4's path).
std::vector<Point3> torusKnot(std::size_t n) {
    std::vector<Point3> points;
    for (std::size_t i = 0; i < n; ++i) {
        const double phi = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n);
        const double rr = 2.0 + std::cos(3.0 * phi);
        points.push_back({rr * std::cos(2.0 * phi), rr * std::sin(2.0 * phi), std::sin(3.0 * phi)});
    }
    return points;
}

/// The closed uniform cubic B-spline on the points (the first three repeated).
PiecewiseCubic closedBSpline(const std::vector<Point3>& points) {
    std::vector<Point3> loop(points);
    loop.insert(loop.end(), points.begin(), points.begin() + 3);
    return *uniformCubicBSpline(loop);
}

/// The W3 wineglass profile as (r, y, 0) samples of its clamped cubic B-spline.
std::vector<CurveSample> wineglassProfile(std::uint32_t samples) {
    BSpline c;
    c.degree = 3;
    c.points = {{0.05, 0.00, 0}, {0.70, 0.00, 0}, {0.75, 0.04, 0}, {0.25, 0.10, 0}, {0.07, 0.25, 0}, {0.06, 0.90, 0},
                {0.09, 1.30, 0}, {0.60, 1.45, 0}, {0.95, 1.90, 0}, {0.90, 2.60, 0}, {0.80, 3.00, 0}};
    c.knots = {0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 8, 8, 8};
    std::vector<CurveSample> profile(samples);
    for (std::uint32_t i = 0; i < samples; ++i)
        profile[i] = bench::exactSample(c, static_cast<double>(8 * i) / static_cast<double>(samples - 1), 1e-12);
    return profile;
}

/// Open sampling of [0, L] with N samples: u_j = (L j)/(N - 1), as in the workloads.
double openParameter(std::uint64_t L, std::uint64_t j, std::uint64_t N) {
    return static_cast<double>(L * j) / static_cast<double>(N - 1);
}

std::vector<CubicPolynomial> powerForm(const PiecewiseCubic& curve) {
    std::vector<CubicPolynomial> poly;
    for (const auto& piece : curve.pieces) poly.push_back(toPolynomial(piece));
    return poly;
}

void countItems(benchmark::State& state, double itemsPerIteration, double bytesPerIteration = 0.0) {
    state.counters["items_per_second"] =
        benchmark::Counter(itemsPerIteration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    if (bytesPerIteration > 0.0)
        state.SetBytesProcessed(static_cast<std::int64_t>(bytesPerIteration * static_cast<double>(state.iterations())));
}

// ---------------------------------------------------------------------------
// Curve evaluation (W1, W2): position and derivative of N samples

/// N samples (point and derivative) of a curve through its power form:
/// locate() picks the piece, CubicPolynomial evaluates point and derivative.
void samplePowerForm(benchmark::State& state, const PiecewiseCubic& curve) {
    const auto N = static_cast<std::uint64_t>(state.range(0));
    const std::vector<CubicPolynomial> poly = powerForm(curve);
    const std::uint64_t L = curve.pieceCount();
    for (auto _ : state) {
        for (std::uint64_t j = 0; j < N; ++j) {
            const PieceParam at = curve.locate(openParameter(L, j, N));
            Point3 p = poly[at.piece].eval(at.t);
            Vec3 d = poly[at.piece].derivative(at.t);
            benchmark::DoNotOptimize(p);
            benchmark::DoNotOptimize(d);
        }
    }
    countItems(state, static_cast<double>(N));
}

/// Uniform cubic B-spline on 1000 points through its power form.
void BM_BSplinePolynomial(benchmark::State& state) {
    samplePowerForm(state, *uniformCubicBSpline(randomWalk(1000, 1)));
}
BENCHMARK(BM_BSplinePolynomial)->Arg(1 << 16);

/// The same curve by PiecewiseCubic::eval and ::derivative (de Casteljau).
void BM_BSplinePiecewise(benchmark::State& state) {
    const auto N = static_cast<std::uint64_t>(state.range(0));
    const PiecewiseCubic curve = *uniformCubicBSpline(randomWalk(1000, 1));
    const std::uint64_t L = curve.pieceCount();
    for (auto _ : state) {
        for (std::uint64_t j = 0; j < N; ++j) {
            const double u = openParameter(L, j, N);
            Point3 p = curve.eval(u);
            Vec3 d = curve.derivative(u);
            benchmark::DoNotOptimize(p);
            benchmark::DoNotOptimize(d);
        }
    }
    countItems(state, static_cast<double>(N));
}
BENCHMARK(BM_BSplinePiecewise)->Arg(1 << 16);

/// The same curve as a general B-spline (knots 0 .. n+3) by evalWithDerivatives.
void BM_BSplineGeneral(benchmark::State& state) {
    const auto N = static_cast<std::uint64_t>(state.range(0));
    BSpline curve;
    curve.points = randomWalk(1000, 1);
    for (std::size_t i = 0; i < curve.points.size() + 4; ++i) curve.knots.push_back(static_cast<double>(i));
    const std::uint64_t L = curve.points.size() - 3;
    for (auto _ : state) {
        for (std::uint64_t j = 0; j < N; ++j) {
            Jet d = evalWithDerivatives(curve, openParameter(L, j, N) + 3.0);
            benchmark::DoNotOptimize(d);
        }
    }
    countItems(state, static_cast<double>(N));
}
BENCHMARK(BM_BSplineGeneral)->Arg(1 << 16);

/// 1000 Bézier pieces (piecewiseBezier on 3001 points) through their power form.
void BM_BezierPolynomial(benchmark::State& state) { samplePowerForm(state, *piecewiseBezier(randomWalk(3001, 2))); }
BENCHMARK(BM_BezierPolynomial)->Arg(1 << 16);

// ---------------------------------------------------------------------------
// Sampling and frames (W4's path)

/// sampleUniform on the closed 50-piece torus-knot spline: pieces·steps + 1
/// CurveSamples (position, d1, d2, unit tangents).
void BM_SampleUniform(benchmark::State& state) {
    const auto steps = static_cast<std::uint32_t>(state.range(0));
    const PiecewiseCubic curve = closedBSpline(torusKnot(50));
    for (auto _ : state) {
        std::vector<CurveSample> samples = sampleUniform(curve, steps);
        benchmark::DoNotOptimize(samples.data());
    }
    countItems(state, static_cast<double>(uniformSampleCount(curve.pieceCount(), steps)));
}
BENCHMARK(BM_SampleUniform)->Arg(8)->Arg(80);

/// rotationMinimizingFrames on those samples (closed: the twist is spread).
void BM_RotationMinimizingFrames(benchmark::State& state) {
    const auto steps = static_cast<std::uint32_t>(state.range(0));
    const std::vector<CurveSample> samples = sampleUniform(closedBSpline(torusKnot(50)), steps);
    RmfParams params;
    params.initialNormal = Vec3{0.0, 0.0, 1.0};
    for (auto _ : state) {
        RmfFrames frames = rotationMinimizingFrames(samples, params);
        benchmark::DoNotOptimize(frames.frames.data());
    }
    countItems(state, static_cast<double>(samples.size()));
}
BENCHMARK(BM_RotationMinimizingFrames)->Arg(8)->Arg(80);

// ---------------------------------------------------------------------------
// Surfaces (W3, W4): triangles per second, bytes of the finished mesh

/// revolveProfile<float> of the wineglass: {profile samples, angular steps},
/// rebuilt in place by revolveProfileInto (as an editor rebuilds a surface
/// while a point is dragged), so iterations after the first reuse the arrays.
void BM_RevolveProfile(benchmark::State& state) {
    const auto np = static_cast<std::uint32_t>(state.range(0));
    const std::vector<CurveSample> profile = wineglassProfile(np);
    RevolveParams params;
    params.steps = static_cast<std::uint32_t>(state.range(1));
    params.axis = Axis::Y;
    params.uvs = false;
    double triangles = 0.0, bytes = 0.0;
    SurfaceMesh<float> surface;
    for (auto _ : state) {
        revolveProfileInto<float>(profile, params, surface);
        benchmark::DoNotOptimize(surface.mesh.indices.data());
        triangles = static_cast<double>(surface.mesh.triangleCount());
        bytes = static_cast<double>(surface.mesh.byteSize());
    }
    countItems(state, triangles, bytes);
}
BENCHMARK(BM_RevolveProfile)->Args({200, 200})->Args({500, 500})->Args({2000, 2000})->Unit(benchmark::kMillisecond);

/// sweepAlong<float> of a circle along RMF frames of the closed torus-knot
/// spline: {steps per piece (50 pieces), circle samples}; both seams welded;
/// rebuilt in place by sweepAlongInto.
void BM_SweepAlong(benchmark::State& state) {
    const auto steps = static_cast<std::uint32_t>(state.range(0));
    const std::vector<CurveSample> path = sampleUniform(closedBSpline(torusKnot(50)), steps);
    RmfParams rmf;
    rmf.initialNormal = Vec3{0.0, 0.0, 1.0};
    const RmfFrames frames = rotationMinimizingFrames(path, rmf);
    const std::vector<CurveSample> circle =
        sampleCircle(Circle{{0.0, 0.0}, 0.15}, static_cast<std::uint32_t>(state.range(1)));
    SweepParams params;
    params.uvs = false;
    double triangles = 0.0, bytes = 0.0;
    SurfaceMesh<float> surface;
    for (auto _ : state) {
        sweepAlongInto<float>(circle, frames.frames, params, surface);
        benchmark::DoNotOptimize(surface.mesh.indices.data());
        triangles = static_cast<double>(surface.mesh.triangleCount());
        bytes = static_cast<double>(surface.mesh.byteSize());
    }
    countItems(state, triangles, bytes);
}
BENCHMARK(BM_SweepAlong)->Args({8, 100})->Args({20, 250})->Args({80, 1000})->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------------------
// OBJ writing (W5) into memory

/// A stream buffer that keeps what is written in one reusable block, so that
/// the benchmark measures formatting, not a file system.
class MemoryBuffer : public std::streambuf {
public:
    void reset() { data_.clear(); }
    [[nodiscard]] std::size_t size() const { return data_.size(); }

protected:
    int_type overflow(int_type c) override {
        if (!traits_type::eq_int_type(c, traits_type::eof())) data_.push_back(traits_type::to_char_type(c));
        return traits_type::not_eof(c);
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override {
        data_.insert(data_.end(), s, s + n);
        return n;
    }

private:
    std::vector<char> data_;
};

/// ObjWriter (swept's flavor) of a revolved wineglass of {NP, NA}: bytes of OBJ
/// text per second, and triangles per second.
void BM_ObjWriter(benchmark::State& state) {
    RevolveParams params;
    params.steps = static_cast<std::uint32_t>(state.range(1));
    params.uvs = false;
    const Mesh mesh = revolveProfile<float>(wineglassProfile(static_cast<std::uint32_t>(state.range(0))), params).mesh;
    MemoryBuffer buffer;
    std::ostream out(&buffer);
    double bytes = 0.0;
    for (auto _ : state) {
        buffer.reset();
        ObjWriter writer(out, ObjFlavor::Swept);
        writer.write(mesh);
        benchmark::DoNotOptimize(writer.finish());
        bytes = static_cast<double>(buffer.size());
    }
    countItems(state, static_cast<double>(mesh.triangleCount()), bytes);
}
BENCHMARK(BM_ObjWriter)->Args({200, 200})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
