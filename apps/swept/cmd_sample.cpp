// swept sample: the samples and frames of one curve, as CSV.
#include <cmath>
#include <memory>
#include <ostream>

#include <CLI/CLI.hpp>

#include "command_outputs.h"
#include "model_input.h"
#include "swept/math/number_text.h"

namespace swept::cli {

namespace {

struct SampleArgs {
    ModelArgs model;
    std::string curve;   ///< name, or @N for the N-th curve of the file
    std::string output;  ///< "" for standard output
};

int runSample(const SampleArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    const std::optional<std::size_t> index = findCurve(*m, args.curve, "sample", err);
    if (!index) return kBadUsage;
    const SwpObject& o = m->model.objects[*index];
    const std::uint64_t csvBound = csvBytes(sampleCountOf(o, m->options), 12);
    MemoryEstimate estimate = baseEstimate(*m);
    estimate.hold({labelOf(o), *index, curveBytes(o, m->options, true)});
    estimate.hold({"the CSV text", std::nullopt, csvBound});
    if (!fitsBudget(*m, {}, estimate, err)) return kBadInput;
    const SampledCurve curve = sampleCurve(m->model, *index, m->options);
    if (curve.frameFallbacks > 0)
        err << m->name << ": note: " << curve.frameFallbacks << " samples of " << labelOf(m->model.objects[*index])
            << " needed a frame fallback (" << nameOf(curve.mode) << " frames are undefined there)\n";

    std::string csv;
    csv.reserve(csvBound);  // once, as budgeted: growing by doubling would hold two copies for a moment
    csv += "i,x,y,z,tx,ty,tz,nx,ny,nz,bx,by,bz\n";
    std::size_t nonFinite = 0;
    for (std::size_t i = 0; i < curve.frames.size(); ++i) {
        const Frame& f = curve.frames[i];
        csv += std::to_string(i);
        for (const Vec3* v : {&f.origin, &f.tangent, &f.normal, &f.binormal})
            for (int k = 0; k < 3; ++k) {
                csv += ',';
                appendShortest(csv, (*v)[k]);
                nonFinite += std::isfinite((*v)[k]) ? 0 : 1;
            }
        csv += '\n';
    }
    // No NaN or infinity is ever written.
    if (nonFinite > 0) {
        err << m->name << ": " << labelOf(m->model.objects[*index]) << ": " << nonFinite
            << " non-finite numbers in its frames; nothing written\n";
        return kBadInput;
    }
    return writeText(csv, args.output, args.model.model, args.model.quiet, out, err);
}

}  // namespace

RunCommand setUpSample(CLI::App& cmd) {
    auto args = withModelOptions<SampleArgs>(cmd);
    cmd.add_option("--curve", args->curve, std::string("the curve: ") + kCurveHelp)->required();
    cmd.add_option("-o,--output", args->output, "CSV file, or - for standard output (the default)");
    return modelCommand(args, runSample);
}

}  // namespace swept::cli
