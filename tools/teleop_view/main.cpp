// teleop-view: the 3D view of both arms in a browser, live from a running system or from a
// recording folder (docs/viewer.md). A read-only DDS observer plus an HTTP + WebSocket server
// on 127.0.0.1; the page (tools/teleop_view/web) draws the arms from the robot files' D-H rows.
// The server serves only this server's own page (Host, Origin, a token beyond 127.0.0.1) and
// bounds what a client can cost (docs/viewer.md, "What is refused").
// Live, it says when an expected stream is silent (page and log) and re-creates its participant
// when one stays silent (docs/viewer.md, "Silence and rejoin").
// Exit codes: 0 stopped by a signal, 1 set-up failed, 2 wrong arguments, 3 (live) stopped without
// ever hearing one of the deployment's stations.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include "access_policy.hpp"
#include "control_message.hpp"
#include "live_observer.hpp"
#include "recording.hpp"
#include "replay_clock.hpp"
#include "scene_description.hpp"
#include "teleop/config/config_error.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/console/deployment_stations.hpp"
#include "teleop/console/silence_watch.hpp"
#include "teleop/process/command_line.hpp"
#include "teleop/process/shutdown_signal.hpp"
#include "teleop/process/transport_config_reader.hpp"
#include "teleop/transport/monotonic_clock.hpp"
#include "teleop/transport/participant.hpp"
#include "web_server.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Options {
  std::string deployment_file = std::string(TELEOP_SOURCE_DIR) + "/config/deployments/local.yaml";
  std::string scenario_file;
  std::string replay_dir;
  std::string bind = "127.0.0.1";
  int port = 8765;
  double rate_hz = 30.0;
  std::string web_dir;
  bool paused = false;
  bool print_robots = false;
  std::vector<std::string> allow_origins;  ///< normalised (AccessPolicy::normaliseOrigin)
  bool require_token = false;
  int max_connections = 32;
  double client_timeout_s = 10.0;
  double silence_s = 2.0;
  double rejoin_after_s = 5.0;
  teleop::process::TransportOverrides overrides;
};

using teleop::console::SilenceWatch;

/// The live viewer's DDS side: a participant with the viewer identity and its observer, made
/// again (a new participant, so new DDS Security handshakes) when a stream stays silent.
struct LiveSide {
  std::unique_ptr<teleop::transport::Participant> participant;
  std::unique_ptr<teleop::view::LiveObserver> observer;
  bool force_feedback = false;  ///< the deployment's force_feedback.enabled: read its force streams too

  void join(const teleop::transport::TransportConfig& config) {
    observer.reset();
    participant.reset();
    participant = std::make_unique<teleop::transport::Participant>(config);
    observer = std::make_unique<teleop::view::LiveObserver>(*participant, force_feedback);
  }
};

/// `names`: the deployment's stations (deploymentStations: master first, slave last).
void noteArrivals(const teleop::view::LiveObserver::Arrivals& arrivals, SilenceWatch& watch,
                  const std::vector<std::string>& names, std::int64_t now_ns) {
  if (arrivals.master) watch.heard(watch.find(names.front(), "joint state"), now_ns);
  if (arrivals.slave) watch.heard(watch.find(names.back(), "joint state"), now_ns);
  for (const std::string& name : arrivals.statuses) watch.heard(watch.find(name, "status"), now_ns);
}

void logSilenceEvents(const std::vector<SilenceWatch::Event>& events) {
  for (const SilenceWatch::Event& e : events)
    std::fprintf(stderr, "teleop-view: %s\n", SilenceWatch::describe(e, "the viewer started").c_str());
}

std::string defaultWebDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return ((error ? fs::path(".") : exe.parent_path()) / ".." / "share" / "teleop-view")
      .lexically_normal()
      .string();
}

