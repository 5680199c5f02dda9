// node_params: prints config/nodes.yaml, every node's parameters from the tables the nodes load
// them with (node_params.h), or with a node's name only that node's:
//   rosrun free_azimuth_ins node_params > config/nodes.yaml
//   rosrun free_azimuth_ins node_params gyro_platform
#include <cstdio>
#include <string>

#include "free_azimuth_ins/ros/node_params.h"

namespace fr = fai::ros_io;

int main(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && std::string(argv[1]).rfind("-", 0) == 0)) {
    std::fprintf(stderr, "usage: node_params [NODE]\n");
    return 2;
  }
  const std::string out = argc == 2 ? fr::nodeParamsYaml(argv[1]) : fr::nodesYaml();
  if (out.empty()) {
    std::string names;
    for (const auto& t : fr::nodeParamTables())
      if (t.section != "common")
        names += " " + t.section;
    std::fprintf(stderr, "node_params: no node '%s' (nodes:%s)\n", argv[1], names.c_str());
    return 2;
  }
  std::fputs(out.c_str(), stdout);
  return 0;
}
