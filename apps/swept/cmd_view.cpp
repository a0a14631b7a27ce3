// swept view: the options of the interactive viewer.
#include <memory>
#include <ostream>

#include <CLI/CLI.hpp>

#include "model_input.h"
#include "view.h"

namespace swept::cli {

RunCommand setUpView(CLI::App& cmd) {
    auto args = std::make_shared<ViewArgs>();
    cmd.add_option("MODEL", args->model, "SWP model file (reloaded when it changes on disk)")->required();
    cmd.add_option("--script", args->script, "replay input events from this file, then quit (docs/viewer.md)");
    cmd.add_option("--size", args->size, "window size in pixels, WIDTHxHEIGHT")->default_str("1280x800");
    return [args](std::ostream& out, std::ostream& err) {
        // The reason a model cannot be opened, before a window is opened for it.
        if (!canOpen(args->model, err)) return int(kBadInput);
        return runView(*args, out, err);
    };
}

}  // namespace swept::cli
