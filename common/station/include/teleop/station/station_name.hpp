#pragma once
#include <string>

namespace teleop::station {

/// Longest station name: the IDL's string<32> (msg::MAX_STATION_NAME). A longer name would be
/// cut on the wire and commands addressed to it silently missed, so it is refused at start-up.
constexpr std::size_t kMaxStationName = 32;

/// Empty when `name` is a valid station name (1..32 characters of [A-Za-z0-9_-]); otherwise what
/// is wrong with it, for a start-up error or a command-line check.
std::string stationNameProblem(const std::string& name);

}  // namespace teleop::station
