// swept check: build every surface of each model and check its mesh.
#include <algorithm>
#include <memory>
#include <ostream>

#include <CLI/CLI.hpp>

#include "surface_output.h"
#include "swept/io/printable.h"

namespace swept::cli {

namespace {

struct CheckArgs {
    ModelArgs model;
};

/// One model checked: kOk when every surface passes.
int checkModel(const ModelArgs& input, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(input, err);
    if (!m) return kBadInput;
    std::vector<std::size_t> surfaces;
    for (std::size_t i = 0; i < m->model.objects.size(); ++i)
        if (isSurface(m->model.objects[i].kind)) surfaces.push_back(i);
    MemoryEstimate estimate = baseEstimate(*m);
    addSurfacesOneAtATime(*m, surfaces, estimate, true);
    if (!fitsBudget(*m, surfaces, estimate, err)) return kBadInput;
    bool ok = true;
    for (const std::size_t i : surfaces) ok = buildAndReport(*m, i, out, input.quiet, true).ok && ok;
    if (surfaces.empty() && !input.quiet) out << m->name << ": no surfaces to check\n";
    return ok ? kOk : kBadInput;
}

/// Every model given, one after another (each line of a report starts with
/// its model's name); with several, a last line that names those that
/// failed. The worst status.
int runCheck(const CheckArgs& args, std::ostream& out, std::ostream& err) {
    int status = kOk;
    std::vector<std::string> failed;
    for (const std::string& model : args.model.models) {
        ModelArgs input = args.model;
        input.model = model;
        const int s = checkModel(input, out, err);
        if (s != kOk) failed.push_back(printableText(model == "-" ? "<stdin>" : model));
        status = std::max(status, s);
    }
    const std::size_t n = args.model.models.size();
    if (n > 1 && (!failed.empty() || !args.model.quiet)) {
        out << n << " models checked: ";
        if (failed.empty()) {
            out << "all passed\n";
        } else {
            out << failed.size() << " failed:";
            for (const std::string& f : failed) out << ' ' << f;
            out << '\n';
        }
    }
    return status;
}

}  // namespace

RunCommand setUpCheck(CLI::App& cmd) {
    return modelCommand(withModelOptions<CheckArgs>(cmd, kAllModelOptions | kSeveralModels), runCheck);
}

}  // namespace swept::cli
