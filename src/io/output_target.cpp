#include "swept/io/output_target.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#include <sys/stat.h>
#include <unistd.h>

#include "swept/io/printable.h"

namespace swept {

namespace {

std::string quoted(const std::string& path) { return "'" + printableText(path) + "'"; }

Error failure(const std::string& path, const std::string& why) {
    return Error{"cannot write " + quoted(path) + ": " + why};
}

std::string folderOf(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string lastComponent(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::optional<std::string> realPath(const std::string& path) {
    char buffer[PATH_MAX];
    if (!::realpath(path.c_str(), buffer)) return std::nullopt;
    return std::string(buffer);
}

/// Fills the file half of `t` from `file` (a path whose folder exists).
Expected<OutputTarget> placeFile(OutputTarget t, const std::string& file) {
    const std::string name = lastComponent(file);
    if (name.empty() || name == "." || name == "..")
        return failure(t.path, "it names a folder, not a file; give a file name");
    const std::string dir = folderOf(file);
    const std::optional<std::string> folder = realPath(dir);
    if (!folder) {
        const int e = errno;
        if (e == ENOENT) return failure(t.path, "the folder " + quoted(dir) + " does not exist");
        if (e == ENOTDIR) return failure(t.path, quoted(dir) + " is not a folder");
        return failure(t.path, std::strerror(e));
    }
    struct stat st {};
    if (::stat(folder->c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        return failure(t.path, quoted(dir) + " is not a folder");
    t.folder = *folder;
    t.fileName = name;
    t.resolved = (*folder == "/" ? std::string() : *folder) + "/" + name;
    return t;
}

void keepIdentity(OutputTarget& t, const struct stat& st) {
    t.device = std::uint64_t(st.st_dev);
    t.inode = std::uint64_t(st.st_ino);
    t.mode = std::uint32_t(st.st_mode);
    t.owner = std::uint32_t(st.st_uid);
    t.group = std::uint32_t(st.st_gid);
}

}  // namespace

Expected<OutputTarget> resolveOutputTarget(const std::string& path) {
    OutputTarget t;
    t.path = path;
    if (path.empty()) return Error{"no output file named"};
    if (path.back() == '/') return failure(path, "it names a folder, not a file; give a file name");

    // What the path leads to, symbolic links followed by the system
    // (including /dev/stdout and /proc/self/fd/N).
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) return failure(path, "it is a folder; give a file name");
        if (S_ISBLK(st.st_mode))
            return failure(path, "it is a block device; swept writes files, character devices and FIFOs only");
        if (S_ISSOCK(st.st_mode)) return failure(path, "it is a socket");
        keepIdentity(t, st);
        if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
            t.kind = TargetKind::Stream;
            t.resolved = path;  // opened in place, through any links
            return t;
        }
        if (!S_ISREG(st.st_mode)) return failure(path, "it is not a regular file");
        const std::optional<std::string> real = realPath(path);
        if (!real) return failure(path, std::strerror(errno));
        t.kind = TargetKind::RegularFile;
        return placeFile(t, *real);
    }
    const int e = errno;
    if (e == ENOTDIR) return failure(path, "a part of the path before the file name is not a folder");
    if (e == ELOOP) return failure(path, "too many levels of symbolic links");
    if (e != ENOENT) return failure(path, std::strerror(e));

    // Nothing there: a new file, at the end of any dangling links.
    std::string current = path;
    for (int hop = 0;; ++hop) {
        struct stat link {};
        if (::lstat(current.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) break;
        if (hop == 40) return failure(path, "too many levels of symbolic links");
        char buffer[PATH_MAX];
        const ssize_t n = ::readlink(current.c_str(), buffer, sizeof buffer - 1);
        if (n <= 0) return failure(path, std::strerror(errno));
        const std::string to(buffer, std::size_t(n));
        current = to[0] == '/' ? to : folderOf(current) + "/" + to;
        if (current.back() == '/')
            return failure(path, "its symbolic link points to a folder name that does not exist");
    }
    t.kind = TargetKind::NewFile;
    return placeFile(t, current);
}

std::optional<FileIdentity> identityOf(const std::string& path) {
    struct stat st {};
    FileIdentity id;
    if (path == "-") {
        if (::fstat(STDIN_FILENO, &st) != 0) return std::nullopt;
        id.canonical = realPath("/proc/self/fd/0").value_or("");
    } else {
        if (::stat(path.c_str(), &st) != 0) return std::nullopt;
        id.canonical = realPath(path).value_or("");
    }
    // Only a regular file can be lost by writing over it; reading from a
    // device or FIFO and writing to the same one destroys nothing.
    if (!S_ISREG(st.st_mode)) return std::nullopt;
    id.device = std::uint64_t(st.st_dev);
    id.inode = std::uint64_t(st.st_ino);
    return id;
}

bool sameFile(const OutputTarget& target, const FileIdentity& input) {
    if (target.kind != TargetKind::NewFile) return target.device == input.device && target.inode == input.inode;
    return !input.canonical.empty() && target.resolved == input.canonical;
}

}  // namespace swept
