// outlineText: HarfBuzz shapes, FreeType gives each glyph's points in font
// units, and the points become Bézier pieces without rounding.
#include "swept/io/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include <hb.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "glyph_contour.h"
#include "owned_handle.h"

namespace swept {

namespace {

// FreeType's words for its error codes, as fterrors.h documents building
// the table (FT_Error_String is empty unless FreeType was built with
// FT_CONFIG_OPTION_ERROR_STRINGS).
struct FreeTypeError {
    int code;
    const char* message;
};
// clang-format off
#undef FTERRORS_H_
#define FT_ERRORDEF(e, v, s) {e, s},
#define FT_ERROR_START_LIST {
#define FT_ERROR_END_LIST {0, nullptr}};
const FreeTypeError kFreeTypeErrors[] =
#include FT_ERRORS_H

std::string freetypeReason(FT_Error error) {
    for (const FreeTypeError& e : kFreeTypeErrors)
        if (e.message != nullptr && e.code == error) return e.message;
    return "FreeType error " + std::to_string(error);
}
// clang-format on

/// The loaded glyph's contours, placed, appended to the outline; false if
/// one is malformed.
bool appendContours(const FT_Outline& outline, const GlyphPlacement& place, TextOutline& text) {
    std::size_t first = 0;
    const auto contourCount = static_cast<std::size_t>(outline.n_contours);
    for (std::size_t c = 0; c < contourCount; ++c) {
        const auto last = static_cast<std::size_t>(outline.contours[c]);
        std::vector<OutlinePoint> points;
        for (std::size_t k = first; k <= last; ++k) {
            const int tag = FT_CURVE_TAG(outline.tags[k]);
            const OutlinePoint::Kind kind = tag == FT_CURVE_TAG_ON      ? OutlinePoint::Kind::On
                                            : tag == FT_CURVE_TAG_CUBIC ? OutlinePoint::Kind::Cubic
                                                                        : OutlinePoint::Kind::Conic;
            points.push_back(
                {static_cast<double>(outline.points[k].x), static_cast<double>(outline.points[k].y), kind});
        }
        first = last + 1;
        std::optional<BezierChain> chain = contourChain(points, place);
        if (!chain) return false;
        if (chain->pieces.empty()) continue;  // a lone point: an anchor, not a contour
        for (const BezierPiece& piece : chain->pieces)
            ++text.segmentsByDegree[static_cast<std::size_t>(piece.degree())];
        text.figure.paths.push_back({std::move(*chain), true});
    }
    return true;
}

/// The character at byte `at` of UTF-8 text, as "U+4E2D 中"; U+FFFD for a
/// byte that does not start a well-formed sequence.
std::string characterAt(std::string_view text, std::size_t at) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(k < text.size() ? text[k] : 0); };
    const unsigned char b0 = byte(at);
    std::size_t length = b0 < 0x80                 ? 1
                         : b0 >= 0xC2 && b0 < 0xE0 ? 2
                         : b0 >= 0xE0 && b0 < 0xF0 ? 3
                         : b0 >= 0xF0 && b0 < 0xF5 ? 4
                                                   : 0;
    std::uint32_t code = length == 1 ? b0 : length == 2 ? b0 & 0x1Fu : length == 3 ? b0 & 0x0Fu : b0 & 0x07u;
    for (std::size_t k = 1; k < length; ++k) {
        if ((byte(at + k) & 0xC0) != 0x80) length = 0;
        code = (code << 6) | (byte(at + k) & 0x3Fu);
    }
    const bool valid = length > 0 && code <= 0x10FFFF && !(code >= 0xD800 && code <= 0xDFFF) &&
                       !(length == 3 && code < 0x800) && !(length == 4 && code < 0x10000);
    if (!valid) return "U+FFFD \xEF\xBF\xBD";
    char hex[16];
    std::snprintf(hex, sizeof hex, "U+%04X ", static_cast<unsigned>(code));
    return hex + std::string(text.substr(at, length));
}

/// The text's lines: split at '\n', a '\r' before it dropped.
std::vector<std::string_view> linesOf(std::string_view text) {
    std::vector<std::string_view> lines;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = text.find('\n', start);
        std::string_view line =
            text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
        if (end != std::string_view::npos && !line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back(line);
        if (end == std::string_view::npos) return lines;
        start = end + 1;
    }
}

}  // namespace

