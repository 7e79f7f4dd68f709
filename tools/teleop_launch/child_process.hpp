#pragma once
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace teleop::launch {

/// A station (or a scripted command) started as a separate process, its stdout and stderr going
/// to a log file. The child dies with the launcher: it gets SIGTERM when the launcher's thread
/// that started it ends, even by SIGKILL (PR_SET_PDEATHSIG; the station's stop handler then
/// stops it cleanly), and it inherits no descriptor of the launcher but the log (all others,
/// DDS sockets and recording files included, are closed before exec).
class ChildProcess {
 public:
  /// Starts `argv[0]` with the arguments, its environment the launcher's plus `extra_env`
  /// ("NAME=VALUE" each, overriding). Throws std::runtime_error if it cannot be started.
  ChildProcess(std::string name, const std::vector<std::string>& argv, const std::string& log_path,
               const std::vector<std::string>& extra_env = {});
  /// Kills the process if it still runs (SIGKILL) and reaps it.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  const std::string& logPath() const { return log_path_; }
  /// True while the process has not exited (reaps it when it has).
  bool running();
  /// Exit code (128 + signal if killed by one); valid once running() is false.
  int exitCode() const { return exit_code_; }
  void signal(int signal_number);
  /// SIGINT, then waits up to `grace`; SIGKILL if still running. Returns the exit code.
  int stop(std::chrono::milliseconds grace);
  /// The last lines of its log, for error messages.
  std::string logTail(int lines) const;

 private:
  std::string name_;
  std::string log_path_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
};

}  // namespace teleop::launch
