// swept-peers: the peer workloads W1-W5 (../shared/bench/WORKLOADS.md) run
// through the swept library, printed as the peer harness's RESULT and CHECK
// lines so that swept joins the comparison of ../shared/bench/PEERS.md.
//
// Rules kept from WORKLOADS.md:
//   - the data files are the definitions; they are read with strtod (correctly
//     rounded), `#` lines skipped, the first other line is the row count;
//   - sample parameters use the exact formulas (integer numerator, one
//     division), e.g. u_j = (double)(L*j) / (double)(N-1);
//   - each workload runs 3 times in this process, the median wall time
//     (std::chrono::steady_clock) is reported with all three; one thread;
//   - reading the data and every check are outside the timed region, all
//     that the library allocates is inside it.
//
// stdout carries only the RESULT/CHECK lines; human notes (stage times,
// check verdicts) go to stderr. The exit status is 1 when a check fails, 2
// when a data file cannot be read.
//
// W1 and W2 also run OpenCASCADE (`occt`, GeomAdaptor_Curve::D1) and SISL
// (`sisl`, s1221) when this program was built with them, first, so that
// every other W1/W2 row's note carries its ratio to the `occt` row of the
// same run (vs_occt=...). `swept-batch` is the vectorized batch of
// curve/batch.h, in chunks of kBatchChunk parameters.
//
// W3 and W4: the `swept` rows rebuild one mesh in place with the library's
// *Into functions, so repetitions 2-3 reuse its arrays as the peers' harness
// reuses its output buffers; the `swept-fresh` rows allocate a new mesh in
// every repetition and pay the first touch of 192 MB each time.
//
// Environment:
//   SWEPT_BENCH_DATA        folder of the w*.txt files (default: the shared
//                           bench/data beside the source tree, set at build time)
//   PEERS_QUICK=1           shrunken sizes for debugging; RESULTs are tagged QUICK
//   SWEPT_BENCH_ONLY=W3,W5  run only the listed workloads (W5 and W5F build the W3 mesh)
//   SWEPT_BENCH_KEEP_FILES=1  keep the W5 OBJ file instead of deleting it

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <fcntl.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <sys/stat.h>
#include <unistd.h>

#include <tiny_obj_loader.h>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#if SWEPT_BENCH_HAVE_OCCT
#include <GeomAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BezierCurve.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>
#endif
#if SWEPT_BENCH_HAVE_SISL
#include <sisl.h>
#endif

#include "bench_support.h"
#include "swept/curve/batch.h"
#include "swept/curve/bspline.h"
#include "swept/curve/circle.h"
#include "swept/curve/cubic_polynomial.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/frame/rotation_minimizing.h"
#include "swept/io/atomic_file.h"
#include "swept/io/mesh_file.h"
#include "swept/io/obj.h"
#include "swept/math/parallel.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/surface/revolve.h"
#include "swept/surface/sweep.h"

#ifndef SWEPT_BENCH_DEFAULT_DATA
#define SWEPT_BENCH_DEFAULT_DATA "../shared/bench/data"
#endif
#ifndef SWEPT_BENCH_PEER_SUFFIX
#define SWEPT_BENCH_PEER_SUFFIX ""
#endif

namespace {

using namespace swept;
using bench::Clock;
using bench::secondsSince;
using bench::Timing;

// ---------------------------------------------------------------------------
// Settings, output lines, timing

struct Settings {
    std::string dataDir = SWEPT_BENCH_DEFAULT_DATA;
    bool quick = false;
    bool keepFiles = false;
    std::string only;  // comma-separated workloads, empty for all

    [[nodiscard]] bool runs(std::string_view w) const {
        if (only.empty()) return true;
        std::size_t start = 0;
        while (start <= only.size()) {
            const std::size_t end = std::min(only.find(',', start), only.size());
            if (std::string_view(only).substr(start, end - start) == w) return true;
            start = end + 1;
        }
        return false;
    }
};

bool gChecksFailed = false;

/// A peer name of this program: "swept" plus a variant, plus the build's
/// suffix (the x86-64-v2 build adds "-x86-64-v2").
std::string peerName(std::string_view variant = {}) {
    std::string name = "swept";
    if (!variant.empty()) name.append("-").append(variant);
    return name + SWEPT_BENCH_PEER_SUFFIX;
}

/// Runs `rep(r)` three times; each call returns its own timed seconds (so
/// that set-up and tear-down between repetitions stay outside).
template <class Rep>
Timing timeThree(Rep&& rep) {
    Timing t;
    for (int r = 0; r < 3; ++r) t.seconds[static_cast<std::size_t>(r)] = rep(r);
    return t;
}

/// The note column: what was run, tagged QUICK for shrunken sizes.
std::string noteColumn(const Settings& s, const std::string& how) {
    if (!s.quick) return how.empty() ? "-" : how;
    return how.empty() ? "QUICK" : "QUICK " + how;
}

/// RESULT <W> <peer> <unit> <rate at median> <median s> <t1,t2,t3> <work> <note>
void printResult(const Settings& s, std::string_view w, const std::string& peer, std::string_view unit, double work,
                 const Timing& t, const std::string& how) {
    const double median = t.median();
    std::printf("RESULT\t%.*s\t%s\t%.*s\t%.6f\t%.9f\t%.9f,%.9f,%.9f\t%.15g\t%s\n", int(w.size()), w.data(),
                peer.c_str(), int(unit.size()), unit.data(), work / median, median, t.seconds[0], t.seconds[1],
                t.seconds[2], work, noteColumn(s, how).c_str());
    std::fflush(stdout);
}

/// CHECK <W> <peer> <key> <values...>; `digits` significant digits read
/// back to the same number (17 for doubles, 9 for floats).
void printCheck(std::string_view w, const std::string& peer, const std::string& key, const std::vector<double>& values,
                int digits = 17) {
    std::printf("CHECK\t%.*s\t%s\t%s", int(w.size()), w.data(), peer.c_str(), key.c_str());
    for (double v : values) std::printf("\t%.*g", digits, v);
    std::printf("\n");
    std::fflush(stdout);
}

/// A line for people, on stderr.
void note(const char* format, ...) __attribute__((format(printf, 1, 2)));
void note(const char* format, ...) {
    va_list args;
    va_start(args, format);
    std::vfprintf(stderr, format, args);
    va_end(args);
}

/// Reports a check on stderr and remembers a failure.
void verdict(std::string_view what, double error, double limit) {
    const bool ok = error <= limit;
    if (!ok) gChecksFailed = true;
    note("  check %-44.*s max error %.3g (limit %.3g) %s\n", int(what.size()), what.data(), error, limit,
         ok ? "ok" : "FAIL");
}

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "swept-peers: %s\n", message.c_str());
    std::exit(2);
}

// ---------------------------------------------------------------------------
// Data files

/// The rows of a workload data file (bench::readTable), or the program ends.
std::vector<double> readTable(const Settings& s, const char* name, std::size_t cols) {
    std::string error;
    std::optional<std::vector<double>> values = bench::readTable(s.dataDir + "/" + name, cols, error);
    if (!values) fail(error);
    return std::move(*values);
}

std::vector<Point3> readPoints3(const Settings& s, const char* name) {
    const std::vector<double> v = readTable(s, name, 3);
    std::vector<Point3> points(v.size() / 3);
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    return points;
}

// ---------------------------------------------------------------------------
// Independent references, written from the formulas of WORKLOADS.md (not
// with the library), used only by the checks.

/// A point of a curve with its first two derivatives (d2 where needed).
struct PointAndDerivative {
    Point3 position{0.0};
    Vec3 d1{0.0};
    Vec3 d2{0.0};
};

/// Uniform cubic B-spline segment on Q0..Q3 at t in [0, 1] with the basis
/// (1-t)^3/6, (3t^3-6t^2+4)/6, (-3t^3+3t^2+3t+1)/6, t^3/6, and its first
/// two derivatives.

PointAndDerivative uniformBSplineBasis(const Point3& q0, const Point3& q1, const Point3& q2, const Point3& q3,
                                       double t) {
    const double s = 1.0 - t, t2 = t * t, t3 = t2 * t;
    const double b0 = s * s * s / 6.0, b1 = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0,
                 b2 = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0, b3 = t3 / 6.0;
    const double d0 = -0.5 * s * s, d1 = 1.5 * t2 - 2.0 * t, d2 = -1.5 * t2 + t + 0.5, d3 = 0.5 * t2;
    const double e0 = s, e1 = 3.0 * t - 2.0, e2 = -3.0 * t + 1.0, e3 = t;
    return {b0 * q0 + b1 * q1 + b2 * q2 + b3 * q3, d0 * q0 + d1 * q1 + d2 * q2 + d3 * q3,
            e0 * q0 + e1 * q1 + e2 * q2 + e3 * q3};
}

/// W1's curve at u in [0, n-3]: k = min(floor(u), n-4), t = u - k.
PointAndDerivative w1Reference(const std::vector<Point3>& P, double u) {
    const std::size_t k = std::min(static_cast<std::size_t>(std::floor(u)), P.size() - 4);
    return uniformBSplineBasis(P[k], P[k + 1], P[k + 2], P[k + 3], u - static_cast<double>(k));
}

