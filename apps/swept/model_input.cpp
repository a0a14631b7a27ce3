#include "model_input.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

#include "swept/io/printable.h"
#include "swept/io/read_file.h"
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

    ParseResult parsed = parseSwp(text, name);
    for (const Diagnostic& d : parsed.warnings) err << formatDiagnostic(d) << '\n';
    if (loaded.options.convention == Convention::Mit6837)
        for (const Diagnostic& d : parsed.extensions) err << formatDiagnostic(d) << '\n';
    for (const Diagnostic& d : parsed.errors) err << formatDiagnostic(d) << '\n';
    if (!parsed.model) {
        err << name << ": " << parsed.errors.size() << (parsed.errors.size() == 1 ? " error" : " errors")
            << "; nothing written\n";
        return std::nullopt;
    }
    loaded.model = std::move(*parsed.model);
    loaded.textBytes = text.size();
    return loaded;
}

MemoryEstimate baseEstimate(const Loaded& m) {
    MemoryEstimate estimate(kProcessBaselineBytes);
    // The text and the model parsed from it, both alive while it is parsed.
    estimate.hold({"the model", std::nullopt, saturatingAdd(m.textBytes, modelBytes(m.model))});
    return estimate;
}

void addSurfacesOneAtATime(const Loaded& m, const std::vector<std::size_t>& surfaces, MemoryEstimate& estimate) {
    for (const std::size_t i : surfaces)
        estimate.peak({labelOf(m.model.objects[i]), i, surfaceMemory(m.model, i, m.options).peak()});
}

void addObjWriter(MemoryEstimate& estimate) {
    estimate.hold({"the OBJ writer's buffer", std::nullopt, (std::uint64_t(1) << 20) + 256});
}

bool fitsBudget(const Loaded& m, const std::vector<std::size_t>& surfaces, const MemoryEstimate& estimate,
                std::ostream& err) {
    const std::vector<Diagnostic> errors = checkRunMemory(m.model, m.name, m.options, surfaces, estimate);
    for (const Diagnostic& d : errors) err << formatDiagnostic(d) << '\n';
    if (errors.empty()) return true;
    err << m.name << ": the run is too large for the memory budget; nothing written\n";
    return false;
}

std::uint64_t csvBytes(std::uint64_t rows, std::uint64_t numbers) {
    return saturatingMul(rows, saturatingAdd(21, saturatingMul(numbers, 25)));
}

namespace {

/// All of standard input, read with read(2) so that every failure has its
/// reason: a closed descriptor (`<&-`) or a directory (`< /`) is an error,
/// not an empty model. An empty file or pipe is an empty model.
std::optional<std::string> readStandardInput(std::ostream& err) {
    const auto fail = [&](const char* why) {
        err << "swept: cannot read standard input: " << why << "; nothing written\n";
        return std::nullopt;
    };
    struct stat st {};
    if (::fstat(STDIN_FILENO, &st) != 0) return fail(std::strerror(errno));
    if (S_ISDIR(st.st_mode)) return fail("it is a directory");
    std::string text;
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(STDIN_FILENO, buffer, sizeof buffer);
        if (n > 0) {
            text.append(buffer, static_cast<std::size_t>(n));
        } else if (n == 0) {
            return text;
        } else if (errno != EINTR) {
            return fail(std::strerror(errno));
        }
    }
}

}  // namespace

std::optional<Loaded> load(const ModelArgs& args, std::ostream& err) {
    if (args.model == "-") {
        const std::optional<std::string> text = readStandardInput(err);
        if (!text) return std::nullopt;
        return loadText(*text, "<stdin>", args, err);
    }
    std::error_code ec;
    if (std::filesystem::is_directory(args.model, ec)) {
        err << "swept: cannot read '" << args.model << "': it is a directory\n";
        return std::nullopt;
    }
    const Expected<std::string, ReadError> text = readFile(args.model);
    if (!text) {
        err << "swept: " << text.error().message << '\n';
        return std::nullopt;
    }
    return loadText(*text, args.model, args, err);
}

std::optional<std::size_t> findCurve(const Loaded& m, const std::string& spec, const char* command, std::ostream& err) {
    std::optional<std::size_t> index = m.model.find(spec);
    if (!index && spec.size() > 1 && spec[0] == '@') {
        std::size_t n = 0;
        const auto r = std::from_chars(spec.data() + 1, spec.data() + spec.size(), n);
        if (r.ec == std::errc() && r.ptr == spec.data() + spec.size() && n >= 1 && n <= m.model.objects.size())
            index = n - 1;
    }
    if (index && isCurve(m.model.objects[*index].kind)) return index;
    err << "swept " << command << ": " << m.name << " has no curve '" << printableText(spec) << "'; its curves:";
    std::size_t k = 0;
    for (const SwpObject& o : m.model.objects) {
        ++k;
        if (isCurve(o.kind)) err << ' ' << (o.anonymous() ? "@" + std::to_string(k) : printableText(o.name));
    }
    err << '\n';
    return std::nullopt;
}

}  // namespace swept::cli
