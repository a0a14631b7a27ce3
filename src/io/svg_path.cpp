#include "svg_path.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "swept/io/printable.h"
#include "swept/math/constants.h"

namespace swept::svg {

namespace {

constexpr bool isBlank(char c) noexcept { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
constexpr bool isDigit(char c) noexcept { return c >= '0' && c <= '9'; }

}  // namespace

void Scanner::skipBlanks() noexcept {
    while (!atEnd() && isBlank(text_[pos_])) ++pos_;
}

void Scanner::skipCommaBlanks() noexcept {
    skipBlanks();
    if (peek() == ',') {
        ++pos_;
        skipBlanks();
    }
}

bool Scanner::atNumber() const noexcept {
    const char c = peek();
    return isDigit(c) || c == '+' || c == '-' || c == '.';
}

std::optional<double> Scanner::number(std::string& why) {
    std::size_t i = pos_;
    const std::size_t n = text_.size();
    if (i < n && (text_[i] == '+' || text_[i] == '-')) ++i;
    const std::size_t mantissa = i;
    std::size_t digits = 0;
    for (; i < n && isDigit(text_[i]); ++i) ++digits;
    if (i < n && text_[i] == '.') {
        ++i;
        for (; i < n && isDigit(text_[i]); ++i) ++digits;
    }
    if (digits == 0) {
        why = "expected a number";
        return std::nullopt;
    }
    bool negativeExponent = false;
    if (i < n && (text_[i] == 'e' || text_[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < n && (text_[j] == '+' || text_[j] == '-')) negativeExponent = text_[j++] == '-';
        const std::size_t exponentDigits = j;
        while (j < n && isDigit(text_[j])) ++j;
        if (j == exponentDigits && !(exponentDigits < n && std::isalpha(static_cast<unsigned char>(text_[j])) != 0 &&
                                     exponentDigits == i + 1)) {
            why = "the exponent of a number has no digits";
            return std::nullopt;
        }
        if (j > exponentDigits) i = j;  // else "3em": the 'e' starts a unit
    }
    // from_chars takes no '+'; the sign is applied after.
    const bool negative = text_[pos_] == '-';
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text_.data() + mantissa, text_.data() + i, value);
    if (ec == std::errc::result_out_of_range) {
        if (!negativeExponent) {
            why = "number out of the range of double";
            return std::nullopt;
        }
        value = 0.0;  // underflow: nearer to 0 than any double
    } else if (ec != std::errc() || end != text_.data() + i) {
        why = "expected a number";
        return std::nullopt;
    }
    pos_ = i;
    return negative ? -value : value;
}

std::optional<bool> Scanner::flag() {
    const char c = peek();
    if (c != '0' && c != '1') return std::nullopt;
    ++pos_;
    return c == '1';
}

std::string Scanner::found() const {
    if (atEnd()) return "the end of the data";
    return "'" + printableText(text_.substr(pos_, 1)) + "'";
}

namespace {

/// The state of parsePathData between commands.
class PathReader {
public:
    explicit PathReader(std::string_view d) : s_(d) {}

    PathData read() {
        s_.skipBlanks();
        if (s_.atEnd()) return std::move(out_);
        if (s_.peek() != 'M' && s_.peek() != 'm') {
            fail(s_.pos(), "path data must begin with 'M' or 'm', found " + s_.found());
            return std::move(out_);
        }
        while (!out_.error) {
            s_.skipBlanks();
            if (s_.atEnd()) break;
            const char c = s_.peek();
            if (std::string_view("MmZzLlHhVvCcSsQqTtAa").find(c) == std::string_view::npos) {
                fail(s_.pos(), ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ? "unknown path command "
                                                                                 : "expected a path command, found ") +
                                   s_.found());
                break;
            }
            s_.advance();
            command(c);
        }
        return std::move(out_);
    }

private:
    void fail(std::size_t at, std::string message) {
        if (!out_.error) out_.error = PathMessage{at, std::move(message)};
    }

