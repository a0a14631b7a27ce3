// swept check: build every surface and check its mesh.
#include <memory>
#include <ostream>

#include <CLI/CLI.hpp>

#include "surface_output.h"

namespace swept::cli {

namespace {

struct CheckArgs {
    ModelArgs model;
};

int runCheck(const CheckArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    std::vector<std::size_t> surfaces;
    for (std::size_t i = 0; i < m->model.objects.size(); ++i)
        if (!isCurve(m->model.objects[i].kind)) surfaces.push_back(i);
    MemoryEstimate estimate = baseEstimate(*m);
    addSurfacesOneAtATime(*m, surfaces, estimate);
    if (!fitsBudget(*m, surfaces, estimate, err)) return kBadInput;
    bool ok = true;
    for (const std::size_t i : surfaces) ok = buildAndReport(*m, i, out, args.model.quiet).ok && ok;
    if (surfaces.empty()) out << m->name << ": no surfaces to check\n";
    return ok ? kOk : kBadInput;
}

}  // namespace

RunCommand setUpCheck(CLI::App& cmd) { return modelCommand(withModelOptions<CheckArgs>(cmd), runCheck); }

}  // namespace swept::cli
