// Properties of cosSinTurn (math/turn.h): exact at multiples of 90°, exact
// full turns, symmetric, and within a few ulps of an independent
// extended-precision computation everywhere else.
#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "swept/math/turn.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// Bitwise equality of two doubles that also tells +0 from -0 apart is not
/// needed here: the contract speaks of values, so == is the comparison.
void expectSame(const CosSin& a, const CosSin& b) {
    EXPECT_EQ(a.cos, b.cos);
    EXPECT_EQ(a.sin, b.sin);
}

/// Distance between two doubles in units in the last place of `ref`.
double ulpsFrom(double value, double ref) {
    const double ulp = std::nextafter(std::abs(ref), std::numeric_limits<double>::infinity()) - std::abs(ref);
    return std::abs(value - ref) / ulp;
}

/// Independent reference: reduce k/n to the nearest quarter turn q in exact
/// integers (4k = q·n + d with |d| <= n/2), then take cos and sin of the
/// small offset 2π·d/(4n) in long double (64-bit mantissa on x86-64) and
/// rotate by q quarter turns, which is exact.
struct Reference {
    long double cos, sin;
};
Reference reference(std::int64_t k, std::int64_t n) {
    k %= n;
    if (k < 0) k += n;
    const std::int64_t fourK = 4 * k;
    std::int64_t q = fourK / n;
    std::int64_t d = fourK - q * n;  // in [0, n)
    if (2 * d > n) {
        ++q;
        d -= n;
    }
    const long double kTwoPi = 6.283185307179586476925286766559005768L;
    const long double phi = kTwoPi * static_cast<long double>(d) / (4.0L * static_cast<long double>(n));
    const long double c = std::cos(phi), s = std::sin(phi);
    switch (q % 4) {
        case 0:
            return {c, s};
        case 1:
            return {-s, c};
        case 2:
            return {-c, -s};
        default:
            return {s, -c};
    }
}

TEST(CosSinTurn, ExactAtMultiplesOfQuarterTurn) {
    Rng rng(101);
    for (int trial = 0; trial < 2000; ++trial) {
        const std::int64_t m = rng.integer(1, 1 << 20);
        const std::int64_t n = 4 * m;
        const std::int64_t wraps = rng.integer(-1000, 1000);
        const std::int64_t base = wraps * n;
        expectSame(cosSinTurn(base, n), {1.0, 0.0});
        expectSame(cosSinTurn(base + m, n), {0.0, 1.0});
        expectSame(cosSinTurn(base + 2 * m, n), {-1.0, 0.0});
        expectSame(cosSinTurn(base + 3 * m, n), {0.0, -1.0});
    }
    // The smallest denominators.
    expectSame(cosSinTurn(1, 4), {0.0, 1.0});
    expectSame(cosSinTurn(1, 2), {-1.0, 0.0});
    expectSame(cosSinTurn(3, 4), {0.0, -1.0});
    expectSame(cosSinTurn(0, 1), {1.0, 0.0});
}

TEST(CosSinTurn, FullTurnIsExactlyOne) {
    Rng rng(102);
    for (int trial = 0; trial < 5000; ++trial) {
        const std::int64_t n = trial < 100 ? trial + 1 : rng.integer(1, 1 << 30);
        const std::int64_t turns = rng.integer(-50, 50);
        const CosSin cs = cosSinTurn(turns * n, n);
        EXPECT_EQ(cs.cos, 1.0) << "k = " << turns * n << ", n = " << n;
        EXPECT_EQ(cs.sin, 0.0) << "k = " << turns * n << ", n = " << n;
    }
    // Large denominators (the documented limit is n < 2^60).
    for (std::int64_t n : {std::int64_t(1) << 40, (std::int64_t(1) << 59) + 7}) {
        expectSame(cosSinTurn(n, n), {1.0, 0.0});
        expectSame(cosSinTurn(-n, n), {1.0, 0.0});
    }
}

