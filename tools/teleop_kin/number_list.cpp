#include "number_list.hpp"

#include <cmath>
#include <sstream>

namespace teleop::tools {

std::optional<std::vector<double>> parseNumberList(const std::string& text, std::string& error) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size() || !std::isfinite(value)) {
      error = "'" + item + "' is not a finite number";
      return std::nullopt;
    }
    values.push_back(value);
  }
  if (values.empty()) {
    error = "empty list";
    return std::nullopt;
  }
  return values;
}

}  // namespace teleop::tools
