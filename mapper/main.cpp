// teleop-mapper: Cartesian space position mapping between the master and slave stations.
#include <CLI/CLI.hpp>

#include "mapper_node.hpp"
#include "teleop/station/station_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"teleop-mapper: master JointState -> FK, twist, scale C, indexing -> slave CartesianCommand"};
  teleop::station::StationOptions options;
  teleop::station::addStationOptions(app, options, "mapper");
  return teleop::station::runStation(app, argc, argv, "mapper", options, [&](const auto& deployment, const auto& transport) {
    teleop::station::useRealtime(deployment.mapper.realtime, "mapper");
    const auto master_robot = teleop::config::loadRobotConfig(deployment.master_robot_file);
    const auto slave_robot = teleop::config::loadRobotConfig(deployment.slave_robot_file);
    teleop::config::MapperConfig mapper_config = deployment.mapper;
    mapper_config.force_feedback = deployment.force_feedback;
    teleop::mapper::MapperNode node(mapper_config, master_robot, slave_robot, transport, options.name,
                                    options.state_dir);
    return node.run();
  });
}
