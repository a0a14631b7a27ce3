// swept-python-batch: the C++ figures that bench/python_peers.py puts beside
// the Python module's, made through the same library calls the bindings make
// (python/src/curves.cpp, python/src/models.cpp), in the peer harness's
// RESULT/CHECK lines (../shared/bench/WORKLOADS.md, "Output lines").
//
// W1 (WORKLOADS.md's general B-spline peers): a degree-3 BSpline on the 1000
//   points of w1_bspline_ctrl.txt with knots 0, 1, ..., n+3, evaluated by
//   evaluateBatch(curve, u, 1, 3, out) -- what Curve.evaluate(u,
//   derivatives=1) runs for a B-spline -- at the N = 10,000,000 parameters
//   u_j + 3, u_j = (997 j) / (N - 1). Timed: the evaluateBatch call only; the
//   curve, the parameters and (row `swept-batch`, the goal's baseline) the
//   output array are made before, as a caller holding NumPy arrays has them.
//   Rows `swept-batch-fresh` and `swept-batch-fresh-hugepage` also allocate
//   the output in every repetition, as the binding does for its result
//   array (uninitialized, so its pages are first touched inside the call;
//   the second with madvise(MADV_HUGEPAGE) as NumPy does for large arrays).
//   Row `swept-binding-checks` times, on their own, the two passes over the
//   parameters that the binding makes before evaluating. The checksum
//   sum(x+y+z+dx+dy+dz) is folded over the output in sample order after the
//   timed call (an array is stored here, unlike swept-peers' W1).
// W3 through a model: the SWP text `bspline2 profile STEPS 3 11 [r y]...
//   knots=0,0,0,0,1,...,7,8,8,8,8 srev glass 2000 profile axis=y` (one line,
//   numbers in their shortest round-trip form, printed as CHECK W3 ... swp
//   so that the Python side parses the very same text), parseSwp, then
//   buildSurface<float>(model, index, BuildOptions{}). STEPS = 250 samples
//   per knot span gives 8 x 250 + 1 = 2001 profile samples and 2000 x 2000 x 2
//   = 8,000,000 triangles (W3 itself: 2000 samples, 7,996,000). Timed: parse
//   and build, a fresh mesh every repetition (buildSurface returns one), the
//   previous mesh freed before the clock starts. The model's own uvs
//   (uv=arclength) are made, unlike swept-peers' W3. Row
//   `swept-model-budget` times checkMemoryBudget, which Surface.build runs
//   before building, on its own.
//
// Timing rules as WORKLOADS.md: 3 repetitions in this process, the median
// wall time (steady_clock) with all three; one thread.
//
// Environment: SWEPT_BENCH_DATA (folder of the w*.txt files), PEERS_QUICK=1
// or the argument --quick (W1 100,000 samples, W3 with STEPS 25 and 200
// rings; RESULTs tagged QUICK). Exit status 1 when a check fails, 2 when a
// data file cannot be read or the model does not parse.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <sys/mman.h>
#include <sys/resource.h>

#include "bench_support.h"
#include "swept/curve/batch.h"
#include "swept/curve/bspline.h"
#include "swept/math/number_text.h"
#include "swept/math/parallel.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"

#ifndef SWEPT_BENCH_DEFAULT_DATA
#define SWEPT_BENCH_DEFAULT_DATA "../shared/bench/data"
#endif

namespace {

using namespace swept;
using bench::Clock;
using bench::secondsSince;
using bench::Timing;

bool gQuick = false;
bool gChecksFailed = false;

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "swept-python-batch: %s\n", message.c_str());
    std::exit(2);
}

std::vector<double> readTable(const std::string& dir, const char* name, std::size_t cols) {
    std::string error;
    std::optional<std::vector<double>> values = bench::readTable(dir + "/" + name, cols, error);
    if (!values) fail(error);
    return std::move(*values);
}