/// W2's curve at u in [0, 1000]: Bernstein form of segment k = min(floor(u), 999).
PointAndDerivative w2Reference(const std::vector<Point3>& P, double u) {
    const std::size_t pieces = (P.size() - 1) / 3;
    const std::size_t k = std::min(static_cast<std::size_t>(std::floor(u)), pieces - 1);
    const double t = u - static_cast<double>(k), s = 1.0 - t;
    const Point3* q = &P[3 * k];
    return {s * s * s * q[0] + 3.0 * t * s * s * q[1] + 3.0 * t * t * s * q[2] + t * t * t * q[3],
            3.0 * (s * s * (q[1] - q[0]) + 2.0 * t * s * (q[2] - q[1]) + t * t * (q[3] - q[2])), Vec3{0.0}};
}

/// W4's closed path at u in [0, n): segment k uses P[k..k+3 mod n].
PointAndDerivative w4Reference(const std::vector<Point3>& P, double u) {
    const double n = static_cast<double>(P.size());
    u -= n * std::floor(u / n);
    const std::size_t k = std::min(static_cast<std::size_t>(std::floor(u)), P.size() - 1);
    const std::size_t m = P.size();
    return uniformBSplineBasis(P[k], P[(k + 1) % m], P[(k + 2) % m], P[(k + 3) % m], u - static_cast<double>(k));
}

/// De Boor's algorithm (repeated knot insertion; Piegl & Tiller, The NURBS
/// Book, ch. 5) for a 2D B-spline of degree p at u in [U[p], U[m-p]].
Point2 deBoor(int p, const std::vector<double>& U, const std::vector<Point2>& P, double u) {
    const std::size_t pp = static_cast<std::size_t>(p);
    const std::size_t n = P.size() - 1;
    std::size_t k = pp;  // U[k] <= u < U[k+1], the last non-empty span at the end
    while (k < n && U[k + 1] <= u) ++k;
    std::vector<Point2> d(pp + 1);
    for (std::size_t j = 0; j <= pp; ++j) d[j] = P[j + k - pp];
    for (std::size_t r = 1; r <= pp; ++r)
        for (std::size_t j = pp; j >= r; --j) {
            const std::size_t i = j + k - pp;
            const double alpha = (u - U[i]) / (U[i + pp + 1 - r] - U[i]);
            d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
        }
    return d[pp];
}

/// The W3 profile (r(s), y(s)), a clamped cubic, and its derivative, by de
/// Boor on the curve and on its derivative curve: degree p-1 = 2, knots
/// U[1..m-1], control points p (P[i+1] - P[i]) / (U[i+p+1] - U[i+1])
/// (The NURBS Book, §3.3).
struct ProfileReference {
    std::vector<double> U, dU;
    std::vector<Point2> P, dP;

    ProfileReference(std::vector<double> knots, std::vector<Point2> points)
        : U(std::move(knots)), P(std::move(points)) {
        dU.assign(U.begin() + 1, U.end() - 1);
        for (std::size_t i = 0; i + 1 < P.size(); ++i) dP.push_back(3.0 * (P[i + 1] - P[i]) / (U[i + 4] - U[i + 1]));
    }
    [[nodiscard]] Point2 position(double s) const { return deBoor(3, U, P, s); }
    [[nodiscard]] Vec2 derivative(double s) const { return deBoor(2, dU, dP, s); }
};

// ---------------------------------------------------------------------------
// W1, W2: sampling a cubic spline, position and derivative into a checksum

/// Folds C(u_j) and C'(u_j) of N samples u_j = (L*j)/(N-1) into
/// sum(x+y+z+dx+dy+dz), in sample order; `eval(u)` gives {position, d1}.
template <class Eval>
double foldSamples(std::uint64_t N, std::uint64_t L, Eval&& eval) {
    const double denominator = static_cast<double>(N - 1);
    double checksum = 0.0;
    for (std::uint64_t j = 0; j < N; ++j) {
        const double u = static_cast<double>(L * j) / denominator;
        const PointAndDerivative s = eval(u);
        checksum += s.position.x + s.position.y + s.position.z + s.d1.x + s.d1.y + s.d1.z;
    }
    return checksum;
}

/// The spot samples of W1/W2 (full size), scaled to N for QUICK runs.
std::vector<std::uint64_t> spotSamples(std::uint64_t N) {
    const std::uint64_t full = 10'000'000;
    std::vector<std::uint64_t> j{0, 1234567, 5000000, 8765432, 9999999};
    if (N != full)
        for (auto& x : j) x = x * (N - 1) / (full - 1);
    return j;
}

/// The rate of the `occt` row of the workload being run (points/s), 0 when
/// there is none (yet): the other rows put their ratio to it in the note.
double gOcctRate = 0.0;

/// One RESULT row of W1/W2 and its CHECK lines. Timed: `run()`, which makes
/// the curve from the control points and folds the N samples (position and
/// first derivative) into the checksum it returns. `spot(u)` evaluates one
/// sample the same way, for the checks.
template <class Run, class Spot>
void reportSplineRow(const Settings& s, std::string_view w, const std::string& peer, const std::string& how,
                     std::uint64_t N, std::uint64_t L, const std::vector<Point3>& P,
                     PointAndDerivative (*reference)(const std::vector<Point3>&, double), Run&& run, Spot&& spot) {
    double checksum = 0.0;
    const Timing t = timeThree([&](int) {
        const auto start = Clock::now();
        checksum = run();
        return secondsSince(start);
    });
    const double rate = static_cast<double>(N) / t.median();
    std::string column = how;
    if (peer == "occt") {
        gOcctRate = rate;
    } else if (gOcctRate > 0.0) {
        char ratio[32];
        std::snprintf(ratio, sizeof ratio, " vs_occt=%.1f", rate / gOcctRate);
        column += ratio;
    }
    printResult(s, w, peer, "points/s", static_cast<double>(N), t, column);

    // Spot checks against the direct formula, then the checksum of the
    // direct formula over all samples.
    double worst = 0.0;
    for (std::uint64_t j : spotSamples(N)) {
        const double u = static_cast<double>(L * j) / static_cast<double>(N - 1);
        const PointAndDerivative a = spot(u), b = reference(P, u);
        printCheck(w, peer, "s" + std::to_string(j),
                   {a.position.x, a.position.y, a.position.z, a.d1.x, a.d1.y, a.d1.z});
        worst = std::max({worst, maxAbs(a.position - b.position), maxAbs(a.d1 - b.d1)});
    }
    const double expected = foldSamples(N, L, [&](double u) { return reference(P, u); });
    const double relative = std::abs(checksum - expected) / std::abs(expected);
    printCheck(w, peer, "checksum", {checksum, relative});
    note("%.*s %s: median %.4f s, %.2f M points/s\n", int(w.size()), w.data(), peer.c_str(), t.median(), rate * 1e-6);
    verdict("spot samples vs direct formula (abs)", worst, 1e-9);
    verdict("checksum vs direct formula (relative)", relative, 1e-12);
}

/// reportSplineRow for a peer that evaluates one sample at a time: timed,
/// `build()` (the curve from the control points) and the N samples of
/// `eval(curve, u)` folded into the checksum.
template <class Build, class Eval>
void reportSpline(const Settings& s, std::string_view w, const std::string& peer, const std::string& how,
                  std::uint64_t N, std::uint64_t L, const std::vector<Point3>& P,
                  PointAndDerivative (*reference)(const std::vector<Point3>&, double), Build&& build, Eval&& eval) {
    const auto spotCurve = build();
    reportSplineRow(
        s, w, peer, how, N, L, P, reference,
        [&] {
            const auto curve = build();
            return foldSamples(N, L, [&](double u) { return eval(curve, u); });
        },
        [&](double u) { return eval(spotCurve, u); });
}

/// A piecewise cubic with the power form of each piece (the matrix form of
/// curve/cubic_polynomial.h): PiecewiseCubic::locate picks the piece,
/// CubicPolynomial evaluates point and derivative by Horner's rule.
struct PowerForm {
    PiecewiseCubic curve;
    std::vector<CubicPolynomial> pieces;

    explicit PowerForm(PiecewiseCubic c) : curve(std::move(c)) {
        pieces.reserve(curve.pieces.size());
        for (const auto& piece : curve.pieces) pieces.push_back(toPolynomial(piece));
    }
    [[nodiscard]] PointAndDerivative eval(double u) const {
        const PieceParam at = curve.locate(u);
        const CubicPolynomial& c = pieces[at.piece];
        return {c.eval(at.t), c.derivative(at.t), Vec3{0.0}};
    }
};

