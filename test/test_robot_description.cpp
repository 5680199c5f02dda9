// The platform_visualizer's check of robot_description (robot_description_check.h), without a
// roscore: the cases test/rostest/test_robot_description_errors.py feeds the node, plus the
// package's URDF as the control. The joints the suite publishes come from
// config/platform_joints.yaml (what the URDF's generator and test_urdf.py agree on), not from
// the node's own list.
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "free_azimuth_ins/config/config_error.h"
#include "free_azimuth_ins/ros/robot_description_check.h"

namespace fai {
namespace ros_io {
namespace {

const char* const kParam = "/robot_description";

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  EXPECT_TRUE(f.good()) << path;
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<std::string> jointsFromYaml() {
  std::vector<std::string> v;
  for (const auto& j : YAML::LoadFile("config/platform_joints.yaml")["joints"])
    v.push_back(j.as<std::string>());
  return v;
}

class RobotDescription : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    urdf_ = new std::string(readFile("urdf/free_azimuth_platform.urdf"));
  }
  static void TearDownTestSuite() { delete urdf_; }

  RobotDescriptionExpectation expected(const std::string& prefix = "") const {
    return {jointsFromYaml(), prefix, prefix + "base_link", prefix + "platform"};
  }
  // The one message the node stops with ("" when the check passes).
  static std::string message(const std::optional<std::string>& xml,
                             const RobotDescriptionExpectation& e) {
    try {
      checkRobotDescription(kParam, xml, e);
    } catch (const ConfigError& err) {
      EXPECT_EQ(err.field(), kParam);
      return err.what();
    }
    return "";
  }
  static std::string replaced(const std::string& from, const std::string& to) {
    std::string s = *urdf_;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos)
      s.replace(at, from.size(), to);
    return s;
  }
  static std::string* urdf_;
};
std::string* RobotDescription::urdf_ = nullptr;

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST_F(RobotDescription, JointListMatchesTheSuiteDocumentation) {
  // The fixture itself: the eight driven joints (3 gimbals, housings 1, 3, 5, pendulums 7, 8).
  const auto j = jointsFromYaml();
  ASSERT_EQ(j.size(), 8u);
  EXPECT_EQ(j.front(), "outer_gimbal_joint");
  EXPECT_EQ(j.back(), "pendulum_8_joint");
}

TEST_F(RobotDescription, PackageUrdfPasses) {
  EXPECT_TRUE(robotDescriptionProblems(*urdf_, expected()).empty());
  EXPECT_EQ(message(*urdf_, expected()), "");
}

TEST_F(RobotDescription, Missing) {
  const auto p = robotDescriptionProblems(std::nullopt, expected());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].what, "(missing)");
  const std::string m = message(std::nullopt, expected());
  EXPECT_HAS(m, "/robot_description: (missing) is invalid");
  EXPECT_HAS(m, "is required");
}

TEST_F(RobotDescription, NotXml) {
  // Cut in half: the XML ends in the middle of an element.
  const std::string cut = urdf_->substr(0, urdf_->size() / 2);
  const auto p = robotDescriptionProblems(cut, expected());
  ASSERT_EQ(p.size(), 1u);  // nothing else is checked without a model
  EXPECT_EQ(p[0].what, "(not a valid URDF)");
  const std::string m = message(cut, expected());
  EXPECT_HAS(m, "/robot_description");
  EXPECT_HAS(m, "the URDF parser says: ");
  EXPECT_EQ(m.find("no reason given"), std::string::npos) << m;  // the parser's reason is kept
}

TEST_F(RobotDescription, XmlButNotAUrdf) {
  const auto p = robotDescriptionProblems(std::string("<robot_x name='p'/>"), expected());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].what, "(not a valid URDF)");
  EXPECT_HAS(message(std::string("<robot_x name='p'/>"), expected()), "the URDF parser says");
  EXPECT_EQ(robotDescriptionProblems(std::string(""), expected()).size(), 1u);
}

TEST_F(RobotDescription, MovableJointTheSuiteDoesNotPublish) {
  // housing_5_joint renamed: a movable joint nobody drives, and a published joint missing.
  const std::string bad = replaced("name=\"housing_5_joint\"", "name=\"housing_five_joint\"");
  const auto p = robotDescriptionProblems(bad, expected());
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].what, "joint 'housing_five_joint'");
  EXPECT_HAS(p[0].why, "does not publish");
  EXPECT_HAS(p[0].why, "it publishes: outer_gimbal_joint, ");
  EXPECT_EQ(p[1].what, "joint 'housing_5_joint'");
  EXPECT_HAS(p[1].why, "not in the URDF");
  // The node's one message starts with the first and names the second.
  const std::string m = message(bad, expected());
  EXPECT_EQ(m.find("/robot_description: joint 'housing_five_joint' is invalid ("), 0u) << m;
  EXPECT_HAS(m, "also joint 'housing_5_joint': published by the suite");
}