/// Three repetitions of `rep()`, each returning its own timed seconds.
template <class Rep>
Timing timeThree(Rep&& rep) {
    Timing t;
    for (double& s : t.seconds) s = rep();
    return t;
}

/// RESULT <W> <peer> <unit> <rate at median> <median s> <t1,t2,t3> <work> <note>
void printResult(const char* w, const char* peer, const char* unit, double work, const Timing& t,
                 const std::string& how) {
    const double median = t.median();
    const std::string note = gQuick ? "QUICK " + how : how;
    std::printf("RESULT\t%s\t%s\t%s\t%.6f\t%.9f\t%.9f,%.9f,%.9f\t%.15g\t%s\n", w, peer, unit, work / median, median,
                t.seconds[0], t.seconds[1], t.seconds[2], work, note.c_str());
    std::fflush(stdout);
}

/// CHECK <W> <peer> <key> <values...>, doubles in 17 significant digits.
void printCheck(const char* w, const char* peer, const std::string& key, const std::vector<double>& values) {
    std::printf("CHECK\t%s\t%s\t%s", w, peer, key.c_str());
    for (double v : values) std::printf("\t%.17g", v);
    std::printf("\n");
    std::fflush(stdout);
}

/// Minor page faults of this process so far (getrusage).
long minorFaults() {
    rusage r{};
    getrusage(RUSAGE_SELF, &r);
    return r.ru_minflt;
}

void verdict(const char* what, double error, double limit) {
    const bool ok = error <= limit;
    if (!ok) gChecksFailed = true;
    std::fprintf(stderr, "  check %-48s max error %.3g (limit %.3g) %s\n", what, error, limit, ok ? "ok" : "FAIL");
}

// ---------------------------------------------------------------------------
// W1 through evaluateBatch

/// WORKLOADS.md's W1 formula at u in [0, n-3] (segment k = min(floor(u),
/// n-4), uniform cubic basis), position and first derivative: the check.
void w1Reference(const std::vector<Point3>& P, double u, Vec3& position, Vec3& d1) {
    const std::size_t k = std::min(static_cast<std::size_t>(std::floor(u)), P.size() - 4);
    const double t = u - static_cast<double>(k), s = 1.0 - t, t2 = t * t, t3 = t2 * t;
    const double b0 = s * s * s / 6.0, b1 = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0,
                 b2 = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0, b3 = t3 / 6.0;
    const double e0 = -0.5 * s * s, e1 = 1.5 * t2 - 2.0 * t, e2 = -1.5 * t2 + t + 0.5, e3 = 0.5 * t2;
    position = b0 * P[k] + b1 * P[k + 1] + b2 * P[k + 2] + b3 * P[k + 3];
    d1 = e0 * P[k] + e1 * P[k + 1] + e2 * P[k + 2] + e3 * P[k + 3];
}

/// sum(x+y+z+dx+dy+dz) over the samples of an evaluateBatch output (order
/// 1, dims 3: positions, then derivatives), in sample order.
double checksumOf(const double* out, std::size_t n) {
    const double* p = out;
    const double* d = out + 3 * n;
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        sum += p[3 * i] + p[3 * i + 1] + p[3 * i + 2] + d[3 * i] + d[3 * i + 1] + d[3 * i + 2];
    return sum;
}

