// `swept view`: the interactive viewer and curve editor (GLFW, Dear ImGui,
// the renderer of swept_render). The state and its reactions to input are
// in view/viewer_state.h; this file turns window events into InputEvents,
// draws the panels and the picture.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <iostream>
#include <memory>
#include <string>
#include <tuple>

#include <epoxy/gl.h>
// epoxy first: GLFW must not include the system GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "options.h"
#include "swept/io/read_file.h"
#include "swept/math/number_text.h"
#include "swept/render/headless.h"
#include "swept/render/image.h"
#include "swept/render/renderer.h"
#include "swept/view/control_handles.h"
#include "swept/view/de_casteljau.h"
#include "swept/view/input_script.h"
#include "swept/view/live_model.h"
#include "swept/view/viewer_draw.h"
#include "swept/view/viewer_state.h"
#include "view.h"

namespace swept::cli {

namespace {

/// Everything the window's callbacks and the loop share.
struct App {
    ViewerState state;
    LiveModel live;
    SceneDraw draw;
    bool rebuild = true;
    std::deque<InputEvent> windowEvents;
    std::deque<InputEvent> script;
    bool scripted = false;
    int waitFrames = 0;
    int screenshotCount = 0;
    std::string status;
    bool failed = false;           ///< a scripted save or screenshot failed: exit 1
    glm::dvec2 pointerScale{1.0};  ///< framebuffer pixels per window coordinate
    /// The selected point's coordinates as typed in the panel; a field being
    /// edited keeps its text, the others follow the model.
    std::array<std::array<char, 64>, 3> coordText{};
    int editingAxis = -1;
};

App& appOf(GLFWwindow* window) { return *static_cast<App*>(glfwGetWindowUserPointer(window)); }

glm::dvec2 pointerOf(GLFWwindow* window) {
    double x = 0, y = 0;
    glfwGetCursorPos(window, &x, &y);
    return glm::dvec2{x, y} * appOf(window).pointerScale;
}

void onMouseButton(GLFWwindow* window, int button, int action, int mods) {
    App& app = appOf(window);
    const bool release = action == GLFW_RELEASE;
    if (!release && ImGui::GetIO().WantCaptureMouse) return;
    InputEvent e;
    e.type = release ? InputEvent::Type::PointerUp : InputEvent::Type::PointerDown;
    const glm::dvec2 at = pointerOf(window);
    e.x = at.x;
    e.y = at.y;
    e.button = button == GLFW_MOUSE_BUTTON_RIGHT    ? PointerButton::Right
               : button == GLFW_MOUSE_BUTTON_MIDDLE ? PointerButton::Middle
                                                    : PointerButton::Left;
    e.shift = (mods & GLFW_MOD_SHIFT) != 0;
    app.windowEvents.push_back(e);
}

bool controlHeld(GLFWwindow* window) {
    return glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
           glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
}

void onCursor(GLFWwindow* window, double, double) {
    InputEvent e;
    e.type = InputEvent::Type::PointerMove;
    e.ctrl = controlHeld(window);
    const glm::dvec2 at = pointerOf(window);
    e.x = at.x;
    e.y = at.y;
    appOf(window).windowEvents.push_back(e);
}

void onScroll(GLFWwindow* window, double, double dy) {
    if (ImGui::GetIO().WantCaptureMouse) return;
    InputEvent e;
    e.type = InputEvent::Type::Scroll;
    e.amount = dy;
    appOf(window).windowEvents.push_back(e);
}

/// A GLFW key as input scripts name it ("c", "space", "f12"); "" for a key
/// that has no name there.
std::string keyName(int key) {
    if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return std::string(1, static_cast<char>('a' + (key - GLFW_KEY_A)));
    if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return std::string(1, static_cast<char>('0' + (key - GLFW_KEY_0)));
    if (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_9)
        return std::string(1, static_cast<char>('0' + (key - GLFW_KEY_KP_0)));
    if (key == GLFW_KEY_SPACE) return "space";
    if (key == GLFW_KEY_F12) return "f12";
    if (key == GLFW_KEY_INSERT) return "insert";
    if (key == GLFW_KEY_DELETE) return "delete";
    if (key == GLFW_KEY_BACKSPACE) return "backspace";
    return "";
}

/// The viewer key of a key press, by the one key table the scripts use
/// (keyOfName): "ctrl+" when Control is held, and "ctrl+shift+" first when
/// Shift is held too (Ctrl+Shift+Z); without Control, Shift does not matter.
std::optional<ViewerKey> keyOf(int key, int mods) {
    const std::string name = keyName(key);
    if (name.empty()) return std::nullopt;
    if ((mods & GLFW_MOD_CONTROL) == 0) return keyOfName(name);
    if ((mods & GLFW_MOD_SHIFT) != 0)
        if (const auto k = keyOfName("ctrl+shift+" + name)) return k;
    return keyOfName("ctrl+" + name);
}

void onKey(GLFWwindow* window, int key, int, int action, int mods) {
    if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
    const auto k = key == GLFW_KEY_ESCAPE ? std::optional<ViewerKey>(ViewerKey::Quit) : keyOf(key, mods);
    if (k) {
        InputEvent e;
        e.type = InputEvent::Type::Key;
        e.key = *k;
        appOf(window).windowEvents.push_back(e);
    }
}

/// The window's close button: with unsaved edits, ask instead (as Esc does).
void onClose(GLFWwindow* window) {
    App& app = appOf(window);
    glfwSetWindowShouldClose(window, GLFW_FALSE);
    if (app.state.confirmingQuit) return;  // already asking
    InputEvent e;
    e.type = InputEvent::Type::Key;
    e.key = ViewerKey::Quit;
    app.windowEvents.push_back(e);
}

std::string nextScreenshotPath(App& app) {
    for (;;) {
        char name[64];
        std::snprintf(name, sizeof name, "swept-view-%03d.png", ++app.screenshotCount);
        if (!stampOf(name).exists) return name;
    }
}

void apply(App& app, const InputEvent& e, std::optional<std::string>& screenshot, bool& quit) {
    const Effects fx = applyEvent(app.state, app.live, e);
    if (fx.geometryChanged) app.rebuild = true;
    if (fx.screenshot) screenshot = fx.screenshot->empty() ? nextScreenshotPath(app) : *fx.screenshot;
    if (fx.frames > 0) app.waitFrames = fx.frames;
    if (fx.quit) quit = true;
    if (!fx.message.empty()) {
        app.status = fx.message;
        if (e.line > 0) {
            std::cerr << "swept view: script line " << e.line << ": " << fx.message << '\n';
            if (fx.message.rfind("cannot", 0) == 0) app.failed = true;
        }
    }
    // Undo, redo and saves change what is shown too.
    if (e.type == InputEvent::Type::Key &&
        (e.key == ViewerKey::Undo || e.key == ViewerKey::Redo || e.key == ViewerKey::Save))
        app.rebuild = true;
}

// --- panels -----------------------------------------------------------------

/// Coloured text that wraps at the panel's edge.
void wrappedColored(const ImVec4& color, const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, color);
    ImGui::TextWrapped("%s", text.c_str());
    ImGui::PopStyleColor();
}

/// The selected point: its coordinates, typed exactly (Enter applies: the
/// number is read as the model reads it and saved as typed), and the grid
/// a Ctrl drag snaps to.
void selectedPointPanel(App& app) {
    if (!ImGui::CollapsingHeader("Selected point", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const SwpModel& m = app.live.session.model();
    const std::optional<PointRef> sel = app.state.selected;
    if (!sel || sel->object >= m.objects.size() || sel->point >= m.objects[sel->object].points.size()) {
        ImGui::TextDisabled("click a control point to select it");
    } else {
        const SwpObject& o = m.objects[sel->object];
        ImGui::TextWrapped("%s, %s P%zu", labelOf(o).c_str(), isTangentItem(o, sel->point) ? "tangent of" : "point",
                           isTangentItem(o, sel->point) ? sel->point - 1 : sel->point);
        const int dims = isPlanarCurve(o.kind) ? 2 : 3;
        int editing = -1;
        for (int k = 0; k < dims; ++k) {
            auto& buffer = app.coordText[static_cast<std::size_t>(k)];
            if (app.editingAxis != k) {
                const std::string text = shortestText(o.points[sel->point][k]);
                std::snprintf(buffer.data(), buffer.size(), "%s", text.c_str());
            }
            const char label[] = {char('x' + k), '\0'};
            ImGui::SetNextItemWidth(200);
            if (ImGui::InputText(label, buffer.data(), buffer.size(), ImGuiInputTextFlags_EnterReturnsTrue)) {
                if (const auto v = readDecimal(buffer.data())) {
                    InputEvent e;
                    e.type = InputEvent::Type::SetCoordinate;
                    e.count = k;
                    e.amount = *v;
                    app.windowEvents.push_back(e);
                } else {
                    app.status = "not a number: '" + std::string(buffer.data()) + "'";
                }
            } else if (ImGui::IsItemActive()) {
                editing = k;
            }
        }
        app.editingAxis = editing;
        for (const auto& [label, key] : {std::pair{"Add points (Insert)", ViewerKey::AddPoint},
                                         std::pair{"Delete (Del)", ViewerKey::DeletePoint}}) {
            if (key == ViewerKey::DeletePoint) ImGui::SameLine();
            if (ImGui::Button(label)) {
                InputEvent e;
                e.type = InputEvent::Type::Key;
                e.key = key;
                app.windowEvents.push_back(e);
            }
        }
    }
    ImGui::SetNextItemWidth(120);
    double step = app.state.snapStep;
    if (ImGui::InputDouble("snap grid (Ctrl + drag)", &step, 0.0, 0.0, "%g") && step > 0.0 && std::isfinite(step))
        app.state.snapStep = step;
}

void modelPanel(App& app) {
    EditSession& s = app.live.session;
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("Model");
    ImGui::TextWrapped("%s%s", s.path().c_str(), s.dirty() ? " (modified)" : "");
    if (ImGui::Button("Save (Ctrl+S)")) {
        const SaveResult r = saveLive(app.live);
        app.status = r.ok ? "saved " + s.path() : "cannot save: " + r.error;
    }
    ImGui::SameLine();
    if (ImGui::Button("Undo") && s.undo()) app.rebuild = true;
    ImGui::SameLine();
    if (ImGui::Button("Redo") && s.redo()) app.rebuild = true;
    ImGui::SameLine();
    ImGui::Text("%zu / %zu", s.undoCount(), s.redoCount());
    if (app.live.deferredText) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.8f, 0.3f, 1));
        ImGui::TextWrapped("The file changed on disk.");
        ImGui::PopStyleColor();
        if (ImGui::Button("Reload (drops the edits)")) {
            (void)applyText(app.live, *app.live.deferredText);
            fitToModel(app.state, app.live.session.model());
            app.rebuild = true;
        }
    }
    if (!app.status.empty()) ImGui::TextWrapped("%s", app.status.c_str());

