// swept-flatten-peers: workload W6 of ../shared/bench/WORKLOADS.md (flattening
// the 10,000 planar cubics of w6_cubics.txt at tolerances 0.01 and 0.0001)
// for swept's flattenCubic and for cairo's cairo_copy_path_flat, in the same
// run, printed as the peer harness's RESULT and CHECK lines.
//
// Both peers write one polyline per curve into buffers owned by this program
// and reused across the three repetitions; the median wall time is reported.
// cairo rounds path coordinates to 24.8 fixed point, so its transform is
// scaled by 1000 (and its tolerance, in device units, with it), as the peer
// harness does. One checker measures both: each vertex is located on its
// curve (monotone in t), every arc between consecutive vertices is compared
// with its chord, and a curve found over the tolerance is measured again
// without parameters (curve to the whole polyline, each vertex to the curve).
//
// Environment:
//   SWEPT_BENCH_DATA          folder of w6_cubics.txt
//   PEERS_QUICK=1             the first 500 curves; RESULTs are tagged QUICK
//   SWEPT_BENCH_KEEP_FILES=1  keep the polyline files in /dev/shm/swept-peers
// The exit status is 1 when swept leaves a curve over the tolerance, 2 when
// the data cannot be read.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <cairo.h>
#include <sys/stat.h>

#include "bench_support.h"
#include "swept/curve/bezier.h"
#include "swept/sampling/flatten.h"

#ifndef SWEPT_BENCH_DEFAULT_DATA
#define SWEPT_BENCH_DEFAULT_DATA "../shared/bench/data"
#endif

namespace {

using swept::CubicBezier;
using swept::Point2;
using swept::bench::Clock;
using swept::bench::secondsSince;
using swept::bench::Timing;

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "swept-flatten-peers: %s\n", message.c_str());
    std::exit(2);
}

/// w6_cubics.txt: `#` lines, the row count, then x0 y0 x1 y1 x2 y2 x3 y3 per row (strtod).
std::vector<CubicBezier<Point2>> readCubics(const std::string& path) {
    std::string error;
    const std::optional<std::vector<double>> v = swept::bench::readTable(path, 8, error);
    if (!v) fail(error);
    std::vector<CubicBezier<Point2>> cubics;
    for (std::size_t i = 0; i + 8 <= v->size(); i += 8) {
        const double* x = v->data() + i;
        cubics.push_back({{Point2{x[0], x[1]}, Point2{x[2], x[3]}, Point2{x[4], x[5]}, Point2{x[6], x[7]}}});
    }
    return cubics;
}

/// One polyline per curve in one flat array: curve i has the points
/// [start[i], start[i+1]).
struct Polylines {
    std::vector<Point2> points;
    std::vector<std::size_t> start;
    void clear() {
        points.clear();
        start.clear();
    }
    [[nodiscard]] std::size_t curves() const { return start.size() - 1; }
    [[nodiscard]] std::size_t segments() const { return points.size() - curves(); }
};

// ---------------------------------------------------------------------------
// The two peers, each filling `out` (its arrays reused across repetitions)

void flattenSwept(const std::vector<CubicBezier<Point2>>& cubics, double tol, Polylines& out) {
    out.clear();
    for (const auto& c : cubics) {
        out.start.push_back(out.points.size());
        swept::flattenCubic(c, tol, [&](double, const Point2& p) { out.points.push_back(p); });
    }
    out.start.push_back(out.points.size());
}

