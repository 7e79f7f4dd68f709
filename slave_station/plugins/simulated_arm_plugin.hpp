#pragma once
// The C table of a built-in simulated slave arm (sim, kinematic): a SlaveDriver simulation
// behind the plugin ABI (teleop/driver/driver_api.h), as any lab's driver would be. Params, as
// text: start_rad (comma-separated, one per joint; default the robot file's initial pose),
// jam_joint (1..N, 0: none), jam_after_s, for sim time_constant_s, and for a world with walls
// contact (sim_contact_text.hpp) with robot_file (the arm's robot file, for its kinematics): the
// walls' force on the EE is reported as the joint efforts it causes, tau = J^T [f; 0]. The arm is
// position-controlled and stiff: a wall does not stop it, it pushes back on it.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "../sim_arm_settings.hpp"
#include "../sim_contact_text.hpp"
#include "../slave_driver.hpp"
#include "teleop/driver/driver_api.h"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/parameter_table.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/driver/plugin_support.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"

namespace teleop::slave::plugin {

/// The deployment key slave_station.time_constant_s the sim arm's param stands for.
inline const config::Parameter& timeConstantDeclaration() {
  return config::parameter("deployment", "slave_station", "time_constant_s");
}

/// What a simulation is made from: each joint's velocity limit, the start and jam, the params.
struct ArmParams {
  kin::JointVector velocity_max;
  SimArmSettings arm;
  double time_constant_s = config::SlaveStationConfig{}.time_constant_s;  // the deployment key's default
};
using MakeArm = std::unique_ptr<SlaveDriver> (*)(const ArmParams&);

/// The arm's world: its walls and the kinematics that place its EE among them.
struct ContactWorld {
  ContactWorld(const kin::ChainModel& chain, bilateral::ContactEnvironment walls)
      : model(chain), environment(std::move(walls)), data(model), jacobian_base(6, model.jointCount()) {}
  /// The joint efforts [N m] the walls cause at q moving at qdot. Real-time safe.
  void effort(const kin::JointVector& q, const kin::JointVector& qdot, double* tau) {
    kin::forwardKinematics(model, q, data);
    kin::jacobianBase(model, data, jacobian_base);
    const Eigen::Vector3d v_base = jacobian_base.topRows<3>() * qdot;
    const Eigen::Vector3d f_base = environment.forceOnEe(data.base_T_ee().translation(), v_base);
    for (Eigen::Index j = 0; j < q.size(); ++j) tau[j] = jacobian_base.col(j).head<3>().dot(f_base);
  }
  kin::ChainModel model;
  bilateral::ContactEnvironment environment;
  kin::ChainData data;
  kin::Jacobian jacobian_base;
};

struct SimulatedArm {
  std::vector<std::pair<std::string, std::string>> params;
  std::unique_ptr<ContactWorld> world;  ///< null: free space
  std::vector<double> position_min, position_max;
  ArmParams arm;
  std::unique_ptr<SlaveDriver> driver;
  kin::JointVector q, qdot, setpoint;
};

using driver::plugin::guarded;
using driver::plugin::monotonicNs;
using driver::plugin::setError;

inline bool parseNumber(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end != nullptr && *end == '\0';
}

/// The table for one simulation; `with_lag` says whether time_constant_s is one of its params.
template <MakeArm make, bool with_lag>
const teleop_driver_api* simulatedArmApi(const char* name) {
  static const teleop_driver_api api = {
      TELEOP_DRIVER_ABI_VERSION,
      name,
      TELEOP_DRIVER_MODE_POSITION,
      // create
      [](const teleop_driver_config* config, char* error) -> teleop_driver* {
        return guarded<teleop_driver*>(error, nullptr, [&] {
          auto* self = new SimulatedArm;
          const Eigen::Index n = config->joint_count;
          self->arm.velocity_max = Eigen::Map<const kin::JointVector>(config->velocity_max, n);
          self->arm.arm.q_start = Eigen::Map<const kin::JointVector>(config->initial_position, n);
          self->position_min.assign(config->position_min, config->position_min + n);
          self->position_max.assign(config->position_max, config->position_max + n);
          for (std::uint32_t i = 0; i < config->param_count; ++i)
            self->params.emplace_back(config->param_keys[i], config->param_values[i]);
          return reinterpret_cast<teleop_driver*>(self);
        });
      },
      // configure: the params
      [](teleop_driver* handle, char* error) -> teleop_driver_result {
        auto* self = reinterpret_cast<SimulatedArm*>(handle);
        return guarded(error, TELEOP_DRIVER_ERROR, [&] {
          const Eigen::Index n = self->arm.velocity_max.size();
          std::string robot_file, contact;
          for (const auto& [key, value] : self->params) {
            double number = 0.0;
            if (key == "start_rad") {
              std::stringstream list(value);
              std::vector<double> q;
              for (std::string item; std::getline(list, item, ',');) {
                if (!parseNumber(item, number)) throw std::runtime_error("start_rad: '" + item + "' is no number");
                q.push_back(number);
              }
              if (static_cast<Eigen::Index>(q.size()) != n)
                throw std::runtime_error("start_rad has " + std::to_string(q.size()) + " values for " +
                                         std::to_string(n) + " joints");
              for (Eigen::Index j = 0; j < n; ++j) {
                if (q[static_cast<std::size_t>(j)] < self->position_min[static_cast<std::size_t>(j)] ||
                    q[static_cast<std::size_t>(j)] > self->position_max[static_cast<std::size_t>(j)])
                  throw std::runtime_error("start_rad: joint " + std::to_string(j + 1) + " outside its limits");
                self->arm.arm.q_start[j] = q[static_cast<std::size_t>(j)];
              }
            } else if (key == "jam_joint" && parseNumber(value, number) && number >= 0 && number <= static_cast<double>(n)) {
              self->arm.arm.jam_joint = static_cast<int>(number) - 1;
            } else if (key == "jam_after_s" && parseNumber(value, number) && number >= 0) {
              self->arm.arm.jam_after_s = number;
            } else if (with_lag && key == "time_constant_s" && parseNumber(value, number) &&
                       timeConstantDeclaration().inRange(number)) {
              self->arm.time_constant_s = number;
            } else if (key == "robot_file") {
              robot_file = value;
            } else if (key == "contact") {
              contact = value;
            } else {
              throw std::runtime_error("param " + key + " = '" + value + "': expected start_rad (list), jam_joint (0.." +
                                       std::to_string(n) + "), jam_after_s (>= 0)" +
                                       (with_lag ? ", time_constant_s (" + timeConstantDeclaration().expected() + ")"
                                                 : std::string()) +
                                       ", contact (planes) with robot_file");
            }
          }
          if (!contact.empty()) {
            if (robot_file.empty()) throw std::runtime_error("param contact needs robot_file (the arm's kinematics)");
            const config::RobotConfig robot = config::loadRobotConfig(robot_file);
            if (robot.model.jointCount() != n)
              throw std::runtime_error("robot_file " + robot_file + " has " + std::to_string(robot.model.jointCount()) +
                                       " joints, the arm " + std::to_string(n));
            self->world = std::make_unique<ContactWorld>(robot.model, contactFromText(contact));
          }
          self->driver = make(self->arm);
          self->q = self->qdot = self->setpoint = kin::JointVector::Zero(n);
          return TELEOP_DRIVER_OK;
        });
      },
      // activate: a simulation is always ready
      [](teleop_driver*, char*) -> teleop_driver_result { return TELEOP_DRIVER_OK; },
      // read
      [](teleop_driver* handle, std::int64_t, teleop_driver_state* state, char*) -> teleop_driver_result {
        auto* self = reinterpret_cast<SimulatedArm*>(handle);
        self->driver->read(self->q, self->qdot);
        state->stamp_ns = monotonicNs();
        state->joint_count = static_cast<std::uint32_t>(self->q.size());
        for (Eigen::Index j = 0; j < self->q.size(); ++j) {
          state->position[j] = self->q[j];
          state->velocity[j] = self->qdot[j];
          state->effort[j] = 0.0;  // free space: no effort
        }
        if (self->world) self->world->effort(self->q, self->qdot, state->effort);
        state->fault = 0;
        state->flags = 0;
        return TELEOP_DRIVER_OK;
      },
      // write
      [](teleop_driver* handle, const teleop_driver_command* command, char* error) -> teleop_driver_result {
        auto* self = reinterpret_cast<SimulatedArm*>(handle);
        if (command->mode != TELEOP_DRIVER_MODE_POSITION) {
          setError(error, "a simulated slave arm takes position set-points only");
          return TELEOP_DRIVER_ERROR;
        }
        if (command->joint_count != static_cast<std::uint32_t>(self->setpoint.size())) {
          setError(error, "set-point of " + std::to_string(command->joint_count) + " joints");
          return TELEOP_DRIVER_ERROR;
        }
        for (Eigen::Index j = 0; j < self->setpoint.size(); ++j) self->setpoint[j] = command->position[j];
        self->driver->command(self->setpoint, command->dt_s);
        return TELEOP_DRIVER_OK;
      },
      // deactivate
      [](teleop_driver*, char*) -> teleop_driver_result { return TELEOP_DRIVER_OK; },
      // on_error: a simulation has nothing to make safe
      [](teleop_driver*) {},
      // destroy
      [](teleop_driver* handle) { delete reinterpret_cast<SimulatedArm*>(handle); },
      nullptr,  // on_event: a simulated slave arm has no use for the station's events
  };
  return &api;
}

}  // namespace teleop::slave::plugin
