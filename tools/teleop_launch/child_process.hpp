#pragma once
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace teleop::launch {

/// A station started as a separate process, its stdout and stderr going to a log file.
class ChildProcess {
 public:
  /// Starts `argv[0]` with the arguments. Throws std::runtime_error if it cannot be started.
  ChildProcess(std::string name, const std::vector<std::string>& argv, const std::string& log_path);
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
