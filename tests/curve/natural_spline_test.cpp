// Properties of the C2 interpolating cubic splines (curve/natural_spline.h)
// and of their tridiagonal solvers: agreement with a dense Gaussian
// elimination written here, interpolation, C2 joints, the end conditions,
// and exact reproduction of cubics by the clamped spline.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/hermite.h"
#include "swept/curve/natural_spline.h"
#include "swept/curve/piecewise_cubic.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Dense n x n system A x = b, solved by Gaussian elimination with partial
/// pivoting, one Vec3 right-hand side.
struct DenseSystem {
    std::size_t n;
    std::vector<double> a;  // row-major
    std::vector<Vec3> b;
    explicit DenseSystem(std::size_t size) : n(size), a(size * size, 0.0), b(size, Vec3(0.0)) {}
    double& at(std::size_t i, std::size_t j) { return a[i * n + j]; }

    std::vector<Vec3> solve() const {
        std::vector<double> m = a;
        std::vector<Vec3> r = b;
        for (std::size_t col = 0; col < n; ++col) {
            std::size_t pivot = col;
            for (std::size_t i = col + 1; i < n; ++i)
                if (std::abs(m[i * n + col]) > std::abs(m[pivot * n + col])) pivot = i;
            for (std::size_t j = 0; j < n; ++j) std::swap(m[col * n + j], m[pivot * n + j]);
            std::swap(r[col], r[pivot]);
            for (std::size_t i = col + 1; i < n; ++i) {
                const double f = m[i * n + col] / m[col * n + col];
                for (std::size_t j = col; j < n; ++j) m[i * n + j] -= f * m[col * n + j];
                r[i] -= f * r[col];
            }
        }
        std::vector<Vec3> x(n);
        for (std::size_t i = n; i-- > 0;) {
            Vec3 s = r[i];
            for (std::size_t j = i + 1; j < n; ++j) s -= m[i * n + j] * x[j];
            x[i] = s / m[i * n + i];
        }
        return x;
    }
};

double maxNorm(const std::vector<Vec3>& v) {
    double m = 0.0;
    for (const Vec3& x : v) m = std::max(m, maxAbs(x));
    return m;
}

std::vector<Point3> randomPoints(Rng& rng, std::size_t n) {
    std::vector<Point3> p(n);
    for (Point3& q : p) q = rng.point(-5.0, 5.0);
    return p;
}

/// The tangents D_i = C'(i) of a spline, read off its Bézier pieces
/// (3(b1 - b0) at the start of each piece, 3(b3 - b2) at the end of the last).
std::vector<Vec3> tangentsOf(const PiecewiseCubic& c) {
    std::vector<Vec3> d;
    for (const auto& piece : c.pieces) d.push_back(3.0 * (piece.cp[1] - piece.cp[0]));
    d.push_back(3.0 * (c.pieces.back().cp[3] - c.pieces.back().cp[2]));
    return d;
}

/// The conditions on the unknown tangents, written from the Bézier form of
/// piece i (b1 = P_i + D_i/3, b2 = P_{i+1} - D_{i+1}/3):
///   C''_i(0) = 6(b0 - 2 b1 + b2) = 6(P_{i+1} - P_i) - 4 D_i - 2 D_{i+1},
///   C''_i(1) = 6(b1 - 2 b2 + b3) = -6(P_{i+1} - P_i) + 2 D_i + 4 D_{i+1}.
/// Row for "C''_{i-1}(1) = C''_i(0)" at point i (pieces mod m for a loop).
void addC2Row(DenseSystem& s, std::size_t row, const std::vector<Point3>& p, std::size_t prev, std::size_t i,
              std::size_t next) {
    // C''_{i-1}(1) - C''_i(0) = 0:
    // -6(P_i - P_prev) + 2 D_prev + 4 D_i - 6(P_next - P_i) + 4 D_i + 2 D_next = 0.
    s.at(row, prev) += 2.0;
    s.at(row, i) += 8.0;
    s.at(row, next) += 2.0;
    s.b[row] = 6.0 * (p[next] - p[prev]);
}