/// The two rows common to W1 and W2: the power form (`swept`) and
/// PiecewiseCubic::eval/derivative, de Casteljau on the piece and on its
/// hodograph (`swept-piecewise`). `build` makes the library's curve.
template <class Build>
void reportPiecewise(const Settings& s, std::string_view w, std::uint64_t N, std::uint64_t L,
                     const std::vector<Point3>& P, PointAndDerivative (*reference)(const std::vector<Point3>&, double),
                     Build&& build, const std::string& buildName) {
    reportSpline(
        s, w, peerName(), buildName + "+toPolynomial:CubicPolynomial::eval,derivative", N, L, P, reference,
        [&] { return PowerForm(build()); }, [](const PowerForm& c, double u) { return c.eval(u); });
    reportSpline(s, w, peerName("piecewise"), buildName + ":PiecewiseCubic::eval,derivative", N, L, P, reference, build,
                 [](const PiecewiseCubic& c, double u) {
                     return PointAndDerivative{c.eval(u), c.derivative(u), Vec3{0.0}};
                 });
}

/// u_j = (L j) / (N - 1) for j = j0 .. j0 + count - 1, WORKLOADS.md's
/// formula to the bit: L j is below 2^53 (runSplineBatch checks it), so it
/// is exact both as the integer converted to double and as the double
/// product L (j0 + i) computed here, and the one division is the same IEEE
/// division. Written so that the compiler vectorizes it (a clone per
/// instruction set, picked at load time), as the divisions would otherwise
/// take about as long as the evaluation.
__attribute__((target_clones("avx512f", "avx2", "default"))) void openParameters(double* u, std::uint64_t j0, int count,
                                                                                 double L, double denominator) {
    const double first = static_cast<double>(j0);
    for (int i = 0; i < count; ++i) u[i] = (L * (first + static_cast<double>(i))) / denominator;
}

/// Parameters per call of the batch: few enough that they and the six
/// output arrays (28 KiB) stay in a 32 KiB L1 data cache, enough that the
/// call costs nothing; a multiple of 8 (see kPartialSums).
constexpr std::size_t kBatchChunk = 512;
/// The `swept-batch-sum8` row's partial sums of the checksum.
constexpr std::size_t kPartialSums = 8;

/// The `swept-batch` row: the power form made once per repetition
/// (powerFormOf), then the samples in chunks of kBatchChunk: the
/// parameters by the exact formula, evaluateBatch (order 1, 3D, planar,
/// ascending), and each sample's x + y + z + dx + dy + dz added to the
/// checksum in sample order, as foldSamples adds them, so that the checksum
/// is the `swept` row's to the bit when the values are. That order makes
/// the fold one chain of N dependent additions (N times the add latency,
/// 2 to 4 cycles), as long as the rest of the work together.
///
/// With `inOrder` false (the `swept-batch-sum8` row) sample j goes to
/// partial sum j mod kPartialSums instead and the partial sums are added at
/// the end: the same checksum to rounding (the relative check, 1e-12),
/// not a running sum in sample order as WORKLOADS.md says, shown for what
/// the evaluation itself costs.
template <class Build>
void reportSplineBatch(const Settings& s, std::string_view w, std::uint64_t N, std::uint64_t L,
                       const std::vector<Point3>& P,
                       PointAndDerivative (*reference)(const std::vector<Point3>&, double), Build&& build,
                       const std::string& buildName, bool inOrder) {
    if (static_cast<double>(L) * static_cast<double>(N - 1) >= 0x1p53) fail("batch: L (N - 1) is not below 2^53");
    BatchOptions options;
    options.order = 1;
    options.dims = 3;
    options.layout = BatchLayout::Planar;
    options.ascending = true;
    std::vector<double> u(kBatchChunk), out(kBatchChunk * 6);  // the harness's buffers, reused
    const double denominator = static_cast<double>(N - 1);
    auto run = [&] {
        const PiecewisePowerForm form = powerFormOf(build());
        double checksum = 0.0;
        std::array<double, kPartialSums> partial{};
        for (std::uint64_t j0 = 0; j0 < N; j0 += kBatchChunk) {
            const std::size_t m = static_cast<std::size_t>(std::min<std::uint64_t>(kBatchChunk, N - j0));
            openParameters(u.data(), j0, static_cast<int>(m), static_cast<double>(L), denominator);
            evaluateBatch(form, Span<const double>(u.data(), m), options, out.data());
            const double *x = out.data(), *y = x + m, *z = y + m, *dx = z + m, *dy = dx + m, *dz = dy + m;
            if (inOrder) {
                for (std::size_t i = 0; i < m; ++i) checksum += x[i] + y[i] + z[i] + dx[i] + dy[i] + dz[i];
            } else {
                std::size_t i = 0;
                for (; i + kPartialSums <= m; i += kPartialSums)
                    for (std::size_t l = 0; l < kPartialSums; ++l)
                        partial[l] += x[i + l] + y[i + l] + z[i + l] + dx[i + l] + dy[i + l] + dz[i + l];
                for (; i < m; ++i) partial[i % kPartialSums] += x[i] + y[i] + z[i] + dx[i] + dy[i] + dz[i];
            }
        }
        for (double p : partial) checksum += p;
        return checksum;
    };
    const PiecewisePowerForm spotForm = powerFormOf(build());
    auto spot = [&](double at) {
        double v[6];
        evaluateBatch(spotForm, Span<const double>(&at, 1), options, v);
        return PointAndDerivative{Point3{v[0], v[1], v[2]}, Vec3{v[3], v[4], v[5]}, Vec3{0.0}};
    };
    reportSplineRow(s, w, peerName(inOrder ? "batch" : "batch-sum8"),
                    buildName +
                        "+powerFormOf:evaluateBatch(order=1,planar,ascending),chunk=" + std::to_string(kBatchChunk) +
                        ",target=" + batchTarget() + (inOrder ? "" : ",checksum_by_8_partial_sums"),
                    N, L, P, reference, run, spot);
}

#if SWEPT_BENCH_HAVE_OCCT
/// OCCT's poles from swept's points (1-based arrays).
TColgp_Array1OfPnt occtPoles(const Point3* p, int count) {
    TColgp_Array1OfPnt poles(1, count);
    for (int i = 0; i < count; ++i) poles.SetValue(i + 1, gp_Pnt(p[i].x, p[i].y, p[i].z));
    return poles;
}

/// A cubic Geom_BSplineCurve on `points` with the distinct knots 0, 1, ...
/// (`knots` of them), each of multiplicity `interior` except the two ends,
/// which have `ends`.
Handle(Geom_BSplineCurve) occtCubic(const std::vector<Point3>& points, int knots, int ends, int interior) {
    TColStd_Array1OfReal U(1, knots);
    TColStd_Array1OfInteger M(1, knots);
    for (int i = 1; i <= knots; ++i) {
        U.SetValue(i, static_cast<double>(i - 1));
        M.SetValue(i, i == 1 || i == knots ? ends : interior);
    }
    return new Geom_BSplineCurve(occtPoles(points.data(), static_cast<int>(points.size())), U, M, 3);
}

PointAndDerivative occtD1(const GeomAdaptor_Curve& c, double u) {
    gp_Pnt p;
    gp_Vec v;
    c.D1(u, p, v);
    return {Point3{p.X(), p.Y(), p.Z()}, Vec3{v.X(), v.Y(), v.Z()}, Vec3{0.0}};
}
#endif

#if SWEPT_BENCH_HAVE_SISL
/// A SISL curve (copied arrays) of order 4 with these knots and points; s1221
/// evaluates it, `left` is its span hint kept from one call to the next.
struct SislCubic {
    SISLCurve* curve = nullptr;
    mutable int left = 0;

    SislCubic(const std::vector<double>& knots, const std::vector<Point3>& points) {
        std::vector<double> U(knots), coef;
        for (const Point3& p : points) coef.insert(coef.end(), {p.x, p.y, p.z});
        curve = newCurve(static_cast<int>(points.size()), 4, U.data(), coef.data(), 1, 3, 1);
    }
    SislCubic(SislCubic&& other) noexcept : curve(other.curve), left(other.left) { other.curve = nullptr; }
    SislCubic(const SislCubic&) = delete;
    SislCubic& operator=(const SislCubic&) = delete;
    SislCubic& operator=(SislCubic&&) = delete;
    ~SislCubic() {
        if (curve) freeCurve(curve);
    }
    [[nodiscard]] PointAndDerivative eval(double u) const {
        double e[6];
        int status = 0;
        s1221(curve, 1, u, &left, e, &status);
        if (status < 0) fail("sisl: s1221 failed with status " + std::to_string(status));
        return {Point3{e[0], e[1], e[2]}, Vec3{e[3], e[4], e[5]}, Vec3{0.0}};
    }
};
#endif

