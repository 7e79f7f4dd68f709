#pragma once
// The C table of a built-in scripted master arm (sim, replay): a MasterDriver behind the plugin
// ABI (teleop/driver/driver_api.h), loaded by the master station like any master device's
// driver. `Make` builds the driver from the params (configure); `Finish` runs at destroy (the
// sim's log). read() plays the script at the station's wall clock of the cycle (the time the
// sample is stamped with) and stamps the measurement on CLOCK_MONOTONIC.
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "../master_driver.hpp"
#include "teleop/driver/driver_api.h"
#include "teleop/driver/plugin_support.hpp"

namespace teleop::master::plugin {

using Params = std::map<std::string, std::string>;

struct ScriptedArm {
  std::uint32_t n = 0;
  Params params;
  std::unique_ptr<MasterDriver> driver;
  kin::JointVector q, qdot, tau;
  std::string finish_error;
};

using driver::plugin::guarded;
using driver::plugin::monotonicNs;
using driver::plugin::setError;

/// The param `key`, or throws naming it.
inline const std::string& required(const Params& params, const std::string& key) {
  const auto it = params.find(key);
  if (it == params.end() || it->second.empty()) throw std::runtime_error("no " + key + " param");
  return it->second;
}

using MakeMaster = std::unique_ptr<MasterDriver> (*)(const Params&);
using FinishMaster = void (*)(const MasterDriver&, const Params&);

/// `with_effort`: the driver may display a force (MasterDriver::displaysForce, the sim's device):
/// the table declares the effort mode and write() hands the torques to displayEffort().
template <MakeMaster make, FinishMaster finish, bool with_effort = false>
const teleop_driver_api* scriptedMasterApi(const char* name) {
  static const teleop_driver_api api = {
      TELEOP_DRIVER_ABI_VERSION,
      name,
      with_effort ? TELEOP_DRIVER_MODE_POSITION | TELEOP_DRIVER_MODE_EFFORT : TELEOP_DRIVER_MODE_POSITION,
      // create
      [](const teleop_driver_config* config, char* error) -> teleop_driver* {
        return guarded<teleop_driver*>(error, nullptr, [&] {
          auto* self = new ScriptedArm;
          self->n = config->joint_count;
          for (std::uint32_t i = 0; i < config->param_count; ++i) self->params[config->param_keys[i]] = config->param_values[i];
          self->q = self->qdot = self->tau = kin::JointVector::Zero(self->n);
          return reinterpret_cast<teleop_driver*>(self);
        });
      },
      // configure: the script is read and checked here
      [](teleop_driver* handle, char* error) -> teleop_driver_result {
        auto* self = reinterpret_cast<ScriptedArm*>(handle);
        return guarded(error, TELEOP_DRIVER_ERROR, [&] {
          self->driver = make(self->params);
          return TELEOP_DRIVER_OK;
        });
      },
      // activate
      [](teleop_driver*, char*) -> teleop_driver_result { return TELEOP_DRIVER_OK; },
      // read
      [](teleop_driver* handle, std::int64_t now_ns, teleop_driver_state* state, char* error) -> teleop_driver_result {
        auto* self = reinterpret_cast<ScriptedArm*>(handle);
        if (!self->driver->read(now_ns, self->q, self->qdot)) {
          setError(error, "the script has no sample");
          return TELEOP_DRIVER_ERROR;
        }
        state->stamp_ns = monotonicNs();
        state->joint_count = static_cast<std::uint32_t>(self->q.size());
        for (Eigen::Index j = 0; j < self->q.size(); ++j) {
          state->position[j] = self->q[j];
          state->velocity[j] = self->qdot[j];
          state->effort[j] = 0.0;
        }
        state->fault = 0;
        state->flags = self->driver->finished() ? TELEOP_DRIVER_STATE_FINISHED : 0u;
        return TELEOP_DRIVER_OK;
      },
      // write: no positions for a master arm; efforts for a device that displays a force
      [](teleop_driver* handle, const teleop_driver_command* command, char* error) -> teleop_driver_result {
        auto* self = reinterpret_cast<ScriptedArm*>(handle);
        if (!with_effort || command->mode != TELEOP_DRIVER_MODE_EFFORT || !self->driver->displaysForce()) {
          setError(error, "a master arm takes no set-points (effort: only a sim device held by a hand)");
          return TELEOP_DRIVER_ERROR;
        }
        if (command->joint_count != self->n) {
          setError(error, "effort of another joint count");
          return TELEOP_DRIVER_ERROR;
        }
        self->tau = Eigen::Map<const kin::JointVector>(command->effort, self->n);
        if (!self->driver->displayEffort(self->tau, command->dt_s)) {
          setError(error, "the device did not take the effort");
          return TELEOP_DRIVER_ERROR;
        }
        return TELEOP_DRIVER_OK;
      },
      // deactivate
      [](teleop_driver*, char*) -> teleop_driver_result { return TELEOP_DRIVER_OK; },
      // on_error
      [](teleop_driver*) {},
      // destroy
      [](teleop_driver* handle) {
        auto* self = reinterpret_cast<ScriptedArm*>(handle);
        try {
          if (self->driver) finish(*self->driver, self->params);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "%s\n", e.what());
        }
        delete self;
      },
      // on_event
      [](teleop_driver* handle, std::uint32_t event, std::int64_t now_ns, char*) -> teleop_driver_result {
        auto* self = reinterpret_cast<ScriptedArm*>(handle);
        if (event == TELEOP_DRIVER_EVENT_ENGAGE) self->driver->start(now_ns);
        if (event == TELEOP_DRIVER_EVENT_PUBLISHED) self->driver->prepareNext();
        return TELEOP_DRIVER_OK;
      },
  };
  return &api;
}

}  // namespace teleop::master::plugin
