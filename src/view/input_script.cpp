#include "swept/view/input_script.h"

#include <array>
#include <charconv>
#include <cmath>
#include <utility>

namespace swept {

namespace {

struct KeyName {
    std::string_view name;
    ViewerKey key;
};

constexpr std::array<KeyName, 30> kKeyNames = {{
    {"c", ViewerKey::Curves},
    {"p", ViewerKey::Controls},
    {"s", ViewerKey::SurfaceMode},
    {"space", ViewerKey::ResetView},
    {"f", ViewerKey::FrameSelection},
    {"z", ViewerKey::FrameAll},
    {"g", ViewerKey::Grid},
    {"w", ViewerKey::Wireframe},
    {"n", ViewerKey::Normals},
    {"d", ViewerKey::DeCasteljau},
    {"t", ViewerKey::Play},
    {"o", ViewerKey::Screenshot},
    {"f12", ViewerKey::Screenshot},
    {"ctrl+z", ViewerKey::Undo},
    {"ctrl+y", ViewerKey::Redo},
    {"ctrl+shift+z", ViewerKey::Redo},
    {"ctrl+s", ViewerKey::Save},
    {"esc", ViewerKey::Quit},
    {"insert", ViewerKey::AddPoint},
    {"delete", ViewerKey::DeletePoint},
    {"backspace", ViewerKey::DeletePoint},
    {"h", ViewerKey::HandleType},
    {"k", ViewerKey::Split},
    {"1", ViewerKey::ViewFront},
    {"3", ViewerKey::ViewSide},
    {"7", ViewerKey::ViewTop},
    {"5", ViewerKey::Orthographic},
    {"2", ViewerKey::Canvas2D},
    {"b", ViewerKey::Comb},
    {"v", ViewerKey::Tangents},
}};

/// The words of a line, with their 1-based columns; stops at '#'.
struct Word {
    std::string_view text;
    int column = 1;
};

std::vector<Word> wordsOf(std::string_view line) {
    std::vector<Word> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        if (i >= line.size() || line[i] == '#') break;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != '#') ++i;
        words.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
    return words;
}

std::optional<double> numberOf(std::string_view text) {
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    double v = 0.0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

/// Reads one script line into events, or returns an error message and the
/// column it points at.
class LineParser {
public:
    LineParser(std::vector<Word> words, int line) : words_(std::move(words)), line_(line) {}

    std::optional<std::pair<int, std::string>> parse(std::vector<InputEvent>& out) {
        const std::string_view command = words_[0].text;
        InputEvent e;
        e.line = line_;
        if (command == "orbit" || command == "pan") {
            if (!arity(2, 2)) return error_;
            e.type = command == "orbit" ? InputEvent::Type::Orbit : InputEvent::Type::Pan;
            if (!number(1, e.x) || !number(2, e.y)) return error_;
        } else if (command == "zoom") {
            if (!arity(1, 1) || !number(1, e.amount)) return error_;
            if (!(e.amount > 0.0)) return fail(1, "zoom factor must be positive");
            e.type = InputEvent::Type::Zoom;
        } else if (command == "key") {
            if (!arity(1, 1)) return error_;
            const auto key = keyOfName(words_[1].text);
            if (!key)
                return fail(1, "unknown key '" + std::string(words_[1].text) + "'; expected one of " + keyNames());
            e.type = InputEvent::Type::Key;
            e.key = *key;
        } else if (command == "pick") {
            if (!arity(2, 2) || !number(1, e.x) || !number(2, e.y)) return error_;
            e.type = InputEvent::Type::Pick;
        } else if (command == "drag") {
            // The last word may be `ctrl`: Control held throughout.
            if (words_.size() >= 6 && words_.back().text == "ctrl") {
                e.ctrl = true;
                words_.pop_back();
            }
            if (!arity(4, 5)) return error_;
            double x0 = 0, y0 = 0, x1 = 0, y1 = 0, steps = kDefaultDragSteps;
            if (!number(1, x0) || !number(2, y0) || !number(3, x1) || !number(4, y1)) return error_;
            if (words_.size() == 6 && !whole(5, steps)) return error_;
            e.type = InputEvent::Type::PointerDown;
            e.x = x0;
            e.y = y0;
            out.push_back(e);
            const int n = static_cast<int>(steps);
            for (int k = 1; k <= n; ++k) {
                const double s = static_cast<double>(k) / n;
                InputEvent move = e;
                move.type = InputEvent::Type::PointerMove;
                move.x = x0 + s * (x1 - x0);
                move.y = y0 + s * (y1 - y0);
                out.push_back(move);
            }
            e.type = InputEvent::Type::PointerUp;
            e.x = x1;
            e.y = y1;
        } else if (command == "undo" || command == "redo" || command == "save") {
            if (!arity(0, 0)) return error_;
            e.type = InputEvent::Type::Key;
            e.key = command == "undo" ? ViewerKey::Undo : command == "redo" ? ViewerKey::Redo : ViewerKey::Save;
        } else if (command == "screenshot") {
            if (!arity(1, 1)) return error_;
            e.type = InputEvent::Type::Screenshot;
            e.path = std::string(words_[1].text);
        } else if (command == "frames") {
            double n = 1;
            if (!arity(1, 1) || !whole(1, n)) return error_;
            e.type = InputEvent::Type::Frames;
            e.count = static_cast<int>(n);
        } else if (command == "quit") {
            if (!arity(0, 0)) return error_;
            e.type = InputEvent::Type::Quit;
        } else if (command == "answer") {
            if (!arity(1, 1)) return error_;
            const std::string_view a = words_[1].text;
            if (a != "save" && a != "discard" && a != "cancel")
                return fail(1, "unknown answer '" + std::string(a) + "'; expected save, discard or cancel");
            e.type = InputEvent::Type::Answer;
            e.answer = a == "save" ? QuitAnswer::Save : a == "discard" ? QuitAnswer::Discard : QuitAnswer::Cancel;
        } else if (command == "set") {
            if (!arity(2, 2)) return error_;
            const std::string_view axis = words_[1].text;
            if (axis != "x" && axis != "y" && axis != "z")
                return fail(1, "unknown coordinate '" + std::string(axis) + "'; expected x, y or z");
            e.type = InputEvent::Type::SetCoordinate;
            e.count = axis[0] - 'x';
            if (!number(2, e.amount)) return error_;
        } else {
            return fail(0, "unknown command '" + std::string(command) +
                               "'; expected orbit, pan, zoom, key, pick, drag, undo, redo, save, screenshot, "
                               "frames, answer, set or quit");
        }
        out.push_back(e);
        return std::nullopt;
    }

private:
    std::optional<std::pair<int, std::string>> fail(std::size_t word, std::string message) {
        error_ = std::make_pair(words_[std::min(word, words_.size() - 1)].column, std::move(message));
        return error_;
    }

    bool arity(std::size_t lo, std::size_t hi) {
        const std::size_t n = words_.size() - 1;
        if (n >= lo && n <= hi) return true;
        const std::string want = lo == hi ? std::to_string(lo) : std::to_string(lo) + " or " + std::to_string(hi);
        fail(n > hi ? hi + 1 : 0, "'" + std::string(words_[0].text) + "' takes " + want +
                                      (hi == 1 && lo == 1 ? " argument" : " arguments") + ", found " +
                                      std::to_string(n));
        return false;
    }

    bool number(std::size_t i, double& out) {
        const auto v = numberOf(words_[i].text);
        if (!v) {
            fail(i, "expected a number, found '" + std::string(words_[i].text) + "'");
            return false;
        }
        out = *v;
        return true;
    }

    /// A whole number in [1, 100000].
    bool whole(std::size_t i, double& out) {
        constexpr double kMax = 100000;
        const auto v = numberOf(words_[i].text);
        if (!v || *v != std::floor(*v) || *v < 1 || *v > kMax) {
            fail(i, "expected a whole number from 1 to 100000, found '" + std::string(words_[i].text) + "'");
            return false;
        }
        out = *v;
        return true;
    }

    std::vector<Word> words_;
    int line_;
    std::optional<std::pair<int, std::string>> error_;
};

}  // namespace

std::optional<ViewerKey> keyOfName(std::string_view name) noexcept {
    for (const KeyName& k : kKeyNames)
        if (k.name == name) return k.key;
    return std::nullopt;
}

std::string keyNames() {
    std::string s;
    for (const KeyName& k : kKeyNames) {
        if (!s.empty()) s += ", ";
        s += k.name;
    }
    return s;
}

InputScript parseInputScript(std::string_view text, std::string_view fileName) {
    InputScript script;
    int line = 0;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        ++line;
        std::vector<Word> words = wordsOf(text.substr(pos, end - pos));
        if (!words.empty()) {
            LineParser parser(std::move(words), line);
            if (auto err = parser.parse(script.events))
                script.errors.push_back(
                    {Diagnostic::Severity::Error, std::string(fileName), {line, err->first}, std::move(err->second)});
        }
        if (end == text.size()) break;
        pos = end + 1;
    }
    if (!script.errors.empty()) script.events.clear();
    return script;
}

}  // namespace swept
