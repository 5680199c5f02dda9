// Configuration errors: every rejected value names its field, the value and what is accepted.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace free_azimuth_ins {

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

inline std::string formatValue(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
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

}  // namespace free_azimuth_ins
