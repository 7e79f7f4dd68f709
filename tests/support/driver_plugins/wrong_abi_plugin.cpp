// Test driver plugin built for another ABI version: the station must refuse it.
#include "teleop/driver/driver_api.h"

extern "C" const teleop_driver_api* teleop_driver_entry(uint32_t) {
  static const teleop_driver_api api = {TELEOP_DRIVER_ABI_VERSION + 1, "wrong_abi", TELEOP_DRIVER_MODE_POSITION,
                                        nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr};
  return &api;
}