void flattenCairo(cairo_t* cr, const std::vector<CubicBezier<Point2>>& cubics, double tol, Polylines& out) {
    out.clear();
    constexpr double kScale = 1000.0;  // past cairo's 24.8 fixed-point rounding
    cairo_identity_matrix(cr);
    cairo_scale(cr, kScale, kScale);
    cairo_set_tolerance(cr, tol * kScale);  // device units
    for (const auto& c : cubics) {
        out.start.push_back(out.points.size());
        cairo_new_path(cr);
        cairo_move_to(cr, c.cp[0].x, c.cp[0].y);
        cairo_curve_to(cr, c.cp[1].x, c.cp[1].y, c.cp[2].x, c.cp[2].y, c.cp[3].x, c.cp[3].y);
        cairo_path_t* path = cairo_copy_path_flat(cr);
        for (int i = 0; i < path->num_data; i += path->data[i].header.length) {
            const cairo_path_data_t& d = path->data[i];
            if (d.header.type == CAIRO_PATH_MOVE_TO || d.header.type == CAIRO_PATH_LINE_TO)
                out.points.push_back({path->data[i + 1].point.x, path->data[i + 1].point.y});
        }
        cairo_path_destroy(path);
    }
    out.start.push_back(out.points.size());
}

// ---------------------------------------------------------------------------
// The checker, written from the definitions (Bernstein form), not with the library

Point2 bernstein(const CubicBezier<Point2>& c, double t) {
    const double s = 1.0 - t;
    return s * s * s * c.cp[0] + 3.0 * t * s * s * c.cp[1] + 3.0 * t * t * s * c.cp[2] + t * t * t * c.cp[3];
}

double distanceToSegment(const Point2& x, const Point2& a, const Point2& b) {
    const Point2 e = b - a;
    const double ee = glm::dot(e, e);
    const double s = ee > 0.0 ? std::clamp(glm::dot(x - a, e) / ee, 0.0, 1.0) : 0.0;
    return glm::length(x - (a + s * e));
}

/// Golden-section search of sign·f on [lo, hi] for its largest value;
/// returns {t, f(t)} of the best point evaluated.
template <class F>
std::pair<double, double> golden(const F& f, double lo, double hi, double sign, int iterations = 60) {
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = lo, b = hi, c = b - r * (b - a), d = a + r * (b - a);
    double fc = sign * f(c), fd = sign * f(d);
    std::pair<double, double> best = fc > fd ? std::pair{c, fc} : std::pair{d, fd};
    for (int i = 0; i < iterations; ++i) {
        if (fc > fd) {
            b = d, d = c, fd = fc, c = b - r * (b - a), fc = sign * f(c);
        } else {
            a = c, c = d, fc = fd, d = a + r * (b - a), fd = sign * f(d);
        }
        if (std::max(fc, fd) > best.second) best = fc > fd ? std::pair{c, fc} : std::pair{d, fd};
    }
    for (const double t : {lo, hi})
        if (sign * f(t) > best.second) best = {t, sign * f(t)};
    return {best.first, sign * best.second};
}

/// n* of a cubic at tolerance 1/8 (so n*(tol) = ideal / sqrt(8 tol)):
/// ∫_0^1 sqrt(|C' × C''| / |C'|) dt by adaptive Simpson's rule.
double idealIntegral(const CubicBezier<Point2>& c) {
    const auto f = [&](double t) {
        const double s = 1.0 - t;
        const Point2 d1 =
            3.0 * (s * s * (c.cp[1] - c.cp[0]) + 2.0 * t * s * (c.cp[2] - c.cp[1]) + t * t * (c.cp[3] - c.cp[2]));
        const Point2 d2 = 6.0 * (s * (c.cp[2] - 2.0 * c.cp[1] + c.cp[0]) + t * (c.cp[3] - 2.0 * c.cp[2] + c.cp[1]));
        const double speed = glm::length(d1);
        return speed > 0.0 ? std::sqrt(std::abs(d1.x * d2.y - d1.y * d2.x) / speed) : 0.0;
    };
    const auto simpson = [&](auto&& self, double a, double b, double fa, double fm, double fb, double whole, double eps,
                             int depth) -> double {
        const double m = 0.5 * (a + b), flm = f(0.5 * (a + m)), frm = f(0.5 * (m + b));
        const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm), right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
        if (depth == 0 || std::abs(left + right - whole) <= 15.0 * eps) return left + right;
        return self(self, a, m, fa, flm, fm, left, 0.5 * eps, depth - 1) +
               self(self, m, b, fm, frm, fb, right, 0.5 * eps, depth - 1);
    };
    double sum = 0.0;
    constexpr int kPanels = 32;
    for (int i = 0; i < kPanels; ++i) {
        const double a = double(i) / kPanels, b = double(i + 1) / kPanels;
        const double fa = f(a), fm = f(0.5 * (a + b)), fb = f(b);
        sum += simpson(simpson, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), 1e-10, 30);
    }
    return sum;
}

