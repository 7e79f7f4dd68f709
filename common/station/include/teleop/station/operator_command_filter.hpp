#pragma once
#include <cstdint>
#include <string>

#include "teleop/msg/OperatorCommand.h"

namespace teleop::station {

/// True when an operator command is meant for this station now: addressed to `station_name` or
/// to all (empty target), and published after the station started. Operator commands are
/// transient-local, so a restarted station receives the last few old ones; acting on an old
/// ENGAGE would engage a station that must start held.
bool isForStation(const msg::OperatorCommand& command, const std::string& station_name, std::int64_t started_ns);

}  // namespace teleop::station
