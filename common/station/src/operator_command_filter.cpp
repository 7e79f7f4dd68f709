#include "teleop/station/operator_command_filter.hpp"

namespace teleop::station {

bool isForStation(const msg::OperatorCommand& command, const std::string& station_name, std::int64_t started_ns) {
  if (command.publish_time_ns() < started_ns) return false;
  const std::string& target = command.target_station().to_string();
  return target.empty() || target == station_name;
}

}  // namespace teleop::station
