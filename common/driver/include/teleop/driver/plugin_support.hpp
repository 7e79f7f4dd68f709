#pragma once
// C++ helpers for a driver plugin written against driver_api.h (header only, part of the driver
// SDK): the error text of a failed call, the monotonic clock a state is stamped on, and the guard
// that keeps an exception from crossing the C ABI (undefined behaviour if it did).
#include <time.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <string_view>

#include "teleop/driver/driver_api.h"

namespace teleop::driver::plugin {

/// Writes `text` into a call's error buffer (TELEOP_DRIVER_ERROR_SIZE, cut and terminated).
inline void setError(char* error, std::string_view text) {
  std::snprintf(error, TELEOP_DRIVER_ERROR_SIZE, "%.*s", static_cast<int>(text.size()), text.data());
}

/// CLOCK_MONOTONIC [ns], the clock of teleop_driver_state::stamp_ns.
inline std::int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

/// What body() returns; if it throws, the exception's text in `error` and `failed`
/// (TELEOP_DRIVER_ERROR, or nullptr for create).
template <class Result, class Body>
Result guarded(char* error, Result failed, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::exception& e) {
    setError(error, e.what());
  } catch (...) {
    setError(error, "unknown exception");
  }
  return failed;
}

}  // namespace teleop::driver::plugin
