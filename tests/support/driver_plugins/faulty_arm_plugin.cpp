// Test driver plugin "faulty_arm": an arm that is where it is told to be (like the kinematic
// simulation) and fails on cue, to test what the station does with a bad driver. Params (text):
//   fail_configure: 1            configure fails ("the arm's controller does not answer")
//   fail_activate: 1             activate fails
//   fault_after_s: T             reads report the arm's fault code 7 from T s after activate on
//   stale_after_s: T             reads repeat the measurement of T s after activate from then on
//   nan_after_s: T               reads return NaN in joint 1 from T s after activate on
//   slow_read_after_s: T         reads take 120 ms from T s after activate on
//   hang_read_after_s: T         one read, T s after activate, does not return for 1.5 s (a hung bus)
//   fail_write_after_s: T        writes fail from T s after activate on
//   wrong_count: 1               reads report one joint fewer
//   recover: 1                   a fault clears at the next activate (the arm is back)
//   write_log: PATH              each write appends "<CLOCK_MONOTONIC ns> <q1> ... <qN>\n"
//   move_on_activate_rad: D      activate finds joint 1 moved by D (the arm was moved while off)
// Each fault starts at its time after every activate (so a recovered arm fails again only as the
// params say: with recover: 1 the fault times are counted from the first activate only).
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "teleop/driver/driver_api.h"
#include "teleop/driver/plugin_support.hpp"

