#include "free_azimuth_ins/config/yaml_reader.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace fai {

namespace {
std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull())
    return "(empty)";
  if (n.IsScalar())
    return "'" + n.Scalar() + "'";
  if (n.IsSequence())
    return "a list";
  return "a map";
}
}  // namespace

namespace {
std::string at(const std::string& source, const YAML::Mark& m) {
  return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// yaml-cpp keeps every pair of a mapping but node[key] finds the first, so a repeated key
// would silently lose its later value: walk the whole document and reject repeats, naming both.
void rejectDuplicateKeys(const YAML::Node& n, const std::string& source, const std::string& path) {
  if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i)
      rejectDuplicateKeys(n[i], source, path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!n.IsMap())
    return;
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar())
      continue;
    const std::string& k = kv.first.Scalar();
    const std::string f = path.empty() ? k : path + "." + k;
    const auto it = seen.find(k);
    if (it != seen.end())
      throw ConfigError(at(source, kv.first.Mark()) + ": " + f, "duplicate key '" + k + "'",
                        "already given on line " + std::to_string(it->second.line + 1) + " (" +
                            at(source, it->second) + "): give each key once");
    seen.emplace(k, kv.first.Mark());
    rejectDuplicateKeys(kv.second, source, f);
  }
}
}  // namespace

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(at(source, e.mark), "the file", "is not valid YAML: " + e.msg);
  }
  rejectDuplicateKeys(root, source, "");
  return root;
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ConfigError(path, "the file", "cannot be opened for reading");
  // Bounded, in blocks: a scenario is a few kB; /dev/zero or a pipe must not fill the memory.
  std::string text;
  char buf[1 << 14];
  while (in) {
    in.read(buf, sizeof buf);
    const size_t n = static_cast<size_t>(in.gcount());
    if (text.size() + n > kMaxScenarioBytes)
      throw ConfigError(path, "the file",
                        "is larger than " + std::to_string(kMaxScenarioBytes) +
                            " bytes, the limit for a scenario (a scenario is a few kB; samples "
                            "of a long track belong in a track file: route type track_file)");
    text.append(buf, n);
  }
  if (in.bad())
    throw ConfigError(path, "the file", "cannot be read");
  return text;
}

YamlMap::YamlMap(const YAML::Node& node, std::string source, std::string path)
    : node_(node),
      source_(std::move(source)),
      path_(std::move(path)),
      marks_(std::make_shared<Marks>()) {
  if (!node_.IsMap())
    throw ConfigError(where(node_) + ": " + (path_.empty() ? std::string("(top level)") : path_),
                      describe(node_), "must be a map of keys");
}

void YamlMap::mark(const std::string& key) const {
  const YAML::Node n = node_[key];
  (*marks_)[field(key)] = where(n.IsDefined() ? n : node_);
}

std::string YamlMap::locate(const std::string& f) const {
  std::string best = source_;
  size_t best_len = 0;
  for (const auto& kv : *marks_) {
    const std::string& k = kv.first;
    if (k.size() > best_len && f.compare(0, k.size(), k) == 0 &&
        (f.size() == k.size() || f[k.size()] == '.' || f[k.size()] == '[')) {
      best = kv.second;
      best_len = k.size();
    }
  }
  return best;
}

YamlMap YamlMap::child(const YAML::Node& node, const std::string& field_path) const {
  YamlMap m(node, source_, field_path);
  m.marks_ = marks_;
  (*marks_)[field_path] = where(node);
  return m;
}

std::string YamlMap::where(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.line < 0)
    return source_;
  return source_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void YamlMap::fail(const std::string& key, const std::string& value,
                   const std::string& expected) const {
  const YAML::Node n = node_[key];
  throw ConfigError(where(n.IsDefined() ? n : node_) + ": " + field(key), value, expected);
}

bool YamlMap::has(const std::string& key) const {
  const YAML::Node n = node_[key];
  return n.IsDefined() && !n.IsNull();
}

