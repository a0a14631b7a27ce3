// Helpers shared by the test programs.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <functional>

#include "swept/curve/bezier_chain.h"
#include "swept/math/vec.h"
#include "swept/mesh/mesh.h"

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

/// Whole file as a string; empty optional if unreadable.
std::optional<std::string> readFile(const std::string& path);

/// A fresh empty directory under the system temporary directory.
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
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
    glm::dvec3 point(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
    glm::dvec3 unitVector();
    std::mt19937_64& engine() { return engine_; }

private:
    std::mt19937_64 engine_;
};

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

}  // namespace swept::test
