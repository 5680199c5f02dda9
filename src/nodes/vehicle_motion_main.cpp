// vehicle_motion: one block of the scheme as its own ROS node (see include/free_azimuth_ins/ros/).
#include "free_azimuth_ins/ros/node_main.h"
#include "free_azimuth_ins/ros/vehicle_motion_node.h"

int main(int argc, char** argv) {
  return fai::ros_io::runNode<fai::ros_io::VehicleMotionNode>(argc, argv, "vehicle_motion");
}
