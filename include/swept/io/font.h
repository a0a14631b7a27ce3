// Text as exact outlines: fonts found by fontconfig, text shaped by
// HarfBuzz (kerning, ligatures, marks, right-to-left runs), each glyph's
// contours read from FreeType unhinted and in font units, so that every
// piece is the font's own Bézier segment, scaled: TrueType's quadratics as
// quadratics, CFF's cubics as cubics, straight segments as lines.
// docs/fonts.md describes what is read and how it is placed.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "swept/io/expected.h"
#include "swept/surface/figure.h"

namespace swept {

/// A font file found by findFont.
struct FontFile {
    std::string path;    ///< the file to read
    std::string family;  ///< its first family name; "" when given as a path
    /// Why the font may not be the one asked for (fontconfig's fallback for
    /// a family it does not have), as sentences for the user; empty when it
    /// is.
    std::vector<std::string> warnings;
};

/// The font file for a path or a fontconfig name. A path to an existing
/// file is used as is. Otherwise the text is a fontconfig pattern
/// ("DejaVu Sans", "DejaVu Sans:bold", "sans") and the file is the one
/// fontconfig matches. Fontconfig always finds some font, so when the family
/// asked for is not among the match's family names (case and blanks aside),
/// and is not one of the generic families (sans, sans-serif, serif,
/// monospace, mono, cursive, fantasy, system-ui, emoji, math), the result
/// carries a warning naming both. Errors: an empty name; text that looks
/// like a path (holds '/' or ends in .ttf, .otf, .ttc, .pfb, .woff) to no
/// file; a pattern fontconfig cannot parse; fontconfig finding nothing.
[[nodiscard]] Expected<FontFile> findFont(std::string_view nameOrPath);

/// How outlineText lays text out.
struct TextOptions {
    enum class Align { Left, Center, Right };
    double size = 1.0;          ///< the em, in model units: font units scale by size / units per em
    Align align = Align::Left;  ///< of each line about x = 0, by its advance width
    double spacing = 0.0;       ///< extra advance between consecutive glyphs of a line, in em
    double lineSpacing = 1.2;   ///< from one baseline down to the next ('\n' separates lines), in em
    /// A BCP 47 tag ("en", "tr", "sr") for HarfBuzz's language-specific
    /// forms; "" leaves it to HarfBuzz. Script and direction are always
    /// HarfBuzz's guess from the text.
    std::string language;
};

/// The outlines of a text.
struct TextOutline {
    /// Every glyph's contours, placed: y up, the first line's baseline on
    /// y = 0, its pen starting at x = 0 for Align::Left. One closed path
    /// per contour, its pieces on breaks 0, 1, 2, ...; name is the text.
    /// rule is NonZero unless a glyph's outline asks for even-odd filling
    /// (FreeType's FT_OUTLINE_EVEN_ODD_FILL). Contours keep the font's
    /// orientation: TrueType's outer contours run clockwise (negative signed
    /// area), their holes counter-clockwise; CFF's the other way round.
    Figure figure;
    std::size_t glyphs = 0;    ///< glyphs HarfBuzz gave, blanks and .notdef included
    std::size_t contours = 0;  ///< = figure.paths.size()
    /// segmentsByDegree[p]: pieces of degree p (1 lines, 2 quadratics, 3
    /// cubics); [0] is always 0.
    std::array<std::size_t, 4> segmentsByDegree{};
    /// Each line's advance width in model units (the glyphs' advances,
    /// kerning included, and the spacing between them): what alignment
    /// measures.
    std::vector<double> lineWidths;
    /// Each character the font has no glyph for, once, in the order of the
    /// text, as "U+4E2D 中"; it is drawn as the font's .notdef glyph.
    std::vector<std::string> missing;
};

/// Shapes each line of UTF-8 text with HarfBuzz and outlines its glyphs
/// from the font file (its first face). Errors (messages name the file):
/// empty text, a file FreeType cannot open as a font (with FreeType's
/// reason), size, spacing or lineSpacing not finite or size not positive,
/// a glyph FreeType cannot load. Bytes that are not UTF-8 become U+FFFD.
/// Never throws.
[[nodiscard]] Expected<TextOutline> outlineText(std::string_view utf8, const std::string& fontFile,
                                                const TextOptions& options = {});

}  // namespace swept