struct CurveCheck {
    double maxDistance = 0.0;   // arcs against chords, with located vertices
    double vertexOffset = 0.0;  // largest distance of a vertex from its located curve point
    bool monotone = true;
};

/// Locates the vertices on the curve in order (each at or after the one
/// before) and measures every arc against its chord.
CurveCheck checkCurve(const CubicBezier<Point2>& c, const Point2* v, std::size_t count, double tol) {
    CurveCheck r;
    std::vector<double> t(count, 0.0);
    constexpr int kStepsPerSegment = 64;
    const std::size_t segments = count - 1;
    const double h = 1.0 / double(kStepsPerSegment * std::max<std::size_t>(segments, 1));
    for (std::size_t j = 0; j < count; ++j) {
        const double from = j == 0 ? 0.0 : t[j - 1];
        if (j == 0 || j + 1 == count) {
            t[j] = j == 0 ? 0.0 : 1.0;
        } else {
            // Walk forward on a grid until the arc walked passes twice the
            // chord plus a margin (an arc within tol of a chord that turns
            // back at a cusp is up to about 4 tol longer than it); refine every local minimum of the
            // distance by golden section and keep the nearest (near a cusp
            // the curve passes close to itself, so the nearest grid point
            // can lie on the wrong branch).
            const double reach = 2.0 * glm::length(v[j] - v[j - 1]) + 8.0 * tol;
            const auto toVertex = [&](double s) { return glm::length(bernstein(c, s) - v[j]); };
            double best = std::numeric_limits<double>::infinity(), bestT = from, walked = 0.0;
            double before = std::numeric_limits<double>::infinity(), here = toVertex(from);
            Point2 previous = bernstein(c, from);
            for (double s = from; s <= 1.0 && walked <= reach; s += h) {
                const double next = std::min(s + h, 1.0);
                const Point2 p = bernstein(c, next);
                walked += glm::length(p - previous);
                previous = p;
                const double after = next > s ? glm::length(p - v[j]) : std::numeric_limits<double>::infinity();
                if (here <= before && here <= after) {
                    const auto [ts, d] = golden(toVertex, std::max(from, s - h), std::min(1.0, s + h), -1.0);
                    if (d < best) best = d, bestT = ts;
                }
                before = here, here = after;
                if (next >= 1.0) break;
            }
            t[j] = bestT;
        }
        if (j > 0 && t[j] < t[j - 1]) r.monotone = false;
        r.vertexOffset = std::max(r.vertexOffset, glm::length(bernstein(c, t[j]) - v[j]));
    }
    for (std::size_t j = 0; j + 1 < count; ++j) {
        const auto toChord = [&](double s) { return distanceToSegment(bernstein(c, s), v[j], v[j + 1]); };
        constexpr int kGrid = 16;
        const double step = (t[j + 1] - t[j]) / kGrid;
        int far = 0;
        double farthest = -1.0;
        for (int k = 0; k <= kGrid; ++k)
            if (const double d = toChord(t[j] + k * step); d > farthest) farthest = d, far = k;
        const double lo = t[j] + std::max(far - 1, 0) * step, hi = std::min(t[j] + (far + 1) * step, t[j + 1]);
        r.maxDistance = std::max({r.maxDistance, farthest, golden(toChord, lo, hi, 1.0).second});
    }
    return r;
}

