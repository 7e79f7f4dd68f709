// teleop-launch's run: the stations started as processes, the recorder, the scripted events and
// the run's files (docs/recordings.md).
#include "launcher.hpp"

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "recorder.hpp"
#include "run_event.hpp"
#include "shm_cleanup.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/console/deployment_stations.hpp"
#include "teleop/console/operator_console.hpp"
#include "teleop/console/silence_watch.hpp"
#include "teleop/process/command_line.hpp"
#include "teleop/process/percentile.hpp"
#include "teleop/process/shutdown_signal.hpp"
#include "teleop/process/transport_config_reader.hpp"
#include "teleop/transport/monotonic_clock.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace teleop::launch {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr auto kStopGrace = std::chrono::seconds(5);
// The recording on disk lags what was received by at most this: a launcher killed with SIGKILL
// leaves every sample up to this long before its death (docs/recordings.md).
constexpr auto kFlushPeriod = std::chrono::milliseconds(500);
// A run: command still running this long after the scenario's end is stopped (SIGINT, then
// SIGKILL): a test's command must not hold the run open for ever.
constexpr double kRunCommandGraceS = 30.0;
constexpr const char* kNotReady = "stations not ready";
// The mapper anchors on the first fresh slave joint state after its engage: well under a second
// once the slave's stream reaches it (the slave publishes at its rate, 100 Hz or more).
constexpr auto kAnchorTimeout = std::chrono::seconds(5);
// The run loop's period: the recorder takes what arrived, events (--at) fire, children are
// checked. Each wake-up costs the launcher CPU the stations share; the recorder's mailboxes hold
// 4096 samples a stream (50 at 10 kHz in this time), and events are timed to this.
constexpr auto kRunPollPeriod = std::chrono::milliseconds(5);

/// The operator command a scripted event sends, if it is one.
std::optional<teleop::msg::OperatorCommandKind> operatorCommandOf(teleop::launch::RunEvent::Kind kind) {
  using Kind = teleop::launch::RunEvent::Kind;
  switch (kind) {
    case Kind::kEngage:
      return teleop::msg::OPERATOR_ENGAGE;
    case Kind::kDisengage:
      return teleop::msg::OPERATOR_DISENGAGE;
    case Kind::kEstop:
      return teleop::msg::OPERATOR_ESTOP;
    case Kind::kReset:
      return teleop::msg::OPERATOR_RESET;
    case Kind::kScale:
      return teleop::msg::OPERATOR_SET_SCALE;
    default:
      return std::nullopt;
  }
}

std::string selfDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? "." : exe.parent_path().string();
}

std::vector<std::string> transportArgs(const teleop::process::TransportOverrides& o) {
  std::vector<std::string> args;
  if (o.domain_id) args.insert(args.end(), {"--domain-id", std::to_string(*o.domain_id)});
  if (o.topic_prefix) args.insert(args.end(), {"--topic-prefix", *o.topic_prefix});
  if (o.participant_profile) args.insert(args.end(), {"--participant-profile", *o.participant_profile});
  if (o.pki_dir) args.insert(args.end(), {"--pki-dir", *o.pki_dir});
  return args;
}

}  // namespace

