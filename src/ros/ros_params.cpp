#include "free_azimuth_ins/ros/ros_params.h"

#include <cmath>

#include <ros/param.h>

namespace fai {
namespace ros_io {

namespace {
std::string show(const XmlRpc::XmlRpcValue& v) {
  XmlRpc::XmlRpcValue c = v;
  return "'" + c.toXml().substr(0, 120) + "'";
}
}  // namespace

RosParams::RosParams(const ros::NodeHandle& pnh) : pnh_(pnh) {}

double RosParams::number(const std::string& name, double fallback, double lo, double hi) {
  read_.insert(name);
  XmlRpc::XmlRpcValue v;
  if (!pnh_.getParam(name, v))
    return fallback;
  double x;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    x = static_cast<double>(v);
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    x = static_cast<int>(v);
  else
    throw ConfigError(full(name), show(v), "must be a number");
  requireRange(full(name), x, lo, hi);
  return x;
}

int RosParams::integer(const std::string& name, int fallback, int lo, int hi) {
  read_.insert(name);
  XmlRpc::XmlRpcValue v;
  if (!pnh_.getParam(name, v))
    return fallback;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt)
    throw ConfigError(full(name), show(v), "must be a whole number");
  const int x = static_cast<int>(v);
  if (x < lo || x > hi)
    throw ConfigError(full(name), std::to_string(x),
                      "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

bool RosParams::boolean(const std::string& name, bool fallback) {
  read_.insert(name);
  XmlRpc::XmlRpcValue v;
  if (!pnh_.getParam(name, v))
    return fallback;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
    throw ConfigError(full(name), show(v), "must be true or false");
  return static_cast<bool>(v);
}

std::string RosParams::text(const std::string& name, const std::string& fallback) {
  read_.insert(name);
  XmlRpc::XmlRpcValue v;
  if (!pnh_.getParam(name, v))
    return fallback;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
    throw ConfigError(full(name), show(v), "must be text");
  return static_cast<std::string>(v);
}

std::string RosParams::choice(const std::string& name, std::initializer_list<const char*> options,
                              const std::string& fallback) {
  const std::string v = text(name, fallback);
  std::string list;
  for (const char* o : options) {
    if (v == o)
      return v;
    list += (list.empty() ? "" : ", ") + std::string(o);
  }
  throw ConfigError(full(name), "'" + v + "'", "must be one of: " + list);
}

std::string RosParams::requiredGlobalText(const std::string& absolute_name) {
  std::string v;
  if (!ros::param::get(absolute_name, v) || v.empty())
    throw ConfigError(absolute_name, "(missing)",
                      "is required: the path of the scenario file every node of the suite reads");
  return v;
}

void RosParams::finish() const {
  std::vector<std::string> names;
  if (!ros::param::getParamNames(names))
    return;
  const std::string prefix = pnh_.getNamespace() + "/";
  std::string known;
  for (const auto& r : read_)
    known += (known.empty() ? "" : ", ") + r;
  for (const auto& n : names) {
    if (n.compare(0, prefix.size(), prefix) != 0)
      continue;
    const std::string key = n.substr(prefix.size(), n.find('/', prefix.size()) - prefix.size());
    if (!read_.count(key))
      throw ConfigError(n, "unknown parameter '" + key + "'",
                        "not a parameter of this node; known: " + known);
  }
}

}  // namespace ros_io
}  // namespace fai
