// teleop-view: the 3D view of both arms in a browser, live from a running system or from a
// recording folder (docs/viewer.md). A read-only DDS observer plus an HTTP + WebSocket server
// on 127.0.0.1; the page (tools/teleop_view/web) draws the arms from the robot files' D-H rows.
// Exit codes: 0 stopped by a signal, 1 set-up failed, 2 wrong arguments.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include "live_observer.hpp"
#include "recording.hpp"
#include "replay_clock.hpp"
#include "scene_description.hpp"
#include "teleop/config/config_error.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/station/command_line.hpp"
#include "teleop/station/shutdown_signal.hpp"
#include "teleop/station/transport_config_reader.hpp"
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
  teleop::station::TransportOverrides overrides;
};

std::string defaultWebDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return ((error ? fs::path(".") : exe.parent_path()) / ".." / "share" / "teleop-view").lexically_normal().string();
}

/// Replay: play / pause / speed / seek messages from the page, as JSON {"cmd": ..., "value": ...}.
/// A malformed message is ignored (and counted): a page cannot stop the viewer.
void handleControl(const std::string& text, teleop::view::ReplayClock* clock, std::uint64_t& ignored) {
  const json message = json::parse(text, nullptr, false);
  if (!clock || message.is_discarded() || !message.is_object() || !message.contains("cmd") ||
      !message["cmd"].is_string()) {
    ++ignored;
    return;
  }
  const std::string cmd = message["cmd"];
  const double value = message.contains("value") && message["value"].is_number() ? message["value"].get<double>() : 0.0;
  if (cmd == "play") clock->play();
  else if (cmd == "pause") clock->pause();
  else if (cmd == "speed") clock->setSpeed(value);
  else if (cmd == "seek") clock->seek(value);
  else ++ignored;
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
      problems.push_back(std::string(e.what()) + " (the recording's scenario copy; no constraint spheres)");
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
    replay_json = json{{"dir", fs::absolute(options.replay_dir).string()},
                       {"start_ns", recording->startNs()},
                       {"duration", recording->durationS()},
                       {"paths", recording->pathsJson()},
                       {"joints", recording->jointsJson()}}
                      .dump();
  }
  for (const std::string& problem : problems) std::fprintf(stderr, "teleop-view: %s\n", problem.c_str());

  // Live: the viewer identity (docs/security.md): reads what the page draws, writes nothing.
  std::unique_ptr<teleop::transport::Participant> participant;
  std::unique_ptr<teleop::view::LiveObserver> observer;
  if (!replay) {
    participant = std::make_unique<teleop::transport::Participant>(
        teleop::station::readTransportConfig(deployment, options.overrides, "viewer"));
    observer = std::make_unique<teleop::view::LiveObserver>(*participant);
  }

  const json session = {{"mode", replay ? "replay" : "live"},
                        {"problems", problems},
                        {"rate_hz", options.rate_hz},
                        {"deployment", fs::absolute(options.deployment_file).string()},
                        {"replay_dir", replay ? fs::absolute(options.replay_dir).string() : ""}};
  const std::string session_text = session.dump();
  std::uint64_t ignored_messages = 0;  // I/O thread only
  teleop::view::WebServer::Handlers handlers;
  handlers.json_routes["/robots"] = [&scene] { return scene; };
  handlers.json_routes["/session"] = [&session_text] { return session_text; };
  handlers.json_routes["/replay"] = [&replay_json] { return replay_json; };
  handlers.hello = [&session] {
    json hello = session;
    hello["type"] = "hello";
    return hello.dump();
  };
  handlers.on_message = [&](const std::string& text) { handleControl(text, clock.get(), ignored_messages); };
  const std::string web_dir = options.web_dir.empty() ? defaultWebDir() : options.web_dir;
  if (!fs::exists(fs::path(web_dir) / "index.html")) {
    throw std::runtime_error("no page in " + web_dir + " (index.html): build the target teleop-view-web, or --web-dir");
  }
  teleop::view::WebServer server(options.bind, static_cast<unsigned short>(options.port), web_dir, handlers);
  server.start();
  std::printf("teleop-view: %s, page at http://%s:%u/\n",
              replay ? ("replaying " + options.replay_dir).c_str() : "live", options.bind.c_str(), server.port());
  std::fflush(stdout);

  // The display thread (this one): decimate to the display rate, build one JSON text per frame,
  // hand it to the server, which keeps only the latest for a client that is behind.
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / options.rate_hz));
  const auto started = std::chrono::steady_clock::now();
  auto next = started;
  teleop::view::ViewFrame frame;
  while (!teleop::station::ShutdownSignal::requested()) {
    next += period;
    std::this_thread::sleep_until(next);
    if (std::chrono::steady_clock::now() > next + period) next = std::chrono::steady_clock::now();  // late: no burst
    if (replay) {
      const auto reading = clock->now();
      frame = recording->frameAt(reading.t_s);
      frame.playing = reading.playing;
      frame.speed = reading.speed;
    } else {
      observer->snapshot(frame);
      frame.t_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    }
    frame.frame_mono_ns = teleop::transport::monotonicNs();
    if (server.clientCount() > 0) server.broadcast(std::make_shared<const std::string>(toJson(frame).dump()));
  }
  server.stop();
  std::printf("teleop-view: stopped (%llu frames dropped for slow clients)\n",
              static_cast<unsigned long long>(server.droppedFrames()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"teleop-view: 3D view of both arms in the browser, live (a read-only DDS observer) or from a "
               "recording folder (--replay DIR); serves the page on 127.0.0.1"};
  Options options;
  app.add_option("--config", options.deployment_file, "deployment file (robots, index rotation, DDS)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  app.add_option("--scenario", options.scenario_file,
                 "scenario file, for its constraint sphere (default with --replay: DIR/scenario.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--replay", options.replay_dir, "play a recording folder of teleop-launch instead of a live system")
      ->check(CLI::ExistingDirectory);
  app.add_option("--port", options.port, "TCP port of the page (0: any free port)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  app.add_option("--bind", options.bind, "address to listen on; anything but 127.0.0.1 exposes the page to the network")
      ->capture_default_str();
  app.add_option("--rate-hz", options.rate_hz, "display rate: frames pushed to the page per second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 120.0));
  app.add_option("--web-dir", options.web_dir, "folder of the page (default: BUILD/share/teleop-view)");
  app.add_flag("--paused", options.paused, "replay: start paused at t = 0");
  app.add_flag("--print-robots", options.print_robots, "print what GET /robots serves and exit");
  teleop::station::addTransportOptions(app, options.overrides);
  if (const std::optional<int> exit_code = teleop::station::parseCommandLine(app, argc, argv)) return *exit_code;
  teleop::station::ShutdownSignal::install();
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleop-view: %s\n", e.what());
    return 1;
  }
}
