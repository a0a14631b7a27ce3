// parseSwp on swept's curve kinds: fields, options and what the course's
// program would say about them.
#include <gtest/gtest.h>

#include "swp_test_helpers.h"

namespace swept::test {
namespace {

TEST(SwpParseCurveKinds, ReadsEveryKindWithItsFields) {
    const SwpModel m =
        parseOk(Warnings::Forbidden,
                "bezier2 quad 8 2 5 [0 0] [1 1] [2 0] [3 -1] [4 0]\n"
                "BSpline3 spine 12 4 6 [0 0 0] [1 0 0] [1 1 0] [0 1 1] [0 0 2] [1 0 3] knots=uniform\n"
                "nurbs2 arc 16 2 3 [1 0] [1 1] [0 1] knots=0,0,0,1,1,1 weights=1,0.7071067811865476,1 tolerance=1e-4\n"
                "hermite3 h 10 4 [0 0 0] [1 0 0] [1 1 1] [0 2 0]\n"
                "catmull2 c 10 4 [0 0] [1 0] [1 1] [0 1] param=chordal closed=yes frames=frenet\n"
                "interp3 i 10 3 [0 0 0] [1 2 3] [4 5 6] closed=no up=0,0,1\n"
                "srev s 20 arc\n"
                "gcyl g quad spine\n");
    ASSERT_EQ(m.objects.size(), 8u);
    const SwpObject& quad = m.objects[0];
    EXPECT_EQ(quad.kind, ObjectKind::Bezier2);
    EXPECT_EQ(quad.steps, 8u);
    EXPECT_EQ(quad.degree, 2u);
    ASSERT_EQ(quad.points.size(), 5u);
    EXPECT_EQ(quad.points[3], (Point3{3, -1, 0}));

    const SwpObject& spine = m.objects[1];
    EXPECT_EQ(spine.kind, ObjectKind::BSpline3);
    EXPECT_EQ(spine.degree, 4u);
    EXPECT_EQ(spine.knotMode, KnotMode::Uniform);
    EXPECT_EQ(spine.points[5], (Point3{1, 0, 3}));

    const SwpObject& arc = m.objects[2];
    EXPECT_EQ(arc.kind, ObjectKind::Nurbs2);
    EXPECT_EQ(arc.knotMode, KnotMode::Explicit);
    EXPECT_EQ(arc.knots, (std::vector<double>{0, 0, 0, 1, 1, 1}));
    EXPECT_EQ(arc.weights, (std::vector<double>{1, 0.7071067811865476, 1}));
    ASSERT_TRUE(arc.tolerance.has_value());
    EXPECT_EQ(*arc.tolerance, 1e-4);

    EXPECT_EQ(m.objects[3].kind, ObjectKind::Hermite3);
    EXPECT_EQ(m.objects[3].points.size(), 4u);

    const SwpObject& c = m.objects[4];
    EXPECT_EQ(c.param, CatmullRomParam::Chordal);
    EXPECT_TRUE(c.closed);
    EXPECT_EQ(c.frames, FrameMode::Frenet);

    const SwpObject& i = m.objects[5];
    EXPECT_EQ(i.param, CatmullRomParam::Centripetal);  // the default, unused by interp
    EXPECT_FALSE(i.closed);
    EXPECT_EQ(i.up, (Vec3{0, 0, 1}));

    EXPECT_EQ(m.objects[6].profile.object, 2u);
    EXPECT_EQ(m.objects[7].profile.object, 0u);
    EXPECT_EQ(m.objects[7].sweep.object, 1u);
}

TEST(SwpParseCurveKinds, DefaultsAreClampedCentripetalOpen) {
    const SwpModel m =
        parseOk(Warnings::Forbidden, "bspline2 a 4 3 4 [0 0] [1 0] [1 1] [0 1]\ncatmull3 b 4 2 [0 0 0] [1 0 0]");
    ASSERT_EQ(m.objects.size(), 2u);
    EXPECT_EQ(m.objects[0].knotMode, KnotMode::Clamped);
    EXPECT_TRUE(m.objects[0].knots.empty());
    EXPECT_TRUE(m.objects[0].weights.empty());
    EXPECT_FALSE(m.objects[0].tolerance.has_value());
    EXPECT_EQ(m.objects[1].param, CatmullRomParam::Centripetal);
    EXPECT_FALSE(m.objects[1].closed);
}

TEST(SwpParseCurveKinds, EachKindIsReportedAsAnExtension) {
    const ParseResult r = parseSwp("interp2 a 4 2 [0 0] [1 0]\ncirc c 4 1 tolerance=0.01", "x.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    ASSERT_EQ(r.extensions.size(), 2u) << describe(r.extensions);
    EXPECT_EQ(r.extensions[0].loc.line, 1);
    EXPECT_EQ(r.extensions[0].message, "'interp2' is a swept curve type; the course's program rejects it");
    EXPECT_EQ(r.extensions[1].loc.line, 2);
    EXPECT_EQ(r.extensions[1].loc.column, 12);
}

TEST(SwpParseCurveKinds, KeywordsEndObjectsAndCountShortfallsAsForCourseKinds) {
    // A swept keyword where a point is expected ends the object early.
    const ParseResult r = parseSwp("bez2 a 4 4 [0 0] [1 0]\ninterp2 b 4 2 [0 0] [1 0]", "x.swp");
    ASSERT_FALSE(r.errors.empty());
    EXPECT_EQ(r.errors[0].loc.line, 2);
    EXPECT_EQ(r.errors[0].message, "bez2 'a' declares 4 control points but only 2 come before 'interp2'");
    // The parser resynchronizes on it: b is read.
    EXPECT_EQ(r.errors.size(), 1u) << describe(r.errors);
}

}  // namespace
}  // namespace swept::test
