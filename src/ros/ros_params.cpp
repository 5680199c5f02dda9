#include "free_azimuth_ins/ros/ros_params.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include <ros/param.h>

namespace fai {
namespace ros_io {

namespace {

// Where each node keeps the defaults it wrote back (per private namespace): a later start that
// finds a parameter still at the value it wrote takes it as not set, so a default derived from
// one run (a recorded run's subscriber counts, a scenario's output interval) never becomes the
// next run's setting on the same master.
constexpr const char* kWrittenDefaults = "/free_azimuth_ins/defaults_written";

std::string show(const XmlRpc::XmlRpcValue& v) {
  using X = XmlRpc::XmlRpcValue;
  switch (v.getType()) {
    case X::TypeString:
      return "'" + static_cast<const std::string&>(v).substr(0, 120) + "'";
    case X::TypeInt:
      return std::to_string(static_cast<const int&>(v));
    case X::TypeDouble:
      return formatValue(static_cast<const double&>(v));
    case X::TypeBoolean:
      return static_cast<const bool&>(v) ? "true" : "false";
    default:
      return "'" + v.toXml().substr(0, 120) + "'";
  }
}

const char* typeName(ParamSpec::Type t) {
  switch (t) {
    case ParamSpec::Type::kNumber:
      return "number";
    case ParamSpec::Type::kInteger:
      return "integer";
    case ParamSpec::Type::kBoolean:
      return "boolean";
    case ParamSpec::Type::kText:
      return "text";
  }
  return "?";
}

// Numbers for people: 100000, 0.1, 1e6, 1e-12 (the shortest text that reads back the same).
std::string compact(double v) {
  std::string s = formatValue(v);
  const size_t e = s.find('e');
  if (e == std::string::npos)
    return s;
  std::string mant = s.substr(0, e), exp = s.substr(e + 1);
  const bool neg = !exp.empty() && exp[0] == '-';
  if (!exp.empty() && (exp[0] == '+' || exp[0] == '-'))
    exp.erase(0, 1);
  while (exp.size() > 1 && exp[0] == '0')
    exp.erase(0, 1);
  return mant + "e" + (neg ? "-" : "") + exp;
}

// A YAML float that PyYAML (YAML 1.1: a dot, a signed exponent) and yaml-cpp both read as a
// float: 5.0, 0.002, 1.0e-6, 1.0e+7.
std::string yamlFloat(double v) {
  std::string s = compact(v);
  const size_t e = s.find('e');
  if (e != std::string::npos && s[e + 1] != '-')
    s.insert(e + 1, "+");
  const std::string mant = s.substr(0, e);
  if (mant.find('.') == std::string::npos)
    s.insert(mant.size(), ".0");
  return s;
}

std::string yamlText(const std::string& s) {
  static const std::set<std::string> keywords = {"true", "false", "yes", "no", "on", "off",
                                                 "null", "auto",  "y",   "n",  "~"};
  bool plain = !s.empty() && !keywords.count(s) &&
               (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_');
  for (char c : s)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                      c == '.' || c == '/');
  if (plain)
    return s;
  std::string q = "\"";
  for (char c : s)
    q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

std::string yamlDefault(const ParamSpec& p) {
  if (p.derived())
    return "auto";
  XmlRpc::XmlRpcValue v = p.fallback;
  switch (p.type) {
    case ParamSpec::Type::kNumber:
      return yamlFloat(static_cast<double>(v));
    case ParamSpec::Type::kInteger:
      return std::to_string(static_cast<int>(v));
    case ParamSpec::Type::kBoolean:
      return static_cast<bool>(v) ? "true" : "false";
    case ParamSpec::Type::kText:
      return yamlText(static_cast<std::string>(v));
  }
  return "";
}

std::string rangeText(const ParamSpec& p) {
  if (p.type != ParamSpec::Type::kNumber && p.type != ParamSpec::Type::kInteger)
    return "";
  return "[" + (p.lo_is_loop_step ? std::string("loop step") : compact(p.lo)) + ", " +
         compact(p.hi) + "]";
}

// "key: value" then the comment from column 29, wrapped at 99 columns.
void appendLine(std::ostringstream& out, const std::string& head, const std::string& comment) {
  constexpr size_t kColumn = 29, kWidth = 99;
  std::string line = head;
  if (comment.empty()) {
    out << line << "\n";
    return;
  }
  line += std::string(line.size() < kColumn - 1 ? kColumn - line.size() : 1, ' ') + "# ";
  std::istringstream words(comment);
  std::string w;
  bool first_word = true;
  while (words >> w) {
    if (!first_word && line.size() + 1 + w.size() > kWidth) {
      out << line << "\n";
      line = std::string(kColumn, ' ') + "#   ";
      first_word = true;
    }
    line += (first_word ? "" : " ") + w;
    first_word = false;
  }
  out << line << "\n";
}

ParamSpec make(const char* name, ParamSpec::Type type, XmlRpc::XmlRpcValue fallback, double lo,
               double hi, const char* unit, const char* help) {
  ParamSpec s;
  s.name = name;
  s.type = type;
  s.fallback = fallback;
  s.lo = lo;
  s.hi = hi;
  s.unit = unit;
  s.help = help;
  return s;
}

}  // namespace

ParamSpec ParamSpec::number(const char* name, double fallback, double lo, double hi,
                            const char* unit, const char* help) {
  return make(name, Type::kNumber, fallback, lo, hi, unit, help);
}
ParamSpec ParamSpec::numberAuto(const char* name, double lo, double hi, const char* unit,
                                const char* help) {
  return make(name, Type::kNumber, XmlRpc::XmlRpcValue(), lo, hi, unit, help);
}
ParamSpec ParamSpec::integer(const char* name, int fallback, int lo, int hi, const char* unit,
                             const char* help) {
  return make(name, Type::kInteger, fallback, lo, hi, unit, help);
}
ParamSpec ParamSpec::integerAuto(const char* name, int lo, int hi, const char* unit,
                                 const char* help) {
  return make(name, Type::kInteger, XmlRpc::XmlRpcValue(), lo, hi, unit, help);
}
ParamSpec ParamSpec::boolean(const char* name, bool fallback, const char* help) {
  return make(name, Type::kBoolean, fallback, 0, 0, "", help);
}
ParamSpec ParamSpec::text(const char* name, const char* fallback, const char* help) {
  return make(name, Type::kText, std::string(fallback), 0, 0, "", help);
}
ParamSpec ParamSpec::textAuto(const char* name, const char* help) {
  return make(name, Type::kText, XmlRpc::XmlRpcValue(), 0, 0, "", help);
}

void checkTable(const std::string& section, const std::vector<ParamSpec>& specs) {
  std::set<std::string> names;
  for (const auto& p : specs) {
    const std::string where = section + "." + p.name + ": ";
    if (p.name.empty() || !names.insert(p.name).second)
      throw std::logic_error(where + "empty or listed twice");
    if (p.help.empty())
      throw std::logic_error(where + "no help text");
    const bool ranged = p.type == ParamSpec::Type::kNumber || p.type == ParamSpec::Type::kInteger;
    if (ranged && !(p.lo <= p.hi))
      throw std::logic_error(where + "lo > hi");
    if (p.derived())
      continue;
    XmlRpc::XmlRpcValue v = p.fallback;
    using X = XmlRpc::XmlRpcValue;
    const X::Type want = p.type == ParamSpec::Type::kNumber    ? X::TypeDouble
                         : p.type == ParamSpec::Type::kInteger ? X::TypeInt
                         : p.type == ParamSpec::Type::kBoolean ? X::TypeBoolean
                                                               : X::TypeString;
    if (v.getType() != want)
      throw std::logic_error(where + "the default is not a " + typeName(p.type));
    const double x = p.type == ParamSpec::Type::kNumber    ? static_cast<double>(v)
                     : p.type == ParamSpec::Type::kInteger ? static_cast<int>(v)
                                                           : 0.0;
    if (ranged && (!(x <= p.hi) || (!p.lo_is_loop_step && !(x >= p.lo))))
      throw std::logic_error(where + "the default " + compact(x) + " is outside " + rangeText(p));
  }
}

std::string paramsYaml(const std::string& section, const std::string& note,
                       const std::vector<ParamSpec>& specs) {
  std::ostringstream out;
  appendLine(out, section + ":", note);
  for (const auto& p : specs) {
    std::string comment = p.unit;
    const std::string range = rangeText(p);
    if (!range.empty())
      comment += (comment.empty() ? "" : ", ") + range;
    comment += (comment.empty() ? "" : ": ") + p.help;
    appendLine(out, "  " + p.name + ": " + yamlDefault(p), comment);
  }
  return out.str();
}

RosParams::RosParams(const ros::NodeHandle& pnh)
    : pnh_(pnh), written_ns_(kWrittenDefaults + pnh.getNamespace()) {
  if (ros::param::get(pnh_.getNamespace(), given_) &&
      given_.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw ConfigError(pnh_.getNamespace(), show(given_),
                      "must be the node's namespace of parameters, not a value");
  if (ros::param::get(written_ns_, written_) &&
      written_.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    written_ = XmlRpc::XmlRpcValue();
}

void RosParams::load(const std::vector<ParamSpec>& specs,
                     const std::map<std::string, DerivedDefault>& derived, double loop_step) {
  using X = XmlRpc::XmlRpcValue;
  for (const auto& p : specs) {
    if (values_.count(p.name))
      throw std::logic_error("parameter " + p.name + " is in two tables of one node");
    bool set = given_.valid() && given_.hasMember(p.name);
    X v = set ? given_[p.name] : X();
    // A value this node wrote back as its default last time is not a setting.
    if (set && written_.valid() && written_.hasMember(p.name) && written_[p.name] == v)
      set = false;
    Entry e{p.type, X(), !set};
    if (!set) {
      if (!p.derived()) {
        e.value = p.fallback;
      } else {
        const auto d = derived.find(p.name);
        if (d == derived.end())
          throw std::logic_error("parameter " + p.name + " has no derived default");
        e.value = d->second.get();
        if (p.type == ParamSpec::Type::kNumber && e.value.getType() == X::TypeInt)
          e.value = X(static_cast<double>(static_cast<int>(e.value)));
      }
      values_[p.name] = e;
      order_.push_back(p.name);
      continue;
    }
    const std::string name = full(p.name);
    switch (p.type) {
      case ParamSpec::Type::kNumber: {
        double x;
        if (v.getType() == X::TypeDouble)
          x = static_cast<double>(v);
        else if (v.getType() == X::TypeInt)
          x = static_cast<int>(v);
        else
          throw ConfigError(name, show(v), "must be a number");
        if (p.lo_is_loop_step) {
          // Within rounding of one step: an interval of exactly the loop step is accepted.
          requireFinite(name, x);
          if (!(x >= loop_step * 0.999 && x <= p.hi))
            throw ConfigError(name, formatValue(x),
                              "must be in [" + formatValue(loop_step) + ", " + formatValue(p.hi) +
                                  "]: at least the loop step");
        } else {
          requireRange(name, x, p.lo, p.hi);
        }
        e.value = X(x);
        break;
      }
      case ParamSpec::Type::kInteger: {
        if (v.getType() != X::TypeInt)
          throw ConfigError(name, show(v), "must be a whole number");
        const int x = static_cast<int>(v);
        if (x < p.lo || x > p.hi)
          throw ConfigError(name, std::to_string(x),
                            "must be in [" + std::to_string(static_cast<long long>(p.lo)) + ", " +
                                std::to_string(static_cast<long long>(p.hi)) + "]");
        e.value = v;
        break;
      }
      case ParamSpec::Type::kBoolean:
        if (v.getType() != X::TypeBoolean)
          throw ConfigError(name, show(v), "must be true or false");
        e.value = v;
        break;
      case ParamSpec::Type::kText:
        if (v.getType() != X::TypeString)
          throw ConfigError(name, show(v), "must be text");
        e.value = v;
        break;
    }
    values_[p.name] = e;
    order_.push_back(p.name);
  }
}

const XmlRpc::XmlRpcValue& RosParams::value(const std::string& name, ParamSpec::Type type) const {
  const auto it = values_.find(name);
  if (it == values_.end())
    throw std::logic_error("parameter " + name + " is in no loaded table");
  if (it->second.type != type)
    throw std::logic_error("parameter " + name + " is not a " + typeName(type));
  return it->second.value;
}

double RosParams::number(const std::string& name) const {
  return static_cast<const double&>(value(name, ParamSpec::Type::kNumber));
}
int RosParams::integer(const std::string& name) const {
  return static_cast<const int&>(value(name, ParamSpec::Type::kInteger));
}
bool RosParams::boolean(const std::string& name) const {
  return static_cast<const bool&>(value(name, ParamSpec::Type::kBoolean));
}
const std::string& RosParams::text(const std::string& name) const {
  return static_cast<const std::string&>(value(name, ParamSpec::Type::kText));
}

double RosParams::number(const std::string& name, double fallback, double lo, double hi) {
  load({ParamSpec::number(name.c_str(), fallback, lo, hi, "", "-")});
  return number(name);
}
int RosParams::integer(const std::string& name, int fallback, int lo, int hi) {
  load({ParamSpec::integer(name.c_str(), fallback, lo, hi, "", "-")});
  return integer(name);
}
bool RosParams::boolean(const std::string& name, bool fallback) {
  load({ParamSpec::boolean(name.c_str(), fallback, "-")});
  return boolean(name);
}
std::string RosParams::text(const std::string& name, const std::string& fallback) {
  load({ParamSpec::text(name.c_str(), fallback.c_str(), "-")});
  return text(name);
}

std::string RosParams::requiredGlobalText(const std::string& absolute_name) {
  std::string v;
  if (!ros::param::get(absolute_name, v) || v.empty())
    throw ConfigError(absolute_name, "(missing)",
                      "is required: the path of the scenario file every node of the suite reads");
  return v;
}

void RosParams::finish() {
  if (given_.valid()) {
    for (const auto& kv : given_) {
      if (values_.count(kv.first))
        continue;
      std::string known;
      for (const auto& n : order_)
        known += (known.empty() ? "" : ", ") + n;
      throw ConfigError(full(kv.first), "unknown parameter '" + kv.first + "'",
                        "not a parameter of this node; known: " + known);
    }
  }
  // The effective values, for `rosparam get`; the defaults also under kWrittenDefaults.
  XmlRpc::XmlRpcValue written;
  for (const auto& n : order_) {
    const Entry& e = values_.at(n);
    if (!e.defaulted)
      continue;
    pnh_.setParam(n, e.value);
    written[n] = e.value;
  }
  if (written.valid())
    ros::param::set(written_ns_, written);
  else if (written_.valid())
    ros::param::del(written_ns_);
}

}  // namespace ros_io
}  // namespace fai
