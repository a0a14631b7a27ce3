// Mathematical constants, each the double nearest its value.
#pragma once

namespace swept {

inline constexpr double kPi = 3.14159265358979323846264338327950288;
inline constexpr double kTwoPi = 6.28318530717958647692528676655900577;
/// One degree in radians: the double nearest π / 180 (not kPi / 180,
/// which rounds twice).
inline constexpr double kDegree = 0.01745329251994329576923690768488613;

}  // namespace swept
