// Driver plugin "teleop_slave_kinematic": the seed's kinematic simulation (no lag).
#include "../kinematic_slave_driver.hpp"
#include "simulated_arm_plugin.hpp"

namespace {
std::unique_ptr<teleop::slave::SlaveDriver> makeKinematic(const teleop::slave::plugin::ArmParams& p) {
  return std::make_unique<teleop::slave::KinematicSlaveDriver>(p.arm);
}
}  // namespace

extern "C" const teleop_driver_api* teleop_driver_entry(uint32_t host_abi_version) {
  if (host_abi_version != TELEOP_DRIVER_ABI_VERSION) return nullptr;
  return teleop::slave::plugin::simulatedArmApi<&makeKinematic, false>("kinematic");
}
