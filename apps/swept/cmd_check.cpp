// swept check: build every surface and check its mesh.
#include <memory>
#include <ostream>

#include <CLI/CLI.hpp>

#include "surface_output.h"

namespace swept::cli {

namespace {

int runCheck(const ModelArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(args, err);
    if (!m) return kBadInput;
    bool ok = true;
    std::size_t surfaces = 0;
    for (std::size_t i = 0; i < m->model.objects.size(); ++i) {
        if (isCurve(m->model.objects[i].kind)) continue;
        ++surfaces;
        ok = buildAndReport(*m, i, out, args.quiet).ok && ok;
    }
    if (surfaces == 0) out << m->name << ": no surfaces to check\n";
    return ok ? kOk : kBadInput;
}

}  // namespace

RunCommand setUpCheck(CLI::App& cmd) {
    auto args = std::make_shared<ModelArgs>();
    addModelOptions(cmd, *args);
    return modelCommand(args, *args, runCheck);
}

}  // namespace swept::cli
