// A non-owning view of contiguous elements, the C++17 stand-in for std::span.
#pragma once

#include <cassert>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace swept {

/// View of `size()` contiguous elements of type T (T may be const).
/// Models pbrt's pstd::span and Manifold's VecView: cheap to copy, never owns.
template <class T>
class Span {
public:
    using value_type = std::remove_cv_t<T>;

    constexpr Span() noexcept = default;
    constexpr Span(T* data, std::size_t size) noexcept : data_(data), size_(size) {}

    template <class U, class A, class = std::enable_if_t<std::is_convertible_v<U (*)[], T (*)[]>>>
    Span(std::vector<U, A>& v) noexcept : data_(v.data()), size_(v.size()) {}

    template <class U, class A, class = std::enable_if_t<std::is_convertible_v<const U (*)[], T (*)[]>>>
    Span(const std::vector<U, A>& v) noexcept : data_(v.data()), size_(v.size()) {}

    template <class U, class = std::enable_if_t<std::is_convertible_v<U (*)[], T (*)[]>>>
    constexpr Span(Span<U> other) noexcept : data_(other.data()), size_(other.size()) {}

    [[nodiscard]] constexpr T* data() const noexcept { return data_; }
    [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
    [[nodiscard]] constexpr bool empty() const noexcept { return size_ == 0; }
    [[nodiscard]] constexpr T* begin() const noexcept { return data_; }
    [[nodiscard]] constexpr T* end() const noexcept { return data_ + size_; }
    [[nodiscard]] constexpr T& front() const noexcept { return data_[0]; }
    [[nodiscard]] constexpr T& back() const noexcept { return data_[size_ - 1]; }

    constexpr T& operator[](std::size_t i) const noexcept {
        assert(i < size_);
        return data_[i];
    }

    /// Elements [offset, offset + count).
    [[nodiscard]] constexpr Span subspan(std::size_t offset, std::size_t count) const noexcept {
        assert(offset + count <= size_);
        return Span(data_ + offset, count);
    }

private:
    T* data_ = nullptr;
    std::size_t size_ = 0;
};

}  // namespace swept
