#include "swept/math/turn.h"

#include <cassert>
#include <cmath>

namespace swept {

CosSin cosSinTurn(std::int64_t k, std::int64_t n) noexcept {
    assert(n > 0);
    // Reduce k to [0, n): the angle is 2π·k/n.
    k %= n;
    if (k < 0) k += n;
    // In units of one eighth of a turn, the angle is 8k/n. Split it into an
    // octant o = floor(8k/n) and the remainder r = 8k - o·n in [0, n), all in
    // exact integers (8k < 8n fits in 64 bits for any n < 2^60).
    const std::int64_t eightK = 8 * k;
    const std::int64_t octant = eightK / n;
    const std::int64_t r = eightK - octant * n;
    // Inside an octant, work with the angle measured from the nearer
    // multiple of 90°, which is at most 45°, so that cos and sin are taken of
    // a small argument: even octants measure phi = (π/4)·r/n upward from
    // 90°·(o/2), odd octants phi = (π/4)·(n - r)/n downward from 90°·((o+1)/2).
    constexpr double kQuarterPi = 0.78539816339744830961566084581988;
    const bool even = (octant % 2) == 0;
    const double phi = kQuarterPi * static_cast<double>(even ? r : n - r) / static_cast<double>(n);
    const double c = (r == 0 && even) ? 1.0 : std::cos(phi);
    const double s = (r == 0 && even) ? 0.0 : std::sin(phi);
    // Quadrant q of the reference multiple of 90°, and the sign of phi.
    const std::int64_t q = even ? octant / 2 : (octant + 1) / 2;
    const double ps = even ? s : -s;  // sin of the signed offset from q·90°
    switch (q % 4) {
        case 0:
            return {c, ps};
        case 1:
            return {-ps, c};
        case 2:
            return {-c, -ps};
        default:
            return {ps, -c};
    }
}

}  // namespace swept
