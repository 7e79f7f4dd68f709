#pragma once
// The config layer's name for the time vocabulary of common/time (teleop/time/duration.hpp):
// config readers turn the files' seconds into durations with it.
#include "teleop/time/duration.hpp"

namespace teleop::config {
using time::secondsBetween;
using time::secondsToDuration;
using time::toSeconds;
}  // namespace teleop::config
