// The vectorized batch of curve/batch.h against the scalar evaluation it
// promises to match bit for bit: PiecewiseCubic::locate picks the piece and
// t, CubicPolynomial (toPolynomial of that piece) gives the values. Every
// instruction set the CPU runs is tried, every order, 2D and 3D, both
// layouts, sorted and unsorted parameters, and counts that are not a
// multiple of any vector width.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "swept/curve/batch.h"
#include "swept/curve/bezier_chain.h"
#include "swept/curve/bspline.h"
#include "swept/curve/cubic_polynomial.h"
#include "swept/curve/piecewise_cubic.h"

namespace swept {
namespace {

/// The bits of a double, so that equality means the same number to the
/// last bit (and tells 0 from -0).
std::uint64_t bitsOf(double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

/// Derivative `order` of `c` at u by the scalar code the batch must match.
Vec3 scalarReference(const PiecewiseCubic& c, double u, int order) {
    const PieceParam at = c.locate(u);
    const CubicPolynomial p = toPolynomial(c.pieces[at.piece]);
    if (order == 0) return p.eval(at.t);
    if (order == 1) return p.derivative(at.t);
    return p.secondDerivative(at.t);
}

/// A piecewise cubic of `pieces` random segments (C0 or not: it does not matter here).
PiecewiseCubic randomCurve(std::mt19937_64& rng, std::size_t pieces) {
    std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
    PiecewiseCubic c;
    for (std::size_t k = 0; k < pieces; ++k) {
        CubicBezier<Point3> b;
        for (auto& p : b.cp) p = {coordinate(rng), coordinate(rng), coordinate(rng)};
        c.pieces.push_back(b);
    }
    return c;
}

/// `count` parameters on [lo, hi] of the domain [0, pieces]: random ones,
/// with the ends, the joints, the values just beside them, and (unless
/// sorted) a few outside the domain and a NaN, all of which the batch clamps
/// as locate does.
std::vector<double> parameters(std::mt19937_64& rng, std::size_t count, std::size_t pieces, bool sorted) {
    const double hi = static_cast<double>(pieces);
    std::vector<double> special{0.0, hi, std::nextafter(hi, 0.0), std::nextafter(0.0, 1.0)};
    for (std::size_t k = 1; k < pieces; ++k) {
        const double joint = static_cast<double>(k);
        special.insert(special.end(), {joint, std::nextafter(joint, 0.0), std::nextafter(joint, hi)});
    }
    if (!sorted)
        special.insert(special.end(),
                       {-1.0, -0.0, hi + 0.5, 1e300, -std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()});
    std::uniform_real_distribution<double> inside(0.0, hi);
    std::vector<double> u;
    for (std::size_t i = 0; i < count; ++i)
        u.push_back(i % 5 == 0 && i / 5 < special.size() ? special[i / 5] : inside(rng));
    if (sorted) std::sort(u.begin(), u.end());
    return u;
}

/// Runs the batch on every combination of order, dims and layout for one
/// set of parameters and compares each value bit for bit.
void expectBitIdentical(const PiecewiseCubic& curve, const std::vector<double>& u, bool ascending,
                        const std::string& what) {
    const PiecewisePowerForm form = powerFormOf(curve);
    const std::size_t n = u.size();
    for (int order = 0; order <= 2; ++order) {
        for (int dims = 2; dims <= 3; ++dims) {
            for (BatchLayout layout : {BatchLayout::Interleaved, BatchLayout::Planar}) {
                BatchOptions options;
                options.order = order;
                options.dims = dims;
                options.layout = layout;
                options.ascending = ascending;
                const std::size_t d = static_cast<std::size_t>(dims);
                const double sentinel = -12345.0;  // one past the end must stay untouched
                std::vector<double> out(static_cast<std::size_t>(order + 1) * n * d + 1, sentinel);
                evaluateBatch(form, Span<const double>(u), options, out.data());
                int mismatches = 0;
                for (int k = 0; k <= order; ++k) {
                    for (std::size_t i = 0; i < n; ++i) {
                        const Vec3 expected = scalarReference(curve, u[i], k);
                        for (std::size_t j = 0; j < d; ++j) {
                            const std::size_t at = layout == BatchLayout::Interleaved
                                                       ? (static_cast<std::size_t>(k) * n + i) * d + j
                                                       : (static_cast<std::size_t>(k) * d + j) * n + i;
                            const double want = expected[static_cast<int>(j)];
                            if (bitsOf(out[at]) != bitsOf(want) && ++mismatches <= 3)
                                ADD_FAILURE() << what << " order " << k << " dims " << dims
                                              << (layout == BatchLayout::Planar ? " planar" : " interleaved")
                                              << " sample " << i << " u = " << u[i] << " coordinate " << j << ": batch "
                                              << out[at] << ", scalar " << want;
                        }
                    }
                }
                EXPECT_EQ(mismatches, 0) << what;
                EXPECT_EQ(out.back(), sentinel) << what << ": wrote past the end";
            }
        }
    }
}

/// Restores the best target when a test ends, whatever it chose.
struct BestTargetAfterwards {
    ~BestTargetAfterwards() { useBatchTarget(""); }
};

TEST(BatchSimd, TargetsIncludeTheBaselineAndTheBest) {
    const std::vector<std::string> targets = batchTargets();
    ASSERT_FALSE(targets.empty());
    EXPECT_EQ(batchTarget(), targets.front());  // the best one by default
#if defined(__x86_64__)
    // The portable baseline is always there, last: SCALAR (one lane), or
    // EMU128 with compilers that Highway trusts with it (GCC 12.3 and later).
    EXPECT_TRUE(targets.back() == "SCALAR" || targets.back() == "EMU128") << targets.back();
    EXPECT_GE(targets.size(), 2u) << "every x86-64 runs SSSE3 or better today";
#endif
    EXPECT_FALSE(useBatchTarget("no such target"));
    EXPECT_EQ(batchTarget(), targets.front());
}

TEST(BatchSimd, EveryTargetMatchesScalarBitForBit) {
    const BestTargetAfterwards restore;
    const std::vector<std::string> targets = batchTargets();
    for (const std::string& target : targets) {
        ASSERT_TRUE(useBatchTarget(target));
        ASSERT_EQ(batchTarget(), target);
        std::mt19937_64 rng(20261224);
        for (std::size_t pieces : {std::size_t{1}, std::size_t{7}}) {
            const PiecewiseCubic curve = randomCurve(rng, pieces);
            for (std::size_t count : {0, 1, 3, 5, 17, 1000}) {
                for (bool sorted : {false, true}) {
                    const std::vector<double> u = parameters(rng, count, pieces, sorted);
                    const std::string what = target + ", " + std::to_string(pieces) + " pieces, " +
                                             std::to_string(count) + (sorted ? " sorted" : " unsorted") + " parameters";
                    expectBitIdentical(curve, u, false, what);
                    if (sorted) expectBitIdentical(curve, u, true, what + " (ascending)");
                }
            }
        }
    }
}

TEST(BatchSimd, UniformBSplineAndBezierChainsMatchScalar) {
    // The course's kinds, W1 and W2 in miniature: a C2 B-spline and a C0
    // Bézier chain, sampled as the workloads do, u_j = (L j) / (N - 1).
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
    std::vector<Point3> points(40);
    for (auto& p : points) p = {coordinate(rng), coordinate(rng), coordinate(rng)};
    const PiecewiseCubic bspline = *uniformCubicBSpline(points);
    const PiecewiseCubic bezier = *piecewiseBezier(Span<const Point3>(points.data(), 37));
    for (const PiecewiseCubic* curve : {&bspline, &bezier}) {
        const std::uint64_t L = curve->pieceCount(), N = 4099;
        std::vector<double> u;
        for (std::uint64_t j = 0; j < N; ++j) u.push_back(static_cast<double>(L * j) / static_cast<double>(N - 1));
        expectBitIdentical(*curve, u, true, "workload sampling");
    }
}

TEST(BatchSimd, EvaluateBatchOfPiecewiseCubicKeepsItsContract) {
    // evaluateBatch on a PiecewiseCubic takes the vectorized path: its
    // values are the power form's, and they agree with evalAt's de
    // Casteljau to rounding.
    std::mt19937_64 rng(11);
    const PiecewiseCubic curve = randomCurve(rng, 5);
    const std::vector<double> u = parameters(rng, 301, 5, false);
    const std::size_t n = u.size();
    std::vector<double> out(3 * n * 3);
    evaluateBatch(curve, Span<const double>(u), 2, 3, out.data());
    for (std::size_t i = 0; i < n; ++i) {
        const double v = std::isnan(u[i]) ? 0.0 : u[i];
        const Vec3 byProtocol[3] = {evalAt(curve, v), derivativeAt(curve, v), secondDerivativeAt(curve, v)};
        for (int k = 0; k < 3; ++k) {
            const Vec3 expected = scalarReference(curve, u[i], k);
            for (int j = 0; j < 3; ++j) {
                const double got = out[(static_cast<std::size_t>(k) * n + i) * 3 + static_cast<std::size_t>(j)];
                EXPECT_EQ(bitsOf(got), bitsOf(expected[j])) << "sample " << i << " order " << k;
                EXPECT_NEAR(got, byProtocol[k][j], 1e-11 * (1.0 + std::abs(byProtocol[k][j])))
                    << "sample " << i << " order " << k;
            }
        }
    }
}

/// A B-spline of degree p on `count` random points with random knots:
/// clamped (p + 1 equal end knots) or not, some interior knots repeated.
BSpline randomBSpline(std::mt19937_64& rng, int p, std::size_t count, bool clamped) {
    std::uniform_real_distribution<double> coordinate(-5.0, 5.0), step(0.1, 1.0);
    BSpline c;
    c.degree = p;
    for (std::size_t i = 0; i < count; ++i) c.points.push_back({coordinate(rng), coordinate(rng), coordinate(rng)});
    const std::size_t knots = count + static_cast<std::size_t>(p) + 1;
    double knot = 0.0;
    for (std::size_t i = 0; i < knots; ++i) {
        const bool end = clamped && (i <= static_cast<std::size_t>(p) || i + static_cast<std::size_t>(p) + 1 >= knots);
        const bool repeat = !end && i > static_cast<std::size_t>(p) + 1 && i % 4 == 0 && p > 1;  // a double knot
        if (i > 0 && !end && !repeat) knot += step(rng);
        if (end && i + static_cast<std::size_t>(p) + 1 == knots) knot += step(rng);
        c.knots.push_back(knot);
    }
    return c;
}

/// The same B-spline with random weights in [0.2, 5).
Nurbs randomNurbs(std::mt19937_64& rng, int p, std::size_t count, bool clamped) {
    const BSpline b = randomBSpline(rng, p, count, clamped);
    std::uniform_real_distribution<double> weight(0.2, 5.0);
    Nurbs c;
    c.degree = b.degree;
    c.knots = b.knots;
    c.points = b.points;
    for (std::size_t i = 0; i < count; ++i) c.weights.push_back(weight(rng));
    return c;
}

bool isValid(const BSpline& c) { return validate(c) == BSplineError::None; }
bool isValid(const Nurbs& c) { return validate(c) == NurbsError{}; }

/// `count` parameters: every `every`-th at the next of `specials` (knots,
/// breaks), the rest inside the domain; unsorted ones of more than 10 with
/// one below the domain, one above and a NaN.
std::vector<double> batchParameters(std::mt19937_64& rng, const Interval& domain, const std::vector<double>& specials,
                                    std::size_t count, bool sorted, std::size_t every) {
    std::uniform_real_distribution<double> inside(domain.lo, domain.hi);
    std::vector<double> u;
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t s = i / every;
        u.push_back(i % every == 0 && !specials.empty() ? specials[s % specials.size()] : inside(rng));
    }
    if (!sorted && count > 10) {
        u[1] = domain.lo - 1.0;
        u[4] = domain.hi + 1.0;
        u[7] = std::numeric_limits<double>::quiet_NaN();
    }
    if (sorted) std::sort(u.begin(), u.end());
    return u;
}

/// evaluateBatch(c, u) at orders 0 to 2, in 2 and 3 dimensions, against
/// expected(i, order) (the value and two derivatives of sample i) bit for bit.
template <class C, class Expected>
void expectSameBits(const C& c, const std::vector<double>& u, const Expected& expected, const std::string& label) {
    const std::size_t n = u.size();
    for (int order = 0; order <= 2; ++order) {
        for (int dims = 2; dims <= 3; ++dims) {
            const std::size_t d = static_cast<std::size_t>(dims);
            std::vector<double> out(static_cast<std::size_t>(order + 1) * n * d);
            evaluateBatch(c, Span<const double>(u), order, dims, out.data());
            int mismatches = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const std::array<Vec3, 3> want = expected(i, order);
                for (int k = 0; k <= order; ++k)
                    for (std::size_t j = 0; j < d; ++j) {
                        const double got = out[(static_cast<std::size_t>(k) * n + i) * d + j];
                        const double w = want[static_cast<std::size_t>(k)][static_cast<int>(j)];
                        if (bitsOf(got) != bitsOf(w) && ++mismatches <= 3)
                            ADD_FAILURE() << label << " order " << k << " sample " << i << " u = " << u[i] << ": batch "
                                          << got << ", scalar " << w;
                    }
            }
            EXPECT_EQ(mismatches, 0) << label << " n " << n;
        }
    }
}

/// evaluateBatch of random splines of degrees 1 to 5 (made by `make`),
/// clamped and not, against evalWithDerivatives (evalAt for order 0) bit for
/// bit, on every target: parameters at knots and between, sorted and not,
/// some outside the domain and a NaN.
template <class Make>
void expectBatchMatchesScalar(Make make) {
    const BestTargetAfterwards restore;
    for (const std::string& target : batchTargets()) {
        ASSERT_TRUE(useBatchTarget(target));
        std::mt19937_64 rng(99);
        for (int p = 1; p <= 5; ++p) {
            for (bool clamped : {true, false}) {
                const auto c = make(rng, p, 9, clamped);
                ASSERT_TRUE(isValid(c)) << "degree " << p;
                const Interval domain = c.domain();
                std::vector<double> knotsInside;
                for (double k : c.knots)
                    if (k >= domain.lo && k <= domain.hi) knotsInside.push_back(k);
                for (std::size_t count : {0, 1, 3, 5, 17, 1000}) {
                    for (bool sorted : {false, true}) {
                        const std::vector<double> u = batchParameters(rng, domain, knotsInside, count, sorted, 3);
                        expectSameBits(
                            c, u,
                            [&](std::size_t i, int order) {
                                const Jet jet = evalWithDerivatives(c, u[i]);
                                return std::array<Vec3, 3>{order == 0 ? evalAt(c, u[i]) : jet.position, jet.d1, jet.d2};
                            },
                            target + " degree " + std::to_string(p));
                    }
                }
            }
        }
    }
}

TEST(BatchSimd, BSplineMatchesEvalWithDerivativesBitForBit) { expectBatchMatchesScalar(randomBSpline); }

TEST(BatchSimd, NurbsMatchesEvalWithDerivativesBitForBit) { expectBatchMatchesScalar(randomNurbs); }

/// A chain of random pieces of degrees 1 to 17 (beyond 15 the scalar
/// path), polynomial and rational, on breaks of random lengths.
BezierChain randomChain(std::mt19937_64& rng, bool rational) {
    std::uniform_real_distribution<double> coordinate(-3.0, 3.0), weight(0.3, 2.5), length(0.2, 3.0);
    BezierChain c;
    c.breaks.push_back(-1.0);
    for (int degree = 1; degree <= 17; degree += (degree < 6 ? 1 : 5)) {
        BezierPiece piece;
        for (int i = 0; i <= degree; ++i) {
            piece.cp.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
            if (rational) piece.weights.push_back(weight(rng));
        }
        c.pieces.push_back(piece);
        c.breaks.push_back(c.breaks.back() + length(rng));
    }
    return c;
}

TEST(BatchSimd, BezierChainsMatchPieceJetBitForBit) {
    const BestTargetAfterwards restore;
    for (const std::string& target : batchTargets()) {
        ASSERT_TRUE(useBatchTarget(target));
        std::mt19937_64 rng(1225);
        for (bool rational : {false, true}) {
            const BezierChain c = randomChain(rng, rational);
            for (std::size_t count : {0, 1, 3, 5, 17, 1000}) {
                for (bool sorted : {false, true}) {
                    const std::vector<double> u = batchParameters(rng, c.domain(), c.breaks, count, sorted, 5);
                    expectSameBits(
                        c, u,
                        [&](std::size_t i, int) {
                            return std::array<Vec3, 3>{Vec3(c.eval(u[i])), c.derivative(u[i]),
                                                       c.secondDerivative(u[i])};
                        },
                        target + (rational ? " rational" : " polynomial"));
                }
            }
        }
    }
}

}  // namespace
}  // namespace swept