/// The peers in this process: OpenCASCADE through GeomAdaptor_Curve::D1 on
/// the Geom_BSplineCurve of `multiplicity`-fold interior knots 0, 1, ...,
/// `knots` - 1 (ends `ends`-fold) at u + `shift`, and SISL's s1221 on the
/// same knots, when the program was built with them. The `occt` row comes
/// first: every later row of the workload prints its ratio to it.
void reportOracles(const Settings& s, std::string_view w, std::uint64_t N, std::uint64_t L,
                   const std::vector<Point3>& P, PointAndDerivative (*reference)(const std::vector<Point3>&, double),
                   int knots, int ends, int multiplicity, double shift, const std::string& knotsName) {
#if SWEPT_BENCH_HAVE_OCCT
    reportSpline(
        s, w, "occt",
        "Geom_BSplineCurve(" + knotsName + ")+GeomAdaptor_Curve::D1(u+" + std::to_string(int(shift)) + ")", N, L, P,
        reference,
        [&] {
            const Handle(GeomAdaptor_Curve) c = new GeomAdaptor_Curve(occtCubic(P, knots, ends, multiplicity));
            return c;
        },
        [shift](const Handle(GeomAdaptor_Curve) & c, double u) { return occtD1(*c, u + shift); });
#endif
#if SWEPT_BENCH_HAVE_SISL
    std::vector<double> U;
    for (int i = 0; i < knots; ++i)
        for (int m = 0; m < (i == 0 || i == knots - 1 ? ends : multiplicity); ++m) U.push_back(static_cast<double>(i));
    reportSpline(
        s, w, "sisl", "newCurve(" + knotsName + ")+s1221(der=1,u+" + std::to_string(int(shift)) + ")", N, L, P,
        reference, [&] { return SislCubic(U, P); },
        [shift](const SislCubic& c, double u) { return c.eval(u + shift); });
#endif
#if !SWEPT_BENCH_HAVE_OCCT && !SWEPT_BENCH_HAVE_SISL
    (void)s, (void)w, (void)N, (void)L, (void)P, (void)reference, (void)knots, (void)ends, (void)multiplicity,
        (void)shift, (void)knotsName;
#endif
}

void runW1(const Settings& s) {
    const std::vector<Point3> P = readPoints3(s, "w1_bspline_ctrl.txt");
    if (P.size() < 4) fail("w1: need at least 4 control points");
    const std::uint64_t N = s.quick ? 100'000 : 10'000'000;
    const std::uint64_t L = P.size() - 3;  // u in [0, n-3]
    // The general B-spline peers: knots 0, 1, ..., n+3, parameter u + 3.
    gOcctRate = 0.0;
    reportOracles(s, "W1", N, L, P, w1Reference, static_cast<int>(P.size()) + 4, 1, 1, 3.0, "knots=0..n+3");

    auto bspline = [&P] { return *uniformCubicBSpline(P); };
    reportPiecewise(s, "W1", N, L, P, w1Reference, bspline, "uniformCubicBSpline");
    reportSplineBatch(s, "W1", N, L, P, w1Reference, bspline, "uniformCubicBSpline", true);
    reportSplineBatch(s, "W1", N, L, P, w1Reference, bspline, "uniformCubicBSpline", false);

    // The general B-spline of WORKLOADS.md: knots 0, 1, ..., n+3, parameter u + 3.
    auto general = [&P] {
        BSpline c;
        c.degree = 3;
        c.points = P;
        for (std::size_t i = 0; i < P.size() + 4; ++i) c.knots.push_back(static_cast<double>(i));
        return c;
    };
    if (validate(general()) != BSplineError::None) fail("w1: invalid general B-spline");
    reportSpline(s, "W1", peerName("bspline"), "BSpline:evalWithDerivatives(u+3),knots=0..n+3", N, L, P, w1Reference,
                 general, [](const BSpline& c, double u) {
                     const Jet d = evalWithDerivatives(c, u + 3.0);
                     return PointAndDerivative{d.position, d.d1, d.d2};
                 });

    // The same B-spline through the vectorized evaluateBatch (what
    // Curve.evaluate runs for a BSpline), in chunks of kBatchChunk
    // parameters u + 3, interleaved output, folded in sample order.
    std::vector<double> u(kBatchChunk), out(kBatchChunk * 6);
    const double denominator = static_cast<double>(N - 1);
    auto run = [&] {
        const BSpline c = general();
        double checksum = 0.0;
        for (std::uint64_t j0 = 0; j0 < N; j0 += kBatchChunk) {
            const std::size_t m = static_cast<std::size_t>(std::min<std::uint64_t>(kBatchChunk, N - j0));
            openParameters(u.data(), j0, static_cast<int>(m), static_cast<double>(L), denominator);
            for (std::size_t i = 0; i < m; ++i) u[i] += 3.0;
            evaluateBatch(c, Span<const double>(u.data(), m), 1, 3, out.data());
            const double *v = out.data(), *dv = v + 3 * m;
            for (std::size_t i = 0; i < m; ++i)
                checksum += v[3 * i] + v[3 * i + 1] + v[3 * i + 2] + dv[3 * i] + dv[3 * i + 1] + dv[3 * i + 2];
        }
        return checksum;
    };
    const BSpline spotCurve = general();
    auto spot = [&](double at) {
        const double shifted = at + 3.0;
        double v[6];
        evaluateBatch(spotCurve, Span<const double>(&shifted, 1), 1, 3, v);
        return PointAndDerivative{Point3{v[0], v[1], v[2]}, Vec3{v[3], v[4], v[5]}, Vec3{0.0}};
    };
    reportSplineRow(s, "W1", peerName("bspline-batch"),
                    "BSpline:evaluateBatch(u+3,order=1,dims=3),knots=0..n+3,chunk=" + std::to_string(kBatchChunk) +
                        ",target=" + batchTarget(),
                    N, L, P, w1Reference, run, spot);
}

void runW2(const Settings& s) {
    const std::vector<Point3> P = readPoints3(s, "w2_bezier_ctrl.txt");
    if (P.size() < 4 || (P.size() - 1) % 3 != 0) fail("w2: need 3k+1 control points");
    const std::uint64_t N = s.quick ? 100'000 : 10'000'000;
    const std::uint64_t L = (P.size() - 1) / 3;  // u in [0, pieces]
    // The chain as one B-spline: knots 0, 1, ..., pieces, the ends 4-fold,
    // the joints 3-fold (the Bézier pieces exactly), parameter u itself.
    gOcctRate = 0.0;
    reportOracles(s, "W2", N, L, P, w2Reference, static_cast<int>(L) + 1, 4, 3, 0.0, "knots=0..pieces,mult=4,3..3,4");
#if SWEPT_BENCH_HAVE_OCCT
    // And as a Geom_BezierCurve per piece, the piece and t found here.
    reportSpline(
        s, "W2", "occt-bezier", "Geom_BezierCurve+GeomAdaptor_Curve::D1(t) per piece", N, L, P, w2Reference,
        [&] {
            std::vector<Handle(GeomAdaptor_Curve)> pieces;
            for (std::size_t k = 0; k < L; ++k)
                pieces.push_back(new GeomAdaptor_Curve(new Geom_BezierCurve(occtPoles(&P[3 * k], 4))));
            return pieces;
        },
        [](const std::vector<Handle(GeomAdaptor_Curve)>& pieces, double u) {
            const std::size_t k = std::min(static_cast<std::size_t>(std::floor(u)), pieces.size() - 1);
            return occtD1(*pieces[k], u - static_cast<double>(k));
        });
#endif
    auto bezier = [&P] { return *piecewiseBezier(P); };
    reportPiecewise(s, "W2", N, L, P, w2Reference, bezier, "piecewiseBezier");
    reportSplineBatch(s, "W2", N, L, P, w2Reference, bezier, "piecewiseBezier", true);
    reportSplineBatch(s, "W2", N, L, P, w2Reference, bezier, "piecewiseBezier", false);
}

// ---------------------------------------------------------------------------
// W3: surface of revolution

struct W3Sizes {
    std::uint32_t profileSamples = 2000;  // NP
    std::uint32_t angles = 2000;          // NA
};

W3Sizes w3Sizes(const Settings& s) { return s.quick ? W3Sizes{200, 200} : W3Sizes{}; }

/// Times of the stages of one build, for the notes on stderr.
struct Stages {
    std::vector<std::pair<const char*, double>> seconds;
    Clock::time_point last = Clock::now();
    void mark(const char* stage) {
        const auto now = Clock::now();
        seconds.emplace_back(stage, std::chrono::duration<double>(now - last).count());
        last = now;
    }
};

void noteStages(const char* w, const std::vector<Stages>& reps) {
    // The stages of the median repetition by total time.
    std::vector<std::size_t> order(reps.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    auto total = [&](std::size_t r) {
        double t = 0.0;
        for (const auto& st : reps[r].seconds) t += st.second;
        return t;
    };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return total(a) < total(b); });
    const Stages& median = reps[order[order.size() / 2]];
    note("%s stages of the median repetition:", w);
    for (const auto& st : median.seconds) note("  %s %.4f s", st.first, st.second);
    note("\n");
}

/// The W3 profile curve: clamped cubic B-spline on the (r, y) rows, knots
/// 0,0,0,0,1,...,7,8,8,8,8 (for 11 points).
BSpline w3Curve(const std::vector<double>& rows) {
    BSpline c;
    c.degree = 3;
    for (std::size_t i = 0; i < rows.size() / 2; ++i) c.points.push_back({rows[2 * i], rows[2 * i + 1], 0.0});
    const std::size_t inner = c.points.size() - 4;  // knots 1 .. inner
    for (int i = 0; i < 4; ++i) c.knots.push_back(0.0);
    for (std::size_t i = 1; i <= inner; ++i) c.knots.push_back(static_cast<double>(i));
    for (int i = 0; i < 4; ++i) c.knots.push_back(static_cast<double>(inner + 1));
    if (validate(c) != BSplineError::None) fail("w3: invalid profile B-spline");
    return c;
}

