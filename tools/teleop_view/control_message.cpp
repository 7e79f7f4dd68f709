#include "control_message.hpp"

#include <nlohmann/json.hpp>

namespace teleop::view {

bool nestingWithin(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return false;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return true;
}

std::optional<ControlMessage> parseControlMessage(std::string_view text) {
  if (!nestingWithin(text, kMaxControlDepth)) return std::nullopt;
  const nlohmann::json message = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (message.is_discarded() || !message.is_object()) return std::nullopt;
  const auto cmd = message.find("cmd");
  if (cmd == message.end() || !cmd->is_string()) return std::nullopt;
  ControlMessage out{ControlMessage::Command::kPlay};
  const auto value = message.find("value");
  if (value != message.end() && value->is_number()) out.value = value->get<double>();
  const std::string& name = cmd->get_ref<const std::string&>();
  if (name == "play")
    out.command = ControlMessage::Command::kPlay;
  else if (name == "pause")
    out.command = ControlMessage::Command::kPause;
  else if (name == "speed")
    out.command = ControlMessage::Command::kSpeed;
  else if (name == "seek")
    out.command = ControlMessage::Command::kSeek;
  else
    return std::nullopt;
  return out;
}

}  // namespace teleop::view
