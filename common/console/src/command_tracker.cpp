#include "teleop/console/command_tracker.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace teleop::console {
namespace {

std::string milliseconds(CommandTracker::Clock::duration d) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f ms", std::chrono::duration<double, std::milli>(d).count());
  return text;
}

}  // namespace

const char* commandName(msg::OperatorCommandKind kind) {
  switch (kind) {
    case msg::OPERATOR_ENGAGE:
      return "engage";
    case msg::OPERATOR_DISENGAGE:
      return "disengage";
    case msg::OPERATOR_ESTOP:
      return "estop";
    case msg::OPERATOR_RESET:
      return "reset";
    case msg::OPERATOR_SET_SCALE:
      return "scale";
  }
  return "unknown";
}

CommandTracker::CommandTracker(msg::OperatorCommandKind kind, const std::vector<std::string>& stations,
                               Clock::time_point started)
    : kind_(kind), started_(started) {
  if (stations.empty()) throw std::invalid_argument("a command needs at least one station to confirm it");
  for (const std::string& name : stations) {
    if (std::none_of(stations_.begin(), stations_.end(), [&](const Station& s) { return s.name == name; })) {
      Station station;
      station.name = name;
      stations_.push_back(station);
    }
  }
}

void CommandTracker::addWrite(std::uint64_t sequence, std::int64_t publish_time_ns, Clock::time_point at) {
  last_write_ = at;
  if (writes_.size() == kMaxWrites) writes_.erase(writes_.begin());
  writes_.push_back({sequence, publish_time_ns});
}

bool CommandTracker::isOurs(const msg::StationStatus& status) const {
  return std::any_of(writes_.begin(), writes_.end(), [&](const Write& w) {
    return w.sequence == status.command_sequence() && w.publish_time_ns == status.command_publish_time_ns();
  });
}

void CommandTracker::onStatus(const msg::StationStatus& status, Clock::time_point now) {
  const std::string name = status.station_name().to_string();
  auto station =
      std::find_if(stations_.begin(), stations_.end(), [&](const Station& s) { return s.name == name; });
  if (station == stations_.end() || station->state != StationState::kWaiting || !isOurs(status)) return;
  switch (status.command_result()) {
    case msg::COMMAND_APPLIED:
    case msg::COMMAND_NO_EFFECT:
      // An e-stop is confirmed by the state it must cause, not by the receipt alone.
      if (kind_ == msg::OPERATOR_ESTOP && status.state() != msg::STATION_ESTOPPED) return;
      station->state = StationState::kConfirmed;
      break;
    case msg::COMMAND_REFUSED:
      station->state = StationState::kRefused;
      station->note = status.command_note().to_string();
      break;
    case msg::COMMAND_NONE:
    default:
      return;
  }
  station->elapsed = now - started_;
}

void CommandTracker::merge(const CommandTracker& other) {
  if (other.kind_ != kind_) throw std::invalid_argument("CommandTracker::merge: another kind of command");
  for (Station& station : stations_) {
    if (station.state != StationState::kWaiting) continue;
    for (const Station& theirs : other.stations_) {
      if (theirs.name != station.name || theirs.state == StationState::kWaiting) continue;
      station.state = theirs.state;
      station.note = theirs.note;
      station.elapsed = theirs.elapsed + (other.started_ - started_);
    }
  }
}

bool CommandTracker::done() const {
  return std::none_of(stations_.begin(), stations_.end(),
                      [](const Station& s) { return s.state == StationState::kWaiting; });
}

bool CommandTracker::allConfirmed() const {
  return std::all_of(stations_.begin(), stations_.end(),
                     [](const Station& s) { return s.state == StationState::kConfirmed; });
}

std::string CommandTracker::summary(Clock::time_point now) const {
  std::string confirmed, refused, waiting;
  const auto add = [](std::string& list, const std::string& item) {
    list += (list.empty() ? "" : ", ") + item;
  };
  for (const Station& s : stations_) {
    switch (s.state) {
      case StationState::kConfirmed:
        add(confirmed, s.name + " (" + milliseconds(s.elapsed) + ")");
        break;
      case StationState::kRefused:
        add(refused, s.name + " (" + s.note + ")");
        break;
      case StationState::kWaiting:
        add(waiting, s.name);
        break;
    }
  }
  std::string text = commandName(kind_);
  if (!confirmed.empty()) text += " confirmed by " + confirmed;
  if (!refused.empty()) text += std::string(confirmed.empty() ? "" : ";") + " REFUSED by " + refused;
  if (!waiting.empty()) {
    text += std::string(confirmed.empty() && refused.empty() ? "" : ";") + " NOT confirmed by " + waiting +
            " after " + milliseconds(now - started_);
  }
  return text;
}

}  // namespace teleop::console
