// The axis-aligned box (math/box.h): empty until a point is included,
// merging is the box of the union, an empty box changes nothing.
#include <gtest/gtest.h>

#include "swept/math/box.h"
#include "test_support.h"

namespace swept::test {
namespace {

TEST(Box, EmptyUntilAPointIsIncluded) {
    Box3 box;
    EXPECT_TRUE(box.empty());
    box.include({1.0, -2.0, 3.0});
    EXPECT_FALSE(box.empty());
    EXPECT_EQ(box.lo, Point3(1.0, -2.0, 3.0));
    EXPECT_EQ(box.hi, Point3(1.0, -2.0, 3.0));
    EXPECT_EQ(box.extent(), Point3(0.0));
    // Empty in one coordinate is empty.
    EXPECT_TRUE((Box2{{0.0, 1.0}, {1.0, 0.0}}).empty());
}

TEST(Box, HoldsEveryIncludedPointAndTouchesTheExtremes) {
    Rng rng(41);
    for (int trial = 0; trial < 100; ++trial) {
        Box2 box;
        Point2 lo{1e300}, hi{-1e300};
        for (int i = 0; i < 20; ++i) {
            const Point2 p{rng.uniform(-5, 5), rng.uniform(-5, 5)};
            box.include(p);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        EXPECT_EQ(box.lo, lo);
        EXPECT_EQ(box.hi, hi);
        EXPECT_EQ(box.center(), 0.5 * (lo + hi));
        EXPECT_EQ(box.extent(), hi - lo);
    }
}

TEST(Box, MergeIsTheBoxOfTheUnion) {
    Box3 a, b;
    a.include({0.0, 0.0, 0.0});
    a.include({1.0, 1.0, 1.0});
    b.include({-1.0, 0.5, 2.0});
    Box3 merged = a;
    merged.merge(b);
    EXPECT_EQ(merged.lo, Point3(-1.0, 0.0, 0.0));
    EXPECT_EQ(merged.hi, Point3(1.0, 1.0, 2.0));
    // Merging an empty box changes nothing; merging into one copies.
    Box3 same = a;
    same.merge(Box3{});
    EXPECT_EQ(same.lo, a.lo);
    EXPECT_EQ(same.hi, a.hi);
    Box3 empty;
    empty.merge(a);
    EXPECT_EQ(empty.lo, a.lo);
    EXPECT_EQ(empty.hi, a.hi);
}

}  // namespace
}  // namespace swept::test