    /// One command and its repeated argument sets.
    void command(char written) {
        const char upper = static_cast<char>(written & ~0x20);
        if (upper == 'Z') {
            closePath();
            previous_ = 'Z';
            return;
        }
        char c = written;
        for (bool first = true;; first = false) {
            if (first) s_.skipBlanks();
            if (!argumentSet(c, written)) return;
            previous_ = static_cast<char>(c & ~0x20);
            s_.skipCommaBlanks();
            if (!s_.atNumber()) return;
            if (c == 'M') c = 'L';  // pairs after a moveto are linetos
            if (c == 'm') c = 'l';
        }
    }

    std::optional<double> number(char written, bool first) {
        if (!first) s_.skipCommaBlanks();
        const std::size_t at = s_.pos();
        std::string why;
        const std::optional<double> v = s_.number(why);
        if (!v) {
            if (why == "expected a number")
                fail(at, "expected a number after '" + std::string(1, written) + "', found " + s_.found());
            else
                fail(at, why + " (after '" + std::string(1, written) + "')");
        }
        return v;
    }

    std::optional<Point2> point(char written, bool relative, bool first) {
        const std::optional<double> x = number(written, first);
        if (!x) return std::nullopt;
        const std::optional<double> y = number(written, false);
        if (!y) return std::nullopt;
        return relative ? Point2{cur_.x + *x, cur_.y + *y} : Point2{*x, *y};
    }

    std::optional<bool> flag(char written) {
        s_.skipCommaBlanks();
        const std::optional<bool> f = s_.flag();
        if (!f)
            fail(s_.pos(),
                 "expected an arc flag (0 or 1) after '" + std::string(1, written) + "', found " + s_.found());
        return f;
    }

    Subpath& drawing() {
        if (newSubpath_) {
            out_.subpaths.emplace_back();
            newSubpath_ = false;
        }
        return out_.subpaths.back();
    }

    void add(PathSegment::Kind kind, std::initializer_list<Point2> points) {
        PathSegment seg;
        seg.kind = kind;
        std::copy(points.begin(), points.end(), seg.p.begin());
        drawing().segments.push_back(seg);
    }

    void closePath() {
        if (out_.subpaths.empty() || newSubpath_) {
            cur_ = start_;
            return;
        }
        Subpath& sub = out_.subpaths.back();
        if (cur_ != start_) add(PathSegment::Kind::Line, {cur_, start_});
        sub.closed = true;
        cur_ = start_;
        newSubpath_ = true;  // a command other than M starts again at start_
    }

