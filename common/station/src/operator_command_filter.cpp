#include "teleop/station/operator_command_filter.hpp"

namespace teleop::station {

bool isAddressedTo(const msg::OperatorCommand& command, const std::string& station_name) {
  const std::string& target = command.target_station().to_string();
  return target.empty() || target == station_name;
}

bool isFutureDated(const msg::OperatorCommand& command, std::int64_t now_wall_ns,
                   std::int64_t max_clock_skew_ns) {
  return command.publish_time_ns() > now_wall_ns + max_clock_skew_ns;
}

bool isForStation(const msg::OperatorCommand& command, const std::string& station_name,
                  std::int64_t started_ns) {
  return command.publish_time_ns() >= started_ns && isAddressedTo(command, station_name);
}

}  // namespace teleop::station
