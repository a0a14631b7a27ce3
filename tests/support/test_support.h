// Helpers shared by the test programs.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <functional>
#include <type_traits>

#include "swept/curve/bezier_chain.h"
#include "swept/curve/bspline.h"
#include "swept/curve/nurbs.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/math/interval.h"
#include "swept/math/sanitizer.h"
#include "swept/math/vec.h"
#include "swept/mesh/mesh.h"
#include "swept/surface/nurbs_surface.h"

namespace glm {
/// Readable failure messages for glm vectors (found by argument-dependent lookup).
void PrintTo(const dvec3& v, std::ostream* os);
void PrintTo(const dvec2& v, std::ostream* os);
}  // namespace glm

namespace swept::test {

/// The course's reference folder: $SWEPT_REFERENCE_DIR, else the shared
/// folder beside the checkout; nullopt if it is not there.
std::optional<std::string> referenceDir();

/// Skips the current test (with a message) when the reference folder is absent.
#define SWEPT_REQUIRE_REFERENCE(dirVar)                                                     \
    const auto dirVar##Opt = ::swept::test::referenceDir();                                 \
    if (!dirVar##Opt) GTEST_SKIP() << "reference data not found (set SWEPT_REFERENCE_DIR)"; \
    const std::string dirVar = *dirVar##Opt

/// The shared models: $SWEPT_DATA_DIR, else the shared data folder beside
/// the checkout; nullopt if it is not there (no README.md in it).
std::optional<std::string> dataDir();

/// Skips the current test (with a message) when the data folder is absent.
#define SWEPT_REQUIRE_DATA(dirVar)                                                  \
    const auto dirVar##Opt = ::swept::test::dataDir();                              \
    if (!dirVar##Opt) GTEST_SKIP() << "shared data not found (set SWEPT_DATA_DIR)"; \
    const std::string dirVar = *dirVar##Opt

/// Whole file as a string; empty optional if unreadable.
std::optional<std::string> readFile(const std::string& path);

/// Writes `text` to dir/name (binary) and returns that path.
std::string writeFile(const std::string& dir, const std::string& name, const std::string& text);

/// Whether something exists at this path.
bool fileExists(const std::string& path);

/// A fresh empty directory under the system temporary directory ($TMPDIR, else /tmp), removed with its
/// contents when the test program exits (SWEPT_KEEP_TEST_FILES=1 keeps it for a look afterwards).
std::string makeTempDir();

/// Result of running a program.
struct RunResult {
    int status = -1;  ///< exit status, or -1 if it did not exit normally
    std::string out;
    std::string err;
};

/// Runs the swept program with these arguments (no shell), feeding `input`
/// to its standard input.
RunResult runSwept(const std::vector<std::string>& args, const std::string& input = {});

/// Runs a command through the shell: its standard output, or nullopt if it
/// could not start or did not exit with status 0.
std::optional<std::string> commandOutput(const std::string& command);

/// Why an independent reader in tests/interop (an npm package at this
/// version, run by node) cannot run here, or "" when it can.
std::string nodePackageMissing(const std::string& package, const std::string& version);

/// In a test: skips it when the package cannot run, or fails it where
/// SWEPT_REQUIRE_INTEROP=1 says the oracles must run (scripts/test.sh).
#define SWEPT_REQUIRE_NODE_PACKAGE(package, version)                                                                \
    if (const std::string why_ = ::swept::test::nodePackageMissing(package, version); !why_.empty()) {              \
        const char* require_ = std::getenv("SWEPT_REQUIRE_INTEROP");                                                \
        if (require_ != nullptr && std::string(require_) == "1") FAIL() << why_ << ", and SWEPT_REQUIRE_INTEROP=1"; \
        GTEST_SKIP() << why_;                                                                                       \
    }

/// The SVG files of tests/data/svg (the path corpus) and, with `filled`,
/// of tests/data/svg/filled (whole drawings), in sorted order.
std::vector<std::string> svgCorpus(bool filled);

/// V - E + F of the mesh's positions, each edge counted once: 2 - 2g for a
/// closed surface of genus g, summed over its components.
long eulerCharacteristic(const Mesh& m);

/// A mesh read back with tinyobjloader, triangulated, one shape merged.
struct ObjMesh {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals;
    std::vector<glm::dvec2> uvs;
    struct Corner {
        int v = -1, n = -1, t = -1;
    };
    std::vector<Corner> corners;  ///< 3 per face
    std::vector<std::string> shapeNames;
};
std::optional<ObjMesh> readObj(const std::string& path, std::string* error = nullptr);

/// Deterministic random numbers for property tests.
class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
    /// A parameter of [i.lo, i.hi), as uniform(i.lo, i.hi).
    double uniform(const Interval& i) { return uniform(i.lo, i.hi); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
    glm::dvec3 point(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
    glm::dvec3 unitVector();
    std::mt19937_64& engine() { return engine_; }

private:
    std::mt19937_64 engine_;
};

/// A random point of [lo, hi]^2 or [lo, hi]^3 (as Point2 or Point3).
template <class P>
P randomPoint(Rng& rng, double lo, double hi) {
    if constexpr (std::is_same_v<P, Point2>)
        return {rng.uniform(lo, hi), rng.uniform(lo, hi)};
    else
        return rng.point(lo, hi);
}

/// The shape of the random B-splines and NURBS of the property tests:
/// degree 1..maxDegree, p+1..p+1+maxExtraPoints control points in
/// [-1, 1]^3, knots clamped or not (a coin), starting anywhere in [-3, 3]
/// with gaps in [0.2, 1], each interior knot repeating the last with
/// probability `repeat`, up to multiplicity p (p + 1, a jump in the curve,
/// when `breaks`).
struct RandomSplineShape {
    int maxDegree = 7;
    int maxExtraPoints = 8;
    bool breaks = false;
    double repeat = 0.35;
};

/// A random valid B-spline of that shape (drawn again until validate accepts it).
BSpline randomBSpline(Rng& rng, const RandomSplineShape& shape = {});

/// A random valid NURBS curve of that shape; each control point is followed
/// by its weight, log-uniform in [1/4, 4] when `rational`, else 1 (and then
/// drawn with the same numbers as randomBSpline).
Nurbs randomNurbs(Rng& rng, bool rational, const RandomSplineShape& shape = {});

/// A double of uniformly random bits (every exponent alike, subnormals and
/// both zeros included), drawn again until it is finite.
double randomFiniteBits(Rng& rng);

/// The rational quadratic quarter of the unit circle in the xy-plane from
/// (1, 0, 0) to (0, 1, 0): degree 2 on knots 0,0,0,1,1,1, weights 1, √2/2, 1.
Nurbs quarterCircleNurbs();

/// A flat B-spline sheet of degree 1 in u and 2 in v, one span each way on
/// [0, 1]², with P_ij = (i, j, 0) for i < 2, j < 3: a net whose order (u- or
/// v-major) shows in any listing of its points.
NurbsSurface flatSheet();

/// Control points of a random piecewise cubic Bézier curve: 1..maxPieces
/// pieces (3·pieces + 1 points), each point in [lo, hi]^3.
inline std::vector<Point3> randomPiecewisePoints(Rng& rng, int maxPieces, double lo, double hi) {
    std::vector<Point3> cp;
    const int pieces = rng.integer(1, maxPieces);
    for (int k = 0; k < 3 * pieces + 1; ++k) cp.push_back(rng.point(lo, hi));
    return cp;
}

/// The shape of random Bézier chains: 1..maxPieces pieces of degree
/// 1..maxDegree over breaks starting in [-firstBreak, firstBreak] with gaps
/// in [minGap, maxGap]; when rational, each control point is followed by a
/// weight uniform in [minWeight, maxWeight]. Joined chains start each piece
/// at the last point of the one before.
struct RandomChainShape {
    int maxPieces = 3;
    int maxDegree = 7;
    double firstBreak = 3.0;
    double minGap = 0.2, maxGap = 3.0;
    double minWeight = 0.2, maxWeight = 5.0;
    bool joined = true;
};

/// A random Bézier chain of that shape whose control points are drawn by
/// `point()` (after the piece count and the first break).
template <class PointFn>
BezierChain randomChain(Rng& rng, bool rational, const RandomChainShape& shape, PointFn point) {
    BezierChain chain;
    const int pieces = rng.integer(1, shape.maxPieces);
    double u = rng.uniform(-shape.firstBreak, shape.firstBreak);
    chain.breaks.push_back(u);
    Point3 start = shape.joined ? point() : Point3{0.0};
    for (int k = 0; k < pieces; ++k) {
        BezierPiece piece;
        const int n = rng.integer(1, shape.maxDegree);
        for (int i = 0; i <= n; ++i) {
            piece.cp.push_back(shape.joined && i == 0 ? start : point());
            if (rational) piece.weights.push_back(rng.uniform(shape.minWeight, shape.maxWeight));
        }
        start = piece.cp.back();
        chain.pieces.push_back(piece);
        u += rng.uniform(shape.minGap, shape.maxGap);
        chain.breaks.push_back(u);
    }
    return chain;
}

/// A cubic Bézier piece in closed form, term by term:
///   B(t)   = (1-t)^3 P0 + 3t(1-t)^2 P1 + 3t^2(1-t) P2 + t^3 P3,
///   B'(t)  = 3[(1-t)^2 (P1-P0) + 2t(1-t)(P2-P1) + t^2 (P3-P2)],
///   B''(t) = 6[(1-t)(P2 - 2P1 + P0) + t(P3 - 2P2 + P1)].
inline Point3 bernstein(const CubicBezier<Point3>& b, double t) {
    const double s = 1.0 - t;
    return s * s * s * b.cp[0] + 3.0 * t * s * s * b.cp[1] + 3.0 * t * t * s * b.cp[2] + t * t * t * b.cp[3];
}
inline Vec3 bernsteinD1(const CubicBezier<Point3>& b, double t) {
    const double s = 1.0 - t;
    return 3.0 * (s * s * (b.cp[1] - b.cp[0]) + 2.0 * t * s * (b.cp[2] - b.cp[1]) + t * t * (b.cp[3] - b.cp[2]));
}
inline Vec3 bernsteinD2(const CubicBezier<Point3>& b, double t) {
    return 6.0 * ((1.0 - t) * (b.cp[2] - 2.0 * b.cp[1] + b.cp[0]) + t * (b.cp[3] - 2.0 * b.cp[2] + b.cp[1]));
}

/// Distance from x to the segment [a, b] (to a when the segment is a point).
template <class P>
double distanceToSegment(const P& x, const P& a, const P& b) {
    const P e = b - a;
    const double ee = glm::dot(e, e);
    const double s = ee > 0.0 ? std::clamp(glm::dot(x - a, e) / ee, 0.0, 1.0) : 0.0;
    return glm::length(x - (a + s * e));
}

/// A measured number for a test's report, in scientific notation (3 digits).
std::string scientific(double x);

/// A rotation about a unit axis by an angle (Rodrigues' formula), with a
/// translation after it.
struct RigidMotion {
    glm::dvec3 axis{0.0, 0.0, 1.0};
    double angle = 0.0;
    glm::dvec3 offset{0.0};

    [[nodiscard]] glm::dvec3 rotate(const glm::dvec3& v) const {
        const double c = std::cos(angle), s = std::sin(angle);
        return c * v + s * glm::cross(axis, v) + (1.0 - c) * glm::dot(axis, v) * axis;
    }
    [[nodiscard]] glm::dvec3 apply(const glm::dvec3& p) const { return rotate(p) + offset; }
};

/// A random rotation and a translation of up to maxOffset per coordinate.
inline RigidMotion randomMotion(Rng& rng, double maxOffset = 10.0) {
    return {rng.unitVector(), rng.uniform(-M_PI, M_PI), rng.point(-maxOffset, maxOffset)};
}

/// A Bézier piece's point in Bernstein form, written out directly (no de
/// Casteljau): an evaluator independent of the library's.
Point3 bernsteinPoint(const BezierPiece& piece, double t);

/// The smallest value of f on [t0, t1]: f on `grid` equal cells, then
/// golden-section search (`iterations` steps) on the two cells beside the
/// best grid point. Never above the best value it evaluated.
double minimumOnGrid(const std::function<double(double)>& f, double t0, double t1, int grid, int iterations);

/// A goblet-like profile with a corner (creases), revolved: it has separate
/// normal and uv indices, poles and seams, so it exercises every index path
/// of a mesh writer.
Mesh creasedRevolutionMesh();
/// A torus by sweeping a circle along a circle: per-vertex normals, seams,
/// closed.
Mesh torusMesh();

}  // namespace swept::test