YAML::Node YamlMap::node(const std::string& key) {
  read_.insert(key);
  mark(key);
  return node_[key];
}

double YamlMap::toNumber(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar())
    fail(key, describe(n), "must be a number");
  const std::string& s = n.Scalar();
  // YAML's own spellings of the special values: caught as non-finite, not as "text".
  static const std::set<std::string> special = {".nan", ".NaN",  ".NAN",  ".inf",  ".Inf",
                                                ".INF", "-.inf", "-.Inf", "-.INF", "+.inf"};
  if (special.count(s))
    fail(key, "'" + s + "'", "must be a finite number");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size())  // all of it: a NUL inside is not an end
    fail(key, "'" + s + "'", "must be a number");
  if (!std::isfinite(v))
    fail(key, "'" + s + "'", "must be a finite number");
  return v;
}

double YamlMap::number(const std::string& key, double fallback) {
  read_.insert(key);
  mark(key);
  return has(key) ? toNumber(node_[key], key) : fallback;
}

double YamlMap::number(const std::string& key) {
  read_.insert(key);
  mark(key);
  if (!has(key))
    fail(key, "(missing)", "is required");
  return toNumber(node_[key], key);
}

double YamlMap::numberOrAuto(const std::string& key) {
  read_.insert(key);
  mark(key);
  if (!has(key))
    return std::numeric_limits<double>::quiet_NaN();
  const YAML::Node n = node_[key];
  if (n.IsScalar() && n.Scalar() == "auto")
    return std::numeric_limits<double>::quiet_NaN();
  return toNumber(n, key);
}

long YamlMap::integer(const std::string& key, long fallback) {
  const double v = number(key, double(fallback));
  if (v != std::floor(v) || std::fabs(v) > 1e15)
    fail(key, formatValue(v), "must be a whole number");
  return static_cast<long>(v);
}

bool YamlMap::boolean(const std::string& key, bool fallback) {
  read_.insert(key);
  mark(key);
  if (!has(key))
    return fallback;
  const YAML::Node n = node_[key];
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "yes")
      return true;
    if (s == "false" || s == "False" || s == "no")
      return false;
  }
  fail(key, describe(n), "must be true or false");
}

std::string YamlMap::text(const std::string& key, const std::string& fallback) {
  read_.insert(key);
  mark(key);
  if (!has(key))
    return fallback;
  const YAML::Node n = node_[key];
  if (!n.IsScalar())
    fail(key, describe(n), "must be text");
  return n.Scalar();
}

std::string YamlMap::choice(const std::string& key, std::initializer_list<const char*> options,
                            const std::string& fallback) {
  const std::string v = text(key, fallback);
  std::string list;
  for (const char* o : options) {
    if (v == o)
      return v;
    list += (list.empty() ? "" : ", ") + std::string(o);
  }
  fail(key, "'" + v + "'", "must be one of: " + list);
}

std::vector<double> YamlMap::numbers(const std::string& key, size_t n,
                                     std::vector<double> fallback) {
  read_.insert(key);
  mark(key);
  if (!has(key))
    return fallback;
  const YAML::Node l = node_[key];
  if (!l.IsSequence() || l.size() != n)
    fail(key, describe(l), "must be a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (size_t i = 0; i < n; ++i)
    out.push_back(toNumber(l[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

YamlMap YamlMap::map(const std::string& key) {
  read_.insert(key);
  mark(key);
  if (!has(key))
    fail(key, "(missing)", "is required");
  return child(node_[key], field(key));
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (!read_.count(k)) {
      std::string known;
      for (const auto& r : read_)
        known += (known.empty() ? "" : ", ") + r;
      throw ConfigError(where(kv.first) + ": " + field(k), "unknown key '" + k + "'",
                        "not a setting here; known keys: " + known);
    }
  }
}

}  // namespace fai
