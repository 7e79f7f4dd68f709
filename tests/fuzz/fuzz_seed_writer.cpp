// Writes the network harnesses' seed corpus: a few valid samples of each IDL type, serialized
// as a DataWriter serializes them (encapsulation header + CDR). Run by hand after an IDL change:
//   build/fuzz/bin/fuzz_seed_writer tests/fuzz/corpus
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "teleop/msg/CartesianCommandPubSubTypes.h"
#include "teleop/msg/JointStatePubSubTypes.h"
#include "teleop/msg/OperatorCommandPubSubTypes.h"
#include "teleop/msg/StationStatusPubSubTypes.h"

namespace {

template <typename PubSubType, typename Sample>
void write(const std::filesystem::path& dir, const std::string& name, Sample& sample) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &payload)) {
    std::fprintf(stderr, "cannot serialize %s\n", name.c_str());
    std::exit(1);
  }
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(payload.data), payload.length);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::printf("usage: fuzz_seed_writer CORPUS_DIR\n  writes CORPUS_DIR/fuzz_<type>/*.bin seeds\n");
    return argc == 2 ? 0 : 2;
  }
  const std::filesystem::path root(argv[1]);
  using namespace teleop::msg;

  JointState master;
  master.station_id("master");
  master.sequence_number(17);
  master.source_time_ns(1'700'000'000'000'000'000);
  master.publish_time_ns(1'700'000'000'000'100'000);
  master.position({0.0, 0.1, 0.0, 1.57, 0.0, 0.0, 0.0});
  write<JointStatePubSubType>(root / "fuzz_joint_state", "master_wam.bin", master);
  JointState slave = master;
  slave.station_id("slave");
  slave.position({0.0, 0.52, -1.05, 0.52, 0.0, 0.0});
  slave.velocity({0.0, 0.01, -0.01, 0.0, 0.0, 0.0});
  write<JointStatePubSubType>(root / "fuzz_joint_state", "slave_titan.bin", slave);

  CartesianCommand command;
  command.sequence_number(42);
  command.source_time_ns(1'700'000'000'000'000'000);
  command.publish_time_ns(1'700'000'000'000'200'000);
  command.base_T_target().position().x(1.5);
  command.base_T_target().position().y(0.2);
  command.base_T_target().position().z(0.4);
  command.base_T_target().orientation().w(std::sqrt(0.5));
  command.base_T_target().orientation().y(std::sqrt(0.5));
  command.twist({0.01, 0.0, 0.0, 0.0, 0.0, 0.0});
  command.engaged(true);
  write<CartesianCommandPubSubType>(root / "fuzz_cartesian_command", "engaged.bin", command);

  const OperatorCommandKind kinds[] = {OPERATOR_ENGAGE, OPERATOR_DISENGAGE, OPERATOR_ESTOP, OPERATOR_RESET,
                                       OPERATOR_SET_SCALE};
  const char* kind_names[] = {"engage", "disengage", "estop", "reset", "set_scale"};
  for (int i = 0; i < 5; ++i) {
    OperatorCommand operator_command;
    operator_command.sequence_number(static_cast<unsigned long long>(i + 1));
    operator_command.publish_time_ns(1'700'000'000'100'000'000);
    operator_command.kind(kinds[i]);
    operator_command.translation_scale(kinds[i] == OPERATOR_SET_SCALE ? 0.5 : 1.0);
    operator_command.rotation_scale(1.0);
    operator_command.target_station(i == 1 ? "mapper" : "");
    write<OperatorCommandPubSubType>(root / "fuzz_operator_command", std::string(kind_names[i]) + ".bin",
                                     operator_command);
  }

  StationStatus status;
  status.station_name("slave");
  status.sequence_number(3);
  status.publish_time_ns(1'700'000'000'000'000'000);
  status.state(STATION_HOLDING);
  status.solver_status(SOLVER_CONVERGED);
  status.residual(1e-7);
  status.min_singular_value(0.2);
  status.tracking_error_m(0.001);
  status.received_count(100);
  status.message("state holding, refused jumps 0, timeouts 1");
  write<StationStatusPubSubType>(root / "fuzz_station_status", "slave_holding.bin", status);
  return 0;
}
