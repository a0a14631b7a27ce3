// swept-patch-peers: the patch workloads P1 and P2 for swept and for
// OpenCASCADE (OCCT), in the same run, printed as the peer harness's RESULT
// and CHECK lines (../shared/bench/WORKLOADS.md: 3 repetitions in one
// process, median wall time, one thread).
//
//   P1  the Utah teapot (teapot.bpt: 32 bicubic Bézier patches) at 64 × 64
//       samples per patch.
//   P2  one bicubic B-spline surface at 1000 × 1000 parameters. Its net is
//       40 × 40 control points P_ij = (i/39, j/39, z_ij), i along u, j along
//       v, with z_ij = (x >> 11) · 2^-53 - 1/2 for the successive outputs x
//       of SplitMix64 seeded with 11, row by row (i, then j); the knots in
//       both directions are uniform and clamped, 0 (4 times), 1/37, ...,
//       36/37, 1 (4 times): 37 spans. The parameters are u_i = i/999,
//       v_j = j/999.
//
// Rows (each RESULT is triangles/s with 2 (N-1)(M-1) triangles per N × M
// grid, whether or not a peer makes them):
//   swept-mesh  meshPatches<double> (P1: samplesU = samplesV = 64) or
//               meshSurface<double> (P2: 28 samples per knot span pair, so
//               the 37 spans give 37 · 27 + 1 = 1000 vertices a side at the
//               same parameters): the welded, oriented double-precision mesh
//               with positions, normals and uvs, returned anew every time.
//   swept-mesh-into  meshPatchesInto / meshSurfaceInto: the same mesh into
//               one result kept across the repetitions (its arrays and
//               working arrays reused: no allocation, no page faults after
//               the first), as OCCT's rows keep their arrays.
//   swept-grid  evalGridInto (surface/surface_grid.h) of each patch, or of
//               the surface, on the same grid: positions, S_u, S_v and unit
//               normals into grids kept across the repetitions. No welding,
//               no triangles: what meshPatches would spend on evaluation if
//               it evaluated this way.
//   occt        Geom_BezierSurface (P1, one per patch) or Geom_BSplineSurface
//               (P2) made from the same net, GeomAdaptor_Surface::D1 at every
//               grid point, the normal D1U ^ D1V normalised, positions and
//               normals into arrays kept across the repetitions. Evaluation
//               only, no welding or triangles: the lower bound to compare
//               swept's mesh against.
// The note of each swept row says its rate over OCCT's in the same run.
//
// CHECKs: the kept result of swept-mesh-into is the mesh of swept-mesh
// (every array equal: into_mismatches); at a few fixed interior samples, swept's mesh vertex (and its
// normal, negated where meshPatches turned the patch) and swept's grid
// against OCCT, positions to 1e-12 (relative to max(1, |p|)), normals to
// 1e-9; and the largest difference between the grid and OCCT over every
// point where OCCT's cross product does not vanish.
//
// Environment:
//   SWEPT_DATA_DIR   folder of teapot.bpt (default: ../shared/data beside the source tree)
//   PEERS_QUICK=1    P1 at 8 × 8 a patch, P2 at 75 × 75 (3 samples a span); RESULTs tagged QUICK
// The exit status is 1 when a check fails, 2 when the data cannot be read.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <GeomAdaptor_Surface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include "bench_support.h"
#include "swept/io/bpt.h"
#include "swept/math/parallel.h"
#include "swept/surface/nurbs_surface.h"
#include "swept/surface/patch_mesh.h"
#include "swept/surface/surface_grid.h"

#ifndef SWEPT_BENCH_DEFAULT_DATA_DIR
#define SWEPT_BENCH_DEFAULT_DATA_DIR "../shared/data"
#endif

namespace {

using swept::BezierPatch;
using swept::NurbsSurface;
using swept::Point3;
using swept::SurfaceGrid;
using swept::Vec3;
using swept::bench::Clock;
using swept::bench::secondsSince;
using swept::bench::SplitMix64;
using swept::bench::Timing;

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "swept-patch-peers: %s\n", message.c_str());
    std::exit(2);
}

