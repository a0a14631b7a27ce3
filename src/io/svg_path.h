// SVG path data, numbers and elliptical arcs: the grammar and the
// geometry of readSvg (io/svg_read.h), kept apart from the XML.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swept/curve/bezier_piece.h"
#include "swept/io/svg_read.h"
#include "swept/math/vec.h"

namespace swept::svg {

/// Reads the numbers of SVG attribute values (path data, points, transform
/// lists, lengths):
///   number ::= [+-]? (digits ("." digits?)? | "." digits) ([eE] [+-]? digits)?
/// with no separator needed before a sign or a second '.' ("-.5.5" is -0.5, 0.5).
class Scanner {
public:
    explicit Scanner(std::string_view text) : text_(text) {}

    [[nodiscard]] std::size_t pos() const noexcept { return pos_; }
    [[nodiscard]] bool atEnd() const noexcept { return pos_ >= text_.size(); }
    [[nodiscard]] char peek() const noexcept { return atEnd() ? '\0' : text_[pos_]; }
    void advance() noexcept { ++pos_; }
    void skipBlanks() noexcept;
    /// Blanks, at most one comma, blanks.
    void skipCommaBlanks() noexcept;
    /// A number may start here.
    [[nodiscard]] bool atNumber() const noexcept;
    /// The number here, or nullopt (pos() unchanged) with the reason in
    /// `why`: none here, an exponent without digits, out of the range of double.
    std::optional<double> number(std::string& why);
    /// An arc flag: one '0' or '1'.
    std::optional<bool> flag();
    /// The rest of the text, as a message shows it: 'x', or "the end".
    [[nodiscard]] std::string found() const;

private:
    std::string_view text_;
    std::size_t pos_ = 0;
};

/// One segment of a subpath, in user coordinates, made absolute: its
/// control points p[0 .. degree] (p[0] the start) for a line (degree 1),
/// quadratic (2) or cubic (3); for an arc p[0] the start, p[1] the end and
/// the arc's parameters as written (radii not yet corrected).
struct PathSegment {
    enum class Kind { Line, Quadratic, Cubic, Arc };
    Kind kind = Kind::Line;
    std::array<Point2, 4> p{};
    double rx = 0.0, ry = 0.0, rotationDegrees = 0.0;
    bool largeArc = false, sweep = false;
};

struct Subpath {
    std::vector<PathSegment> segments;
    bool closed = false;  ///< ended by Z; the closing line is among the segments where needed
};

/// A message about path data at a byte offset of it.
struct PathMessage {
    std::size_t offset = 0;
    std::string message;
};

struct PathData {
    std::vector<Subpath> subpaths;  ///< what was read before any error
    std::optional<PathMessage> error;
    std::vector<PathMessage> warnings;
};

/// Parses the value of a d attribute (SVG 2, §9.3.9 grammar; SVG 1.1
/// F.6 implementation notes): S and T reflect the previous control point
/// only after C/S resp. Q/T; a command after Z starts at the subpath's
/// start; an arc with equal end points is left out and one with a zero
/// radius becomes a line (with a warning).
[[nodiscard]] PathData parsePathData(std::string_view d);

/// An elliptical arc in centre form (SVG 1.1 F.6.4):
///   E(θ) = center + R(φ) (rx cos θ, ry sin θ),  θ from theta1 to theta1 + dtheta.
struct CenterArc {
    Point2 center{};
    double rx = 0.0, ry = 0.0;
    double phi = 0.0;  ///< the x-axis rotation, radians
    double theta1 = 0.0, dtheta = 0.0;
};

/// The centre form of the endpoint arc from p0 to p1 (F.6.5), radii made
/// positive and scaled up where they cannot reach (F.6.6). Requires p0 != p1
/// and nonzero radii.
[[nodiscard]] CenterArc centerArc(Point2 p0, Point2 p1, double rx, double ry, double rotationDegrees, bool largeArc,
                                  bool sweep) noexcept;

/// The pieces of `arc` (rational quadratics, or cubics with
/// options.arcsAsCubics: SvgReadOptions says how many and how close),
/// appended to `out`; the first starts exactly at `start` and the last ends
/// exactly at `end`.
void appendArcPieces(const CenterArc& arc, Point2 start, Point2 end, const SvgReadOptions& options,
                     std::vector<BezierPiece>& out);

/// cos and sin of an angle in degrees, exact at multiples of 90°.
[[nodiscard]] Point2 cosSinDegrees(double degrees) noexcept;

}  // namespace swept::svg
