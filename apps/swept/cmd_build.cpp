// swept build: the named surfaces of one or more models, as mesh files.
#include <map>
#include <memory>
#include <ostream>
#include <utility>

#include <CLI/CLI.hpp>

#include "surface_output.h"
#include "swept/io/printable.h"
#include "swept/math/saturating.h"

namespace swept::cli {

namespace {

/// A model read, with the surfaces it writes.
struct Source {
    Loaded model;
    std::vector<std::size_t> surfaces;
};

/// False, with a message naming both, when surfaces of two models would be
/// written to the same file (a surface name the models share, built into
/// one folder): before anything is built or written.
bool distinctTargets(const std::vector<Source>& sources, const BuildArgs& args, MeshFormat format, std::ostream& err) {
    std::map<std::string, std::pair<std::size_t, std::size_t>> owner;  // path -> (model, object)
    for (std::size_t k = 0; k < sources.size(); ++k) {
        const Source& s = sources[k];
        const std::optional<std::vector<std::string>> paths = perSurfacePaths(s.model, s.surfaces, args, format, err);
        if (!paths) return false;
        for (std::size_t j = 0; j < paths->size(); ++j) {
            const auto [it, fresh] = owner.emplace((*paths)[j], std::pair(k, s.surfaces[j]));
            if (fresh) continue;
            const Source& first = sources[it->second.first];
            err << "swept build: " << labelOf(first.model.model.objects[it->second.second]) << " of "
                << printableText(first.model.name) << " and " << labelOf(s.model.model.objects[s.surfaces[j]]) << " of "
                << printableText(s.model.name) << " would both be written to '" << printableText((*paths)[j])
                << "'; rename one, or build them into different folders; nothing "
                << "written\n";
            return false;
        }
    }
    return true;
}

int runBuild(const BuildArgs& args, std::ostream& out, std::ostream& err) {
    if (args.output.empty() && args.prefix.empty()) {
        err << "swept build: say where to write: -o FILE.EXT (" << meshExtensionList()
            << "), -o DIR/ or --prefix PREFIX\n";
        return kBadUsage;
    }
    if (!args.output.empty() && !args.prefix.empty()) {
        err << "swept build: give either -o or --prefix, not both\n";
        return kBadUsage;
    }
    const std::optional<MeshOutput> output = resolveMeshOutput(args, err);
    if (!output) return kBadUsage;
    const std::vector<std::string>& models = args.model.models;
    if (models.size() > 1 && !writesOneFilePerSurface(args)) {
        err << "swept build: " << models.size() << " models need a file per surface: -o DIR/ or --prefix PREFIX\n";
        return kBadUsage;
    }
    // Every model read and every target resolved before anything is built.
    std::vector<Source> sources;
    std::uint64_t held = 0;  // the models' text and parse, all held until the end
    for (const std::string& path : models) {
        ModelArgs input = args.model;
        input.model = path;
        std::optional<Loaded> m = load(input, err);
        if (!m) return kBadInput;
        std::vector<std::size_t> surfaces = namedSurfaces(m->model);
        if (surfaces.empty()) {
            err << m->name << ": the model has no named surface to write (surfaces named '.' are never written); "
                << "nothing written\n";
            return kBadInput;
        }
        held = saturatingAdd(held, saturatingAdd(m->textBytes, modelBytes(m->model)));
        sources.push_back({std::move(*m), std::move(surfaces)});
    }
    if (sources.size() > 1 && !distinctTargets(sources, args, output->format, err)) return kBadInput;
    for (const Source& s : sources) {
        MemoryEstimate estimate = baseEstimate(s.model);
        const std::uint64_t own = saturatingAdd(s.model.textBytes, modelBytes(s.model.model));
        if (held > own) estimate.hold({"the other models", std::nullopt, held - own});
        addMeshWriterMemory(s.model, s.surfaces, output->format, estimate);
        if (!fitsBudget(s.model, s.surfaces, estimate, err)) return kBadInput;
    }
    CommandOutputs files(err);
    for (const std::string& path : models) files.protect(path);
    for (const Source& s : sources) {
        BuildArgs one = args;
        one.model.model = s.model.name == "<stdin>" ? "-" : s.model.name;
        const std::string source = one.model.model == "-" ? "standard input" : one.model.model;
        if (!writeSurfaces(s.model, s.surfaces, one, *output, source, files, out, err)) return kBadInput;
    }
    return files.commit(out, args.model.quiet) ? kOk : kBadInput;
}

}  // namespace

RunCommand setUpBuild(CLI::App& cmd) {
    auto args = withModelOptions<BuildArgs>(cmd, kAllModelOptions | kSeveralModels);
    addMeshOutputOptions(cmd, *args);
    return modelCommand(args, runBuild);
}

}  // namespace swept::cli
