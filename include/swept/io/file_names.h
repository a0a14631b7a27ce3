// Object names as file names: one mapping, the same everywhere swept writes
// a file per object (`swept build -o DIR/`, `--prefix`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace swept {

/// The longest file name (one path component) the file systems swept
/// writes to accept, in bytes (NAME_MAX on Linux, macOS and the BSDs).
inline constexpr std::size_t kMaxFileNameBytes = 255;

/// `name` escaped into one safe path component: the bytes A-Z a-z 0-9 and
/// `.` `_` `-` stand for themselves, every other byte (`/`, `%`, spaces,
/// control characters, NUL, each byte of a UTF-8 sequence) is written as
/// %XX with two uppercase hex digits, and so is a `.` or `-` that would
/// start the result (no hidden file, no `..`, nothing read as an option).
/// Percent-encoding is injective: two names give the same text only if
/// they are the same name ("..", "__", "a/b", "a_b" and "a%2Fb" all differ).
[[nodiscard]] std::string escapeFileName(std::string_view name);

/// The file name `before` + escapeFileName(name) + `after` (such as ""
/// and ".obj", or "run_" and ".obj" for --prefix run), kept within
/// kMaxFileNameBytes: when the whole would be longer, the escaped name is
/// cut (never inside a %XX) and ends in `~` and 16 hex digits of a 64-bit
/// FNV-1a hash of the full name. `~` is never part of an escaped name, so a
/// shortened name cannot equal an unshortened one; two shortened names are
/// the same only when their first bytes and their hashes agree, which
/// callers must still check (a collision is an error there, not a silent
/// overwrite). Empty when even the hash does not fit beside `before` and
/// `after`.
[[nodiscard]] std::string fileNameFor(std::string_view name, std::string_view before, std::string_view after);

/// The extension of a path's last component, without the dot ("" when it
/// has none, or is a hidden name such as ".stl"): "gz" for "model.tar.gz",
/// "" for "dir.v2/model".
[[nodiscard]] std::string_view extensionOf(std::string_view path) noexcept;

/// Whether two texts are the same, ASCII letters in either case ("STL" and "stl").
[[nodiscard]] bool sameIgnoringCase(std::string_view a, std::string_view b) noexcept;

/// The 64-bit FNV-1a hash of the bytes (Fowler, Noll, Vo; offset basis
/// 14695981039346656037, prime 1099511628211).
[[nodiscard]] std::uint64_t fnv1a64(std::string_view bytes) noexcept;

}  // namespace swept
