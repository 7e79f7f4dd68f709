#include "teleop/station/cycle_ceiling.hpp"

#include <algorithm>

namespace teleop::station {

CycleCeiling::CycleCeiling(double max_rate_hz, int burst)
    : period_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / max_rate_hz))),
      tolerance_(period_ * (std::max(burst, 1) - 1)) {}

void CycleCeiling::consume(Clock::time_point now) { theoretical_ = std::max(theoretical_, now) + period_; }

}  // namespace teleop::station