std::vector<BezierPatch> readTeapot(const std::string& dir) {
    const std::string path = dir + "/teapot.bpt";
    std::ifstream in(path);
    if (!in) fail("cannot open " + path + " (set SWEPT_DATA_DIR to the folder of teapot.bpt)");
    std::stringstream text;
    text << in.rdbuf();
    swept::BptResult r = swept::readBpt(text.str(), path);
    if (!r.errors.empty()) fail(path + ": " + r.errors.front().message);
    return std::move(r.patches);
}

constexpr int kNetSide = 40;           // P2: control points a side
constexpr int kSpans = kNetSide - 3;   // 37 spans of a cubic
constexpr double kSpanCount = kSpans;  // the knots are k / 37

/// P2's surface: the height field of the header, uniform clamped cubic knots.
NurbsSurface heightField() {
    SplitMix64 rng{11};
    std::vector<Point3> points;
    for (int i = 0; i < kNetSide; ++i)
        for (int j = 0; j < kNetSide; ++j)
            points.emplace_back(i / double(kNetSide - 1), j / double(kNetSide - 1), rng.unit() - 0.5);
    std::vector<double> knots{0.0, 0.0, 0.0};
    for (int k = 0; k <= kSpans; ++k) knots.push_back(k == kSpans ? 1.0 : k / kSpanCount);
    knots.insert(knots.end(), {1.0, 1.0, 1.0});
    std::optional<NurbsSurface> s = swept::bsplineSurface(3, 3, knots, knots, std::move(points));
    if (!s) fail("P2's surface is invalid");
    return *s;
}

// ---------------------------------------------------------------------------
// OCCT

/// Positions and unit normals of OCCT's evaluation, one grid after another.
struct OcctSamples {
    std::vector<Point3> positions;
    std::vector<Vec3> normals;
    std::vector<double> crossRatio;  // |D1U ^ D1V| / max(|D1U|, |D1V|)^2, to skip vanishing ones in checks
};

TColgp_Array2OfPnt occtPoles(const std::vector<Point3>& points, int rows, int cols) {
    TColgp_Array2OfPnt poles(1, rows, 1, cols);
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j) {
            const Point3& p = points[static_cast<std::size_t>(i * cols + j)];
            poles.SetValue(i + 1, j + 1, gp_Pnt(p.x, p.y, p.z));
        }
    return poles;
}

/// D1 on the grid u × v into out from `offset` on; crossRatio too when
/// `forChecks` (an untimed run, so the timed ones do OCCT's work only).
void occtGrid(const GeomAdaptor_Surface& surface, const std::vector<double>& u, const std::vector<double>& v,
              std::size_t offset, OcctSamples& out, bool forChecks) {
    gp_Pnt P;
    gp_Vec du, dv;
    std::size_t k = offset;
    for (const double a : u)
        for (const double b : v) {
            surface.D1(a, b, P, du, dv);
            const gp_Vec c = du.Crossed(dv);
            const double length = c.Magnitude();
            out.positions[k] = Point3(P.X(), P.Y(), P.Z());
            out.normals[k] = length > 0.0 ? Vec3(c.X(), c.Y(), c.Z()) / length : Vec3(0.0);
            if (forChecks) {
                const double g = std::max(du.Magnitude(), dv.Magnitude());
                out.crossRatio[k] = g > 0.0 ? length / (g * g) : 0.0;
            }
            ++k;
        }
}

void occtTeapot(const std::vector<BezierPatch>& patches, const std::vector<double>& u, const std::vector<double>& v,
                OcctSamples& out, bool forChecks) {
    std::size_t offset = 0;
    for (const BezierPatch& p : patches) {
        const TColgp_Array2OfPnt poles =
            occtPoles(p.points, static_cast<int>(p.countU()), static_cast<int>(p.countV()));
        const Handle(Geom_BezierSurface) surface = new Geom_BezierSurface(poles);
        const GeomAdaptor_Surface adaptor(surface);
        occtGrid(adaptor, u, v, offset, out, forChecks);
        offset += u.size() * v.size();
    }
}

