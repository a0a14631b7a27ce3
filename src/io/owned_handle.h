// A C library's handle owned by value: released once, by the function that
// library gives for it, when the owner goes out of scope.
#pragma once

namespace swept {

/// Owns `Handle` (a pointer type) and calls Release on it unless it is null.
/// Not copyable; several declared in a row are released in reverse order.
template <class Handle, auto Release>
class OwnedHandle {
public:
    OwnedHandle() = default;
    explicit OwnedHandle(Handle handle) noexcept : handle_(handle) {}
    OwnedHandle(const OwnedHandle&) = delete;
    OwnedHandle& operator=(const OwnedHandle&) = delete;
    ~OwnedHandle() {
        if (handle_ != nullptr) Release(handle_);
    }

    [[nodiscard]] Handle get() const noexcept { return handle_; }
    /// Where a library's create function writes a new handle (FT_New_Face);
    /// only while none is held.
    [[nodiscard]] Handle* out() noexcept { return &handle_; }

private:
    Handle handle_ = nullptr;
};

}  // namespace swept