    const SwpModel& m = s.model();
    if (ImGui::CollapsingHeader("Objects", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (std::size_t i = 0; i < m.objects.size(); ++i) {
            const SwpObject& o = m.objects[i];
            ImGui::PushID(static_cast<int>(i));
            bool visible = app.state.visible[i];
            if (ImGui::Checkbox(labelOf(o).c_str(), &visible)) {
                app.state.visible[i] = visible;
                app.rebuild = true;
            }
            if (o.steps > 0) {
                int steps = static_cast<int>(app.state.stepsOverride[i] > 0 ? app.state.stepsOverride[i] : o.steps);
                ImGui::SameLine(220);
                ImGui::SetNextItemWidth(90);
                if (ImGui::SliderInt("##steps", &steps, 1, 256, "STEPS %d")) {
                    app.state.stepsOverride[i] = static_cast<std::uint32_t>(steps);
                    app.rebuild = true;
                }
            }
            ImGui::PopID();
        }
        for (const SurfaceReport& r : app.draw.surfaces) {
            if (!r.error.empty())
                wrappedColored(ImVec4(1, 0.4f, 0.3f, 1), labelOf(m.objects[r.object]) + ": " + r.error);
            for (const std::string& failure : r.verdict.failures)
                wrappedColored(ImVec4(1, 0.7f, 0.3f, 1), labelOf(m.objects[r.object]) + ": " + failure);
        }
    }
    selectedPointPanel(app);
    if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) {
        DisplayOptions& d = app.state.display;
        bool changed = false;
        changed |= ImGui::Checkbox("surfaces", &d.surfaces);
        ImGui::SameLine();
        changed |= ImGui::Checkbox("wireframe", &d.wireframe);
        ImGui::SameLine();
        changed |= ImGui::Checkbox("normals", &d.normals);
        changed |= ImGui::Checkbox("curves", &d.curves);
        ImGui::SameLine();
        changed |= ImGui::Checkbox("frames", &d.frames);
        ImGui::SameLine();
        changed |= ImGui::Checkbox("controls", &d.controls);
        ImGui::SameLine();
        changed |= ImGui::Checkbox("grid", &d.grid);
        changed |= ImGui::Checkbox("curvature comb", &d.comb);
        ImGui::SameLine();
        changed |= ImGui::Checkbox("tangents", &d.tangents);
        // The projection and the 2D canvas go through their keys' events.
        bool ortho = app.state.camera.orthographic, canvas = app.state.canvas2D;
        for (const auto& [label, value, key] : {std::tuple{"orthographic (5)", &ortho, ViewerKey::Orthographic},
                                                std::tuple{"2D canvas (2)", &canvas, ViewerKey::Canvas2D}}) {
            if (key == ViewerKey::Canvas2D) ImGui::SameLine();
            if (ImGui::Checkbox(label, value)) {
                InputEvent e;
                e.type = InputEvent::Type::Key;
                e.key = key;
                app.windowEvents.push_back(e);
            }
        }
        int mode = app.state.frames ? 1 + static_cast<int>(*app.state.frames) : 0;
        const char* modes[] = {"as in the model", "rmf", "mit", "frenet"};
        if (ImGui::Combo("frames mode", &mode, modes, 4)) {
            app.state.frames = mode == 0 ? std::nullopt : std::optional<FrameMode>(static_cast<FrameMode>(mode - 1));
            changed = true;
        }
        if (changed) app.rebuild = true;
    }
    if (ImGui::CollapsingHeader("de Casteljau", ImGuiTreeNodeFlags_DefaultOpen)) {
        ViewerState& st = app.state;
        if (ImGui::Checkbox("show construction (d)", &st.deCasteljau)) app.rebuild = true;
        const std::size_t pieces = st.selected && st.selected->object < m.objects.size()
                                       ? bezierPieceCount(m.objects[st.selected->object])
                                       : 0;
        if (pieces == 0) {
            ImGui::PushTextWrapPos(0.0f);
            ImGui::TextDisabled("select a control point of a Bezier or B-spline curve");
            ImGui::PopTextWrapPos();
        } else {
            int piece = static_cast<int>(st.piece);
            if (ImGui::SliderInt("piece", &piece, 0, static_cast<int>(pieces) - 1)) {
                st.piece = static_cast<std::size_t>(piece);
                app.rebuild = true;
            }
            float t = static_cast<float>(st.t);
            if (ImGui::SliderFloat("t", &t, 0.0f, 1.0f)) {
                st.t = t;
                app.rebuild = true;
            }
            ImGui::SameLine();
            if (ImGui::Button(st.playing ? "Pause" : "Play")) st.playing = !st.playing;
        }
    }
    if (ImGui::CollapsingHeader("Keys")) {
        ImGui::TextWrapped("%s",
                           "left drag: orbit, or move a control point\n"
                           "right / middle / shift drag: pan   wheel: zoom\n"
                           "c curves+frames  p control points  s surface mode\n"
                           "space reset view  f frame selection  z frame all\n"
                           "1 front view  3 side view  7 top view  5 orthographic\n"
                           "2 the 2D canvas (the xy-plane, orthographic; left drag pans)\n"
                           "g grid  w wireframe  n normals  d de Casteljau  t play\n"
                           "b curvature comb  v tangents\n"
                           "Ctrl+Z undo  Ctrl+Y / Ctrl+Shift+Z redo  Ctrl+S save\n"
                           "Insert add points  Delete / Backspace delete the point\n"
                           "h joint handles: aligned / mirrored / free  k split the piece at t\n"
                           "Ctrl + drag: snap to the grid\n"
                           "o / F12 screenshot  Esc quit (asks when there are unsaved edits)");
    }
    ImGui::End();
}

