#pragma once
#include <optional>
#include <string>
#include <vector>

namespace teleop::tools {

/// Parses "a,b,c" into finite doubles; std::nullopt with `error` set if any entry is not a
/// finite number.
std::optional<std::vector<double>> parseNumberList(const std::string& text, std::string& error);

}  // namespace teleop::tools
