#include "swept/io/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace swept {

namespace {

std::string systemError(const std::string& what, const std::string& path) {
    return what + " '" + path + "': " + std::strerror(errno);
}

std::string systemError(const std::string& what, const std::string& path, const std::error_code& ec) {
    return what + " '" + path + "': " + ec.message();
}

/// The mode a new file gets from open(2) with 0666 under the current umask.
mode_t defaultMode() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
    std::vector<char> name(path_.begin(), path_.end());
    const char suffix[] = ".tmp-XXXXXX";
    name.insert(name.end(), suffix, suffix + sizeof suffix);  // includes the terminating NUL
    const int fd = ::mkstemp(name.data());
    if (fd < 0) {
        error_ = systemError("cannot create a file next to", path_);
        return;
    }
    temp_ = name.data();
    // Keep the permissions of a file being replaced; otherwise what a plain
    // create would give (mkstemp makes 0600).
    std::error_code ec;
    const std::filesystem::file_status old = std::filesystem::status(path_, ec);
    const mode_t mode = std::filesystem::exists(old)
                            ? static_cast<mode_t>(old.permissions() & std::filesystem::perms::mask)
                            : defaultMode();
    ::fchmod(fd, mode);
    ::close(fd);
    stream_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!stream_) error_ = systemError("cannot write", temp_);
}

AtomicFile::~AtomicFile() {
    if (!committed_ && !temp_.empty()) {
        stream_.close();
        std::error_code ec;
        std::filesystem::remove(temp_, ec);
    }
}

bool AtomicFile::commit() {
    if (!ok()) return false;
    stream_.flush();
    if (!stream_) {
        error_ = systemError("cannot write", path_);
        return false;
    }
    stream_.close();
    if (stream_.fail()) {
        error_ = systemError("cannot write", path_);
        return false;
    }
    // Make the data durable before the name points at it.
    const int fd = ::open(temp_.c_str(), O_RDONLY);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
    // Same directory, so this is rename(2): PATH changes in one step.
    std::error_code ec;
    std::filesystem::rename(temp_, path_, ec);
    if (ec) {
        error_ = systemError("cannot replace", path_, ec);
        return false;
    }
    committed_ = true;
    return true;
}

}  // namespace swept
