// `swept view` end to end in a virtual X server: a script orbits, toggles
// modes, drags a control point, saves, takes a screenshot and quits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

#include <sys/wait.h>

#include "swept/math/number_text.h"
#include "swept/render/image.h"
#include "swept/scene/swp_parse.h"
#include "swept/view/input_script.h"
#include "swept/view/live_model.h"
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

/// Runs `swept view vase.swp` in `dir` under xvfb-run with `script`; the
/// exit status (stderr in `err`).
int runViewer(const std::string& dir, const std::string& script, std::string& err) {
    std::ofstream(dir + "/script.txt") << script;
    const std::string command = "cd " + dir + " && xvfb-run -a -s \"-screen 0 1280x1024x24\" " + SWEPT_CLI_PATH +
                                " view vase.swp --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                                " --script script.txt > out.txt 2> err.txt";
    const int status = run(command);
    err = test::readFile(dir + "/err.txt").value_or("");
    return status;
}

/// A drag of profile point 3 by (-40, -25) pixels from the home view.
std::string dragProfilePoint() {
    ParseResult parsed = parseSwp(kModel, "vase.swp");
    const ViewerState state = initialState(*parsed.model, {double(kWidth), double(kHeight)});
    const glm::dvec2 from = projectToScreen(state.camera, parsed.model->objects[0].points[2], kWidth, kHeight).pixel;
    const glm::dvec2 to = from + glm::dvec2{-40.0, -25.0};
    return "drag " + std::to_string(from.x) + ' ' + std::to_string(from.y) + ' ' + std::to_string(to.x) + ' ' +
           std::to_string(to.y) + " 6\n";
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

TEST(ViewerQuit, EscWithUnsavedEditsAsksAndTheFileWaitsForTheAnswer) {
    if (run("command -v xvfb-run > /dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
    const std::string dir = test::makeTempDir();
    const std::string model = dir + "/vase.swp";

    // Esc asks; the viewer runs on (it takes screenshots) with the file as
    // it was; cancel keeps the edits (a later save writes them); a second
    // Esc, answered "discard", quits: the last screenshot is never taken.
    std::ofstream(model, std::ios::binary) << kModel;
    std::string err;
    ASSERT_EQ(runViewer(dir,
                        dragProfilePoint() + "key esc\nframes 3\nscreenshot asked.png\n"
                                             "answer cancel\nscreenshot kept.png\n"
                                             "key esc\nanswer discard\nscreenshot never.png\n",
                        err),
              0)
        << err;
    EXPECT_TRUE(exists(dir + "/asked.png")) << err;
    EXPECT_TRUE(exists(dir + "/kept.png")) << err;
    EXPECT_FALSE(exists(dir + "/never.png")) << err;
    EXPECT_EQ(test::readFile(model).value_or(""), kModel);  // discarded: untouched

    // "save" writes the edits, then quits.
    ASSERT_EQ(
        runViewer(dir, dragProfilePoint() + "key esc\nscreenshot asked2.png\nanswer save\nscreenshot never2.png\n",
                  err),
        0)
        << err;
    EXPECT_TRUE(exists(dir + "/asked2.png"));
    EXPECT_FALSE(exists(dir + "/never2.png"));
    const std::string saved = test::readFile(model).value_or("");
    EXPECT_NE(saved, kModel);
    ParseResult reread = parseSwp(saved, model);
    ASSERT_TRUE(reread.model) << saved;
    EXPECT_NE(reread.model->objects[0].points[2], parseSwp(kModel, model).model->objects[0].points[2]);

    // Without unsaved edits Esc quits at once.
    ASSERT_EQ(runViewer(dir, "key esc\nscreenshot never3.png\n", err), 0) << err;
    EXPECT_FALSE(exists(dir + "/never3.png"));
}

TEST(ViewerEdits, HandlesAddedDeletedAndTypedPointsThroughTheWindow) {
    if (run("command -v xvfb-run > /dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
    const std::string dir = test::makeTempDir();
    std::ofstream(dir + "/vase.swp", std::ios::binary) << kModel;
    std::ofstream(dir + "/twin.swp", std::ios::binary) << kModel;
    const SwpModel original = *parseSwp(kModel, "vase.swp").model;

    // The script, written step by step from where the viewer's own state
    // logic (a twin without a window) puts the points; the twin runs it too.
    std::string error;
    auto twin = openLiveModel(dir + "/twin.swp", error);
    ASSERT_TRUE(twin) << error;
    ViewerState state = initialState(twin->session.model(), {double(kWidth), double(kHeight)});
    std::string script;
    const auto step = [&](const std::string& line) {
        const InputScript parsed = parseInputScript(line, "script.txt");
        ASSERT_TRUE(parsed.errors.empty()) << line;
        for (const InputEvent& e : parsed.events) (void)applyEvent(state, *twin, e);
        script += line + "\n";
    };
    const auto pixel = [&](std::size_t i) {
        return projectToScreen(state.camera, twin->session.model().objects[0].points[i], kWidth, kHeight).pixel;
    };
    const auto pickAt = [&](std::size_t i) {
        step("pick " + std::to_string(pixel(i).x) + ' ' + std::to_string(pixel(i).y));
        ASSERT_EQ(*state.selected, (PointRef{0, i}));
    };
    // The handle after joint P3 aligned (P2 turns onto its line), then dragged.
    pickAt(4);
    step("key h");
    const glm::dvec2 from = pixel(4), to = from + glm::dvec2{30.0, -20.0};
    step("drag " + std::to_string(from.x) + ' ' + std::to_string(from.y) + ' ' + std::to_string(to.x) + ' ' +
         std::to_string(to.y) + " 6");
    // A piece after the last point; its end typed; the new joint P6's piece deleted.
    pickAt(6);
    step("key insert");
    ASSERT_EQ(twin->session.model().objects[0].points.size(), 10u);
    step("set x 0.1");
    step("set y -2.675");
    pickAt(7);
    step("key delete");
    ASSERT_EQ(twin->session.model().objects[0].points.size(), 7u);
    step("save");

    ASSERT_EQ(runViewer(dir, script, error), 0) << error;
    const std::string saved = test::readFile(dir + "/vase.swp").value_or("");
    EXPECT_EQ(saved, twin->session.text());  // the window did what the state logic does
    ParseResult reread = parseSwp(saved, "vase.swp");
    ASSERT_TRUE(reread.model) << saved;
    const std::vector<Point3>& cp = reread.model->objects[0].points;
    ASSERT_EQ(cp.size(), 7u) << saved;
    EXPECT_EQ(cp[0], original.objects[0].points[0]);
    EXPECT_EQ(cp[1], original.objects[0].points[1]);
    EXPECT_EQ(cp[3], original.objects[0].points[3]);  // the joint stays
    EXPECT_NE(cp[4], original.objects[0].points[4]);  // the handle moved
    // G1 at the joint: P2, P3, P4 collinear, the handles on opposite sides.
    const Vec3 in = cp[3] - cp[2], out = cp[4] - cp[3];
    EXPECT_LE(glm::length(glm::cross(in, out)) / (glm::length(in) * glm::length(out)), 1e-12) << saved;
    EXPECT_GT(glm::dot(in, out), 0.0);
    // The typed numbers land exactly and are saved as typed.
    EXPECT_EQ(cp[6], (Point3{0.1, -2.675, 0.0}));
    // The added point kept: 1.6, not the 1.5999999999999999 of 1.2 + 2 * 0.2.
    EXPECT_NE(saved.find("[-1.1 1.6] [0.1 -2.675]\n"), std::string::npos) << saved;
    EXPECT_NE(saved.find("bez2 profile 16 7\n"), std::string::npos) << saved;
    EXPECT_NE(saved.find("srev vase 48 profile   # about y\n"), std::string::npos) << saved;
}

TEST(ViewerEdits, ACtrlDragOnThe2DCanvasSavesGridNumbers) {
    if (run("command -v xvfb-run > /dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
    const std::string dir = test::makeTempDir();
    std::ofstream(dir + "/vase.swp", std::ios::binary) << kModel;
    std::ofstream(dir + "/twin.swp", std::ios::binary) << kModel;
    std::string error;
    auto twin = openLiveModel(dir + "/twin.swp", error);
    ASSERT_TRUE(twin) << error;
    ViewerState state = initialState(twin->session.model(), {double(kWidth), double(kHeight)});
    std::string script = "key 2\n";
    for (const InputEvent& e : parseInputScript(script, "script.txt").events) (void)applyEvent(state, *twin, e);
    ASSERT_TRUE(state.canvas2D);
    const glm::dvec2 from =
        projectToScreen(state.camera, twin->session.model().objects[0].points[4], kWidth, kHeight).pixel;
    const glm::dvec2 to = from + glm::dvec2{57.0, -43.0};
    script += "drag " + std::to_string(from.x) + ' ' + std::to_string(from.y) + ' ' + std::to_string(to.x) + ' ' +
              std::to_string(to.y) + " 5 ctrl\nsave\n";
    for (const InputEvent& e : parseInputScript(script.substr(6), "script.txt").events)
        (void)applyEvent(state, *twin, e);

    ASSERT_EQ(runViewer(dir, script, error), 0) << error;
    const std::string saved = test::readFile(dir + "/vase.swp").value_or("");
    EXPECT_EQ(saved, twin->session.text());
    const SwpModel model = *parseSwp(saved, "vase.swp").model;
    const Point3 p = model.objects[0].points[4];
    EXPECT_NE(p, parseSwp(kModel, "vase.swp").model->objects[0].points[4]);
    // On the grid (a step of 0.1 for this model), written as such.
    EXPECT_EQ(state.snapStep, 0.1);
    const PointSpan& span = model.objects[0].pointText[4];
    for (int k = 0; k < 2; ++k) {
        const std::string text = saved.substr(span.coords[std::size_t(k)].offset, span.coords[std::size_t(k)].length);
        EXPECT_EQ(text, shortestText(std::round(p[k] / 0.1) / 10.0)) << text;
        EXPECT_LE(text.size(), 4u) << text;  // "-0.1", "0.4"
    }
}

/// The fenced block of `markdown` that follows the first line containing
/// `marker`.
std::string blockAfter(const std::string& markdown, const std::string& marker) {
    const std::size_t at = markdown.find(marker);
    if (at == std::string::npos) return "";
    const std::size_t open = markdown.find("```", at);
    const std::size_t start = markdown.find('\n', open) + 1;
    const std::size_t close = markdown.find("\n```", start);
    return markdown.substr(start, close + 1 - start);
}

TEST(ViewerDocs, TheScriptOfTheDocsDragsAPointOfItsModel) {
    const auto doc = test::readFile(std::string(SWEPT_SOURCE_DIR) + "/docs/viewer.md");
    ASSERT_TRUE(doc);
    const std::string commands = blockAfter(*doc, "This one works on a copy of the example model");
    const std::string script = blockAfter(*doc, "with `vase.txt`:");
    ASSERT_NE(commands.find("cp examples/vase-and-knot.swp vase.swp"), std::string::npos) << commands;
    ASSERT_NE(commands.find("swept view vase.swp --script vase.txt"), std::string::npos) << commands;
    const std::string modelText =
        test::readFile(std::string(SWEPT_SOURCE_DIR) + "/examples/vase-and-knot.swp").value_or("");
    ASSERT_FALSE(modelText.empty());

    // Without a window: the script's events up to its drag, from the
    // viewer's default state in the default window, and the drag must
    // press on a control point (the one the docs name).
    const std::string dir = test::makeTempDir();
    std::ofstream(dir + "/vase.swp", std::ios::binary) << modelText;
    std::string error;
    auto live = openLiveModel(dir + "/vase.swp", error);
    ASSERT_TRUE(live) << error;
    ViewerState state = initialState(live->session.model(), {1280.0, 800.0});
    const InputScript parsed = parseInputScript(script, "vase.txt");
    ASSERT_TRUE(parsed.errors.empty()) << formatDiagnostic(parsed.errors[0]);
    bool pressed = false;
    for (const InputEvent& e : parsed.events) {
        if (e.type == InputEvent::Type::PointerDown) {
            (void)applyEvent(state, *live, e);
            std::string where;
            const SwpObject& profile = live->session.model().objects[0];
            for (std::size_t i = 0; i < profile.points.size(); ++i) {
                const glm::dvec2 px = projectToScreen(state.camera, profile.points[i], 1280, 800).pixel;
                where += " P" + std::to_string(i) + " at (" + std::to_string(px.x) + ", " + std::to_string(px.y) + ")";
            }
            ASSERT_EQ(state.gesture, ViewerState::Gesture::DragPoint)
                << "the drag misses; the profile's points are" << where;
            EXPECT_EQ(*state.selected, (PointRef{0, 3})) << where;
            pressed = true;
            break;
        }
        if (e.type == InputEvent::Type::Key || e.type == InputEvent::Type::Orbit) (void)applyEvent(state, *live, e);
    }
    ASSERT_TRUE(pressed) << "the script has no drag";

    // In the window, as the docs run it.
    if (run("command -v xvfb-run > /dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
    std::ofstream(dir + "/vase.txt") << script;
    const int status = run("cd " + dir + " && xvfb-run -a -s \"-screen 0 1280x1024x24\" " + SWEPT_CLI_PATH +
                           " view vase.swp --script vase.txt > out.txt 2> err.txt");
    const std::string err = test::readFile(dir + "/err.txt").value_or("");
    ASSERT_EQ(status, 0) << err;
    EXPECT_NE(err.find("moved a control point"), std::string::npos) << err;
    EXPECT_TRUE(exists(dir + "/vase.png")) << err;
    const std::string saved = test::readFile(dir + "/vase.swp").value_or("");
    ParseResult reread = parseSwp(saved, "vase.swp");
    ASSERT_TRUE(reread.model) << saved;
    const SwpModel original = *parseSwp(modelText, "vase.swp").model;
    EXPECT_NE(reread.model->objects[0].points[3], original.objects[0].points[3]);
    // Its two numbers changed, every other byte as it was.
    const PointSpan& was = original.objects[0].pointText[3];
    const PointSpan& now = reread.model->objects[0].pointText[3];
    const std::size_t from = was.coords[0].offset, to = was.coords[1].offset + was.coords[1].length;
    ASSERT_EQ(now.coords[0].offset, from);
    EXPECT_EQ(saved.substr(0, from), modelText.substr(0, from));
    EXPECT_EQ(saved.substr(now.coords[1].offset + now.coords[1].length), modelText.substr(to));
}

}  // namespace
}  // namespace swept