/// Replay: play / pause / speed / seek messages from the page (parseControlMessage). Anything
/// else, and every message live, is ignored (false: the server counts it): a page cannot stop
/// the viewer.
bool handleControl(const std::string& text, teleop::view::ReplayClock* clock) {
  using Command = teleop::view::ControlMessage::Command;
  const auto message = teleop::view::parseControlMessage(text);
  if (!clock || !message) return false;
  switch (message->command) {
    case Command::kPlay:
      clock->play();
      break;
    case Command::kPause:
      clock->pause();
      break;
    case Command::kSpeed:
      clock->setSpeed(message->value);
      break;
    case Command::kSeek:
      clock->seek(message->value);
      break;
  }
  return true;
}

/// A folder's own name ("out/demo/" -> "demo"): what the page may know of a path.
std::string baseName(const std::string& path) {
  fs::path normal = fs::absolute(path).lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();  // "out/demo/"
  return normal.filename().string();
}

int run(const Options& options) {
  const bool replay = !options.replay_dir.empty();
  const auto deployment = teleop::config::loadDeployment(options.deployment_file);
  const auto master = teleop::config::loadRobotConfig(deployment.master_robot_file);
  const auto slave = teleop::config::loadRobotConfig(deployment.slave_robot_file);
  std::vector<std::string> problems;

  std::optional<teleop::config::ScenarioConfig> scenario;
  std::string scenario_file = options.scenario_file;
  if (scenario_file.empty() && replay && fs::exists(fs::path(options.replay_dir) / "scenario.yaml")) {
    scenario_file = (fs::path(options.replay_dir) / "scenario.yaml").string();
  }
  if (!scenario_file.empty()) {
    try {
      scenario = teleop::config::loadScenario(scenario_file);
    } catch (const teleop::config::ConfigError& e) {
      if (!options.scenario_file.empty()) throw;  // asked for on the command line: a set-up error
      // what() starts with the file's path: name it relative to the recording, as the CSVs.
      std::string what = e.what();
      if (what.compare(0, scenario_file.size(), scenario_file) == 0)
        what = "scenario.yaml" + what.substr(scenario_file.size());
      problems.push_back(what + " (the recording's scenario copy; no constraint spheres)");
    }
  }
  const std::string scene = teleop::view::describeScene(deployment, master, slave, scenario).dump();
  if (options.print_robots) {
    std::printf("%s\n", scene.c_str());
    return 0;
  }

  std::unique_ptr<teleop::view::Recording> recording;
  std::unique_ptr<teleop::view::ReplayClock> clock;
  std::string replay_json = "null";
  if (replay) {
    recording = std::make_unique<teleop::view::Recording>(options.replay_dir, master.model.jointCount(),
                                                          slave.model.jointCount());
    problems.insert(problems.end(), recording->problems().begin(), recording->problems().end());
    clock = std::make_unique<teleop::view::ReplayClock>(recording->durationS());
    if (options.paused) clock->pause();
    replay_json = json{{"dir", baseName(options.replay_dir)},
                       {"start_ns", recording->startNs()},
                       {"duration", recording->durationS()},
                       {"paths", recording->pathsJson()},
                       {"joints", recording->jointsJson()}}
                      .dump();
  }
  for (const std::string& problem : problems) std::fprintf(stderr, "teleop-view: %s\n", problem.c_str());

  // Live: the viewer identity (docs/security.md): reads what the page draws, writes nothing.
  LiveSide live;
  std::optional<teleop::transport::TransportConfig> live_config;
  const std::vector<SilenceWatch::Stream> expected =
      teleop::console::deploymentStreams(deployment, options.silence_s);
  const std::vector<std::string> station_names = teleop::console::deploymentStations(deployment);
  std::optional<SilenceWatch> watch;
  if (!replay) {
    live_config = teleop::process::readTransportConfig(deployment, options.overrides, "viewer");
    live.force_feedback = deployment.force_feedback.enabled;
    live.join(*live_config);
    const auto rejoin_wait = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(options.rejoin_after_s > 0 ? options.rejoin_after_s : 1e9));
    watch.emplace(expected, teleop::transport::monotonicNs(),
                  SilenceWatch::RejoinPolicy{rejoin_wait, std::max(rejoin_wait, rejoin_wait * 8)});
  }

  const json session = {{"mode", replay ? "replay" : "live"},
                        {"problems", problems},
                        {"rate_hz", options.rate_hz},
                        {"deployment", fs::path(options.deployment_file).filename().string()},
                        {"replay_dir", replay ? baseName(options.replay_dir) : ""}};
  const std::string session_text = session.dump();
  teleop::view::WebServer::Handlers handlers;
  handlers.json_routes["/robots"] = [&scene] { return scene; };
  handlers.json_routes["/session"] = [&session_text] { return session_text; };
  handlers.json_routes["/replay"] = [&replay_json] { return replay_json; };
  handlers.hello = [&session] {
    json hello = session;
    hello["type"] = "hello";
    return hello.dump();
  };
  handlers.on_message = [&](const std::string& text) { return handleControl(text, clock.get()); };
  const std::string web_dir = options.web_dir.empty() ? defaultWebDir() : options.web_dir;
  teleop::view::WebServer::Access access;
  access.allowed_origins = options.allow_origins;
  access.require_token = options.require_token;  // and beyond 127.0.0.1 / ::1 anyway
  teleop::view::WebServer::Limits limits;
  limits.max_connections = options.max_connections;
  limits.client_timeout = std::chrono::milliseconds(static_cast<long>(options.client_timeout_s * 1000.0));
  teleop::view::WebServer server(options.bind, static_cast<unsigned short>(options.port), web_dir, handlers,
                                 access, limits);
  server.start();
  std::printf("teleop-view: %s, page at %s\n", replay ? ("replaying " + options.replay_dir).c_str() : "live",
              server.pageUrl().c_str());
  std::fflush(stdout);

  // The display thread (this one): decimate to the display rate, build one JSON text per frame,
  // hand it to the server, which keeps only the latest for a client that is behind.
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / options.rate_hz));
  const auto started = std::chrono::steady_clock::now();
  auto next = started;
  teleop::view::ViewFrame frame;
  while (!teleop::process::ShutdownSignal::requested()) {
    next += period;
    std::this_thread::sleep_until(next);
    if (std::chrono::steady_clock::now() > next + period)
      next = std::chrono::steady_clock::now();  // late: no burst
    if (replay) {
      const auto reading = clock->now();
      frame = recording->frameAt(reading.t_s);
      frame.playing = reading.playing;
      frame.speed = reading.speed;
    } else {
      const std::int64_t now_ns = teleop::transport::monotonicNs();
      noteArrivals(live.observer->snapshot(frame), *watch, station_names, now_ns);
      logSilenceEvents(watch->update(now_ns));
      frame.silent = teleop::view::silentStations(watch->silent(now_ns), expected);
      if (options.rejoin_after_s > 0 && watch->rejoinDue(now_ns)) {
        std::string silent;
        for (const auto& s : frame.silent) silent += (silent.empty() ? "" : "; ") + s.text;
        std::fprintf(stderr, "teleop-view: rejoining the DDS domain with a new participant (rejoin %d): %s\n",
                     watch->rejoins() + 1, silent.c_str());
        try {
          live.join(*live_config);
        } catch (const std::exception& e) {  // the next rejoin tries again
          std::fprintf(stderr, "teleop-view: rejoin failed: %s\n", e.what());
        }
        watch->rejoined(teleop::transport::monotonicNs());
      }
      frame.rejoins = watch->rejoins();
      frame.t_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    }
    frame.frame_mono_ns = teleop::transport::monotonicNs();
    if (server.clientCount() > 0) server.broadcast(std::make_shared<const std::string>(toJson(frame).dump()));
  }
  server.stop();
  std::printf("teleop-view: stopped (%llu frames dropped for slow clients; refused or failed: %s)\n",
              static_cast<unsigned long long>(server.droppedFrames()), server.incidents().summary().c_str());
  if (watch) {
    // Exit 3: a station the deployment names was never heard from (a script sees it).
    std::string never;
    for (const auto& s :
         teleop::view::silentStations(watch->silent(teleop::transport::monotonicNs()), expected))
      if (!s.ever_heard) never += (never.empty() ? "" : ", ") + s.station;
    std::printf("teleop-view: %d rejoin(s)%s\n", watch->rejoins(),
                never.empty() ? "" : ("; never heard: " + never).c_str());
    if (!never.empty()) return 3;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "teleop-view: 3D view of both arms in the browser, live (a read-only DDS observer) or from a "
      "recording folder (--replay DIR); serves the page on 127.0.0.1, only to pages of its own address "
      "(Host and Origin checked)"};
  Options options;
  teleop::process::addFileOption(app, "--config", options.deployment_file,
                                 "deployment file (robots, index rotation, DDS)");
  teleop::process::addFileOption(
      app, "--scenario", options.scenario_file,
      "scenario file, for its constraint sphere (default with --replay: DIR/scenario.yaml)");
  app.add_option("--replay", options.replay_dir,
                 "play a recording folder of teleop-launch instead of a live system")
      ->check(CLI::ExistingDirectory);
  app.add_option("--port", options.port, "TCP port of the page (0: any free port)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  app.add_option(
         "--bind", options.bind,
         "address to listen on; anything but 127.0.0.1 or ::1 (the rest of 127.0.0.0/8 too) may expose the "
         "page to others, so it then needs a per-run token: the URL printed carries it (?token=...)")
      ->capture_default_str();
  app.add_option(
         "--allow-origin", options.allow_origins,
         "an origin http[s]://HOST[:PORT] whose pages may use the viewer besides its own address (and "
         "localhost:PORT on 127.0.0.1); its HOST[:PORT] is accepted as Host too: e.g. an SSH tunnel "
         "'-L 9000:127.0.0.1:8765' needs http://localhost:9000. Repeatable")
      ->transform([](std::string origin) {
        try {
          return teleop::view::AccessPolicy::normaliseOrigin(origin);
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError(e.what());
        }
      });
  app.add_flag("--require-token", options.require_token,
               "require the per-run token on 127.0.0.1 / ::1 too (a host other users log in to)");
  app.add_option("--max-connections", options.max_connections,
                 "open connections (HTTP and WebSocket) served at once; more are closed at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  app.add_option(
         "--client-timeout-s", options.client_timeout_s,
         "a request must arrive whole, a response or frame be written, a WebSocket ping be answered within "
         "this [s]; else the connection is closed")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  app.add_option("--rate-hz", options.rate_hz, "display rate: frames pushed to the page per second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 120.0));
  app.add_option("--web-dir", options.web_dir,
                 "folder of the page (default: BUILD/share/teleop-view); only the regular files it holds at "
                 "start-up are served");
  app.add_option(
         "--silence-s", options.silence_s,
         "live: a station's stream is reported silent (page, log) after this long without a sample, or "
         "three of its periods if longer [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option(
         "--rejoin-after-s", options.rejoin_after_s,
         "live: re-create the DDS participant after a stream has been silent this long, waiting twice as "
         "long before each further rejoin (up to 8x) until all are heard; 0: never [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  app.add_flag("--paused", options.paused, "replay: start paused at t = 0");
  app.add_flag("--print-robots", options.print_robots, "print what GET /robots serves and exit");
  teleop::process::addTransportOptions(app, options.overrides);
  if (const std::optional<int> exit_code = teleop::process::parseCommandLine(app, argc, argv))
    return *exit_code;
  teleop::process::ShutdownSignal::install();
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleop-view: %s\n", e.what());
    return 1;
  }
}
