// swept render: a headless PNG picture of a model.
#include <memory>
#include <ostream>

#include <CLI/CLI.hpp>

#include "command_outputs.h"
#include "model_input.h"
#include "picture.h"
#include "swept/io/printable.h"

namespace swept::cli {

namespace {

/// `swept render`: a headless picture of a model.
struct RenderArgs {
    ModelArgs model;
    std::string output;             ///< PNG file
    std::string size = "1280x960";  ///< WIDTHxHEIGHT
    std::string view;               ///< "AZIMUTH,ELEVATION" in degrees; "" for the default view
    std::string show;               ///< layers, comma-separated; "" for the default layers
};

/// Renders without a display (EGL); kBadInput when no GL context can be had
/// or the program was built without the renderer.
int runRender(const RenderArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<std::pair<int, int>> size = parseImageSize(args.size);
    if (!size) {
        err << "swept render: --size: expected WIDTHxHEIGHT with sides 1..16384, such as 1280x960, found '" << args.size
            << "'\n";
        return kBadUsage;
    }
    std::pair<double, double> angles{kDefaultAzimuthDeg, kDefaultElevationDeg};
    if (!args.view.empty()) {
        const std::optional<std::pair<double, double>> v = parseViewAngles(args.view);
        if (!v) {
            err << "swept render: --view: expected AZIMUTH,ELEVATION in degrees with the elevation in "
                   "[-89.9, 89.9], such as 30,20, found '"
                << args.view << "'\n";
            return kBadUsage;
        }
        angles = *v;
    }
    if (args.output.empty()) {
        err << "swept render: -o OUT.png is required\n";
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
        renderPicture(*m, show, angles.first, angles.second, size->first, size->second, err, args.model.quiet);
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
                   "camera azimuth about +y and elevation, in degrees (0,0 looks down -z); the camera "
                   "frames the model's bounding box")
        ->default_str("30,20");
    cmd.add_option("--show", args->show,
                   "layers to draw, comma-separated: surfaces, wireframe, normals, curves, frames, controls, "
                   "grid, axes")
        ->default_str("surfaces,curves,grid,axes");
    return modelCommand(args, runRender);
}

}  // namespace swept::cli
