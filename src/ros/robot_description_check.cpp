#include "free_azimuth_ins/ros/robot_description_check.h"

#include <algorithm>
#include <set>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "free_azimuth_ins/config/config_error.h"

namespace fai {
namespace ros_io {

namespace {

// Collects what the URDF parser reports through console_bridge (its only error channel).
class ParserMessages : public console_bridge::OutputHandler {
 public:
  ParserMessages() { console_bridge::useOutputHandler(this); }
  ~ParserMessages() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      text_ += (text_.empty() ? "" : "; ") + text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

std::string joinNames(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

std::vector<RobotDescriptionProblem> robotDescriptionProblems(
    const std::optional<std::string>& urdf_xml, const RobotDescriptionExpectation& expected) {
  if (!urdf_xml)
    return {{"(missing)",
             "is required: the platform's URDF (urdf/free_azimuth_platform.urdf; view.launch "
             "loads it), also read by robot_state_publisher and rviz"}};
  urdf::ModelInterfaceSharedPtr model;
  std::string reason;
  {
    ParserMessages messages;
    try {
      model = urdf::parseURDF(*urdf_xml);
    } catch (const std::exception& e) {
      reason = e.what();
    }
    if (!model && reason.empty())
      reason = messages.text();
  }
  if (!model)
    return {{"(not a valid URDF)",
             "the URDF parser says: " + (reason.empty() ? "no reason given" : reason)}};

  std::vector<RobotDescriptionProblem> problems;
  const std::string& prefix = expected.prefix;
  std::set<std::string> published;
  std::vector<std::string> published_list;
  for (const auto& n : expected.joints) {
    published.insert(prefix + n);
    published_list.push_back(prefix + n);
  }
  // A movable joint that nothing drives would sit at 0 and robot_state_publisher would never
  // publish its child: the model would be drawn wrong without a word.
  std::vector<std::string> joint_names;
  for (const auto& j : model->joints_)
    joint_names.push_back(j.first);
  std::sort(joint_names.begin(), joint_names.end());
  for (const auto& name : joint_names) {
    const auto& j = model->joints_.at(name);
    if (j->type == urdf::Joint::FIXED || j->mimic)
      continue;
    if (!published.count(name))
      problems.push_back({"joint '" + name + "'",
                          "a movable joint of the URDF that the suite does not publish on "
                          "joint_states (~joint_prefix '" +
                              prefix + "'); it publishes: " + joinNames(published_list)});
  }
  for (const auto& name : published_list) {
    const auto j = model->getJoint(name);
    if (!j)
      problems.push_back({"joint '" + name + "'",
                          "published by the suite on joint_states but not in the URDF (check "
                          "~joint_prefix, now '" +
                              prefix + "')"});
    else if (j->type == urdf::Joint::FIXED || j->mimic)
      problems.push_back({"joint '" + name + "'",
                          "published by the suite on joint_states but fixed or a mimic joint "
                          "in the URDF"});
  }
  if (!model->getRoot() || model->getRoot()->name != expected.root_link)
    problems.push_back({"root link '" + (model->getRoot() ? model->getRoot()->name : "") + "'",
                        "must be the body frame ~base_frame '" + expected.root_link +
                            "', the frame this node places in the Earth frame"});
  if (!model->getLink(expected.platform_link))
    problems.push_back({"(no link '" + expected.platform_link + "')",
                        "must have the platform link named by ~platform_frame"});
  return problems;
}

void checkRobotDescription(const std::string& param, const std::optional<std::string>& urdf_xml,
                           const RobotDescriptionExpectation& expected) {
  const auto problems = robotDescriptionProblems(urdf_xml, expected);
  if (problems.empty())
    return;
  // One message: the first problem as before, then the others (a renamed joint is both a
  // joint nobody publishes and a published joint that is missing).
  std::string why = problems[0].why;
  for (size_t i = 1; i < problems.size(); ++i)
    why += (i == 1 ? "; also " : "; ") + problems[i].what + ": " + problems[i].why;
  throw ConfigError(param, problems[0].what, why);
}

}  // namespace ros_io
}  // namespace fai