/// W3 from control points to finished arrays (the timed work): NP profile
/// samples s_i = (L*i)/(NP-1) by evalWithDerivatives, then revolveProfile
/// about y in NA steps into float positions, normals and uint32 indices.
void buildW3(const BSpline& curve, const W3Sizes& size, Stages& stages, bool fresh, SurfaceMesh<float>& mesh) {
    const double L = curve.domain().hi;  // 8; the domain starts at 0
    const auto Lint = static_cast<std::uint64_t>(L);
    double extent = 0.0;
    for (const Point3& p : curve.points) extent = std::max(extent, maxAbs(p));
    const double zero = 1e-12 * extent;

    std::vector<CurveSample> profile(size.profileSamples);
    for (std::uint32_t i = 0; i < size.profileSamples; ++i)
        profile[i] = bench::exactSample(
            curve, static_cast<double>(Lint * i) / static_cast<double>(size.profileSamples - 1), zero);
    stages.mark("profile");

    RevolveParams params;
    params.steps = size.angles;
    params.axis = Axis::Y;
    params.convention = Convention::Swept;
    params.uvs = false;
    if (fresh)
        mesh = revolveProfile<float>(profile, params);
    else
        revolveProfileInto<float>(profile, params, mesh);
    stages.mark("revolveProfile");
}

/// Runs W3 as `peer` and returns its mesh (for W5). `fresh`: a new mesh per
/// repetition (revolveProfile), else one mesh rebuilt in place
/// (revolveProfileInto), as the harness reuses its output buffers.
SurfaceMesh<float> runW3(const Settings& s, const std::string& peer, bool fresh, bool report) {
    const std::vector<double> rows = readTable(s, "w3_profile.txt", 2);
    const BSpline curve = w3Curve(rows);
    const W3Sizes size = w3Sizes(s);

    std::optional<SurfaceMesh<float>> result;
    std::vector<Stages> stages(3);
    const Timing t = timeThree([&](int r) {
        if (fresh || !result) result.emplace();  // a fresh mesh is made (and the old one freed) untimed
        stages[static_cast<std::size_t>(r)] = Stages{};
        const auto start = Clock::now();
        buildW3(curve, size, stages[static_cast<std::size_t>(r)], fresh, *result);
        return secondsSince(start);
    });
    const Mesh& mesh = result->mesh;
    const std::size_t NP = size.profileSamples, NA = size.angles;
    if (mesh.positions.size() != NP * NA || mesh.normals.size() != NP * NA || !mesh.normalIndices.empty())
        fail("w3: expected " + std::to_string(NP * NA) + " vertices with one normal each, found " +
             std::to_string(mesh.positions.size()) + " positions and " + std::to_string(mesh.normals.size()) +
             " normals");
    if (!report) return std::move(*result);

    const double triangles = static_cast<double>(mesh.triangleCount());
    printResult(s, "W3", peer, "triangles/s", triangles, t,
                std::string("BSpline:evalWithDerivatives+") + (fresh ? "revolveProfile" : "revolveProfileInto") +
                    "<float>;bytes=" + std::to_string(mesh.byteSize()));
    note("W3 %s: %zu triangles, %zu bytes, median %.4f s, %.2f M triangles/s\n", peer.c_str(), mesh.triangleCount(),
         mesh.byteSize(), t.median(), triangles / t.median() * 1e-6);
    noteStages("W3", stages);

    // Vertex (i, k) of W3 (index i*NA + k) is ring k, profile point i in the
    // library's ring-major order (no poles, no merged samples here).
    auto libraryIndex = [&](std::size_t i, std::size_t k) { return k * NP + i; };
    std::vector<Point2> points;
    for (std::size_t i = 0; i < rows.size() / 2; ++i) points.push_back({rows[2 * i], rows[2 * i + 1]});
    const ProfileReference reference(curve.knots, points);
    const std::array<std::pair<std::size_t, std::size_t>, 5> spots{
        {{0, 0}, {NP / 3, NA / 7}, {NP / 2, NA / 2}, {7 * NP / 10, 3 * NA / 4}, {NP - 1, NA - 1}}};
    double radiusError = 0.0, heightError = 0.0, normalAngle = 0.0;
    for (const auto& [i, k] : spots) {
        const glm::vec3 p = mesh.positions[libraryIndex(i, k)];
        const glm::vec3 n = mesh.normals[libraryIndex(i, k)];
        printCheck("W3", peer, "v" + std::to_string(i) + "_" + std::to_string(k), {p.x, p.y, p.z, n.x, n.y, n.z}, 9);
        // Distance from the axis and height against (r_i, y_i); the normal's
        // meridian components (radial, axial) against n2 = (y', -r')/|.|.
        const double si =
            static_cast<double>(static_cast<std::uint64_t>(curve.domain().hi) * i) / static_cast<double>(NP - 1);
        const Point2 ry = reference.position(si);
        const Vec2 dry = reference.derivative(si);
        const Vec2 n2 = glm::normalize(Vec2{dry.y, -dry.x});
        const double rho = std::hypot(double(p.x), double(p.z));
        const Vec2 radial{p.x / rho, -p.z / rho};  // (cos θ, sin θ) of the vertex
        const Vec2 meridian{n.x * radial.x - n.z * radial.y, n.y};
        const double across = n.x * -radial.y - n.z * radial.x;  // out of the meridian plane
        radiusError = std::max(radiusError, std::abs(rho - ry.x));
        heightError = std::max(heightError, std::abs(double(p.y) - ry.y));
        const double angle =
            std::atan2(std::abs(meridian.x * n2.y - meridian.y * n2.x) + std::abs(across), glm::dot(meridian, n2));
        normalAngle = std::max(normalAngle, angle);
    }
    verdict("spot vertices: distance from y axis = r_i", radiusError, 1e-6);
    verdict("spot vertices: height = y_i", heightError, 1e-6);
    verdict("spot normals: angle to (y', -r') (rad)", normalAngle, 1e-5);
    verdict("triangle count = 2 (NP-1) NA", std::abs(triangles - 2.0 * double(NP - 1) * double(NA)), 0.0);
    return std::move(*result);
}

// ---------------------------------------------------------------------------
// W4: closed tube

struct W4Sizes {
    std::uint32_t stepsPerPiece = 80;     // NP = 50 pieces x 80 steps = 4000
    std::uint32_t profileSamples = 1000;  // NC
    double rho = 0.15;
};

/// The coordinate axis along which t has its smallest |component| (ties:
/// the first), W4's rule for the first normal.
Vec3 smallestComponentAxis(const Vec3& t) {
    const Vec3 a = glm::abs(t);
    if (a.x <= a.y && a.x <= a.z) return {1.0, 0.0, 0.0};
    if (a.y <= a.z) return {0.0, 1.0, 0.0};
    return {0.0, 0.0, 1.0};
}

/// W4 from control points to finished arrays (the timed work): the closed
/// uniform cubic B-spline (the points plus the first three again), sampled at
/// 80 steps a piece (4001 samples, the last equal to the first), RMF frames
/// from W4's first normal, a circle of NC samples, and sweepAlong, which
/// welds both closed seams.
void buildW4(const std::vector<Point3>& P, const W4Sizes& size, Stages& stages, bool fresh, SurfaceMesh<float>& mesh,
             RmfFrames* framesOut = nullptr) {
    std::vector<Point3> loop(P);
    loop.insert(loop.end(), P.begin(), P.begin() + 3);
    const PiecewiseCubic curve = *uniformCubicBSpline(loop);
    const std::vector<CurveSample> path = sampleUniform(curve, size.stepsPerPiece);
    stages.mark("sampleUniform");

    RmfParams rmf;
    rmf.initialNormal = smallestComponentAxis(path.front().tangent);
    RmfFrames frames = rotationMinimizingFrames(path, rmf);
    stages.mark("rotationMinimizingFrames");

    const std::vector<CurveSample> circle = sampleCircle(Circle{{0.0, 0.0}, size.rho}, size.profileSamples);
    SweepParams params;
    params.convention = Convention::Swept;
    params.uvs = false;
    if (fresh)
        mesh = sweepAlong<float>(circle, frames.frames, params);
    else
        sweepAlongInto<float>(circle, frames.frames, params, mesh);
    stages.mark("sweepAlong");
    if (framesOut) *framesOut = std::move(frames);
}