void checkC2Joints(const PiecewiseCubic& c, bool closed, double tol) {
    const std::size_t n = c.pieceCount();
    for (std::size_t j = 1; j <= (closed ? n : n - 1); ++j) {
        const auto& a = c.pieces[j - 1];
        const auto& b = c.pieces[j % n];
        EXPECT_EQ(a.cp[3], b.cp[0]) << "joint " << j;
        EXPECT_LE(maxAbs(a.derivative().eval(1.0) - b.derivative().eval(0.0)), tol) << "C1 at joint " << j;
        EXPECT_LE(maxAbs(a.derivative().derivative().eval(1.0) - b.derivative().derivative().eval(0.0)), tol)
            << "C2 at joint " << j;
    }
}

/// Tolerance of the interpolation and joint checks of the random splines.
constexpr double kInterpolantTol = 1e-12;

/// For 500 random point sets p of minPoints to 30 points (the count drawn
/// first) from the seed: the natural spline through p (closed: the periodic
/// one) must exist and have n - 1 pieces (closed: n), with C(i) = P_i at every
/// point and C2 joints (closed: at the seam too), to kInterpolantTol; then
/// check(p, spline) tests the rest.
template <class Check>
void forEachRandomC2Spline(std::uint64_t seed, int minPoints, bool closed, const Check& check) {
    Rng rng(seed);
    for (int trial = 0; trial < 500; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(minPoints, 30));
        const auto p = randomPoints(rng, n);
        const auto c = closed ? periodicCubicSpline(p) : naturalCubicSpline(p);
        ASSERT_TRUE(c);
        ASSERT_EQ(c->pieceCount(), closed ? n : n - 1);
        for (std::size_t i = 0; i < n; ++i) EXPECT_LE(maxAbs(c->eval(static_cast<double>(i)) - p[i]), kInterpolantTol);
        checkC2Joints(*c, closed, kInterpolantTol);
        check(p, *c);
    }
}

TEST(Tridiagonal, ThomasAndShermanMorrisonMatchDenseElimination) {
    Rng rng(1301);
    double worst = 0.0, worstCyclic = 0.0;
    for (int trial = 0; trial < 500; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(1, 40));
        // Strictly diagonally dominant rows with random signs.
        std::vector<double> sub(n), diag(n), super(n);
        std::vector<Vec3> rhs(n);
        for (std::size_t i = 0; i < n; ++i) {
            sub[i] = rng.uniform(-1.0, 1.0);
            super[i] = rng.uniform(-1.0, 1.0);
            diag[i] = (std::abs(sub[i]) + std::abs(super[i]) + rng.uniform(0.1, 2.0)) * (rng.integer(0, 1) ? 1 : -1);
            rhs[i] = rng.point(-10.0, 10.0);
        }
        DenseSystem plain(n), cyclic(n);
        for (std::size_t i = 0; i < n; ++i) {
            plain.at(i, i) = diag[i];
            if (i > 0) plain.at(i, i - 1) = sub[i];
            if (i + 1 < n) plain.at(i, i + 1) = super[i];
            plain.b[i] = rhs[i];
            cyclic.at(i, i) += diag[i];
            cyclic.at(i, (i + n - 1) % n) += sub[i];
            cyclic.at(i, (i + 1) % n) += super[i];
            cyclic.b[i] = rhs[i];
        }
        const auto x = solveTridiagonal(sub, diag, super, rhs);
        ASSERT_TRUE(x);
        const auto ref = plain.solve();
        for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, maxAbs((*x)[i] - ref[i]) / maxNorm(ref));
        if (n >= 3) {
            const auto y = solveCyclicTridiagonal(sub, diag, super, rhs);
            ASSERT_TRUE(y);
            const auto refCyclic = cyclic.solve();
            for (std::size_t i = 0; i < n; ++i)
                worstCyclic = std::max(worstCyclic, maxAbs((*y)[i] - refCyclic[i]) / maxNorm(refCyclic));
        } else {
            EXPECT_FALSE(solveCyclicTridiagonal(sub, diag, super, rhs));
        }
    }
    EXPECT_LE(worst, 1e-14);
    EXPECT_LE(worstCyclic, 1e-13);
    RecordProperty("worstRelativeError", scientific(worst));
    RecordProperty("worstCyclicRelativeError", scientific(worstCyclic));

    // Failures: mismatched sizes, no equations, a zero pivot.
    const std::vector<double> one{1.0}, two{1.0, 1.0}, zeros{0.0, 0.0};
    const std::vector<Vec3> r2{Vec3(1.0), Vec3(2.0)};
    EXPECT_FALSE(solveTridiagonal(one, two, two, r2));
    EXPECT_FALSE(
        solveTridiagonal(std::vector<double>{}, std::vector<double>{}, std::vector<double>{}, std::vector<Vec3>{}));
    EXPECT_FALSE(solveTridiagonal(two, zeros, two, r2));
    // [1 1; 1 1] is singular: the second pivot is 0.
    EXPECT_FALSE(solveTridiagonal(two, two, two, r2));
}

