// Headless batch run of a scenario through the library (no ROS): the main job's engine.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "free_azimuth_ins/config/results.h"
#include "free_azimuth_ins/config/scenario.h"

namespace fai {

struct BatchOptions {
  std::string output_dir;                   // results.csv and summary.yaml go here (created)
  double progress_interval = 5.0;           // s of wall time between progress lines; <= 0: none
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT) to stop early, keeping data
};

// Runs to the scenario's duration (or until *stop), writing rows every output_interval.
RunStats runBatch(const Scenario& scenario, const BatchOptions& options, SummaryInfo* info);

}  // namespace fai
