// The checks every object made from Python goes through, and long calls
// that Ctrl-C can stop.
#include <chrono>
#include <cmath>
#include <future>
#include <thread>

#include "module.h"
#include "swept/io/model_files.h"
#include "swept/scene/object_kinds.h"
#include "swept/scene/swp_format.h"
#include "swept/scene/swp_parse.h"

namespace swept::python {

void checkName(const std::string& name) {
    if (name.empty()) throw py::value_error("a name cannot be empty");
    if (name == ".") return;  // anonymous
    if (kindOfKeyword(name))
        throw py::value_error("name '" + name + "' is a keyword of the SWP format; give the object another name");
    for (const char c : name) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (u <= ' ' || u == 0x7f || c == '"' || c == '#' || c == '=' || c == '[' || c == ']')
            throw py::value_error("name '" + name +
                                  "' holds a blank, a control character or one of \" # = [ ], which a model's "
                                  "names cannot");
    }
}

std::shared_ptr<ModelHandle> checkedModel(std::vector<SwpObject> objects, const std::string& what) {
    SwpModel model;
    model.objects = std::move(objects);
    const std::string text = formatSwp(model);
    ParseResult parsed = parseSwp(text, what);
    if (!parsed.model) {
        std::string message;
        std::size_t shown = 0;
        for (const Diagnostic& d : parsed.errors) {
            if (shown++ == 5) {
                message += "\n(" + std::to_string(parsed.errors.size() - 5) + " more)";
                break;
            }
            if (!message.empty()) message += '\n';
            message += d.message;
        }
        throw py::value_error(message.empty() ? "the object is not valid" : message);
    }
    auto handle = std::make_shared<ModelHandle>();
    handle->model = std::move(*parsed.model);
    handle->file = what;
    ModelFileMessages files = loadModelFileMessages(handle->model, "");
    if (!files.errors.empty()) {
        std::string message;
        for (const Diagnostic& d : files.errors) {
            if (!message.empty()) message += '\n';
            message += d.message;
        }
        throw py::value_error(message);
    }
    handle->warnings = std::move(files.warnings);
    return handle;
}

BuildOptions buildOptions(const std::optional<double>& tolerance, const std::string& convention) {
    BuildOptions options;
    if (convention == "mit6837" || convention == "course")
        options.convention = Convention::Mit6837;
    else if (convention != "swept")
        throw py::value_error("convention must be 'swept' or 'mit6837', not '" + convention + "'");
    if (tolerance) {
        if (!(*tolerance > 0.0) || !std::isfinite(*tolerance))
            throw py::value_error("tolerance must be a positive number");
        options.tolerance = tolerance;
    }
    return options;
}

void runInterruptible(const std::function<void(const std::atomic<bool>& cancel)>& work) {
    std::atomic<bool> cancel{false};
    std::exception_ptr failure;
    bool interrupted = false;
    {
        py::gil_scoped_release release;
        std::packaged_task<void()> task([&] {
            try {
                work(cancel);
            } catch (...) {
                failure = std::current_exception();
            }
        });
        std::future<void> done = task.get_future();
        std::thread worker(std::move(task));
        while (done.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
            if (interrupted) continue;
            py::gil_scoped_acquire acquire;
            if (PyErr_CheckSignals() != 0) {
                interrupted = true;
                cancel = true;
            }
        }
        worker.join();
    }
    if (interrupted) throw py::error_already_set();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace swept::python
