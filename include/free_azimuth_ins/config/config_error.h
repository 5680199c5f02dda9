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

// Text from a file, fit to quote in a message: a NUL would end what() early and control bytes
// would drive the terminal, so those (and bytes that are not valid UTF-8) are written as
// \0, \t, \n, \r or \xNN. Valid UTF-8 and a backslash itself are kept, so applying it twice
// changes nothing.
inline std::string visibleText(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += s[i++];
      continue;
    }
    // Length of a valid UTF-8 sequence starting here (0: not one).
    size_t n = c >= 0xC2 && c <= 0xDF   ? 2
               : c >= 0xE0 && c <= 0xEF ? 3
               : c >= 0xF0 && c <= 0xF4 ? 4
                                        : 0;
    for (size_t k = 1; n && k < n; ++k)
      if (i + k >= s.size() || (static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80)
        n = 0;
    if (n) {
      out.append(s, i, n);
      i += n;
      continue;
    }
    switch (c) {
      case 0:
        out += "\\0";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
    ++i;
  }
  return out;
}

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& field, const std::string& value, const std::string& expected)
      : std::runtime_error(visibleText(field) + ": " + visibleText(value) + " is invalid (" +
                           visibleText(expected) + ")"),
        field_(visibleText(field)),
        value_(visibleText(value)),
        expected_(visibleText(expected)) {}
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

// A bound to quote in a message ("at most X", "at least X"): the 3-significant-digit number
// next to v on the valid side (down for an upper bound, up for a lower one) that ok() accepts,
// as text the user can type; ok is tried on the number the text reads back as.
template <class Ok>
std::string quotedBound(double v, bool up, Ok ok) {
  if (!(v > 0.0) || !std::isfinite(v))
    return formatValue(v);
  const double p = std::pow(10.0, std::floor(std::log10(v)) - 2.0);
  double m = up ? std::ceil(v / p) : std::floor(v / p);
  for (int i = 0; i < 10; ++i, m += up ? 1.0 : -1.0) {
    char buf[40];  // whole numbers up to 1e7 in full ("4000", not "4e+03")
    const double x = m * p;
    if (x >= 1.0 && x < 1e7 && std::fabs(x - std::round(x)) < 1e-9 * x)
      std::snprintf(buf, sizeof buf, "%.0f", std::round(x));
    else
      std::snprintf(buf, sizeof buf, "%.3g", x);
    if (ok(std::strtod(buf, nullptr)))
      return buf;
  }
  return formatValue(v);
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
