// swept: SWP models to meshes from the command line.
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "swept/version.h"

namespace {

using namespace swept::cli;

/// Options shared by the commands that read a model.
void addModelOptions(CLI::App& cmd, ModelArgs& m, std::string& maxMemory) {
    cmd.add_option("MODEL", m.model, "SWP model file, or - to read standard input")->required();
    cmd.add_option("--compat", m.compat,
                   "follow another program's conventions: mit6837 reproduces the MIT 6.837 reference "
                   "solution vertex for vertex")
        ->check(CLI::IsMember({"mit6837"}));
    cmd.add_option("--frames", m.frames,
                   "frames for every sweep, overriding frames= in the model: rmf (rotation-minimizing, "
                   "the default), mit (the course's), frenet")
        ->check(CLI::IsMember({"rmf", "mit", "frenet"}));
    cmd.add_option("--max-memory", maxMemory,
                   "refuse a model whose largest surface would need more than this (e.g. 512M, 4G)")
        ->default_str("2G");
    cmd.add_option("--tolerance", m.tolerance,
                   "sample every curve so that its polyline stays within this distance (model units), "
                   "overriding tolerance= in the model; STEPS remains a minimum")
        ->check(CLI::PositiveNumber);
    cmd.add_flag("-q,--quiet", m.quiet, "print only problems");
}

bool applyMaxMemory(const std::string& text, ModelArgs& m) {
    if (text.empty()) return true;
    const auto bytes = parseByteSize(text);
    if (!bytes) {
        std::cerr << "swept: --max-memory: expected a size such as 512M or 4G, found '" << text << "'\n";
        return false;
    }
    m.maxMemory = *bytes;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "swept: parametric curves and the surfaces swept from them.\n"
        "Reads SWP models (the MIT 6.837 format, extended; see docs/swp-format.md)."};
    app.set_version_flag("--version", std::string("swept ") + SWEPT_VERSION_STRING);
    app.require_subcommand(1);

    BuildArgs build;
    std::string buildMemory;
    CLI::App* buildCmd = app.add_subcommand("build", "build the named surfaces of a model and write them as OBJ");
    addModelOptions(*buildCmd, build.model, buildMemory);
    buildCmd->add_option(
        "-o,--output", build.output,
        "OBJ file for all surfaces (one 'o NAME' object each), DIR/ for NAME.obj per surface, or - for "
        "standard output");
    buildCmd->add_option("--prefix", build.prefix, "write PREFIX_NAME.obj per surface, as the course's program does");

    SampleArgs sample;
    std::string sampleMemory;
    CLI::App* sampleCmd = app.add_subcommand("sample", "print the samples and frames of one curve as CSV");
    addModelOptions(*sampleCmd, sample.model, sampleMemory);
    sampleCmd->add_option("--curve", sample.curve, "the curve: its name, or @N for the N-th object of the file")
        ->required();
    sampleCmd->add_option("-o,--output", sample.output, "CSV file (default: standard output)");

    ModelArgs check;
    std::string checkMemory;
    CLI::App* checkCmd =
        app.add_subcommand("check", "build every surface and check its mesh; exit 1 if any check fails");
    addModelOptions(*checkCmd, check, checkMemory);

    RenderArgs render;
    std::string renderMemory;
    CLI::App* renderCmd =
        app.add_subcommand("render", "render a model to a PNG image without a display (OpenGL through EGL)");
    addModelOptions(*renderCmd, render.model, renderMemory);
    renderCmd->add_option("-o,--output", render.output, "PNG file to write")->required();
    renderCmd->add_option("--size", render.size, "image size in pixels, WIDTHxHEIGHT")->default_str("1280x960");
    renderCmd
        ->add_option("--view", render.view,
                     "camera azimuth about +y and elevation, in degrees (0,0 looks down -z); the camera "
                     "frames the model's bounding box")
        ->default_str("30,20");
    renderCmd
        ->add_option("--show", render.show,
                     "layers to draw, comma-separated: surfaces, wireframe, normals, curves, frames, controls, "
                     "grid, axes")
        ->default_str("surfaces,curves,grid,axes");

