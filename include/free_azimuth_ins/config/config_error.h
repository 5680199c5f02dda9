// Configuration errors: every rejected value names its field, the value and what is accepted.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "free_azimuth_ins/math/units.h"

namespace fai {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& field, const std::string& value, const std::string& expected)
      : std::runtime_error(field + ": " + value + " is invalid (" + expected + ")"),
        field_(field),
        value_(value),
        expected_(expected) {}
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string field_, value_, expected_;
};

// Shortest text that reads back as the same double.
inline std::string formatValue(double v) {
  char buf[40];
  for (int p = 6; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v || !std::isfinite(v))
      break;
  }
  return buf;
}

// Validation helpers used by every parameter struct's validate().
inline void requireFinite(const std::string& field, double v) {
  if (!std::isfinite(v))
    throw ConfigError(field, formatValue(v), "must be a finite number");
}
inline void requirePositive(const std::string& field, double v) {
  requireFinite(field, v);
  if (!(v > 0.0))
    throw ConfigError(field, formatValue(v), "must be > 0");
}
inline void requireNonNegative(const std::string& field, double v) {
  requireFinite(field, v);
  if (!(v >= 0.0))
    throw ConfigError(field, formatValue(v), "must be >= 0");
}
inline void requireRange(const std::string& field, double v, double lo, double hi) {
  requireFinite(field, v);
  if (!(v >= lo && v <= hi))
    throw ConfigError(field, formatValue(v),
                      "must be in [" + formatValue(lo) + ", " + formatValue(hi) + "]");
}

// Angles are held in radians but named, shown and bounded in degrees, as users write them.
inline void requireAngleFinite(const std::string& field_deg, double rad) {
  requireFinite(field_deg, rad * kRadToDeg);
}
inline void requireAngleRange(const std::string& field_deg, double rad, double lo_deg,
                              double hi_deg) {
  requireRange(field_deg, rad * kRadToDeg, lo_deg, hi_deg);
}
inline void requireAnglePositive(const std::string& field_deg, double rad) {
  requirePositive(field_deg, rad * kRadToDeg);
}

}  // namespace fai
