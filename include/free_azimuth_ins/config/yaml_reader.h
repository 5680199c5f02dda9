// Strict YAML reading for scenario files: every value is checked for type and range, every
// error names the file, line, key path, the value and what is accepted, and keys nobody read
// are reported as unknown instead of being ignored.
#pragma once

#include <initializer_list>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "free_azimuth_ins/config/config_error.h"

namespace fai {

class YamlMap {
 public:
  // `source` names the file in messages; `path` is the key path of this map ("" at the top).
  YamlMap(const YAML::Node& node, std::string source, std::string path);
  // Where each key path read so far is in the file ("file:line:col"), shared by sub-maps, so
  // that later validation errors can point at the line of the field they name.
  using Marks = std::map<std::string, std::string>;
  std::shared_ptr<Marks> marks() const { return marks_; }
  // "file:line:col" of the longest recorded key path that prefixes `field`, else the file.
  std::string locate(const std::string& field) const;

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback);
  double number(const std::string& key);  // required
  long integer(const std::string& key, long fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  // One of the given words.
  std::string choice(const std::string& key, std::initializer_list<const char*> options,
                     const std::string& fallback);
  // A list of exactly n numbers.
  std::vector<double> numbers(const std::string& key, size_t n, std::vector<double> fallback);
  YamlMap map(const std::string& key);  // required sub-map
  // A map element of a list read with node(): shares this map's marks.
  YamlMap child(const YAML::Node& node, const std::string& field_path) const;
  // The raw node of a key (marks it read); for lists the caller walks.
  YAML::Node node(const std::string& key);
  // A number given either directly or as the word `auto` (returns NaN for auto or absent).
  double numberOrAuto(const std::string& key);

  // Throws ConfigError for the first key that was never read.
  void finish() const;

  std::string where(const YAML::Node& n) const;  // "file:line:col"
  std::string field(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& value,
                         const std::string& expected) const;
  const std::string& source() const { return source_; }
  const YAML::Node& yaml() const { return node_; }

 private:
  double toNumber(const YAML::Node& n, const std::string& key) const;

  YAML::Node node_;
  std::string source_, path_;
  mutable std::set<std::string> read_;
  std::shared_ptr<Marks> marks_;
  void mark(const std::string& key) const;
};

// Parses YAML text; syntax errors and a key repeated within a mapping become ConfigError with
// the line (both lines for a repeat).
YAML::Node parseYaml(const std::string& text, const std::string& source);
// The largest scenario file read (readTextFile), bytes.
constexpr size_t kMaxScenarioBytes = size_t(16) << 20;
// The whole file, at most kMaxScenarioBytes; ConfigError naming it if it cannot be read.
std::string readTextFile(const std::string& path);

}  // namespace fai