    DemoArgs demo;
    CLI::App* demoCmd = app.add_subcommand("demo", "build the built-in demo model and write it with its source");
    demoCmd
        ->add_option("-o,--output", demo.directory, "directory for swept-demo.obj, swept-demo.swp and swept-demo.png")
        ->default_str(".");
    demoCmd->add_flag("-q,--quiet", demo.quiet, "print only problems");
    demoCmd->add_flag("!--no-png", demo.picture, "do not render swept-demo.png");

    InfoArgs info;
    std::string infoMemory;
    CLI::App* infoCmd =
        app.add_subcommand("info",
                           "describe each curve: type, degree, pieces, continuity at every joint, arc length, tight "
                           "bounding box, largest curvature");
    addModelOptions(*infoCmd, info.model, infoMemory);
    infoCmd->add_option("--curve", info.curve, "only this curve: its name, or @N for the N-th object");

    FlattenArgs flatten;
    std::string flattenMemory;
    CLI::App* flattenCmd =
        app.add_subcommand("flatten", "print one curve as a polyline within --tolerance of it (CSV of u, x, y, z)");
    addModelOptions(*flattenCmd, flatten.model, flattenMemory);
    flattenCmd->get_option("--tolerance")->required();
    flattenCmd->add_option("--curve", flatten.curve, "the curve: its name, or @N for the N-th object")->required();
    flattenCmd->add_option("-o,--output", flatten.output, "CSV file (default: standard output)");

    SvgArgs svg;
    std::string svgMemory;
    CLI::App* svgCmd = app.add_subcommand("svg", "write the model's 2D curves as SVG paths");
    addModelOptions(*svgCmd, svg.model, svgMemory);
    svgCmd->add_option("-o,--output", svg.output, "SVG file to write")->required();
    svgCmd->add_option("--curve", svg.curves, "only these curves (repeatable): names, or @N");
    svgCmd->add_flag("--controls", svg.controls, "draw the control polygons and points");
    svgCmd->add_flag("--samples", svg.samples, "draw the samples (STEPS, or --tolerance) as dots");

    EaseArgs ease;
    CLI::App* easeCmd = app.add_subcommand("ease", "evaluate a CSS cubic-bezier() timing function: print x,y pairs");
    easeCmd
        ->add_option("VALUES", ease.values,
                     "X1 Y1 X2 Y2 (x1, x2 in [0, 1]) or a preset (ease, ease-in, ease-out, ease-in-out, linear), "
                     "then the x to evaluate")
        ->required();
    easeCmd->add_option("--samples", ease.samples, "without x values: this many x evenly spaced in [0, 1]")
        ->check(CLI::Range(2, 100000000));

    ViewArgs view;
    CLI::App* viewCmd =
        app.add_subcommand("view", "open a model in the interactive viewer; drag control points, save with Ctrl+S");
    viewCmd->add_option("MODEL", view.model, "SWP model file (reloaded when it changes on disk)")->required();
    viewCmd->add_option("--script", view.script, "replay input events from this file, then quit (docs/viewer.md)");
    viewCmd->add_option("--size", view.size, "window size in pixels, WIDTHxHEIGHT")->default_str("1280x800");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kOk : kBadUsage;
    }

    if (*buildCmd) return applyMaxMemory(buildMemory, build.model) ? runBuild(build, std::cout, std::cerr) : kBadUsage;
    if (*sampleCmd)
        return applyMaxMemory(sampleMemory, sample.model) ? runSample(sample, std::cout, std::cerr) : kBadUsage;
    if (*checkCmd) return applyMaxMemory(checkMemory, check) ? runCheck(check, std::cout, std::cerr) : kBadUsage;
    if (*renderCmd)
        return applyMaxMemory(renderMemory, render.model) ? runRender(render, std::cout, std::cerr) : kBadUsage;
    if (*infoCmd) return applyMaxMemory(infoMemory, info.model) ? runInfo(info, std::cout, std::cerr) : kBadUsage;
    if (*flattenCmd)
        return applyMaxMemory(flattenMemory, flatten.model) ? runFlatten(flatten, std::cout, std::cerr) : kBadUsage;
    if (*svgCmd) return applyMaxMemory(svgMemory, svg.model) ? runSvg(svg, std::cout, std::cerr) : kBadUsage;
    if (*easeCmd) return runEase(ease, std::cout, std::cerr);
    if (*demoCmd) return runDemo(demo, std::cout, std::cerr);
    if (*viewCmd) return runView(view, std::cout, std::cerr);
    return kBadUsage;
}
