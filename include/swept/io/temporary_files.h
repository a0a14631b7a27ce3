// The temporary files swept writes before it puts an output in place: their
// names, a process-wide registry of those that exist, removal on signals
// and at exit, and removal of those a killed run left behind.
//
// What is cleaned when:
// - A normal return, an error, an exception: the owner (OutputSet,
//   AtomicFile) removes its temporaries as it is destroyed.
// - exit() without unwinding, std::abort, and the signals SIGINT, SIGTERM,
//   SIGHUP, SIGQUIT, SIGPIPE, SIGALRM, SIGUSR1, SIGUSR2, SIGXCPU,
//   SIGVTALRM, SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP and SIGSYS
//   (each only where its action was the default, checked when the first
//   temporary is registered:
//   a signal the parent set to be ignored stays ignored, and a handler
//   installed before, a sanitizer's, is kept): every registered temporary
//   is unlinked (an atexit handler, or a signal handler that calls only
//   unlink(2) on paths held in preallocated fixed buffers, then restores
//   the default action and raises the signal again, so the exit status
//   still tells the signal). After a memory fault this is best-effort.
// - SIGXFSZ (a file-size limit, RLIMIT_FSIZE, reached) is ignored where its
//   action was the default, so the write fails with EFBIG and is reported
//   as an error like a full disk.
// - SIGKILL and a power cut cannot be caught: the temporary stays, and the
//   next run that writes the same target removes it (removeStaleTemporaries).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace swept {

/// Temporary names are `.swept-TTTTTTTT-PPPPPPPP-NNNN.tmp`, always
/// kTemporaryNameLength bytes, whatever the target's name: T is a 32-bit
/// hash of the target's file name (targetNameHash) (the last path component; the
/// temporary lies in the same folder), P the writing process's id and N a
/// counter, all lowercase hex. So a 255-byte target name still has a
/// temporary, and a later run can tell which target and which process a
/// temporary belongs to.
inline constexpr std::size_t kTemporaryNameLength = 33;

/// The temporary name for `targetName` (a file name, not a path), process
/// `pid` and counter `n`.
[[nodiscard]] std::string temporaryName(std::string_view targetName, std::uint32_t pid, std::uint32_t n);

/// The parts of a name that is one of swept's temporaries; nullopt-like
/// (ok false) for any other name.
struct TemporaryNameParts {
    bool ok = false;
    std::uint32_t targetHash = 0, pid = 0, counter = 0;
};
[[nodiscard]] TemporaryNameParts parseTemporaryName(std::string_view name) noexcept;

/// The hash temporaryName() writes for a target's file name: fnv1a64
/// (file_names.h) folded to 32 bits, high half XOR low half.
[[nodiscard]] std::uint32_t targetNameHash(std::string_view targetName) noexcept;

/// Registers `path` (absolute, or relative to a directory the process never
/// leaves) as a temporary to remove if the process is killed by a signal or
/// exits without removing it. Installs the handlers on first use. Returns a
/// handle for unregisterTemporary; -1 when the path does not fit a slot
/// (longer than PATH_MAX), which callers treat as an error before creating it.
[[nodiscard]] long registerTemporary(const std::string& path);

/// Forgets a registered temporary (after it was renamed into place or
/// removed). A handle of -1 is ignored.
void unregisterTemporary(long handle) noexcept;

/// How many temporaries are registered now (for tests).
[[nodiscard]] std::size_t registeredTemporaryCount() noexcept;

/// When this process started, in nanoseconds since the epoch (CLOCK_REALTIME).
[[nodiscard]] std::int64_t processStartNanoseconds() noexcept;

/// Removes, in `folder`, the temporaries of swept's naming that belong to
/// one of the targets named `targetNames` (file names in that folder) and
/// were left by a run that is over: the hash in the name is a target's, the
/// process id in it is not this process's and no process with that id
/// exists (kill(pid, 0) fails with ESRCH), and the file was last modified
/// before `notAfterNanoseconds` (this run's start, processStartNanoseconds():
/// a temporary being written now, by a process this one cannot see, is
/// left alone). One pass over the folder, whatever the number of targets.
/// Returns how many were removed. Files of any other name are never
/// touched, and neither are the temporaries of other targets (a hash that
/// happens to match another target's name only removes a file whose writer
/// is gone). A temporary whose writer's id has since been reused by a live
/// process stays until that process ends.
std::size_t removeStaleTemporaries(const std::string& folder, const std::vector<std::string>& targetNames,
                                   std::int64_t notAfterNanoseconds);

}  // namespace swept
