// Errors outside the core.
//
// The core (math, curve, sampling, frame, surface, mesh) reports failures
// as std::optional or a status enum and never prints. Above it, in io, in
// the scene where it talks to users, and in the apps, one convention holds:
//
// - A step that can fail returns Expected<T>: its value, or an error whose
//   message is a complete sentence for the user that names the file and
//   the cause ("cannot read 'a.swp': No such file or directory"). Classes
//   that hold a resource (AtomicFile) say the same with ok() and error().
// - Diagnostics about the input (a parse error at a line and column) are
//   collected as Diagnostic values, so that one run reports them all.
// - Nothing below the apps prints or exits. A command prints each message
//   once, on standard error, prefixed with what the user ran ("swept: ",
//   "swept view: "), and maps the failure to the program's exit status:
//   1 for bad input or a failed write, 2 for bad usage.
// - No exception crosses a layer: where a library underneath throws (CLI11,
//   the renderer), the caller catches it at once and turns it into a message.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace swept {

/// The error half of an Expected: what went wrong, in words for the user.
struct Error {
    std::string message;
};

/// A value of T, or an error E (by default a message) saying why there is none.
template <class T, class E = Error>
class Expected {
public:
    Expected(T value) : value_(std::move(value)) {}  // NOLINT: implicit, as std::expected
    Expected(E error) : error_(std::move(error)) {}  // NOLINT

    [[nodiscard]] bool ok() const noexcept { return value_.has_value(); }
    explicit operator bool() const noexcept { return ok(); }

    /// The value; only when ok().
    [[nodiscard]] T& operator*() & { return *value_; }
    [[nodiscard]] const T& operator*() const& { return *value_; }
    [[nodiscard]] T&& operator*() && { return std::move(*value_); }
    [[nodiscard]] T* operator->() { return &*value_; }
    [[nodiscard]] const T* operator->() const { return &*value_; }

    /// Why there is no value; only when !ok().
    [[nodiscard]] const E& error() const noexcept { return error_; }

private:
    std::optional<T> value_;
    E error_{};
};

}  // namespace swept
