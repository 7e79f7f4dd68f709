// teleop_slave_latency_probe: end-to-end latency of every slave station that follows one master.
//
// Subscribes to the slave JointState topic (all slave stations publish on it, each with its own
// station_id) with a deep mailbox and, per station, keeps one latency per applied command: for
// each sample whose source time differs from that station's previous one, publish time - source
// time (the recorder's latency.csv rule, docs/recordings.md). Also counts the gaps in each
// station's sequence numbers. Runs until SIGINT/SIGTERM, then writes a JSON summary to --out.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "latency_stats.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/process/command_line.hpp"
#include "teleop/process/shutdown_signal.hpp"
#include "teleop/process/transport_config_reader.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/subscriber.hpp"
#include "teleop/transport/topics.hpp"

namespace {

struct StationSeries {
  explicit StationSeries(std::size_t expected) : gaps(expected) { latencies_ns.reserve(expected); }
  std::vector<std::int64_t> latencies_ns;
  teleop::bench::SequenceGapCounter gaps;
  std::int64_t last_source_ns = 0;
  std::uint64_t samples = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"teleop_slave_latency_probe: per-slave end-to-end latency from the slave JointState topic"};
  teleop::transport::TransportConfig config;
  config.profiles_file = std::string(TELEOP_SOURCE_DIR) + "/config/dds/profiles.xml";
  std::string out;
  double expected_s = 120.0, rate_hz = 1000.0;
  app.add_option("--domain-id", config.domain_id, "DDS domain of the run")
      ->required()
      ->check(CLI::Range(0, teleop::transport::kMaxDomainId));
  app.add_option("--topic-prefix", config.topic_prefix, "topic prefix of the run")->capture_default_str();
  app.add_option("--profiles", config.profiles_file, "Fast DDS XML profiles file")->capture_default_str();
  app.add_option("--participant-profile", config.participant_profile, "participant profile")
      ->capture_default_str();
  std::string deployment_file;
  app.add_option("--config", deployment_file,
                 "deployment file: take the transport (and DDS Security, as the observer identity) from it; "
                 "--domain-id still applies");
  app.add_option("--out", out, "JSON result file")->required();
  app.add_option("--expected-s", expected_s, "longest run, to size the buffers")->capture_default_str();
  app.add_option("--rate-hz", rate_hz, "slave sample rate, to size the buffers")->capture_default_str();
  if (const std::optional<int> exit_code = teleop::process::parseCommandLine(app, argc, argv))
    return *exit_code;
  teleop::process::ShutdownSignal::install();
  try {
    const auto expected = static_cast<std::size_t>(expected_s * rate_hz) + 1024;
    std::map<std::string, std::unique_ptr<StationSeries>> stations;
    if (!deployment_file.empty()) {
      teleop::process::TransportOverrides overrides;
      overrides.domain_id = static_cast<int>(config.domain_id);
      config = teleop::process::readTransportConfig(teleop::config::loadDeployment(deployment_file),
                                                    overrides, "observer");
    }
    {
      teleop::transport::Participant participant(config);
      teleop::transport::TopicSpec<teleop::msg::JointState> spec =
          teleop::transport::topics::kSlaveJointState;
      spec.mailbox_depth = 8192;  // every sample, as the recorder does
      teleop::transport::Subscriber<teleop::msg::JointState> in(participant, spec);
      teleop::msg::JointState sample;
      auto drain = [&] {
        while (in.take(sample)) {
          const std::string id = sample.station_id().to_string();
          auto& series = stations[id];
          if (!series) series = std::make_unique<StationSeries>(expected);
          ++series->samples;
          series->gaps.add(sample.sequence_number());
          if (sample.source_time_ns() != 0 && sample.source_time_ns() != series->last_source_ns) {
            if (series->latencies_ns.size() < series->latencies_ns.capacity()) {
              series->latencies_ns.push_back(sample.publish_time_ns() - sample.source_time_ns());
            }
            series->last_source_ns = sample.source_time_ns();
          }
        }
      };
      std::printf("probe: listening on %s, domain %u\n", in.topicName().c_str(), config.domain_id);
      std::fflush(stdout);
      while (!teleop::process::ShutdownSignal::requested()) {
        in.waitUntil(std::chrono::steady_clock::now() + std::chrono::milliseconds(20));
        drain();
      }
      drain();
      if (in.overwrittenCount() > 0) {
        std::fprintf(stderr, "probe: %llu samples overwritten in the mailbox (probe too slow)\n",
                     static_cast<unsigned long long>(in.overwrittenCount()));
      }
    }
    nlohmann::json result = nlohmann::json::object();
    for (auto& [id, series] : stations) {
      const std::uint64_t applied = series->latencies_ns.size();
      result[id] = {{"samples", series->samples},
                    {"applied_commands", applied},
                    {"sequence_gaps", series->gaps.missing()},
                    {"e2e", teleop::bench::toJson(teleop::bench::summarize(series->latencies_ns))}};
    }
    std::ofstream(out) << result.dump(2) << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleop_slave_latency_probe: %s\n", e.what());
    return 1;
  }
}
