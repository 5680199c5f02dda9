// Every node's parameters, one table each (ParamSpec, ros_params.h): what the nodes load,
// validate and write back at start-up, and what config/nodes.yaml documents (generated from
// these tables by the node_params program; each node prints its own with --print-params).
#pragma once

#include <string>
#include <vector>

#include "free_azimuth_ins/ros/ros_params.h"

namespace fai {
namespace ros_io {

// Every node of the loop (SuiteNode): stall_timeout, startup_timeout, queue_size, ...
const std::vector<ParamSpec>& commonParams();
const std::vector<ParamSpec>& vehicleMotionParams();
const std::vector<ParamSpec>& gyroPlatformParams();
const std::vector<ParamSpec>& pendulumSensorsParams();
const std::vector<ParamSpec>& correctionIntegratorsParams();
const std::vector<ParamSpec>& navigationComputerParams();
const std::vector<ParamSpec>& navErrorMonitorParams();
const std::vector<ParamSpec>& platformVisualizerParams();

struct NodeParamTable {
  std::string section;  // "common" or the node's name
  std::string note;     // what the section is, for the YAML
  const std::vector<ParamSpec>* specs;
  bool loop_node;  // a node of the loop: also takes the common parameters
};
// common, the six nodes of the loop, platform_visualizer.
const std::vector<NodeParamTable>& nodeParamTables();

// config/nodes.yaml: a header and every table.
std::string nodesYaml();
// What `<node> --print-params` prints: the node's table (after the common one for a node of
// the loop); "" for a name without a table.
std::string nodeParamsYaml(const std::string& node);

}  // namespace ros_io
}  // namespace fai
