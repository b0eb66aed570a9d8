// Degrees and radians. Every editable angle (twist-bend-twist xzx, limits, camera yaw and pitch)
// is in degrees; Eigen and <cmath> take radians.
#pragma once

#include <numbers>

namespace marionette {

inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

constexpr double Radians(double degrees) { return degrees * kRadiansPerDegree; }
constexpr double Degrees(double radians) { return radians * kDegreesPerRadian; }

}  // namespace marionette
