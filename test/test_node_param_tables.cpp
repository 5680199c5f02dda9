// The nodes' parameter tables (node_params.h) and the documentation generated from them: no
// roscore (the tables are static; loading them on a parameter server is the node_params
// rostest's part).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "free_azimuth_ins/ros/node_params.h"

namespace {

using fai::ros_io::ParamSpec;
namespace fr = fai::ros_io;

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// config/nodes.yaml is what the tables generate: the documentation cannot drift from the code.
TEST(NodeParamTables, ConfigNodesYamlIsGenerated) {
  const std::string file = readFile("config/nodes.yaml");  // the tests run in the source tree
  ASSERT_FALSE(file.empty()) << "cannot read config/nodes.yaml";
  const std::string generated = fr::nodesYaml();
  if (file == generated)
    return;
  std::istringstream a(file), b(generated);
  std::string la, lb;
  int line = 0;
  while (true) {
    ++line;
    const bool more_a = static_cast<bool>(std::getline(a, la));
    const bool more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b)
      break;
    if (la != lb || more_a != more_b) {
      ADD_FAILURE() << "config/nodes.yaml:" << line
                    << " differs from the tables:\n  file:      " << (more_a ? la : "(end)")
                    << "\n  generated: " << (more_b ? lb : "(end)")
                    << "\nregenerate: rosrun free_azimuth_ins node_params > config/nodes.yaml";
      return;
    }
  }
}

// Every default reads back from the YAML as the table's value and type (an independent check of
// the writer's number and text formats), and each section lists exactly its table.
TEST(NodeParamTables, YamlReadsBackAsTheTables) {
  const YAML::Node doc = YAML::Load(fr::nodesYaml());
  std::set<std::string> sections;
  for (const auto& kv : doc)
    sections.insert(kv.first.as<std::string>());
  EXPECT_EQ(sections.size(), fr::nodeParamTables().size());
  for (const auto& t : fr::nodeParamTables()) {
    SCOPED_TRACE(t.section);
    const YAML::Node s = doc[t.section];
    ASSERT_TRUE(s.IsMap());
    EXPECT_EQ(s.size(), t.specs->size());
    for (const ParamSpec& p : *t.specs) {
      SCOPED_TRACE(p.name);
      const YAML::Node v = s[p.name];
      ASSERT_TRUE(v.IsScalar());
      if (p.derived()) {
        EXPECT_EQ(v.as<std::string>(), "auto");
        continue;
      }
      XmlRpc::XmlRpcValue d = p.fallback;
      switch (p.type) {
        case ParamSpec::Type::kNumber:
          EXPECT_EQ(v.as<double>(), static_cast<double>(d));  // exact: shortest round trip
          EXPECT_NE(v.Scalar().find('.'), std::string::npos) << "a float for YAML 1.1 readers";
          break;
        case ParamSpec::Type::kInteger:
          EXPECT_EQ(v.as<int>(), static_cast<int>(d));
          break;
        case ParamSpec::Type::kBoolean:
          EXPECT_EQ(v.as<bool>(), static_cast<bool>(d));
          break;
        case ParamSpec::Type::kText:
          EXPECT_EQ(v.as<std::string>(), static_cast<std::string>(d));
          break;
      }
    }
  }
}

TEST(NodeParamTables, ConsistentAndCommonOnce) {
  std::set<std::string> common;
  for (const ParamSpec& p : fr::commonParams())
    common.insert(p.name);
  for (const auto& t : fr::nodeParamTables()) {
    EXPECT_NO_THROW(fr::checkTable(t.section, *t.specs)) << t.section;
    if (!t.loop_node)
      continue;
    for (const ParamSpec& p : *t.specs)
      EXPECT_EQ(common.count(p.name), 0u) << t.section << "." << p.name << " is also common";
  }
  // queue_size is the loop nodes' common parameter; the visualizer has its own (small) one.
  EXPECT_EQ(common.count("queue_size"), 1u);
}

TEST(NodeParamTables, CheckTableRejectsContradictions) {
  const auto ok = ParamSpec::integer("window", 200, 1, 1000, "steps", "help");
  EXPECT_NO_THROW(fr::checkTable("t", {ok}));
  EXPECT_THROW(fr::checkTable("t", {ParamSpec::integer("w", 0, 1, 1000, "", "help")}),
               std::logic_error);  // default below the range
  EXPECT_THROW(fr::checkTable("t", {ParamSpec::number("x", 2.0, 0.0, 1.0, "", "help")}),
               std::logic_error);                                 // above
  EXPECT_THROW(fr::checkTable("t", {ok, ok}), std::logic_error);  // a name twice
  EXPECT_THROW(fr::checkTable("t", {ParamSpec::boolean("b", true, "")}), std::logic_error);
  ParamSpec wrong = ok;
  wrong.fallback = XmlRpc::XmlRpcValue(2.5);  // a number as an integer's default
  EXPECT_THROW(fr::checkTable("t", {wrong}), std::logic_error);
}

TEST(NodeParamTables, PrintParamsOfOneNode) {
  const YAML::Node gyro = YAML::Load(fr::nodeParamsYaml("gyro_platform"));
  EXPECT_EQ(gyro.size(), 2u);  // common + its own
  EXPECT_EQ(gyro["common"]["stall_timeout"].as<double>(), 5.0);
  EXPECT_EQ(gyro["gyro_platform"]["progress_every"].as<int>(), 50);
  const YAML::Node viz = YAML::Load(fr::nodeParamsYaml("platform_visualizer"));
  EXPECT_EQ(viz.size(), 1u);  // not a node of the loop
  EXPECT_EQ(viz["platform_visualizer"]["queue_size"].as<int>(), 5);
  EXPECT_EQ(fr::nodeParamsYaml("no_such_node"), "");
  EXPECT_EQ(fr::nodeParamsYaml("common"), "");
}

}  // namespace
