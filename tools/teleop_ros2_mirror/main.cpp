// teleop-ros2-mirror: the system as ROS 2 sees it (docs/ros2.md). Joins the deployment's domain
// as a read-only observer (the ros2_mirror identity: it may read every stream and write none)
// and republishes joint states, EE poses, the commanded target, TF, both arms' URDF and the
// stations' state in ROS 2 naming on an open domain of its own, over UDP, at a reduced rate.
// Exit codes: 0 stopped (signal or --duration-s), 1 set-up failed, 2 wrong arguments.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "ros2_domain.hpp"
#include "ros2_mirror.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/console/deployment_stations.hpp"
#include "teleop/process/command_line.hpp"
#include "teleop/process/shutdown_signal.hpp"
#include "teleop/process/transport_config_reader.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace {

struct Options {
  std::string deployment_file;  ///< empty: console::defaultDeploymentFile()
  std::string name = "ros2_mirror";
  std::optional<int> ros_domain_id;
  std::optional<double> rate_hz;
  std::optional<std::string> ros_namespace;
  double duration_s = 0.0;
  teleop::process::TransportOverrides overrides;
};

int run(const Options& options) {
  const std::string deployment_file =
      options.deployment_file.empty() ? teleop::console::defaultDeploymentFile() : options.deployment_file;
  teleop::config::DeploymentConfig deployment = teleop::config::loadDeployment(deployment_file);
  teleop::config::Ros2MirrorSettings& settings = deployment.ros2_mirror;
  if (!settings.enabled) {
    std::fprintf(
        stderr,
        "teleop-ros2-mirror: %s does not allow the ROS 2 mirror (ros2_mirror.enabled is false or absent; "
        "docs/ros2.md)\n",
        deployment_file.c_str());
    return 1;
  }
  if (options.ros_domain_id) settings.domain_id = *options.ros_domain_id;
  if (options.rate_hz) settings.rate_hz = *options.rate_hz;
  if (options.ros_namespace) {
    const std::optional<std::string> name = teleop::config::rosNamespace(*options.ros_namespace);
    if (!name) {
      std::fprintf(stderr, "teleop-ros2-mirror: --namespace '%s' is not a ROS 2 namespace (expected %s)\n",
                   options.ros_namespace->c_str(), teleop::config::kRosNamespaceExpected);
      return 2;
    }
    settings.ros_namespace = *name;
  }
  const auto master = teleop::config::loadRobotConfig(deployment.master_robot_file);
  const auto slave = teleop::config::loadRobotConfig(deployment.slave_robot_file);
  const teleop::transport::TransportConfig system_config =
      teleop::process::readTransportConfig(deployment, options.overrides, options.name);
  if (static_cast<std::uint32_t>(settings.domain_id) == system_config.domain_id) {
    std::fprintf(
        stderr,
        "teleop-ros2-mirror: the ROS 2 domain %d is the system's own: choose another (--ros-domain-id)\n",
        settings.domain_id);
    return 2;
  }

  // The ROS 2 side first, so its latched topics are there when the system's samples arrive.
  teleop::ros2_mirror::Ros2Domain ros(settings.domain_id);
  teleop::transport::Participant system(system_config);
  teleop::ros2_mirror::Ros2Mirror mirror(system, ros, deployment, master, slave);
  mirror.publishLatched(teleop::transport::wallClockNs());
  std::printf("teleop-ros2-mirror: system domain %d (%s) -> ROS 2 domain %d at %g Hz, topics:",
              system_config.domain_id, system_config.security.enabled ? "secured" : "open",
              settings.domain_id, settings.rate_hz);
  for (const std::string& topic : mirror.topics()) std::printf(" %s", topic.c_str());
  std::printf("\n");
  std::fflush(stdout);

  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / settings.rate_hz));
  const auto started = std::chrono::steady_clock::now();
  const auto until = started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(options.duration_s));
  auto next = started;
  while (!teleop::process::ShutdownSignal::requested() &&
         (options.duration_s <= 0 || std::chrono::steady_clock::now() < until)) {
    next += period;
    std::this_thread::sleep_until(next);
    if (std::chrono::steady_clock::now() > next + period)
      next = std::chrono::steady_clock::now();  // late: no burst
    mirror.tick(teleop::transport::wallClockNs());
  }
  const auto& c = mirror.counts();
  std::printf(
      "teleop-ros2-mirror: stopped; republished %llu master and %llu slave joint states, %llu targets, %llu "
      "diagnostics, %llu wrenches; %llu refused\n",
      static_cast<unsigned long long>(c.master_joint_states),
      static_cast<unsigned long long>(c.slave_joint_states), static_cast<unsigned long long>(c.target),
      static_cast<unsigned long long>(c.diagnostics), static_cast<unsigned long long>(c.wrenches),
      static_cast<unsigned long long>(c.refused));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "teleop-ros2-mirror: republishes the running system for ROS 2 tools (rviz2, ros2 topic echo, rosbag2, "
      "Foxglove) on a DDS domain of its own, open and over UDP; reads the system as an observer and writes "
      "nothing to it (docs/ros2.md)"};
  Options options;
  teleop::process::addFileOption(app, "--config", options.deployment_file,
                                 "deployment file (its ros2_mirror section must enable the mirror)");
  app.add_option(
         "--name", options.name,
         "identity on the system's domain (a secured deployment's certificate; its role must be observer)")
      ->capture_default_str();
  app.add_option("--ros-domain-id", options.ros_domain_id,
                 "the ROS 2 side's DDS domain (ROS_DOMAIN_ID), instead of ros2_mirror.domain_id")
      ->check(teleop::process::declaredRange("deployment", "ros2_mirror", "domain_id"));
  app.add_option("--rate-hz", options.rate_hz, "republish rate, instead of ros2_mirror.rate_hz")
      ->check(teleop::process::declaredRange("deployment", "ros2_mirror", "rate_hz"));
  app.add_option("--namespace", options.ros_namespace,
                 "ROS 2 namespace of the topics (/ for none), instead of ros2_mirror.namespace");
  app.add_option("--duration-s", options.duration_s, "stop after this long; 0: at SIGINT / SIGTERM [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  teleop::process::addTransportOptions(app, options.overrides);
  if (const std::optional<int> exit_code = teleop::process::parseCommandLine(app, argc, argv))
    return *exit_code;
  teleop::process::ShutdownSignal::install();
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleop-ros2-mirror: %s\n", e.what());
    return 1;
  }
}
