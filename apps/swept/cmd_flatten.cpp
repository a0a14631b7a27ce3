// swept flatten: one curve as a polyline within a tolerance of it.
#include <cmath>
#include <memory>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "command_outputs.h"
#include "model_input.h"
#include "swept/math/number_text.h"
#include "swept/math/saturating.h"

namespace swept::cli {

namespace {

struct FlattenArgs {
    ModelArgs model;
    std::string curve;
    std::string output;  ///< "" for standard output
};

int runFlatten(const FlattenArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    const auto index = findCurve(*m, args.curve, "flatten", err);
    if (!index) return kBadUsage;
    // Purely by distance: one step per piece, as many vertices as the
    // tolerance asks for.
    SwpObject o = m->model.objects[*index];
    o.steps = 1;
    // Only this curve is computed, so only it counts: its samples, the
    // parameters they are taken at, and the CSV text.
    const std::uint64_t count = sampleCountOf(o, m->options);
    const std::uint64_t csvBound = csvBytes(count, 4);
    MemoryEstimate estimate = baseEstimate(*m);
    estimate.hold({labelOf(o), *index, saturatingAdd(curveBytes(o, m->options, false), saturatingMul(count, 8))});
    estimate.hold({"the CSV text", std::nullopt, csvBound});
    if (!fitsBudget(*m, {}, estimate, err)) return kBadInput;
    const std::vector<CurveSample> samples = sampleObject(o, m->options);
    std::string csv;
    csv.reserve(csvBound);  // once, as budgeted: growing by doubling would hold two copies for a moment
    csv += "i,u,x,y,z\n";
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const CurveSample& s = samples[i];
        // No NaN or infinity is ever written.
        if (!std::isfinite(s.u) || !std::isfinite(s.position.x) || !std::isfinite(s.position.y) ||
            !std::isfinite(s.position.z)) {
            err << m->name << ": " << labelOf(o) << ": sample " << i << " is not finite; nothing written\n";
            return kBadInput;
        }
        csv += std::to_string(i) + ',' + shortestText(s.u) + ',' + shortestText(s.position.x) + ',' +
               shortestText(s.position.y) + ',' + shortestText(s.position.z) + '\n';
    }
    if (!args.model.quiet)
        err << m->name << ": " << labelOf(o) << ": " << samples.size() - 1 << " segments within "
            << shortestText(*m->options.tolerance) << '\n';
    return writeText(csv, args.output, args.model.model, args.model.quiet, out, err);
}

}  // namespace

RunCommand setUpFlatten(CLI::App& cmd) {
    auto args = withModelOptions<FlattenArgs>(cmd, kMaxMemory | kTolerance);
    cmd.get_option("--tolerance")
        ->required()
        ->description(
            "the largest distance from the curve to the polyline, in model units (required); the curve's STEPS "
            "and tolerance= are ignored: the vertices are as few as this distance allows");
    cmd.add_option("--curve", args->curve, std::string("the curve: ") + kCurveHelp)->required();
    cmd.add_option("-o,--output", args->output, "CSV file, or - for standard output (the default)");
    return modelCommand(args, runFlatten);
}

}  // namespace swept::cli