class LaunchRun {
 public:
  explicit LaunchRun(const LaunchOptions& options)
      : options_(options),
        deployment_(teleop::config::loadDeployment(options.deployment_file)),
        scenario_(teleop::config::loadScenario(options.scenario_file)),
        master_robot_(teleop::config::loadRobotConfig(deployment_.master_robot_file)),
        slave_robot_(teleop::config::loadRobotConfig(deployment_.slave_robot_file)),
        // Two identities (docs/security.md): the recorder reads as the observer, which may write
        // nothing; the run's operator commands go out as the console.
        transport_config_(teleop::process::readTransportConfig(deployment_, options.overrides, "observer")),
        console_config_(teleop::process::readTransportConfig(deployment_, options.overrides, "console")) {
    for (const std::string& text : options.event_texts) {
      std::string error;
      auto event = teleop::launch::parseRunEvent(text, error);
      if (!event) throw CLI::ValidationError("--at", error);
      events_.push_back(*event);
    }
    std::sort(events_.begin(), events_.end(),
              [](const RunEvent& a, const RunEvent& b) { return a.at_s < b.at_s; });
    const std::string bin = options.bin_dir.empty() ? selfDir() : options.bin_dir;
    // Stations keep their e-stop latch in the run's own folder: it survives a station restart
    // within the run (--at T=kill:slave, start:slave), and a new run starts with none. A folder
    // of the user's (--state-dir) is never emptied: a latch found there counts.
    const std::string state_dir = options.state_dir.empty()
                                      ? (fs::absolute(options.out_dir) / "state").string()
                                      : fs::absolute(options.state_dir).string();
    const std::vector<std::string> common = {"--config", fs::absolute(options.deployment_file).string(),
                                             "--state-dir", state_dir};
    const std::vector<std::string> transport = transportArgs(options.overrides);
    std::map<std::string, std::vector<std::string>> wraps;
    for (const std::string& text : options.wrap_texts) {
      const size_t equals = text.find('=');
      const std::string station = text.substr(0, equals);
      if (equals == std::string::npos || (station != "master" && station != "mapper" && station != "slave")) {
        throw CLI::ValidationError(
            "--wrap", "'" + text + "': expected STATION=COMMAND with STATION master, mapper or slave");
      }
      std::istringstream words(text.substr(equals + 1));
      for (std::string word; words >> word;) wraps[station].push_back(word);
      if (wraps[station].empty()) throw CLI::ValidationError("--wrap", "'" + text + "': empty command");
    }
    for (const std::string& text : options.env_texts) {
      const size_t equals = text.find('=');
      const std::string station = text.substr(0, equals);
      const std::string assignment = equals == std::string::npos ? "" : text.substr(equals + 1);
      const size_t name_end = assignment.find('=');
      if (equals == std::string::npos || (station != "master" && station != "mapper" && station != "slave") ||
          name_end == std::string::npos || name_end == 0) {
        throw CLI::ValidationError(
            "--station-env",
            "'" + text + "': expected STATION=NAME=VALUE with STATION master, mapper or slave");
      }
      env_[station].push_back(assignment);
    }
    auto command = [&](const std::string& exe, std::vector<std::string> extra) {
      const std::string station = exe.substr(std::string("teleop-").size());
      std::vector<std::string> argv = wraps[station];
      argv.push_back((fs::path(bin) / exe).string());
      argv.insert(argv.end(), common.begin(), common.end());
      argv.insert(argv.end(), transport.begin(), transport.end());
      argv.insert(argv.end(), extra.begin(), extra.end());
      return argv;
    };
    const std::string scenario = fs::absolute(options.scenario_file).string();
    argv_["slave"] = command("teleop-slave", {"--scenario", scenario});
    argv_["mapper"] = command("teleop-mapper", {});
    argv_["master"] =
        command("teleop-master", {"--scenario", scenario, "--exit-at-end", "--log-dir", options.out_dir});
    for (const auto& [name, argv] : argv_) {
      const std::string& exe = argv[wraps[name].size()];
      if (!fs::exists(exe)) throw std::runtime_error("station executable not found: " + exe);
      if (!wraps[name].empty() && !fs::path(argv.front()).is_absolute()) {
        throw CLI::ValidationError(
            "--wrap", "the command for " + name + " must start with an absolute path (e.g. /usr/sbin/ip)");
      }
    }
  }

  std::uint32_t domainId() const { return transport_config_.domain_id; }
  /// Every station process started during the run, restarts included.
  const std::vector<int>& stationPids() const { return pids_; }

  int run() {
    for (int attempt = 1;; ++attempt) {
      start_attempts_ = attempt;
      if (const std::optional<int> code = runAttempt(attempt)) return *code;
    }
  }

