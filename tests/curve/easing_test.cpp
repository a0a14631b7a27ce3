// CSS cubic-bezier() easing (curve/easing.h) against a brute-force solve
// written here, closed forms at the flat points, and the specification's
// extrapolation rules.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "swept/curve/easing.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// One coordinate of the easing curve, term by term:
/// 3 a t(1-t)^2 + 3 b t^2(1-t) + t^3.
double bernsteinCoordinate(double a, double b, double t) {
    const double s = 1.0 - t;
    return 3.0 * a * t * s * s + 3.0 * b * t * t * s + t * t * t;
}

/// y for x by brute force: the first grid cell of t (1000 cells) whose
/// x-range holds x, then bisection down to a width of 1e-15.
double bruteForceY(const CubicBezierEasing& e, double x) {
    const int cells = 1000;
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < cells; ++k) {
        const double a = static_cast<double>(k) / cells, b = static_cast<double>(k + 1) / cells;
        if (bernsteinCoordinate(e.x1, e.x2, b) >= x) {
            lo = a;
            hi = b;
            break;
        }
    }
    while (hi - lo > 1e-15) {
        const double mid = 0.5 * (lo + hi);
        (bernsteinCoordinate(e.x1, e.x2, mid) < x ? lo : hi) = mid;
    }
    return bernsteinCoordinate(e.y1, e.y2, 0.5 * (lo + hi));
}

TEST(CubicBezierEasing, ValidationFollowsTheSpecification) {
    EXPECT_TRUE(makeCubicBezierEasing(0.0, -5.0, 1.0, 7.0).has_value());
    EXPECT_TRUE(makeCubicBezierEasing(1.0, 0.0, 0.0, 1.0).has_value());
    EXPECT_FALSE(makeCubicBezierEasing(-0.01, 0.0, 0.5, 1.0).has_value());
    EXPECT_FALSE(makeCubicBezierEasing(0.5, 0.0, 1.01, 1.0).has_value());
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(makeCubicBezierEasing(nan, 0.0, 0.5, 1.0).has_value());
    EXPECT_FALSE(makeCubicBezierEasing(0.5, inf, 0.5, 1.0).has_value());
    EXPECT_FALSE(makeCubicBezierEasing(0.5, 0.0, 0.5, -inf).has_value());
    const auto e = makeCubicBezierEasing(0.1, 0.2, 0.3, 0.4);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->x1, 0.1);
    EXPECT_EQ(e->y1, 0.2);
    EXPECT_EQ(e->x2, 0.3);
    EXPECT_EQ(e->y2, 0.4);
}

TEST(CubicBezierEasing, PresetsMatchBruteForce) {
    const struct {
        const char* name;
        double x1, y1, x2, y2;
    } presets[] = {{"ease", 0.25, 0.1, 0.25, 1.0},
                   {"ease-in", 0.42, 0.0, 1.0, 1.0},
                   {"ease-out", 0.0, 0.0, 0.58, 1.0},
                   {"ease-in-out", 0.42, 0.0, 0.58, 1.0},
                   {"linear", 0.0, 0.0, 1.0, 1.0}};
    Rng rng(601);
    for (const auto& p : presets) {
        const auto e = presetEasing(p.name);
        ASSERT_TRUE(e.has_value()) << p.name;
        EXPECT_EQ(e->x1, p.x1);
        EXPECT_EQ(e->y1, p.y1);
        EXPECT_EQ(e->x2, p.x2);
        EXPECT_EQ(e->y2, p.y2);
        EXPECT_EQ(e->y(0.0), 0.0);
        EXPECT_EQ(e->y(1.0), 1.0);
        for (int k = 1; k < 1000; ++k) {
            const double x = k == 500 ? rng.uniform(0.0, 1.0) : k / 1000.0;
            EXPECT_NEAR(e->y(x), bruteForceY(*e, x), 1e-12) << p.name << " at x = " << x;
        }
    }
    for (int k = 0; k <= 1000; ++k) EXPECT_NEAR(presetEasing("linear")->y(k / 1000.0), k / 1000.0, 2.0 * kEps);
    EXPECT_FALSE(presetEasing("ease-in-out ").has_value());
    EXPECT_FALSE(presetEasing("steps").has_value());
}