void occtHeightField(const NurbsSurface& s, const std::vector<double>& u, const std::vector<double>& v,
                     OcctSamples& out, bool forChecks) {
    const TColgp_Array2OfPnt poles = occtPoles(s.points, kNetSide, kNetSide);
    TColStd_Array1OfReal knots(1, kSpans + 1);
    TColStd_Array1OfInteger mults(1, kSpans + 1);
    for (int k = 0; k <= kSpans; ++k) {
        knots.SetValue(k + 1, s.knotsU[static_cast<std::size_t>(k + 3)]);
        mults.SetValue(k + 1, k == 0 || k == kSpans ? 4 : 1);
    }
    const Handle(Geom_BSplineSurface) surface = new Geom_BSplineSurface(poles, knots, knots, mults, mults, 3, 3);
    const GeomAdaptor_Surface adaptor(surface);
    occtGrid(adaptor, u, v, 0, out, forChecks);
}

// ---------------------------------------------------------------------------
// Reporting and checks

struct Settings {
    std::string dataDir = SWEPT_BENCH_DEFAULT_DATA_DIR;
    bool quick = false;
};

template <class Run>
Timing timeIt(Run&& run) {
    Timing t;
    for (double& seconds : t.seconds) {
        const Clock::time_point start = Clock::now();
        run();
        seconds = secondsSince(start);
    }
    return t;
}

void printResult(const char* w, const char* peer, const Timing& t, std::size_t triangles, const std::string& note) {
    const double median = t.median();
    std::printf("RESULT\t%s\t%s\ttriangles/s\t%.6f\t%.9f\t%.9f,%.9f,%.9f\t%zu\t%s\n", w, peer,
                double(triangles) / median, median, t.seconds[0], t.seconds[1], t.seconds[2], triangles, note.c_str());
    std::fflush(stdout);
    std::fprintf(stderr, "  %s %-10s %.4f s (%.4f %.4f %.4f), %.3f M triangles/s  %s\n", w, peer, median, t.seconds[0],
                 t.seconds[1], t.seconds[2], double(triangles) / median * 1e-6, note.c_str());
}

std::string ratioNote(bool quick, const Timing& swept, const Timing& occt, const std::string& more) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "vs_occt=%.3f", occt.median() / swept.median());
    return (quick ? "QUICK " : "") + std::string(buffer) + (more.empty() ? "" : " " + more);
}

constexpr double kPositionLimit = 1e-12;  // relative to max(1, |p|)
constexpr double kNormalLimit = 1e-9;

/// One CHECK line with its value and limit; returns whether it passed.
bool check(const char* w, const char* peer, const char* key, double value, double limit) {
    const bool ok = value <= limit;
    std::printf("CHECK\t%s\t%s\t%s\t%.3e\n", w, peer, key, value);
    std::fprintf(stderr, "  %s %-10s %-22s %.3e (limit %.0e)%s\n", w, peer, key, value, limit, ok ? "" : "  FAILED");
    return ok;
}

double positionError(const Point3& a, const Point3& b) { return glm::length(a - b) / std::max(1.0, glm::length(b)); }

/// How many elements of the two results' arrays differ (or differ in number).
std::size_t mismatches(const swept::PatchMesh<double>& a, const swept::PatchMesh<double>& b) {
    const auto count = [](const auto& x, const auto& y) {
        std::size_t n = x.size() > y.size() ? x.size() - y.size() : y.size() - x.size();
        for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k) n += x[k] == y[k] ? 0 : 1;
        return n;
    };
    return count(a.mesh.positions, b.mesh.positions) + count(a.mesh.normals, b.mesh.normals) +
           count(a.mesh.uvs, b.mesh.uvs) + count(a.mesh.indices, b.mesh.indices) +
           count(a.mesh.normalIndices, b.mesh.normalIndices) + count(a.mesh.uvIndices, b.mesh.uvIndices) +
           count(a.turned, b.turned) + count(a.trianglePatch, b.trianglePatch);
}

