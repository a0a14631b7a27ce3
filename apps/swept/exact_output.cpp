#include "exact_output.h"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <ostream>
#include <vector>

#include "swept/io/iges.h"
#include "swept/io/printable.h"
#include "swept/io/step.h"
#include "swept/math/number_text.h"
#include "swept/scene/exact_form.h"

namespace swept::cli {

namespace {

/// "exact NURBS curve, degree 3, 7 control points": what a form holds.
std::string exactText(const ExactForm& form) {
    if (form.curves.size() == 1) {
        const Nurbs& c = form.curves[0];
        return "exact NURBS curve, degree " + std::to_string(c.degree) + ", " + std::to_string(c.points.size()) +
               " control points" + (weightsAreEqual(c.weights) ? "" : ", rational");
    }
    if (form.surfaces.size() == 1) {
        const NurbsSurface& s = form.surfaces[0];
        return "exact NURBS surface, degrees " + std::to_string(s.degreeU) + " x " + std::to_string(s.degreeV) + ", " +
               std::to_string(s.countU()) + " x " + std::to_string(s.countV()) + " control points" +
               (weightsAreEqual(s.weights) ? "" : ", rational");
    }
    return std::to_string(form.surfaces.size()) + " exact NURBS surfaces";
}

std::string formText(const ExactForm& form) {
    if (!form.approximated()) return exactText(form);
    std::string text = exactText(form);
    text.erase(0, 6);  // "exact NURBS ..." -> "NURBS ..."
    return text + ", approximated within " + threeDigits(form.tolerance) + " (largest deviation measured " +
           threeDigits(form.deviation) + ")";
}

}  // namespace

std::string writingTime(bool iso) {
    std::time_t t = std::time(nullptr);
    if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch && *epoch) {
        char* end = nullptr;
        const long long v = std::strtoll(epoch, &end, 10);
        if (end && *end == '\0' && v >= 0) t = static_cast<std::time_t>(v);
    }
    std::tm utc{};
    gmtime_r(&t, &utc);
    char text[32];
    std::strftime(text, sizeof text, iso ? "%Y-%m-%dT%H:%M:%S" : "%Y%m%d.%H%M%S", &utc);
    return text;
}

std::optional<Written> writeExactForms(const Loaded& m, const BuildArgs& args, const MeshOutput& output,
                                       const std::string& source, CommandOutputs& files, std::ostream& out,
                                       std::ostream& err) {
    const bool toStdout = args.prefix.empty() && args.output == "-";
    std::ostream& report = toStdout ? err : out;
    const bool quiet = args.model.quiet;
    const bool step = output.format == MeshFormat::Step;
    const char* format = step ? "STEP" : "IGES";

    // Every named object's form (sweeps and screws approximated within their
    // tolerance, by default 1e-6 of the model's size), reported as it is found.
    std::vector<ExactForm> found = namedExactForms(m.model, m.options);
    std::vector<ExactForm> forms;
    std::vector<std::size_t> objects;
    std::string leftOut, notIncluded, approximations;
    Written written;
    for (std::size_t i = 0; i < m.model.objects.size(); ++i) {
        const SwpObject& o = m.model.objects[i];
        if (o.anonymous()) continue;
        ExactForm form = std::move(found[i]);
        if (!form.exists()) {
            report << m.name << ": " << labelOf(o) << ": warning: no exact form: " << form.none << "; left out of the "
                   << format << " file\n";
            leftOut += (leftOut.empty() ? "" : ", ") + labelOf(o);
            continue;
        }
        if (form.approximated()) {
            // Said on standard error, and in the file in its own unit.
            err << m.name << ": " << labelOf(o) << ": note: no exact NURBS form; approximated within "
                << threeDigits(form.tolerance) << " (largest deviation measured " << threeDigits(form.deviation)
                << "; --tolerance sets it)\n";
            const std::string unit(nameOf(output.file.unit));
            approximations += (approximations.empty() ? "" : ", ") + labelOf(o) + " within " +
                              threeDigits(form.tolerance * output.scale) + " " + unit + " (largest deviation " +
                              threeDigits(form.deviation * output.scale) + " " + unit + ")";
        }
        if (!quiet) report << m.name << ": " << labelOf(o) << ": " << formText(form);
        if (!form.omitted.empty()) {
            if (!quiet) report << " (without " << form.omitted << ")";
            notIncluded += (notIncluded.empty() ? "" : ", ") + form.omitted + " of " + labelOf(o);
        }
        if (!quiet) report << '\n';
        orientForExport(form, output.drawnUp, output.up, output.scale);
        written.surfaces += form.surfaces.size();
        forms.push_back(std::move(form));
        objects.push_back(i);
    }
    if (forms.empty()) {
        err << m.name << ": no named object has an exact form to write as " << format << "; nothing written\n";
        return std::nullopt;
    }
    std::string description = "swept: exact geometry of " + source;
    if (!approximations.empty()) description += "; approximated by NURBS surfaces: " + approximations;
    if (!leftOut.empty()) description += "; left out, having no NURBS form: " + leftOut;
    if (!notIncluded.empty()) description += "; not included: " + notIncluded;

    // The product: the model's file name without its folder and extension.
    const std::size_t folder = m.name.find_last_of('/');
    std::string modelName = m.name.substr(folder == std::string::npos ? 0 : folder + 1);
    if (const std::size_t dot = modelName.find_last_of('.'); dot != std::string::npos && dot > 0) modelName.resize(dot);
    const auto writeOne = [&](std::ostream& stream, Span<const ExactForm> some, const std::string& path) {
        const std::size_t slash = path.find_last_of('/');
        const std::string fileName = path == "-" ? "" : path.substr(slash == std::string::npos ? 0 : slash + 1);
        if (step) {
            StepOptions o;
            o.unit = output.file.unit;
            o.description = description;
            o.fileName = fileName;
            o.timeStamp = writingTime(true);
            o.productName = some.size() == 1 && !some[0].name.empty() ? some[0].name : modelName;
            writeStep(stream, some, o);
        } else {
            IgesOptions o;
            o.unit = output.file.unit;
            o.description = description;
            o.fileName = fileName;
            o.timeStamp = writingTime(false);
            writeIges(stream, some, o);
        }
    };

    if (writesOneFilePerSurface(args)) {
        // A file per object, every target checked before the first is written.
        std::vector<std::size_t> named;
        for (std::size_t i : objects) named.push_back(i);
        const std::optional<std::vector<std::string>> paths = perSurfacePaths(m, named, args, output.format, err);
        if (!paths) return std::nullopt;
        if (args.prefix.empty() && !files.makeFolders(args.output)) return std::nullopt;
        std::vector<std::size_t> indices;
        for (const std::string& path : *paths) {
            const std::optional<std::size_t> index = files.add(path);
            if (!index) return std::nullopt;
            indices.push_back(*index);
        }
        for (std::size_t k = 0; k < forms.size(); ++k)
            if (!files.write(indices[k], [&](std::ostream& file) {
                    writeOne(file, Span<const ExactForm>(&forms[k], 1), (*paths)[k]);
                }))
                return std::nullopt;
        return written;
    }
    if (toStdout) {
        writeOne(out, forms, "-");
        return written;
    }
    const std::optional<std::size_t> index = files.add(args.output);
    if (!index || !files.write(*index, [&](std::ostream& file) { writeOne(file, forms, args.output); }))
        return std::nullopt;
    return written;
}

}  // namespace swept::cli
