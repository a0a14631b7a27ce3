#include "swept/view/edit_session.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include "swept/io/atomic_file.h"
#include "swept/io/model_files.h"
#include "swept/math/number_text.h"
#include "swept/scene/object_kinds.h"
#include "swept/scene/swp_format.h"
#include "swept/scene/swp_parse.h"

namespace swept {

namespace {

/// True when every control point of the model knows where its numbers are.
bool hasPointText(const SwpModel& model) {
    for (const SwpObject& o : model.objects)
        if (o.pointText.size() != o.points.size()) return false;
    return true;
}

}  // namespace

double shortestWithin(double v, double tolerance) {
    if (!std::isfinite(v)) return v;
    if (std::abs(v) <= tolerance) return 0.0;
    // The nearest decimal of p significant digits is the best of its length:
    // if any p-digit decimal lies within the tolerance, that one does.
    char buf[40];
    for (int p = 1; p < 17; ++p) {
        const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, p - 1);
        double x = v;
        std::from_chars(buf, r.ptr, x);
        if (std::abs(x - v) <= tolerance) return x;
    }
    return v;
}

EditSession::EditSession(std::string path, std::string text, SwpModel model)
    : path_(std::move(path)), baseText_(std::move(text)), base_(std::move(model)) {
    keepsText_ = hasPointText(base_);
    model_ = base_;
}

EditSession::EditSession(std::string path, SwpModel model) : path_(std::move(path)), base_(std::move(model)) {
    model_ = base_;
}

bool EditSession::dirty() const noexcept {
    if (drag_ && drag_->before != model_.objects[drag_->ref.object].points[drag_->ref.point]) return true;
    for (const PointMove& m : dragLinked_)
        if (m.before != m.after) return true;
    return !savedDepth_ || *savedDepth_ != undo_.size();
}

bool EditSession::valid(PointRef ref) const noexcept {
    return ref.object < model_.objects.size() && ref.point < model_.objects[ref.object].points.size();
}

void EditSession::set(PointRef ref, Point3 p) {
    if (isPlanarCurve(model_.objects[ref.object].kind)) p.z = 0.0;
    model_.objects[ref.object].points[ref.point] = p;
}

void EditSession::push(EditStep step) {
    // A saved state among the discarded redo steps can no longer be reached.
    if (savedDepth_ && *savedDepth_ > undo_.size()) savedDepth_.reset();
    redo_.clear();
    undo_.push_back(std::move(step));
}

SessionSnapshot EditSession::snapshot() const { return {baseText_, base_, model_, keepsText_}; }

void EditSession::restore(const SessionSnapshot& s) {
    baseText_ = s.baseText;
    base_ = s.base;
    model_ = s.model;
    keepsText_ = s.keepsText;
}

bool EditSession::movePoint(PointRef ref, Point3 to) {
    if (drag_ || !valid(ref)) return false;
    const Point3 before = model_.objects[ref.object].points[ref.point];
    set(ref, to);
    const Point3 after = model_.objects[ref.object].points[ref.point];
    if (after == before) return false;
    push({{{ref, before, after}}, std::nullopt, std::nullopt});
    return true;
}

bool EditSession::setCoordinate(PointRef ref, int axis, double value) {
    if (!valid(ref) || axis < 0 || axis > 2 || !std::isfinite(value)) return false;
    if (axis == 2 && isPlanarCurve(model_.objects[ref.object].kind)) return false;
    Point3 p = model_.objects[ref.object].points[ref.point];
    p[axis] = value;
    return movePoint(ref, p);
}

double EditSession::modelSize() const noexcept {
    Point3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
    const auto include = [&](const Point3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    };
    for (const SwpObject& o : model_.objects) {
        for (const Point3& p : o.points) include(p);
        if (o.kind == ObjectKind::Circ) {
            include(Point3{o.center.x - o.radius, o.center.y - o.radius, 0.0});
            include(Point3{o.center.x + o.radius, o.center.y + o.radius, 0.0});
        }
    }
    const double size = lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
    return std::isfinite(size) && size > 0.0 ? size : 1.0;
}

