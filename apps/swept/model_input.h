// Reading a model for a command: parse, report, check the memory budget;
// and the outputs a command writes all at once.
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "options.h"
#include "swept/io/atomic_file.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_model.h"

namespace swept::cli {

/// A model read, parsed and checked against the memory budget.
struct Loaded {
    std::string name;  ///< as shown in messages
    SwpModel model;
    BuildOptions options;
};

/// Reads MODEL (a path, or - for standard input), parses it with the
/// command's options and checks the memory budget; diagnostics go to `err`.
std::optional<Loaded> load(const ModelArgs& args, std::ostream& err);

/// The model read from text named `name` in messages.
std::optional<Loaded> loadText(const std::string& text, const std::string& name, const ModelArgs& args,
                               std::ostream& err);

/// The curve named `spec` (a name, or @N for the N-th object of the file);
/// otherwise a message that lists the model's curves.
std::optional<std::size_t> findCurve(const Loaded& m, const std::string& spec, const char* command, std::ostream& err);

/// Files a command writes: each goes to a temporary file, and all are put in
/// place together at the end, so a failure leaves every old file as it was.
class OutputSet {
public:
    AtomicFile* open(const std::string& path, std::ostream& err) {
        files_.push_back(std::make_unique<AtomicFile>(path));
        if (!files_.back()->ok()) {
            err << "swept: " << files_.back()->error() << '\n';
            return nullptr;
        }
        return files_.back().get();
    }
    bool commitAll(std::ostream& out, std::ostream& err, bool quiet) {
        for (auto& f : files_) {
            if (!f->commit()) {
                err << "swept: " << f->error() << '\n';
                return false;
            }
            if (!quiet) out << "wrote " << f->path() << '\n';
        }
        return true;
    }

private:
    std::vector<std::unique_ptr<AtomicFile>> files_;
};

/// Writes `text` to `path` atomically ("wrote PATH" unless quiet), or to
/// `out` when path is empty; kOk, or kBadInput when writing fails.
int writeText(const std::string& text, const std::string& path, bool quiet, std::ostream& out, std::ostream& err);

}  // namespace swept::cli
