// The table of object kinds: one row per keyword, and the lookups that
// read it.
#include <gtest/gtest.h>

#include <set>

#include "swept/scene/object_kinds.h"
#include "swp_test_helpers.h"

namespace swept::test {
namespace {

TEST(ObjectKinds, EveryKeywordNamesItsRow) {
    std::set<std::string_view> keywords;
    for (const ObjectKindInfo& row : objectKinds()) {
        SCOPED_TRACE(std::string(row.keyword));
        EXPECT_TRUE(keywords.insert(row.keyword).second);
        EXPECT_EQ(&kindInfo(row.kind), &row);
        EXPECT_EQ(keywordOf(row.kind), row.keyword);
        ASSERT_NE(kindOfKeyword(row.keyword), nullptr);
        EXPECT_EQ(kindOfKeyword(row.keyword)->kind, row.kind);
        std::string upper(row.keyword);
        for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        ASSERT_NE(kindOfKeyword(upper), nullptr);
        EXPECT_EQ(kindOfKeyword(upper)->kind, row.kind);
        EXPECT_LE(row.keyword.size(), maxKeywordLength());
        // The one-line lookups agree with the row.
        const bool figure = row.family == KindFamily::TextFigure || row.family == KindFamily::SvgFigure;
        EXPECT_EQ(isFigure(row.kind), figure);
        EXPECT_EQ(isSurface(row.kind), row.dimension == 0);
        EXPECT_EQ(isCurve(row.kind), row.dimension != 0 && !figure);
        EXPECT_EQ(isPlanarCurve(row.kind), row.dimension == 2 && !figure);
        if (figure) {
            EXPECT_EQ(row.dimension, 2);
            EXPECT_EQ(row.keyword, row.stem);
            continue;
        }
        EXPECT_EQ(isCourseKind(row.kind), row.course);
        EXPECT_EQ(hasDegree(row.kind), row.hasDegree);
        // A kind's 2D and 3D forms share a stem and differ only in dimension.
        if (!row.course && row.dimension != 0) {
            EXPECT_EQ(row.keyword.substr(0, row.stem.size()), row.stem);
            EXPECT_EQ(row.keyword.back(), row.dimension == 2 ? '2' : '3');
        }
        if (row.dimension == 0) {
            EXPECT_EQ(row.keyword, row.stem);
        }
    }
    EXPECT_EQ(kindOfKeyword("bez"), nullptr);
    EXPECT_EQ(kindOfKeyword("bez22"), nullptr);
    EXPECT_EQ(kindOfKeyword(""), nullptr);
    EXPECT_EQ(maxKeywordLength(), std::string_view("bspline2").size());
}

TEST(ObjectKinds, TheCourseHasSeven) {
    std::vector<std::string_view> course;
    for (const ObjectKindInfo& row : objectKinds())
        if (row.course) course.push_back(row.keyword);
    EXPECT_EQ(course, (std::vector<std::string_view>{"bez2", "bez3", "bsp2", "bsp3", "circ", "srev", "gcyl"}));
}

TEST(ObjectKinds, EveryKindTakesTolerance) {
    // Curves and figures are sampled within it, surfaces meshed within it.
    // Frames belong to curves and the sweeps along them.
    for (const ObjectKindInfo& row : objectKinds()) {
        SCOPED_TRACE(std::string(row.keyword));
        EXPECT_TRUE(contains(row.options, OptionKey::Tolerance));
        EXPECT_EQ(contains(row.options, OptionKey::Frames), isCurve(row.kind) || row.family == KindFamily::Cylinder);
    }
}

TEST(ObjectKinds, DescribeKindSaysWhatACurveIs) {
    // What `swept info` prints for each kind of curve.
    const struct {
        const char* text;
        const char* description;
    } cases[] = {
        {"bez2 a 4 4 [0 0] [1 0] [1 1] [0 1]", "piecewise cubic Bezier"},
        {"bez3 a 4 4 [0 0 0] [1 0 0] [1 1 0] [0 1 0]", "piecewise cubic Bezier"},
        {"bsp2 a 4 4 [0 0] [1 0] [1 1] [0 1]", "uniform cubic B-spline"},
        {"bsp3 a 4 4 [0 0 0] [1 0 0] [1 1 0] [0 1 0]", "uniform cubic B-spline"},
        {"circ a 4 1", "circle (exact: rational quadratic quarter arcs)"},
        {"bezier2 a 4 2 3 [0 0] [1 0] [1 1]", "piecewise Bezier"},
        {"bezier3 a 4 1 2 [0 0 0] [1 0 0]", "piecewise Bezier"},
        {"bspline2 a 4 2 3 [0 0] [1 0] [1 1]", "B-spline, clamped knots"},
        {"bspline3 a 4 1 2 [0 0 0] [1 0 0] knots=uniform", "B-spline, uniform knots"},
        {"nurbs2 a 4 2 3 [0 0] [1 0] [1 1] knots=0,0,0,1,1,1", "NURBS, explicit knots"},
        {"nurbs3 a 4 1 3 [0 0 0] [1 0 0] [0 1 0] knots=closed", "NURBS, closed knots"},
        {"hermite2 a 4 4 [0 0] [1 0] [1 1] [0 1]", "cubic Hermite spline"},
        {"hermite3 a 4 4 [0 0 0] [1 0 0] [1 1 0] [0 1 0]", "cubic Hermite spline"},
        {"catmull2 a 4 2 [0 0] [1 0]", "Catmull-Rom spline, centripetal parameter"},
        {"catmull3 a 4 3 [0 0 0] [1 0 0] [0 1 0] closed=yes param=uniform",
         "closed Catmull-Rom spline, uniform parameter"},
        {"interp2 a 4 2 [0 0] [1 0]", "natural cubic spline through the points"},
        {"interp3 a 4 3 [0 0 0] [1 0 0] [0 1 0] closed=yes", "periodic cubic spline through the points"},
        {"conic2 a 4 [1 0] [1 1] [0 1] w=0.5", "conic arc (rational quadratic Bezier): an ellipse"},
        // The weight chooses the conic; without w= it is 1.
        {"conic2 c 16 [-1 0] [0 2] [1 0]", "conic arc (rational quadratic Bezier): a parabola"},
        {"conic2 c 16 [-1 0] [0 2] [1 0] w=1", "conic arc (rational quadratic Bezier): a parabola"},
        {"conic2 c 16 [-1 0] [0 2] [1 0] w=0.5", "conic arc (rational quadratic Bezier): an ellipse"},
        {"conic2 c 16 [-1 0] [0 2] [1 0] w=2", "conic arc (rational quadratic Bezier): a hyperbola"},
        {"text t 4 \"Hi\" font=sans", "text outlined in a font"},
        {"svg s 4 logo.svg id=star", "shapes of an SVG file"},
    };
    std::set<ObjectKind> seen;
    for (const auto& c : cases) {
        SCOPED_TRACE(c.text);
        const ParseResult r = parseSwp(c.text, "k.swp");
        ASSERT_TRUE(r.model) << describe(r.errors);
        const SwpObject& o = r.model->objects[0];
        EXPECT_EQ(describeKind(o), c.description);
        seen.insert(o.kind);
    }
    for (const ObjectKindInfo& row : objectKinds()) {
        if (row.dimension != 0) {
            EXPECT_EQ(seen.count(row.kind), 1u) << row.keyword << " is not described above";
        }
    }
}

}  // namespace
}  // namespace swept::test
