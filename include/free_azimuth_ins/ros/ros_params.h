// A node's parameters, loaded and validated in one place: every value is checked for type and
// range, errors name the parameter, the value and the accepted range, and parameters in the
// node's private namespace that nothing reads are reported as unknown.
#pragma once

#include <initializer_list>
#include <set>
#include <string>

#include <ros/node_handle.h>

#include "free_azimuth_ins/config/config_error.h"

namespace fai {
namespace ros_io {

class RosParams {
 public:
  explicit RosParams(const ros::NodeHandle& pnh);
  double number(const std::string& name, double fallback, double lo, double hi);
  int integer(const std::string& name, int fallback, int lo, int hi);
  bool boolean(const std::string& name, bool fallback);
  std::string text(const std::string& name, const std::string& fallback);
  std::string choice(const std::string& name, std::initializer_list<const char*> options,
                     const std::string& fallback);
  // A required string parameter at an absolute name (e.g. /free_azimuth_ins/scenario).
  static std::string requiredGlobalText(const std::string& absolute_name);
  // Throws ConfigError for the first private parameter nobody read.
  void finish() const;

 private:
  std::string full(const std::string& name) const { return pnh_.getNamespace() + "/" + name; }
  ros::NodeHandle pnh_;
  std::set<std::string> read_;
};

}  // namespace ros_io
}  // namespace fai
