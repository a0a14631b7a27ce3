#include "options.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <ostream>

#include <CLI/CLI.hpp>

#include "swept/math/number_range.h"
#include "swept/math/number_text.h"

namespace swept::cli {

void addModelOptions(CLI::App& cmd, ModelArgs& m, unsigned which) {
    if (which & kSeveralModels)
        cmd.add_option("MODEL", m.models, "SWP model files, one or more (- reads standard input)")->required();
    else
        cmd.add_option("MODEL", m.model, "SWP model file, or - to read standard input")->required();
    if (which & kCompat)
        cmd.add_option("--compat", m.compat,
                       "follow another program's conventions: mit6837 reproduces the MIT 6.837 reference "
                       "solution vertex for vertex (and lists the model's uses of swept's extensions)")
            ->check(CLI::IsMember({"mit6837"}));
    if (which & kFrames)
        cmd.add_option("--frames", m.frames,
                       "frames for every sweep, overriding frames= in the model: rmf (rotation-minimizing, "
                       "the default), mit (the course's), frenet")
            ->check(CLI::IsMember({"rmf", "mit", "frenet"}));
    // Read as text and converted after parsing (applyMaxMemory), so that a
    // bad size gets this program's message rather than CLI11's.
    if (which & kMaxMemory)
        cmd.add_option("--max-memory", m.maxMemoryText,
                       "refuse a run whose peak memory, estimated before any work, would exceed this (e.g. 512M, "
                       "4G)")
            ->default_str("2G");
    // Read as text and converted after parsing (applyTolerance): one number
    // reader for the model and the command line.
    if (which & kTolerance)
        cmd.add_option("--tolerance", m.toleranceText,
                       "sample every curve so that its polyline stays within this distance (model units), and "
                       "mesh revolutions and patches within it, overriding tolerance= in the model; STEPS remains "
                       "a minimum");
}

namespace {

/// A byte count read by CLI::AsSizeValue; nullopt if it is none. The
/// number must be written in decimal digits, as before CLI11 read it: no
/// sign (its reader would wrap "-1" around) and no leading zeros taken for
/// octal ("010" is ten bytes).
std::optional<std::uint64_t> byteSize(std::string text) {
    if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0]))) return std::nullopt;
    const std::size_t nonZero = text.find_first_not_of('0');
    if (nonZero != std::string::npos && nonZero > 0 && std::isdigit(static_cast<unsigned char>(text[nonZero])))
        text.erase(0, nonZero);
    try {
        if (!CLI::AsSizeValue(false)(text).empty()) return std::nullopt;
    } catch (const CLI::ValidationError&) {
        return std::nullopt;
    }
    // The size reader leaves the bytes in `text`, in decimal.
    std::uint64_t bytes = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), bytes);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size()) return std::nullopt;
    return bytes;
}

}  // namespace

bool checkModels(const ModelArgs& m, std::ostream& err) {
    if (std::count(m.models.begin(), m.models.end(), "-") <= 1) return true;
    err << "swept: MODEL: standard input (-) can be read only once\n";
    return false;
}

bool applyMaxMemory(ModelArgs& m, std::ostream& err) {
    if (m.maxMemoryText.empty()) return true;
    const std::optional<std::uint64_t> bytes = byteSize(m.maxMemoryText);
    if (!bytes) {
        err << "swept: --max-memory: expected a size such as 512M or 4G, found '" << m.maxMemoryText << "'\n";
        return false;
    }
    m.maxMemory = *bytes;
    return true;
}

bool applyTolerance(ModelArgs& m, std::ostream& err) {
    if (m.toleranceText.empty()) return true;
    const std::optional<double> t = readNumber(m.toleranceText);
    if (!t) {
        err << "swept: --tolerance: expected a decimal number (a distance in model units, from 1e-30 to 1e30), "
               "found '"
            << m.toleranceText << "'\n";
        return false;
    }
    if (!(*t > 0.0)) {
        err << "swept: --tolerance: must be greater than 0 (a distance in model units, from 1e-30 to 1e30), "
               "found '"
            << m.toleranceText << "'\n";
        return false;
    }
    m.tolerance = *t;
    return true;
}

std::optional<double> readNumber(const std::string& text) {
    const std::optional<double> v = readDecimal(text);
    if (!v || !isAcceptedNumber(*v)) return std::nullopt;
    return v;
}

std::optional<long long> readWhole(const std::string& text, long long lo, long long hi) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    long long v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || v < lo || v > hi) return std::nullopt;
    return v;
}

std::optional<std::pair<int, int>> parseImageSize(const std::string& text) {
    const std::size_t x = text.find('x');
    if (x == std::string::npos) return std::nullopt;
    const std::optional<long long> w = readWhole(text.substr(0, x), 1, 16384);
    const std::optional<long long> h = readWhole(text.substr(x + 1), 1, 16384);
    if (!w || !h) return std::nullopt;
    return std::pair<int, int>{static_cast<int>(*w), static_cast<int>(*h)};
}

std::optional<std::pair<double, double>> parseViewAngles(const std::string& text) {
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos) return std::nullopt;
    const std::optional<double> az = readNumber(text.substr(0, comma));
    const std::optional<double> el = readNumber(text.substr(comma + 1));
    if (!az || !el || *el < -89.9 || *el > 89.9) return std::nullopt;
    return std::pair<double, double>{*az, *el};
}

}  // namespace swept::cli