 private:
  /// One start of the run; std::nullopt when the stations were not ready and another start is
  /// allowed: everything of this start is stopped, and the next one begins from an empty folder.
  std::optional<int> runAttempt(int attempt) {
    fs::create_directories(options_.out_dir);
    if (options_.state_dir.empty()) fs::remove_all(fs::path(options_.out_dir) / "state");
    for (const char* name : {"master.log", "mapper.log", "slave.log"})
      fs::remove(fs::path(options_.out_dir) / name);
    for (const auto& entry : fs::directory_iterator(options_.out_dir)) {  // an earlier run's run: logs
      const std::string file = entry.path().filename().string();
      if (file.rfind("run_", 0) == 0 && entry.path().extension() == ".log") fs::remove(entry.path());
    }
    fs::copy_file(options_.scenario_file, fs::path(options_.out_dir) / "scenario.yaml",
                  fs::copy_options::overwrite_existing);
    fs::copy_file(options_.deployment_file, fs::path(options_.out_dir) / "deployment.yaml",
                  fs::copy_options::overwrite_existing);
    teleop::transport::Participant participant(transport_config_);
    teleop::transport::Participant console_participant(console_config_);
    teleop::launch::Recorder recorder(participant, master_robot_, slave_robot_, options_.out_dir);
    teleop::console::OperatorConsole console(console_participant);
    std::printf("[launch] scenario '%s' (%s), %.1f s, domain %u, prefix '%s', recording to %s\n",
                scenario_.name.c_str(), scenario_.seed_reference.c_str(), scenario_.totalDuration(),
                transport_config_.domain_id, transport_config_.topic_prefix.c_str(),
                options_.out_dir.c_str());

    for (const char* name : {"slave", "mapper", "master"}) start(name);
    // Written now and at the end: a launcher killed mid-run leaves a run.json saying "running".
    writeRunJson(recorder, "running");
    std::string failure = waitForStations(console, recorder);
    if (failure.empty() && options_.engage) {
      // The clutch closes before the scripted master moves: the slave and the mapper first, the
      // master once the mapper has anchored (it needs a fresh slave pose, which under DDS
      // Security can take a moment after discovery); without the wait the start of the master's
      // motion would be lost. A mapper that does not anchor may not hear the slave (a stalled
      // pair): another start, if there is one; otherwise the run goes on and its record shows it.
      console.send(teleop::msg::OPERATOR_ENGAGE, "slave");
      console.send(teleop::msg::OPERATOR_ENGAGE, "mapper");
      if (!mapperAnchors(console, recorder)) {
        const std::string what = kNotReady + std::string(": the mapper did not anchor on the slave within ") +
                                 std::to_string(std::chrono::duration<double>(kAnchorTimeout).count()) +
                                 " s of the engage";
        if (attempt < options_.start_attempts) {
          failure = what;
        } else {
          std::fprintf(stderr, "[launch] warning: %s; running the scenario all the same\n", what.c_str());
        }
      }
      if (failure.empty()) console.send(teleop::msg::OPERATOR_ENGAGE, "master");
    }
    if (failure.rfind(kNotReady, 0) == 0 && attempt < options_.start_attempts &&
        !teleop::process::ShutdownSignal::requested()) {
      std::fprintf(stderr, "[launch] %s; start %d of %d: stopping everything and starting again\n",
                   failure.c_str(), attempt, options_.start_attempts);
      stopAll();
      for (const auto& [name, child] : children_) recordExit(*child);
      children_.clear();
      events_done_ = nlohmann::json::array();
      tracked_.clear();
      return std::nullopt;
    }
    int exit_code = 0;
    if (!failure.empty()) {
      std::fprintf(stderr, "[launch] %s\n", failure.c_str());
      exit_code = 1;
    } else {
      exit_code = runScenario(console, recorder);
      reportConfirmations(console, true);
    }
    stopRunCommands();
    stopAll();
    const auto drain_until = Clock::now() + std::chrono::milliseconds(200);
    while (Clock::now() < drain_until) {
      recorder.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    recorder.flush();
    for (const auto& [name, child] : children_) {
      if (child->exitCode() != 0 && exit_code == 0 && !intentionally_stopped_.count(name)) {
        std::fprintf(stderr, "[launch] %s exited with code %d\n%s", name.c_str(), child->exitCode(),
                     child->logTail(5).c_str());
        exit_code = 1;
      }
    }
    for (const auto& child : run_children_) {
      if (child->exitCode() != 0) {
        std::fprintf(stderr, "[launch] note: %s exited with code %d (its log: %s)\n", child->name().c_str(),
                     child->exitCode(), child->logPath().c_str());
      }
    }
    writeRunJson(recorder, exit_code == 0 ? "ok" : "failed");
    std::printf("[launch] %s: %llu master samples, %llu slave samples, %llu commands recorded in %s\n",
                exit_code == 0 ? "done" : "FAILED", static_cast<unsigned long long>(recorder.masterSamples()),
                static_cast<unsigned long long>(recorder.slaveSamples()),
                static_cast<unsigned long long>(recorder.commandSamples()), options_.out_dir.c_str());
    return exit_code;
  }

  void start(const std::string& name) {
    if (const auto old = children_.find(name); old != children_.end()) recordExit(*old->second);
    children_[name] = std::make_unique<ChildProcess>(
        name, argv_.at(name), (fs::path(options_.out_dir) / (name + ".log")).string(), env_[name]);
    recordStart(*children_[name]);
    intentionally_stopped_.erase(name);
    paused_.erase(name);
  }

  /// run.json's "processes": every station and run: command started, in start order.
  void recordStart(const ChildProcess& child) {
    pids_.push_back(static_cast<int>(child.pid()));
    processes_.push_back(
        {{"name", child.name()}, {"pid", child.pid()}, {"start", start_attempts_}, {"exit_code", -1}});
  }
  void recordExit(const ChildProcess& child) {
    for (auto& process : processes_) {
      if (process["pid"] == child.pid()) process["exit_code"] = child.exitCode();
    }
  }

  /// run.json's "shm_files": the Fast DDS shared-memory files each station (and the launcher)
  /// was seen to hold, sampled while they run and before any stop or kill, so a killed
  /// station's leftovers are known to be this run's (tests, deploy/netns read them); "domain":
  /// those named after the run's domain or its processes' pids (shm_cleanup.hpp).
  void sampleShmFiles() {
    std::vector<int> pids = pids_;
    pids.push_back(static_cast<int>(::getpid()));
    shm_files_["domain"].merge(teleop::launch::shmFilesOfRun(transport_config_.domain_id, pids));
    shm_files_["launcher"].merge(teleop::launch::shmFilesOfProcess(static_cast<int>(::getpid())));
    for (auto& [name, child] : children_) {
      if (child->running())
        shm_files_[name].merge(teleop::launch::shmFilesOfProcess(static_cast<int>(child->pid())));
    }
  }

  std::string waitForStations(teleop::console::OperatorConsole& console, teleop::launch::Recorder& recorder) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(options_.startup_timeout_s);
    std::set<std::string> seen;
    bool mapper_hears_master = false;
    bool mapper_hears_slave = false;
    bool slave_hears_mapper = false;
    while (Clock::now() < deadline) {
      if (teleop::process::ShutdownSignal::requested()) return "interrupted during start-up";
      for (auto& [name, child] : children_) {
        if (!child->running()) {
          return name + " failed to start (exit code " + std::to_string(child->exitCode()) + "); its log " +
                 child->logPath() + " ends with:\n" + child->logTail(8);
        }
      }
      console.pollStatus(
          [&](const teleop::msg::StationStatus& s) { seen.insert(s.station_name().to_string()); });
      recorder.poll();
      // The recorder is a participant of its own (observer identity): under DDS Security it
      // authenticates with each station separately, so wait until it hears both arms too.
      flushIfDue(recorder);
      // Every pair of participants that must talk before the engage, each seen working: the
      // console reaches the three stations, the recorder hears both arms and the mapper (whose
      // commands it records), the mapper hears the master and the slave, and the slave the mapper
      // (their Status counts the samples). An engage from a run event (--no-engage) has no anchor
      // check after it: a stalled slave -> mapper pair must be caught here.
      const auto& statuses = console.lastStatus();
      const auto mapper = statuses.find("mapper");
      const auto slave = statuses.find("slave");
      mapper_hears_master = mapper != statuses.end() && mapper->second.received_count() > 0;
      mapper_hears_slave = mapper != statuses.end() && mapper->second.feedback_count() > 0;
      slave_hears_mapper = slave != statuses.end() && slave->second.received_count() > 0;
      if (seen.count("master") && seen.count("mapper") && seen.count("slave") &&
          console.waitForReaders(3, std::chrono::milliseconds(0)) && recorder.masterSamples() > 0 &&
          recorder.slaveSamples() > 0 && recorder.heardStation("mapper") && mapper_hears_master &&
          mapper_hears_slave && slave_hears_mapper) {
        return "";
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::string missing;
    for (const char* name : {"master", "mapper", "slave"}) {
      if (!seen.count(name)) missing += std::string(missing.empty() ? "" : ", ") + name;
    }
    if (!missing.empty()) {
      return kNotReady + std::string(" after ") + std::to_string(options_.startup_timeout_s) +
             " s (no status from: " + missing + ")";
    }
    // Which pair did not come up: the one of a stalled DDS Security handshake, for the log.
    return kNotReady + std::string(" after ") + std::to_string(options_.startup_timeout_s) +
           " s (every status heard; operator command readers matched: " +
           std::to_string(console.matchedReaders()) +
           " of 3; recorder: " + std::to_string(recorder.masterSamples()) + " master and " +
           std::to_string(recorder.slaveSamples()) + " slave samples, mapper Status " +
           (recorder.heardStation("mapper") ? "heard" : "not heard") + "; mapper " +
           (mapper_hears_master ? "hears" : "does not hear") + " the master and " +
           (mapper_hears_slave ? "hears" : "does not hear") + " the slave; slave " +
           (slave_hears_mapper ? "hears" : "does not hear") + " the mapper)";
  }

  void apply(const RunEvent& event, teleop::console::OperatorConsole& console) {
    std::printf("[launch] t=%.2f s: %s\n", event.at_s, event.text.c_str());
    events_done_.push_back({{"at_s", event.at_s},
                            {"event", event.text},
                            {"wall_ns", teleop::transport::wallClockNs()},
                            {"mono_ns", teleop::transport::monotonicNs()}});
    using Kind = RunEvent::Kind;
    // Operator commands go out through the run's one console participant (no security handshake
    // per command) and are followed until every station confirms them (reportConfirmations).
    if (const std::optional<teleop::msg::OperatorCommandKind> kind = operatorCommandOf(event.kind)) {
      const bool scale = *kind == teleop::msg::OPERATOR_SET_SCALE;
      tracked_.push_back(
          {events_done_.size() - 1,
           console.issue(*kind, teleop::console::deploymentStations(deployment_), "",
                         scale ? event.translation_scale : 1.0, scale ? event.rotation_scale : 1.0),
           false});
      return;
    }
    switch (event.kind) {
      case Kind::kEngage:
      case Kind::kDisengage:
      case Kind::kEstop:
      case Kind::kReset:
      case Kind::kScale:
        break;  // operator commands, above
      case Kind::kStop:
        sampleShmFiles();
        intentionally_stopped_.insert(event.station);
        children_.at(event.station)->signal(SIGTERM);
        if (paused_.erase(event.station) > 0)
          children_.at(event.station)->signal(SIGCONT);  // to take the SIGTERM
        break;
      case Kind::kKill:
        sampleShmFiles();
        intentionally_stopped_.insert(event.station);
        children_.at(event.station)->signal(SIGKILL);
        break;
      case Kind::kPause:
        paused_.insert(event.station);
        children_.at(event.station)->signal(SIGSTOP);
        break;
      case Kind::kResume:
        paused_.erase(event.station);
        children_.at(event.station)->signal(SIGCONT);
        break;
      case Kind::kStart:
        if (children_.at(event.station)->running()) {
          std::printf("[launch] %s is still running; not started again\n", event.station.c_str());
        } else {
          start(event.station);
        }
        break;
      case Kind::kRun: {
        const std::string name = "run_" + std::to_string(run_children_.size() + 1);
        // bash runs a simple command by exec (dash forks): the command itself is the launcher's child
        // and dies with it.
        const std::vector<std::string> argv = {"/bin/bash", "-c", event.command};
        const std::vector<std::string> env = {
            "TELEOP_LAUNCH_DOMAIN_ID=" + std::to_string(transport_config_.domain_id),
            "TELEOP_LAUNCH_CONFIG=" + fs::absolute(options_.deployment_file).string(),
            "TELEOP_LAUNCH_OUT=" + fs::absolute(options_.out_dir).string()};
        run_children_.push_back(std::make_unique<ChildProcess>(
            name, argv, (fs::path(options_.out_dir) / (name + ".log")).string(), env));
        recordStart(*run_children_.back());
        events_done_.back()["log"] = name + ".log";
        break;
      }
    }
  }

  /// Prints each scripted operator command's confirmation once it is complete (or, `final`, as
  /// far as it got) and records it in its run.json event: per station "confirmed" / "refused" /
  /// "not_confirmed" and the time from the first write [ms].
  void reportConfirmations(const teleop::console::OperatorConsole& console, bool final) {
    for (Tracked& tracked : tracked_) {
      const teleop::console::CommandTracker& tracker = console.tracker(tracked.id);
      if (tracked.reported || (!tracker.done() && !final)) continue;
      tracked.reported = true;
      std::printf("[launch] %s: %s\n", events_done_[tracked.event]["event"].get<std::string>().c_str(),
                  tracker.summary(Clock::now()).c_str());
      nlohmann::json stations = nlohmann::json::object();
      for (const auto& station : tracker.stations()) {
        using State = teleop::console::CommandTracker::StationState;
        nlohmann::json entry = {{"state", station.state == State::kConfirmed ? "confirmed"
                                          : station.state == State::kRefused ? "refused"
                                                                             : "not_confirmed"}};
        if (station.state != State::kWaiting) {
          entry["ms"] = std::chrono::duration<double, std::milli>(station.elapsed).count();
        }
        if (!station.note.empty()) entry["note"] = station.note;
        stations[station.name] = entry;
      }
      events_done_[tracked.event]["confirmation"] = {
          {"confirmed", tracker.allConfirmed()}, {"writes", tracker.writes()}, {"stations", stations}};
    }
  }

  bool runCommandsDone() {
    bool done = true;
    for (const auto& child : run_children_) done = !child->running() && done;
    return done;
  }

  void stopRunCommands() {
    for (const auto& child : run_children_) {
      if (child->running()) child->stop(std::chrono::seconds(2));
    }
  }

  /// Waits up to kAnchorTimeout for the mapper to report engaged (anchored on the slave's pose).
  bool mapperAnchors(teleop::console::OperatorConsole& console, teleop::launch::Recorder& recorder) {
    const auto deadline = Clock::now() + kAnchorTimeout;
    while (Clock::now() < deadline && !teleop::process::ShutdownSignal::requested()) {
      console.pollStatus();
      recorder.poll();
      flushIfDue(recorder);
      const auto& statuses = console.lastStatus();
      const auto mapper = statuses.find("mapper");
      if (mapper != statuses.end() && mapper->second.state() == teleop::msg::STATION_ENGAGED) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }

  void flushIfDue(teleop::launch::Recorder& recorder) {
    if (Clock::now() < next_flush_) return;
    recorder.flush();
    sampleShmFiles();
    next_flush_ = Clock::now() + kFlushPeriod;
  }

  int runScenario(teleop::console::OperatorConsole& console, teleop::launch::Recorder& recorder) {
    engage_ns_ = teleop::transport::wallClockNs();
    writeRunJson(recorder, "running");
    const auto start = Clock::now();
    // A restarted master plays its scenario again from its start: allow for the last event.
    const double last_event_s = events_.empty() ? 0.0 : events_.back().at_s;
    const double limit_s = scenario_.totalDuration() + last_event_s + 5.0;
    // A master on a device's driver (driver: plugin, e.g. teleop_master_udp) plays no script that
    // ends: the run lasts the scenario's duration and its events, then everything stops.
    const bool live_master = deployment_.master.driver == "plugin";
    std::optional<double> scenario_end_s;
    size_t next_event = 0;
    auto next_progress = start + std::chrono::seconds(1);
    // The recorder's view of the stations: a stream silent for 2 s (or three of its periods) is
    // said once, and once when heard again (a station stopped by an event too). A stream of a
    // running station silent for 5 s (then 10, 20, 40) makes the recorder listen through one
    // more participant (up to three; rows stay one per sample): `rejoin` counts a station
    // stopped by an event as heard, so only a station that runs and is not heard counts.
    const std::vector<std::string> names = teleop::console::deploymentStations(deployment_);
    const std::vector<teleop::console::SilenceWatch::Stream> streams =
        teleop::console::deploymentStreams(deployment_, 2.0);
    teleop::console::SilenceWatch silence(streams, teleop::transport::monotonicNs());
    teleop::console::SilenceWatch rejoin(streams, teleop::transport::monotonicNs());
    // Every station was heard before the engage (the start waits for them): counted from now.
    for (std::size_t i = 0; i < streams.size(); ++i)
      silence.heard(static_cast<int>(i), teleop::transport::monotonicNs());
    for (std::size_t i = 0; i < streams.size(); ++i)
      rejoin.heard(static_cast<int>(i), teleop::transport::monotonicNs());
    std::vector<std::uint64_t> rows_seen(streams.size(), 0);
    // The rows the recorder wrote for stream i so far (its joint states, or its station's Status).
    const auto rows_of = [&](std::size_t i) -> std::uint64_t {
      const teleop::console::SilenceWatch::Stream& s = streams[i];
      if (s.what == "status") return recorder.statusSamples(s.station);
      return s.station == names.front() ? recorder.masterSamples() : recorder.slaveSamples();
    };
    while (true) {
      if (teleop::process::ShutdownSignal::requested()) {
        std::fprintf(stderr, "[launch] interrupted\n");
        return 130;
      }
      const double t = std::chrono::duration<double>(Clock::now() - start).count();
      if (next_event < events_.size() && events_[next_event].at_s <= t) {
        while (next_event < events_.size() && events_[next_event].at_s <= t)
          apply(events_[next_event++], console);
        writeRunJson(recorder, "running");  // the events so far, should the launcher be killed
      }
      recorder.poll();
      flushIfDue(recorder);
      console.pollStatus();
      reportConfirmations(console, false);
      const std::int64_t now_mono_ns = teleop::transport::monotonicNs();
      for (std::size_t i = 0; i < streams.size(); ++i) {
        const std::uint64_t rows = rows_of(i);
        const bool stopped = intentionally_stopped_.count(streams[i].station) > 0;
        if (rows != rows_seen[i]) silence.heard(static_cast<int>(i), now_mono_ns);
        if (rows != rows_seen[i] || stopped) rejoin.heard(static_cast<int>(i), now_mono_ns);
        rows_seen[i] = rows;
      }
      for (const teleop::console::SilenceWatch::Event& e : silence.update(now_mono_ns)) {
        std::printf("[launch] %s\n", teleop::console::SilenceWatch::describe(e, "the engage").c_str());
        std::fflush(stdout);
      }
      rejoin.update(now_mono_ns);
      if (recorder.canJoin() && rejoin.rejoinDue(now_mono_ns)) {
        rejoin.rejoined(now_mono_ns);
        const std::string error = recorder.join(transport_config_);
        if (error.empty()) {
          std::printf("[launch] the recorder listens through one more participant (%zu of %zu)\n",
                      recorder.participants(), teleop::launch::Recorder::kMaxParticipants);
        } else {
          std::printf("[launch] the recorder could not add a participant: %s\n", error.c_str());
        }
        std::fflush(stdout);
      }
      if (!children_.at("master")->running() && !intentionally_stopped_.count("master")) {
        if (children_.at("master")->exitCode() != 0) return 1;
        if (next_event >= events_.size()) {
          // Scenario complete once the test's commands are done too (bounded: kRunCommandGraceS).
          if (!scenario_end_s) scenario_end_s = t;
          if (runCommandsDone() || t > *scenario_end_s + kRunCommandGraceS) break;
        }
      }
      if (live_master && t >= scenario_.totalDuration() && next_event >= events_.size() &&
          (runCommandsDone() || t > scenario_.totalDuration() + kRunCommandGraceS)) {
        break;
      }
      for (const char* name : {"mapper", "slave"}) {
        if (!children_.at(name)->running() && !intentionally_stopped_.count(name)) {
          std::fprintf(stderr, "[launch] %s exited unexpectedly (code %d); its log ends with:\n%s", name,
                       children_.at(name)->exitCode(), children_.at(name)->logTail(8).c_str());
          return 1;
        }
      }
      if (t > limit_s + (scenario_end_s ? kRunCommandGraceS : 0.0)) {
        std::fprintf(stderr, "[launch] scenario did not finish within %.1f s\n", limit_s);
        return 1;
      }
      if (Clock::now() >= next_progress) {
        next_progress += std::chrono::seconds(1);
        const auto& latencies = recorder.latencies();
        std::printf("[launch] t=%4.1f/%.1f s  master %llu  commands %llu  slave %llu  e2e p50 %.2f ms\n", t,
                    scenario_.totalDuration(), static_cast<unsigned long long>(recorder.masterSamples()),
                    static_cast<unsigned long long>(recorder.commandSamples()),
                    static_cast<unsigned long long>(recorder.slaveSamples()),
                    latencies.empty() ? 0.0 : teleop::process::percentile(latencies, 0.5) * 1e-6);
        std::fflush(stdout);
      }
      std::this_thread::sleep_for(kRunPollPeriod);
    }
    return 0;
  }

  void stopAll() {
    sampleShmFiles();
    // Slave last: it holds still when the mapper goes away.
    for (const char* name : {"master", "mapper", "slave"}) {
      auto it = children_.find(name);
      if (it == children_.end() || !it->second->running()) continue;
      if (paused_.erase(name) > 0) it->second->signal(SIGCONT);  // a stopped process takes no SIGINT
      it->second->stop(kStopGrace);
    }
  }

  /// run.json; `result` is "running" (written at the start), "ok" or "failed". Written to a
  /// temporary file and renamed over the old one, so a kill at any moment leaves a whole file.
  void writeRunJson(const teleop::launch::Recorder& recorder, const std::string& result) {
    const auto& r = deployment_.mapper.mapping.slave_base_R_master_base;
    nlohmann::json codes;
    for (const auto& [name, child] : children_) codes[name] = child->exitCode();
    for (const auto& child : run_children_) codes[child->name()] = child->exitCode();
    for (const auto& [name, child] : children_) recordExit(*child);
    for (const auto& child : run_children_) recordExit(*child);
    run_json_ = {{"scenario", scenario_.name},
                 {"scenario_file", fs::absolute(options_.scenario_file).string()},
                 {"seed_reference", scenario_.seed_reference},
                 {"description", scenario_.description},
                 {"constraint", teleop::ik::toString(scenario_.constraint)},
                 {"time_step_s", scenario_.time_step_s},
                 {"duration_s", scenario_.totalDuration()},
                 {"deployment_file", fs::absolute(options_.deployment_file).string()},
                 {"master_robot", deployment_.master_robot_file},
                 {"slave_robot", deployment_.slave_robot_file},
                 {"scale_translation", deployment_.mapper.mapping.scale_translation},
                 {"scale_rotation", deployment_.mapper.mapping.scale_rotation},
                 {"master_timeout_s", teleop::config::toSeconds(deployment_.mapper.master_timeout)},
                 {"command_timeout_s", teleop::config::toSeconds(deployment_.slave.command_timeout)},
                 {"slave_base_R_master_base",
                  {{r(0, 0), r(0, 1), r(0, 2)}, {r(1, 0), r(1, 1), r(1, 2)}, {r(2, 0), r(2, 1), r(2, 2)}}},
                 // Display only: where the master's base sits in the ROS 2 "world" frame (docs/ros2.md).
                 {"master_base_offset_m", deployment_.ros2_mirror.master_base_offset_m},
                 {"domain_id", transport_config_.domain_id},
                 {"topic_prefix", transport_config_.topic_prefix},
                 {"engage_ns", engage_ns_},
                 {"end_ns", teleop::transport::wallClockNs()},
                 {"events", events_done_},
                 {"station_env", env_},
                 {"exit_codes", codes},
                 {"start_attempts", start_attempts_},
                 {"launcher_pid", ::getpid()},
                 {"processes", processes_},
                 {"shm_files", shm_files_},
                 {"samples",
                  {{"master", recorder.masterSamples()},
                   {"slave", recorder.slaveSamples()},
                   {"commands", recorder.commandSamples()},
                   {"slave_wrench", recorder.wrenchSamples()},
                   {"master_force", recorder.forceSamples()}}},
                 {"recorder",
                  {{"participants", recorder.participants()},
                   {"samples_by_participant", recorder.samplesByParticipant()},
                   {"duplicates", recorder.duplicates()}}},
                 {"result", result}};
    saveRunJson();
  }

 public:
  /// After the run's shared-memory clean-up: run.json's "shm_left", the files of shm_files still
  /// in /dev/shm (held by a process outside the run, or not removable). Only once run.json exists.
  void recordShmLeft() {
    if (run_json_.is_null()) return;
    sampleShmFiles();
    run_json_["shm_files"] = shm_files_;
    std::set<std::string> all;
    for (const auto& [name, files] : shm_files_) all.insert(files.begin(), files.end());
    run_json_["shm_left"] = teleop::launch::existingShmFiles(all);
    saveRunJson();
  }

 private:
  void saveRunJson() const {
    const nlohmann::json& run = run_json_;
    const fs::path path = fs::path(options_.out_dir) / "run.json";
    const fs::path temporary = fs::path(options_.out_dir) / "run.json.tmp";
    {
      std::ofstream out(temporary);
      out << run.dump(2) << "\n";
      if (!out.flush()) throw std::runtime_error("cannot write " + temporary.string());
    }
    fs::rename(temporary, path);
  }

  LaunchOptions options_;
  teleop::config::DeploymentConfig deployment_;
  teleop::config::ScenarioConfig scenario_;
  teleop::config::RobotConfig master_robot_, slave_robot_;
  teleop::transport::TransportConfig transport_config_;
  teleop::transport::TransportConfig console_config_;
  std::vector<RunEvent> events_;
  std::map<std::string, std::vector<std::string>> argv_;
  std::map<std::string, std::vector<std::string>> env_;      ///< extra environment by station (--station-env)
  std::vector<std::unique_ptr<ChildProcess>> run_children_;  ///< run: commands, in event order
  Clock::time_point next_flush_ = Clock::now() + kFlushPeriod;
  std::map<std::string, std::unique_ptr<ChildProcess>> children_;
  std::set<std::string> intentionally_stopped_;
  std::set<std::string> paused_;  ///< by a pause: event and not resumed (resumed before a stop)
  std::vector<int> pids_;
  nlohmann::json processes_ = nlohmann::json::array();
  std::map<std::string, std::set<std::string>> shm_files_;
  nlohmann::json run_json_;
  nlohmann::json events_done_ = nlohmann::json::array();
  /// A scripted operator command: its run.json event, its console id, whether it was reported.
  struct Tracked {
    std::size_t event;
    std::size_t id;
    bool reported;
  };
  std::vector<Tracked> tracked_;
  std::int64_t engage_ns_ = 0;
  int start_attempts_ = 1;
};

Launcher::Launcher(const LaunchOptions& options) : run_(std::make_unique<LaunchRun>(options)) {}
Launcher::~Launcher() = default;
int Launcher::run() { return run_->run(); }
std::uint32_t Launcher::domainId() const { return run_->domainId(); }
const std::vector<int>& Launcher::stationPids() const { return run_->stationPids(); }
void Launcher::recordShmLeft() { run_->recordShmLeft(); }

}  // namespace teleop::launch
