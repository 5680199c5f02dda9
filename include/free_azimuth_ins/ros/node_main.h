// The main() of a node executable: init, construct (a bad parameter or scenario ends here
// with its message), spin, and exit non-zero if the node failed. `--print-params` prints the
// node's parameters (its table in node_params.h, as YAML) instead, without a master.
#pragma once

#include <cstdio>
#include <cstring>

#include <ros/ros.h>

#include "free_azimuth_ins/config/config_error.h"
#include "free_azimuth_ins/ros/node_params.h"

namespace fai {
namespace ros_io {

template <class Node>
int runNode(int argc, char** argv, const char* name) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--print-params") == 0) {
      std::fputs(nodeParamsYaml(name).c_str(), stdout);
      return 0;
    }
  }
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try {
    Node node(nh, pnh);
    ros::spin();
    return node.failed() ? 1 : 0;
  } catch (const ConfigError& e) {
    ROS_FATAL("%s: bad configuration: %s", name, e.what());
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", name, e.what());
    return 1;
  }
}

}  // namespace ros_io
}  // namespace fai