void runW1(const std::string& dataDir) {
    const std::vector<double> rows = readTable(dataDir, "w1_bspline_ctrl.txt", 3);
    BSpline curve;
    curve.degree = 3;
    for (std::size_t i = 0; i + 2 < rows.size(); i += 3) curve.points.push_back({rows[i], rows[i + 1], rows[i + 2]});
    const std::size_t n = curve.points.size();
    if (n < 4) fail("w1: need at least 4 control points");
    for (std::size_t i = 0; i < n + 4; ++i) curve.knots.push_back(static_cast<double>(i));
    if (validate(curve) != BSplineError::None) fail("w1: invalid B-spline");

    const std::uint64_t N = gQuick ? 100'000 : 10'000'000;
    const std::uint64_t L = n - 3;
    std::vector<double> u(N);
    for (std::uint64_t j = 0; j < N; ++j) u[j] = static_cast<double>(L * j) / static_cast<double>(N - 1) + 3.0;
    const Span<const double> params(u.data(), u.size());
    const std::size_t outSize = 2 * 3 * static_cast<std::size_t>(N);

    // Reused output (the caller's array, warm after the first repetition).
    std::vector<double> out(outSize);
    long reusedFaults = 0;
    const Timing reused = timeThree([&] {
        const long before = minorFaults();
        const auto start = Clock::now();
        evaluateBatch(curve, params, 1, 3, out.data());
        const double seconds = secondsSince(start);
        reusedFaults = std::max(reusedFaults, minorFaults() - before);
        return seconds;
    });
    const double checksum = checksumOf(out.data(), N);
    const std::string how = "evaluateBatch(BSpline,u+3,order=1,dims=3),knots=0..n+3";
    printResult("W1", "swept-batch", "points/s", static_cast<double>(N), reused, how + ",output=reused");

    // A fresh output every repetition, as the binding allocates its result:
    // plain new[] (uninitialized, its pages first touched inside the call),
    // and as NumPy allocates a large array (malloc, then
    // madvise(MADV_HUGEPAGE) on the pages inside it when it is 4 MiB or more,
    // numpy/core/src/multiarray/alloc.c), so that transparent huge pages
    // back it where the kernel has them in `madvise` mode.
    const auto freshRow = [&](bool hugePages, long& faults, double& sum) {
        faults = 0;
        return timeThree([&] {
            const long before = minorFaults();
            const auto start = Clock::now();
            double* buffer = static_cast<double*>(std::malloc(outSize * sizeof(double)));
            if (!buffer) fail("w1: out of memory");
            if (hugePages) {
                const std::uintptr_t page = 4096, begin = reinterpret_cast<std::uintptr_t>(buffer);
                const std::uintptr_t first = (begin + page - 1) / page * page;
                const std::uintptr_t last = (begin + outSize * sizeof(double)) / page * page;
                if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
            }
            evaluateBatch(curve, params, 1, 3, buffer);
            const double seconds = secondsSince(start);
            faults = std::max(faults, minorFaults() - before);
            sum = checksumOf(buffer, N);
            std::free(buffer);  // after the clock stops, outside the timed region
            return seconds;
        });
    };
    long freshFaults = 0, hugeFaults = 0;
    double freshChecksum = 0.0, hugeChecksum = 0.0;
    const Timing fresh = freshRow(false, freshFaults, freshChecksum);
    printResult("W1", "swept-batch-fresh", "points/s", static_cast<double>(N), fresh, how + ",output=fresh malloc");
    const Timing huge = freshRow(true, hugeFaults, hugeChecksum);
    printResult("W1", "swept-batch-fresh-hugepage", "points/s", static_cast<double>(N), huge,
                how + ",output=fresh malloc+madvise(MADV_HUGEPAGE) as NumPy");

    // The binding's two passes over the parameters before it evaluates
    // (python/src/arrays.cpp realArray: every value finite; curves.cpp
    // checkDomain: every value in the domain), the same loops on their own.
    const Interval domain = curve.domain();
    std::size_t refused = 0;
    const Timing passes = timeThree([&] {
        const auto start = Clock::now();
        const double* p = u.data();
        for (std::size_t i = 0; i < u.size(); ++i)
            if (!std::isfinite(p[i])) {
                ++refused;
                break;
            }
        for (std::size_t i = 0; i < u.size(); ++i)
            if (!(p[i] >= domain.lo && p[i] <= domain.hi)) {
                ++refused;
                break;
            }
        return secondsSince(start);
    });
    printResult("W1", "swept-binding-checks", "points/s", static_cast<double>(N), passes,
                "isfinite+domain passes over u,as python/src/arrays.cpp,curves.cpp");
    std::fprintf(
        stderr,
        "W1 minor page faults of one call, at most: reused output %ld, fresh malloc %ld, with MADV_HUGEPAGE %ld\n",
        reusedFaults, freshFaults, hugeFaults);
    verdict("the binding's checks accept every parameter", static_cast<double>(refused), 0.0);

    // Checks: spot samples against the direct formula, the checksum against
    // the direct formula's, and both rows against each other (bit for bit).
    const std::uint64_t full = 10'000'000;
    double worst = 0.0;
    for (std::uint64_t j : {0ull, 1234567ull, 5000000ull, 8765432ull, 9999999ull}) {
        if (N != full) j = j * (N - 1) / (full - 1);
        const double* p = out.data() + 3 * j;
        const double* d = out.data() + 3 * N + 3 * j;
        printCheck("W1", "swept-batch", "s" + std::to_string(j), {p[0], p[1], p[2], d[0], d[1], d[2]});
        Vec3 position, d1;
        w1Reference(curve.points, u[j] - 3.0, position, d1);
        for (int k = 0; k < 3; ++k) worst = std::max({worst, std::abs(p[k] - position[k]), std::abs(d[k] - d1[k])});
    }
    double expected = 0.0;
    for (std::uint64_t j = 0; j < N; ++j) {
        Vec3 position, d1;
        w1Reference(curve.points, static_cast<double>(L * j) / static_cast<double>(N - 1), position, d1);
        expected += position.x + position.y + position.z + d1.x + d1.y + d1.z;
    }
    const double relative = std::abs(checksum - expected) / std::abs(expected);
    printCheck("W1", "swept-batch", "checksum", {checksum, relative});
    std::fprintf(stderr,
                 "W1 swept-batch: median %.4f s, %.2f M points/s; swept-batch-fresh: median %.4f s; "
                 "swept-batch-fresh-hugepage: median %.4f s; the binding's checks: median %.4f s\n",
                 reused.median(), static_cast<double>(N) / reused.median() * 1e-6, fresh.median(), huge.median(),
                 passes.median());
    verdict("spot samples vs direct formula (abs)", worst, 1e-9);
    verdict("checksum vs direct formula (relative)", relative, 1e-12);
    verdict("fresh-output checksums = reused-output checksum",
            std::max(std::abs(freshChecksum - checksum), std::abs(hugeChecksum - checksum)), 0.0);
}