/// The Hausdorff distance without parameters: the curve (200,000 points) to
/// the whole polyline, and each vertex to the whole curve (whose largest
/// value goes to `vertexOffset`).
double hausdorffWithoutParameters(const CubicBezier<Point2>& c, const Point2* v, std::size_t count,
                                  double& vertexOffset) {
    constexpr int kSamples = 200000;
    double worst = 0.0;
    std::size_t near = 0;  // the nearest segment of the previous sample, to start from
    for (int k = 0; k <= kSamples; ++k) {
        const Point2 p = bernstein(c, double(k) / kSamples);
        double best = distanceToSegment(p, v[near], v[std::min(near + 1, count - 1)]);
        if (best > worst)  // only then is the full search needed
            for (std::size_t j = 0; j + 1 < count; ++j)
                if (const double d = distanceToSegment(p, v[j], v[j + 1]); d < best) best = d, near = j;
        worst = std::max(worst, best);
    }
    vertexOffset = 0.0;
    constexpr int kGrid = 20000;
    std::vector<double> d(kGrid + 1);
    for (std::size_t j = 0; j < count; ++j) {
        // Every local minimum of the distance on the grid, refined.
        const auto toVertex = [&](double s) { return glm::length(bernstein(c, s) - v[j]); };
        for (int k = 0; k <= kGrid; ++k) d[k] = toVertex(double(k) / kGrid);
        double best = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= kGrid; ++k) {
            if ((k > 0 && d[k - 1] < d[k]) || (k < kGrid && d[k + 1] < d[k])) continue;
            best = std::min(
                {best, d[k],
                 golden(toVertex, double(std::max(k - 1, 0)) / kGrid, double(std::min(k + 1, kGrid)) / kGrid, -1.0)
                     .second});
        }
        vertexOffset = std::max(vertexOffset, best);
        worst = std::max(worst, best);
    }
    return worst;
}

struct Settings {
    std::string dataDir = SWEPT_BENCH_DEFAULT_DATA;
    bool quick = false;
    bool keepFiles = false;
};

/// The polylines as WORKLOADS.md's binary file: uint32 ncurves, then per
/// curve uint32 npts and npts pairs of float64 x, y (little-endian host).
std::string writePolylines(const Polylines& lines, const std::string& name) {
    ::mkdir("/dev/shm/swept-peers", 0755);
    const std::string path = "/dev/shm/swept-peers/" + name;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return "-";
    const auto put32 = [&](std::size_t n) {
        const std::uint32_t u = static_cast<std::uint32_t>(n);
        std::fwrite(&u, 4, 1, f);
    };
    put32(lines.curves());
    for (std::size_t i = 0; i < lines.curves(); ++i) {
        put32(lines.start[i + 1] - lines.start[i]);
        for (std::size_t k = lines.start[i]; k < lines.start[i + 1]; ++k) {
            const double xy[2] = {lines.points[k].x, lines.points[k].y};
            std::fwrite(xy, 8, 2, f);
        }
    }
    std::fclose(f);
    return path;
}

