// Editing an SWP model: moving control points, undo and redo, and saving the
// model back with every byte that was not edited kept as it was.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "swept/scene/swp_model.h"
#include "swept/view/pick.h"

namespace swept {

/// One undo step: a control point moved from `before` to `after`.
struct PointMove {
    PointRef ref;
    Point3 before{0.0};
    Point3 after{0.0};
};

/// The text and models of a session at one moment: what an undo step of an
/// edit that adds or deletes control points restores.
struct SessionSnapshot {
    std::string baseText;
    SwpModel base;
    SwpModel model;
    bool keepsText = false;
};

/// One undo step: control points moved (a drag, a typed number), or the
/// number of control points changed (before and after are then set, and
/// moves is empty).
struct EditStep {
    std::vector<PointMove> moves;
    std::optional<SessionSnapshot> before;
    std::optional<SessionSnapshot> after;
};

/// What an edit of the number of control points did: ok, or why not (the
/// model is then unchanged).
struct EditResult {
    bool ok = false;
    std::string error;
};

/// What a save did: ok, or why not (the file is then untouched).
struct SaveResult {
    bool ok = false;
    std::string error;
};

/// The decimal with the fewest significant digits within `tolerance` of v
/// (v itself when no shorter one is): what a dragged coordinate is saved
/// as, so that a drag writes "0.35", not "0.35000000000000003". 0 when
/// |v| <= tolerance. tolerance >= 0.
[[nodiscard]] double shortestWithin(double v, double tolerance);

/// How close a dragged coordinate stays to where the pointer put it, as a
/// fraction of the model's size: saves write the shortest decimal within.
inline constexpr double kDragPrecision = 1e-9;

/// An editing session over one model file: the text it was read from, the
/// model parsed from that text, and the edits since.
///
/// Saving rewrites only the numbers of coordinates whose value changed, in
/// the shortest form that reads back to the same double (std::to_chars);
/// every other byte (comments, layout, the other numbers) stays as it was.
/// Without the text (or its record of where the points are written) a save
/// writes formatSwp's canonical text instead.
class EditSession {
public:
    EditSession() = default;
    /// A session over `model`, parsed from `text`, to be saved to `path`.
    EditSession(std::string path, std::string text, SwpModel model);
    /// A session over a model without its text.
    EditSession(std::string path, SwpModel model);

    [[nodiscard]] const SwpModel& model() const noexcept { return model_; }
    [[nodiscard]] const std::string& path() const noexcept { return path_; }
    /// True when the model differs from what was last read or saved in the
    /// history's terms: a step was made, undone or redone since.
    [[nodiscard]] bool dirty() const noexcept;
    /// True when saves keep the original text outside the edited numbers.
    [[nodiscard]] bool keepsText() const noexcept { return keepsText_; }

    /// Moves a control point as one undo step (a point of a planar curve
    /// keeps z = 0). False, with nothing recorded, for an invalid ref, while
    /// a drag is in progress, or when the point does not move.
    bool movePoint(PointRef ref, Point3 to);

    /// Sets coordinate `axis` (0 x, 1 y, 2 z) of a point to exactly `value`
    /// (a typed number: saved as its shortest text, "0.1" for 0.1) as one
    /// undo step. False as movePoint, and for z of a planar curve's point.
    bool setCoordinate(PointRef ref, int axis, double value);

    /// A drag: any number of dragTo calls between beginDrag and endDrag
    /// update the model at once and make ONE undo step (none if the point
    /// ends where it started). beginDrag is false for an invalid ref or
    /// while another drag is in progress.
    ///
    /// dragTo stores each coordinate as the shortest decimal within
    /// kDragPrecision × modelSize() of `to`; with `grid` > 0 it first
    /// snaps each coordinate to the nearest multiple of `grid` (and stores
    /// the shortest decimal within 1e-9 of a grid step of that multiple:
    /// 3 × 0.1 is saved as "0.3").
    bool beginDrag(PointRef ref);
    void dragTo(Point3 to, double grid = 0.0);
    /// Moves another point of the dragged one's object with the drag, in the
    /// same undo step (a handle kept aligned): stored exactly, not rounded.
    void dragAlong(std::size_t point, Point3 to);
    /// Ends the drag; true if it recorded a step.
    bool endDrag();
    /// Puts the dragged point back where the drag started; records nothing.
    void cancelDrag();
    [[nodiscard]] std::optional<PointRef> dragged() const noexcept;

    /// The diagonal of the box of every control point and circle of the
    /// model (1 for a model without extent): the scale of kDragPrecision.
    [[nodiscard]] double modelSize() const noexcept;

    /// Replaces points [first, first + count) of an object with `points`
    /// as one undo step: how control points are added (count 0) and deleted
    /// (no points). The object's COUNT and point list are rewritten in the
    /// text, every other byte kept. The edit must leave a valid model: the
    /// new text is parsed, and an edit it rejects is not made (the error is
    /// the parser's message). Not while dragging.
    EditResult replacePoints(std::size_t object, std::size_t first, std::size_t count,
                             const std::vector<Point3>& points);

    [[nodiscard]] std::size_t undoCount() const noexcept { return undo_.size(); }
    [[nodiscard]] std::size_t redoCount() const noexcept { return redo_.size(); }
    /// Undo / redo the last step; false when there is none (or while dragging).
    bool undo();
    bool redo();

    /// The text a save writes now.
    [[nodiscard]] std::string text() const;
    /// Writes text() to path() atomically (io/atomic_file.h). On success the
    /// session is clean and the saved text becomes the base of later saves.
    SaveResult save();

private:
    [[nodiscard]] bool valid(PointRef ref) const noexcept;
    void set(PointRef ref, Point3 p);
    /// Takes the last step off `from`, puts its points where `after` (redo)
    /// or `before` (undo) says, and pushes it onto `to`.
    bool replay(std::vector<EditStep>& from, std::vector<EditStep>& to, bool forward);
    void push(EditStep step);
    [[nodiscard]] SessionSnapshot snapshot() const;
    void restore(const SessionSnapshot& s);

    std::string path_;
    std::string baseText_;
    SwpModel base_;   ///< the model baseText_ parses to (with its point spans)
    SwpModel model_;  ///< the model now
    bool keepsText_ = false;
    std::vector<EditStep> undo_;
    std::vector<EditStep> redo_;
    std::optional<PointMove> drag_;
    std::vector<PointMove> dragLinked_;  ///< the points moved along with drag_
    double dragTolerance_ = 0.0;         ///< of the drag in progress: kDragPrecision × modelSize()
    /// undo_.size() when the model was last read or saved; nullopt once that
    /// state is unreachable (its redo steps were discarded).
    std::optional<std::size_t> savedDepth_ = 0;
};

/// What openSession found.
struct OpenResult {
    std::optional<EditSession> session;  ///< set exactly when `errors` is empty
    std::vector<Diagnostic> errors;
    std::vector<Diagnostic> warnings;
};

/// Parses `text` (diagnostics name `path`) and opens a session over it.
[[nodiscard]] OpenResult openSession(const std::string& path, std::string text);

}  // namespace swept