    /// Reads one argument set of command c (as written: `written`) and adds its segment.
    bool argumentSet(char c, char written) {
        const bool relative = c >= 'a';
        const char upper = static_cast<char>(c & ~0x20);
        const bool smoothCubic = previous_ == 'C' || previous_ == 'S';
        const bool smoothQuadratic = previous_ == 'Q' || previous_ == 'T';
        switch (upper) {
            case 'M': {
                const std::optional<Point2> p = point(written, relative, true);
                if (!p) return false;
                out_.subpaths.emplace_back();
                newSubpath_ = false;
                cur_ = start_ = *p;
                return true;
            }
            case 'L': {
                const std::optional<Point2> p = point(written, relative, true);
                if (!p) return false;
                add(PathSegment::Kind::Line, {cur_, *p});
                cur_ = *p;
                return true;
            }
            case 'H':
            case 'V': {
                const std::optional<double> v = number(written, true);
                if (!v) return false;
                Point2 p = cur_;
                double& coordinate = upper == 'H' ? p.x : p.y;
                coordinate = relative ? coordinate + *v : *v;
                add(PathSegment::Kind::Line, {cur_, p});
                cur_ = p;
                return true;
            }
            case 'C':
            case 'S': {
                Point2 c1 = smoothCubic ? 2.0 * cur_ - control_ : cur_;
                if (upper == 'C') {
                    const std::optional<Point2> p1 = point(written, relative, true);
                    if (!p1) return false;
                    c1 = *p1;
                }
                const std::optional<Point2> c2 = point(written, relative, upper == 'S');
                if (!c2) return false;
                const std::optional<Point2> p = point(written, relative, false);
                if (!p) return false;
                add(PathSegment::Kind::Cubic, {cur_, c1, *c2, *p});
                control_ = *c2;
                cur_ = *p;
                return true;
            }
            case 'Q': {
                const std::optional<Point2> c1 = point(written, relative, true);
                if (!c1) return false;
                const std::optional<Point2> p = point(written, relative, false);
                if (!p) return false;
                add(PathSegment::Kind::Quadratic, {cur_, *c1, *p});
                control_ = *c1;
                cur_ = *p;
                return true;
            }
            case 'T': {
                const Point2 c1 = smoothQuadratic ? 2.0 * cur_ - control_ : cur_;
                const std::optional<Point2> p = point(written, relative, true);
                if (!p) return false;
                add(PathSegment::Kind::Quadratic, {cur_, c1, *p});
                control_ = c1;
                cur_ = *p;
                return true;
            }
            default: {  // 'A'
                const std::size_t at = s_.pos();
                const std::optional<double> rx = number(written, true);
                if (!rx) return false;
                const std::optional<double> ry = number(written, false);
                if (!ry) return false;
                const std::optional<double> rotation = number(written, false);
                if (!rotation) return false;
                const std::optional<bool> largeArc = flag(written);
                if (!largeArc) return false;
                const std::optional<bool> sweep = flag(written);
                if (!sweep) return false;
                const std::optional<Point2> p = point(written, relative, false);
                if (!p) return false;
                if (*p == cur_) return true;  // F.6.2: an arc to its own start is left out
                if (*rx == 0.0 || *ry == 0.0) {
                    out_.warnings.push_back(
                        {at, "an arc with a zero radius is drawn as a straight line (SVG 1.1 F.6.6)"});
                    add(PathSegment::Kind::Line, {cur_, *p});
                } else {
                    PathSegment seg;
                    seg.kind = PathSegment::Kind::Arc;
                    seg.p[0] = cur_;
                    seg.p[1] = *p;
                    seg.rx = *rx;
                    seg.ry = *ry;
                    seg.rotationDegrees = *rotation;
                    seg.largeArc = *largeArc;
                    seg.sweep = *sweep;
                    drawing().segments.push_back(seg);
                }
                cur_ = *p;
                return true;
            }
        }
    }

