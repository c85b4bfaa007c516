#pragma once
// The angle constants, once. Angles are radians inside the program and degrees where a
// person reads or types them (docs/conventions.md, "Frames, angles, units").
#include <numbers>

namespace pourlab {

inline constexpr double kPi = std::numbers::pi;
/// Radians per degree: degrees * kDegree is radians, radians / kDegree is degrees.
inline constexpr double kDegree = kPi / 180.0;

}  // namespace pourlab
