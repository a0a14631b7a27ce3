#include "swept/io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace swept {

namespace {

std::string systemError(const std::string& what, const std::string& path) {
    return what + " '" + path + "': " + std::strerror(errno);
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
    struct stat st {};
    const mode_t mode = ::stat(path_.c_str(), &st) == 0 ? (st.st_mode & 07777) : defaultMode();
    ::fchmod(fd, mode);
    ::close(fd);
    stream_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!stream_) error_ = systemError("cannot write", temp_);
}

AtomicFile::~AtomicFile() {
    if (!committed_ && !temp_.empty()) {
        stream_.close();
        std::remove(temp_.c_str());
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
    if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
        error_ = systemError("cannot replace", path_);
        return false;
    }
    committed_ = true;
    return true;
}

}  // namespace swept