/// The mesh vertex nearest to p, and the normal of one corner at it.
struct MeshSample {
    Point3 position{0.0};
    Vec3 normal{0.0};
};
MeshSample nearestVertex(const swept::Mesh64& mesh, const Point3& p) {
    std::size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < mesh.positions.size(); ++k)
        if (const double d = glm::length(mesh.positions[k] - p); d < bestDistance) bestDistance = d, best = k;
    MeshSample s{mesh.positions[best], Vec3(0.0)};
    for (std::size_t c = 0; c < mesh.indices.size(); ++c)
        if (mesh.indices[c] == best) {
            s.normal = mesh.normals[mesh.normalIndex(c)];
            break;
        }
    return s;
}

/// A sample of grid `patch`: point (i, j) of an n × m grid.
struct SampleAt {
    std::size_t patch, i, j;
};

/// The fixed samples at fractions of a grid of n × m, away from its edges.
std::vector<std::array<std::size_t, 2>> fixedSamples(std::size_t n, std::size_t m) {
    const std::array<std::array<double, 2>, 4> at{{{0.17, 0.31}, {0.5, 0.5}, {0.77, 0.09}, {0.91, 0.63}}};
    std::vector<std::array<std::size_t, 2>> out;
    for (const auto& f : at)
        out.push_back({std::clamp<std::size_t>(std::size_t(std::lround(f[0] * double(n - 1))), 1, n - 2),
                       std::clamp<std::size_t>(std::size_t(std::lround(f[1] * double(m - 1))), 1, m - 2)});
    return out;
}

/// The largest differences of the grid points from OCCT's (normals only
/// where OCCT's cross product does not nearly vanish).
std::array<double, 2> gridErrors(const std::vector<SurfaceGrid>& grids, const OcctSamples& occt) {
    std::array<double, 2> e{0.0, 0.0};
    std::size_t k = 0;
    for (const SurfaceGrid& g : grids)
        for (std::size_t q = 0; q < g.size(); ++q, ++k) {
            e[0] = std::max(e[0], positionError(g.positions[q], occt.positions[k]));
            if (occt.crossRatio[k] > 1e-6) e[1] = std::max(e[1], glm::length(g.normals[q] - occt.normals[k]));
        }
    return e;
}

/// The CHECKs of one workload: the mesh at the fixed samples (each with the
/// patch it lies in, whose turn flips its normal), the grid at the same
/// samples and everywhere.
bool checkWorkload(const char* w, const swept::PatchMesh<double>& mesh, const std::vector<SurfaceGrid>& grids,
                   const OcctSamples& occt, const std::vector<SampleAt>& samples,
                   const std::vector<std::size_t>& meshPatchOf) {
    double meshPosition = 0.0, meshNormal = 0.0, gridPosition = 0.0, gridNormal = 0.0;
    std::size_t offset = 0;
    std::vector<std::size_t> start;
    for (const SurfaceGrid& g : grids) start.push_back(offset), offset += g.size();
    for (std::size_t s = 0; s < samples.size(); ++s) {
        const SampleAt& a = samples[s];
        const SurfaceGrid& g = grids[a.patch];
        const std::size_t q = a.i * g.countV + a.j, k = start[a.patch] + q;
        const MeshSample m = nearestVertex(mesh.mesh, occt.positions[k]);
        const double sign = mesh.turned[meshPatchOf[s]] ? -1.0 : 1.0;
        meshPosition = std::max(meshPosition, positionError(m.position, occt.positions[k]));
        meshNormal = std::max(meshNormal, glm::length(sign * m.normal - occt.normals[k]));
        gridPosition = std::max(gridPosition, positionError(g.positions[q], occt.positions[k]));
        gridNormal = std::max(gridNormal, glm::length(g.normals[q] - occt.normals[k]));
    }
    const std::array<double, 2> all = gridErrors(grids, occt);
    bool ok = check(w, "swept-mesh", "position_error", meshPosition, kPositionLimit);
    ok = check(w, "swept-mesh", "normal_error", meshNormal, kNormalLimit) && ok;
    ok = check(w, "swept-grid", "position_error", gridPosition, kPositionLimit) && ok;
    ok = check(w, "swept-grid", "normal_error", gridNormal, kNormalLimit) && ok;
    ok = check(w, "swept-grid", "max_position_error_all", all[0], kPositionLimit) && ok;
    ok = check(w, "swept-grid", "max_normal_error_all", all[1], kNormalLimit) && ok;
    return ok;
}

