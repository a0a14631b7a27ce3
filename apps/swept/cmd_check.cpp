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
    bool ok = true;
    std::size_t surfaces = 0;
    for (std::size_t i = 0; i < m->model.objects.size(); ++i) {
        if (isCurve(m->model.objects[i].kind)) continue;
        ++surfaces;
        ok = buildAndReport(*m, i, out, args.model.quiet).ok && ok;
    }
    if (surfaces == 0) out << m->name << ": no surfaces to check\n";
    return ok ? kOk : kBadInput;
}

}  // namespace

RunCommand setUpCheck(CLI::App& cmd) { return modelCommand(withModelOptions<CheckArgs>(cmd), runCheck); }

}  // namespace swept::cli
