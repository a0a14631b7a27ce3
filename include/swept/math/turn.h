// Sine and cosine of rational fractions of a full turn, exact where they can be.
#pragma once

#include <cstdint>

namespace swept {

/// cos and sin of a fraction of a full turn.
struct CosSin {
    double cos = 1.0;
    double sin = 0.0;
};

/// (cos θ, sin θ) for θ = 2π·k/n, n > 0, any integer k.
///
/// The angle is reduced exactly in integers to an octant before any rounding
/// (the approach of Manifold's sind/cosd), so the results are exact at
/// multiples of 90° (cos(π/2) == 0, not 6e-17), the full turn k = n gives
/// exactly (1, 0) and a closed revolution or circle welds bit for bit, and
/// symmetric angles give values equal up to sign. Elsewhere the error is
/// below one ulp of std::sin / std::cos on an argument in [0, π/4].
[[nodiscard]] CosSin cosSinTurn(std::int64_t k, std::int64_t n) noexcept;

}  // namespace swept