/// The parameter of the point of W4's path nearest to v, searched near u0: a
/// scan of [u0 - 0.5, u0 + 0.5], then Newton's method on (C(u) - v)·C'(u).
double nearestPathParameter(const std::vector<Point3>& P, const Point3& v, double u0) {
    double best = u0, bestDistance = lengthSquared(w4Reference(P, u0).position - v);
    for (int k = -100; k <= 100; ++k) {
        const double u = u0 + 0.005 * k;
        const double d = lengthSquared(w4Reference(P, u).position - v);
        if (d < bestDistance) bestDistance = d, best = u;
    }
    double u = best;
    for (int iteration = 0; iteration < 30; ++iteration) {
        const PointAndDerivative c = w4Reference(P, u);
        const Vec3 offset = c.position - v;
        const double g = glm::dot(offset, c.d1);
        const double dg = glm::dot(c.d1, c.d1) + glm::dot(offset, c.d2);
        if (!(dg > 0.0)) break;
        const double step = std::clamp(g / dg, -0.01, 0.01);
        u -= step;
        if (std::abs(step) < 1e-15) break;
    }
    return u;
}

void runW4(const Settings& s, const std::string& peer, bool fresh) {
    const std::vector<Point3> P = readPoints3(s, "w4_path_ctrl.txt");
    if (P.size() < 4) fail("w4: need at least 4 control points");
    W4Sizes size;
    if (s.quick) size.stepsPerPiece = 8, size.profileSamples = 100;

    std::optional<SurfaceMesh<float>> result;
    RmfFrames frames;
    std::vector<Stages> stages(3);
    const Timing t = timeThree([&](int r) {
        if (fresh || !result) result.emplace();
        stages[static_cast<std::size_t>(r)] = Stages{};
        const auto start = Clock::now();
        buildW4(P, size, stages[static_cast<std::size_t>(r)], fresh, *result, &frames);
        return secondsSince(start);
    });
    const Mesh& mesh = result->mesh;
    const std::size_t NP = P.size() * size.stepsPerPiece, NC = size.profileSamples;
    if (mesh.positions.size() != NP * NC || mesh.normals.size() != NP * NC || !mesh.normalIndices.empty())
        fail("w4: expected " + std::to_string(NP * NC) + " vertices with one normal each, found " +
             std::to_string(mesh.positions.size()) + " positions and " + std::to_string(mesh.normals.size()) +
             " normals");

    const double triangles = static_cast<double>(mesh.triangleCount());
    printResult(s, "W4", peer, "triangles/s", triangles, t,
                std::string("uniformCubicBSpline+sampleUniform+rotationMinimizingFrames+") +
                    (fresh ? "sweepAlong" : "sweepAlongInto") + "<float>;bytes=" + std::to_string(mesh.byteSize()));
    note("W4 %s: %zu triangles, %zu bytes, median %.4f s, %.2f M triangles/s (RMF closed=%d twist=%.6f rad)\n",
         peer.c_str(), mesh.triangleCount(), mesh.byteSize(), t.median(), triangles / t.median() * 1e-6,
         int(frames.closed), frames.twist);
    noteStages("W4", stages);

    // Vertex (i, j), index i*NC + j, is ring i (path sample u_i = 50 i/NP),
    // profile point j: the library's order here.
    const std::array<std::pair<std::size_t, std::size_t>, 5> spots{
        {{0, 0}, {NP / 5, NC / 3}, {NP / 2, NC / 2}, {9 * NP / 10, 4 * NC / 5}, {NP - 1, NC - 1}}};
    double distanceError = 0.0, normalAngle = 0.0;
    for (const auto& [i, j] : spots) {
        const glm::vec3 p = mesh.positions[i * NC + j];
        const glm::vec3 n = mesh.normals[i * NC + j];
        printCheck("W4", peer, "v" + std::to_string(i) + "_" + std::to_string(j), {p.x, p.y, p.z, n.x, n.y, n.z}, 9);
        const Point3 v{p};
        const double ui = static_cast<double>(P.size() * i) / static_cast<double>(NP);
        const Point3 nearest = w4Reference(P, nearestPathParameter(P, v, ui)).position;
        const Vec3 away = v - nearest;
        distanceError = std::max(distanceError, std::abs(glm::length(away) - size.rho));
        const Vec3 nd{n};
        normalAngle = std::max(normalAngle, std::atan2(glm::length(glm::cross(nd, away)), glm::dot(nd, away)));
    }
    verdict("spot vertices: distance to the path = rho", distanceError, 1e-6);
    verdict("spot normals: angle to vertex - nearest (rad)", normalAngle, 1e-5);
    verdict("triangle count = 2 NP NC", std::abs(triangles - 2.0 * double(NP) * double(NC)), 0.0);
}

// ---------------------------------------------------------------------------
// W5: OBJ export of the W3 mesh

const char* const kOutputDir = "/dev/shm/swept-peers";

std::uint64_t fileSize(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
}

/// FNV-1a of a file's bytes, to compare two writes of it.
std::uint64_t fileHash(const std::string& path) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return 0;
    std::vector<unsigned char> block(std::size_t(1) << 20);
    for (std::size_t n; (n = std::fread(block.data(), 1, block.size(), f)) > 0;)
        for (std::size_t k = 0; k < n; ++k) h = (h ^ block[k]) * 0x100000001b3ull;
    std::fclose(f);
    return h;
}

std::uint64_t gW5OneThreadHash = 0;  ///< the one-thread OBJ's, for the rows with more threads

void runW5(const Settings& s, const Mesh& mesh, const std::string& peer) {
    ::mkdir(kOutputDir, 0777);
    const std::string path = std::string(kOutputDir) + "/swept-w5.obj";

    // Timed: AtomicFile (as the swept CLI writes files) + ObjWriter, swept's
    // flavor: `v`, `vn`, `f a//a b//b c//c`, shortest round-trip floats.
    bool ok = true;
    const Timing t = timeThree([&](int) {
        std::remove(path.c_str());  // each repetition writes a new file
        const auto start = Clock::now();
        AtomicFile file(path);
        ObjWriter writer(file.stream(), ObjFlavor::Swept);
        writer.write(mesh);
        ok = ok && file.ok() && writer.finish() && file.commit();
        return secondsSince(start);
    });
    if (!ok) fail("w5: cannot write " + path);
    const std::uint64_t bytes = fileSize(path);
    const double megabytes = static_cast<double>(bytes) * 1e-6;
    char extra[64];
    std::snprintf(extra, sizeof extra, " s_per_Mtriangles=%.6f",
                  t.median() / (static_cast<double>(mesh.triangleCount()) * 1e-6));
    printResult(s, "W5", peer, "MB/s", megabytes, t,
                "ObjWriter(Swept)+AtomicFile triangles=" + std::to_string(mesh.triangleCount()) +
                    " bytes=" + std::to_string(bytes) + " file=" + path + extra);
    note("W5 %s: %llu bytes, median %.4f s, %.1f MB/s\n", peer.c_str(), static_cast<unsigned long long>(bytes),
         t.median(), megabytes / t.median());

    // Read back with tinyobjloader: every face a triangle, and as many as written.
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warnings, errors;
    const bool loaded = tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &errors, path.c_str(), nullptr,
                                         /*triangulate=*/false);
    std::uint64_t read = 0, notTriangles = 0;
    for (const auto& shape : shapes)
        for (const auto count : shape.mesh.num_face_vertices) {
            ++read;
            if (count != 3) ++notTriangles;
        }
    printCheck("W5", peer, "tinyobj_triangles", {static_cast<double>(read)});
    if (!loaded) note("  tinyobjloader: %s\n", errors.c_str());
    verdict("tinyobjloader loads the file", loaded ? 0.0 : 1.0, 0.0);
    verdict("tinyobjloader triangles = written", std::abs(double(read) - double(mesh.triangleCount())), 0.0);
    verdict("tinyobjloader faces that are not triangles", double(notTriangles), 0.0);
    verdict("tinyobjloader vertices = written",
            std::abs(double(attrib.vertices.size() / 3) - double(mesh.positions.size())), 0.0);
    // The same bytes whatever the thread count (ObjWriter formats in chunks
    // on every thread and writes them in order).
    const std::uint64_t hash = fileHash(path);
    if (threadCount() == 1) {
        gW5OneThreadHash = hash;
    } else if (gW5OneThreadHash != 0) {
        printCheck("W5", peer, "identical_to_one_thread", {hash == gW5OneThreadHash ? 1.0 : 0.0});
        verdict("the file is byte-identical to the one-thread file", hash == gW5OneThreadHash ? 0.0 : 1.0, 0.0);
    }
    if (!s.keepFiles) std::remove(path.c_str());
}

// ---------------------------------------------------------------------------
// W5F: the W3 mesh as binary STL, binary PLY and GLB, each against write(2)
// of as many bytes to the same file system in the same run

/// write(2) of `bytes` bytes into a new file at `path`: in one call from
/// `from`, or with `piece` > 0 in calls of `piece` bytes, each from the
/// same first `piece` bytes of `from` (a source that stays in the cache).
double writeOnce(const std::string& path, const std::vector<unsigned char>& from, std::size_t bytes, bool& ok,
                 std::size_t piece = 0) {
    ::unlink(path.c_str());
    const auto start = Clock::now();
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::size_t done = 0;
    while (fd >= 0 && done < bytes) {
        const std::size_t want = piece > 0 ? std::min(piece, bytes - done) : bytes - done;
        const ssize_t n = ::write(fd, from.data() + (piece > 0 ? 0 : done), want);
        if (n <= 0) break;
        done += static_cast<std::size_t>(n);
    }
    ok = ok && fd >= 0 && done == bytes && ::close(fd) == 0;
    return secondsSince(start);
}