// ---------------------------------------------------------------------------
// The workloads

bool runTeapot(const Settings& s) {
    const std::vector<BezierPatch> patches = readTeapot(s.dataDir);
    const std::size_t n = s.quick ? 8 : 64, count = patches.size();
    const std::size_t triangles = count * 2 * (n - 1) * (n - 1);
    std::fprintf(stderr, "P1: %zu patches, %zu x %zu samples each%s\n", count, n, n, s.quick ? ", QUICK" : "");
    const std::vector<double> t = swept::uniformParameters({0.0, 1.0}, n);

    OcctSamples occt;
    occt.positions.resize(count * n * n);
    occt.normals.resize(count * n * n);
    occt.crossRatio.resize(count * n * n);
    const Timing occtTime = timeIt([&] { occtTeapot(patches, t, t, occt, false); });
    occtTeapot(patches, t, t, occt, true);

    swept::PatchMeshParams params;
    params.samplesU = params.samplesV = static_cast<std::uint32_t>(n);
    std::optional<swept::PatchMesh<double>> mesh;
    const Timing meshTime = timeIt([&] {
        mesh = swept::meshPatches<double>(swept::Span<const BezierPatch>(patches.data(), patches.size()), params);
    });
    if (!mesh) fail("meshPatches failed on the teapot");

    swept::PatchMesh<double> kept;
    bool intoOk = true;
    const Timing intoTime = timeIt([&] {
        intoOk = swept::meshPatchesInto<double>(swept::Span<const BezierPatch>(patches.data(), patches.size()), params,
                                                kept) &&
                 intoOk;
    });
    if (!intoOk) fail("meshPatchesInto failed on the teapot");

    std::vector<SurfaceGrid> grids(count);
    const Timing gridTime = timeIt([&] {
        const std::vector<double> u = swept::uniformParameters({0.0, 1.0}, n);
        for (std::size_t p = 0; p < count; ++p) swept::evalGridInto(patches[p], u, u, grids[p]);
    });

    printResult("P1", "occt", occtTime, triangles, s.quick ? "QUICK evaluation_only" : "evaluation_only");
    printResult("P1", "swept-mesh", meshTime, triangles,
                ratioNote(s.quick, meshTime, occtTime,
                          "mesh_triangles=" + std::to_string(mesh->mesh.triangleCount()) +
                              " vertices=" + std::to_string(mesh->mesh.vertexCount()) + " double"));
    printResult("P1", "swept-mesh-into", intoTime, triangles, ratioNote(s.quick, intoTime, occtTime, "double kept"));
    char points[64];
    std::snprintf(points, sizeof points, "points/s=%.6f", double(count * n * n) / gridTime.median());
    printResult("P1", "swept-grid", gridTime, triangles, ratioNote(s.quick, gridTime, occtTime, points));

    std::vector<SampleAt> samples;
    std::vector<std::size_t> patchOf;
    for (const std::size_t p : {std::size_t(0), std::size_t(5), std::size_t(17), count - 1})
        for (const auto& ij : fixedSamples(n, n)) samples.push_back({p, ij[0], ij[1]}), patchOf.push_back(p);
    const bool same = check("P1", "swept-mesh-into", "into_mismatches", double(mismatches(*mesh, kept)), 0.0);
    return checkWorkload("P1", *mesh, grids, occt, samples, patchOf) && same;
}