TEST(CubicBezierEasing, SymmetricPresets) {
    // cubic-bezier(a, b, 1-a, 1-b) is symmetric about (1/2, 1/2); ease-out is
    // ease-in turned by half a turn about that point.
    const auto inOut = *presetEasing("ease-in-out");
    const auto in = *presetEasing("ease-in"), out = *presetEasing("ease-out");
    const auto linear = *presetEasing("linear");
    Rng rng(602);
    for (int k = 0; k <= 2000; ++k) {
        const double x = k < 1000 ? k / 1000.0 : rng.uniform(0.0, 1.0);
        EXPECT_NEAR(inOut.y(1.0 - x), 1.0 - inOut.y(x), 4.0 * kEps) << "x = " << x;
        EXPECT_NEAR(linear.y(1.0 - x), 1.0 - linear.y(x), 4.0 * kEps) << "x = " << x;
        EXPECT_NEAR(out.y(1.0 - x), 1.0 - in.y(x), 4.0 * kEps) << "x = " << x;
    }
    for (int trial = 0; trial < 50; ++trial) {
        const double a = rng.uniform(0.0, 1.0), b = rng.uniform(-1.0, 2.0);
        const auto e = *makeCubicBezierEasing(a, b, 1.0 - a, 1.0 - b);
        for (int k = 0; k <= 100; ++k) {
            const double x = rng.uniform(0.0, 1.0);
            EXPECT_NEAR(e.y(1.0 - x), 1.0 - e.y(x), 1e-12) << a << ", " << b << " at x = " << x;
        }
    }
}

TEST(CubicBezierEasing, MonotoneAndInvertible) {
    Rng rng(603);
    for (int trial = 0; trial < 200; ++trial) {
        // With y1, y2 in [0, 1] the output is monotone too; with any y the
        // parameter t(x) is.
        const double x1 = trial % 10 == 0 ? 1.0 : rng.uniform(0.0, 1.0),
                     x2 = trial % 7 == 0 ? 0.0 : rng.uniform(0.0, 1.0);
        const auto e = *makeCubicBezierEasing(x1, rng.uniform(0.0, 1.0), x2, rng.uniform(0.0, 1.0));
        const auto wild = *makeCubicBezierEasing(x1, rng.uniform(-3.0, 3.0), x2, rng.uniform(-3.0, 3.0));
        double previousY = e.y(0.0), previousT = wild.solveT(0.0);
        for (int k = 1; k <= 1000; ++k) {
            const double x = k / 1000.0;
            const double y = e.y(x), t = wild.solveT(x);
            EXPECT_GE(y, previousY - 2.0 * kEps) << "x = " << x;
            EXPECT_GE(t, previousT);
            previousY = y;
            previousT = t;
            // x(t(x)) = x to rounding, at every x (flat points included).
            EXPECT_NEAR(wild.xAt(t), x, 4.0 * kEps);
            // Against brute force where that is well conditioned: its plain
            // double residual moves t by ~1e-16 / x'(t) (flat points are
            // checked against closed forms below).
            const double slope = 3.0 * (x1 * (1 - t) * (1 - t) + 2.0 * (x2 - x1) * t * (1 - t) + (1 - x2) * t * t);
            if (k % 10 == 0 && slope > 1e-3) {
                EXPECT_NEAR(wild.y(x), bruteForceY(wild, x), 1e-11) << x1 << ", " << x2 << " at x = " << x;
            }
        }
    }
}

