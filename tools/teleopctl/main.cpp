// teleopctl: the operator's console. engage / disengage (clutch) / estop / reset / scale / status,
// and watch (a console that stays up). A command succeeds only when every station it is for has
// confirmed it in its Status.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "console_group.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/parameter_table.hpp"
#include "teleop/console/command_tracker.hpp"
#include "teleop/console/deployment_stations.hpp"
#include "teleop/console/operator_console.hpp"
#include "teleop/console/silence_watch.hpp"
#include "teleop/process/command_line.hpp"
#include "teleop/process/transport_config_reader.hpp"
#include "teleop/station/station_name.hpp"
#include "teleop/transport/monotonic_clock.hpp"
#include "teleop/transport/sample_origin.hpp"
#include "teleop/transport/transport_error.hpp"

namespace {

using teleop::console::CommandTracker;
using teleop::console::OperatorConsole;
using teleop::console::SilenceWatch;
using teleop::ctl::ConsoleGroup;
using Clock = std::chrono::steady_clock;

nlohmann::json statusJson(const teleop::msg::StationStatus& s) {
  return {{"station", s.station_name().to_string()},
          {"state", teleop::console::toString(s.state())},
          {"solver_status", teleop::console::toString(s.solver_status())},
          {"residual", s.residual()},
          {"min_singular_value", s.min_singular_value()},
          {"tracking_error_m", s.tracking_error_m()},
          {"received", s.received_count()},
          {"feedback", s.feedback_count()},
          {"rejected", s.rejected_count()},
          {"stale", s.stale_count()},
          {"future", s.future_count()},
          {"foreign_writer", s.foreign_writer_count()},
          {"unsafe", s.unsafe_count()},
          {"dropped", s.dropped_count()},
          {"hold_reason", s.hold_reason().to_string()},
          {"hop_latency_last_us", static_cast<double>(s.hop_latency_last_ns()) * 1e-3},
          {"source_latency_last_us", static_cast<double>(s.source_latency_last_ns()) * 1e-3},
          {"estop_latched_ns", s.estop_latched_ns()},
          {"last_command",
           {{"writer", teleop::transport::toString(s.command_writer())},
            {"sequence", s.command_sequence()},
            {"publish_time_ns", s.command_publish_time_ns()},
            {"result", teleop::console::toString(s.command_result())},
            {"note", s.command_note().to_string()}}},
          {"commands_refused", s.command_refused_count()},
          {"secured", s.secured()},
          {"message", s.message().to_string()}};
}

void printTable(const std::map<std::string, teleop::msg::StationStatus>& statuses) {
  std::printf("%-10s %-9s %-14s %10s %12s %9s %9s %9s %7s %12s\n", "station", "state", "solver", "residual",
              "track_err_mm", "received", "rejected", "stale", "hop_us", "source_us");
  for (const auto& [name, s] : statuses) {
    std::printf("%-10s %-9s %-14s %10.2e %12.3f %9llu %9llu %9llu %7.0f %12.0f  %s\n", name.c_str(),
                teleop::console::toString(s.state()), teleop::console::toString(s.solver_status()),
                s.residual(), s.tracking_error_m() * 1e3, static_cast<unsigned long long>(s.received_count()),
                static_cast<unsigned long long>(s.rejected_count()),
                static_cast<unsigned long long>(s.stale_count()),
                static_cast<double>(s.hop_latency_last_ns()) * 1e-3,
                static_cast<double>(s.source_latency_last_ns()) * 1e-3,
                (std::string(s.secured() ? "" : "UNSECURED ") + s.message().to_string()).c_str());
  }
  std::fflush(stdout);
}

nlohmann::json trackerJson(const CommandTracker& tracker) {
  nlohmann::json stations = nlohmann::json::array();
  for (const CommandTracker::Station& s : tracker.stations()) {
    const char* state = s.state == CommandTracker::StationState::kConfirmed ? "confirmed"
                        : s.state == CommandTracker::StationState::kRefused ? "refused"
                                                                            : "not_confirmed";
    nlohmann::json entry = {{"station", s.name}, {"state", state}};
    if (s.state != CommandTracker::StationState::kWaiting) {
      entry["elapsed_ms"] = std::chrono::duration<double, std::milli>(s.elapsed).count();
    }
    if (!s.note.empty()) entry["note"] = s.note;
    stations.push_back(entry);
  }
  return {{"command", teleop::console::commandName(tracker.kind())},
          {"confirmed", tracker.allConfirmed()},
          {"writes", tracker.writes()},
          {"stations", stations}};
}

/// Prints a finished command's outcome: the summary line (stdout when confirmed, stderr when
/// not), or one JSON line. True when every station confirmed it.
bool report(const CommandTracker& tracker, bool as_json) {
  if (as_json) {
    std::cout << trackerJson(tracker).dump() << std::endl;
  } else if (tracker.allConfirmed()) {
    std::cout << tracker.summary(Clock::now()) << std::endl;
  } else {
    std::cerr << "teleopctl: " << tracker.summary(Clock::now()) << std::endl;
  }
  return tracker.allConfirmed();
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

/// The stations that must confirm: the named target, else every station of the deployment (or
/// of --stations). An e-stop is for every station, whatever --target says.
std::vector<std::string> confirmers(teleop::msg::OperatorCommandKind kind, const std::string& target,
                                    const std::vector<std::string>& stations) {
  if (!target.empty() && kind != teleop::msg::OPERATOR_ESTOP) return {target};
  return stations;
}

/// A one-shot command from a fresh console, confirmed by `confirmers`. A fresh participant's DDS
/// Security handshake or matching with one station now and then stalls for seconds
/// (docs/restart_recovery.md): while a station that must confirm has sent no Status at all
/// `rejoin_after_s` after the last console joined, one more console (a new participant) joins
/// beside the others, up to three, and writes the command too. A station's confirmation through
/// any of them counts; the times count from the first write.
CommandTracker confirmedCommand(ConsoleGroup& group, teleop::msg::OperatorCommandKind kind,
                                const std::vector<std::string>& confirmers, std::chrono::milliseconds timeout,
                                const std::string& target, double translation_scale, double rotation_scale,
                                double rejoin_after_s) {
  const auto deadline = Clock::now() + timeout;
  const auto rejoin_after =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(rejoin_after_s));
  group.issue(kind, confirmers, target, translation_scale, rotation_scale);
  auto last_join = Clock::now();
  while (true) {
    group.pollStatus();
    CommandTracker merged = group.tracker();
    const auto now = Clock::now();
    if (merged.done() || now >= deadline) return merged;
    if (rejoin_after_s > 0 && group.canJoin() && now - last_join >= rejoin_after) {
      std::string unheard;
      for (const CommandTracker::Station& s : merged.stations())
        if (s.state == CommandTracker::StationState::kWaiting && !group.heard(s.name))
          unheard += (unheard.empty() ? "" : ", ") + s.name;
      if (!unheard.empty()) {
        std::fprintf(stderr,
                     "teleopctl: no status from %s after %.1f s: one more participant writes the command\n",
                     unheard.c_str(), std::chrono::duration<double>(now - last_join).count());
        if (const std::string problem = group.join(); !problem.empty())
          std::fprintf(stderr, "teleopctl: the extra participant failed: %s\n", problem.c_str());
        last_join = Clock::now();
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

/// One console command typed into `teleopctl watch`.
struct ConsoleLine {
  teleop::msg::OperatorCommandKind kind = teleop::msg::OPERATOR_ENGAGE;
  std::string target;
  // A SET_SCALE with one value: the rotation scale's declared default.
  double translation_scale = teleop::process::declaredDefault("deployment", "mapper", "scale_translation");
  double rotation_scale = teleop::process::declaredDefault("deployment", "mapper", "scale_rotation");
};

/// Parses "engage [STATION]", "disengage [STATION]", "estop", "reset [STATION]", "scale C [CR]".
/// Returns the error text, empty when it parsed.
std::string parseConsoleLine(const std::string& line, ConsoleLine& out) {
  std::stringstream stream(line);
  std::string word;
  stream >> word;
  std::vector<std::string> args;
  for (std::string arg; stream >> arg;) args.push_back(arg);
  const auto target = [&]() -> std::string {
    if (args.size() > 1) return "at most one station name";
    if (args.size() == 1) {
      out.target = args[0];
      return teleop::station::stationNameProblem(args[0]);
    }
    return {};
  };
  if (word == "engage") {
    out.kind = teleop::msg::OPERATOR_ENGAGE;
    return target();
  }
  if (word == "disengage") {
    out.kind = teleop::msg::OPERATOR_DISENGAGE;
    return target();
  }
  if (word == "reset") {
    out.kind = teleop::msg::OPERATOR_RESET;
    return target();
  }
  if (word == "estop") {
    out.kind = teleop::msg::OPERATOR_ESTOP;
    return args.empty() ? "" : "estop takes no station: it stops every station";
  }
  if (word == "scale") {
    out.kind = teleop::msg::OPERATOR_SET_SCALE;
    if (args.empty() || args.size() > 2) return "scale C [CR]";
    for (std::size_t i = 0; i < args.size(); ++i) {
      const teleop::config::Parameter& range =
          teleop::config::parameter("deployment", "mapper", i == 0 ? "scale_translation" : "scale_rotation");
      char* end = nullptr;
      const double value = std::strtod(args[i].c_str(), &end);
      if (end == args[i].c_str() || *end != '\0' || !range.inRange(value)) {
        return "scale '" + args[i] + "' is out of range (expected " + range.expected() + ")";
      }
      (i == 0 ? out.translation_scale : out.rotation_scale) = value;
    }
    return {};
  }
  return "unknown command '" + word + "' (engage, disengage, estop, reset, scale C [CR], status, quit)";
}

/// Lines of standard input, read on their own thread so that the console keeps serving. The
/// thread is detached (it blocks in getline until input ends, which may be after `watch` has
/// returned on "quit"), so what it writes to is shared with it, never owned by the reader alone.
class LineReader {
 public:
  LineReader() : state_(std::make_shared<State>()) {
    std::thread([state = state_] {
      for (std::string line; std::getline(std::cin, line);) {
        const std::lock_guard<std::mutex> lock(state->mutex);
        state->lines.push_back(line);
      }
      const std::lock_guard<std::mutex> lock(state->mutex);
      state->closed = true;
    }).detach();
  }
  /// The next line, if one is waiting; `closed` when input has ended and nothing is left.
  std::optional<std::string> next(bool& closed) {
    const std::lock_guard<std::mutex> lock(state_->mutex);
    closed = state_->closed && state_->lines.empty();
    if (state_->lines.empty()) return std::nullopt;
    std::string line = state_->lines.front();
    state_->lines.pop_front();
    return line;
  }

 private:
  struct State {
    std::mutex mutex;
    std::deque<std::string> lines;
    bool closed = false;
  };
  std::shared_ptr<State> state_;
};

/// teleopctl watch: one participant for the whole session (no security handshake per command),
/// the status table every `period_s`, and commands from standard input, each confirmed.
int watch(ConsoleGroup& consoles, const std::vector<std::string>& stations, double period_s,
          std::chrono::milliseconds timeout, bool as_json, double silence_s, double rejoin_after_s) {
  LineReader input;
  // Each station's Status is expected: a silent one is said once on stderr (a JSON line with
  // --json) and once when heard again (docs/operator_console.md, "Silence").
  std::vector<SilenceWatch::Stream> expected;
  for (const std::string& name : stations)
    expected.push_back(
        {name, "status",
         std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(silence_s))});
  // A station silent for rejoin_after_s: one more participant joins beside the first (no more
  // than ConsoleGroup::kMaxConsoles; the wait doubles each time).
  const auto rejoin_wait = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(rejoin_after_s > 0 ? rejoin_after_s : 1e9));
  SilenceWatch silence(expected, teleop::transport::monotonicNs(),
                       SilenceWatch::RejoinPolicy{rejoin_wait, rejoin_wait * 4});
  const auto on_status = [&](const teleop::msg::StationStatus& m) {
    silence.heard(silence.find(m.station_name().to_string(), "status"), teleop::transport::monotonicNs());
  };
  Clock::time_point pending_deadline{};
  std::deque<ConsoleLine> queued;
  bool all_confirmed = true;
  auto next_print =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
  bool input_closed = false;
  while (true) {
    bool closed = false;
    while (const std::optional<std::string> line = input.next(closed)) {
      if (line->empty() || line->front() == '#') continue;
      if (*line == "quit" || *line == "exit") {
        closed = true;
        break;
      }
      if (*line == "status") {
        if (as_json) {
          nlohmann::json all = nlohmann::json::array();
          for (const auto& entry : consoles.lastStatus()) all.push_back(statusJson(entry.second));
          std::cout << all.dump() << std::endl;
        } else {
          printTable(consoles.lastStatus());
        }
        continue;
      }
      ConsoleLine command;
      if (const std::string problem = parseConsoleLine(*line, command); !problem.empty()) {
        std::cerr << "teleopctl: " << problem << std::endl;
        all_confirmed = false;
        continue;
      }
      // An e-stop goes out at once, ahead of anything queued or in flight.
      if (command.kind == teleop::msg::OPERATOR_ESTOP) {
        queued.push_front(command);
        if (consoles.hasCommand() && consoles.tracker().kind() != teleop::msg::OPERATOR_ESTOP) {
          all_confirmed = report(consoles.tracker(), as_json) && all_confirmed;
          consoles.finish();
        }
      } else {
        queued.push_back(command);
      }
    }
    input_closed = input_closed || closed;
    if (!consoles.hasCommand() && !queued.empty()) {
      const ConsoleLine& next = queued.front();
      consoles.issue(next.kind, confirmers(next.kind, next.target, stations), next.target,
                     next.translation_scale, next.rotation_scale);
      pending_deadline = Clock::now() + timeout;
      queued.pop_front();
    }
    consoles.pollStatus(on_status);
    const std::int64_t now_ns = teleop::transport::monotonicNs();
    if (rejoin_after_s > 0 && consoles.canJoin() && silence.rejoinDue(now_ns)) {
      std::string silent;
      for (const SilenceWatch::Silent& q : silence.silent(now_ns))
        silent += (silent.empty() ? "" : ", ") + q.station;
      std::fprintf(stderr, "teleopctl: no status from %s: one more participant joins (%zu in all)\n",
                   silent.c_str(), consoles.size() + 1);
      if (const std::string problem = consoles.join(); !problem.empty())
        std::fprintf(stderr, "teleopctl: the extra participant failed: %s\n", problem.c_str());
      silence.rejoined(teleop::transport::monotonicNs());
    }
    for (const SilenceWatch::Event& e : silence.update(now_ns)) {
      const bool went = e.kind == SilenceWatch::Event::Kind::kWentSilent;
      if (as_json) {
        std::cout << nlohmann::json{{"event", went ? "silent" : "heard_again"},
                                    {"station", e.station},
                                    {"silent_s", e.silent_s}}
                         .dump()
                  << std::endl;
      } else {
        std::fprintf(stderr, "teleopctl: %s\n", SilenceWatch::describe(e, "the start").c_str());
      }
    }
    if (consoles.hasCommand()) {
      const CommandTracker tracker = consoles.tracker();
      if (tracker.done() || Clock::now() >= pending_deadline) {
        all_confirmed = report(tracker, as_json) && all_confirmed;
        consoles.finish();
      }
    }
    if (input_closed && !consoles.hasCommand() && queued.empty()) return all_confirmed ? 0 : 1;
    if (period_s > 0.0 && Clock::now() >= next_print && !as_json) {
      printTable(consoles.lastStatus());
      std::printf("\n");
      next_print += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "teleopctl: operator console (engage, disengage, estop, reset, scale, status, watch). A command "
      "succeeds (exit 0) only when every station it is for confirmed it in its Status; otherwise it names "
      "the stations that did not and exits 1."};
  app.require_subcommand(1);
  std::string deployment_file;
  std::string target;
  std::string stations_text;
  int wait_readers = 0;
  double wait_s = 1.5;
  double timeout_s = 5.0;
  bool as_json = false;
  double watch_s = 0.0;
  double silence_s = 2.0;
  double rejoin_after_s = 1.5;
  double watch_rejoin_after_s = 5.0;
  double period_s = 1.0;
  double translation_scale = teleop::process::declaredDefault("deployment", "mapper", "scale_translation");
  double rotation_scale = teleop::process::declaredDefault("deployment", "mapper", "scale_rotation");
  teleop::process::TransportOverrides overrides;
  teleop::process::addFileOption(
      app, "--config", deployment_file,
      "deployment file (default: $TELEOP_DEPLOYMENT, else config/deployments/local.yaml of the tree this "
      "teleopctl was built in, else of its installation)");
  app.add_option(
      "--stations", stations_text,
      "comma-separated stations that must confirm a command sent to all (default: the deployment's master, "
      "mapper and mapper.slave_name)");
  teleop::process::addTransportOptions(app, overrides);

  auto add_command = [&](const char* name, const char* help) {
    CLI::App* sub = app.add_subcommand(name, help);
    sub->add_option("--target", target, "station name (default: all stations; an e-stop always stops all)")
        ->check([](const std::string& station) { return teleop::station::stationNameProblem(station); });
    sub->add_option("--timeout", timeout_s, "seconds to wait for every station's confirmation")
        ->capture_default_str()
        ->check(CLI::Range(0.05, 600.0));
    sub->add_option(
           "--wait-readers", wait_readers,
           "command readers that must be matched before the first write (0: write at once; the command "
           "waits in the writer's history for stations that match later)")
        ->capture_default_str()
        ->check(CLI::Range(0, 64));
    sub->add_flag("--json", as_json, "print the outcome as one JSON line");
    sub->add_option(
           "--rejoin-after-s", rejoin_after_s,
           "while a station that must confirm has sent no Status this long after the last participant "
           "joined, one more participant (up to three) writes the command too: a stalled DDS Security "
           "handshake of one pair does not hold the command up to the timeout (0: never) [s]")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 600.0));
    return sub;
  };
  CLI::App* engage =
      add_command("engage", "close the clutch: the slave follows the master from where both are");
  CLI::App* disengage = add_command("disengage", "open the clutch: the slave holds, the master moves freely");
  CLI::App* estop = add_command("estop",
                                "emergency stop: every station holds and refuses to engage until reset (an "
                                "e-stop is never addressed to one station; it survives station restarts; "
                                "rewritten every 100 ms until every station reports estopped)");
  CLI::App* reset = add_command("reset",
                                "clear an emergency stop (only one written after it counts: check the "
                                "console's clock if a station refuses)");
  CLI::App* scale = add_command("scale", "set scale C of eq 4.3 (translation, rotation)");
  // The declared range of C (mapper.scale_translation / scale_rotation, the range SET_SCALE is
  // checked against).
  scale->add_option("translation", translation_scale, "translation scale C")
      ->required()
      ->check(teleop::process::declaredRange("deployment", "mapper", "scale_translation"));
  scale->add_option("rotation", rotation_scale, "rotation scale; absent: mapper.scale_rotation's declared default")
      ->capture_default_str()
      ->check(teleop::process::declaredRange("deployment", "mapper", "scale_rotation"));
  CLI::App* status = app.add_subcommand("status", "show each station's last status");
  status->add_option("--wait", wait_s, "seconds to collect status reports")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 3600.0));
  status->add_option("--watch", watch_s, "keep printing for this many seconds")
      ->check(CLI::Range(0.0, 86400.0));
  status->add_flag("--json", as_json, "print JSON instead of a table");
  CLI::App* watch = app.add_subcommand(
      "watch",
      "a console that stays up: one participant (no security handshake per command), the status table every "
      "--period, and commands read from standard input, one per line: engage [STATION], disengage [STATION], "
      "estop, "
      "reset [STATION], scale C [CR], status, quit. Each command is confirmed (or named as not) before the "
      "next; an "
      "estop jumps the queue. Exits at end of input: 0 if every command was confirmed, else 1");
  watch->add_option("--period", period_s, "seconds between status tables (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  watch->add_option("--timeout", timeout_s, "seconds to wait for each command's confirmation")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 600.0));
  watch->add_flag("--json", as_json, "print each command's outcome (and status) as a JSON line, no tables");
  watch
      ->add_option(
          "--silence-s", silence_s,
          "a station whose Status has not arrived for this long is said to be silent, once, and once "
          "when heard again (stderr; a JSON line with --json) [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  watch
      ->add_option(
          "--rejoin-after-s", watch_rejoin_after_s,
          "a station silent this long: one more participant joins beside the first (up to three; the "
          "wait doubles each time, up to 4x); commands go out through each, a confirmation through any "
          "counts (0: never) [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));

  if (const std::optional<int> exit_code = teleop::process::parseCommandLine(app, argc, argv))
    return *exit_code;

  try {
    if (deployment_file.empty()) deployment_file = teleop::console::defaultDeploymentFile();
    const auto deployment = teleop::config::loadDeployment(deployment_file);
    std::vector<std::string> stations =
        stations_text.empty() ? teleop::console::deploymentStations(deployment) : splitList(stations_text);
    for (const std::string& station : stations) {
      if (const std::string problem = teleop::station::stationNameProblem(station); !problem.empty()) {
        std::cerr << "teleopctl: --stations: " << problem << "\n";
        return 2;
      }
    }
    // The operator console's identity: may send operator commands and read Status, nothing else.
    const teleop::transport::TransportConfig console_config =
        teleop::process::readTransportConfig(deployment, overrides, "console");
    teleop::transport::Participant participant(console_config);
    OperatorConsole console(participant);
    const auto timeout = std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000.0));

    ConsoleGroup consoles(console, console_config);
    if (watch->parsed())
      return ::watch(consoles, stations, period_s, timeout, as_json, silence_s, watch_rejoin_after_s);

    if (status->parsed()) {
      const auto until =
          std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(wait_s, watch_s));
      auto next_print =
          std::chrono::steady_clock::now() + std::chrono::duration<double>(std::min(wait_s, 1.0));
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
    if (wait_readers > 0 && !console.waitForReaders(wait_readers, timeout)) {
      std::cerr << "teleopctl: fewer than " << wait_readers << " station(s) listening on domain "
                << participant.config().domain_id << ", prefix '" << participant.config().topic_prefix
                << "'; command not sent\n";
      return 1;
    }
    const CommandTracker tracker =
        confirmedCommand(consoles, kind, confirmers(kind, target, stations), timeout, target,
                         translation_scale, rotation_scale, rejoin_after_s);
    if (tracker.writes() == 0) {
      std::cerr << "teleopctl: the command could not be written\n";
      return 1;
    }
    return report(tracker, as_json) ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "teleopctl: " << e.what() << "\n";
    return 1;
  }
}
