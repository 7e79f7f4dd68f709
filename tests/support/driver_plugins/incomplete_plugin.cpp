// Test driver plugin whose table lacks its read function: the station must refuse it.
#include "teleop/driver/driver_api.h"

namespace {
teleop_driver* create(const teleop_driver_config*, char*) { return nullptr; }
teleop_driver_result ok(teleop_driver*, char*) { return TELEOP_DRIVER_OK; }
teleop_driver_result write(teleop_driver*, const teleop_driver_command*, char*) { return TELEOP_DRIVER_OK; }
void nothing(teleop_driver*) {}
}  // namespace

extern "C" const teleop_driver_api* teleop_driver_entry(uint32_t) {
  static const teleop_driver_api api = {TELEOP_DRIVER_ABI_VERSION, "incomplete", TELEOP_DRIVER_MODE_POSITION,
                                        create, ok, ok, nullptr, write, ok, nothing, nothing, nullptr};
  return &api;
}