bool EditSession::beginDrag(PointRef ref) {
    if (drag_ || !valid(ref)) return false;
    const Point3 p = model_.objects[ref.object].points[ref.point];
    drag_ = PointMove{ref, p, p};
    dragTolerance_ = kDragPrecision * modelSize();
    return true;
}

void EditSession::dragTo(Point3 to, double grid) {
    if (!drag_) return;
    for (int k = 0; k < 3; ++k) {
        if (grid > 0.0) {
            to[k] = shortestWithin(std::round(to[k] / grid) * grid, std::min(dragTolerance_, kDragPrecision * grid));
        } else {
            to[k] = shortestWithin(to[k], dragTolerance_);
        }
    }
    set(drag_->ref, to);
    drag_->after = model_.objects[drag_->ref.object].points[drag_->ref.point];
}

void EditSession::dragAlong(std::size_t point, Point3 to) {
    if (!drag_ || point >= model_.objects[drag_->ref.object].points.size() || point == drag_->ref.point) return;
    const PointRef ref{drag_->ref.object, point};
    auto m = std::find_if(dragLinked_.begin(), dragLinked_.end(), [&](const PointMove& l) { return l.ref == ref; });
    if (m == dragLinked_.end()) {
        const Point3 p = model_.objects[ref.object].points[point];
        m = dragLinked_.insert(dragLinked_.end(), PointMove{ref, p, p});
    }
    set(ref, to);
    m->after = model_.objects[ref.object].points[point];
}

bool EditSession::endDrag() {
    if (!drag_) return false;
    EditStep step;
    step.moves.push_back(*drag_);
    for (const PointMove& m : dragLinked_)
        if (m.after != m.before) step.moves.push_back(m);
    drag_.reset();
    dragLinked_.clear();
    if (step.moves.size() == 1 && step.moves[0].after == step.moves[0].before) return false;
    push(std::move(step));
    return true;
}

void EditSession::cancelDrag() {
    if (!drag_) return;
    for (auto m = dragLinked_.rbegin(); m != dragLinked_.rend(); ++m) set(m->ref, m->before);
    set(drag_->ref, drag_->before);
    drag_.reset();
    dragLinked_.clear();
}

std::optional<PointRef> EditSession::dragged() const noexcept {
    if (!drag_) return std::nullopt;
    return drag_->ref;
}

bool EditSession::replay(std::vector<EditStep>& from, std::vector<EditStep>& to, bool forward) {
    if (drag_ || from.empty()) return false;
    EditStep step = std::move(from.back());
    from.pop_back();
    if (step.before && step.after) restore(forward ? *step.after : *step.before);
    // Undo puts the points back in the reverse order of their moves.
    if (forward) {
        for (const PointMove& m : step.moves) set(m.ref, m.after);
    } else {
        for (auto m = step.moves.rbegin(); m != step.moves.rend(); ++m) set(m->ref, m->before);
    }
    to.push_back(std::move(step));
    return true;
}

bool EditSession::undo() { return replay(undo_, redo_, false); }

bool EditSession::redo() { return replay(redo_, undo_, true); }

