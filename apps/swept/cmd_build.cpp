// swept build: the named surfaces of one or more models, as mesh files.
// Several models are separate jobs, built on -j threads (build_jobs.h).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <new>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include <CLI/CLI.hpp>

#include "build_jobs.h"
#include "surface_output.h"
#include "swept/io/printable.h"
#include "swept/math/parallel.h"
#include "swept/math/saturating.h"

namespace swept::cli {

namespace {

/// A model read, with the surfaces it writes.
struct Source {
    Loaded model;
    std::vector<std::size_t> surfaces;
};

/// The objects of `s` that get a file of their own: its named surfaces, or
/// for the exact formats (STEP, IGES) every named object, curves too (those
/// with no exact form, left out when written, counted all the same).
std::vector<std::size_t> filedObjects(const Source& s, MeshFormat format) {
    if (!infoOf(format).exact) return s.surfaces;
    std::vector<std::size_t> named;
    for (std::size_t i = 0; i < s.model.model.objects.size(); ++i)
        if (!s.model.model.objects[i].anonymous()) named.push_back(i);
    return named;
}

/// False, with a message naming both, when objects of two models would be
/// written to the same file (a surface name the models share, built into
/// one folder): before anything is built or written. Models that could not
/// be read (null) are passed over.
bool distinctTargets(const std::vector<const Source*>& sources, const BuildArgs& args, MeshFormat format,
                     std::ostream& err) {
    std::map<std::string, std::pair<std::size_t, std::size_t>> owner;  // path -> (model, object)
    for (std::size_t k = 0; k < sources.size(); ++k) {
        if (!sources[k]) continue;
        const Source& s = *sources[k];
        const std::vector<std::size_t> objects = filedObjects(s, format);
        const std::optional<std::vector<std::string>> paths = perSurfacePaths(s.model, objects, args, format, err);
        if (!paths) return false;
        for (std::size_t j = 0; j < paths->size(); ++j) {
            const auto [it, fresh] = owner.emplace((*paths)[j], std::pair(k, objects[j]));
            if (fresh) continue;
            const Source& first = *sources[it->second.first];
            err << "swept build: " << labelOf(first.model.model.objects[it->second.second]) << " of "
                << printableText(first.model.name) << " and " << labelOf(s.model.model.objects[objects[j]]) << " of "
                << printableText(s.model.name) << " would both be written to '" << printableText((*paths)[j])
                << "'; rename one, or build them into different folders; nothing "
                << "written\n";
            return false;
        }
    }
    return true;
}

/// Reads model `path` and finds the surfaces it writes; nullopt (reported
/// on `err`) when it cannot be read or has none.
std::optional<Source> readSource(const BuildArgs& args, const std::string& path, std::ostream& err) {
    ModelArgs input = args.model;
    input.model = path;
    std::optional<Loaded> m = load(input, err);
    if (!m) return std::nullopt;
    std::vector<std::size_t> surfaces = namedSurfaces(m->model);
    if (surfaces.empty()) {
        err << m->name << ": the model has no named surface to write (surfaces named '.' are never written); "
            << "nothing written\n";
        return std::nullopt;
    }
    return Source{std::move(*m), std::move(surfaces)};
}

/// Bytes of a model's text and parse, held until the run ends.
std::uint64_t heldBytes(const Source& s) { return saturatingAdd(s.model.textBytes, modelBytes(s.model.model)); }

/// The estimate of building and writing `s`, with `held` bytes of models
/// read (its own among them) held throughout.
MemoryEstimate estimateOf(const Source& s, std::uint64_t held, MeshFormat format) {
    MemoryEstimate estimate = baseEstimate(s.model);
    const std::uint64_t own = heldBytes(s);
    if (held > own) estimate.hold({"the other models", std::nullopt, held - own});
    addMeshWriterMemory(s.model, s.surfaces, format, estimate);
    return estimate;
}

/// Builds the surfaces of `s` and writes their files, committed together
/// when all are written; false (reported) otherwise. No output may replace
/// one of `inputs`.
bool buildSource(const Source& s, const BuildArgs& args, const MeshOutput& output,
                 const std::vector<std::string>& inputs, std::uint64_t& triangles, std::ostream& out,
                 std::ostream& err) {
    CommandOutputs files(err);
    for (const std::string& path : inputs) files.protect(path);
    BuildArgs one = args;
    one.model.model = s.model.name == "<stdin>" ? "-" : s.model.name;
    const std::string source = one.model.model == "-" ? "standard input" : one.model.model;
    const std::optional<Written> written = writeSurfaces(s.model, s.surfaces, one, output, source, files, out, err);
    if (!written || !files.commit(out, args.model.quiet)) return false;
    triangles = written->triangles;
    return true;
}

/// What runGuarded (main.cpp) says of an exception, for one job: the job
/// fails, the others go on.
void reportException(std::ostream& err) {
    try {
        throw;
    } catch (const std::bad_alloc&) {
        err << "swept build: out of memory (the system refused memory that --max-memory allowed); nothing written\n";
    } catch (const std::length_error& e) {
        err << "swept build: a size beyond what can be allocated (" << e.what() << "); nothing written\n";
    } catch (const std::exception& e) {
        err << "swept build: internal error: " << e.what() << "; nothing written\n";
    } catch (...) {
        err << "swept build: internal error; nothing written\n";
    }
}

/// One model of several: its own messages, files and outcome.
struct Job {
    std::string path;
    JobLog log;
    std::optional<Source> source;
    std::uint64_t work = 0;  ///< its estimate beyond what every job holds
    bool ok = false;
    std::uint64_t triangles = 0;
    std::atomic<bool> ended{false};
};

/// The messages of the jobs ended, printed in the models' order as soon as
/// every model before them has ended, and the progress line on a terminal.
class Printer {
public:
    Printer(std::vector<std::unique_ptr<Job>>& jobs, bool progress, std::ostream& out, std::ostream& err)
        : jobs_(jobs), progress_(progress), out_(out), err_(err) {}

