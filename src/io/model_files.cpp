#include "swept/io/model_files.h"

#include <filesystem>

#include "swept/io/bpt.h"
#include "swept/io/font.h"
#include "swept/io/printable.h"
#include "swept/io/read_file.h"
#include "swept/io/svg_read.h"
#include "swept/math/edit_distance.h"
#include "swept/scene/object_kinds.h"

namespace swept {

namespace {

/// The id closest to `id` within 2 edits, for a "did you mean" hint; only
/// short ids are compared.
std::optional<std::string_view> closestId(std::string_view id, const std::vector<std::string_view>& ids) {
    std::optional<std::string_view> best;
    std::size_t bestDistance = 3;
    if (id.size() > 64) return best;
    for (const std::string_view candidate : ids) {
        if (candidate.size() > 64) continue;
        const std::size_t d = editDistance(id, candidate);
        if (d < bestDistance) {
            bestDistance = d;
            best = candidate;
        }
    }
    return best;
}

/// Every control point of the figure's pieces times s (weights unchanged).
void scaleFigure(Figure& figure, double s) {
    for (FigurePath& path : figure.paths)
        for (BezierPiece& piece : path.chain.pieces)
            for (Point3& p : piece.cp) p *= s;
}

class Loader {
public:
    Loader(const std::string& modelPath)
        : modelPath_(modelPath),
          folder_(modelPath.empty() || modelPath == "<stdin>" ? std::filesystem::path()
                                                              : std::filesystem::path(modelPath).parent_path()) {}

    ModelFileMessages run(SwpModel& model) {
        for (SwpObject& o : model.objects) {
            switch (familyOf(o.kind)) {
                case KindFamily::PatchFile:
                    loadBpt(o);
                    break;
                case KindFamily::TextFigure:
                    loadText(o);
                    break;
                case KindFamily::SvgFigure:
                    loadSvg(o);
                    break;
                default:
                    break;
            }
        }
        checkExtrusions(model);
        return std::move(out_);
    }

private:
    void error(const SourceLoc& loc, std::string message) {
        out_.errors.push_back({Diagnostic::Severity::Error, modelPath_, loc, std::move(message)});
    }
    void warning(const SourceLoc& loc, std::string message) {
        out_.warnings.push_back({Diagnostic::Severity::Warning, modelPath_, loc, std::move(message)});
    }

    [[nodiscard]] std::string pathOf(const std::string& name) const {
        const std::filesystem::path file(name);
        return (file.is_absolute() || folder_.empty() ? file : folder_ / file).string();
    }

    /// The text of the file an object names, or nullopt after an error.
    std::optional<std::string> read(const SwpObject& o, const std::string& path, const char* what) {
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec)) {
            error(o.fileLoc, std::string(what) + " of " + labelOf(o) + ", '" + printableText(path) + "', is a folder");
            return std::nullopt;
        }
        auto text = readFile(path);
        if (!text) {
            error(o.fileLoc, std::string(what) + " of " + labelOf(o) + ": " + text.error().message);
            return std::nullopt;
        }
        return std::move(*text);
    }

    void loadBpt(SwpObject& o) {
        const std::string path = pathOf(o.file);
        const auto text = read(o, path, "the BPT file");
        if (!text) return;
        BptResult bpt = readBpt(*text, path);
        if (!bpt.errors.empty()) {
            out_.errors.insert(out_.errors.end(), bpt.errors.begin(), bpt.errors.end());
            return;
        }
        if (bpt.patches.empty()) {
            error(o.fileLoc, "the BPT file of " + labelOf(o) + ", '" + printableText(path) + "', has no patches");
            return;
        }
        o.patches = std::move(bpt.patches);
    }

    void loadText(SwpObject& o) {
        // A font file is named relative to the model, as other files are;
        // anything else is a fontconfig name.
        std::string font = o.font;
        std::error_code ec;
        if (!folder_.empty() && !std::filesystem::path(font).is_absolute() &&
            std::filesystem::exists(folder_ / font, ec))
            font = (folder_ / font).string();
        const Expected<FontFile> found = findFont(font);
        if (!found) {
            error(o.textLoc, "the font of " + labelOf(o) + ": " + found.error().message);
            return;
        }
        for (const std::string& w : found->warnings) warning(o.textLoc, labelOf(o) + ": " + w);
        TextOptions options;
        options.size = o.size;
        options.align = o.align == TextAlign::Center  ? TextOptions::Align::Center
                        : o.align == TextAlign::Right ? TextOptions::Align::Right
                                                      : TextOptions::Align::Left;
        options.spacing = o.spacing;
        options.lineSpacing = o.lineSpacing;
        Expected<TextOutline> outline = outlineText(o.text, found->path, options);
        if (!outline) {
            error(o.textLoc, "the text of " + labelOf(o) + ": " + outline.error().message);
            return;
        }
        if (!outline->missing.empty()) {
            std::string list;
            for (const std::string& m : outline->missing) list += (list.empty() ? "" : ", ") + m;
            warning(o.textLoc, labelOf(o) + ": the font " + printableText(found->path) + " has no glyph for " + list +
                                   "; drawn as the font's .notdef glyph");
        }
        if (outline->figure.paths.empty()) {
            error(o.textLoc, "the text of " + labelOf(o) + " has no outline in " + printableText(found->path) +
                                 " (only blanks?); there is nothing to build from it");
            return;
        }
        o.figure = std::move(outline->figure);
        o.fontFile = found->path;
        o.glyphs = outline->glyphs;
    }