namespace {

/// The byte offset of a line and column of `text`.
std::size_t offsetOf(std::string_view text, SourceLoc loc) {
    std::size_t pos = 0;
    for (int line = 1; line < loc.line && pos < text.size(); ++line) {
        const std::size_t nl = text.find('\n', pos);
        if (nl == std::string_view::npos) return text.size();
        pos = nl + 1;
    }
    return std::min(text.size(), pos + static_cast<std::size_t>(loc.column - 1));
}

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

/// Where the COUNT field of a curve object is written: its words are the
/// keyword, the name, STEPS, DEGREE for the kinds with one, then COUNT;
/// blanks and '#' comments separate them (docs/swp-format.md).
std::optional<TextSpan> countSpan(std::string_view text, const SwpObject& o) {
    std::size_t pos = offsetOf(text, o.loc);
    const int before = 3 + (hasDegree(o.kind) ? 1 : 0);
    for (int word = 0; word <= before; ++word) {
        for (;;) {  // blanks, and comments outside the name
            while (pos < text.size() && isBlank(text[pos])) ++pos;
            if (word == 1 || pos >= text.size() || text[pos] != '#') break;
            pos = std::min(text.size(), text.find('\n', pos));
        }
        const std::size_t start = pos;
        while (pos < text.size() && !isBlank(text[pos]) && (word == 1 || text[pos] != '#')) ++pos;
        if (start == pos) return std::nullopt;
        if (word == before) return TextSpan{start, pos - start};
    }
    return std::nullopt;
}

/// Where a control point is written, from its opening to its closing
/// delimiter.
TextSpan pointSpan(std::string_view text, const PointSpan& p) {
    std::size_t open = p.coords[0].offset;
    while (open > 0 && isBlank(text[open - 1])) --open;
    open = open > 0 ? open - 1 : 0;
    const TextSpan last = p.coords[static_cast<std::size_t>(p.dims - 1)];
    std::size_t close = last.offset + last.length;
    while (close < text.size() && isBlank(text[close])) ++close;
    return {open, std::min(text.size(), close + 1) - open};
}

/// "[x y]" or "[x y z]".
std::string pointText(const Point3& p, int dims) {
    std::string s = "[";
    for (int k = 0; k < dims; ++k) {
        if (k > 0) s += ' ';
        appendShortest(s, p[k]);
    }
    return s + "]";
}

}  // namespace

EditResult EditSession::replacePoints(std::size_t object, std::size_t first, std::size_t count,
                                      const std::vector<Point3>& points) {
    if (drag_ || object >= model_.objects.size()) return {false, "no such object"};
    const SwpObject& was = model_.objects[object];
    if (first > was.points.size() || count > was.points.size() - first) return {false, "no such control points"};
    if (count == 0 && points.empty()) return {false, "nothing to change"};
    if (kindInfo(was.kind).fixedPoints > 0)
        return {false,
                labelOf(was) + " always has " + std::to_string(kindInfo(was.kind).fixedPoints) + " control points"};
    SessionSnapshot next;
    next.keepsText = keepsText_;
    if (keepsText_) {
        // The text as a save would write it now, then the point list edited in it.
        std::string now = text();
        ParseResult parsed = parseSwp(now, path_);
        const std::optional<TextSpan> countAt =
            parsed.model ? countSpan(now, parsed.model->objects[object]) : std::nullopt;
        if (!countAt) return {false, "cannot find the control points of " + labelOf(was) + " in the text"};
        const std::vector<PointSpan>& spans = parsed.model->objects[object].pointText;
        const int dims = isPlanarCurve(was.kind) ? 2 : 3;
        std::string inserted;
        for (const Point3& p : points) inserted += (inserted.empty() ? "" : " ") + pointText(p, dims);
        std::size_t from = 0, to = 0;  // the bytes replaced
        if (count > 0) {
            from = pointSpan(now, spans[first]).offset;
            const TextSpan lastSpan = pointSpan(now, spans[first + count - 1]);
            to = lastSpan.offset + lastSpan.length;
            if (inserted.empty()) {
                // Deleting: the blanks after the points go too, or, at the end
                // of a line, the blanks before them.
                std::size_t after = to;
                while (after < now.size() && (now[after] == ' ' || now[after] == '\t')) ++after;
                if (after < now.size() && now[after] != '\n' && now[after] != '\r' && now[after] != '#') {
                    to = after;
                } else {
                    while (from > 0 && (now[from - 1] == ' ' || now[from - 1] == '\t')) --from;
                    // A line left empty goes as a whole.
                    if ((from == 0 || now[from - 1] == '\n') && after < now.size() && now[after] == '\n')
                        to = after + 1;
                }
            }
        } else if (first < spans.size()) {
            from = to = pointSpan(now, spans[first]).offset;
            inserted += ' ';
        } else {
            const TextSpan lastSpan = pointSpan(now, spans.back());
            from = to = lastSpan.offset + lastSpan.length;
            inserted = ' ' + inserted;
        }
        now.replace(from, to - from, inserted);
        now.replace(countAt->offset, countAt->length, std::to_string(was.points.size() - count + points.size()));
        ParseResult reread = parseSwp(now, path_);
        if (!reread.model) return {false, reread.errors.empty() ? "invalid model" : reread.errors[0].message};
        next.baseText = std::move(now);
        (void)loadModelFiles(*reread.model, path_);  // read without errors when the session opened
        next.base = std::move(*reread.model);
        next.model = next.base;
    } else {
        next.model = model_;
        std::vector<Point3>& cp = next.model.objects[object].points;
        cp.erase(cp.begin() + std::ptrdiff_t(first), cp.begin() + std::ptrdiff_t(first + count));
        cp.insert(cp.begin() + std::ptrdiff_t(first), points.begin(), points.end());
        ParseResult reread = parseSwp(formatSwp(next.model), path_);
        if (!reread.model) return {false, reread.errors.empty() ? "invalid model" : reread.errors[0].message};
        next.base = next.model;
    }
    EditStep step{{}, snapshot(), std::nullopt};
    restore(next);
    step.after = std::move(next);
    push(std::move(step));
    return {true, {}};
}

