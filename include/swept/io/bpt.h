// Bézier patch text (BPT): the plain format of Newell's teaset data and of
// many course assignments. The first number is the count of patches; each
// patch is its degrees "n m" and then (n + 1)(m + 1) control points "x y z",
// in n + 1 rows of m + 1 points:
//
//   1
//   1 1
//   0 0 0   0 1 0
//   1 0 0   1 1 0
//
// Numbers are separated by blanks (spaces, tabs, line breaks); there are no
// comments and no weights. A UTF-8 byte order mark at the start is skipped
// (columns on the first line then count from after it).
#pragma once

#include <ostream>
#include <string_view>
#include <vector>

#include "swept/math/span.h"
#include "swept/scene/swp_model.h"
#include "swept/surface/bezier_patch.h"

namespace swept {

/// What readBpt found: the patches, or the error that stopped it.
struct BptResult {
    /// Every patch of the file when errors is empty; empty otherwise.
    std::vector<BezierPatch> patches;
    /// At most one error: after a missing or extra number the ones that
    /// follow cannot be told apart, so the reader stops at the first.
    std::vector<Diagnostic> errors;
};

/// Reads BPT text. Patch k's degrees n, m become degreeU = n (the rows) and
/// degreeV = m (the points of a row), its points P_ij = points[i (m + 1) + j]
/// in the order of the text (BezierPatch's layout), no weights.
///
/// Numbers are read as the SWP format reads them (math/number_text.h:
/// decimal only, the shortest text of a double reads back exactly) and must
/// lie in the range swept accepts (math/number_range.h). The count is a
/// whole number from 0 to 2^31 - 1 and each degree one from 1 to
/// kMaxBSplineDegree. Every failure is one Diagnostic at the line and column
/// (1-based, bytes) of the token at fault, or of the end of the text, with a
/// message saying what was expected and what was found: an empty file, a
/// count or degree that is not a whole number or out of range, a coordinate
/// that is not a number or out of range, the text ending before the
/// declared patches do, and anything after the last of them. Memory grows
/// with the text, never with a declared count. Never throws.
[[nodiscard]] BptResult readBpt(std::string_view text, std::string_view fileName);

/// Writes the patches as BPT text, one control point a line, each number
/// in its shortest form that reads back as the same double
/// (shortestText), so readBpt returns the same patches. The patches must be
/// valid and polynomial (BPT has no weights). Returns false if the stream
/// failed.
bool writeBpt(std::ostream& out, Span<const BezierPatch> patches);

}  // namespace swept
