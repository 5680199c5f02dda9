// The main() of a node executable: init, construct (a bad parameter or scenario ends here
// with its message), spin, and exit non-zero if the node failed.
#pragma once

#include <ros/ros.h>

#include "free_azimuth_ins/config/config_error.h"

namespace fai {
namespace ros_io {

template <class Node>
int runNode(int argc, char** argv, const char* name) {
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
