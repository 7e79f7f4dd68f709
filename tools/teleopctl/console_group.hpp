#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "teleop/console/command_tracker.hpp"
#include "teleop/console/operator_console.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/transport_config.hpp"

namespace teleop::ctl {

/// The operator consoles of one teleopctl process: the first, and up to two more, each on a
/// participant of its own, joined beside it when a station stays unheard. A participant whose DDS
/// Security handshake or matching with one station stalled is deaf to it for seconds
/// (docs/restart_recovery.md); a new participant makes new handshakes, and keeping the first
/// means nothing already matched is lost. The current command goes out through every console
/// (also one that joins while it is in flight); a station's confirmation through any counts.
class ConsoleGroup {
 public:
  static constexpr std::size_t kMaxConsoles = 3;

  ConsoleGroup(console::OperatorConsole& first, transport::TransportConfig config);

  bool canJoin() const { return consoles_.size() < kMaxConsoles; }
  /// One more console on a new participant; the current command is written through it too.
  /// Returns the error text when the participant could not be made ("" on success).
  std::string join();
  std::size_t size() const { return consoles_.size(); }

  /// Makes `kind` the current command (the previous one is dropped) and writes it through every
  /// console.
  void issue(msg::OperatorCommandKind kind, const std::vector<std::string>& confirmers,
             const std::string& target, double translation_scale, double rotation_scale);
  bool hasCommand() const { return current_.has_value(); }
  void finish() { current_.reset(); }
  /// The current command's confirmations merged over the consoles, timed from its first write.
  console::CommandTracker tracker() const;

  /// Takes every console's Status samples (and rewrites what is due); `on_sample` for each.
  template <class Callback>
  void pollStatus(Callback&& on_sample) {
    for (console::OperatorConsole* console : consoles_) console->pollStatus(on_sample);
  }
  void pollStatus() {
    pollStatus([](const msg::StationStatus&) {});
  }
  /// The newest Status of each station heard through any console.
  std::map<std::string, msg::StationStatus> lastStatus() const;
  bool heard(const std::string& station) const;

 private:
  struct Command {
    msg::OperatorCommandKind kind;
    std::vector<std::string> confirmers;
    std::string target;
    double translation_scale, rotation_scale;
    std::vector<std::pair<console::OperatorConsole*, std::size_t>> issued;  ///< console, its command id
  };
  void issueOn(console::OperatorConsole& console, Command& command);

  transport::TransportConfig config_;
  std::vector<std::unique_ptr<transport::Participant>> participants_;  ///< of the joined consoles
  std::vector<std::unique_ptr<console::OperatorConsole>> joined_;
  std::vector<console::OperatorConsole*> consoles_;  ///< the first, then the joined ones
  std::optional<Command> current_;
};

}  // namespace teleop::ctl
