#include "swept/view/edit_session.h"

#include <gtest/gtest.h>

#include "swept/math/number_text.h"
#include "swept/scene/swp_format.h"
#include "swept/scene/swp_parse.h"
#include "test_support.h"

namespace swept {
namespace {

// Comments, odd spacing, mixed delimiters, 2D and 3D points, and numbers in
// several spellings: everything a save must keep.
constexpr const char* kModel =
    "# a vase\n"
    "bez2 profile 16 4   # the profile\n"
    "[0 -1]   [-0.80 -1.0]\n"
    "(  -1e0\t-0.6 )\n"
    "[-0.7 0]\n"
    "srev vase 32 profile\n"
    "\n"
    "bsp3 path 8 4 [2 0 0] [0 2 +1] [-2 0 0] {0 -2 -1.}  # a knot\n";

EditSession open(const std::string& path, const std::string& text) {
    OpenResult r = openSession(path, text);
    EXPECT_TRUE(r.errors.empty());
    return std::move(*r.session);
}

TEST(PointText, SpansCoverEveryCoordinateText) {
    const std::string text = kModel;
    ParseResult r = parseSwp(text, "m.swp");
    ASSERT_TRUE(r.model);
    for (const SwpObject& o : r.model->objects) {
        ASSERT_EQ(o.pointText.size(), o.points.size()) << o.name;
        for (std::size_t i = 0; i < o.points.size(); ++i) {
            EXPECT_EQ(o.pointText[i].dims, isPlanarCurve(o.kind) ? 2 : 3);
            for (int k = 0; k < o.pointText[i].dims; ++k) {
                const TextSpan s = o.pointText[i].coords[std::size_t(k)];
                const std::string number = text.substr(s.offset, s.length);
                EXPECT_EQ(std::strtod(number.c_str(), nullptr), o.points[i][k]) << number;
            }
        }
    }
    EXPECT_EQ(text.substr(r.model->objects[0].pointText[1].coords[0].offset, 5), "-0.80");
    EXPECT_EQ(text.substr(r.model->objects[2].pointText[3].coords[2].offset, 3), "-1.");
}

TEST(PointText, ParserMessagesUnchangedByTheSpans) {
    // An error inside a point still reads as before and gives no model.
    ParseResult r = parseSwp("bez2 a 4 4 [0 0] [1 x] [2 0] [3 0]\n", "e.swp");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(formatDiagnostic(r.errors[0]),
              "e.swp:1:21: error: expected y coordinate of control point 2 of 4 of bez2 'a', found 'x]' (a bez2 "
              "point has 2 coordinates)");
    EXPECT_FALSE(r.model);
}

TEST(EditSession, SaveChangesOnlyTheMovedNumbers) {
    const std::string dir = test::makeTempDir();
    const std::string path = dir + "/m.swp";
    EditSession s = open(path, kModel);
    EXPECT_FALSE(s.dirty());
    EXPECT_TRUE(s.keepsText());
    ASSERT_TRUE(s.movePoint({0, 1}, {-0.25, -1.0, 7.0}));  // y unchanged; z dropped for a 2D curve
    ASSERT_TRUE(s.movePoint({2, 3}, {0.1, -2.0, 3.5}));
    EXPECT_TRUE(s.dirty());
    EXPECT_EQ(s.model().objects[0].points[1], (Point3{-0.25, -1.0, 0.0}));
    ASSERT_TRUE(s.save().ok);
    EXPECT_FALSE(s.dirty());

    const auto saved = test::readFile(path);
    ASSERT_TRUE(saved);
    std::string expected = kModel;
    expected.replace(expected.find("-0.80"), 5, "-0.25");
    const std::size_t knot = expected.find("{0 -2 -1.}");
    expected.replace(knot, 10, "{0.1 -2 3.5}");
    EXPECT_EQ(*saved, expected);

    // It parses to the edited model.
    ParseResult reread = parseSwp(*saved, path);
    ASSERT_TRUE(reread.model);
    ASSERT_EQ(reread.model->objects.size(), s.model().objects.size());
    for (std::size_t o = 0; o < reread.model->objects.size(); ++o)
        EXPECT_EQ(reread.model->objects[o].points, s.model().objects[o].points);
}

TEST(EditSession, UndoingEverythingGivesTheOriginalBytes) {
    const std::string path = test::makeTempDir() + "/m.swp";
    EditSession s = open(path, kModel);
    test::Rng rng(9);
    for (int i = 0; i < 20; ++i) {
        const std::size_t object = rng.integer(0, 1) == 0 ? 0 : 2;
        const std::size_t point = std::size_t(rng.integer(0, 3));
        s.movePoint({object, point}, rng.point(-5, 5));
    }
    EXPECT_EQ(s.undoCount(), 20u);
    EXPECT_NE(s.text(), kModel);
    while (s.undo()) {
    }
    EXPECT_FALSE(s.dirty());
    EXPECT_EQ(s.text(), kModel);
    ASSERT_TRUE(s.save().ok);
    EXPECT_EQ(*test::readFile(path), kModel);
}

TEST(EditSession, ADragIsOneUndoStep) {
    EditSession s = open("unused.swp", kModel);
    const Point3 start = s.model().objects[2].points[1];
    ASSERT_TRUE(s.beginDrag({2, 1}));
    EXPECT_FALSE(s.beginDrag({0, 0}));  // one drag at a time
    for (int k = 1; k <= 50; ++k) s.dragTo(start + Vec3{0.01 * k, 0.0, -0.02 * k});
    EXPECT_TRUE(s.dirty());
    EXPECT_EQ(s.undoCount(), 0u);
    EXPECT_FALSE(s.undo());  // not while dragging
    EXPECT_TRUE(s.endDrag());
    EXPECT_EQ(s.undoCount(), 1u);
    const Point3 end = s.model().objects[2].points[1];
    EXPECT_NEAR(end.x, start.x + 0.5, 1e-12);
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.model().objects[2].points[1], start);
    EXPECT_FALSE(s.dirty());
    ASSERT_TRUE(s.redo());
    EXPECT_EQ(s.model().objects[2].points[1], end);
    EXPECT_FALSE(s.redo());

