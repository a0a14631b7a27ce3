// One file that appears whole or not at all.
#pragma once

#include <ostream>
#include <string>

#include "swept/io/output_set.h"

namespace swept {

/// One output written the way OutputSet writes a run's outputs (see
/// output_set.h for the rules): a file, new or existing, is written to a
/// temporary beside it (a fixed-length name, temporary_files.h) that
/// commit() renames over it in one step, so PATH is either its old self or
/// the complete new file, never a part; symbolic links are followed (the
/// link stays, its target is replaced); a character device or FIFO is
/// written in place; a folder is refused. If commit() is not reached (an
/// error, an exception, return without commit) the temporary is removed as
/// the AtomicFile is destroyed; on a fatal signal or exit() the registry of
/// temporaries removes it; after SIGKILL the next write of the same PATH
/// does. Unlike OutputSet, the file stays open between construction and
/// commit().
class AtomicFile {
public:
    explicit AtomicFile(std::string path);
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    ~AtomicFile() = default;

    /// False if the target was refused or the temporary could not be
    /// created, or a write failed at commit(); error() says why.
    [[nodiscard]] bool ok() const noexcept { return set_.ok(); }
    [[nodiscard]] const std::string& error() const noexcept { return set_.error(); }
    [[nodiscard]] const std::string& path() const noexcept { return path_; }
    /// Where to write; a stream that discards everything when !ok().
    std::ostream& stream() noexcept { return stream_ ? *stream_ : null_; }

    /// Flushes, syncs and renames into place; false (with error()) on
    /// failure, in which case PATH is untouched.
    bool commit();

private:
    std::string path_;
    OutputSet set_;
    std::ostream* stream_ = nullptr;
    std::ostream null_{nullptr};
};

}  // namespace swept
