#pragma once
#include <optional>
#include <string>

namespace teleop::launch {

/// Something the launcher does at a scripted time of a run: an operator command or a fault.
/// Written on the command line as T=ACTION, with T in seconds after the engage:
///   engage | disengage | estop | reset | scale:TRANSLATION[:ROTATION]    operator commands
///   stop:STATION (SIGTERM) | kill:STATION (SIGKILL) | start:STATION     station faults
///   pause:STATION (SIGSTOP) | resume:STATION (SIGCONT)                  a hung station
///   run:SHELL COMMAND                                                   a command of the test
/// STATION is master, mapper or slave. run: starts `/bin/bash -c 'SHELL COMMAND'` as a child of
/// the launcher (log run_<k>.log in the run folder, k = 1, 2, ... in event order), e.g. a hostile
/// participant or a clock step of a faked station clock; the run waits for it before it ends.
struct RunEvent {
  enum class Kind { kEngage, kDisengage, kEstop, kReset, kScale, kStop, kKill, kStart, kPause, kResume, kRun };
  double at_s = 0.0;
  Kind kind = Kind::kEngage;
  std::string station;  ///< for stop / kill / start / pause / resume
  std::string command;  ///< for run: the shell command
  double translation_scale = 1.0;  ///< for scale; checked against mapper.scale_translation's bounds
  double rotation_scale = 1.0;     ///< for scale; absent: mapper.scale_rotation's declared default
  std::string text;     ///< as written, for logs and run.json
};

/// Parses "T=ACTION"; std::nullopt with `error` set when it is not one of the forms above.
std::optional<RunEvent> parseRunEvent(const std::string& text, std::string& error);

}  // namespace teleop::launch