/// Times, checks and reports one peer at one tolerance; returns the number
/// of curves over the tolerance.
template <class Run>
std::size_t runPeer(const Settings& s, const std::string& peer, double tol,
                    const std::vector<CubicBezier<Point2>>& cubics, const std::vector<double>& ideal, Polylines& out,
                    Run&& run) {
    Timing timing;
    for (double& seconds : timing.seconds) {
        const Clock::time_point start = Clock::now();
        run(out);
        seconds = secondsSince(start);
    }
    char w[32];
    std::snprintf(w, sizeof w, "W6@%g", tol);
    std::size_t over = 0, overLocated = 0;
    bool monotone = true;
    double maxDistance = 0.0, maxOffset = 0.0, idealSum = 0.0;
    for (std::size_t i = 0; i < out.curves(); ++i) {
        const Point2* v = out.points.data() + out.start[i];
        const std::size_t count = out.start[i + 1] - out.start[i];
        idealSum += ideal[i] / std::sqrt(8.0 * tol);
        if (count < 2) {
            ++over;
            continue;
        }
        const CurveCheck r = checkCurve(cubics[i], v, count, tol);
        monotone = monotone && r.monotone;
        double distance = r.maxDistance, offset = r.vertexOffset;
        // Over the tolerance, or a vertex located far from the curve (near a
        // cusp the locator can take the wrong branch): measure again.
        if (distance > tol || offset > 0.1 * tol) {
            if (distance > tol) ++overLocated;
            distance = hausdorffWithoutParameters(cubics[i], v, count, offset);
            if (distance > tol) {
                ++over;
                std::fprintf(stderr, "  %s %s curve %zu: %.6g over the tolerance\n", w, peer.c_str(), i, distance);
            }
        }
        maxDistance = std::max(maxDistance, distance);
        maxOffset = std::max(maxOffset, offset);
    }
    const std::size_t segments = out.segments();
    const std::string file = writePolylines(out, peer + "-w6-" + std::to_string(tol) + ".bin");
    std::string note =
        (s.quick ? "QUICK " : "") + std::string("segments=") + std::to_string(segments) + " file=" + file;
    const double median = timing.median();
    std::printf("RESULT\t%s\t%s\tcurves/s\t%.6f\t%.9f\t%.9f,%.9f,%.9f\t%zu\t%s\n", w, peer.c_str(),
                double(out.curves()) / median, median, timing.seconds[0], timing.seconds[1], timing.seconds[2],
                out.curves(), note.c_str());
    std::printf("CHECK\t%s\t%s\tsegments\t%zu\n", w, peer.c_str(), segments);
    std::printf("CHECK\t%s\t%s\tmax_distance\t%.17g\n", w, peer.c_str(), maxDistance);
    std::printf("CHECK\t%s\t%s\tover_tolerance\t%zu\n", w, peer.c_str(), over);
    std::printf("CHECK\t%s\t%s\tmax_vertex_offset\t%.17g\n", w, peer.c_str(), maxOffset);
    std::printf("CHECK\t%s\t%s\tsegments_per_ideal\t%.6f\n", w, peer.c_str(), double(segments) / idealSum);
    std::fflush(stdout);
    std::fprintf(stderr, "  %s %-6s %zu segments (%.4f x n* = %.0f), %.4f s, over %zu (%zu before re-measuring)%s\n", w,
                 peer.c_str(), segments, double(segments) / idealSum, idealSum, median, over, overLocated,
                 monotone ? "" : ", vertices not monotone");
    if (!s.keepFiles && file != "-") std::remove(file.c_str());
    return over;
}

}  // namespace

int main() {
    Settings s;
    if (const char* d = std::getenv("SWEPT_BENCH_DATA")) s.dataDir = d;
    if (const char* q = std::getenv("PEERS_QUICK"); q && std::string_view(q) == "1") s.quick = true;
    if (const char* k = std::getenv("SWEPT_BENCH_KEEP_FILES"); k && std::string_view(k) == "1") s.keepFiles = true;
    std::vector<CubicBezier<Point2>> cubics = readCubics(s.dataDir + "/w6_cubics.txt");
    if (s.quick) cubics.resize(500);
    std::fprintf(stderr, "swept-flatten-peers: %zu cubics%s\n", cubics.size(), s.quick ? ", QUICK" : "");

    std::vector<double> ideal(cubics.size());
    for (std::size_t i = 0; i < cubics.size(); ++i) ideal[i] = idealIntegral(cubics[i]);

    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
    cairo_t* cr = cairo_create(surface);
    Polylines out;
    out.points.reserve(5'000'000);
    out.start.reserve(cubics.size() + 1);
    std::size_t sweptOver = 0;
    for (const double tol : {0.01, 0.0001}) {
        sweptOver += runPeer(s, "swept", tol, cubics, ideal, out, [&](Polylines& o) { flattenSwept(cubics, tol, o); });
        runPeer(s, "cairo", tol, cubics, ideal, out, [&](Polylines& o) { flattenCairo(cr, cubics, tol, o); });
    }
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    return sweptOver == 0 ? 0 : 1;
}
