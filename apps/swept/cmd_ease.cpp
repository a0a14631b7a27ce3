// swept ease: CSS cubic-bezier() timing functions.
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "options.h"
#include "subcommand.h"
#include "suggest.h"
#include "swept/curve/easing.h"
#include "swept/io/printable.h"
#include "swept/math/number_text.h"

namespace swept::cli {

namespace {

struct EaseArgs {
    std::vector<std::string> values;  ///< a preset name or X1 Y1 X2 Y2, then the x to evaluate
    std::string samplesText = "11";
};

/// What readNumber takes, for the messages.
constexpr const char* kRule = "(decimal, and 0 or a magnitude from 1e-30 to 1e30)";

/// The presets of presetEasing, for the messages.
constexpr const char* kPresets = "ease, ease-in, ease-out, ease-in-out, linear";

std::vector<std::string> presetNames() { return {"ease", "ease-in", "ease-out", "ease-in-out", "linear"}; }

int runEase(const EaseArgs& args, std::ostream& out, std::ostream& err) {
    std::optional<CubicBezierEasing> easing = presetEasing(args.values.front());
    std::size_t first = 1;
    auto number = [&](const std::string& text, double& v) {
        const std::optional<double> read = readNumber(text);
        if (read) v = *read;
        return read.has_value();
    };
    if (!easing) {
        double c[4];
        if (!readNumber(args.values.front())) {
            err << "swept ease: '" << printableText(args.values.front()) << "' is neither a number " << kRule
                << " nor a preset (" << kPresets << ")";
            const std::vector<std::string> close = closeMatches(args.values.front(), presetNames());
            if (!close.empty()) err << "; did you mean " << quotedAlternatives(close) << "?";
            err << '\n';
            return kBadUsage;
        }
        if (args.values.size() < 4) {
            err << "swept ease: expected 4 numbers X1 Y1 X2 Y2 (or a preset: " << kPresets << "), got "
                << args.values.size() << '\n';
            return kBadUsage;
        }
        for (int k = 0; k < 4; ++k)
            if (!number(args.values[static_cast<std::size_t>(k)], c[k])) {
                err << "swept ease: '" << args.values[static_cast<std::size_t>(k)] << "' is not a number " << kRule
                    << '\n';
                return kBadUsage;
            }
        easing = makeCubicBezierEasing(c[0], c[1], c[2], c[3]);
        if (!easing) {
            err << "swept ease: x1 and x2 must lie in [0, 1] (CSS cubic-bezier), found " << args.values[0] << " and "
                << args.values[2] << '\n';
            return kBadUsage;
        }
        first = 4;
    }
    std::vector<double> xs;
    for (std::size_t k = first; k < args.values.size(); ++k) {
        double x = 0.0;
        if (!number(args.values[k], x)) {
            err << "swept ease: x value '" << args.values[k] << "' is not a number " << kRule << '\n';
            return kBadUsage;
        }
        xs.push_back(x);
    }
    const std::optional<long long> samples = readWhole(args.samplesText, 2, 100000000);
    if (!samples) {
        err << "swept ease: --samples: expected a whole number from 2 to 100000000, found '" << args.samplesText
            << "'\n";
        return kBadUsage;
    }
    // Written a block at a time as the rows are computed, so that memory
    // stays the same for any count: --samples 100000000 (the most) held as
    // one text, with its x values, took 5.8 GB.
    constexpr std::size_t kBlock = std::size_t(1) << 16;
    std::string text = "x,y\n";
    const auto row = [&](double x) {
        text += shortestText(x) + ',' + shortestText(easing->y(x)) + '\n';
        if (text.size() < kBlock) return;
        out << text;
        text.clear();
    };
    if (xs.empty())
        for (long long i = 0; i < *samples && out; ++i) row(static_cast<double>(i) / static_cast<double>(*samples - 1));
    for (std::size_t k = 0; k < xs.size() && out; ++k) row(xs[k]);
    out << text;
    return out ? kOk : kBadInput;
}

}  // namespace

RunCommand setUpEase(CLI::App& cmd) {
    auto args = std::make_shared<EaseArgs>();
    cmd.add_option("VALUES", args->values,
                   "X1 Y1 X2 Y2 (x1, x2 in [0, 1]) or a preset (ease, ease-in, ease-out, ease-in-out, linear), "
                   "then the x to evaluate")
        ->required();
    cmd.add_option("--samples", args->samplesText, "without x values: this many x evenly spaced in [0, 1] (2 to 1e8)")
        ->default_str("11");
    return [args](std::ostream& out, std::ostream& err) { return runEase(*args, out, err); };
}

}  // namespace swept::cli