bool runHeightField(const Settings& s) {
    const NurbsSurface surface = heightField();
    const std::size_t perSpan = s.quick ? 3 : 28, n = std::size_t(kSpans) * (perSpan - 1) + 1;
    const std::size_t triangles = 2 * (n - 1) * (n - 1);
    std::fprintf(stderr, "P2: 40 x 40 bicubic B-spline, %zu x %zu parameters%s\n", n, n, s.quick ? ", QUICK" : "");
    const std::vector<double> t = swept::uniformParameters({0.0, 1.0}, n);

    OcctSamples occt;
    occt.positions.resize(n * n);
    occt.normals.resize(n * n);
    occt.crossRatio.resize(n * n);
    const Timing occtTime = timeIt([&] { occtHeightField(surface, t, t, occt, false); });
    occtHeightField(surface, t, t, occt, true);

    swept::PatchMeshParams params;
    params.samplesU = params.samplesV = static_cast<std::uint32_t>(perSpan);
    std::optional<swept::PatchMesh<double>> mesh;
    const Timing meshTime = timeIt([&] { mesh = swept::meshSurface<double>(surface, params); });
    if (!mesh) fail("meshSurface failed on P2's surface");

    swept::PatchMesh<double> kept;
    bool intoOk = true;
    const Timing intoTime = timeIt([&] { intoOk = swept::meshSurfaceInto<double>(surface, params, kept) && intoOk; });
    if (!intoOk) fail("meshSurfaceInto failed on P2's surface");

    std::vector<SurfaceGrid> grids(1);
    const Timing gridTime = timeIt([&] {
        const std::vector<double> u = swept::uniformParameters({0.0, 1.0}, n);
        swept::evalGridInto(surface, u, u, grids[0]);
    });

    printResult("P2", "occt", occtTime, triangles, s.quick ? "QUICK evaluation_only" : "evaluation_only");
    printResult("P2", "swept-mesh", meshTime, triangles,
                ratioNote(s.quick, meshTime, occtTime,
                          "mesh_triangles=" + std::to_string(mesh->mesh.triangleCount()) +
                              " vertices=" + std::to_string(mesh->mesh.vertexCount()) + " double"));
    printResult("P2", "swept-mesh-into", intoTime, triangles, ratioNote(s.quick, intoTime, occtTime, "double kept"));
    char points[64];
    std::snprintf(points, sizeof points, "points/s=%.6f", double(n * n) / gridTime.median());
    printResult("P2", "swept-grid", gridTime, triangles, ratioNote(s.quick, gridTime, occtTime, points));

    // Fixed samples inside knot spans (not on a span's edge, where the mesh
    // averages the normals of the patches meeting there); the mesh's patch
    // of sample (i, j) is (i / (perSpan - 1)) · 37 + j / (perSpan - 1).
    std::vector<SampleAt> samples;
    std::vector<std::size_t> patchOf;
    for (auto ij : fixedSamples(n, n)) {
        for (std::size_t& x : ij)
            if (x % (perSpan - 1) == 0) ++x;
        samples.push_back({0, ij[0], ij[1]});
        patchOf.push_back(ij[0] / (perSpan - 1) * kSpans + ij[1] / (perSpan - 1));
    }
    const bool same = check("P2", "swept-mesh-into", "into_mismatches", double(mismatches(*mesh, kept)), 0.0);
    return checkWorkload("P2", *mesh, grids, occt, samples, patchOf) && same;
}

}  // namespace

int main() {
    swept::setThreadCount(1);  // one thread, as the peers are run
    Settings s;
    if (const char* d = std::getenv("SWEPT_DATA_DIR")) s.dataDir = d;
    if (const char* q = std::getenv("PEERS_QUICK"); q && std::string_view(q) == "1") s.quick = true;
    bool ok = runTeapot(s);
    ok = runHeightField(s) && ok;
    return ok ? 0 : 1;
}
