// The angle constants of the runtime and the app, defined once. Angles are
// radians everywhere but in the flags and files that say deg.
#pragma once

namespace gsp {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180;  // one degree in radians: deg * kDegToRad = rad
constexpr double kRadToDeg = 180 / kPi;  // one radian in degrees: rad * kRadToDeg = deg

}  // namespace gsp
