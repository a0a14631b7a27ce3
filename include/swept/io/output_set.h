// The outputs of one run, put in place together or not at all.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "swept/io/output_target.h"

namespace swept {

/// Writes a run's output files so that a failure anywhere leaves every
/// existing file as it was:
///
/// 1. add() each output: its path is resolved (output_target.h: symbolic
///    links followed, a folder, block device or socket refused) and checked
///    against the run's inputs (protect()) and the outputs added before;
///    nothing is written yet, so a refusal leaves no trace.
/// 2. write() each, one at a time: a file (new or regular) goes to a fresh
///    temporary in its own folder (temporary_files.h; stale temporaries of
///    the same targets left by killed runs are removed first), which is
///    flushed, fsync'd and closed before write() returns, so one output file
///    is open at a time however many there are. Its permission bits are the
///    replaced file's, without set-user-ID, set-group-ID and sticky bits
///    (0666 less the umask for a new file), and its owner and group the
///    replaced file's where the system allows. A stream (a character device
///    such as /dev/null, or a FIFO) is opened in place and written at once:
///    it cannot be staged, and what it received stays received.
/// 3. commit(): the temporaries are renamed over their targets in the order
///    they were added (rename(2) in the same folder: each target is its old
///    file or the new one, whole), then the folders are synced. Nothing but
///    renames happens in this phase, so the only window where some targets
///    are new and others old is between the first and the last rename; a
///    rename that fails there leaves the targets before it new and the rest
///    old.
///
/// If the set is destroyed (or discard() is called) before commit(), every
/// temporary is removed and no target has changed. Errors are sentences
/// naming the path and the reason (errno's words: "No space left on
/// device", "File too large", "Permission denied"); after the first, every
/// later call fails and error() keeps the first.
class OutputSet {
public:
    OutputSet();
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;
    ~OutputSet();

    /// A run's input: no output may write the file it is (the same device
    /// and inode, or the same resolved path). "-" is standard input, when
    /// that is a regular file. A path that does not exist is ignored.
    void protect(const std::string& inputPath);

    /// Adds an output; its index, or nullopt with error() set.
    std::optional<std::size_t> add(const std::string& path);

    /// Writes output `index` with `fill`, which writes its bytes to the
    /// stream given; false with error() set when any write, the flush, the
    /// sync or the close failed (then discard the set).
    bool write(std::size_t index, const std::function<void(std::ostream&)>& fill);

    /// The stream of output `index` for writing piece by piece, until
    /// finish(): what write() does in two steps. nullptr on an error.
    std::ostream* begin(std::size_t index);
    /// Ends the output begun last (flush, sync, close).
    bool finish();

    /// Leaves output `index` out (not begun yet): it is neither written nor
    /// committed, and paths() no longer lists it.
    void drop(std::size_t index);

    /// Puts every written output in place; false with error() set.
    bool commit();

    /// Removes every temporary; no target changes.
    void discard() noexcept;

    [[nodiscard]] bool ok() const noexcept { return error_.empty(); }
    [[nodiscard]] const std::string& error() const noexcept { return error_; }
    /// The outputs' paths as added.
    [[nodiscard]] std::vector<std::string> paths() const;
    [[nodiscard]] std::size_t size() const noexcept { return outputs_.size(); }

private:
    struct Output {
        OutputTarget target;
        std::string temporary;  ///< the staged file ("" for a stream, or before write)
        long handle = -1;       ///< in the temporary registry
        bool written = false;
        bool dropped = false;
    };
    bool fail(std::string message);
    void removeStale();

    std::vector<Output> outputs_;
    std::vector<FileIdentity> inputs_;
    std::string error_;
    std::optional<std::size_t> open_;  ///< the output begun and not finished
    struct OpenFile;
    std::unique_ptr<OpenFile> file_;
    bool staleRemoved_ = false;
    bool committed_ = false;
};

}  // namespace swept
