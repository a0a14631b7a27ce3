#include "swept/io/model_files.h"

#include <filesystem>

#include "swept/io/bpt.h"
#include "swept/io/printable.h"
#include "swept/io/read_file.h"
#include "swept/scene/object_kinds.h"

namespace swept {

std::vector<Diagnostic> loadModelFiles(SwpModel& model, const std::string& modelPath) {
    std::vector<Diagnostic> errors;
    const std::filesystem::path folder = modelPath.empty() || modelPath == "<stdin>"
                                             ? std::filesystem::path()
                                             : std::filesystem::path(modelPath).parent_path();
    for (SwpObject& o : model.objects) {
        if (familyOf(o.kind) != KindFamily::PatchFile) continue;
        const std::filesystem::path file(o.file);
        const std::string path = (file.is_absolute() || folder.empty() ? file : folder / file).string();
        auto fail = [&](const std::string& message) {
            errors.push_back({Diagnostic::Severity::Error, modelPath, o.fileLoc, message});
        };
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec)) {
            fail("the BPT file of " + labelOf(o) + ", '" + printableText(path) + "', is a folder");
            continue;
        }
        const auto text = readFile(path);
        if (!text) {
            fail("the BPT file of " + labelOf(o) + ": " + text.error().message);
            continue;
        }
        BptResult read = readBpt(*text, path);
        if (!read.errors.empty()) {
            errors.insert(errors.end(), read.errors.begin(), read.errors.end());
            continue;
        }
        if (read.patches.empty()) {
            fail("the BPT file of " + labelOf(o) + ", '" + printableText(path) + "', has no patches");
            continue;
        }
        o.patches = std::move(read.patches);
    }
    return errors;
}

}  // namespace swept
