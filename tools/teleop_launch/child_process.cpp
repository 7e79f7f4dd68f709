#include "child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <deque>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace teleop::launch {

namespace {

/// The environment for the child: this process's, with `extra` ("NAME=VALUE") replacing or adding
/// variables. Built before fork: after fork in a multi-threaded process only async-signal-safe
/// calls are allowed, and setenv is not one.
std::vector<std::string> childEnvironment(const std::vector<std::string>& extra) {
  std::vector<std::string> env;
  auto name_of = [](const std::string& entry) { return entry.substr(0, entry.find('=')); };
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string text(*entry);
    bool replaced = false;
    for (const std::string& e : extra) replaced = replaced || name_of(e) == name_of(text);
    if (!replaced) env.push_back(text);
  }
  env.insert(env.end(), extra.begin(), extra.end());
  return env;
}

/// Closes every descriptor above stderr (the launcher's sockets, CSV files, log descriptor).
void closeInheritedDescriptors() {
  if (::close_range(3, ~0U, 0) == 0) return;
  const long max_fd = ::sysconf(_SC_OPEN_MAX);
  for (long fd = 3; fd < (max_fd > 0 ? max_fd : 65536); ++fd) ::close(static_cast<int>(fd));
}

}  // namespace

ChildProcess::ChildProcess(std::string name, const std::vector<std::string>& argv, const std::string& log_path,
                           const std::vector<std::string>& extra_env)
    : name_(std::move(name)), log_path_(log_path) {
  const int log_fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error("cannot open " + log_path + ": " + std::strerror(errno));
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  const std::vector<std::string> env_strings = childEnvironment(extra_env);
  std::vector<char*> env;
  for (const std::string& entry : env_strings) env.push_back(const_cast<char*>(entry.c_str()));
  env.push_back(nullptr);
  const pid_t launcher_pid = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(log_fd);
    throw std::runtime_error("cannot fork for " + name_ + ": " + std::strerror(errno));
  }
  if (pid_ == 0) {
    // Die with the launcher: SIGTERM when it ends (a station's stop handler makes that a clean
    // stop; the signal stays pending until the handler is installed, see below). If the launcher
    // died before this line, the parent is already someone else: exit now.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != launcher_pid) ::_exit(128 + SIGTERM);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    closeInheritedDescriptors();
    ::setpgid(0, 0);  // its own group: a Ctrl-C at the terminal reaches the launcher, which stops it
    // Stop signals stay blocked (and pending) until the station installs its handler
    // (ShutdownSignal::install unblocks them): a stop right after the start is then a clean
    // stop, not death by the default action while the program is still loading.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    ::sigprocmask(SIG_BLOCK, &stop_signals, nullptr);
    ::execve(args[0], args.data(), env.data());
    static const char kMessage[] = "cannot execute the station: ";
    (void)!::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    (void)!::write(STDERR_FILENO, args[0], std::strlen(args[0]));
    (void)!::write(STDERR_FILENO, "\n", 1);
    ::_exit(127);
  }
  ::close(log_fd);
}

ChildProcess::~ChildProcess() {
  if (running()) {
    signal(SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
}

bool ChildProcess::running() {
  if (exited_) return false;
  int status = 0;
  const pid_t result = ::waitpid(pid_, &status, WNOHANG);
  if (result == 0) return true;
  exited_ = true;
  if (result == pid_) exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return false;
}

void ChildProcess::signal(int signal_number) {
  if (!exited_) ::kill(pid_, signal_number);
}

int ChildProcess::stop(std::chrono::milliseconds grace) {
  signal(SIGINT);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (running() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (running()) {
    signal(SIGKILL);
    while (running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return exit_code_;
}

std::string ChildProcess::logTail(int lines) const {
  std::ifstream in(log_path_);
  std::deque<std::string> tail;
  std::string line;
  while (std::getline(in, line)) {
    tail.push_back(line);
    if (static_cast<int>(tail.size()) > lines) tail.pop_front();
  }
  std::string text;
  for (const std::string& l : tail) text += "    " + l + "\n";
  return text;
}

}  // namespace teleop::launch
