// Files that appear whole or not at all.
#pragma once

#include <fstream>
#include <string>

namespace swept {

/// A file written through a temporary beside it: writes go to
/// "PATH.tmp-XXXXXX" in the same directory, and commit() renames that over
/// PATH in one step (rename(2) is atomic on POSIX file systems), so PATH is
/// either its old self or the complete new file, never a part. If commit()
/// is not reached (an error, an exception, a crash before it), the temporary
/// is removed and PATH is untouched.
class AtomicFile {
public:
    explicit AtomicFile(std::string path);
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    ~AtomicFile();

    /// False if the temporary could not be created; error() says why.
    [[nodiscard]] bool ok() const noexcept { return error_.empty(); }
    [[nodiscard]] const std::string& error() const noexcept { return error_; }
    [[nodiscard]] const std::string& path() const noexcept { return path_; }
    std::ostream& stream() noexcept { return stream_; }

    /// Flushes, syncs and renames into place; false (with error()) on failure,
    /// in which case PATH is untouched.
    bool commit();

private:
    std::string path_;
    std::string temp_;
    std::ofstream stream_;
    std::string error_;
    bool committed_ = false;
};

}  // namespace swept
