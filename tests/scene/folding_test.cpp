// Where revolutions and sweeps pass through themselves, from the curves
// (foldingWarnings): the parameter ranges against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"

namespace swept {
namespace {

std::vector<std::string> warningsOf(const std::string& text) {
    ParseResult r = parseSwp(text, "m.swp");
    EXPECT_TRUE(r.model) << (r.errors.empty() ? "" : r.errors.front().message);
    if (!r.model) return {};
    return foldingWarnings(*r.model, r.model->objects.size() - 1, BuildOptions{});
}

TEST(Folding, AProfileAcrossTheAxisIsReportedWhereItHasCrossed) {
    // A straight profile from (-1, 0) to (3, 1), at constant speed (control
    // points at thirds): x = -1 + 4u crosses the axis at u = 1/4, and the
    // shorter side is u < 1/4.
    const auto w = warningsOf(
        "bez2 line 8 4 [-1 0] [0.333333333333333333 0.333333333333333333] "
        "[1.66666666666666667 0.666666666666666667] [3 1]\nsrev s 16 line\n");
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("crosses the axis of revolution (to negative x) for u in [0, 0.25]"), std::string::npos)
        << w[0];
    // About x the distance is y: a profile entirely above the axis is fine.
    EXPECT_TRUE(warningsOf("bez2 line 8 4 [-1 0.5] [0 0.6] [1 0.7] [3 1]\nsrev s 16 line axis=x\n").empty());
}

TEST(Folding, ASweepBendingTighterThanTheProfileReachesIsReportedWhereItDoes) {
    // The parabola y = x² as a cubic (the quadratic (-1,1), (0,-1), (1,1)
    // raised), x = 2u - 1, curvature 2 / (1 + 4x²)^(3/2); a profile circle of
    // radius 0.8 folds where 0.8 κ > 1: |x| < sqrt((1.6^(2/3) - 1) / 4), u in
    // [0.348346, 0.651654].
    const char* path =
        "bez2 path 16 4 [-1 1] [-0.333333333333333333 -0.333333333333333333] "
        "[0.333333333333333333 -0.333333333333333333] [1 1]\n";
    const double x = std::sqrt((std::pow(1.6, 2.0 / 3.0) - 1.0) / 4.0);
    EXPECT_NEAR((1.0 - x) / 2.0, 0.348346, 1e-6);
    const auto w = warningsOf(std::string("circ ring 16 0.8\n") + path + "gcyl tube ring path\n");
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("reaches (0.8) for u in [0.348, 0.652] (radius of curvature down to 0.5 at u = 0.5)"),
              std::string::npos)
        << w[0];
    // A thinner tube does not fold; a scale that grows it does, later.
    EXPECT_TRUE(warningsOf(std::string("circ ring 16 0.4\n") + path + "gcyl tube ring path\n").empty());
    const auto grown = warningsOf(std::string("circ ring 16 0.4\n") + path + "gcyl tube ring path scale=1,3\n");
    ASSERT_EQ(grown.size(), 1u);
    EXPECT_NE(grown[0].find("times the scale"), std::string::npos) << grown[0];
}

}  // namespace
}  // namespace swept
