#include "console.h"

#include <cstdio>
#include <ostream>

#include <CLI/CLI.hpp>

namespace swept::cli {

Console& console() {
    static Console c;
    return c;
}

void addConsoleOptions(CLI::App& cmd, bool quiet) {
    Console& c = console();
    if (quiet) cmd.add_flag("-q,--quiet", c.quiet, "print only errors");
    cmd.add_flag("-v,--verbose", c.verbose, "also print timings, sizes and what was written (on standard error)");
    cmd.add_option("--color", c.colorText,
                   "colour 'error:' and 'warning:' on standard error: auto (on a terminal, unless NO_COLOR is set), "
                   "always, never")
        ->check(CLI::IsMember({"auto", "always", "never"}))
        ->default_str("auto");
}

bool parseColorWhen(const std::string& text, ColorWhen& when) {
    if (text == "auto")
        when = ColorWhen::Auto;
    else if (text == "always")
        when = ColorWhen::Always;
    else if (text == "never")
        when = ColorWhen::Never;
    else
        return false;
    return true;
}

bool wantColor(ColorWhen when, bool isTerminal, const char* noColor) {
    if (when != ColorWhen::Auto) return when == ColorWhen::Always;
    return isTerminal && !(noColor && *noColor);
}

std::string ColorLines::colored(const std::string& line) {
    struct Word {
        const char* text;
        const char* sgr;
    };
    static const Word kWords[] = {{"error:", "\x1b[1;31m"}, {"warning:", "\x1b[1;35m"}, {"note:", "\x1b[1;36m"}};
    std::size_t best = std::string::npos;
    const Word* found = nullptr;
    for (const Word& w : kWords) {
        const std::string word = w.text;
        std::size_t at = 0;
        if (line.compare(0, word.size(), word) != 0) {
            at = line.find(": " + word);
            if (at == std::string::npos) continue;
            at += 2;
        }
        if (at < best) best = at, found = &w;
    }
    if (!found) return line;
    const std::size_t n = std::string(found->text).size();
    return line.substr(0, best) + found->sgr + line.substr(best, n) + "\x1b[0m" + line.substr(best + n);
}

ColorLines::int_type ColorLines::overflow(int_type c) {
    if (traits_type::eq_int_type(c, traits_type::eof())) return sync() == 0 ? traits_type::not_eof(c) : c;
    line_ += traits_type::to_char_type(c);
    if (line_.back() == '\n' && sync() != 0) return traits_type::eof();
    return c;
}

int ColorLines::sync() {
    if (line_.empty()) return target_->pubsync();
    const std::string text = colored(line_);
    line_.clear();
    const std::streamsize n = static_cast<std::streamsize>(text.size());
    if (target_->sputn(text.data(), n) != n) return -1;
    return target_->pubsync();
}

std::string secondsText(double seconds) {
    char buf[32];
    if (seconds < 1.0)
        std::snprintf(buf, sizeof buf, "%.3g ms", seconds * 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.3g s", seconds);
    return buf;
}

std::string elapsedText() {
    return secondsText(std::chrono::duration<double>(std::chrono::steady_clock::now() - console().start).count());
}

std::string unitText(double value, double step, double carry, std::initializer_list<const char*> units,
                     const char* format) {
    const char* const* unit = units.begin();
    double v = value / step;
    while (v >= carry && unit + 1 < units.end()) v /= step, ++unit;
    char buf[48];
    std::snprintf(buf, sizeof buf, format, v, *unit);
    return buf;
}

std::string bytesText(std::uint64_t bytes) {
    if (bytes < 1024) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
    return unitText(static_cast<double>(bytes), 1024.0, 1024.0, {"KiB", "MiB", "GiB", "TiB"}, "%.1f %s");
}

void verboseNote(std::ostream& err, const std::string& text) {
    if (console().verbose) err << "swept " << console().command << ": " << text << '\n';
}

}  // namespace swept::cli