    void loadSvg(SwpObject& o) {
        const std::string path = pathOf(o.file);
        const auto text = read(o, path, "the SVG file");
        if (!text) return;
        SvgRead svg = readSvg(*text, path);
        out_.warnings.insert(out_.warnings.end(), svg.warnings.begin(), svg.warnings.end());
        if (!svg.errors.empty()) {
            out_.errors.insert(out_.errors.end(), svg.errors.begin(), svg.errors.end());
            return;
        }
        Figure figure;
        if (!o.id.empty()) {
            std::vector<std::string_view> ids;
            for (Figure& f : svg.figures) {
                if (!f.name.empty()) ids.push_back(f.name);
                if (f.name == o.id && figure.paths.empty()) figure = std::move(f);
            }
            if (figure.name != o.id) {
                std::string message = "the SVG file of " + labelOf(o) + ", '" + printableText(path) +
                                      "', draws no element with id '" + printableText(o.id) + "'";
                if (const auto suggestion = closestId(o.id, ids))
                    message += " (did you mean '" + printableText(std::string(*suggestion)) + "'?)";
                else if (ids.empty())
                    message += " (its elements have no ids)";
                error(o.fileLoc, message);
                return;
            }
        } else {
            // Every element: one figure. Its rule is theirs where they agree.
            bool evenOdd = false, nonZero = false;
            for (Figure& f : svg.figures) {
                if (f.paths.empty()) continue;
                (f.rule == FillRule::EvenOdd ? evenOdd : nonZero) = true;
                for (FigurePath& p : f.paths) figure.paths.push_back(std::move(p));
            }
            figure.rule = evenOdd ? FillRule::EvenOdd : FillRule::NonZero;
            if (evenOdd && nonZero)
                warning(o.fileLoc, labelOf(o) +
                                       ": its elements fill by both rules, nonzero and evenodd; they are "
                                       "taken together under evenodd (pick one with id=)");
        }
        if (figure.paths.empty()) {
            error(o.fileLoc, "the SVG file of " + labelOf(o) + ", '" + printableText(path) + "', draws nothing" +
                                 (o.id.empty() ? "" : " in element '" + printableText(o.id) + "'"));
            return;
        }
        if (!o.scale.empty()) scaleFigure(figure, o.scale.front());
        o.figure = std::move(figure);
    }

    /// An extrusion takes the closed paths of its figures: open ones are
    /// left out, with a warning, and a figure with none is an error.
    void checkExtrusions(const SwpModel& model) {
        for (const SwpObject& o : model.objects) {
            if (familyOf(o.kind) != KindFamily::Extruded) continue;
            for (const NameRef& ref : o.sections) {
                const SwpObject& figure = model.objects[ref.object];
                if (!isFigure(figure.kind) || figure.figure.paths.empty()) continue;  // unread: reported
                std::size_t open = 0;
                for (const FigurePath& p : figure.figure.paths) open += p.closed ? 0 : 1;
                if (open == figure.figure.paths.size())
                    error(ref.loc, "the contour " + labelOf(figure) + " of " + labelOf(o) +
                                       " has no closed path; an extrusion's contours must be closed");
                else if (open > 0)
                    warning(ref.loc, labelOf(o) + " leaves out the " + std::to_string(open) + " open path" +
                                         (open == 1 ? "" : "s") + " of " + labelOf(figure) +
                                         "; only closed paths bound a region");
            }
        }
    }

    const std::string& modelPath_;
    std::filesystem::path folder_;
    ModelFileMessages out_;
};

}  // namespace

ModelFileMessages loadModelFileMessages(SwpModel& model, const std::string& modelPath) {
    return Loader(modelPath).run(model);
}

std::vector<Diagnostic> loadModelFiles(SwpModel& model, const std::string& modelPath) {
    return loadModelFileMessages(model, modelPath).errors;
}

}  // namespace swept
