// The files a model refers to: the patches of its bpt objects, read from
// BPT files beside the model, the outlines of its text objects, from their
// fonts, and the shapes of its svg objects, from SVG files.
#pragma once

#include <string>
#include <vector>

#include "swept/scene/swp_model.h"

namespace swept {

/// What loadModelFiles found wrong.
struct ModelFileMessages {
    std::vector<Diagnostic> errors;
    /// A font that fontconfig replaced, characters the font lacks (drawn as
    /// its .notdef glyph), an svg's open paths that an extrusion leaves out.
    std::vector<Diagnostic> warnings;
};

/// Reads what the objects name:
/// - bpt: the BPT file into `patches`;
/// - text: its font (findFont: a file or a fontconfig name) and its outlines
///   (outlineText at size=, align=, spacing=, line=) into `figure`, the
///   font file into `fontFile`;
/// - svg: the SVG file (readSvg), its element id= (or every element, one
///   figure of all their paths), times scale=, into `figure`.
/// A relative file name is taken from the folder of `modelPath` (the
/// model's own file; "" or "<stdin>" for the current folder), an absolute
/// one as it is. Files are only read, never written. Errors stand at the
/// model's place that names the file (or the text), or at the file's own
/// line and column where the file is at fault (readBpt, readSvg): a file
/// that cannot be read, a BPT file without patches, a font that cannot be
/// found or read, a text with no outline at all (only blanks), an SVG with
/// no such id or nothing drawn, an extrude whose figure has no closed path.
[[nodiscard]] ModelFileMessages loadModelFileMessages(SwpModel& model, const std::string& modelPath);

/// loadModelFileMessages without its warnings: the errors alone.
[[nodiscard]] std::vector<Diagnostic> loadModelFiles(SwpModel& model, const std::string& modelPath);

}  // namespace swept
