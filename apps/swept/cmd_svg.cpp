// swept svg: the model's 2D curves as SVG paths.
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command_outputs.h"
#include "model_input.h"
#include "options.h"
#include "swept/io/svg.h"
#include "swept/math/number_text.h"
#include "swept/math/saturating.h"
#include "swept/sampling/chain_sampling.h"
#include "swept/scene/object_kinds.h"

namespace swept::cli {

namespace {

struct SvgArgs {
    ModelArgs model;
    std::string output;
    std::vector<std::string> curves;  ///< empty for every 2D curve
    bool controls = false;
    bool samples = false;
    std::string unit;       ///< "" (800 px wide), or px, mm, cm, in
    std::string scaleText;  ///< --scale as given; "" for 1
};

/// --unit and --scale into `options`; false, with a message, when --scale
/// is no positive number or is given without --unit.
bool applyUnit(const SvgArgs& args, SvgOptions& options, std::ostream& err) {
    static const std::pair<const char*, SvgUnit> kUnits[] = {
        {"px", SvgUnit::Px}, {"mm", SvgUnit::Mm}, {"cm", SvgUnit::Cm}, {"in", SvgUnit::In}};
    for (const auto& [name, unit] : kUnits)
        if (args.unit == name) options.unit = unit;
    if (args.scaleText.empty()) return true;
    const std::optional<double> scale = readNumber(args.scaleText);
    if (!scale || !(*scale > 0.0)) {
        err << "swept svg: --scale: expected a positive decimal number (units of --unit per model unit, from 1e-30 "
               "to 1e30), found '"
            << args.scaleText << "'\n";
        return false;
    }
    if (!options.unit) {
        err << "swept svg: --scale needs --unit (mm, cm, in or px): it says how many of them one model unit is\n";
        return false;
    }
    options.scale = *scale;
    return true;
}

/// Bytes a curve's part of the drawing needs at most: its pieces, the
/// parameters of those drawn as polylines, its samples, and its text (at
/// most 50 characters a point; twice that, as the text grows by doubling).
std::uint64_t svgBytes(const SwpObject& o, const SvgOptions& svg, const BuildOptions& build) {
    const BezierChain chain = chainOfObject(o);
    std::uint64_t points = 0, bytes = 0;
    if (chain.rational() || chain.degree() > 3) {
        const std::uint64_t segments = flattenedSegmentBound(chain, 1, svg.tolerance);
        points = saturatingAdd(segments, chain.pieceCount());
        bytes = saturatingMul(points, 8);
    } else {
        for (const BezierPiece& piece : chain.pieces) points += piece.cp.size();
    }
    std::uint64_t text = saturatingMul(points, 50);
    if (svg.controls) text = saturatingAdd(text, saturatingMul(o.points.size(), 50 + 200));
    if (svg.samples) {
        const std::uint64_t samples = sampleCountOf(o, build);
        bytes = saturatingAdd(bytes, saturatingMul(samples, sizeof(CurveSample) + sizeof(Point3)));
        text = saturatingAdd(text, saturatingMul(samples, 200));
    }
    return saturatingAdd(bytes, saturatingMul(text, 2));
}

int runSvg(const SvgArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    std::vector<std::size_t> chosen;
    for (const std::string& spec : args.curves) {
        const auto index = findCurve(*m, spec, "svg", err);
        if (!index) return kBadUsage;
        if (!isPlanarCurve(m->model.objects[*index].kind)) {
            err << "swept svg: " << labelOf(m->model.objects[*index]) << " is a 3D curve; SVG draws the 2D ones\n";
            return kBadUsage;
        }
        chosen.push_back(*index);
    }
    if (args.curves.empty())
        for (std::size_t i = 0; i < m->model.objects.size(); ++i)
            if (isPlanarCurve(m->model.objects[i].kind)) chosen.push_back(i);
    if (chosen.empty()) {
        err << m->name << ": the model has no 2D curves to draw; nothing written\n";
        return kBadInput;
    }
    SvgOptions options;
    if (!applyUnit(args, options, err)) return kBadUsage;
    options.controls = args.controls;
    options.samples = args.samples;
    std::vector<BezierChain> chains;
    for (const std::size_t i : chosen) chains.push_back(chainOfObject(m->model.objects[i]));
    options.tolerance = m->options.tolerance ? *m->options.tolerance : svgDefaultTolerance(chains, options);
    // Bounded output: counted before anything is flattened.
    const double segments = svgSegmentBound(chains, options.tolerance);
    if (segments > kMaxSvgSegments) {
        err << m->name << ": the drawing would need up to " << shortestText(segments)
            << " polyline segments within a tolerance of " << shortestText(options.tolerance) << ", more than "
            << shortestText(kMaxSvgSegments) << "; give a larger --tolerance; nothing written\n";
        return kBadInput;
    }
    MemoryEstimate estimate = baseEstimate(*m);
    for (const std::size_t i : chosen)
        estimate.hold({labelOf(m->model.objects[i]), i, svgBytes(m->model.objects[i], options, m->options)});
    if (!fitsBudget(*m, {}, estimate, err)) return kBadInput;
    std::vector<SvgCurve> curves;
    for (const std::size_t i : chosen) {
        curves.push_back(svgCurveOf(m->model, i, args.samples, m->options));
        if (curves.back().name.empty()) curves.back().number = curveNumber(m->model, i);  // id curve-N, N as in @N
    }
    return writeText(writeSvg(curves, options), args.output, args.model.model, args.model.quiet, out, err);
}

}  // namespace

RunCommand setUpSvg(CLI::App& cmd) {
    auto args = withModelOptions<SvgArgs>(cmd, kMaxMemory | kTolerance);
    cmd.get_option("--tolerance")
        ->description(
            "the largest distance from a curve to the polyline drawn for it where SVG has no exact path (other "
            "degrees than 1 to 3, rational pieces: NURBS, circles), in model units; also the sampling of "
            "--samples (STEPS remains a minimum there). Default: a fifth of a pixel of the 800-pixel drawing");
    cmd.add_option("-o,--output", args->output, "SVG file to write, or - for standard output")->required();
    cmd.add_option("--curve", args->curves, std::string("only these curves (repeatable): ") + kCurveHelp);
    cmd.add_flag("--controls", args->controls, "draw the control polygons and points");
    cmd.add_flag("--samples", args->samples, "draw the samples (STEPS, or --tolerance) as dots");
    cmd.add_option("--unit", args->unit,
                   "give the drawing a size in this unit, one model unit being one of it (or --scale of it): "
                   "mm, cm, in or px; without it the drawing is 800 px wide")
        ->check(CLI::IsMember({"mm", "cm", "in", "px"}));
    // Read as text and converted in the run (applyUnit): the model's number reader.
    cmd.add_option("--scale", args->scaleText, "with --unit: how many of the unit one model unit is (default 1)");
    return modelCommand(args, runSvg);
}

}  // namespace swept::cli
