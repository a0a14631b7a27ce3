// swept render: a headless PNG picture of a model.
#include <unistd.h>

#include <algorithm>
#include <iterator>
#include <memory>
#include <optional>
#include <ostream>
#include <utility>

#include <CLI/CLI.hpp>

#include "command_outputs.h"
#include "model_input.h"
#include "picture.h"
#include "swept/io/file_names.h"
#include "swept/io/printable.h"
#include "swept/view/camera.h"

namespace swept::cli {

namespace {

/// `swept render`: a headless picture of a model.
struct RenderArgs {
    ModelArgs model;
    std::string output;             ///< PNG file
    std::string size = "1280x960";  ///< WIDTHxHEIGHT
    std::string view;               ///< "AZIMUTH,ELEVATION" in degrees or a view's name; "" for the default
    std::string show;               ///< layers, comma-separated; "" for the default layers
    double fit = 0.85;              ///< share of the picture the model's projected box fills
    double zoom = 1.0;              ///< magnification after fitting
    std::string target;             ///< "X,Y,Z"; "" for the centre of the model's projected box
    bool ortho = false;             ///< parallel projection
    std::string up = "y";           ///< "y" or "z"
};

/// "x,y,z": three numbers read by readNumber.
std::optional<Point3> parsePoint(const std::string& text) {
    Point3 p{0.0};
    std::size_t start = 0;
    for (int k = 0; k < 3; ++k) {
        const std::size_t end = k < 2 ? text.find(',', start) : text.size();
        if (end == std::string::npos) return std::nullopt;
        const std::optional<double> v = readNumber(text.substr(start, end - start));
        if (!v) return std::nullopt;
        p[k] = *v;
        start = end + 1;
    }
    return p;
}

/// --view, --up, --ortho, --target, --fit and --zoom as a camera set-up;
/// nullopt after a message for a malformed one.
std::optional<CameraSetup> cameraOf(const RenderArgs& args, std::ostream& err) {
    CameraSetup camera;
    camera.azimuthDeg = kDefaultAzimuthDeg;
    camera.elevationDeg = kDefaultElevationDeg;
    if (!args.view.empty()) {
        const auto* named = std::find_if(std::begin(kNamedViews), std::end(kNamedViews),
                                         [&](const NamedView& v) { return args.view == v.name; });
        const std::optional<std::pair<double, double>> v =
            named != std::end(kNamedViews) ? std::make_optional(std::pair{named->azimuthDeg, named->elevationDeg})
                                           : parseViewAngles(args.view);
        if (!v) {
            err << "swept render: --view: expected front, side, top, iso or AZIMUTH,ELEVATION in degrees with "
                   "the elevation in [-89.9, 89.9], such as 30,20, found '"
                << args.view << "'\n";
            return std::nullopt;
        }
        camera.azimuthDeg = v->first;
        camera.elevationDeg = v->second;
    }
    if (args.up != "y" && args.up != "z") {
        err << "swept render: --up: expected y or z, found '" << args.up << "'\n";
        return std::nullopt;
    }
    camera.up = args.up == "z" ? UpAxis::Z : UpAxis::Y;
    camera.orthographic = args.ortho;
    if (!args.target.empty()) {
        camera.target = parsePoint(args.target);
        if (!camera.target) {
            err << "swept render: --target: expected X,Y,Z, three numbers such as 0,1.5,0, found '" << args.target
                << "'\n";
            return std::nullopt;
        }
    }
    if (!(args.fit > 0.0 && args.fit <= 1.0)) {
        err << "swept render: --fit: expected a share of the picture in (0, 1], such as 0.85, found " << args.fit
            << "\n";
        return std::nullopt;
    }
    if (!(args.zoom > 0.0 && args.zoom <= 1000.0)) {
        err << "swept render: --zoom: expected a factor in (0, 1000], such as 2, found " << args.zoom << "\n";
        return std::nullopt;
    }
    camera.fill = args.fit;
    camera.zoom = args.zoom;
    return camera;
}

/// Renders without a display (EGL); kBadInput when no GL context can be had
/// or the program was built without the renderer.
int runRender(const RenderArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<std::pair<int, int>> size = parseImageSize(args.size);
    if (!size) {
        err << "swept render: --size: expected WIDTHxHEIGHT with sides 1..16384, such as 1280x960, found '" << args.size
            << "'\n";
        return kBadUsage;
    }
    const std::optional<CameraSetup> camera = cameraOf(args, err);
    if (!camera) return kBadUsage;
    if (args.output.empty()) {
        err << "swept render: -o OUT.png is required\n";
        return kBadUsage;
    }
    // Only PNG is written: a picture named .jpg would be a PNG in disguise.
    if (const std::string_view extension = extensionOf(args.output);
        args.output != "-" && !extension.empty() && !sameIgnoringCase(extension, "png")) {
        err << "swept render: '" << printableText(args.output) << "': swept renders PNG only (.png), not ."
            << printableText(extension) << "; nothing written\n";
        return kBadUsage;
    }
    if (args.output == "-" && ::isatty(STDOUT_FILENO)) {
        err << "swept render: a PNG is binary and standard output is a terminal; redirect it to a file or a pipe\n";
        return kBadUsage;
    }
#if SWEPT_HAVE_RENDER
    ShowLayers show;
    if (!args.show.empty()) {
        std::string why;
        const std::optional<ShowLayers> parsed = parseShowLayers(args.show, why);
        if (!parsed) {
            err << "swept render: --show: " << why << '\n';
            return kBadUsage;
        }
        show = *parsed;
    }
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    // A picture holds every surface at once, with its copy in GL.
    MemoryEstimate estimate = baseEstimate(*m);
    const std::vector<std::size_t> surfaces = addPictureMemory(*m, show, size->first, size->second, estimate);
    if (!fitsBudget(*m, surfaces, estimate, err)) return kBadInput;
    // The target checked before the picture is drawn.
    CommandOutputs files(err);
    std::optional<std::size_t> index;
    if (args.output != "-") {
        files.protect(args.model.model);
        if (!(index = files.add(args.output))) return kBadInput;
    }
    const std::optional<Image> image =
        renderPicture(*m, show, *camera, size->first, size->second, err, args.model.quiet);
    if (!image) {
        err << "swept render: nothing written\n";
        return kBadInput;
    }
    const std::vector<std::uint8_t> png = encodePng(*image);
    if (png.empty()) {
        err << "swept render: cannot encode the image as PNG; nothing written\n";
        return kBadInput;
    }
    const auto bytes = [&](std::ostream& file) {
        file.write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    };
    if (args.output == "-") {
        bytes(out);  // a write error is reported by main
        return out ? kOk : kBadInput;
    }
    if (!files.write(*index, bytes) || !files.commit(out, true)) return kBadInput;
    if (!args.model.quiet)
        out << "wrote " << printableText(args.output) << " (" << size->first << "x" << size->second << ")\n";
    return kOk;
#else
    (void)out;
    err << "swept render: this swept was built without the renderer (libepoxy and EGL were not found)\n";
    return kBadInput;
#endif
}

}  // namespace

RunCommand setUpRender(CLI::App& cmd) {
    auto args = withModelOptions<RenderArgs>(cmd);
    cmd.add_option("-o,--output", args->output, "PNG file to write, or - for standard output")->required();
    cmd.add_option("--size", args->size, "image size in pixels, WIDTHxHEIGHT")->default_str("1280x960");
    cmd.add_option("--view", args->view,
                   "front, side, top, iso, or the camera's azimuth about the up axis and elevation, in degrees "
                   "(0,0 is front: along -z with +y up, along +y with +z up)")
        ->default_str("30,20");
    cmd.add_option("--up", args->up, "the world axis that is up in the picture: y or z")->default_str("y");
    cmd.add_flag("--ortho", args->ortho, "orthographic (parallel) projection instead of perspective");
    cmd.add_option("--target", args->target,
                   "X,Y,Z: the point at the picture's centre (default: the centre of the model's box as seen)");
    cmd.add_option("--fit", args->fit,
                   "share of the picture's width or height (whichever limits) the model's projected bounding "
                   "box fills, in (0, 1]")
        ->default_str("0.85");
    cmd.add_option("--zoom", args->zoom, "magnify the fitted picture by this factor (2 = twice as large)")
        ->default_str("1");
    cmd.add_option("--show", args->show,
                   "layers to draw, comma-separated: surfaces, wireframe, normals, curves, frames, controls, "
                   "grid, axes, orientation (back faces orange), shadow")
        ->default_str("surfaces,curves,grid,axes,shadow");
    return modelCommand(args, runRender);
}

}  // namespace swept::cli