TEST(NaturalCubicSpline, InterpolatesWithC2JointsAndFlatEnds) {
    forEachRandomC2Spline(1302, 2, /*closed=*/false, [](const std::vector<Point3>& p, const PiecewiseCubic& c) {
        const std::size_t n = p.size();
        EXPECT_LE(maxAbs(c.secondDerivative(0.0)), kInterpolantTol);
        EXPECT_LE(maxAbs(c.secondDerivative(static_cast<double>(n - 1))), kInterpolantTol);
        // Against the dense solve of the same conditions: C2 at interior
        // points, C'' = 0 at both ends.
        DenseSystem s(n);
        for (std::size_t i = 1; i + 1 < n; ++i) addC2Row(s, i, p, i - 1, i, i + 1);
        s.at(0, 0) = -4.0;
        s.at(0, 1) = -2.0;
        s.b[0] = -6.0 * (p[1] - p[0]);  // C''_0(0) = 0
        s.at(n - 1, n - 2) = 2.0;
        s.at(n - 1, n - 1) = 4.0;  // C''_{n-2}(1) = 0
        s.b[n - 1] = 6.0 * (p[n - 1] - p[n - 2]);
        const auto expected = s.solve();
        const auto d = tangentsOf(c);
        for (std::size_t i = 0; i < n; ++i) EXPECT_LE(maxAbs(d[i] - expected[i]), 1e-12) << "D_" << i;
    });
    // Two points: the straight segment at constant speed.
    const std::vector<Point3> two{{1, 2, 3}, {4, 6, 3}};
    const auto line = *naturalCubicSpline(two);
    for (int k = 0; k <= 4; ++k) {
        const double u = k / 4.0;
        EXPECT_LE(maxAbs(line.eval(u) - (two[0] + u * (two[1] - two[0]))), 8.0 * kEps * 6.0);
        EXPECT_LE(maxAbs(line.derivative(u) - (two[1] - two[0])), 16.0 * kEps * 6.0);
    }
    EXPECT_FALSE(naturalCubicSpline(std::vector<Point3>{{1, 2, 3}}));
}

/// Bending energy E = integral of |C''(u)|^2 du; C'' is linear on a piece,
/// so each piece contributes (|a|^2 + a·b + |b|^2)/3 with a = C''(0), b = C''(1).
double bendingEnergy(const PiecewiseCubic& c) {
    double e = 0.0;
    for (const auto& piece : c.pieces) {
        const auto dd = piece.derivative().derivative();
        const Vec3 a = dd.eval(0.0), b = dd.eval(1.0);
        e += (lengthSquared(a) + glm::dot(a, b) + lengthSquared(b)) / 3.0;
    }
    return e;
}

TEST(NaturalCubicSpline, MinimizesBendingEnergyAmongInterpolants) {
    // Holladay's theorem (de Boor, chapter V): of all C1 piecewise cubics
    // through the points on u = 0..n-1, the natural spline has the least
    // integral of |C''|^2; clamped splines with other end tangents and
    // Hermite splines with perturbed tangents have more.
    Rng rng(1305);
    for (int trial = 0; trial < 300; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(3, 12));
        const auto p = randomPoints(rng, n);
        const auto natural = *naturalCubicSpline(p);
        const double e = bendingEnergy(natural);
        const auto d = tangentsOf(natural);
        std::vector<Vec3> perturbed = d;
        const std::size_t i = static_cast<std::size_t>(rng.integer(0, static_cast<int>(n) - 1));
        perturbed[i] += 1e-3 * rng.unitVector();
        EXPECT_GT(bendingEnergy(*hermiteSpline(p, perturbed)), e);
        EXPECT_GT(bendingEnergy(*clampedCubicSpline(p, d.front() + 1e-3 * rng.unitVector(), d.back())), e);
        // The natural spline is the clamped spline with its own end tangents.
        EXPECT_NEAR(bendingEnergy(*clampedCubicSpline(p, d.front(), d.back())), e, 1e-10 * e);
    }
}

