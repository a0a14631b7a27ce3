#include "model_input.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "swept/io/model_files.h"
#include "swept/io/obj.h"
#include "swept/io/printable.h"
#include "swept/math/saturating.h"
#include "swept/scene/swp_parse.h"

namespace swept::cli {

std::optional<Loaded> loadText(const std::string& text, const std::string& name, const ModelArgs& args,
                               std::ostream& err) {
    Loaded loaded;
    loaded.name = name;
    if (args.compat == "mit6837") loaded.options.convention = Convention::Mit6837;
    if (!args.frames.empty()) loaded.options.frames = parseFrameMode(args.frames);
    loaded.options.maxMemoryBytes = args.maxMemory;
    loaded.options.tolerance = args.tolerance;

    const auto started = std::chrono::steady_clock::now();
    ParseResult parsed = parseSwp(text, name);
    const double parseSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    // One list in the order of the file (errors, warnings and, under
    // --compat, the extensions used), as a compiler prints them; -q keeps
    // only the errors.
    std::vector<Diagnostic> shown = parsed.errors;
    if (!args.quiet) {
        shown.insert(shown.end(), parsed.warnings.begin(), parsed.warnings.end());
        if (loaded.options.convention == Convention::Mit6837)
            shown.insert(shown.end(), parsed.extensions.begin(), parsed.extensions.end());
    }
    std::stable_sort(shown.begin(), shown.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return std::pair(a.loc.line, a.loc.column) < std::pair(b.loc.line, b.loc.column);
    });
    for (const Diagnostic& d : shown) err << formatDiagnostic(d) << '\n';
    if (!parsed.model) {
        err << name << ": " << parsed.errors.size() << (parsed.errors.size() == 1 ? " error" : " errors")
            << "; nothing written\n";
        return std::nullopt;
    }
    loaded.model = std::move(*parsed.model);
    // The files it refers to (bpt objects' patches, fonts, SVG files).
    const ModelFileMessages files = loadModelFileMessages(loaded.model, name);
    const std::vector<Diagnostic>& fileErrors = files.errors;
    for (const Diagnostic& d : fileErrors) err << formatDiagnostic(d) << '\n';
    if (!args.quiet)
        for (const Diagnostic& d : files.warnings) err << formatDiagnostic(d) << '\n';
    if (!fileErrors.empty()) {
        err << name << ": " << fileErrors.size() << (fileErrors.size() == 1 ? " error" : " errors")
            << "; nothing written\n";
        return std::nullopt;
    }
    loaded.textBytes = text.size();
    if (console().verbose) {
        std::size_t curves = 0;
        for (const SwpObject& o : loaded.model.objects) curves += isSurface(o.kind) ? 0 : 1;
        verboseNote(err, "read " + printableText(name) + ": " + bytesText(loaded.textBytes) + ", " +
                             std::to_string(curves) + (curves == 1 ? " curve, " : " curves, ") +
                             std::to_string(loaded.model.objects.size() - curves) +
                             (loaded.model.objects.size() - curves == 1 ? " surface" : " surfaces") + ", parsed in " +
                             secondsText(parseSeconds));
    }
    return loaded;
}

MemoryEstimate baseEstimate(const Loaded& m) {
    MemoryEstimate estimate(kProcessBaselineBytes);
    // The text and the model parsed from it, both alive while it is parsed.
    estimate.hold({"the model", std::nullopt, saturatingAdd(m.textBytes, modelBytes(m.model))});
    return estimate;
}

void addSurfacesOneAtATime(const Loaded& m, const std::vector<std::size_t>& surfaces, MemoryEstimate& estimate,
                           bool searched) {
    for (const std::size_t i : surfaces) {
        const SurfaceMemory memory = surfaceMemory(m.model, i, m.options);
        estimate.peak({labelOf(m.model.objects[i]), i, searched ? memory.peakWhenSearched() : memory.peak()});
    }
}

void addObjWriter(MemoryEstimate& estimate) {
    estimate.hold({"the OBJ writer's buffers", std::nullopt, objWriterBufferBytes()});
}

bool fitsBudget(const Loaded& m, const std::vector<std::size_t>& surfaces, const MemoryEstimate& estimate,
                std::ostream& err) {
    const std::vector<Diagnostic> errors = checkRunMemory(m.model, m.name, m.options, surfaces, estimate);
    for (const Diagnostic& d : errors) err << formatDiagnostic(d) << '\n';
    verboseNote(err, "memory: about " + bytesText(estimate.bytes()) + " at the peak, estimated, of a budget of " +
                         bytesText(m.options.maxMemoryBytes) + " (--max-memory)");
    if (errors.empty()) return true;
    err << m.name << ": the run is too large for the memory budget; nothing written\n";
    return false;
}

