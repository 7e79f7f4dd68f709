#pragma once
#include <cstdint>
#include <string>

#include "teleop/msg/OperatorCommand.h"

namespace teleop::station {

/// True when an operator command names this station, or all stations (empty target).
bool isAddressedTo(const msg::OperatorCommand& command, const std::string& station_name);

/// True when a command is stamped later than now + max_clock_skew: a console whose clock runs
/// ahead (or a forged stamp). Stations refuse such commands, all but ESTOP: accepted, such a RESET
/// could clear an e-stop written after it.
bool isFutureDated(const msg::OperatorCommand& command, std::int64_t now_wall_ns,
                   std::int64_t max_clock_skew_ns);

/// True when an operator command is meant for this station now: addressed to it, and published
/// after the station started (`started_ns`). Operator commands are transient-local, so a
/// restarted station receives the last few old ones; acting on an old ENGAGE would engage a
/// station that must start held.
bool isForStation(const msg::OperatorCommand& command, const std::string& station_name,
                  std::int64_t started_ns);

}  // namespace teleop::station
