// gyro_platform: one block of the scheme as its own ROS node (see include/free_azimuth_ins/ros/).
#include "free_azimuth_ins/ros/gyro_platform_node.h"
#include "free_azimuth_ins/ros/node_main.h"

int main(int argc, char** argv) {
  return fai::ros_io::runNode<fai::ros_io::GyroPlatformNode>(argc, argv, "gyro_platform");
}
