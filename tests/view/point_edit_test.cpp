// Adding and deleting control points: each kind's rule, a valid model
// after every edit, the text kept outside the edited point list, undo.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "swept/scene/swp_parse.h"
#include "swept/view/control_handles.h"
#include "swept/view/viewer_state.h"
#include "test_support.h"
#include "viewer_fixture.h"

namespace swept {
namespace {

constexpr const char* kModel =
    "# one of each kind whose count can change\n"
    "bez2 profile 8 7   # two pieces\n"
    "[0.2 -1] [1 -0.5] [1 0.5]\n"
    "[0.3 1]\n"
    "[0.2 1.2] [0.1 1.4] [0.4 1.6]\n"
    "srev vase 24 profile\n"
    "bsp3 path 8 5 [0 0 0] [1 1 0] [2 1 1] [3 0 1] [4 0 0]\n"
    "bezier2 quad 8 2 5 [0 0] [1 1] [2 0] [3 1] [4 0]\n"
    "hermite2 h 8 4 [0 0] [1 0] [2 1] [1 0]\n"
    "catmull3 c 8 2 [0 0 0] [1 2 3]\n"
    "conic2 arc 8 [1 0] [1 1] [0 1] w=0.7\n";

using Fixture = test::ViewerFixture;

Fixture openModel(const char* text = kModel) { return test::openViewerModel(text); }

Effects press(Fixture& f, PointRef ref, ViewerKey k) {
    f.state.selected = ref;
    InputEvent e;
    e.type = InputEvent::Type::Key;
    e.key = k;
    return applyEvent(f.state, f.live, e);
}

/// Saves and parses the file back.
SwpModel savedModel(Fixture& f) {
    EXPECT_TRUE(saveLive(f.live).ok);
    const std::string text = test::readFile(f.path).value_or("");
    ParseResult r = parseSwp(text, f.path);
    EXPECT_TRUE(r.model) << text << (r.errors.empty() ? "" : formatDiagnostic(r.errors[0]));
    return r.model ? *r.model : SwpModel{};
}

/// Points of a piecewise Bézier chain of degree p at `samples` parameters
/// per piece, over the whole curve's parameter [0, 1].
Point3 chainAt(const std::vector<Point3>& cp, std::size_t p, double s) {
    const std::size_t pieces = (cp.size() - 1) / p;
    const double u = s * double(pieces);
    const std::size_t k = std::min(pieces - 1, std::size_t(u));
    // The Bernstein sum, written out here: sum_i C(p, i) t^i (1 - t)^(p - i) P_i.
    const double t = u - double(k);
    Point3 sum{0.0};
    double binomial = 1.0;
    for (std::size_t i = 0; i <= p; ++i) {
        sum += binomial * std::pow(t, double(i)) * std::pow(1.0 - t, double(p - i)) * cp[k * p + i];
        binomial = binomial * double(p - i) / double(i + 1);
    }
    return sum;
}

TEST(PointEdit, ABezierPieceAddsThreePointsAndKeepsTheShape) {
    Fixture f = openModel();
    const std::vector<Point3> before = f.live.session.model().objects[0].points;
    const Effects fx = press(f, {0, 1}, ViewerKey::AddPoint);
    EXPECT_EQ(fx.message, "added 3 control points");
    const std::vector<Point3>& after = f.live.session.model().objects[0].points;
    ASSERT_EQ(after.size(), 10u);
    EXPECT_EQ(*f.state.selected, (PointRef{0, 3}));  // the new joint
    // Split at the middle of the first piece: the first half of the curve
    // is the first piece, now two; the second half unchanged.
    for (int i = 0; i <= 64; ++i) {
        const double s = i / 64.0;
        const Point3 was = chainAt(before, 3, s);
        const Point3 now = s <= 0.5 ? chainAt(after, 3, s * 4.0 / 3.0) : chainAt(after, 3, (1.0 + 2.0 * s) / 3.0);
        EXPECT_NEAR(glm::length(now - was), 0.0, 1e-12) << s;
    }
    const SwpModel saved = savedModel(f);
    ASSERT_EQ(saved.objects[0].points.size(), 10u);
    for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(saved.objects[0].points[i], after[i]);
    const std::string text = test::readFile(f.path).value_or("");
    EXPECT_NE(text.find("bez2 profile 8 10   # two pieces\n"), std::string::npos) << text;
    EXPECT_NE(text.find("# one of each kind whose count can change\n"), std::string::npos);
    EXPECT_NE(text.find("srev vase 24 profile\nbsp3 path 8 5 [0 0 0]"), std::string::npos) << text;
    // The halves' points as short as the arithmetic allows: (0.2 + 1) / 2 is 0.6.
    EXPECT_NE(text.find("[0.2 -1] [0.6 -0.75] "), std::string::npos) << text;
}

TEST(PointEdit, AtTheLastPointAPieceContinuesTheCurve) {
    Fixture f = openModel();
    press(f, {0, 6}, ViewerKey::AddPoint);
    const std::vector<Point3>& cp = f.live.session.model().objects[0].points;
    ASSERT_EQ(cp.size(), 10u);
    EXPECT_EQ(*f.state.selected, (PointRef{0, 9}));
    // C1 at the old end: the new first handle mirrors the old last one.
    EXPECT_NEAR(glm::length((cp[7] - cp[6]) - (cp[6] - cp[5])), 0.0, 1e-15);
    EXPECT_EQ(savedModel(f).objects[0].points.size(), 10u);
    // Saved as the arithmetic meant them: 0.4 + 0.3 is 0.7, not 0.7000000000000001.
    const std::string text = test::readFile(f.path).value_or("");
    EXPECT_NE(text.find("[0.4 1.6] [0.7 1.8] [1 2] [1.3 2.2]\n"), std::string::npos) << text;
}

TEST(PointEdit, DeletingAJointRemovesItsPieceNeverTheLast) {
    Fixture f = openModel();
    const std::vector<Point3> before = f.live.session.model().objects[0].points;
    EXPECT_EQ(press(f, {0, 4}, ViewerKey::DeletePoint).message, "deleted 3 control points");  // joint 3 and its handles
    const std::vector<Point3>& cp = f.live.session.model().objects[0].points;
    ASSERT_EQ(cp.size(), 4u);
    EXPECT_EQ(cp[0], before[0]);
    EXPECT_EQ(cp[1], before[1]);
    EXPECT_EQ(cp[2], before[5]);
    EXPECT_EQ(cp[3], before[6]);
    const Effects refused = press(f, {0, 0}, ViewerKey::DeletePoint);
    EXPECT_EQ(refused.message, "cannot delete: bez2 'profile' keeps at least 4 control points (one piece)");
    EXPECT_EQ(f.live.session.model().objects[0].points.size(), 4u);
    const SwpModel saved = savedModel(f);
    EXPECT_EQ(saved.objects[0].points, cp);
    // The emptied line of the deleted points is gone with them.
    EXPECT_NE(test::readFile(f.path).value_or("").find("bez2 profile 8 4   # two pieces\n[0.2 -1] [1 -0.5] [0.1 1.4] "
                                                       "[0.4 1.6]\nsrev"),
              std::string::npos)
        << test::readFile(f.path).value_or("");
}

TEST(PointEdit, UndoRestoresTheTextAndRedoTheEdit) {
    Fixture f = openModel();
    press(f, {2, 2}, ViewerKey::AddPoint);
    press(f, {2, 0}, ViewerKey::DeletePoint);
    EXPECT_EQ(f.live.session.model().objects[2].points.size(), 5u);
    EXPECT_TRUE(f.live.session.undo());
    EXPECT_TRUE(f.live.session.undo());
    EXPECT_EQ(f.live.session.text(), kModel);
    EXPECT_FALSE(f.live.session.dirty());
    EXPECT_TRUE(f.live.session.redo());
    EXPECT_EQ(f.live.session.model().objects[2].points.size(), 6u);
    // A point moved after the edit is saved in the new list.
    ASSERT_TRUE(f.live.session.movePoint({2, 3}, Point3{2.5, 0.25, 0.5}));
    const SwpModel saved = savedModel(f);
    ASSERT_EQ(saved.objects[2].points.size(), 6u);
    EXPECT_EQ(saved.objects[2].points[3], (Point3{2.5, 0.25, 0.5}));
    EXPECT_EQ(saved.objects[2].points[2], (Point3{2, 1, 1}));
}

TEST(PointEdit, EachKindKeepsItsRule) {
    Fixture f = openModel();
    // B-spline: one point, halfway to the next; down to 4.
    press(f, {2, 1}, ViewerKey::AddPoint);
    EXPECT_EQ(f.live.session.model().objects[2].points[2], (Point3{1.5, 1, 0.5}));
    for (int k = 0; k < 2; ++k) press(f, {2, 0}, ViewerKey::DeletePoint);
    EXPECT_EQ(f.live.session.model().objects[2].points.size(), 4u);
    EXPECT_NE(press(f, {2, 0}, ViewerKey::DeletePoint).message.find("keeps at least 4"), std::string::npos);
    // A quadratic Bézier chain: pieces of 2 points.
    press(f, {3, 0}, ViewerKey::AddPoint);
    EXPECT_EQ(f.live.session.model().objects[3].points.size(), 7u);
    press(f, {3, 2}, ViewerKey::DeletePoint);
    press(f, {3, 2}, ViewerKey::DeletePoint);
    EXPECT_EQ(f.live.session.model().objects[3].points.size(), 3u);
    EXPECT_NE(press(f, {3, 2}, ViewerKey::DeletePoint).message.find("keeps at least 3"), std::string::npos);
    // Hermite: a pair, the piece's middle.
    press(f, {4, 1}, ViewerKey::AddPoint);
    const std::vector<Point3>& h = f.live.session.model().objects[4].points;
    ASSERT_EQ(h.size(), 6u);
    EXPECT_EQ(h[2], (Point3{1, 0.5, 0}));  // (P0 + P1)/2 + (m0 - m1)/8
    EXPECT_NE(press(f, {4, 0}, ViewerKey::DeletePoint).message.find("deleted 2"), std::string::npos);
    EXPECT_NE(press(f, {4, 0}, ViewerKey::DeletePoint).message.find("keeps at least 4"), std::string::npos);
    // Catmull-Rom through two points: one more; never below 2.
    press(f, {5, 1}, ViewerKey::AddPoint);
    EXPECT_EQ(f.live.session.model().objects[5].points.back(), (Point3{2, 4, 6}));
    press(f, {5, 0}, ViewerKey::DeletePoint);
    EXPECT_NE(press(f, {5, 0}, ViewerKey::DeletePoint).message.find("keeps at least 2"), std::string::npos);
    // A conic has three points always; the surface none.
    EXPECT_EQ(press(f, {6, 0}, ViewerKey::AddPoint).message, "cannot add: conic2 'arc' always has 3 control points");
    // After all of it the saved model parses (savedModel checks) and says so.
    const SwpModel saved = savedModel(f);
    EXPECT_EQ(saved.objects[2].points.size(), 4u);
    EXPECT_EQ(saved.objects[3].points.size(), 3u);
    EXPECT_EQ(saved.objects[4].points.size(), 4u);
    EXPECT_EQ(saved.objects[5].points.size(), 2u);
}

TEST(PointEdit, RandomEditsKeepTheModelValid) {
    // Random adds and deletes (fixed seed) on random points: every saved
    // text parses, and holds what the session shows.
    test::Rng rng(10);
    Fixture f = openModel();
    for (int i = 0; i < 60; ++i) {
        const std::size_t object = std::size_t(std::vector<int>{0, 2, 3, 4, 5}[std::size_t(rng.integer(0, 4))]);
        const std::size_t n = f.live.session.model().objects[object].points.size();
        press(f, {object, std::size_t(rng.integer(0, int(n) - 1))},
              rng.integer(0, 1) ? ViewerKey::AddPoint : ViewerKey::DeletePoint);
        if (i % 10 == 9) {
            const SwpModel saved = savedModel(f);
            ASSERT_EQ(saved.objects.size(), f.live.session.model().objects.size());
            for (std::size_t o = 0; o < saved.objects.size(); ++o)
                EXPECT_EQ(saved.objects[o].points, f.live.session.model().objects[o].points);
        }
    }
}

TEST(PointEdit, CurvesWithKnotOrWeightListsRefuse) {
    Fixture f = openModel("bspline2 b 8 2 4 [0 0] [1 1] [2 0] [3 1] knots=0,0,0,1,2,2,2\n");
    EXPECT_NE(press(f, {0, 1}, ViewerKey::AddPoint).message.find("knots= or weights="), std::string::npos);
    EXPECT_FALSE(f.live.session.dirty());
}

/// The sine of the angle between a joint's two handle directions: 0 when
/// P(j-1), P(j), P(j+1) are collinear (G1 there).
double alignment(const std::vector<Point3>& cp, std::size_t j) {
    const Vec3 in = cp[j] - cp[j - 1], out = cp[j + 1] - cp[j];
    return glm::length(glm::cross(in, out)) / (glm::length(in) * glm::length(out));
}

TEST(HandleTypes, RandomDragsKeepAlignedG1AndMirroredC1) {
    // A 3D cubic chain with two joints; random drags (fixed seed) of the
    // joints and their handles, in random views.
    constexpr const char* kChain = "bez3 chain 8 7 [0 0 0] [1 0.5 0] [2 1 0.2] [3 1 0.4] [4 1 0.6] [5 0 1] [6 0 0]\n";
    test::Rng rng(4242);
    for (const HandleType type : {HandleType::Aligned, HandleType::Mirrored}) {
        Fixture f = openModel(kChain);
        const std::vector<Point3> start = f.live.session.model().objects[0].points;
        EXPECT_EQ(handleTypeOf(f.live.session.model().objects[0], 3),
                  HandleType::Mirrored);  // evenly spaced in the file
        f.state.handleTypes[{0, 3}] = type;
        for (int round = 0; round < 200; ++round) {
            orbit(f.state.camera, rng.uniform(-40, 40), rng.uniform(-20, 20));
            const std::size_t point = std::size_t(rng.integer(2, 4));
            const std::vector<Point3> before = f.live.session.model().objects[0].points;
            const glm::dvec2 from = projectToScreen(f.state.camera, before[point], 800, 600).pixel;
            const glm::dvec2 by{rng.uniform(-60, 60), rng.uniform(-60, 60)};
            applyEvent(f.state, f.live, [&] {
                InputEvent e;
                e.type = InputEvent::Type::PointerDown;
                e.x = from.x;
                e.y = from.y;
                return e;
            }());
            if (f.state.gesture != ViewerState::Gesture::DragPoint) continue;  // hidden behind another point
            for (int k = 1; k <= 4; ++k) {
                InputEvent e;
                e.type = InputEvent::Type::PointerMove;
                e.x = from.x + by.x * k / 4;
                e.y = from.y + by.y * k / 4;
                e.ctrl = rng.integer(0, 3) == 0;
                applyEvent(f.state, f.live, e);
            }
            InputEvent up;
            up.type = InputEvent::Type::PointerUp;
            applyEvent(f.state, f.live, up);
            const std::size_t moved = f.state.selected->point;
            if (moved < 2 || moved > 4) {  // another point was nearer the pointer
                f.live.session.undo();
                continue;
            }
            const std::vector<Point3>& cp = f.live.session.model().objects[0].points;
            if (type == HandleType::Aligned) {
                EXPECT_LE(alignment(cp, 3), 1e-12) << round;
                EXPECT_GT(glm::dot(cp[3] - cp[2], cp[4] - cp[3]), 0.0);
                // The handle that followed kept its length.
                if (moved != 3) {
                    const std::size_t other = moved == 2 ? 4 : 2;
                    EXPECT_NEAR(glm::length(cp[other] - cp[3]), glm::length(before[other] - before[3]), 1e-12);
                }
            } else {
                EXPECT_LE(glm::length((cp[4] - cp[3]) - (cp[3] - cp[2])), 1e-12 * glm::length(cp[4] - cp[3])) << round;
            }
            // The other joint and the ends are never moved.
            for (const std::size_t i : {std::size_t(0), std::size_t(1), std::size_t(5), std::size_t(6)})
                EXPECT_EQ(cp[i], start[i]);
        }
        // Saved and read back, the joint is still smooth to 1e-12.
        const SwpModel saved = savedModel(f);
        if (type == HandleType::Aligned)
            EXPECT_LE(alignment(saved.objects[0].points, 3), 1e-12);
        else
            EXPECT_LE(glm::length((saved.objects[0].points[4] - saved.objects[0].points[3]) -
                                  (saved.objects[0].points[3] - saved.objects[0].points[2])),
                      1e-12 * glm::length(saved.objects[0].points[4] - saved.objects[0].points[3]));
        // One drag is one undo step, the followed handle with it.
        const std::vector<Point3> last = f.live.session.model().objects[0].points;
        ASSERT_TRUE(f.live.session.undo());
        ASSERT_TRUE(f.live.session.redo());
        EXPECT_EQ(f.live.session.model().objects[0].points, last);
    }
}

TEST(HandleTypes, FreeHandlesMoveAloneAndTheKeyCycles) {
    constexpr const char* kChain = "bez2 c 8 7 [0 0] [1 1] [2 1] [3 0] [4 -2] [5 -1] [6 0]\n";
    Fixture f = openModel(kChain);
    const SwpObject& o = f.live.session.model().objects[0];
    EXPECT_EQ(handleTypeOf(o, 3), HandleType::Free);
    EXPECT_EQ(jointOf(o, 2), std::optional<std::size_t>(3));
    EXPECT_EQ(jointOf(o, 4), std::optional<std::size_t>(3));
    EXPECT_FALSE(jointOf(o, 1));  // a handle of an end
    EXPECT_FALSE(jointOf(o, 6));
    // h on the handle after the joint: aligned at once (the handle before
    // turns onto its line), then mirrored, then free.
    EXPECT_EQ(press(f, {0, 4}, ViewerKey::HandleType).message, "handles aligned");
    EXPECT_LE(alignment(f.live.session.model().objects[0].points, 3), 1e-12);
    EXPECT_EQ(f.live.session.model().objects[0].points[4], (Point3{4, -2, 0}));
    EXPECT_EQ(press(f, {0, 4}, ViewerKey::HandleType).message, "handles mirrored");
    EXPECT_EQ(f.live.session.model().objects[0].points[2], (Point3{2, 2, 0}));
    EXPECT_EQ(press(f, {0, 4}, ViewerKey::HandleType).message, "handles free");
    EXPECT_EQ(f.live.session.undoCount(), 2u);  // free moved nothing
    EXPECT_NE(press(f, {0, 0}, ViewerKey::HandleType).message.find("select a joint"), std::string::npos);
}

TEST(Split, APieceSplitAtTKeepsTheShape) {
    // Random cubic and quartic chains (fixed seed), a random piece split at
    // a random t: the curve before and after agree to 1e-12.
    test::Rng rng(55);
    for (int round = 0; round < 100; ++round) {
        const bool cubic = rng.integer(0, 1) == 0;
        const std::size_t p = cubic ? 3 : 4;
        const std::size_t pieces = std::size_t(rng.integer(1, 3));
        std::string text = cubic ? "bez3 c 8 " : "bezier3 c 8 4 ";
        text += std::to_string(pieces * p + 1);
        std::vector<Point3> before;
        for (std::size_t i = 0; i <= pieces * p; ++i) {
            before.push_back(rng.point(-2, 2));
            char buf[128];
            std::snprintf(buf, sizeof buf, " [%.17g %.17g %.17g]", before.back().x, before.back().y, before.back().z);
            text += buf;
        }
        Fixture f = openModel((text + "\n").c_str());
        before = f.live.session.model().objects[0].points;
        f.state.selected = PointRef{0, 0};
        f.state.piece = std::size_t(rng.integer(0, int(pieces) - 1));
        f.state.t = rng.uniform(0.01, 0.99);
        const std::size_t k = f.state.piece;
        const double t = f.state.t;
        InputEvent e;
        e.type = InputEvent::Type::Key;
        e.key = ViewerKey::Split;
        const Effects fx = applyEvent(f.state, f.live, e);
        ASSERT_EQ(fx.message.rfind("split piece", 0), 0u) << fx.message;
        const std::vector<Point3> after = savedModel(f).objects[0].points;  // as saved and read back
        ASSERT_EQ(after.size(), before.size() + p);
        EXPECT_EQ(*f.state.selected, (PointRef{0, k * p + p}));
        for (int i = 0; i <= 50; ++i) {
            const double u = i / 50.0;  // on the split piece
            const double s = (double(k) + u) / double(pieces);
            const Point3 was = chainAt(before, p, s);
            const Point3 now = u <= t ? chainAt(after, p, (double(k) + u / t) / double(pieces + 1))
                                      : chainAt(after, p, (double(k) + 1.0 + (u - t) / (1.0 - t)) / double(pieces + 1));
            EXPECT_LE(glm::length(now - was), 1e-12) << round << ' ' << u;
        }
        // Pieces other than the split one are the same points.
        for (std::size_t i = 0; i <= k * p; ++i) EXPECT_EQ(after[i], before[i]);
        for (std::size_t i = (k + 1) * p; i < before.size(); ++i) EXPECT_EQ(after[i + p], before[i]);
    }
}

TEST(Split, OtherKindsAndEndsRefuse) {
    Fixture f = openModel();
    f.state.selected = PointRef{2, 0};
    f.state.piece = 0;
    InputEvent e;
    e.type = InputEvent::Type::Key;
    e.key = ViewerKey::Split;
    EXPECT_NE(applyEvent(f.state, f.live, e).message.find("not a piecewise Bézier"), std::string::npos);
    f.state.selected = PointRef{0, 0};
    f.state.t = 0.0;
    EXPECT_EQ(applyEvent(f.state, f.live, e).message, "cannot split: t must lie inside (0, 1) to split a piece");
    EXPECT_FALSE(f.live.session.dirty());
}

}  // namespace
}  // namespace swept
