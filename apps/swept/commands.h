// The subcommands of the swept program, separated from argument parsing.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "swept/scene/build.h"

namespace swept::cli {

/// Exit statuses of the program.
enum Exit : int { kOk = 0, kBadInput = 1, kBadUsage = 2 };

/// Options every model-reading command shares.
struct ModelArgs {
    std::string model;   ///< path, or "-" for standard input
    std::string compat;  ///< "" or "mit6837"
    std::string frames;  ///< "" or rmf / mit / frenet
    std::uint64_t maxMemory = std::uint64_t(2) << 30;
    std::optional<double> tolerance;  ///< --tolerance: sample every curve within this distance
    bool quiet = false;
};

struct BuildArgs {
    ModelArgs model;
    std::string output;  ///< FILE.obj, or DIR/ for one file per surface
    std::string prefix;  ///< course style: PREFIX_NAME.obj per surface
};

struct SampleArgs {
    ModelArgs model;
    std::string curve;   ///< name, or @N for the N-th object of the file
    std::string output;  ///< "" for standard output
};

struct DemoArgs {
    std::string directory = ".";
    bool quiet = false;
    bool picture = true;  ///< also render swept-demo.png (skipped with a warning when no GL is available)
};

/// `swept render`: a headless picture of a model.
struct RenderArgs {
    ModelArgs model;
    std::string output;             ///< PNG file
    std::string size = "1280x960";  ///< WIDTHxHEIGHT
    std::string view;               ///< "AZIMUTH,ELEVATION" in degrees; "" for the default view
    std::string show;               ///< layers, comma-separated; "" for the default layers
};

/// `swept view`: the interactive viewer and curve editor.
struct ViewArgs {
    std::string model;              ///< SWP file, edited in place
    std::string script;             ///< input script to replay ("" for none)
    std::string size = "1280x800";  ///< window size, WIDTHxHEIGHT
};

/// `swept info`: what each curve of a model is, and its measures.
struct InfoArgs {
    ModelArgs model;
    std::string curve;  ///< "" for every curve
};

/// `swept flatten`: one curve as a polyline within a tolerance.
struct FlattenArgs {
    ModelArgs model;
    std::string curve;
    std::string output;  ///< "" for standard output
};

/// `swept svg`: the model's 2D curves as SVG paths.
struct SvgArgs {
    ModelArgs model;
    std::string output;
    std::vector<std::string> curves;  ///< empty for every 2D curve
    bool controls = false;
    bool samples = false;
};

/// `swept ease`: CSS cubic-bezier() timing functions.
struct EaseArgs {
    std::vector<std::string> values;  ///< a preset name or X1 Y1 X2 Y2, then the x to evaluate
    int samples = 11;
};

/// The view `swept render` and `swept demo` use when none is given.
inline constexpr double kDefaultAzimuthDeg = 30.0;
inline constexpr double kDefaultElevationDeg = 20.0;

int runBuild(const BuildArgs& args, std::ostream& out, std::ostream& err);
int runSample(const SampleArgs& args, std::ostream& out, std::ostream& err);
int runCheck(const ModelArgs& args, std::ostream& out, std::ostream& err);
int runDemo(const DemoArgs& args, std::ostream& out, std::ostream& err);
/// Renders without a display (EGL); kBadInput when no GL context can be had
/// or the program was built without the renderer.
int runRender(const RenderArgs& args, std::ostream& out, std::ostream& err);
/// Opens the viewer's window (needs a display); kBadInput when there is no
/// display or GL 3.3 context, when a scripted save or screenshot fails, or
/// when the program was built without the viewer.
int runView(const ViewArgs& args, std::ostream& out, std::ostream& err);

int runInfo(const InfoArgs& args, std::ostream& out, std::ostream& err);
int runFlatten(const FlattenArgs& args, std::ostream& out, std::ostream& err);
int runSvg(const SvgArgs& args, std::ostream& out, std::ostream& err);
int runEase(const EaseArgs& args, std::ostream& out, std::ostream& err);

/// "1280x960" (each side 1..16384); nullopt if malformed.
std::optional<std::pair<int, int>> parseImageSize(const std::string& text);
/// "30,20" (azimuth, elevation in degrees; elevation in [-89.9, 89.9]); nullopt if malformed.
std::optional<std::pair<double, double>> parseViewAngles(const std::string& text);

/// "2G", "512M", "64k", "1000000" (bytes; powers of 1024); nullopt if malformed.
std::optional<std::uint64_t> parseByteSize(const std::string& text);

}  // namespace swept::cli