/// The machine's write(2) time for `bytes` bytes: the faster of one call
/// from a buffer of them and calls of 1 MiB from one cached MiB (either can
/// be the faster on a virtual machine), so that a writer is measured against
/// the best that write(2) does.
double writeLimit(const std::string& path, const std::vector<unsigned char>& from, std::size_t bytes, bool& ok) {
    const double whole = writeOnce(path, from, bytes, ok);
    const double pieces = writeOnce(path, from, bytes, ok, std::size_t(1) << 20);
    return std::min(whole, pieces);
}

/// `variant`: "" for the one-thread rows, "2t" beside them on two threads
/// (the rows are swept-stl, swept-stl-2t, ...).
void runW5Formats(const Settings& s, const Mesh& mesh, std::string_view variant = {}) {
    ::mkdir(kOutputDir, 0777);
    const std::vector<NamedMesh> meshes = {{"w3", &mesh, false}};
    std::vector<unsigned char> bytes;  // write(2)'s source, touched once
    for (const MeshFormat format : {MeshFormat::Stl, MeshFormat::Ply, MeshFormat::Glb}) {
        const std::string name(infoOf(format).name);
        const std::string path = std::string(kOutputDir) + "/swept-w5f." + name;
        const std::string limitPath = std::string(kOutputDir) + "/swept-w5f-limit.bin";
        bool ok = true;
        std::string error;
        // Timed: AtomicFile (as the swept CLI writes files) + the writer.
        const auto writeFile = [&] {
            std::remove(path.c_str());
            const auto start = Clock::now();
            AtomicFile file(path);
            ok = ok && writeMeshFile(file.stream(), format, meshes, {}, error) && file.commit();
            return secondsSince(start);
        };
        // Twice each untimed: the file's size, and the memory of both files.
        // On a virtual machine the first writes into memory that tmpfs has
        // not used yet (or has given back) run up to eight times as slow as
        // later ones, for either of the two, and settle over a few files.
        (void)writeFile();
        if (!ok) fail("w5f: cannot write " + path + ": " + error);
        const std::uint64_t size = fileSize(path);
        if (bytes.size() < size) bytes.assign(size, 1);
        (void)writeLimit(limitPath, bytes, size, ok);
        (void)writeFile();
        (void)writeLimit(limitPath, bytes, size, ok);
        // The machine's own rate for a file of that size, measured in turns
        // with the writer's (one then the other, the other then the one), so
        // that both see the machine as it is at the time: on a virtual
        // machine a stretch of either can run several times as slow while
        // the host hands memory back. Five pairs; the ratio is the median of
        // theirs, and the times shown are those of the middle three pairs.
        struct Pair {
            double writer = 0.0, limit = 0.0;
        };
        std::array<Pair, 5> pairs{};
        for (std::size_t r = 0; r < pairs.size(); ++r) {
            if (r % 2 == 0) {
                pairs[r].writer = writeFile();
                pairs[r].limit = writeLimit(limitPath, bytes, size, ok);
            } else {
                pairs[r].limit = writeLimit(limitPath, bytes, size, ok);
                pairs[r].writer = writeFile();
            }
        }
        if (std::getenv("SWEPT_BENCH_PAIRS"))
            for (const Pair& q : pairs)
                note("W5F %s pair: writer %.4f s, write(2) %.4f s\n", name.c_str(), q.writer, q.limit);
        std::sort(pairs.begin(), pairs.end(),
                  [](const Pair& a, const Pair& b) { return a.limit / a.writer < b.limit / b.writer; });
        Timing t, limit;
        for (std::size_t r = 0; r < 3; ++r) t.seconds[r] = pairs[r + 1].writer, limit.seconds[r] = pairs[r + 1].limit;
        ::unlink(limitPath.c_str());
        if (!ok) fail("w5f: cannot write " + path + " or " + limitPath);
        const double megabytes = static_cast<double>(size) * 1e-6;
        const double ratio = pairs[2].limit / pairs[2].writer;
        char extra[160];
        std::snprintf(extra, sizeof extra, " bytes=%llu write2_MB/s=%.1f of_write2=%.3f",
                      static_cast<unsigned long long>(size), megabytes / limit.median(), ratio);
        const std::string row = variant.empty() ? name : name + "-" + std::string(variant);
        printResult(s, "W5F", peerName(row), "MB/s", megabytes, t,
                    "writeMeshFile+AtomicFile triangles=" + std::to_string(mesh.triangleCount()) + extra);
        note("W5F %s: %llu bytes, median %.4f s, %.1f MB/s; write(2) of the same bytes %.1f MB/s: %.2f of it\n",
             row.c_str(), static_cast<unsigned long long>(size), t.median(), megabytes / t.median(),
             megabytes / limit.median(), ratio);
        // The file is what its format says: its size from the counts.
        if (format == MeshFormat::Stl)
            verdict("STL bytes = 84 + 50 triangles",
                    std::abs(double(size) - (84.0 + 50.0 * double(mesh.triangleCount()))), 0.0);
        if (format == MeshFormat::Ply) {
            std::string head(512, '\0');
            std::ifstream in(path, std::ios::binary);
            in.read(head.data(), static_cast<std::streamsize>(head.size()));
            verdict("PLY header counts the vertices",
                    head.find("element vertex " + std::to_string(mesh.positions.size()) + "\n") == std::string::npos,
                    0.0);
        }
        if (!s.keepFiles) std::remove(path.c_str());
    }
}

// ---------------------------------------------------------------------------
// LIMIT: memory and tmpfs bandwidth for a buffer the size of the W3 mesh

volatile unsigned char gSink;

void runFmaLimits(const Settings& s);

void runLimit(const Settings& s) {
    const W3Sizes size = w3Sizes(s);
    const std::size_t vertices = std::size_t(size.profileSamples) * size.angles;
    const std::size_t triangles = 2 * std::size_t(size.profileSamples - 1) * size.angles;
    const std::size_t bytes = vertices * 2 * 3 * sizeof(float) + triangles * 3 * sizeof(std::uint32_t);
    std::vector<unsigned char> source(bytes, 1), target(bytes, 0);  // touched: no page faults timed
    const double gigabytes = static_cast<double>(bytes) * 1e-9;
    const std::string sizeNote = "bytes=" + std::to_string(bytes);

    const Timing copy = timeThree([&](int r) {
        source[static_cast<std::size_t>(r)] = static_cast<unsigned char>(r);
        const auto start = Clock::now();
        std::memcpy(target.data(), source.data(), bytes);
        const double seconds = secondsSince(start);
        gSink = target[static_cast<std::size_t>(r)];
        return seconds;
    });
    printResult(s, "LIMIT", peerName("memcpy"), "GB/s", gigabytes, copy, sizeNote);

    const Timing set = timeThree([&](int r) {
        const auto start = Clock::now();
        std::memset(target.data(), r + 2, bytes);
        const double seconds = secondsSince(start);
        gSink = target[bytes / 2];
        return seconds;
    });
    printResult(s, "LIMIT", peerName("memset"), "GB/s", gigabytes, set, sizeNote);

    ::mkdir(kOutputDir, 0777);
    const std::string path = std::string(kOutputDir) + "/swept-limit.bin";
    bool ok = true;
    const Timing write = timeThree([&](int) { return writeLimit(path, target, bytes, ok); });
    ::unlink(path.c_str());
    if (!ok) fail("limit: cannot write " + path);
    printResult(s, "LIMIT", peerName("write"), "GB/s", gigabytes, write,
                sizeNote + " write(2) to " + path + ", the faster of one call and calls of 1 MiB");
    note("LIMIT: memcpy %.1f GB/s, memset %.1f GB/s, write(2) to tmpfs %.1f GB/s\n", gigabytes / copy.median(),
         gigabytes / set.median(), gigabytes / write.median());
    runFmaLimits(s);
}

// ---------------------------------------------------------------------------
// LIMIT: the floating-point peak of each instruction set the CPU has

#if defined(__x86_64__)
/// Independent chains acc = acc a + b: more than the FMA latency (4 to 5
/// cycles) times the FMA units (2) on current x86 cores, so that the units,
/// not a chain's latency, bound the rate; fewer than the 16 vector
/// registers of SSE and AVX, with a and b.
constexpr int kFmaChains = 12;

/// a and b from memory, so that the compiler cannot fold the chains: acc
/// converges to b / (1 - a) = 1, with no overflow and no subnormals.
volatile double gFmaA = 0.999999, gFmaB = 1e-6;
volatile double gFmaSink;

