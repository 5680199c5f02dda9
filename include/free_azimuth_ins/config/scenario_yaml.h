// Scenario files (config/scenarios/*.yaml; every key is documented in
// config/scenarios/REFERENCE.yaml): degrees and hours at this edge only, SI and radians inside.
#pragma once

#include <string>

#include "free_azimuth_ins/config/scenario.h"

namespace fai {

// Throws ConfigError naming file:line, the key, the value and what is accepted.
Scenario loadScenarioFile(const std::string& path);
Scenario loadScenarioText(const std::string& yaml_text, const std::string& source);

}  // namespace fai
