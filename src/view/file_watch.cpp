#include "swept/view/file_watch.h"

#include <utility>

#include <sys/stat.h>

#include "swept/io/read_file.h"

namespace swept {

FileStamp stampOf(const std::string& path) noexcept {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return {};
    FileStamp s;
    s.exists = true;
    s.mtimeNs = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    s.size = static_cast<std::uint64_t>(st.st_size);
    return s;
}

std::uint64_t contentHash(std::string_view bytes) noexcept {
    std::uint64_t h = 0xcbf29ce484222325ull;  // FNV offset basis
    for (char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ull;  // FNV prime
    }
    return h;
}

FileWatcher::FileWatcher(std::string path, double debounceSeconds)
    : path_(std::move(path)), debounce_(debounceSeconds) {}

void FileWatcher::accept(std::string_view content) {
    accepted_ = stampOf(path_);
    acceptedHash_ = contentHash(content);
    pending_.reset();
}

std::optional<std::string> FileWatcher::poll(double now) {
    const FileStamp stamp = stampOf(path_);
    if (!pending_ || *pending_ != stamp) {
        // Unchanged since accepted: nothing to do. Changed (again): wait for
        // it to settle.
        if (stamp == accepted_) {
            pending_.reset();
            return std::nullopt;
        }
        pending_ = stamp;
        pendingSince_ = now;
        if (debounce_ > 0.0) return std::nullopt;
    }
    if (now - pendingSince_ < debounce_ || !stamp.exists) return std::nullopt;
    // Settled: read it, and report it unless the bytes are the same.
    Expected<std::string, ReadError> content = readFile(path_);
    if (!content || stampOf(path_) != stamp) {
        pending_.reset();  // changed while being read: the next poll starts over
        return std::nullopt;
    }
    accepted_ = stamp;
    pending_.reset();
    const std::uint64_t h = contentHash(*content);
    if (h == acceptedHash_) return std::nullopt;
    acceptedHash_ = h;
    return std::move(*content);
}

}  // namespace swept
