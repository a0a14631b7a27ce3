// Noticing that a model file changed, by polling: no threads, no inotify.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace swept {

/// What a poll sees of a file without reading it.
struct FileStamp {
    bool exists = false;
    std::int64_t mtimeNs = 0;
    std::uint64_t size = 0;

    [[nodiscard]] friend bool operator==(const FileStamp& a, const FileStamp& b) noexcept {
        return a.exists == b.exists && a.mtimeNs == b.mtimeNs && a.size == b.size;
    }
    [[nodiscard]] friend bool operator!=(const FileStamp& a, const FileStamp& b) noexcept { return !(a == b); }
};

/// The stamp of `path` now (exists = false if it cannot be stat'ed).
[[nodiscard]] FileStamp stampOf(const std::string& path) noexcept;

/// 64-bit FNV-1a hash of the bytes (Fowler, Noll, Vo).
[[nodiscard]] std::uint64_t contentHash(std::string_view bytes) noexcept;

/// Watches one file by polling. A change is reported once the file's
/// modification time, size and content hash differ from the last content
/// accepted, and its stamp has stayed the same for `debounceSeconds`, so an
/// editor's write in several steps is read once, complete. A file that is
/// touched but keeps its bytes (same hash) is no change; a file that
/// vanishes (an editor's delete and rename) is waited for.
///
/// Time is passed in by the caller (seconds on any monotonic clock), which
/// keeps the watcher deterministic under test.
class FileWatcher {
public:
    FileWatcher() = default;
    FileWatcher(std::string path, double debounceSeconds = 0.25);

    /// Takes `content` (what the caller read or wrote) as the file's current
    /// state: later polls report only changes from it.
    void accept(std::string_view content);

    /// Looks at the file at time `now`; returns its new content when a
    /// change has settled, otherwise nullopt.
    [[nodiscard]] std::optional<std::string> poll(double now);

    [[nodiscard]] const std::string& path() const noexcept { return path_; }

private:
    std::string path_;
    double debounce_ = 0.25;
    FileStamp accepted_;                ///< stamp when the accepted content was seen
    std::uint64_t acceptedHash_ = 0;    ///< hash of the accepted content
    std::optional<FileStamp> pending_;  ///< a stamp that differs, being waited on
    double pendingSince_ = 0.0;
};

}  // namespace swept