// ---------------------------------------------------------------------------
// W3 through an SWP model

/// The W3 model as one line of SWP text: the profile as a clamped cubic
/// bspline2 on the 11 (r, y) rows with `steps` samples per knot span, and
/// its revolution about y in `rings` steps. python_peers.py parses this
/// very text (from the CHECK line) with swept.Model.parse.
std::string w3ModelText(const std::vector<double>& rows, std::uint32_t steps, std::uint32_t rings) {
    const std::size_t count = rows.size() / 2;
    std::string text = "bspline2 profile " + std::to_string(steps) + " 3 " + std::to_string(count);
    for (std::size_t i = 0; i < count; ++i)
        text += " [" + shortestText(rows[2 * i]) + " " + shortestText(rows[2 * i + 1]) + "]";
    // Clamped knots 0,0,0,0,1,...,count-4,count-3 (x4): W3's domain [0, 8].
    const std::size_t inner = count - 4;
    text += " knots=0,0,0,0";
    for (std::size_t i = 1; i <= inner; ++i) text += "," + std::to_string(i);
    for (int i = 0; i < 4; ++i) text += "," + std::to_string(inner + 1);
    text += " srev glass " + std::to_string(rings) + " profile axis=y";
    return text;
}

void runW3(const std::string& dataDir) {
    const std::vector<double> rows = readTable(dataDir, "w3_profile.txt", 2);
    if (rows.size() < 8) fail("w3: need at least 4 profile points");
    const std::uint32_t steps = gQuick ? 25 : 250, rings = gQuick ? 200 : 2000;
    const std::string text = w3ModelText(rows, steps, rings);
    std::printf("CHECK\tW3\tswept-model\tswp\t%s\n", text.c_str());
    std::fflush(stdout);

    std::optional<SurfaceMesh<float>> mesh;
    const Timing t = timeThree([&] {
        mesh.reset();  // the previous repetition's mesh is freed untimed
        const auto start = Clock::now();
        ParseResult parsed = parseSwp(text, "<python_batch>");
        if (!parsed.model)
            fail("w3: the model does not parse: " +
                 (parsed.errors.empty() ? std::string("?") : parsed.errors.front().message));
        const std::optional<std::size_t> index = parsed.model->find("glass");
        if (!index) fail("w3: no surface 'glass'");
        mesh = buildSurface<float>(*parsed.model, *index, BuildOptions{});
        return secondsSince(start);
    });
    const Mesh& m = mesh->mesh;
    const double triangles = static_cast<double>(m.triangleCount());
    printResult("W3", "swept-model", "triangles/s", triangles, t,
                "parseSwp+buildSurface<float>(bspline2 steps=" + std::to_string(steps) + ",srev " +
                    std::to_string(rings) + ");vertices=" + std::to_string(m.positions.size()) +
                    ";bytes=" + std::to_string(m.byteSize()));
    printCheck("W3", "swept-model", "counts",
               {triangles, static_cast<double>(m.positions.size()), static_cast<double>(m.normals.size()),
                static_cast<double>(m.uvs.size()), static_cast<double>(m.byteSize())});
    // A few vertices, for the Python side to compare with its own mesh.
    for (std::size_t v : {std::size_t(0), m.positions.size() / 3, m.positions.size() / 2, m.positions.size() - 1}) {
        const glm::vec3 p = m.positions[v];
        const glm::vec3 nn = v < m.normals.size() ? m.normals[v] : glm::vec3(0.0f);
        printCheck("W3", "swept-model", "v" + std::to_string(v), {p.x, p.y, p.z, nn.x, nn.y, nn.z});
    }
    std::fprintf(stderr, "W3 swept-model: %zu triangles, %zu vertices, %zu bytes, median %.4f s, %.2f M triangles/s\n",
                 m.triangleCount(), m.positions.size(), m.byteSize(), t.median(), triangles / t.median() * 1e-6);
    const double expected = 2.0 * (8.0 * steps) * rings;
    verdict("triangle count = 2 (8 STEPS) rings", std::abs(triangles - expected), 0.0);

    // checkMemoryBudget on its own: what Surface.build runs before building.
    const ParseResult parsed = parseSwp(text, "<python_batch>");
    std::size_t diagnostics = 0;
    const Timing budget = timeThree([&] {
        const auto start = Clock::now();
        diagnostics += checkMemoryBudget(*parsed.model, "<python_batch>", BuildOptions{}).size();
        return secondsSince(start);
    });
    printResult("W3", "swept-model-budget", "calls/s", 1.0, budget, "checkMemoryBudget(model)");
    verdict("checkMemoryBudget finds the model within budget", static_cast<double>(diagnostics), 0.0);
}

}  // namespace

int main(int argc, char** argv) {
    swept::setThreadCount(1);  // one thread, as the peers are run
    const char* quick = std::getenv("PEERS_QUICK");
    gQuick = quick && std::strcmp(quick, "0") != 0 && *quick;
    bool w1 = true, w3 = true;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "--quick")
            gQuick = true;
        else if (a == "--only=W1")
            w3 = false;
        else if (a == "--only=W3")
            w1 = false;
        else {
            std::fprintf(stderr, "usage: swept-python-batch [--quick] [--only=W1|--only=W3]\n");
            return 2;
        }
    }
    const char* data = std::getenv("SWEPT_BENCH_DATA");
    const std::string dataDir = data && *data ? data : SWEPT_BENCH_DEFAULT_DATA;
    if (w1) runW1(dataDir);
    if (w3) runW3(dataDir);
    return gChecksFailed ? 1 : 0;
}
