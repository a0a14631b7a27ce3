// Options that several subcommands share: the model input and its
// conventions (MODEL, --compat, --frames, --max-memory, --tolerance), and
// the values given as text (sizes, view angles). -q, -v and --color, which
// every subcommand takes, are console.h's.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "console.h"
#include "subcommand.h"

namespace swept::cli {

/// Options every model-reading command shares.
struct ModelArgs {
    std::string model;                ///< path, or "-" for standard input
    std::vector<std::string> models;  ///< with kSeveralModels: every MODEL given; `model` is then each in turn
    std::string compat;               ///< "" or "mit6837"
    std::string frames;               ///< "" or rmf / mit / frenet
    std::string maxMemoryText;        ///< --max-memory as given; "" for the default
    std::uint64_t maxMemory = std::uint64_t(2) << 30;
    std::string toleranceText;        ///< --tolerance as given; "" for none
    std::optional<double> tolerance;  ///< --tolerance: sample every curve within this distance
    bool quiet = false;               ///< -q (console().quiet, set before the command runs)
};

/// The model options a command reads: each is listed in its --help only
/// when the command does something with it.
enum ModelOption : unsigned {
    kCompat = 1,     ///< --compat: the convention of surfaces and frames
    kFrames = 2,     ///< --frames: the frames of sweeps and samples
    kMaxMemory = 4,  ///< --max-memory: the command budgets what it computes
    kTolerance = 8,  ///< --tolerance: sampling by distance, with STEPS a minimum
    kAllModelOptions = kCompat | kFrames | kMaxMemory | kTolerance,
    kSeveralModels = 16,  ///< MODEL... (check, info): one or more models, read one after another
};

/// Adds MODEL (MODEL... with kSeveralModels) and those of --compat, --frames, --max-memory and --tolerance
/// that `which` names to `cmd`.
void addModelOptions(CLI::App& cmd, ModelArgs& m, unsigned which = kAllModelOptions);

/// False, with a message on `err`, when m.models names standard input twice.
bool checkModels(const ModelArgs& m, std::ostream& err);

/// Sets m.maxMemory from m.maxMemoryText, read by CLI11's size reader
/// (CLI::AsSizeValue, powers of 1024): "2G", "512M", "64k", "1000000",
/// "2 GiB". False, with a message on `err`, when it is no size.
bool applyMaxMemory(ModelArgs& m, std::ostream& err);

/// Sets m.tolerance from m.toleranceText, read by readNumber and > 0.
/// False, with a message on `err`, when it is no such number.
bool applyTolerance(ModelArgs& m, std::ostream& err);

/// A number given on the command line, read by the one rule of the model's
/// numbers (docs/swp-format.md, "Numbers swept accepts"): decimal digits
/// (no hexadecimal, "inf" or "nan"), and 0 or a magnitude from 1e-30 to
/// 1e30; nullopt for anything else.
std::optional<double> readNumber(const std::string& text);

/// A whole number in decimal digits within [lo, hi] (no sign, exponent or
/// hexadecimal); nullopt for anything else.
std::optional<long long> readWhole(const std::string& text, long long lo, long long hi);

/// A model-reading command's options (an Args with a ModelArgs `model`),
/// with the model options added to `cmd`.
template <class Args>
std::shared_ptr<Args> withModelOptions(CLI::App& cmd, unsigned which = kAllModelOptions) {
    auto args = std::make_shared<Args>();
    addModelOptions(cmd, args->model, which);
    return args;
}

/// The run function of a model-reading command: takes -q and -v, resolves
/// --max-memory and --tolerance (a usage error, with a message, when they
/// are no size or distance), then calls `run`.
template <class Args>
RunCommand modelCommand(std::shared_ptr<Args> args, int (*run)(const Args&, std::ostream&, std::ostream&)) {
    return [args, run](std::ostream& out, std::ostream& err) {
        args->model.quiet = console().quiet;
        if (!checkModels(args->model, err) || !applyMaxMemory(args->model, err) || !applyTolerance(args->model, err))
            return int(kBadUsage);
        return run(*args, out, err);
    };
}

/// "1280x960" (each side 1..16384, read by readWhole); nullopt if malformed.
std::optional<std::pair<int, int>> parseImageSize(const std::string& text);
/// "30,20" (azimuth, elevation in degrees, read by readNumber; elevation in
/// [-89.9, 89.9]); nullopt if malformed.
std::optional<std::pair<double, double>> parseViewAngles(const std::string& text);

/// The view `swept render` and `swept demo` use when none is given.
inline constexpr double kDefaultAzimuthDeg = 30.0;
inline constexpr double kDefaultElevationDeg = 20.0;

}  // namespace swept::cli
