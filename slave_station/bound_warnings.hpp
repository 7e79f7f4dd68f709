#pragma once
#include <string>
#include <vector>

#include "teleop/config/deployment_config.hpp"

namespace teleop::slave {

/// A safety bound set this many times looser than its default earns a warning at start-up.
inline constexpr double kLooseBoundFactor = 2.0;

/// One line per slave_station safety bound that a deployment set more than kLooseBoundFactor
/// times looser than its default (the struct initialiser), naming key, value, default and
/// factor; the declared ranges (parameter_table.cpp) already refuse what no cell needs. Set-up only.
std::vector<std::string> looseBoundWarnings(const config::SlaveStationConfig& config);

}  // namespace teleop::slave