TEST(PeriodicCubicSpline, ClosesWithC2AndMatchesTheDenseCyclicSolve) {
    forEachRandomC2Spline(1303, 3, /*closed=*/true, [](const std::vector<Point3>& p, const PiecewiseCubic& c) {
        const std::size_t n = p.size();
        EXPECT_EQ(c.pieces.back().cp[3], p[0]);
        DenseSystem s(n);
        for (std::size_t i = 0; i < n; ++i) addC2Row(s, i, p, (i + n - 1) % n, i, (i + 1) % n);
        const auto expected = s.solve();
        const auto d = tangentsOf(c);
        for (std::size_t i = 0; i < n; ++i) EXPECT_LE(maxAbs(d[i] - expected[i]), 1e-12) << "D_" << i;
    });
    EXPECT_FALSE(periodicCubicSpline(std::vector<Point3>{{0, 0, 0}, {1, 0, 0}}));
}

TEST(ClampedCubicSpline, ReproducesCubicsAndMatchesTheDenseSolve) {
    Rng rng(1304);
    for (int trial = 0; trial < 500; ++trial) {
        // f(u) = c0 + c1 u + c2 u^2 + c3 u^3 sampled at u = 0..n-1, scaled so
        // f stays O(1) on the domain.
        const std::size_t n = static_cast<std::size_t>(rng.integer(2, 20));
        const double w = 1.0 / static_cast<double>(n - 1);
        const std::array<Vec3, 4> cf{rng.point(-1, 1), w * rng.point(-1, 1), w * w * rng.point(-1, 1),
                                     w * w * w * rng.point(-1, 1)};
        auto f = [&](double u) { return cf[0] + u * (cf[1] + u * (cf[2] + u * cf[3])); };
        auto df = [&](double u) { return cf[1] + u * (2.0 * cf[2] + u * 3.0 * cf[3]); };
        auto ddf = [&](double u) { return 2.0 * cf[2] + 6.0 * u * cf[3]; };
        std::vector<Point3> p(n);
        for (std::size_t i = 0; i < n; ++i) p[i] = f(static_cast<double>(i));
        const double end = static_cast<double>(n - 1);
        const auto c = clampedCubicSpline(p, df(0.0), df(end));
        ASSERT_TRUE(c);
        ASSERT_EQ(c->pieceCount(), n - 1);
        for (int k = 0; k <= 40; ++k) {
            const double u = rng.uniform(0.0, end);
            EXPECT_LE(maxAbs(c->eval(u) - f(u)), 1e-13) << "u " << u;
            EXPECT_LE(maxAbs(c->derivative(u) - df(u)), 1e-13) << "u " << u;
            EXPECT_LE(maxAbs(c->secondDerivative(u) - ddf(u)), 1e-12) << "u " << u;
        }

        // Random data and end tangents: C2, the given end tangents, and the
        // dense solve of the interior C2 rows with D_0, D_{n-1} fixed.
        const auto q = randomPoints(rng, n);
        const Vec3 d0 = rng.point(-5, 5), d1 = rng.point(-5, 5);
        const auto r = *clampedCubicSpline(q, d0, d1);
        checkC2Joints(r, false, 1e-12);
        const auto d = tangentsOf(r);
        EXPECT_LE(maxAbs(d.front() - d0), 1e-14 * 8.0);
        EXPECT_LE(maxAbs(d.back() - d1), 1e-14 * 8.0);
        DenseSystem s(n);
        s.at(0, 0) = 1.0;
        s.b[0] = d0;
        s.at(n - 1, n - 1) = 1.0;
        s.b[n - 1] = d1;
        for (std::size_t i = 1; i + 1 < n; ++i) addC2Row(s, i, q, i - 1, i, i + 1);
        const auto expected = s.solve();
        for (std::size_t i = 0; i < n; ++i) EXPECT_LE(maxAbs(d[i] - expected[i]), 1e-12) << "D_" << i;
    }
    EXPECT_FALSE(clampedCubicSpline(std::vector<Point3>{{0, 0, 0}}, Vec3(0.0), Vec3(0.0)));
}

}  // namespace
}  // namespace swept::test