TEST(CosSinTurn, WithinFewUlpsOfExtendedPrecision) {
    // The header promises less than one ulp of std::sin/std::cos on an
    // argument in [0, π/4]; the reduced argument itself carries up to about
    // 1.5 ulp (π/4 and one division), so 3 ulps of the result bounds both.
    Rng rng(103);
    double worst = 0.0;
    for (int trial = 0; trial < 20000; ++trial) {
        const std::int64_t n = trial % 4 == 0 ? rng.integer(1, 64) : rng.integer(1, 1 << 30);
        const std::int64_t k = rng.integer(-(1 << 30), 1 << 30);
        const CosSin cs = cosSinTurn(k, n);
        const Reference ref = reference(k, n);
        const double rc = static_cast<double>(ref.cos), rs = static_cast<double>(ref.sin);
        if (rc != 0.0) {
            worst = std::max(worst, ulpsFrom(cs.cos, rc));
        } else {
            EXPECT_EQ(cs.cos, 0.0);
        }
        if (rs != 0.0) {
            worst = std::max(worst, ulpsFrom(cs.sin, rs));
        } else {
            EXPECT_EQ(cs.sin, 0.0);
        }
        ASSERT_LE(worst, 3.0) << "k = " << k << ", n = " << n << ": cos " << cs.cos << " vs " << rc << ", sin "
                              << cs.sin << " vs " << rs;
    }
    // Huge denominators still reduce exactly.
    for (int trial = 0; trial < 2000; ++trial) {
        const std::int64_t n = (std::int64_t(1) << 50) + rng.integer(0, 1 << 30);
        const std::int64_t k = static_cast<std::int64_t>(rng.uniform(-4.0, 4.0) * static_cast<double>(n));
        const CosSin cs = cosSinTurn(k, n);
        const Reference ref = reference(k, n);
        EXPECT_LE(ulpsFrom(cs.cos, static_cast<double>(ref.cos)), 3.0);
        EXPECT_LE(ulpsFrom(cs.sin, static_cast<double>(ref.sin)), 3.0);
    }
}

TEST(CosSinTurn, AgreesWithStdCosSin) {
    // std::cos(2πk/n) carries the rounding of its argument, about one ulp of
    // θ <= 2π absolutely, so the two agree to a few ulps of 1 in absolute terms.
    Rng rng(104);
    const double eps = std::numeric_limits<double>::epsilon();
    for (int trial = 0; trial < 20000; ++trial) {
        const std::int64_t n = rng.integer(1, 100000);
        const std::int64_t k = rng.integer(0, static_cast<int>(n));
        const double theta = 2.0 * M_PI * static_cast<double>(k) / static_cast<double>(n);
        const CosSin cs = cosSinTurn(k, n);
        EXPECT_NEAR(cs.cos, std::cos(theta), 8.0 * eps) << k << "/" << n;
        EXPECT_NEAR(cs.sin, std::sin(theta), 8.0 * eps) << k << "/" << n;
        EXPECT_NEAR(cs.cos * cs.cos + cs.sin * cs.sin, 1.0, 4.0 * eps);
    }
}

TEST(CosSinTurn, SymmetricAnglesAgreeUpToSign) {
    Rng rng(105);
    for (int trial = 0; trial < 5000; ++trial) {
        const std::int64_t n = rng.integer(1, 1 << 24);
        const std::int64_t k = rng.integer(-(1 << 26), 1 << 26);
        const CosSin a = cosSinTurn(k, n);
        // Reflection θ -> -θ, and periodicity.
        expectSame(cosSinTurn(-k, n), {a.cos, -a.sin});
        expectSame(cosSinTurn(n - k, n), {a.cos, -a.sin});
        expectSame(cosSinTurn(k + n, n), a);
        expectSame(cosSinTurn(k - 3 * n, n), a);
        // Half a turn, θ -> θ + π and θ -> π - θ.
        if (n % 2 == 0) {
            expectSame(cosSinTurn(k + n / 2, n), {-a.cos, -a.sin});
            expectSame(cosSinTurn(n / 2 - k, n), {-a.cos, a.sin});
        }
        // Quarter turn, θ -> θ + π/2 and θ -> π/2 - θ (the 45° mirror).
        if (n % 4 == 0) {
            expectSame(cosSinTurn(k + n / 4, n), {-a.sin, a.cos});
            expectSame(cosSinTurn(n / 4 - k, n), {a.sin, a.cos});
        }
    }
}

TEST(CosSinTurn, RingOfAnglesIsCounterClockwise) {
    // Consecutive angles of a ring turn by +2π/n: cross product positive.
    for (std::int64_t n : {3, 4, 5, 7, 12, 64, 1000}) {
        for (std::int64_t k = 0; k < n; ++k) {
            const CosSin a = cosSinTurn(k, n), b = cosSinTurn(k + 1, n);
            const double cross = a.cos * b.sin - a.sin * b.cos;
            EXPECT_NEAR(cross, std::sin(2.0 * M_PI / static_cast<double>(n)), 1e-15) << k << "/" << n;
        }
    }
}

}  // namespace
}  // namespace swept::test
