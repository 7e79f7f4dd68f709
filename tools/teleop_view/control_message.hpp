#pragma once
#include <optional>
#include <string_view>

namespace teleop::view {

/// A control message of the page (replay only), JSON {"cmd": "play" | "pause" | "speed" |
/// "seek", "value": number}. The server limits its size (WebServer::kMaxMessageBytes).
struct ControlMessage {
  enum class Command { kPlay, kPause, kSpeed, kSeek };
  Command command;
  double value = 0.0;  ///< speed [x real time] or seek position [s]; 0 when absent
};

/// Deepest nesting of arrays and objects a control message may have: it is one flat object
/// (depth 1). A deeper text is refused before it is parsed.
constexpr int kMaxControlDepth = 4;

/// True when `text` nests arrays and objects at most `max_depth` deep (strings and their
/// escapes are skipped, so brackets inside strings do not count). Linear, allocates nothing.
bool nestingWithin(std::string_view text, int max_depth);

/// The message, or nullopt for anything else (not JSON, nested deeper than kMaxControlDepth,
/// not an object, no known "cmd" string): the page cannot stop the viewer.
std::optional<ControlMessage> parseControlMessage(std::string_view text);

}  // namespace teleop::view