TEST_F(RobotDescription, PublishedJointFixed) {
  const std::string bad = replaced("<joint name=\"pendulum_8_joint\" type=\"revolute\">",
                                   "<joint name=\"pendulum_8_joint\" type=\"fixed\">");
  const auto p = robotDescriptionProblems(bad, expected());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].what, "joint 'pendulum_8_joint'");
  EXPECT_HAS(p[0].why, "fixed or a mimic");
}

TEST_F(RobotDescription, PublishedJointMimic) {
  const std::string bad = replaced("<joint name=\"pendulum_8_joint\" type=\"revolute\">",
                                   "<joint name=\"pendulum_8_joint\" type=\"revolute\"><mimic "
                                   "joint=\"pendulum_7_joint\"/>");
  const auto p = robotDescriptionProblems(bad, expected());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].what, "joint 'pendulum_8_joint'");
  EXPECT_HAS(message(bad, expected()), "fixed or a mimic");
}

TEST_F(RobotDescription, PublishedJointMissing) {
  // pendulum 7's joint and link removed: the suite still publishes the joint.
  std::string bad = *urdf_;
  bad =
      std::regex_replace(bad, std::regex("<joint name=\"pendulum_7_joint\"[\\s\\S]*?</joint>"), "");
  bad = std::regex_replace(bad, std::regex("<link name=\"pendulum_7\">[\\s\\S]*?</link>"), "");
  ASSERT_EQ(bad.find("pendulum_7_joint\""), std::string::npos);
  const auto p = robotDescriptionProblems(bad, expected());
  ASSERT_EQ(p.size(), 1u) << (p.empty() ? "" : p[0].what + " " + p[0].why);
  EXPECT_EQ(p[0].what, "joint 'pendulum_7_joint'");
  EXPECT_HAS(p[0].why, "not in the URDF (check ~joint_prefix, now '')");
}

TEST_F(RobotDescription, WrongRootLink) {
  auto e = expected();
  e.root_link = "vehicle";
  const auto p = robotDescriptionProblems(*urdf_, e);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].what, "root link 'base_link'");
  EXPECT_HAS(p[0].why, "~base_frame 'vehicle'");
}

TEST_F(RobotDescription, NoPlatformLink) {
  auto e = expected();
  e.platform_link = "table";
  const auto p = robotDescriptionProblems(*urdf_, e);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].what, "(no link 'table')");
  EXPECT_HAS(p[0].why, "~platform_frame");
}

TEST_F(RobotDescription, WrongPrefix) {
  // The suite told to prefix "ins_", the URDF without: every driven joint is unpublished and
  // every published one missing (8 + 8), the first by name order of the URDF's joints.
  auto e = expected("ins_");
  e.root_link = "base_link";
  e.platform_link = "platform";
  const auto p = robotDescriptionProblems(*urdf_, e);
  ASSERT_EQ(p.size(), 16u);
  EXPECT_EQ(p[0].what, "joint 'housing_1_joint'");
  EXPECT_HAS(p[0].why, "~joint_prefix 'ins_'");
  EXPECT_HAS(p[0].why, "ins_outer_gimbal_joint");
  EXPECT_EQ(p[8].what, "joint 'ins_outer_gimbal_joint'");
  EXPECT_HAS(p[8].why, "check ~joint_prefix, now 'ins_'");
}

TEST_F(RobotDescription, PrefixedUrdfPasses) {
  // The same names prefixed everywhere (what make_urdf.py --prefix does to joints and links).
  std::string prefixed = std::regex_replace(
      *urdf_, std::regex("(<(?:joint|link|parent|child) (?:name|link)=\")"), "$1ins_");
  prefixed = std::regex_replace(prefixed, std::regex("(<mimic joint=\")"), "$1ins_");
  EXPECT_TRUE(robotDescriptionProblems(prefixed, expected("ins_")).empty())
      << message(prefixed, expected("ins_"));
  EXPECT_FALSE(robotDescriptionProblems(prefixed, expected()).empty());
}

}  // namespace
}  // namespace ros_io
}  // namespace fai
