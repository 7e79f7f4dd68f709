// teleopctl: the operator's console. engage / disengage (clutch) / estop / reset / scale / status.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "teleop/config/parameter_table.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/mapping/mapping_params.hpp"
#include "teleop/station/command_line.hpp"
#include "teleop/station/station_name.hpp"
#include "teleop/station/operator_console.hpp"
#include "teleop/station/transport_config_reader.hpp"
#include "teleop/transport/transport_error.hpp"

namespace {

using teleop::station::OperatorConsole;

nlohmann::json statusJson(const teleop::msg::StationStatus& s) {
  return {{"station", s.station_name().to_string()},
          {"state", teleop::station::toString(s.state())},
          {"solver_status", teleop::station::toString(s.solver_status())},
          {"residual", s.residual()},
          {"min_singular_value", s.min_singular_value()},
          {"tracking_error_m", s.tracking_error_m()},
          {"received", s.received_count()},
          {"rejected", s.rejected_count()},
          {"stale", s.stale_count()},
          {"future", s.future_count()},
          {"foreign_writer", s.foreign_writer_count()},
          {"unsafe", s.unsafe_count()},
          {"dropped", s.dropped_count()},
          {"hold_reason", s.hold_reason().to_string()},
          {"hop_latency_last_us", static_cast<double>(s.hop_latency_last_ns()) * 1e-3},
          {"source_latency_last_us", static_cast<double>(s.source_latency_last_ns()) * 1e-3},
          {"message", s.message().to_string()}};
}

void printTable(const std::map<std::string, teleop::msg::StationStatus>& statuses) {
  std::printf("%-10s %-9s %-14s %10s %12s %9s %9s %9s %7s %12s\n", "station", "state", "solver", "residual",
              "track_err_mm", "received", "rejected", "stale", "hop_us", "source_us");
  for (const auto& [name, s] : statuses) {
    std::printf("%-10s %-9s %-14s %10.2e %12.3f %9llu %9llu %9llu %7.0f %12.0f  %s\n", name.c_str(),
                teleop::station::toString(s.state()), teleop::station::toString(s.solver_status()), s.residual(),
                s.tracking_error_m() * 1e3, static_cast<unsigned long long>(s.received_count()),
                static_cast<unsigned long long>(s.rejected_count()), static_cast<unsigned long long>(s.stale_count()),
                static_cast<double>(s.hop_latency_last_ns()) * 1e-3,
                static_cast<double>(s.source_latency_last_ns()) * 1e-3, s.message().to_string().c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"teleopctl: operator console (engage, disengage, estop, reset, scale, status)"};
  app.require_subcommand(1);
  std::string deployment_file = "config/deployments/local.yaml";
  std::string target;
  int wait_readers = 1;
  double wait_s = 1.5;
  bool as_json = false;
  double watch_s = 0.0;
  double translation_scale = 1.0;
  double rotation_scale = 1.0;
  teleop::station::TransportOverrides overrides;
  app.add_option("--config", deployment_file, "deployment file")->capture_default_str()->check(CLI::ExistingFile);
  teleop::station::addTransportOptions(app, overrides);

  auto add_command = [&](const char* name, const char* help) {
    CLI::App* sub = app.add_subcommand(name, help);
    sub->add_option("--target", target, "station name (default: all stations; an e-stop always stops all)")
        ->check([](const std::string& station) { return teleop::station::stationNameProblem(station); });
    sub->add_option("--wait-readers", wait_readers, "stations that must be listening before the command is sent")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));
    return sub;
  };
  CLI::App* engage = add_command("engage", "close the clutch: the slave follows the master from where both are");
  CLI::App* disengage = add_command("disengage", "open the clutch: the slave holds, the master moves freely");
  CLI::App* estop = add_command("estop", "emergency stop: every station holds and refuses to engage until reset (an e-stop is never addressed to one station; it survives station restarts)");
  CLI::App* reset = add_command("reset", "clear an emergency stop");
  CLI::App* scale = add_command("scale", "set scale C of eq 4.3 (translation, rotation)");
  // The declared range of C (parameter_table.cpp: mapper.scale_translation / scale_rotation, the
  // range SET_SCALE is checked against); inRange refuses NaN too.
  const auto scale_range = [](const teleop::config::Parameter& declared) {
    return [&declared](const std::string& text) -> std::string {
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !declared.inRange(value)) {
        return "scale '" + text + "' is out of range (expected " + declared.expected() + ")";
      }
      return {};
    };
  };
  scale->add_option("translation", translation_scale, "translation scale C")->required()->check(
      scale_range(teleop::config::parameter("deployment", "mapper", "scale_translation")));
  scale->add_option("rotation", rotation_scale, "rotation scale (default 1)")
      ->check(scale_range(teleop::config::parameter("deployment", "mapper", "scale_rotation")));
  CLI::App* status = app.add_subcommand("status", "show each station's last status");
  status->add_option("--wait", wait_s, "seconds to collect status reports")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 3600.0));
  status->add_option("--watch", watch_s, "keep printing for this many seconds")->check(CLI::Range(0.0, 86400.0));
  status->add_flag("--json", as_json, "print JSON instead of a table");

  if (const std::optional<int> exit_code = teleop::station::parseCommandLine(app, argc, argv)) return *exit_code;

  try {
    const auto deployment = teleop::config::loadDeployment(deployment_file);
    // The operator console's identity: may send operator commands and read Status, nothing else.
    teleop::transport::Participant participant(teleop::station::readTransportConfig(deployment, overrides, "console"));
    OperatorConsole console(participant);

    if (status->parsed()) {
      const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(wait_s, watch_s));
      auto next_print = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::min(wait_s, 1.0));
      while (std::chrono::steady_clock::now() < until) {
        console.pollStatus();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (watch_s > 0.0 && std::chrono::steady_clock::now() >= next_print) {
          printTable(console.lastStatus());
          std::printf("\n");
          next_print += std::chrono::seconds(1);
        }
      }
      console.pollStatus();
      if (console.lastStatus().empty()) {
        std::cerr << "teleopctl: no station reported status on domain " << participant.config().domain_id
                  << ", prefix '" << participant.config().topic_prefix << "'\n";
        return 1;
      }
      if (as_json) {
        nlohmann::json all = nlohmann::json::array();
        for (const auto& entry : console.lastStatus()) all.push_back(statusJson(entry.second));
        std::cout << all.dump(2) << "\n";
      } else if (watch_s <= 0.0) {
        printTable(console.lastStatus());
      }
      return 0;
    }

    teleop::msg::OperatorCommandKind kind = teleop::msg::OPERATOR_ENGAGE;
    if (disengage->parsed()) kind = teleop::msg::OPERATOR_DISENGAGE;
    if (estop->parsed()) kind = teleop::msg::OPERATOR_ESTOP;
    if (reset->parsed()) kind = teleop::msg::OPERATOR_RESET;
    if (scale->parsed()) kind = teleop::msg::OPERATOR_SET_SCALE;
    (void)engage;
    if (!console.waitForReaders(wait_readers, std::chrono::seconds(3))) {
      std::cerr << "teleopctl: fewer than " << wait_readers << " station(s) listening on domain "
                << participant.config().domain_id << ", prefix '" << participant.config().topic_prefix
                << "'; command not sent (stations ignore commands older than their start)\n";
      return 1;
    }
    if (!console.send(kind, target, translation_scale, rotation_scale)) {
      std::cerr << "teleopctl: the command could not be written\n";
      return 1;
    }
    // Reliable delivery needs the participant alive for a moment after write().
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    std::cout << "sent " << app.get_subcommands().front()->get_name() << (target.empty() ? " to all" : " to " + target)
              << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "teleopctl: " << e.what() << "\n";
    return 1;
  }
}
