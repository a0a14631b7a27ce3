#include "swept/io/output_set.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "swept/io/fd_output.h"
#include "swept/io/printable.h"
#include "swept/io/temporary_files.h"

namespace swept {

namespace {

std::string quoted(const std::string& path) { return "'" + printableText(path) + "'"; }

/// The mode a new file gets from open(2) with 0666 under the umask (read
/// once: umask can only be read by setting it).
mode_t newFileMode() {
    static const mode_t mode = [] {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        return mode_t(0666 & ~mask);
    }();
    return mode;
}

int closeChecked(int fd) {
    // Linux closes the descriptor even when close(2) reports EINTR; never retry.
    return ::close(fd) == 0 || errno == EINTR ? 0 : errno;
}

}  // namespace

struct OutputSet::OpenFile {
    int fd = -1;
    FdOutputBuffer buffer;
    std::ostream stream;
    /// `temporary`: a file of the set's own, which may be written anywhere.
    OpenFile(int f, bool temporary) : fd(f), buffer(f, temporary), stream(&buffer) {}
};

OutputSet::OutputSet() = default;

OutputSet::~OutputSet() { discard(); }

bool OutputSet::fail(std::string message) {
    if (error_.empty()) error_ = std::move(message);
    return false;
}

void OutputSet::protect(const std::string& inputPath) {
    if (std::optional<FileIdentity> id = identityOf(inputPath)) inputs_.push_back(std::move(*id));
}

std::optional<std::size_t> OutputSet::add(const std::string& path) {
    if (!ok()) return std::nullopt;
    Expected<OutputTarget> target = resolveOutputTarget(path);
    if (!target) {
        fail(target.error().message);
        return std::nullopt;
    }
    for (const FileIdentity& input : inputs_)
        if (sameFile(*target, input)) {
            fail("cannot write " + quoted(path) + ": it is the input " + quoted(input.canonical) +
                 " (an output never replaces an input)");
            return std::nullopt;
        }
    for (const Output& o : outputs_) {
        const bool same = target->kind == TargetKind::NewFile || o.target.kind == TargetKind::NewFile
                              ? o.target.resolved == target->resolved
                              : o.target.device == target->device && o.target.inode == target->inode;
        if (same && target->kind != TargetKind::Stream) {
            fail("cannot write " + quoted(path) + ": it is the same file as the output " + quoted(o.target.path));
            return std::nullopt;
        }
    }
    Output added;
    added.target = std::move(*target);
    outputs_.push_back(std::move(added));
    return outputs_.size() - 1;
}

void OutputSet::removeStale() {
    if (staleRemoved_) return;
    staleRemoved_ = true;
    std::map<std::string, std::vector<std::string>> byFolder;
    for (const Output& o : outputs_)
        if (o.target.kind != TargetKind::Stream) byFolder[o.target.folder].push_back(o.target.fileName);
    for (const auto& [folder, names] : byFolder) removeStaleTemporaries(folder, names, processStartNanoseconds());
}

std::ostream* OutputSet::begin(std::size_t index) {
    if (!ok() || open_ || committed_ || index >= outputs_.size() || outputs_[index].written ||
        outputs_[index].dropped) {
        if (ok()) fail("internal error: output " + std::to_string(index) + " begun out of order");
        return nullptr;
    }
    removeStale();
    Output& o = outputs_[index];
    int fd = -1;
    if (o.target.kind == TargetKind::Stream) {
        fd = ::open(o.target.resolved.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
        if (fd < 0) {
            fail("cannot write " + quoted(o.target.path) + ": " + std::strerror(errno));
            return nullptr;
        }
    } else {
        static std::atomic<std::uint32_t> counter{0};
        for (int attempt = 0; fd < 0; ++attempt) {
            const std::string name = temporaryName(o.target.fileName, std::uint32_t(::getpid()), counter++);
            const std::string path = (o.target.folder == "/" ? std::string() : o.target.folder) + "/" + name;
            // Registered before it exists, so that no moment has it on disk unregistered.
            o.handle = registerTemporary(path);
            if (o.handle < 0) {
                fail("cannot write " + quoted(o.target.path) + ": its folder's path is too long");
                return nullptr;
            }
            fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
            if (fd >= 0) {
                o.temporary = path;
                break;
            }
            const int e = errno;
            unregisterTemporary(o.handle);
            o.handle = -1;
            if (e != EEXIST || attempt == 64) {
                fail("cannot write " + quoted(o.target.path) + ": cannot create a file in its folder " +
                     quoted(o.target.folder) + ": " + std::strerror(e));
                return nullptr;
            }
        }
        if (o.target.kind == TargetKind::RegularFile) {
            // The replaced file's owner where allowed, then its permission bits
            // without set-user-ID, set-group-ID and sticky (fchown may clear
            // them anyway; fchmod comes after it).
            if (uid_t(o.target.owner) != ::geteuid() || gid_t(o.target.group) != ::getegid())
                if (::fchown(fd, uid_t(o.target.owner), gid_t(o.target.group)) != 0)
                    (void)::fchown(fd, uid_t(-1), gid_t(o.target.group));
            ::fchmod(fd, mode_t(o.target.mode & 0777));
        } else {
            ::fchmod(fd, newFileMode());
        }
    }
    file_ = std::make_unique<OpenFile>(fd, o.target.kind != TargetKind::Stream);
    open_ = index;
    return &file_->stream;
}

bool OutputSet::finish() {
    if (!open_ || !file_) return fail("internal error: no output to finish");
    Output& o = outputs_[*open_];
    open_.reset();
    std::unique_ptr<OpenFile> f = std::move(file_);
    f->stream.flush();
    int e = f->buffer.error();
    if (e == 0 && !f->stream) e = EIO;
    // The data on disk before the name may point at it (files; a stream
    // has nothing to sync, and a terminal or FIFO says EINVAL).
    if (e == 0 && o.target.kind != TargetKind::Stream && ::fsync(f->fd) != 0) e = errno;
    const int closed = closeChecked(f->fd);
    if (e == 0) e = closed;
    if (e != 0) return fail("cannot write " + quoted(o.target.path) + ": " + std::strerror(e));
    o.written = true;
    return true;
}

bool OutputSet::write(std::size_t index, const std::function<void(std::ostream&)>& fill) {
    std::ostream* out = begin(index);
    if (!out) return false;
    fill(*out);
    return finish();
}

void OutputSet::drop(std::size_t index) {
    if (index < outputs_.size() && !outputs_[index].written && open_ != index) outputs_[index].dropped = true;
}

bool OutputSet::commit() {
    if (!ok()) return false;
    if (open_) return fail("internal error: commit with an output still open");
    for (const Output& o : outputs_)
        if (!o.written && !o.dropped) return fail("internal error: " + quoted(o.target.path) + " was never written");
    // Renames only, in order: the window where targets are mixed.
    std::map<std::string, bool> folders;
    for (Output& o : outputs_) {
        if (o.temporary.empty()) continue;
        if (std::rename(o.temporary.c_str(), o.target.resolved.c_str()) != 0) {
            const int e = errno;
            discard();
            return fail("cannot write " + quoted(o.target.path) +
                        ": cannot rename the finished file into place: " + std::strerror(e));
        }
        unregisterTemporary(o.handle);
        o.handle = -1;
        o.temporary.clear();
        folders[o.target.folder] = true;
    }
    committed_ = true;
    // The renames durable: sync each folder (some file systems refuse; nothing to do then).
    for (const auto& entry : folders) {
        const int fd = ::open(entry.first.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd >= 0) {
            ::fsync(fd);
            ::close(fd);
        }
    }
    return true;
}

void OutputSet::discard() noexcept {
    if (file_) {
        ::close(file_->fd);
        file_.reset();
        open_.reset();
    }
    for (Output& o : outputs_) {
        if (!o.temporary.empty()) ::unlink(o.temporary.c_str());
        unregisterTemporary(o.handle);
        o.handle = -1;
        o.temporary.clear();
    }
}

std::vector<std::string> OutputSet::paths() const {
    std::vector<std::string> out;
    for (const Output& o : outputs_)
        if (!o.dropped) out.push_back(o.target.path);
    return out;
}

}  // namespace swept
