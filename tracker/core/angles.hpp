// Angle constants and wrapping, shared by the tracker, the simulator and the tests.
#pragma once

#include <cmath>

namespace tracker {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

// a wrapped into [-pi, pi] (ties go to the even multiple of 2 pi, as std::remainder does).
inline double wrapToPi(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace tracker
