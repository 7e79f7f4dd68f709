#include "console_group.hpp"

#include <algorithm>
#include <exception>

namespace teleop::ctl {

ConsoleGroup::ConsoleGroup(console::OperatorConsole& first, transport::TransportConfig config)
    : config_(std::move(config)), consoles_{&first} {}

std::string ConsoleGroup::join() {
  if (!canJoin()) return "already " + std::to_string(kMaxConsoles) + " consoles";
  try {
    participants_.push_back(std::make_unique<transport::Participant>(config_));
    joined_.push_back(std::make_unique<console::OperatorConsole>(*participants_.back()));
  } catch (const std::exception& e) {
    if (participants_.size() > joined_.size()) participants_.pop_back();
    return e.what();
  }
  consoles_.push_back(joined_.back().get());
  if (current_) issueOn(*consoles_.back(), *current_);
  return "";
}

void ConsoleGroup::issueOn(console::OperatorConsole& console, Command& command) {
  command.issued.emplace_back(&console, console.issue(command.kind, command.confirmers, command.target,
                                                      command.translation_scale, command.rotation_scale));
}

void ConsoleGroup::issue(msg::OperatorCommandKind kind, const std::vector<std::string>& confirmers,
                         const std::string& target, double translation_scale, double rotation_scale) {
  current_ = Command{kind, confirmers, target, translation_scale, rotation_scale, {}};
  for (console::OperatorConsole* console : consoles_) issueOn(*console, *current_);
}

console::CommandTracker ConsoleGroup::tracker() const {
  const auto& issued = current_.value().issued;
  console::CommandTracker merged = issued.front().first->tracker(issued.front().second);
  for (std::size_t i = 1; i < issued.size(); ++i) merged.merge(issued[i].first->tracker(issued[i].second));
  return merged;
}

std::map<std::string, msg::StationStatus> ConsoleGroup::lastStatus() const {
  std::map<std::string, msg::StationStatus> newest;
  for (const console::OperatorConsole* console : consoles_) {
    for (const auto& [name, status] : console->lastStatus()) {
      auto it = newest.find(name);
      if (it == newest.end() || status.publish_time_ns() > it->second.publish_time_ns())
        newest[name] = status;
    }
  }
  return newest;
}

bool ConsoleGroup::heard(const std::string& station) const {
  return std::any_of(consoles_.begin(), consoles_.end(),
                     [&](const console::OperatorConsole* c) { return c->lastStatus().count(station) > 0; });
}

}  // namespace teleop::ctl
