// Counts and byte sizes that saturate at the largest std::uint64_t instead
// of wrapping around: estimates for absurd inputs stay absurdly large.
#pragma once

#include <cstdint>
#include <limits>

namespace swept {

inline constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

/// x rounded down, 0 for x <= 0 or NaN, kSaturated from 2^64 up.
[[nodiscard]] constexpr std::uint64_t saturatingCount(double x) noexcept {
    if (!(x > 0.0)) return 0;
    if (x >= 18446744073709551616.0) return kSaturated;
    return static_cast<std::uint64_t>(x);
}

[[nodiscard]] constexpr std::uint64_t saturatingAdd(std::uint64_t a, std::uint64_t b) noexcept {
    return a > kSaturated - b ? kSaturated : a + b;
}

[[nodiscard]] constexpr std::uint64_t saturatingMul(std::uint64_t a, std::uint64_t b) noexcept {
    return (a != 0 && b > kSaturated / a) ? kSaturated : a * b;
}

}  // namespace swept
