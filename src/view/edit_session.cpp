#include "swept/view/edit_session.h"

#include <algorithm>
#include <charconv>
#include <utility>

#include "swept/io/atomic_file.h"
#include "swept/math/number_text.h"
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
    return !savedDepth_ || *savedDepth_ != undo_.size();
}

bool EditSession::valid(PointRef ref) const noexcept {
    return ref.object < model_.objects.size() && ref.point < model_.objects[ref.object].points.size();
}

void EditSession::set(PointRef ref, Point3 p) {
    if (isPlanarCurve(model_.objects[ref.object].kind)) p.z = 0.0;
    model_.objects[ref.object].points[ref.point] = p;
}

void EditSession::push(const PointMove& move) {
    // A saved state among the discarded redo steps can no longer be reached.
    if (savedDepth_ && *savedDepth_ > undo_.size()) savedDepth_.reset();
    redo_.clear();
    undo_.push_back(move);
}

bool EditSession::movePoint(PointRef ref, Point3 to) {
    if (drag_ || !valid(ref)) return false;
    const Point3 before = model_.objects[ref.object].points[ref.point];
    set(ref, to);
    const Point3 after = model_.objects[ref.object].points[ref.point];
    if (after == before) return false;
    push({ref, before, after});
    return true;
}

bool EditSession::beginDrag(PointRef ref) {
    if (drag_ || !valid(ref)) return false;
    const Point3 p = model_.objects[ref.object].points[ref.point];
    drag_ = PointMove{ref, p, p};
    return true;
}

void EditSession::dragTo(Point3 to) {
    if (!drag_) return;
    set(drag_->ref, to);
    drag_->after = model_.objects[drag_->ref.object].points[drag_->ref.point];
}

bool EditSession::endDrag() {
    if (!drag_) return false;
    const PointMove move = *drag_;
    drag_.reset();
    if (move.after == move.before) return false;
    push(move);
    return true;
}

void EditSession::cancelDrag() {
    if (!drag_) return;
    set(drag_->ref, drag_->before);
    drag_.reset();
}

std::optional<PointRef> EditSession::dragged() const noexcept {
    if (!drag_) return std::nullopt;
    return drag_->ref;
}

bool EditSession::replay(std::vector<PointMove>& from, std::vector<PointMove>& to, bool forward) {
    if (drag_ || from.empty()) return false;
    const PointMove move = from.back();
    from.pop_back();
    set(move.ref, forward ? move.after : move.before);
    to.push_back(move);
    return true;
}

bool EditSession::undo() { return replay(undo_, redo_, false); }

bool EditSession::redo() { return replay(redo_, undo_, true); }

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
    if (parsed.model) result.session.emplace(path, std::move(text), std::move(*parsed.model));
    return result;
}

}  // namespace swept
