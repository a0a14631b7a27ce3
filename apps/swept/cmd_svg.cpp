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
std::uint64_t svgBytes(const BezierChain& chain, std::size_t controls, std::uint64_t samples, const SvgOptions& svg) {
    std::uint64_t points = 0, bytes = 0;
    if (chain.rational() || chain.degree() > 3) {
        const std::uint64_t segments = flattenedSegmentBound(chain, 1, svg.tolerance);
        points = saturatingAdd(segments, chain.pieceCount());
        bytes = saturatingMul(points, 8);
    } else {
        for (const BezierPiece& piece : chain.pieces) points += piece.cp.size();
    }
    std::uint64_t text = saturatingMul(points, 50);
    if (svg.controls) text = saturatingAdd(text, saturatingMul(controls, 50 + 200));
    if (svg.samples) {
        bytes = saturatingAdd(bytes, saturatingMul(samples, sizeof(CurveSample) + sizeof(Point3)));
        text = saturatingAdd(text, saturatingMul(samples, 200));
    }
    return saturatingAdd(bytes, saturatingMul(text, 2));
}

/// svgBytes of a curve object, or of all a figure's paths.
std::uint64_t svgBytes(const SwpObject& o, const SvgOptions& svg, const BuildOptions& build) {
    const std::uint64_t samples = svg.samples ? sampleCountOf(o, build) : 0;
    if (!isFigure(o.kind)) return svgBytes(chainOfObject(o), o.points.size(), samples, svg);
    std::uint64_t bytes = 0;
    for (const FigurePath& path : o.figure.paths) bytes = saturatingAdd(bytes, svgBytes(path.chain, 0, 0, svg));
    return saturatingAdd(bytes, svgBytes(BezierChain{}, 0, samples, svg));
}

/// The chains an object draws: a curve's one, a figure's paths.
std::vector<BezierChain> chainsOf(const SwpObject& o) {
    if (!isFigure(o.kind)) return {chainOfObject(o)};
    std::vector<BezierChain> out;
    for (const FigurePath& path : o.figure.paths) out.push_back(path.chain);
    return out;
}

int runSvg(const SvgArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    std::vector<std::size_t> chosen;
    for (const std::string& spec : args.curves) {
        // A figure by its name (text, svg), else a curve.
        const std::optional<std::size_t> figure = m->model.find(spec);
        if (figure && isFigure(m->model.objects[*figure].kind)) {
            chosen.push_back(*figure);
            continue;
        }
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
            if (isPlanarCurve(m->model.objects[i].kind) || isFigure(m->model.objects[i].kind)) chosen.push_back(i);
    if (chosen.empty()) {
        err << m->name << ": the model has no 2D curves or figures to draw; nothing written\n";
        return kBadInput;
    }
    SvgOptions options;
    if (!applyUnit(args, options, err)) return kBadUsage;
    options.controls = args.controls;
    options.samples = args.samples;
    std::vector<BezierChain> chains;
    for (const std::size_t i : chosen)
        for (BezierChain& chain : chainsOf(m->model.objects[i])) chains.push_back(std::move(chain));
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
        const SwpObject& o = m->model.objects[i];
        if (isFigure(o.kind)) {  // each path a curve of its own: NAME-1, NAME-2, ...
            const std::string stem = o.anonymous() ? "figure-" + std::to_string(curveNumber(m->model, i)) : o.name;
            std::vector<SampledPath> sampled;
            if (args.samples) sampled = sampleFigure(o, m->options);
            for (std::size_t k = 0; k < o.figure.paths.size(); ++k) {
                SvgCurve c;
                c.name = stem + "-" + std::to_string(k + 1);
                c.chain = o.figure.paths[k].chain;
                if (k < sampled.size())
                    for (const CurveSample& s : sampled[k].samples) c.samples.push_back(s.position);
                curves.push_back(std::move(c));
            }
            continue;
        }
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
