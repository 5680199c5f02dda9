// platform_visualizer: tf2 frames and rviz markers of the platform and the globe, for watching
// a run (launch/view.launch); not part of the lockstep (see platform_visualizer_node.h).
#include "free_azimuth_ins/ros/node_main.h"
#include "free_azimuth_ins/ros/platform_visualizer_node.h"

int main(int argc, char** argv) {
  return fai::ros_io::runNode<fai::ros_io::PlatformVisualizerNode>(argc, argv,
                                                                   "platform_visualizer");
}