TEST(CubicBezierEasing, SteepCurvesAgainstClosedForms) {
    // (0, 1, 0, 1): x = t^3, y = 1 - (1-t)^3; vertical at x = 0.
    const auto a = *makeCubicBezierEasing(0.0, 1.0, 0.0, 1.0);
    // (1, 0, 1, 0): x = 1 - (1-t)^3, y = t^3; vertical at x = 1.
    const auto b = *makeCubicBezierEasing(1.0, 0.0, 1.0, 0.0);
    // (0, 0, 1, 1): x = y = 3t^2 - 2t^3, flat at both ends: y = x.
    const auto c = *makeCubicBezierEasing(0.0, 0.0, 1.0, 1.0);
    // (1, -2, 0, 3): x - 1/2 = 4 (t - 1/2)^3, vertical at x = 1/2.
    const auto d = *makeCubicBezierEasing(1.0, -2.0, 0.0, 3.0);
    const auto dy = [](double t) { return bernsteinCoordinate(-2.0, 3.0, t); };
    double worst = 0.0;
    const auto check = [&worst](double got, double want, double x, const char* what) {
        EXPECT_NEAR(got, want, 1e-12) << what << " at x = " << x;
        worst = std::max(worst, std::abs(got - want));
    };
    for (int k = 1; k <= 60; ++k) {
        const double h = std::ldexp(1.0, -k);  // 2^-k, down to far below sqrt(eps)
        check(a.y(h), 1.0 - std::pow(1.0 - std::cbrt(h), 3.0), h, "(0,1,0,1)");
        if (k <= 53) check(b.y(1.0 - h), std::pow(1.0 - std::cbrt(h), 3.0), 1.0 - h, "(1,0,1,0)");
        EXPECT_NEAR(c.y(h), h, 4.0 * kEps * h) << "x = " << h;
        if (k <= 53) check(c.y(1.0 - h), 1.0 - h, 1.0 - h, "(0,0,1,1)");
        if (k <= 54) {
            for (double x : {0.5 - h, 0.5 + h}) {
                const double t = 0.5 + std::cbrt((x - 0.5) / 4.0);
                check(d.y(x), dy(t), x, "(1,-2,0,3)");
            }
        }
    }
    for (int k = 0; k <= 1000; ++k) {
        const double x = k / 1000.0;
        check(a.y(x), 1.0 - std::pow(1.0 - std::cbrt(x), 3.0), x, "(0,1,0,1)");
        check(b.y(x), std::pow(1.0 - std::cbrt(1.0 - x), 3.0), x, "(1,0,1,0)");
        check(c.y(x), x, x, "(0,0,1,1)");
        check(d.y(x), dy(0.5 + std::cbrt((x - 0.5) / 4.0)), x, "(1,-2,0,3)");
    }
    EXPECT_EQ(d.y(0.5), 0.5);
    RecordProperty("worstSteepError", std::to_string(worst));
}

TEST(CubicBezierEasing, ExtrapolatesAlongTheEndTangents) {
    Rng rng(604);
    for (int trial = 0; trial < 100; ++trial) {
        const auto e = *makeCubicBezierEasing(rng.uniform(0.05, 0.95), rng.uniform(-2, 2), rng.uniform(0.05, 0.95),
                                              rng.uniform(-2, 2));
        // The outside lines continue the curve's slope dy/dx at each end.
        const double h = 1e-7;
        const double slope0 = (e.y(h) - e.y(0.0)) / h, slope1 = (e.y(1.0) - e.y(1.0 - h)) / h;
        EXPECT_NEAR(e.y(-0.5), -0.5 * e.y1 / e.x1, 1e-14);
        EXPECT_NEAR(e.y(-0.5) / -0.5, slope0, 1e-5 * (1.0 + std::abs(slope0)));
        EXPECT_NEAR(e.y(1.5), 1.0 + 0.5 * (1.0 - e.y2) / (1.0 - e.x2), 1e-14);
        EXPECT_NEAR((e.y(1.5) - 1.0) / 0.5, slope1, 1e-5 * (1.0 + std::abs(slope1)));
    }
    // The fallbacks when P1 or P2 shares x with the end point.
    const auto easeOut = *presetEasing("ease-out");  // x1 = 0: through P2
    EXPECT_NEAR(easeOut.y(-1.0), -1.0 / 0.58, 1e-15);
    const auto easeIn = *presetEasing("ease-in");  // x2 = 1: through P1
    EXPECT_NEAR(easeIn.y(2.0), 1.0 + 1.0 / 0.58, 1e-15);
    const auto flat = *makeCubicBezierEasing(0.0, 1.0, 0.0, 1.0);  // x1 = x2 = 0: zero before 0
    EXPECT_EQ(flat.y(-3.0), 0.0);
    EXPECT_EQ(flat.y(4.0), 1.0);                                    // the line through P2 = (0, 1) and P3 = (1, 1)
    const auto other = *makeCubicBezierEasing(1.0, 0.0, 1.0, 0.0);  // x1 = x2 = 1: one after 1
    EXPECT_EQ(other.y(4.0), 1.0);
    EXPECT_EQ(other.y(-4.0), 0.0);  // slope y1/x1 = 0
    const auto d = *makeCubicBezierEasing(1.0, -2.0, 0.0, 3.0);
    EXPECT_EQ(d.y(-0.5), 1.0);
    EXPECT_EQ(d.y(1.5), 0.0);
    EXPECT_TRUE(std::isnan(d.y(std::numeric_limits<double>::quiet_NaN())));
    EXPECT_EQ(easeOut.y(-std::numeric_limits<double>::infinity()), -std::numeric_limits<double>::infinity());
    EXPECT_EQ(flat.y(std::numeric_limits<double>::infinity()), 1.0);
}

}  // namespace
}  // namespace swept::test