/// Scalar double FMA (vfmadd on the low lane), `rounds` rounds of the chains.
__attribute__((target("fma"))) double fmaRoundsScalar(std::uint64_t rounds) {
    const __m128d a = _mm_set_sd(gFmaA), b = _mm_set_sd(gFmaB);
    __m128d acc[kFmaChains];
    for (int c = 0; c < kFmaChains; ++c) acc[c] = _mm_set_sd(1.0 + 1e-3 * c);
    for (std::uint64_t r = 0; r < rounds; ++r)
        for (int c = 0; c < kFmaChains; ++c) acc[c] = _mm_fmadd_sd(acc[c], a, b);
    double sum = 0.0;
    for (int c = 0; c < kFmaChains; ++c) sum += _mm_cvtsd_f64(acc[c]);
    return sum;
}

/// SSE2, the baseline of x86-64: a multiply and an add on 2 lanes (no FMA).
double fmaRoundsSse2(std::uint64_t rounds) {
    const __m128d a = _mm_set1_pd(gFmaA), b = _mm_set1_pd(gFmaB);
    __m128d acc[kFmaChains];
    for (int c = 0; c < kFmaChains; ++c) acc[c] = _mm_set1_pd(1.0 + 1e-3 * c);
    for (std::uint64_t r = 0; r < rounds; ++r)
        for (int c = 0; c < kFmaChains; ++c) acc[c] = _mm_add_pd(_mm_mul_pd(acc[c], a), b);
    double sum = 0.0;
    for (int c = 0; c < kFmaChains; ++c) sum += _mm_cvtsd_f64(acc[c]);
    return sum;
}

/// AVX2 with FMA: 4 lanes.
__attribute__((target("avx2,fma"))) double fmaRoundsAvx2(std::uint64_t rounds) {
    const __m256d a = _mm256_set1_pd(gFmaA), b = _mm256_set1_pd(gFmaB);
    __m256d acc[kFmaChains];
    for (int c = 0; c < kFmaChains; ++c) acc[c] = _mm256_set1_pd(1.0 + 1e-3 * c);
    for (std::uint64_t r = 0; r < rounds; ++r)
        for (int c = 0; c < kFmaChains; ++c) acc[c] = _mm256_fmadd_pd(acc[c], a, b);
    double sum = 0.0;
    for (int c = 0; c < kFmaChains; ++c) sum += _mm256_cvtsd_f64(acc[c]);
    return sum;
}

/// AVX-512F: 8 lanes.
__attribute__((target("avx512f"))) double fmaRoundsAvx512(std::uint64_t rounds) {
    const __m512d a = _mm512_set1_pd(gFmaA), b = _mm512_set1_pd(gFmaB);
    __m512d acc[kFmaChains];
    for (int c = 0; c < kFmaChains; ++c) acc[c] = _mm512_set1_pd(1.0 + 1e-3 * c);
    for (std::uint64_t r = 0; r < rounds; ++r)
        for (int c = 0; c < kFmaChains; ++c) acc[c] = _mm512_fmadd_pd(acc[c], a, b);
    double sum = 0.0;
    for (int c = 0; c < kFmaChains; ++c) sum += _mm512_cvtsd_f64(acc[c]);
    return sum;
}

/// One LIMIT row: `rounds(n)` run for about `seconds` (calibrated on a short
/// run first), three times, in GFLOP/s: 2 flops per FMA (or multiply and
/// add) per lane.
void reportFmaLimit(const Settings& s, const char* variant, int lanes, const char* what,
                    double (*rounds)(std::uint64_t), double seconds) {
    std::uint64_t n = 1u << 16;
    for (;;) {  // double the rounds until one run takes a tenth of the target
        const auto start = Clock::now();
        gFmaSink = rounds(n);
        if (secondsSince(start) * 10.0 >= seconds || n >= (std::uint64_t{1} << 40)) break;
        n *= 2;
    }
    {
        const auto start = Clock::now();
        gFmaSink = rounds(n);
        n = static_cast<std::uint64_t>(static_cast<double>(n) * seconds / std::max(secondsSince(start), 1e-9)) + 1;
    }
    const Timing t = timeThree([&](int) {
        const auto start = Clock::now();
        gFmaSink = rounds(n);
        return secondsSince(start);
    });
    const double gflop = 2.0 * lanes * kFmaChains * static_cast<double>(n) * 1e-9;
    printResult(s, "LIMIT", peerName(variant), "GFLOP/s", gflop, t,
                std::string(what) + " chains=" + std::to_string(kFmaChains) + " lanes=" + std::to_string(lanes) +
                    " rounds=" + std::to_string(n));
    note("LIMIT: %s %.1f GFLOP/s\n", variant, gflop / t.median());
}
#endif

/// The FMA rows of each instruction set the CPU has (__builtin_cpu_supports),
/// each compiled for its own with a target attribute.
void runFmaLimits(const Settings& s) {
#if defined(__x86_64__)
    const double seconds = s.quick ? 0.02 : 0.2;
    __builtin_cpu_init();
    if (__builtin_cpu_supports("fma")) reportFmaLimit(s, "fma-scalar", 1, "vfmadd231sd", fmaRoundsScalar, seconds);
    reportFmaLimit(s, "fma-sse2", 2, "mulpd+addpd", fmaRoundsSse2, seconds);
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
        reportFmaLimit(s, "fma-avx2", 4, "vfmadd231pd_ymm", fmaRoundsAvx2, seconds);
    if (__builtin_cpu_supports("avx512f"))
        reportFmaLimit(s, "fma-avx512", 8, "vfmadd231pd_zmm", fmaRoundsAvx512, seconds);
#else
    (void)s;
#endif
}

/// Gives memory freed earlier back to the kernel, so that a workload
/// starts from cold pages whatever ran before it.
void releaseFreedPages() {
#if defined(__GLIBC__)
    malloc_trim(0);
#endif
}

}  // namespace

int main() {
    Settings s;
    if (const char* dir = std::getenv("SWEPT_BENCH_DATA"); dir && *dir) s.dataDir = dir;
    if (const char* quick = std::getenv("PEERS_QUICK"); quick && std::string_view(quick) == "1") s.quick = true;
    if (const char* keep = std::getenv("SWEPT_BENCH_KEEP_FILES"); keep && std::string_view(keep) == "1")
        s.keepFiles = true;
    if (const char* only = std::getenv("SWEPT_BENCH_ONLY")) s.only = only;
    note("swept-peers: data %s%s\n", s.dataDir.c_str(), s.quick ? ", QUICK sizes" : "");
    setThreadCount(1);  // WORKLOADS.md: one thread everywhere (the -2t rows below excepted)

    if (s.runs("W1")) runW1(s);
    if (s.runs("W2")) runW2(s);
    // W3 and W4: malloc_trim first, so that no memory freed earlier (say
    // by tinyobjloader in W5) is handed back warm and the result does not
    // depend on the order. The `swept` rows rebuild one mesh in place (its
    // first repetition pays the page faults of a new 192 MB mesh, the
    // other two reuse it, as the harness reuses its output buffers); the
    // `swept-fresh` rows allocate a new mesh in every repetition.
    std::optional<SurfaceMesh<float>> w3;
    if (s.runs("W3") || s.runs("W5") || s.runs("W5F")) {
        releaseFreedPages();
        w3 = runW3(s, peerName(), false, s.runs("W3"));
    }
    if (s.runs("W4")) {
        releaseFreedPages();
        runW4(s, peerName(), false);
    }
    if (s.runs("W5")) runW5(s, w3->mesh, peerName());
    if (s.runs("W5F")) runW5Formats(s, w3->mesh);
    w3.reset();
    if (s.runs("W3")) {
        releaseFreedPages();
        runW3(s, peerName("fresh"), true, true);
    }
    if (s.runs("W4")) {
        releaseFreedPages();
        runW4(s, peerName("fresh"), true);
    }
    // The same meshes and files on two threads (math/parallel.h): the rows
    // of WORKLOADS.md are one-thread, these stand beside them. The binary
    // writers then format and write their blocks on both (block_writer.h),
    // as the swept program does on a machine of two cores.
    if (std::thread::hardware_concurrency() >= 2) {
        setThreadCount(2);
        note("swept-peers: W3, W4 and W5 again on 2 threads\n");
        std::optional<SurfaceMesh<float>> w3two;
        if (s.runs("W3") || s.runs("W5") || s.runs("W5F")) {
            releaseFreedPages();
            w3two = runW3(s, peerName("2t"), false, s.runs("W3"));
        }
        if (s.runs("W4")) {
            releaseFreedPages();
            runW4(s, peerName("2t"), false);
        }
        if (s.runs("W5")) runW5(s, w3two->mesh, peerName("2t"));
        if (s.runs("W5F")) runW5Formats(s, w3two->mesh, "2t");
        w3two.reset();
        if (s.runs("W3")) {
            releaseFreedPages();
            runW3(s, peerName("fresh-2t"), true, true);
        }
        if (s.runs("W4")) {
            releaseFreedPages();
            runW4(s, peerName("fresh-2t"), true);
        }
        setThreadCount(1);
    }
    if (s.runs("LIMIT")) runLimit(s);
    if (gChecksFailed) note("swept-peers: some checks FAILED\n");
    return gChecksFailed ? 1 : 0;
}
