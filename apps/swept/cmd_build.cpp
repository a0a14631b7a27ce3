// swept build: the named surfaces of a model, as OBJ.
#include <memory>
#include <ostream>

#include <CLI/CLI.hpp>

#include "surface_output.h"

namespace swept::cli {

namespace {

int runBuild(const BuildArgs& args, std::ostream& out, std::ostream& err) {
    if (args.output.empty() && args.prefix.empty()) {
        err << "swept build: say where to write: -o FILE.obj, -o DIR/ or --prefix PREFIX\n";
        return kBadUsage;
    }
    if (!args.output.empty() && !args.prefix.empty()) {
        err << "swept build: give either -o or --prefix, not both\n";
        return kBadUsage;
    }
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    const std::vector<std::size_t> surfaces = namedSurfaces(m->model);
    if (surfaces.empty()) {
        err << m->name << ": the model has no named surface to write (surfaces named '.' are never written); "
            << "nothing written\n";
        return kBadInput;
    }
    MemoryEstimate estimate = baseEstimate(*m);
    addObjWriter(estimate);
    addSurfacesOneAtATime(*m, surfaces, estimate);
    if (!fitsBudget(*m, surfaces, estimate, err)) return kBadInput;
    CommandOutputs files(err);
    files.protect(args.model.model);
    const std::string source = args.model.model == "-" ? "standard input" : args.model.model;
    if (!writeSurfaces(*m, surfaces, args, source, files, out, err)) return kBadInput;
    return files.commit(out, args.model.quiet) ? kOk : kBadInput;
}

}  // namespace

RunCommand setUpBuild(CLI::App& cmd) {
    auto args = withModelOptions<BuildArgs>(cmd);
    cmd.add_option("-o,--output", args->output,
                   "OBJ file for all surfaces (one 'o NAME' object each), DIR/ for NAME.obj per surface, or - for "
                   "standard output");
    cmd.add_option("--prefix", args->prefix, "write PREFIX_NAME.obj per surface, as the course's program does");
    return modelCommand(args, runBuild);
}

}  // namespace swept::cli