namespace {

constexpr auto nowNs = teleop::driver::plugin::monotonicNs;

constexpr double kNever = 1e9;

struct Arm {
  std::uint32_t n = 0;
  double q[TELEOP_DRIVER_MAX_JOINTS] = {};
  std::vector<std::pair<std::string, std::string>> params;
  bool fail_configure = false, fail_activate = false, wrong_count = false, recover = false;
  double fault_after_s = kNever, stale_after_s = kNever, nan_after_s = kNever, slow_read_after_s = kNever,
         hang_read_after_s = kNever, fail_write_after_s = kNever, move_on_activate_rad = 0.0;
  std::string write_log;
  std::int64_t activated_ns = 0;
  int activations = 0;
  bool recovered = false;
  teleop_driver_state stale{};
  bool have_stale = false;
};

using teleop::driver::plugin::setError;

double since(const Arm& arm) { return static_cast<double>(nowNs() - arm.activated_ns) * 1e-9; }
bool due(const Arm& arm, double after_s) { return !arm.recovered && since(arm) >= after_s; }

teleop_driver* create(const teleop_driver_config* config, char*) {
  auto* arm = new Arm;
  arm->n = config->joint_count;
  for (std::uint32_t j = 0; j < arm->n; ++j) arm->q[j] = config->initial_position[j];
  for (std::uint32_t i = 0; i < config->param_count; ++i)
    arm->params.emplace_back(config->param_keys[i], config->param_values[i]);
  return reinterpret_cast<teleop_driver*>(arm);
}

teleop_driver_result configure(teleop_driver* self, char* error) {
  Arm& arm = *reinterpret_cast<Arm*>(self);
  for (const auto& [key, value] : arm.params) {
    const double number = std::atof(value.c_str());
    if (key == "fail_configure")
      arm.fail_configure = number != 0;
    else if (key == "fail_activate")
      arm.fail_activate = number != 0;
    else if (key == "wrong_count")
      arm.wrong_count = number != 0;
    else if (key == "recover")
      arm.recover = number != 0;
    else if (key == "fault_after_s")
      arm.fault_after_s = number;
    else if (key == "stale_after_s")
      arm.stale_after_s = number;
    else if (key == "nan_after_s")
      arm.nan_after_s = number;
    else if (key == "slow_read_after_s")
      arm.slow_read_after_s = number;
    else if (key == "hang_read_after_s")
      arm.hang_read_after_s = number;
    else if (key == "fail_write_after_s")
      arm.fail_write_after_s = number;
    else if (key == "move_on_activate_rad")
      arm.move_on_activate_rad = number;
    else if (key == "write_log")
      arm.write_log = value;
    else {
      setError(error, ("unknown param " + key).c_str());
      return TELEOP_DRIVER_ERROR;
    }
  }
  if (arm.fail_configure) {
    setError(error, "the arm's controller does not answer");
    return TELEOP_DRIVER_ERROR;
  }
  return TELEOP_DRIVER_OK;
}

teleop_driver_result activate(teleop_driver* self, char* error) {
  Arm& arm = *reinterpret_cast<Arm*>(self);
  if (arm.fail_activate) {
    setError(error, "brakes do not release");
    return TELEOP_DRIVER_ERROR;
  }
  if (arm.activations > 0) {
    if (!arm.recover) {
      setError(error, "the arm is still in fault");
      return TELEOP_DRIVER_ERROR;
    }
    arm.recovered = true;
    arm.q[0] += arm.move_on_activate_rad;
  } else {
    arm.activated_ns = nowNs();
  }
  ++arm.activations;
  arm.have_stale = false;
  return TELEOP_DRIVER_OK;
}

teleop_driver_result read(teleop_driver* self, std::int64_t, teleop_driver_state* state, char* error) {
  Arm& arm = *reinterpret_cast<Arm*>(self);
  if (due(arm, arm.slow_read_after_s)) usleep(120000);
  if (due(arm, arm.hang_read_after_s)) {
    arm.hang_read_after_s = kNever;  // once
    usleep(1500000);
  }
  if (due(arm, arm.stale_after_s) && arm.have_stale) {
    *state = arm.stale;
    return TELEOP_DRIVER_OK;
  }
  state->stamp_ns = nowNs();
  state->joint_count = arm.wrong_count ? arm.n - 1 : arm.n;
  for (std::uint32_t j = 0; j < arm.n; ++j) {
    state->position[j] = arm.q[j];
    state->velocity[j] = 0.0;
    state->effort[j] = 0.0;
  }
  if (due(arm, arm.nan_after_s)) state->position[0] = std::nan("");
  state->fault = 0;
  state->flags = 0;
  if (due(arm, arm.fault_after_s)) {
    state->fault = 7;
    setError(error, "hydraulic pressure lost (fault 7)");
  }
  if (due(arm, arm.stale_after_s)) {
    arm.stale = *state;
    arm.have_stale = true;
  }
  return TELEOP_DRIVER_OK;
}

teleop_driver_result write(teleop_driver* self, const teleop_driver_command* command, char* error) {
  Arm& arm = *reinterpret_cast<Arm*>(self);
  if (due(arm, arm.fail_write_after_s)) {
    setError(error, "servo valve amplifier offline");
    return TELEOP_DRIVER_ERROR;
  }
  for (std::uint32_t j = 0; j < arm.n; ++j) arm.q[j] = command->position[j];
  if (!arm.write_log.empty()) {
    if (FILE* log = std::fopen(arm.write_log.c_str(), "a")) {
      std::fprintf(log, "%lld", static_cast<long long>(nowNs()));
      for (std::uint32_t j = 0; j < arm.n; ++j) std::fprintf(log, " %.9f", command->position[j]);
      std::fprintf(log, "\n");
      std::fclose(log);
    }
  }
  return TELEOP_DRIVER_OK;
}

teleop_driver_result deactivate(teleop_driver*, char*) { return TELEOP_DRIVER_OK; }
void onError(teleop_driver*) {}
void destroy(teleop_driver* self) { delete reinterpret_cast<Arm*>(self); }

}  // namespace

extern "C" const teleop_driver_api* teleop_driver_entry(uint32_t host_abi_version) {
  static const teleop_driver_api api = {TELEOP_DRIVER_ABI_VERSION,
                                        "faulty_arm",
                                        TELEOP_DRIVER_MODE_POSITION,
                                        create,
                                        configure,
                                        activate,
                                        read,
                                        write,
                                        deactivate,
                                        onError,
                                        destroy,
                                        nullptr};
  return host_abi_version == TELEOP_DRIVER_ABI_VERSION ? &api : nullptr;
}
