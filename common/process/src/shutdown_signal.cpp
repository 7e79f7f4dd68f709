#include "teleop/process/shutdown_signal.hpp"

#include <pthread.h>

#include <atomic>
#include <csignal>

namespace teleop::process {
namespace {

std::atomic<bool> g_stop_requested{false};

extern "C" void onSignal(int /*signal*/) { g_stop_requested.store(true); }

}  // namespace

void ShutdownSignal::install() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // teleop-launch starts its children with both signals blocked, so that a stop sent before
  // this point stays pending instead of killing the process: delivered now, it is a clean stop.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_UNBLOCK, &stop_signals, nullptr);
}

bool ShutdownSignal::requested() { return g_stop_requested.load(); }

void ShutdownSignal::request() { g_stop_requested.store(true); }

}  // namespace teleop::process
