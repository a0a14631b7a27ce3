// Names and references of a parsed model: surfaces refer to earlier curves
// by name; '.' is anonymous; curves and surfaces share one namespace.
#include <gtest/gtest.h>

#include "swp_test_helpers.h"

namespace swept::test {
namespace {

TEST(SwpResolve, ReferencesPointAtTheNamedObjects) {
    const SwpModel m = parseOk(
        "circ small 8 0.5\n"                               // 0
        "bez2 profile 4 4 [0 0] [-1 0] [-1 1] [0 1]\n"     // 1
        "bsp3 path 4 4 [0 0 0] [1 0 0] [1 1 0] [0 1 1]\n"  // 2
        "bsp2 other 4 4 [0 0] [1 0] [1 1] [0 1]\n"         // 3
        "srev vase 16 profile\n"                           // 4
        "gcyl tube small path\n"                           // 5
        "gcyl flat profile other\n"                        // 6
        "gcyl same small small\n"                          // 7
        "srev ring 8 small\n");                            // 8
    ASSERT_EQ(m.objects.size(), 9u);
    EXPECT_EQ(m.objects[4].profile.object, 1u);
    EXPECT_EQ(m.objects[5].profile.object, 0u);
    EXPECT_EQ(m.objects[5].sweep.object, 2u);
    EXPECT_EQ(m.objects[6].profile.object, 1u);
    EXPECT_EQ(m.objects[6].sweep.object, 3u);  // a 2D sweep is fine
    EXPECT_EQ(m.objects[7].profile.object, 0u);
    EXPECT_EQ(m.objects[7].sweep.object, 0u);
    EXPECT_EQ(m.objects[8].profile.object, 0u);
    // The reference keeps its text and place.
    EXPECT_EQ(m.objects[5].sweep.name, "path");
    EXPECT_EQ(m.objects[5].sweep.loc.line, 6);
    EXPECT_EQ(m.objects[5].sweep.loc.column, 17);
    // Curves carry no references.
    EXPECT_TRUE(m.objects[0].profile.name.empty());
    EXPECT_TRUE(m.objects[2].sweep.name.empty());
}

TEST(SwpResolve, EveryPlanarKindIsAProfile) {
    for (const char* curve :
         {"circ p 8 1", "bez2 p 4 4 [0 0] [1 0] [1 1] [0 1]", "bsp2 p 4 4 [0 0] [1 0] [1 1] [0 1]"}) {
        SCOPED_TRACE(curve);
        const SwpModel m = parseOk(std::string(curve) + "\nsrev s 8 p\ngcyl g p p");
        ASSERT_EQ(m.objects.size(), 3u);
        EXPECT_EQ(m.objects[1].profile.object, 0u);
        EXPECT_EQ(m.objects[2].sweep.object, 0u);
    }
    for (const char* curve :
         {"bez3 p 4 4 [0 0 0] [1 0 0] [1 1 0] [0 1 0]", "bsp3 p 4 4 [0 0 0] [1 0 0] [1 1 0] [0 1 0]"}) {
        SCOPED_TRACE(curve);
        // A 3D curve is a sweep, never a profile, even with all z = 0.
        EXPECT_TRUE(parseSwp(std::string(curve) + "\ncirc c 4 1\ngcyl g c p", "r.swp").model.has_value());
        EXPECT_FALSE(parseSwp(std::string(curve) + "\nsrev s 8 p", "r.swp").model.has_value());
        EXPECT_FALSE(parseSwp(std::string(curve) + "\ngcyl g p p", "r.swp").model.has_value());
    }
}

TEST(SwpResolve, AnonymousObjectsMayRepeat) {
    const SwpModel m = parseOk(
        "circ . 4 1\n"
        "circ . 4 2\n"
        "bez2 . 4 4 [0 0] [1 0] [1 1] [0 1]\n"
        "circ c 4 1\n"
        "srev . 4 c\n"
        "srev . 8 c\n"
        "gcyl . c c\n"
        "gcyl . c c\n");
    ASSERT_EQ(m.objects.size(), 8u);
    for (std::size_t i : {0u, 1u, 2u, 4u, 5u, 6u, 7u}) {
        EXPECT_TRUE(m.objects[i].anonymous()) << i;
        EXPECT_EQ(m.objects[i].name, ".");
    }
    EXPECT_FALSE(m.objects[3].anonymous());
    EXPECT_FALSE(m.find(".").has_value());
    EXPECT_EQ(m.find("c"), std::optional<std::size_t>(3));
    EXPECT_EQ(m.objects[6].profile.object, 3u);
}

TEST(SwpResolve, CurvesAndSurfacesShareOneNamespace) {
    const SwpModel m = parseOk("circ c 4 1\nsrev s 4 c\ngcyl g c c");
    EXPECT_EQ(m.find("c"), std::optional<std::size_t>(0));
    EXPECT_EQ(m.find("s"), std::optional<std::size_t>(1));
    EXPECT_EQ(m.find("g"), std::optional<std::size_t>(2));
    EXPECT_FALSE(m.find("nosuch").has_value());
    EXPECT_FALSE(m.find("C").has_value());

    const char* clashes[] = {
        "circ c 4 1\nsrev c 4 c",                          // surface after curve
        "circ c 4 1\nsrev s 4 c\ncirc s 4 1",              // curve after surface
        "circ c 4 1\nsrev s 4 c\ngcyl s c c",              // surface after surface
        "circ c 4 1\nbez2 c 4 4 [0 0] [1 0] [1 1] [0 1]",  // curve after curve
    };
    for (const char* text : clashes) {
        SCOPED_TRACE(text);
        const ParseResult r = parseSwp(text, "clash.swp");
        EXPECT_FALSE(r.model.has_value());
        ASSERT_EQ(r.errors.size(), 1u) << describe(r.errors);
        EXPECT_NE(r.errors[0].message.find("already used"), std::string::npos) << r.errors[0].message;
    }
}

TEST(SwpResolve, OnlyEarlierCurvesCount) {
    // The reference is to the curve defined before the surface, wherever it is.
    const SwpModel m = parseOk("circ a 4 1\ncirc b 4 2\nsrev s 4 b\ncirc c 4 3\nsrev t 4 c\nsrev u 4 a");
    EXPECT_EQ(m.objects[2].profile.object, 1u);
    EXPECT_EQ(m.objects[4].profile.object, 3u);
    EXPECT_EQ(m.objects[5].profile.object, 0u);
    const ParseResult later = parseSwp("circ a 4 1\nsrev s 4 b\ncirc b 4 2", "later.swp");
    ASSERT_EQ(later.errors.size(), 1u) << describe(later.errors);
    EXPECT_NE(later.errors[0].message.find("defined only later, at 3:6"), std::string::npos) << later.errors[0].message;
}

TEST(SwpResolve, ReferenceSampleFilesResolveAsNamed) {
    // In every accepted sample, a reference's index names the same object.
    SWEPT_REQUIRE_REFERENCE(dir);
    std::size_t refs = 0;
    for (const AcceptedSample& sample : acceptedSamples(dir)) {
        SCOPED_TRACE(sample.file);
        const auto& objects = sample.model.objects;
        for (std::size_t i = 0; i < objects.size(); ++i) {
            const SwpObject& o = objects[i];
            if (o.kind != ObjectKind::Srev && o.kind != ObjectKind::Gcyl) continue;
            ASSERT_LT(o.profile.object, i);
            EXPECT_EQ(objects[o.profile.object].name, o.profile.name);
            EXPECT_TRUE(isPlanarCurve(objects[o.profile.object].kind));
            EXPECT_EQ(sample.model.find(o.profile.name), std::optional<std::size_t>(o.profile.object));
            ++refs;
            if (o.kind == ObjectKind::Gcyl) {
                ASSERT_LT(o.sweep.object, i);
                EXPECT_EQ(objects[o.sweep.object].name, o.sweep.name);
                EXPECT_TRUE(isCurve(objects[o.sweep.object].kind));
                ++refs;
            }
        }
    }
    EXPECT_GT(refs, 80u);
}

}  // namespace
}  // namespace swept::test
