// Reading a whole file into memory.
#pragma once

#include <iosfwd>
#include <string>

#include "swept/io/expected.h"

namespace swept {

/// Why readFile found no contents.
struct ReadError {
    std::string message;  ///< "cannot read 'PATH': REASON" (REASON from errno)
    bool opened = false;  ///< the file opened, and reading it failed
};

/// Every byte of the file at `path`, unchanged (binary: no newline
/// translation), or why not. A directory is not refused here: callers that
/// must tell it apart ask std::filesystem::is_directory first.
[[nodiscard]] Expected<std::string, ReadError> readFile(const std::string& path);

/// Every byte left in `in` (standard input, say); an error only when the
/// stream fails (badbit), with the message "cannot read NAME".
[[nodiscard]] Expected<std::string, ReadError> readAll(std::istream& in, const std::string& name);

}  // namespace swept
