#include "run_event.hpp"

#include <cmath>

#include "teleop/config/parameter_table.hpp"
#include "teleop/process/command_line.hpp"

namespace teleop::launch {
namespace {

bool parseNumber(const std::string& text, double& value) {
  try {
    size_t used = 0;
    value = std::stod(text, &used);
    return used == text.size() && std::isfinite(value);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::optional<RunEvent> parseRunEvent(const std::string& text, std::string& error) {
  RunEvent event;
  event.text = text;
  const size_t equals = text.find('=');
  if (equals == std::string::npos || !parseNumber(text.substr(0, equals), event.at_s) || event.at_s < 0.0) {
    error = "'" + text + "': expected T=ACTION with T >= 0 seconds";
    return std::nullopt;
  }
  const std::string action = text.substr(equals + 1);
  const size_t colon = action.find(':');
  const std::string verb = action.substr(0, colon);
  const std::string argument = colon == std::string::npos ? "" : action.substr(colon + 1);
  using Kind = RunEvent::Kind;
  if (verb == "engage" || verb == "disengage" || verb == "estop" || verb == "reset") {
    event.kind = verb == "engage" ? Kind::kEngage : verb == "disengage" ? Kind::kDisengage : verb == "estop" ? Kind::kEstop : Kind::kReset;
    if (!argument.empty()) {
      error = "'" + text + "': " + verb + " takes no argument";
      return std::nullopt;
    }
    return event;
  }
  if (verb == "scale") {
    event.kind = Kind::kScale;
    const config::Parameter& translation = config::parameter("deployment", "mapper", "scale_translation");
    const config::Parameter& rotation = config::parameter("deployment", "mapper", "scale_rotation");
    event.rotation_scale = process::declaredDefault("deployment", "mapper", "scale_rotation");
    const size_t second = argument.find(':');
    const bool ok = parseNumber(argument.substr(0, second), event.translation_scale) &&
                    (second == std::string::npos || parseNumber(argument.substr(second + 1), event.rotation_scale));
    if (!ok || !translation.inRange(event.translation_scale) || !rotation.inRange(event.rotation_scale)) {
      error = "'" + text + "': expected scale:TRANSLATION[:ROTATION], TRANSLATION " + translation.expected() +
              " and ROTATION " + rotation.expected() + " (the mapper's scale_translation and scale_rotation)";
      return std::nullopt;
    }
    return event;
  }
  if (verb == "stop" || verb == "kill" || verb == "start" || verb == "pause" || verb == "resume") {
    event.kind = verb == "stop"    ? Kind::kStop
                 : verb == "kill"  ? Kind::kKill
                 : verb == "start" ? Kind::kStart
                 : verb == "pause" ? Kind::kPause
                                   : Kind::kResume;
    event.station = argument;
    if (argument != "master" && argument != "mapper" && argument != "slave") {
      error = "'" + text + "': expected " + verb + ":master, " + verb + ":mapper or " + verb + ":slave";
      return std::nullopt;
    }
    return event;
  }
  if (verb == "run") {
    event.kind = Kind::kRun;
    event.command = argument;
    if (argument.find_first_not_of(" \t") == std::string::npos) {
      error = "'" + text + "': expected run:COMMAND with a command";
      return std::nullopt;
    }
    return event;
  }
  error = "'" + text + "': unknown action '" + verb + "' (engage, disengage, estop, reset, scale, stop, kill, start, pause, resume, run)";
  return std::nullopt;
}

}  // namespace teleop::launch
