// `swept view` end to end in a virtual X server: a script orbits, toggles
// modes, drags a control point, saves, takes a screenshot and quits.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>

#include <sys/wait.h>

#include "swept/render/image.h"
#include "swept/scene/swp_parse.h"
#include "swept/view/viewer_state.h"
#include "test_support.h"

namespace swept {
namespace {

constexpr const char* kModel =
    "# a vase, its profile dragged by the test\n"
    "bez2 profile 16 7\n"
    "[0 -1] [-0.8 -1] [-1 -0.6]\n"
    "[-0.7 0]\n"
    "[-0.3 0.5] [-0.8 1] [-0.9 1.2]\n"
    "srev vase 48 profile   # about y\n";

constexpr int kWidth = 1024;
constexpr int kHeight = 768;

int run(const std::string& command) {
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ViewerSmoke, ScriptedSessionDragsSavesAndScreenshots) {
    if (run("command -v xvfb-run > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb); the viewer was not run";
    const std::string dir = test::makeTempDir();
    const std::string model = dir + "/vase.swp";
    std::ofstream(model, std::ios::binary) << kModel;

    // Where control point 3 of the profile appears after the script's orbit:
    // the viewer's own state logic, from the same start.
    ParseResult parsed = parseSwp(kModel, model);
    ASSERT_TRUE(parsed.model);
    const SwpModel original = *parsed.model;
    ViewerState state = initialState(original, {double(kWidth), double(kHeight)});
    orbit(state.camera, -15.0, 10.0);
    const Point3 grabbed = original.objects[0].points[2];
    const glm::dvec2 from = projectToScreen(state.camera, grabbed, kWidth, kHeight).pixel;
    const glm::dvec2 to = from + glm::dvec2{-40.0, -25.0};

    const std::string shot = dir + "/shot.png";
    const std::string script = dir + "/script.txt";
    std::ofstream(script) << "orbit -15 10\n"
                          << "key s\nkey s\nkey s\n"  // the surface mode goes round to smooth
                          << "key c\nkey c\n"
                          << "frames 2\n"
                          << "drag " << from.x << ' ' << from.y << ' ' << to.x << ' ' << to.y << " 12\n"
                          << "save\n"
                          << "key p\n"
                          << "screenshot " << shot << "\n"
                          << "quit\n";
    const std::string command = "cd " + dir + " && xvfb-run -a -s \"-screen 0 1280x1024x24\" " + SWEPT_CLI_PATH +
                                " view vase.swp --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                                " --script script.txt > out.txt 2> err.txt";
    const int status = run(command);
    ASSERT_EQ(status, 0) << test::readFile(dir + "/err.txt").value_or("");

    // The screenshot shows something: several colours, not all background.
    std::string error;
    const Image image = readPng(shot, error);
    ASSERT_FALSE(image.empty()) << error;
    EXPECT_EQ(image.width, kWidth);
    EXPECT_EQ(image.height, kHeight);
    std::set<std::uint32_t> colours;
    std::size_t differ = 0;
    const std::uint8_t* corner = image.pixel(0, 0);
    for (int y = 0; y < image.height; y += 2)
        for (int x = 0; x < image.width; x += 2) {
            const std::uint8_t* p = image.pixel(x, y);
            colours.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
            if (p[0] != corner[0] || p[1] != corner[1] || p[2] != corner[2]) ++differ;
        }
    EXPECT_GE(colours.size(), 16u);
    EXPECT_GT(differ, std::size_t(image.width) * std::size_t(image.height) / 4 / 20);  // over 5 % drawn

    // The saved model parses and differs from the original in the dragged
    // point's numbers only.
    const auto saved = test::readFile(model);
    ASSERT_TRUE(saved);
    ParseResult reread = parseSwp(*saved, model);
    ASSERT_TRUE(reread.model) << *saved;
    const SwpModel& edited = *reread.model;
    ASSERT_EQ(edited.objects.size(), original.objects.size());
    for (std::size_t o = 0; o < original.objects.size(); ++o)
        for (std::size_t i = 0; i < original.objects[o].points.size(); ++i)
            if (o != 0 || i != 2) {
                EXPECT_EQ(edited.objects[o].points[i], original.objects[o].points[i]);
            }
    const Point3 moved = edited.objects[0].points[2];
    EXPECT_NE(moved, grabbed);
    EXPECT_EQ(moved.z, 0.0);
    // It landed under the pointer's end.
    EXPECT_NEAR(glm::length(projectToScreen(state.camera, moved, kWidth, kHeight).pixel - to), 0.0, 0.5);
    // Byte for byte, the file is the original outside the point's numbers.
    const PointSpan& span = original.objects[0].pointText[2];
    const std::size_t begin = span.coords[0].offset;
    const std::size_t end = span.coords[1].offset + span.coords[1].length;
    const std::string text = kModel;
    const std::size_t tail = text.size() - end;
    ASSERT_GE(saved->size(), begin + tail);
    EXPECT_EQ(saved->substr(0, begin), text.substr(0, begin));
    EXPECT_EQ(saved->substr(saved->size() - tail), text.substr(end));
    EXPECT_NE(*saved, text);
}

}  // namespace
}  // namespace swept
