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

/// What a save did: ok, or why not (the file is then untouched).
struct SaveResult {
    bool ok = false;
    std::string error;
};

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

    /// A drag: any number of dragTo calls between beginDrag and endDrag
    /// update the model at once and make ONE undo step (none if the point
    /// ends where it started). beginDrag is false for an invalid ref or
    /// while another drag is in progress.
    bool beginDrag(PointRef ref);
    void dragTo(Point3 to);
    /// Ends the drag; true if it recorded a step.
    bool endDrag();
    /// Puts the dragged point back where the drag started; records nothing.
    void cancelDrag();
    [[nodiscard]] std::optional<PointRef> dragged() const noexcept;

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
    /// Takes the last move off `from`, puts its point where `after` (redo)
    /// or `before` (undo) says, and pushes it onto `to`.
    bool replay(std::vector<PointMove>& from, std::vector<PointMove>& to, bool forward);
    void push(const PointMove& move);

    std::string path_;
    std::string baseText_;
    SwpModel base_;   ///< the model baseText_ parses to (with its point spans)
    SwpModel model_;  ///< the model now
    bool keepsText_ = false;
    std::vector<PointMove> undo_;
    std::vector<PointMove> redo_;
    std::optional<PointMove> drag_;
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