std::string EditSession::text() const {
    if (!keepsText_) return formatSwp(model_);
    // The coordinates whose value differs from the base, in text order.
    struct Edit {
        TextSpan span;
        std::string number;
    };
    std::vector<Edit> edits;
    for (std::size_t o = 0; o < model_.objects.size(); ++o) {
        const SwpObject& now = model_.objects[o];
        const SwpObject& was = base_.objects[o];
        for (std::size_t i = 0; i < now.points.size(); ++i) {
            const PointSpan& where = was.pointText[i];
            for (int k = 0; k < where.dims; ++k)
                if (now.points[i][k] != was.points[i][k])
                    edits.push_back({where.coords[static_cast<std::size_t>(k)], shortestText(now.points[i][k])});
        }
    }
    std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.span.offset < b.span.offset; });
    std::string out;
    out.reserve(baseText_.size() + 16 * edits.size());
    std::size_t pos = 0;
    for (const Edit& e : edits) {
        out.append(baseText_, pos, e.span.offset - pos);
        out += e.number;
        pos = e.span.offset + e.span.length;
    }
    out.append(baseText_, pos, std::string::npos);
    return out;
}

SaveResult EditSession::save() {
    std::string content = text();
    AtomicFile file(path_);
    if (!file.ok()) return {false, file.error()};
    file.stream() << content;
    if (!file.commit()) return {false, file.error()};
    // The saved text is the new base: parse it again for the places of its
    // numbers (it parses to the current model, number for number).
    if (keepsText_) {
        ParseResult reread = parseSwp(content, path_);
        if (reread.model && hasPointText(*reread.model)) {
            (void)loadModelFiles(*reread.model, path_);
            base_ = std::move(*reread.model);
            baseText_ = std::move(content);
            for (std::size_t o = 0; o < model_.objects.size(); ++o)
                model_.objects[o].pointText = base_.objects[o].pointText;
        } else {
            keepsText_ = false;  // cannot happen for text this session wrote; be safe
        }
    }
    if (!keepsText_) base_ = model_;
    savedDepth_ = undo_.size();
    return {true, {}};
}

OpenResult openSession(const std::string& path, std::string text) {
    ParseResult parsed = parseSwp(text, path);
    OpenResult result;
    result.errors = std::move(parsed.errors);
    result.warnings = std::move(parsed.warnings);
    if (!parsed.model) return result;
    // The files it refers to (bpt patches, fonts, SVG files).
    ModelFileMessages files = loadModelFileMessages(*parsed.model, path);
    result.errors = std::move(files.errors);
    result.warnings.insert(result.warnings.end(), files.warnings.begin(), files.warnings.end());
    if (result.errors.empty()) result.session.emplace(path, std::move(text), std::move(*parsed.model));
    return result;
}

}  // namespace swept