    // A drag that comes back to its start records nothing.
    ASSERT_TRUE(s.beginDrag({0, 0}));
    s.dragTo({3, 3, 0});
    s.dragTo(s.model().objects[0].points[0] * 0.0 + Point3{0, -1, 0});
    EXPECT_FALSE(s.endDrag());
    EXPECT_EQ(s.undoCount(), 1u);
    // A cancelled drag puts the point back.
    ASSERT_TRUE(s.beginDrag({0, 0}));
    s.dragTo({3, 3, 0});
    s.cancelDrag();
    EXPECT_EQ(s.model().objects[0].points[0], (Point3{0, -1, 0}));
}

TEST(EditSession, DirtyTracksTheSavedState) {
    const std::string path = test::makeTempDir() + "/m.swp";
    EditSession s = open(path, kModel);
    s.movePoint({0, 0}, {1, 1, 0});
    ASSERT_TRUE(s.save().ok);
    EXPECT_FALSE(s.dirty());
    s.undo();
    EXPECT_TRUE(s.dirty());
    s.redo();
    EXPECT_FALSE(s.dirty());
    s.undo();
    s.movePoint({0, 0}, {2, 2, 0});  // the saved state is now out of reach
    EXPECT_TRUE(s.dirty());
    s.undo();
    EXPECT_TRUE(s.dirty());
    EXPECT_FALSE(s.movePoint({9, 0}, {0, 0, 0}));
    EXPECT_FALSE(s.movePoint({0, 9}, {0, 0, 0}));
}

TEST(EditSession, SavesAfterSavesStillKeepTheText) {
    const std::string path = test::makeTempDir() + "/m.swp";
    EditSession s = open(path, kModel);
    s.movePoint({0, 2}, {-1.5, -0.6, 0});
    ASSERT_TRUE(s.save().ok);
    s.movePoint({0, 3}, {-0.7, 0.125, 0});
    ASSERT_TRUE(s.save().ok);
    std::string expected = kModel;
    expected.replace(expected.find("-1e0"), 4, "-1.5");
    expected.replace(expected.find("[-0.7 0]"), 8, "[-0.7 0.125]");
    EXPECT_EQ(*test::readFile(path), expected);
}

TEST(EditSession, WithoutTextSavesTheCanonicalForm) {
    ParseResult r = parseSwp(kModel, "m.swp");
    ASSERT_TRUE(r.model);
    SwpModel model = *r.model;
    for (SwpObject& o : model.objects) o.pointText.clear();
    const std::string path = test::makeTempDir() + "/m.swp";
    EditSession s(path, model);
    EXPECT_FALSE(s.keepsText());
    s.movePoint({2, 0}, {2, 0.5, 0});
    ASSERT_TRUE(s.save().ok);
    EXPECT_EQ(*test::readFile(path), formatSwp(s.model()));
    ParseResult reread = parseSwp(*test::readFile(path), path);
    ASSERT_TRUE(reread.model);
    EXPECT_EQ(reread.model->objects[2].points[0], (Point3{2, 0.5, 0}));
}

TEST(EditSession, SaveIntoAMissingFolderFailsAndLeavesTheSessionDirty) {
    EditSession s = open("/nonexistent-folder/m.swp", kModel);
    s.movePoint({0, 0}, {1, 1, 0});
    const SaveResult r = s.save();
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.error.empty());
    EXPECT_TRUE(s.dirty());
}

TEST(ShortestNumber, RoundTrips) {
    test::Rng rng(2);
    for (int i = 0; i < 1000; ++i) {
        const double v = rng.uniform(-1e3, 1e3) * std::pow(10.0, rng.integer(-12, 12));
        EXPECT_EQ(std::strtod(shortestText(v).c_str(), nullptr), v);
    }
    EXPECT_EQ(shortestText(0.1), "0.1");
    EXPECT_EQ(shortestText(-2.0), "-2");
}

}  // namespace
}  // namespace swept
