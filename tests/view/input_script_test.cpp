#include "swept/view/input_script.h"

#include <gtest/gtest.h>

#include <sstream>

#include "test_support.h"

namespace swept {
namespace {

using Type = InputEvent::Type;

TEST(InputScript, ParsesEveryCommand) {
    const InputScript s = parseInputScript(
        "# a comment\n"
        "orbit 30 -10\n"
        "\n"
        "pan 5 6   # trailing comment\n"
        "zoom 1.5\n"
        "key space\n"
        "key ctrl+shift+z\n"
        "pick 100 200\n"
        "undo\nredo\nsave\n"
        "screenshot out/shot.png\n"
        "frames 3\n"
        "quit\n",
        "s.txt");
    ASSERT_TRUE(s.errors.empty()) << formatDiagnostic(s.errors[0]);
    ASSERT_EQ(s.events.size(), 12u);
    EXPECT_EQ(s.events[0].type, Type::Orbit);
    EXPECT_EQ(s.events[0].x, 30);
    EXPECT_EQ(s.events[0].y, -10);
    EXPECT_EQ(s.events[0].line, 2);
    EXPECT_EQ(s.events[1].type, Type::Pan);
    EXPECT_EQ(s.events[1].line, 4);
    EXPECT_EQ(s.events[2].amount, 1.5);
    EXPECT_EQ(s.events[3].key, ViewerKey::ResetView);
    EXPECT_EQ(s.events[4].key, ViewerKey::Redo);
    EXPECT_EQ(s.events[5].type, Type::Pick);
    EXPECT_EQ(s.events[6].key, ViewerKey::Undo);
    EXPECT_EQ(s.events[7].key, ViewerKey::Redo);
    EXPECT_EQ(s.events[8].key, ViewerKey::Save);
    EXPECT_EQ(s.events[9].type, Type::Screenshot);
    EXPECT_EQ(s.events[9].path, "out/shot.png");
    EXPECT_EQ(s.events[10].count, 3);
    EXPECT_EQ(s.events[11].type, Type::Quit);
}

TEST(InputScript, ADragIsPressMovesRelease) {
    const InputScript s = parseInputScript("drag 10 20 50 100 4\ndrag 0 0 10 10\n", "s.txt");
    ASSERT_TRUE(s.errors.empty());
    ASSERT_EQ(s.events.size(), 6u + 2u + kDefaultDragSteps);
    EXPECT_EQ(s.events[0].type, Type::PointerDown);
    EXPECT_EQ(s.events[0].button, PointerButton::Left);
    for (int k = 1; k <= 4; ++k) {
        EXPECT_EQ(s.events[std::size_t(k)].type, Type::PointerMove);
        EXPECT_DOUBLE_EQ(s.events[std::size_t(k)].x, 10 + 10.0 * k);
        EXPECT_DOUBLE_EQ(s.events[std::size_t(k)].y, 20 + 20.0 * k);
    }
    EXPECT_EQ(s.events[5].type, Type::PointerUp);
    EXPECT_EQ(s.events[5].x, 50);
    EXPECT_EQ(s.events[6].line, 2);
}

TEST(InputScript, ErrorsNameTheirLineAndColumn) {
    const InputScript s = parseInputScript(
        "orbit 1 2\n"
        "jump 3\n"
        "zoom -2\n"
        "key q\n"
        "drag 1 2 3\n"
        "pan 1 two\n"
        "frames 0\n"
        "quit now\n",
        "s.txt");
    EXPECT_TRUE(s.events.empty());
    ASSERT_EQ(s.errors.size(), 7u);
    for (std::size_t i = 0; i < s.errors.size(); ++i) EXPECT_EQ(s.errors[i].loc.line, int(i) + 2);
    EXPECT_EQ(formatDiagnostic(s.errors[0]),
              "s.txt:2:1: error: unknown command 'jump'; expected orbit, pan, zoom, key, pick, drag, undo, redo, "
              "save, screenshot, frames, answer, set or quit");
    EXPECT_EQ(s.errors[1].message, "zoom factor must be positive");
    EXPECT_EQ(s.errors[1].loc.column, 6);
    EXPECT_NE(s.errors[2].message.find("unknown key 'q'"), std::string::npos);
    EXPECT_EQ(s.errors[3].message, "'drag' takes 4 or 5 arguments, found 3");
    EXPECT_EQ(s.errors[4].message, "expected a number, found 'two'");
    EXPECT_EQ(s.errors[4].loc.column, 7);
    EXPECT_NE(s.errors[5].message.find("whole number"), std::string::npos);
    EXPECT_EQ(s.errors[6].message, "'quit' takes 0 arguments, found 1");
    EXPECT_EQ(s.errors[6].loc.column, 6);
}

TEST(InputScript, QuitQuestionTypedCoordinatesAndSnappingDrags) {
    const InputScript s = parseInputScript(
        "key esc\n"
        "answer save\nanswer discard\nanswer cancel\n"
        "set x 0.1\nset z -2.5e-3\n"
        "drag 1 2 3 4 2 ctrl\n",
        "s.txt");
    ASSERT_TRUE(s.errors.empty()) << formatDiagnostic(s.errors[0]);
    ASSERT_EQ(s.events.size(), 6u + 4u);
    EXPECT_EQ(s.events[0].type, Type::Key);
    EXPECT_EQ(s.events[0].key, ViewerKey::Quit);
    EXPECT_EQ(s.events[1].type, Type::Answer);
    EXPECT_EQ(s.events[1].answer, QuitAnswer::Save);
    EXPECT_EQ(s.events[2].answer, QuitAnswer::Discard);
    EXPECT_EQ(s.events[3].answer, QuitAnswer::Cancel);
    EXPECT_EQ(s.events[4].type, Type::SetCoordinate);
    EXPECT_EQ(s.events[4].count, 0);
    EXPECT_EQ(s.events[4].amount, 0.1);
    EXPECT_EQ(s.events[5].count, 2);
    EXPECT_EQ(s.events[5].amount, -2.5e-3);
    for (std::size_t i = 6; i < 10; ++i) EXPECT_TRUE(s.events[i].ctrl);
    EXPECT_EQ(s.events[7].x, 2);  // two motions: halfway first

    const InputScript bad = parseInputScript("answer maybe\nset w 1\nset x\n", "s.txt");
    ASSERT_EQ(bad.errors.size(), 3u);
    EXPECT_EQ(formatDiagnostic(bad.errors[0]),
              "s.txt:1:8: error: unknown answer 'maybe'; expected save, discard or cancel");
    EXPECT_EQ(bad.errors[1].message, "unknown coordinate 'w'; expected x, y or z");
    EXPECT_EQ(bad.errors[2].message, "'set' takes 2 arguments, found 1");
}

TEST(InputScript, KeyNames) {
    EXPECT_EQ(keyOfName("c"), ViewerKey::Curves);
    EXPECT_EQ(keyOfName("p"), ViewerKey::Controls);
    EXPECT_EQ(keyOfName("s"), ViewerKey::SurfaceMode);
    EXPECT_EQ(keyOfName("f12"), ViewerKey::Screenshot);
    EXPECT_FALSE(keyOfName("C"));
    EXPECT_FALSE(keyOfName(""));
    EXPECT_NE(keyNames().find("space"), std::string::npos);
    EXPECT_EQ(keyOfName("1"), ViewerKey::ViewFront);
    EXPECT_EQ(keyOfName("3"), ViewerKey::ViewSide);
    EXPECT_EQ(keyOfName("7"), ViewerKey::ViewTop);
    EXPECT_EQ(keyOfName("h"), ViewerKey::HandleType);
    EXPECT_EQ(keyOfName("k"), ViewerKey::Split);
    EXPECT_EQ(keyOfName("b"), ViewerKey::Comb);
    EXPECT_EQ(keyOfName("v"), ViewerKey::Tangents);
}

TEST(InputScript, TheDocsListEveryKeyAScriptTakes) {
    // docs/viewer.md's row for `key NAME` names the keys in one code span.
    const auto doc = test::readFile(std::string(SWEPT_SOURCE_DIR) + "/docs/viewer.md");
    ASSERT_TRUE(doc);
    const std::string row = "| `key NAME` | a key: `";
    const std::size_t at = doc->find(row);
    ASSERT_NE(at, std::string::npos);
    const std::size_t start = at + row.size();
    std::istringstream documented(doc->substr(start, doc->find('`', start) - start));
    std::string listed;
    for (std::string name; documented >> name;) {
        EXPECT_TRUE(keyOfName(name)) << name;
        listed += (listed.empty() ? "" : ", ") + name;
    }
    EXPECT_EQ(listed, keyNames());  // all of them, in the table's order
}

}  // namespace
}  // namespace swept
