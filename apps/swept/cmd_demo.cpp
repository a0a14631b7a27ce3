// swept demo: the built-in demo model, built and written with its source
// and a picture.
#include <memory>
#include <ostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "demo_model.h"
#include "picture.h"
#include "surface_output.h"

namespace swept::cli {

namespace {

/// The size of swept-demo.png.
constexpr int kDemoWidth = 1280, kDemoHeight = 960;

struct DemoArgs {
    std::string directory = ".";
    bool quiet = false;      ///< -q (console().quiet)
    bool noPicture = false;  ///< --no-png: no swept-demo.png (skipped with a warning anyway when no GL is available)
};

/// Stages the demo's picture in `files` as output `index`; a missing GL
/// context only warns, and the output is dropped.
bool stageDemoPicture(const Loaded& m, CommandOutputs& files, std::optional<std::size_t>& index, std::ostream& err) {
#if SWEPT_HAVE_RENDER
    std::ostringstream why;
    const std::optional<Image> image =
        renderPicture(m, ShowLayers{}, kDefaultAzimuthDeg, kDefaultElevationDeg, kDemoWidth, kDemoHeight, why, true);
    if (!image) {
        if (!console().quiet) err << "swept demo: warning: no swept-demo.png: " << why.str();
        files.drop(*index);
        return true;
    }
    const std::vector<std::uint8_t> png = encodePng(*image);
    if (png.empty()) {
        err << "swept demo: cannot encode swept-demo.png\n";
        return false;
    }
    return files.write(*index, [&](std::ostream& file) {
        file.write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    });
#else
    (void)m;
    (void)files;
    (void)index;
    (void)err;
    return true;
#endif
}

int runDemo(const DemoArgs& args, std::ostream& out, std::ostream& err) {
    BuildArgs build;
    build.model.model = "swept-demo.swp";
    build.model.quiet = args.quiet;
    build.output = joinPath(args.directory, "swept-demo.obj");
    const std::optional<Loaded> m = loadText(kDemoModel, build.model.model, build.model, err);
    if (!m) return kBadInput;  // a broken built-in model is caught by the tests
    // The OBJ's surfaces one at a time, then the picture's all at once.
    MemoryEstimate objEstimate = baseEstimate(*m);
    addObjWriter(objEstimate);
    const std::vector<std::size_t> surfaces = namedSurfaces(m->model);
    addSurfacesOneAtATime(*m, surfaces, objEstimate);
    if (!fitsBudget(*m, surfaces, objEstimate, err)) return kBadInput;
#if SWEPT_HAVE_RENDER
    MemoryEstimate pictureEstimate = baseEstimate(*m);
    if (!args.noPicture) {
        const std::vector<std::size_t> drawn =
            addPictureMemory(*m, ShowLayers{}, kDemoWidth, kDemoHeight, pictureEstimate);
        if (!fitsBudget(*m, drawn, pictureEstimate, err)) return kBadInput;
    }
#endif
    // All three targets checked before anything is written; the picture is
    // staged last and dropped if there is no GL.
    CommandOutputs files(err);
    if (!files.makeFolders(args.directory)) return kBadInput;
    const std::optional<std::size_t> source = files.add(joinPath(args.directory, "swept-demo.swp"));
    if (!source) return kBadInput;
    std::optional<std::size_t> picture;
#if SWEPT_HAVE_RENDER
    if (!args.noPicture && !(picture = files.add(joinPath(args.directory, "swept-demo.png")))) return kBadInput;
#endif
    if (!files.write(*source, [](std::ostream& file) { file << kDemoModel; })) return kBadInput;
    const std::optional<Written> written =
        writeSurfaces(*m, namedSurfaces(m->model), build, MeshOutput{},
                      "the built-in demo model (swept-demo.swp beside this file)", files, out, err);
    if (!written) return kBadInput;
    if (picture && !stageDemoPicture(*m, files, picture, err)) return kBadInput;
    if (!files.commit(out, args.quiet)) return kBadInput;
    if (!args.quiet)
        out << "swept demo: " << written->surfaces << " surfaces, " << written->vertices << " vertices, "
            << written->triangles << " triangles"
            << (written->allChecksPassed ? ", all checks passed" : ", SOME CHECKS FAILED") << '\n';
    return written->allChecksPassed ? kOk : kBadInput;
}

}  // namespace

RunCommand setUpDemo(CLI::App& cmd) {
    auto args = std::make_shared<DemoArgs>();
    cmd.add_option("-o,--output", args->directory, "directory for swept-demo.obj, swept-demo.swp and swept-demo.png")
        ->default_str(".");
    cmd.add_flag("--no-png", args->noPicture, "do not render swept-demo.png");
    return [args](std::ostream& out, std::ostream& err) {
        args->quiet = console().quiet;
        return runDemo(*args, out, err);
    };
}

}  // namespace swept::cli
