// navigation_computer: one block of the scheme as its own ROS node (see
// include/free_azimuth_ins/ros/).
#include "free_azimuth_ins/ros/navigation_computer_node.h"
#include "free_azimuth_ins/ros/node_main.h"

int main(int argc, char** argv) {
  return fai::ros_io::runNode<fai::ros_io::NavigationComputerNode>(argc, argv,
                                                                   "navigation_computer");
}
