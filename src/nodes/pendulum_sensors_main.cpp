// pendulum_sensors: one block of the scheme as its own ROS node (see
// include/free_azimuth_ins/ros/).
#include "free_azimuth_ins/ros/node_main.h"
#include "free_azimuth_ins/ros/pendulum_sensors_node.h"

int main(int argc, char** argv) {
  return fai::ros_io::runNode<fai::ros_io::PendulumSensorsNode>(argc, argv, "pendulum_sensors");
}
