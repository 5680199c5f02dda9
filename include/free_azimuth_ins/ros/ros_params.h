// A node's parameters from one table (ParamSpec: name, type, default, range, unit, help): the
// node loads and validates them from it, writes the effective values back to the parameter
// server (so `rosparam get` shows what the node uses), and config/nodes.yaml is generated from
// the same tables (node_params.h). Errors name the parameter, the value and the accepted range;
// parameters in the node's private namespace that no table lists are reported as unknown.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include <ros/node_handle.h>

#include "free_azimuth_ins/config/config_error.h"

namespace fai {
namespace ros_io {

struct ParamSpec {
  enum class Type { kNumber, kInteger, kBoolean, kText };
  std::string name;
  Type type = Type::kNumber;
  XmlRpc::XmlRpcValue fallback;  // the default; invalid: derived at start-up ("auto")
  double lo = 0.0, hi = 0.0;     // accepted range of a number or an integer (inclusive)
  bool lo_is_loop_step = false;  // the lower bound is the scenario's loop step instead of lo
  std::string unit, help;

  // The table's rows. `auto` variants: a default the node derives at start-up.
  static ParamSpec number(const char* name, double fallback, double lo, double hi, const char* unit,
                          const char* help);
  static ParamSpec numberAuto(const char* name, double lo, double hi, const char* unit,
                              const char* help);
  static ParamSpec integer(const char* name, int fallback, int lo, int hi, const char* unit,
                           const char* help);
  static ParamSpec integerAuto(const char* name, int lo, int hi, const char* unit,
                               const char* help);
  static ParamSpec boolean(const char* name, bool fallback, const char* help);
  static ParamSpec text(const char* name, const char* fallback, const char* help);
  static ParamSpec textAuto(const char* name, const char* help);
  // Bounded below by the loop step (e.g. an interval in steps of the loop).
  ParamSpec atLeastLoopStep() const {
    ParamSpec s = *this;
    s.lo_is_loop_step = true;
    return s;
  }
  bool derived() const { return !fallback.valid(); }
};

// Throws std::logic_error for a table that contradicts itself (a default outside its range or
// of the wrong type, lo > hi, a name twice, no help): a programming error, caught by the tests.
void checkTable(const std::string& section, const std::vector<ParamSpec>& specs);

// One table as YAML: `section:` and a line per parameter, `name: default  # unit, range: help`
// (wrapped at 99 columns); the format of config/nodes.yaml.
std::string paramsYaml(const std::string& section, const std::string& note,
                       const std::vector<ParamSpec>& specs);

// A default known only at start-up: a value, or a function of the parameters listed before it
// in the table (evaluated only when the parameter is not set).
class DerivedDefault {
 public:
  DerivedDefault(double v) : value_(v) {}              // NOLINT: implicit by design
  DerivedDefault(int v) : value_(v) {}                 // NOLINT
  DerivedDefault(const std::string& v) : value_(v) {}  // NOLINT
  template <class F, class = std::enable_if_t<std::is_invocable_v<F>>>
  DerivedDefault(F f)  // NOLINT
      : compute_([f] { return XmlRpc::XmlRpcValue(f()); }) {}
  XmlRpc::XmlRpcValue get() const { return compute_ ? compute_() : value_; }

 private:
  XmlRpc::XmlRpcValue value_;
  std::function<XmlRpc::XmlRpcValue()> compute_;
};

class RosParams {
 public:
  // Reads the node's private namespace once (and the defaults it wrote on its last start).
  explicit RosParams(const ros::NodeHandle& pnh);
  // Loads and validates every parameter of `specs` (in table order): a set value is checked for
  // type and range (ConfigError naming parameter, value and range), an unset one takes the
  // table's default or, for `auto`, derived.at(name). loop_step bounds lo_is_loop_step rows.
  void load(const std::vector<ParamSpec>& specs,
            const std::map<std::string, DerivedDefault>& derived = {}, double loop_step = 0.0);
  // The effective values (std::logic_error for a name no loaded table has, or the wrong type).
  double number(const std::string& name) const;
  int integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  // One parameter at a time, for a node without a table yet (loads a one-row table).
  // TODO(params): remove once platform_visualizer loads platformVisualizerParams().
  double number(const std::string& name, double fallback, double lo, double hi);
  int integer(const std::string& name, int fallback, int lo, int hi);
  bool boolean(const std::string& name, bool fallback);
  std::string text(const std::string& name, const std::string& fallback);
  // A required string parameter at an absolute name (e.g. /free_azimuth_ins/scenario).
  static std::string requiredGlobalText(const std::string& absolute_name);
  // After the last load: throws ConfigError for the first private parameter no table lists,
  // then writes every defaulted value back to the parameter server.
  void finish();

 private:
  struct Entry {
    ParamSpec::Type type;
    XmlRpc::XmlRpcValue value;
    bool defaulted;
  };
  const XmlRpc::XmlRpcValue& value(const std::string& name, ParamSpec::Type type) const;
  std::string full(const std::string& name) const { return pnh_.getNamespace() + "/" + name; }
  ros::NodeHandle pnh_;
  XmlRpc::XmlRpcValue given_;    // the private namespace at start-up (a struct, or invalid)
  XmlRpc::XmlRpcValue written_;  // the defaults this node wrote back on its last start
  std::string written_ns_;
  std::map<std::string, Entry> values_;
  std::vector<std::string> order_;  // table order, for the messages
};

}  // namespace ros_io
}  // namespace fai