Expected<TextOutline> outlineText(std::string_view utf8, const std::string& fontFile, const TextOptions& options) {
    const std::string inFont = "font '" + fontFile + "'";
    if (utf8.empty()) return Error{"cannot outline text in " + inFont + ": the text is empty"};
    if (!std::isfinite(options.size) || options.size <= 0.0)
        return Error{"cannot outline text in " + inFont + ": the size must be a positive number, found " +
                     std::to_string(options.size)};
    if (!std::isfinite(options.spacing) || !std::isfinite(options.lineSpacing))
        return Error{"cannot outline text in " + inFont + ": spacing and line spacing must be finite numbers"};
    std::error_code ec;
    if (!std::filesystem::is_regular_file(fontFile, ec))
        return Error{"cannot read " + inFont + ": " +
                     (std::filesystem::exists(fontFile, ec) ? std::string("not a regular file")
                                                            : std::string("No such file or directory"))};

    OwnedHandle<FT_Library, FT_Done_FreeType> library;
    if (const FT_Error e = FT_Init_FreeType(library.out()); e != 0)
        return Error{"cannot read " + inFont + ": FreeType failed to start: " + freetypeReason(e)};
    OwnedHandle<FT_Face, FT_Done_Face> ftFace;
    if (const FT_Error e = FT_New_Face(library.get(), fontFile.c_str(), 0, ftFace.out()); e != 0)
        return Error{"cannot read " + inFont + ": FreeType: " + freetypeReason(e)};
    const FT_Face face = ftFace.get();
    const double unitsPerEm = face->units_per_EM;
    if (unitsPerEm <= 0.0 || !FT_IS_SCALABLE(face))
        return Error{"cannot read " + inFont + ": it has no outlines (a bitmap font)"};

    const OwnedHandle<hb_blob_t*, hb_blob_destroy> blob(hb_blob_create_from_file_or_fail(fontFile.c_str()));
    if (blob.get() == nullptr) return Error{"cannot read " + inFont + ": HarfBuzz could not open it"};
    const OwnedHandle<hb_face_t*, hb_face_destroy> hbFace(hb_face_create(blob.get(), 0));
    const OwnedHandle<hb_font_t*, hb_font_destroy> font(hb_font_create(hbFace.get()));
    // Scaled to units per em, HarfBuzz's positions are in font units.
    hb_font_set_scale(font.get(), static_cast<int>(unitsPerEm), static_cast<int>(unitsPerEm));
    const OwnedHandle<hb_buffer_t*, hb_buffer_destroy> bufferOwner(hb_buffer_create());
    hb_buffer_t* const buffer = bufferOwner.get();
    if (!hb_buffer_allocation_successful(buffer)) return Error{"cannot shape text in " + inFont + ": out of memory"};

    TextOutline text;
    text.figure.name = std::string(utf8);
    const double scale = options.size / unitsPerEm;
    const double spacing = options.spacing * unitsPerEm;
    const std::vector<std::string_view> lines = linesOf(utf8);
    for (std::size_t l = 0; l < lines.size(); ++l) {
        const std::string_view line = lines[l];
        if (line.size() > static_cast<std::size_t>(INT_MAX / 2))
            return Error{"cannot shape text in " + inFont + ": a line is too long"};
        hb_buffer_clear_contents(buffer);
        hb_buffer_add_utf8(buffer, line.data(), static_cast<int>(line.size()), 0, static_cast<int>(line.size()));
        if (!options.language.empty())
            hb_buffer_set_language(buffer, hb_language_from_string(options.language.c_str(), -1));
        hb_buffer_guess_segment_properties(buffer);
        hb_shape(font.get(), buffer, nullptr, 0);
        unsigned count = 0;
        const hb_glyph_info_t* glyphs = hb_buffer_get_glyph_infos(buffer, &count);
        const hb_glyph_position_t* positions = hb_buffer_get_glyph_positions(buffer, &count);

        double width = count > 0 ? spacing * (count - 1) : 0.0;
        for (unsigned k = 0; k < count; ++k) width += positions[k].x_advance;
        text.lineWidths.push_back(width * scale);
        double pen = options.align == TextOptions::Align::Left     ? 0.0
                     : options.align == TextOptions::Align::Center ? -width * 0.5
                                                                   : -width;
        const double baseline = -static_cast<double>(l) * options.lineSpacing * unitsPerEm;
        for (unsigned k = 0; k < count; ++k) {
            if (k > 0) pen += spacing;
            const hb_codepoint_t glyph = glyphs[k].codepoint;
            if (glyph == 0) {
                std::string c = characterAt(line, glyphs[k].cluster);
                if (std::find(text.missing.begin(), text.missing.end(), c) == text.missing.end())
                    text.missing.push_back(std::move(c));
            }
            const std::string which = "glyph " + std::to_string(glyph) + " of " + inFont;
            if (const FT_Error e =
                    FT_Load_Glyph(face, glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP);
                e != 0)
                return Error{"cannot load " + which + ": FreeType: " + freetypeReason(e)};
            const FT_GlyphSlot slot = face->glyph;
            if (slot->format != FT_GLYPH_FORMAT_OUTLINE)
                return Error{"cannot outline " + which + ": it is not an outline"};
            if ((slot->outline.flags & FT_OUTLINE_EVEN_ODD_FILL) != 0) text.figure.rule = FillRule::EvenOdd;
            const GlyphPlacement place{pen + positions[k].x_offset, baseline + positions[k].y_offset, scale};
            if (!appendContours(slot->outline, place, text))
                return Error{"cannot outline " + which + ": its points do not make closed contours"};
            pen += positions[k].x_advance;
        }
        text.glyphs += count;
    }
    text.contours = text.figure.paths.size();
    return text;
}

}  // namespace swept
