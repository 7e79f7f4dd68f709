#pragma once
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/config/scenario_config.hpp"

namespace teleop::view {

/// GET /robots: everything the page needs to draw, read from the same files the stations use, so
/// a new robot file needs no new page code:
/// No absolute path: `deployment` and the scenario's `file` are base names, a robot's `file` is
/// relative to the deployment file's folder (teleop-kin --robot takes it from there).
///   master, slave: {name, file, dh: [{a, alpha, d, theta_offset, joint, frame}], joint_names,
///                   limits: [[min, max]] [rad], initial_q}
///   slave_base_R_master_base (3x3, the index rotation), scale_translation
///   spheres: JVLC (centre = joint four's centre at the scenario's start pose, eq 4.29-4.30
///            / chapter 6.1.3) and obstacle (centre, radius, the arm point that avoids it), each
///            only the one the scenario's constraint uses; none without a scenario.
/// Set-up only (throws config::ConfigError for an unreadable constraints file).
nlohmann::json describeScene(const config::DeploymentConfig& deployment, const config::RobotConfig& master,
                             const config::RobotConfig& slave, const std::optional<config::ScenarioConfig>& scenario);

}  // namespace teleop::view
