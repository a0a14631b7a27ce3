// Where an output path leads, decided before anything is written.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "swept/io/expected.h"

namespace swept {

/// How an output reaches its target.
enum class TargetKind {
    NewFile,      ///< nothing there yet: created through a temporary beside it and a rename
    RegularFile,  ///< an existing file: replaced through a temporary beside it and a rename
    Stream,       ///< a character device (/dev/null, /dev/full, a terminal) or a FIFO: written in place
};

/// An output path resolved. Symbolic links are followed to their target,
/// however many (a dangling link to its missing target, which is then
/// created): the link itself stays a link, and what it points to is written.
struct OutputTarget {
    std::string path;      ///< as given, for messages
    std::string resolved;  ///< the file written: symbolic links followed (absolute for files)
    std::string folder;    ///< the folder of `resolved`, where the temporary goes (files only)
    std::string fileName;  ///< the last component of `resolved` (files only)
    TargetKind kind = TargetKind::NewFile;
    // What the existing file is (RegularFile and Stream only).
    std::uint64_t device = 0, inode = 0;
    std::uint32_t mode = 0, owner = 0, group = 0;
};

/// Resolves `path` as the target of an output. Errors, as sentences naming
/// the path and the reason: a directory ("is a directory"), a block
/// device, a socket, a path ending in '/', a folder that does not exist or
/// is not a folder, a loop of symbolic links, a name too long.
[[nodiscard]] Expected<OutputTarget> resolveOutputTarget(const std::string& path);

/// The identity of an existing file, to compare outputs with inputs.
struct FileIdentity {
    std::uint64_t device = 0, inode = 0;
    std::string canonical;  ///< the absolute path with symbolic links resolved ("" if unknown)
};

/// The identity of the regular file at `path` ("-" for standard input: the
/// file it reads, when it is one); nullopt when there is none, or it is not
/// a regular file (a device or FIFO read and written is not lost).
[[nodiscard]] std::optional<FileIdentity> identityOf(const std::string& path);

/// Whether writing `target` would write the file `input` is.
[[nodiscard]] bool sameFile(const OutputTarget& target, const FileIdentity& input);

}  // namespace swept
