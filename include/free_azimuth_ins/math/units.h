// Unit conversions at the edges (files, messages, people): SI units and radians inside.
#pragma once

#include <cmath>

namespace fai {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kArcsecToRad = M_PI / (180.0 * 3600.0);
constexpr double kRadToArcsec = 180.0 / M_PI * 3600.0;
constexpr double kSecondsPerHour = 3600.0;

}  // namespace fai
