// Driver plugin "teleop_slave_sim": the simulated hydraulic arm (first-order lag, rate limits).
#include "../sim_slave_driver.hpp"
#include "simulated_arm_plugin.hpp"

namespace {
std::unique_ptr<teleop::slave::SlaveDriver> makeSim(const teleop::slave::plugin::ArmParams& p) {
  return std::make_unique<teleop::slave::SimSlaveDriver>(p.velocity_max, p.arm, p.time_constant_s);
}
}  // namespace

extern "C" const teleop_driver_api* teleop_driver_entry(uint32_t host_abi_version) {
  if (host_abi_version != TELEOP_DRIVER_ABI_VERSION) return nullptr;
  return teleop::slave::plugin::simulatedArmApi<&makeSim, true>("sim");
}
