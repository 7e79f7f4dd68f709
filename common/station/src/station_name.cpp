#include "teleop/station/station_name.hpp"

#include <cctype>

namespace teleop::station {

std::string stationNameProblem(const std::string& name) {
  if (name.empty()) return "a station name must not be empty";
  if (name.size() > kMaxStationName) {
    return "station name '" + name + "' has " + std::to_string(name.size()) + " characters (at most " +
           std::to_string(kMaxStationName) + ")";
  }
  for (const char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_' && c != '-') {
      return "station name '" + name + "' may hold only letters, digits, '_' and '-'";
    }
  }
  return {};
}

}  // namespace teleop::station
