#include "teleop/station/shutdown_signal.hpp"

#include <atomic>
#include <csignal>

namespace teleop::station {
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
}

bool ShutdownSignal::requested() { return g_stop_requested.load(); }

void ShutdownSignal::request() { g_stop_requested.store(true); }

}  // namespace teleop::station