    /// Prints what is ready; redraws the progress line, at most every 100 ms.
    void tick(std::size_t done, std::uint64_t triangles) {
        bool printed = false;
        for (; next_ < jobs_.size() && jobs_[next_]->ended.load(std::memory_order_acquire); ++next_) {
            if (!printed) erase();
            printed = true;
            jobs_[next_]->log.replay(out_, err_);
        }
        // Drawn at most 10 times a second (runJobs ticks at least as often,
        // so a line taken off to print comes back within 100 ms).
        if (!progress_) return;
        const auto now = std::chrono::steady_clock::now();
        if (drawn_ && now - lastDraw_ < std::chrono::milliseconds(100)) return;
        const std::string line = progressLine(done, jobs_.size(), triangles, secondsSince(start_));
        erase();
        err_ << '\r' << line << std::flush;
        width_ = line.size();
        shown_ = drawn_ = true;
        lastDraw_ = now;
    }

    /// Takes the progress line off the terminal.
    void erase() {
        if (!shown_) return;
        err_ << '\r' << std::string(width_, ' ') << '\r' << std::flush;
        shown_ = false;
    }

    [[nodiscard]] double seconds() const { return secondsSince(start_); }

private:
    static double secondsSince(std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    }

    std::vector<std::unique_ptr<Job>>& jobs_;
    bool progress_;
    std::ostream& out_;
    std::ostream& err_;
    std::size_t next_ = 0;  ///< the first job not printed
    bool shown_ = false;    ///< the progress line is on the terminal now
    bool drawn_ = false;    ///< it has been drawn at least once
    std::size_t width_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point lastDraw_;
};

/// `swept build` of several models: each read, built and written as a job
/// of its own on `threads` threads; what concerns them all (two models
/// writing one file, the output folder) is checked before any is built.
int buildSeveral(const BuildArgs& args, const MeshOutput& output, unsigned threads, std::ostream& out,
                 std::ostream& err) {
    const std::vector<std::string>& models = args.model.models;
    std::vector<std::unique_ptr<Job>> jobs;
    for (const std::string& path : models) {
        jobs.push_back(std::make_unique<Job>());
        jobs.back()->path = path;
    }
    const bool progress = !args.model.quiet && ::isatty(STDERR_FILENO) != 0;
    Printer printer(jobs, progress, out, err);
    std::atomic<std::size_t> done{0};
    std::atomic<std::uint64_t> triangles{0};
    const auto tick = [&] { printer.tick(done.load(), triangles.load()); };
    // Each job's own threads for building a mesh: the cores shared out.
    const unsigned perJob = std::max(1u, threadCount() / std::max(1u, threads));

    // 1. Every model read, one at a time (on a thread of its own, so that
    // the progress line is drawn meanwhile), its messages kept. Reading is
    // where the files a model names are read: fonts found by fontconfig and
    // outlined by FreeType and HarfBuzz, SVG files by tinyxml2, none of which
    // this keeps to one thread at a time otherwise (ThreadSanitizer reports
    // fontconfig's lookups run at once); the builds touch none of them.
    runJobs(
        jobs.size(), 1,
        [&](std::size_t k) {
            Job& j = *jobs[k];
            const ThreadLimit limit(perJob);
            try {
                j.source = readSource(args, j.path, j.log.err());
            } catch (...) {
                j.source.reset();
                reportException(j.log.err());
            }
        },
        [&] { printer.tick(0, 0); });

    // 2. What concerns every model, before any is built: no two write one
    // file, and the folder they are written into exists.
    std::vector<const Source*> sources;
    std::uint64_t held = 0;  // the models' text and parse, all held until the end
    for (const auto& j : jobs) {
        sources.push_back(j->source ? &*j->source : nullptr);
        if (j->source) held = saturatingAdd(held, heldBytes(*j->source));
    }
    const auto stopAll = [&] {
        printer.erase();
        for (const auto& j : jobs) j->log.replay(out, err);
    };
    std::ostringstream why;  // printed after the models' own messages
    CommandOutputs folders(why);
    const bool anyRead = std::any_of(sources.begin(), sources.end(), [](const Source* s) { return s != nullptr; });
    if (anyRead) {
        if (!distinctTargets(sources, args, output.format, why) ||
            (args.prefix.empty() && !folders.makeFolders(args.output))) {
            stopAll();
            err << why.str();
            return kBadInput;
        }
    }

    // 3. The memory budget: each model alone, as for one model; then the
    // jobs that run at once together (MemoryGate).
    MemoryEstimate floorEstimate(kProcessBaselineBytes);
    floorEstimate.hold({"the models", std::nullopt, held});
    const std::uint64_t floor = floorEstimate.bytes();
    for (const auto& j : jobs) {
        if (!j->source) continue;
        const MemoryEstimate estimate = estimateOf(*j->source, held, output.format);
        if (!fitsBudget(j->source->model, j->source->surfaces, estimate, j->log.err())) {
            j->source.reset();
            continue;
        }
        j->work = estimate.bytes() > floor ? estimate.bytes() - floor : 0;
    }
    MemoryGate gate(args.model.maxMemory, floor);

    // 4. Each model built and its files written and committed, or none of
    // them; the messages printed in the models' order as they end.
    for (const auto& j : jobs)
        if (!j->source) j->ended.store(true, std::memory_order_release), ++done;
    std::vector<std::size_t> queued;
    for (std::size_t k = 0; k < jobs.size(); ++k)
        if (jobs[k]->source) queued.push_back(k);
    runJobs(
        queued.size(), threads,
        [&](std::size_t q) {
            Job& j = *jobs[queued[q]];
            const ThreadLimit limit(perJob);
            gate.acquire(j.work);
            try {
                j.ok = buildSource(*j.source, args, output, models, j.triangles, j.log.out(), j.log.err());
            } catch (...) {
                j.ok = false;
                reportException(j.log.err());
            }
            gate.release(j.work);
            j.source.reset();  // the meshes are gone; the model's parse too
            if (j.ok) triangles += j.triangles;
            ++done;
            j.ended.store(true, std::memory_order_release);
        },
        tick);
    printer.erase();

    // 5. The failures, and the run in one line.
    std::size_t failed = 0;
    for (const auto& j : jobs) failed += j->ok ? 0 : 1;
    if (failed > 0) {
        err << "swept build: " << failed << " of " << jobs.size() << " models failed:\n";
        for (const auto& j : jobs)
            if (!j->ok) err << "  " << printableText(j->path) << ": " << j->log.reason() << '\n';
    }
    if (!args.model.quiet) err << summaryLine(jobs.size(), failed, triangles.load(), printer.seconds()) << '\n';
    if (failed < jobs.size()) folders.keepFolders();
    return failed == 0 ? kOk : kBadInput;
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
    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    if (args.jobsGiven) {
        const std::optional<long long> n = readWhole(args.jobsText, 1, 4096);
        if (!n) {
            err << "swept build: -j " << printableText(args.jobsText)
                << ": give the number of models to build at once, 1 to 4096\n";
            return kBadUsage;
        }
        threads = static_cast<unsigned>(*n);
    }
    const std::optional<MeshOutput> output = resolveMeshOutput(args, err);
    if (!output) return kBadUsage;
    const std::vector<std::string>& models = args.model.models;
    if (models.size() > 1 && !writesOneFilePerSurface(args)) {
        err << "swept build: " << models.size() << " models need a file per surface: -o DIR/ or --prefix PREFIX\n";
        return kBadUsage;
    }
    if (models.size() > 1) return buildSeveral(args, *output, threads, out, err);

    // One model: read, held to the budget, built and written, as it goes.
    const std::optional<Source> s = readSource(args, models.at(0), err);
    if (!s) return kBadInput;
    if (!fitsBudget(s->model, s->surfaces, estimateOf(*s, heldBytes(*s), output->format), err)) return kBadInput;
    std::uint64_t triangles = 0;
    return buildSource(*s, args, *output, models, triangles, out, err) ? kOk : kBadInput;
}

}  // namespace

RunCommand setUpBuild(CLI::App& cmd) {
    auto args = withModelOptions<BuildArgs>(cmd, kAllModelOptions | kSeveralModels);
    addMeshOutputOptions(cmd, *args);
    cmd.add_option("-j,--jobs", args->jobsText,
                   "build N models at once, each on its own thread (default: one per core); each model's files are "
                   "written, or not, on their own")
        ->each([args](const std::string&) { args->jobsGiven = true; });
    return modelCommand(args, runBuild);
}

}  // namespace swept::cli