/// The question Esc or closing the window asks while there are unsaved edits.
void quitQuestion(App& app) {
    constexpr const char* kTitle = "Unsaved edits";
    if (!app.state.confirmingQuit) return;
    if (!ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
    const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextWrapped("%s has unsaved edits.", app.live.session.path().c_str());
    if (!app.status.empty()) ImGui::TextWrapped("%s", app.status.c_str());
    std::optional<QuitAnswer> answer;
    if (ImGui::Button("Save and quit")) answer = QuitAnswer::Save;
    ImGui::SameLine();
    if (ImGui::Button("Discard and quit")) answer = QuitAnswer::Discard;
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGuiKey_Escape)) answer = QuitAnswer::Cancel;
    if (answer) {
        InputEvent e;
        e.type = InputEvent::Type::Answer;
        e.answer = *answer;
        app.windowEvents.push_back(e);
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

/// The labels of the de Casteljau mode, over the picture.
void drawLabels(const App& app) {
    const std::vector<CanvasLabel> labels = canvasLabels(app.live.session.model(), app.state);
    if (labels.empty()) return;
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const Viewport& v = app.state.viewport;
    for (const CanvasLabel& label : labels) {
        const ScreenPoint at = projectToScreen(app.state.camera, label.at, v.width, v.height);
        if (!(at.depth > 0.0)) continue;  // behind the eye
        const ImVec2 pos(float(at.pixel.x / app.pointerScale.x) + 7.0f, float(at.pixel.y / app.pointerScale.y) - 18.0f);
        draw->AddText(ImVec2(pos.x + 1, pos.y + 1), IM_COL32(0, 0, 0, 200), label.text.c_str());
        draw->AddText(pos, IM_COL32(255, 240, 200, 255), label.text.c_str());
    }
}

void problemsPanel(const App& app) {
    if (app.live.errors.empty()) return;
    ImGui::SetNextWindowPos(ImVec2(350, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(600, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("Problems");
    wrappedColored(ImVec4(1, 0.8f, 0.3f, 1), "The file does not parse; showing the last good model.");
    for (const Diagnostic& d : app.live.errors) wrappedColored(ImVec4(1, 0.45f, 0.4f, 1), formatDiagnostic(d));
    ImGui::End();
}

bool takeScreenshot(App& app, Renderer& renderer, int width, int height, const std::string& path) {
    std::string error;
    bool ok = false;
    try {
        const Image image = renderImage(renderer, app.draw.list, app.state.camera, width, height);
        ok = writePng(path, image, error);
    } catch (const RenderError& e) {
        error = e.what();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    app.status = ok ? "wrote " + path : "cannot write " + path + ": " + error;
    std::cerr << "swept view: " << app.status << '\n';
    return ok;
}

struct GlfwSession {
    bool ok = glfwInit() == GLFW_TRUE;
    ~GlfwSession() {
        if (ok) glfwTerminate();
    }
};

}  // namespace

int runView(const ViewArgs& args, std::ostream& out, std::ostream& err) {
    (void)out;
    const auto size = parseImageSize(args.size);
    if (!size) {
        err << "swept view: --size: expected WIDTHxHEIGHT such as 1280x800, found '" << args.size << "'\n";
        return kBadUsage;
    }
    auto app = std::make_unique<App>();
    if (!args.script.empty()) {
        const auto text = readFile(args.script);
        if (!text) {
            err << "swept view: cannot read the script '" << args.script << "'\n";
            return kBadInput;
        }
        InputScript script = parseInputScript(*text, args.script);
        for (const Diagnostic& d : script.errors) err << formatDiagnostic(d) << '\n';
        if (!script.errors.empty()) return kBadInput;
        app->script.assign(script.events.begin(), script.events.end());
        app->scripted = true;
    }
    std::string error;
    auto live = openLiveModel(args.model, error);
    if (!live) {
        err << "swept view: " << error << '\n';
        return kBadInput;
    }
    app->live = std::move(*live);
    for (const Diagnostic& d : app->live.warnings) err << formatDiagnostic(d) << '\n';
    for (const Diagnostic& d : app->live.errors) err << formatDiagnostic(d) << '\n';

    glfwSetErrorCallback(
        [](int code, const char* text) { std::cerr << "swept view: GLFW " << code << ": " << text << '\n'; });
    GlfwSession glfw;
    if (!glfw.ok) {
        err << "swept view: cannot open a window (is there a display? try xvfb-run)\n";
        return kBadInput;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    GLFWwindow* window =
        glfwCreateWindow(size->first, size->second, windowTitle(args.model, false).c_str(), nullptr, nullptr);
    if (!window) {
        err << "swept view: cannot create a window with an OpenGL 3.3 core context\n";
        return kBadInput;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(app->scripted ? 0 : 1);
    glfwSetWindowUserPointer(window, app.get());
    // Ours first: the ImGui backend chains to them.
    glfwSetMouseButtonCallback(window, onMouseButton);
    glfwSetCursorPosCallback(window, onCursor);
    glfwSetScrollCallback(window, onScroll);
    glfwSetKeyCallback(window, onKey);
    glfwSetWindowCloseCallback(window, onClose);

    int status = kOk;
    {
        std::unique_ptr<Renderer> renderer;
        try {
            renderer = std::make_unique<Renderer>();
        } catch (const RenderError& e) {
            err << "swept view: " << e.what() << '\n';
            glfwDestroyWindow(window);
            return kBadInput;
        }
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 330 core");

        int fbw = 0, fbh = 0;
        glfwGetFramebufferSize(window, &fbw, &fbh);
        app->state = initialState(app->live.session.model(), {double(fbw), double(fbh)});
        double lastTime = glfwGetTime();
        bool quit = false;
        bool shownDirty = false;
        // At rest the loop sleeps in glfwWaitEventsTimeout and draws
        // nothing: a frame is drawn for input (and a few after it, for the
        // panels to settle), a reload, an animation, a text field's caret,
        // or a script. It wakes four times a second to look at the file.
        constexpr double kIdleWait = 0.25;
        constexpr int kSettleFrames = 3;
        int framesToDraw = kSettleFrames;
        while (!quit && !glfwWindowShouldClose(window)) {
            const bool busy = app->scripted || framesToDraw > 0 || (app->state.playing && app->state.deCasteljau) ||
                              app->rebuild || ImGui::GetIO().WantTextInput;
            if (busy) {
                glfwPollEvents();
            } else {
                const double before = glfwGetTime();
                glfwWaitEventsTimeout(kIdleWait);
                if (glfwGetTime() - before < 0.9 * kIdleWait) framesToDraw = kSettleFrames;  // woken by an event
            }
            if (!app->windowEvents.empty()) framesToDraw = kSettleFrames;
            const double now = glfwGetTime();
            // Window size: the viewport, and pointer coordinates in framebuffer pixels.
            int ww = 0, wh = 0;
            glfwGetFramebufferSize(window, &fbw, &fbh);
            glfwGetWindowSize(window, &ww, &wh);
            if (fbw <= 0 || fbh <= 0) {  // minimised: nothing to draw until it is shown again
                glfwWaitEventsTimeout(kIdleWait);
                framesToDraw = kSettleFrames;
                continue;
            }
            app->pointerScale = {ww > 0 ? double(fbw) / ww : 1.0, wh > 0 ? double(fbh) / wh : 1.0};
            app->state.viewport = {double(fbw), double(fbh)};

            // Live reload.
            const ReloadStatus reload = pollReload(app->live, now);
            if (reload != ReloadStatus::None) framesToDraw = kSettleFrames;
            switch (reload) {
                case ReloadStatus::Reloaded:
                    fitToModel(app->state, app->live.session.model());
                    app->status = "reloaded " + app->live.session.path();
                    app->rebuild = true;
                    break;
                case ReloadStatus::Failed:
                    for (const Diagnostic& d : app->live.errors) err << formatDiagnostic(d) << '\n';
                    break;
                case ReloadStatus::Deferred:
                    app->status = "the file changed on disk; unsaved edits kept";
                    break;
                case ReloadStatus::None:
                    break;
            }

            // Input: the window's events, then one scripted event per frame.
            std::optional<std::string> screenshot;
            // A scripted run takes no input from the window: a stray pointer
            // event would move a point being dragged.
            while (!app->windowEvents.empty()) {
                const InputEvent e = app->windowEvents.front();
                app->windowEvents.pop_front();
                if (!app->scripted) apply(*app, e, screenshot, quit);
            }
            if (app->scripted && !quit) {
                if (app->waitFrames > 0) {
                    --app->waitFrames;
                } else if (app->script.empty()) {
                    quit = true;  // the script's end
                } else {
                    const InputEvent e = app->script.front();
                    app->script.pop_front();
                    apply(*app, e, screenshot, quit);
                }
            }
            const bool playing = app->state.playing && app->state.deCasteljau;
            advanceTime(app->state, now - lastTime);
            lastTime = now;
            if (playing) app->rebuild = true;
            const bool draw = app->scripted || framesToDraw > 0 || app->rebuild || ImGui::GetIO().WantTextInput ||
                              screenshot.has_value();
            if (!draw) continue;  // nothing changed: the last frame stays on the screen
            if (framesToDraw > 0) --framesToDraw;

            if (app->rebuild) {
                app->draw = viewerSceneDraw(displayModel(app->live.session.model(), app->state), app->state);
                renderer->upload(app->draw.list);
                app->rebuild = false;
            }

            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            modelPanel(*app);
            problemsPanel(*app);
            quitQuestion(*app);
            drawLabels(*app);
            ImGui::Render();

            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            renderer->draw(viewOf(app->state.camera, fbw, fbh));
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            if (screenshot && !takeScreenshot(*app, *renderer, fbw, fbh, *screenshot) && app->scripted)
                app->failed = true;
            glfwSwapBuffers(window);
            if (app->live.session.dirty() != shownDirty) {
                shownDirty = !shownDirty;
                glfwSetWindowTitle(window, windowTitle(app->live.session.path(), shownDirty).c_str());
            }
        }
        if (app->failed) status = kBadInput;
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    glfwDestroyWindow(window);
    return status;
}

}  // namespace swept::cli