std::uint64_t csvBytes(std::uint64_t rows, std::uint64_t numbers) {
    return saturatingMul(rows, saturatingAdd(21, saturatingMul(numbers, 25)));
}

namespace {

/// All of an open descriptor, read with read(2) so that every failure has
/// its reason: a closed descriptor (`<&-`) or a directory (`< /`) is an
/// error, not an empty model. An empty file or pipe is an empty model.
/// `what` names the input in messages ("standard input", "'m.swp'").
std::optional<std::string> readDescriptor(int fd, const std::string& what, std::ostream& err) {
    const auto fail = [&](const char* why) {
        err << "swept: cannot read " << what << ": " << why << "; nothing written\n";
        return std::nullopt;
    };
    struct stat st {};
    if (::fstat(fd, &st) != 0) return fail(std::strerror(errno));
    if (S_ISDIR(st.st_mode)) return fail("it is a directory");
    std::string text;
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n > 0) {
            text.append(buffer, static_cast<std::size_t>(n));
        } else if (n == 0) {
            return text;
        } else if (errno != EINTR) {
            return fail(std::strerror(errno));
        }
    }
}

/// An open file descriptor, closed at the end of its scope.
struct Descriptor {
    int fd;
    explicit Descriptor(int d) : fd(d) {}
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

int openForReading(const std::string& path) {
    int fd = -1;
    do fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    while (fd < 0 && errno == EINTR);
    return fd;
}

}  // namespace

bool canOpen(const std::string& path, std::ostream& err) {
    const Descriptor file(openForReading(path));
    if (file.fd < 0) {
        err << "swept: cannot open '" << printableText(path) << "': " << std::strerror(errno) << '\n';
        return false;
    }
    struct stat st {};
    if (::fstat(file.fd, &st) == 0 && S_ISDIR(st.st_mode)) {
        err << "swept: cannot read '" << printableText(path) << "': it is a directory\n";
        return false;
    }
    return true;
}

std::optional<Loaded> load(const ModelArgs& args, std::ostream& err) {
    if (args.model == "-") {
        const std::optional<std::string> text = readDescriptor(STDIN_FILENO, "standard input", err);
        if (!text) return std::nullopt;
        return loadText(*text, "<stdin>", args, err);
    }
    const Descriptor file(openForReading(args.model));
    if (file.fd < 0) {
        err << "swept: cannot open '" << printableText(args.model) << "': " << std::strerror(errno) << '\n';
        return std::nullopt;
    }
    const std::optional<std::string> text = readDescriptor(file.fd, "'" + printableText(args.model) + "'", err);
    if (!text) return std::nullopt;
    return loadText(*text, args.model, args, err);
}

std::size_t curveNumber(const SwpModel& model, std::size_t index) {
    std::size_t n = 0;
    for (std::size_t i = 0; i <= index && i < model.objects.size(); ++i) n += isCurve(model.objects[i].kind) ? 1 : 0;
    return n;
}

std::optional<std::size_t> findCurve(const Loaded& m, const std::string& spec, const char* command, std::ostream& err) {
    std::vector<std::size_t> curves;
    for (std::size_t i = 0; i < m.model.objects.size(); ++i)
        if (isCurve(m.model.objects[i].kind)) curves.push_back(i);
    std::optional<std::size_t> index = m.model.find(spec);
    const bool numbered = !index && spec.size() > 1 && spec[0] == '@';
    if (numbered) {
        // @N: the N-th curve of the file, counting curves only, from 1.
        const std::optional<long long> n = readWhole(spec.substr(1), 1, static_cast<long long>(curves.size()));
        if (n) return curves[static_cast<std::size_t>(*n - 1)];
    }
    if (index && isCurve(m.model.objects[*index].kind)) return index;
    err << "swept " << command << ": " << m.name << " has no curve '" << printableText(spec) << "'";
    if (index)
        err << " (" << labelOf(m.model.objects[*index])
            << (isFigure(m.model.objects[*index].kind) ? " is a figure of several paths" : " is a surface") << ")";
    if (curves.empty()) {
        err << "; it has no curves\n";
        return std::nullopt;
    }
    err << "; it has " << curves.size() << (curves.size() == 1 ? " curve" : " curves");
    if (numbered) err << " (@N counts them from 1: @1 to @" << curves.size() << ")";
    err << "; its curves:";
    for (const std::size_t i : curves) {
        const SwpObject& o = m.model.objects[i];
        err << ' ' << (o.anonymous() ? "@" + std::to_string(curveNumber(m.model, i)) : printableText(o.name));
    }
    err << '\n';
    return std::nullopt;
}

}  // namespace swept::cli