    Scanner s_;
    PathData out_;
    Point2 cur_{}, start_{}, control_{};
    char previous_ = 0;        ///< the last command, upper case
    bool newSubpath_ = false;  ///< the next drawing command starts a subpath (after Z)
};

}  // namespace

PathData parsePathData(std::string_view d) { return PathReader(d).read(); }

Point2 cosSinDegrees(double degrees) noexcept {
    double r = std::fmod(degrees, 360.0);
    if (r < 0.0) r += 360.0;
    if (r == 0.0) return {1.0, 0.0};
    if (r == 90.0) return {0.0, 1.0};
    if (r == 180.0) return {-1.0, 0.0};
    if (r == 270.0) return {0.0, -1.0};
    const double radians = r * (kPi / 180.0);
    return {std::cos(radians), std::sin(radians)};
}

CenterArc centerArc(Point2 p0, Point2 p1, double rx, double ry, double rotationDegrees, bool largeArc,
                    bool sweep) noexcept {
    // F.6.5 step 1: the half chord in the ellipse's axes.
    const Point2 cs = cosSinDegrees(rotationDegrees);
    const double c = cs.x, s = cs.y;
    const Point2 h = 0.5 * (p0 - p1);
    const double x1 = c * h.x + s * h.y, y1 = -s * h.x + c * h.y;
    // F.6.6: radii positive, scaled up by sqrt(Λ) when they cannot span the chord.
    rx = std::abs(rx);
    ry = std::abs(ry);
    const double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
    if (lambda > 1.0) {
        rx *= std::sqrt(lambda);
        ry *= std::sqrt(lambda);
    }
    // Step 2: the centre in the ellipse's axes, on the side the flags pick.
    const double rx2 = rx * rx, ry2 = ry * ry;
    const double den = rx2 * y1 * y1 + ry2 * x1 * x1;
    // Scaled radii leave one ellipse, centred on the chord: the root is 0,
    // exactly (computed, it would be the square root of a rounding error).
    double root = lambda >= 1.0 ? 0.0 : std::sqrt(std::max(0.0, (rx2 * ry2 - den) / den));
    if (largeArc == sweep) root = -root;
    const double cx1 = root * rx * y1 / ry, cy1 = -root * ry * x1 / rx;
    // Step 3: the centre in user space.
    const Point2 mid = 0.5 * (p0 + p1);
    CenterArc arc;
    arc.center = {c * cx1 - s * cy1 + mid.x, s * cx1 + c * cy1 + mid.y};
    arc.rx = rx;
    arc.ry = ry;
    arc.phi = rotationDegrees;
    // Step 4: the start angle and the sweep, in degrees.
    const auto angle = [](Point2 u, Point2 v) {
        return std::atan2(u.x * v.y - u.y * v.x, u.x * v.x + u.y * v.y) * (180.0 / kPi);
    };
    const Point2 u{(x1 - cx1) / rx, (y1 - cy1) / ry}, v{(-x1 - cx1) / rx, (-y1 - cy1) / ry};
    arc.theta1 = angle({1.0, 0.0}, u);
    double dtheta = std::fmod(angle(u, v), 360.0);
    if (!sweep && dtheta > 0.0) dtheta -= 360.0;
    if (sweep && dtheta < 0.0) dtheta += 360.0;
    arc.dtheta = dtheta;
    return arc;
}

namespace {

/// The radial error bound of SvgReadOptions for a cubic of `degrees`.
double cubicArcError(double degrees) {
    const double q = std::abs(degrees) * (kPi / 720.0);  // δ/4 in radians
    const double s = std::sin(q), c = std::cos(q);
    return 2.0 * std::pow(s, 6) / (27.0 * c * c);
}

}  // namespace

void appendArcPieces(const CenterArc& arc, Point2 start, Point2 end, const SvgReadOptions& options,
                     std::vector<BezierPiece>& out) {
    // The fewest pieces of at most 90° (a hair more, for rounding).
    int n = std::max(1, static_cast<int>(std::ceil(std::abs(arc.dtheta) / 90.0 - 1e-9)));
    constexpr int kMaxPieces = 4096;
    if (options.arcsAsCubics)
        while (n < kMaxPieces && !(cubicArcError(arc.dtheta / n) <= options.arcTolerance)) ++n;
    const double delta = arc.dtheta / n;
    const Point2 axes = cosSinDegrees(arc.phi);
    // The ellipse's affine map of the unit circle: E(q) = center + R(φ) (rx q.x, ry q.y).
    const auto ellipse = [&](Point2 q) {
        const double x = arc.rx * q.x, y = arc.ry * q.y;
        return Point3{arc.center.x + axes.x * x - axes.y * y, arc.center.y + axes.y * x + axes.x * y, 0.0};
    };
    const auto tangent = [](Point2 q) { return Point2{-q.y, q.x}; };
    const double half = cosSinDegrees(0.5 * delta).x;
    const double k = 4.0 / 3.0 * std::tan(delta * (kPi / 720.0));
    for (int i = 0; i < n; ++i) {
        const double a = arc.theta1 + i * delta, b = arc.theta1 + (i + 1) * delta;
        const Point2 qa = cosSinDegrees(a), qb = cosSinDegrees(b);
        BezierPiece piece;
        if (options.arcsAsCubics) {
            piece.cp = {ellipse(qa), ellipse(qa + k * tangent(qa)), ellipse(qb - k * tangent(qb)), ellipse(qb)};
        } else {
            // Where the end tangents meet: (qa + qb) / (2 cos^2(δ/2)), exact for quarters.
            piece.cp = {ellipse(qa), ellipse((qa + qb) / (1.0 + cosSinDegrees(delta).x)), ellipse(qb)};
            piece.weights = {1.0, half, 1.0};
        }
        if (i == 0) piece.cp.front() = lift(start);
        if (i == n - 1) piece.cp.back() = lift(end);
        out.push_back(std::move(piece));
    }
}

}  // namespace swept::svg
