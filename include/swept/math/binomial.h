// Binomial coefficients for Bernstein and B-spline algebra.
#pragma once

namespace swept {

/// C(n, k) = n! / (k! (n - k)!) as a double for 0 <= k <= n, by the product
/// prod_{i=1}^{k} (n - k + i) / i, never by factorials: exact while the
/// partial products stay below 2^53 (for every n <= 50).
[[nodiscard]] constexpr double binomial(int n, int k) noexcept {
    double b = 1.0;
    for (int i = 1; i <= k; ++i) b = b * static_cast<double>(n - k + i) / static_cast<double>(i);
    return b;
}

}  // namespace swept
