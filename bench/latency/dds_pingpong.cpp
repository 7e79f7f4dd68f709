// teleop_dds_pingpong: the Fast DDS baseline of the end-to-end latency benchmark.
//
// A chain of processes (on one host, or across network namespaces with --netns): a source publishes a
// master-sized JointState (7 positions, 7 velocities) at a fixed rate, HOPS-1 relays forward it, a sink takes
// it. Every process uses the system's profiles file and stream QoS (teleop_stream_writer/reader: best effort,
// keep last 4), so the only difference from master -> mapper -> slave is the stations' own work. One-way
// latency = sink receive time - source time of the sample (one host, one clock).
//
// Shapes:
//   chain    source -> relays -> sink, one reader per topic.
//   system   the data flow of the system with its 2 hops (raw mode only): as chain, plus the
//            sink writes a feedback sample per sample it takes (the slave's JointState), which
//            the relay reads (the mapper reads the slave's JointState), and an observer process
//            reads every topic (the recorder). The stations' CPU and latency against this shape
//            separate the framework's cost from that of the data flow itself.
//
// Modes:
//   raw      the relays forward and the sink timestamps inside Fast DDS's on_data_available
//            (a DataReaderListener on the reception thread): the bare middleware.
//   station  the relays and the sink take samples through teleop::transport::Subscriber and its
//            mailbox, woken by waitUntil() on their own thread, as the mapper and slave do.
//
// Without --role the program is the orchestrator: it starts sink, relays and source as child
// processes (itself, with --role), waits for the source to finish, stops the others and writes
// one JSON summary to --out. --netns ROLE=NAME starts a role inside a network namespace (`ip
// netns exec`, as root), so that the chain crosses the same links as the stations of the netns
// test bed (bench/latency/netns_baseline.py).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "latency_stats.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/msg/CartesianCommandPubSubTypes.h"
#include "teleop/process/command_line.hpp"
#include "teleop/process/shutdown_signal.hpp"
#include "teleop/process/transport_config_reader.hpp"
#include "teleop/station/rate_loop.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/participant_defaults.hpp"
#include "teleop/transport/publisher.hpp"
#include "teleop/transport/subscriber.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace {

namespace fs = std::filesystem;
namespace dds = eprosima::fastdds::dds;
using teleop::msg::JointState;
using teleop::process::ShutdownSignal;
using teleop::transport::wallClockNs;

constexpr int kMasterJoints = 7;  // the WAM: the master JointState's size
constexpr const char* kWriterProfile = "teleop_stream_writer";
constexpr const char* kReaderProfile = "teleop_stream_reader";

struct Options {
  std::string role;  ///< empty: orchestrator; source | relay | sink
  int index = 0;     ///< relay: reads hop index-1, writes hop index
  int hops = 2;
  double rate_hz = 1000.0;
  double duration_s = 10.0;
  double warmup_s = 1.0;
  std::string mode = "raw";
  std::string shape = "chain";
  std::uint32_t domain_id = 150;
  std::string profiles_file = std::string(TELEOP_SOURCE_DIR) + "/config/dds/profiles.xml";
  std::string participant_profile = teleop::transport::kDefaultParticipantProfile;
  std::string out;
  double match_timeout_s = 20.0;
  std::map<std::string, std::string> netns;  ///< role (source | relay | sink) -> network namespace
  /// A deployment file: every role joins as that deployment's process would (its profiles, its
  /// DDS Security with the identity of the station the role stands for, the system's topic names),
  /// so that the chain pays the same cryptography as the system. Empty: the bare chain.
  std::string deployment_file;
  std::optional<std::string> pki_dir;  ///< with deployment_file: the PKI, overriding the deployment's
  /// Without a deployment: reach beyond this host (the roles run in network namespaces); the
  /// bare chain is otherwise confined to loopback as an open deployment is.
  bool open_network = false;
};

std::string hopSuffix(int hop) { return "bench/hop" + std::to_string(hop); }

teleop::transport::TopicSpec<JointState> hopSpec(const std::string& suffix) {
  // The stations' stream FIFO depth, so that the station-style chain takes samples as they do.
  return {suffix.c_str(), kWriterProfile, kReaderProfile,
          teleop::transport::topics::kMasterJointState.mailbox_depth};
}

/// With a deployment (--config) the chain runs on the system's topics and types, so that its
/// permissions and cryptography apply: master JointState -> the relay's CartesianCommand -> the
/// sink, whose feedback is the slave's JointState.
namespace system_topics = teleop::transport::topics;
const std::string kFeedbackSuffix = "bench/feedback";

/// The station whose identity a role holds with a deployment: the one whose place it takes.
std::string stationOf(const std::string& role) {
  if (role == "source") return "master";
  if (role == "relay") return "mapper";
  if (role == "sink") return "slave";
  return "observer";
}

teleop::transport::TransportConfig transportConfig(const Options& o) {
  if (!o.deployment_file.empty()) {
    teleop::process::TransportOverrides overrides;
    overrides.domain_id = static_cast<int>(o.domain_id);
    overrides.pki_dir = o.pki_dir;
    return teleop::process::readTransportConfig(teleop::config::loadDeployment(o.deployment_file), overrides,
                                                stationOf(o.role));
  }
  teleop::transport::TransportConfig config;
  config.open_network = o.open_network;
  config.domain_id = o.domain_id;
  config.profiles_file = o.profiles_file;
  config.participant_profile = o.participant_profile;
  config.topic_prefix = "teleop_bench";
  return config;
}

/// A DataReader whose listener hands every sample to `on_sample` on the Fast DDS reception
/// thread, with the system's stream reader QoS. Deletes the reader on destruction.
template <typename T>
class RawReader : public dds::DataReaderListener {
 public:
  RawReader(teleop::transport::Participant& participant, const teleop::transport::TopicSpec<T>& spec,
            std::function<void(T&)> on_sample)
      : participant_(participant), on_sample_(std::move(on_sample)) {
    dds::Topic& topic = participant_.topic(spec);
    reader_ = participant_.subscriber().create_datareader(&topic, participant_.readerQos(kReaderProfile),
                                                          this, dds::StatusMask::data_available());
    if (reader_ == nullptr)
      throw std::runtime_error(std::string("cannot create a DataReader on ") + spec.suffix);
  }
  ~RawReader() override { participant_.subscriber().delete_datareader(reader_); }
  RawReader(const RawReader&) = delete;
  RawReader& operator=(const RawReader&) = delete;

  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) on_sample_(sample_);
    }
  }

 private:
  teleop::transport::Participant& participant_;
  std::function<void(T&)> on_sample_;
  dds::DataReader* reader_ = nullptr;
  T sample_;
};

/// Waits until `ready()` or the timeout; false on timeout or shutdown.
bool waitFor(const std::function<bool()>& ready, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!ready()) {
    if (ShutdownSignal::requested() || std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

int runSource(const Options& o) {
  teleop::transport::Participant participant(transportConfig(o));
  const std::string suffix = hopSuffix(0);
  teleop::transport::Publisher<JointState> out(
      participant, o.deployment_file.empty() ? hopSpec(suffix) : system_topics::kMasterJointState);
  // The system shape's observer reads this topic too: wait for it and the first relay.
  const int readers = o.shape == "system" ? 2 : 1;
  if (!waitFor([&] { return out.matchedReaders() >= readers; }, o.match_timeout_s)) {
    std::fprintf(stderr, "source: no reader matched within %.0f s\n", o.match_timeout_s);
    return 1;
  }
  // The first relay matched; give the rest of the chain time to discover each other.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  JointState sample;
  sample.station_id("bench_source");
  sample.position().assign(kMasterJoints, 0.1);
  sample.velocity().assign(kMasterJoints, 0.0);
  const auto total = static_cast<std::uint64_t>(std::llround((o.warmup_s + o.duration_s) * o.rate_hz));
  teleop::station::RateLoop loop(o.rate_hz);
  std::uint64_t sequence = 0, refused = 0;
  while (sequence < total && loop.waitNext()) {
    const std::int64_t now_ns = wallClockNs();
    sample.sequence_number(++sequence);
    sample.source_time_ns(now_ns);
    sample.publish_time_ns(now_ns);
    sample.position()[0] = static_cast<double>(sequence) * 1e-6;
    if (!out.write(sample)) ++refused;
  }
  const nlohmann::json result = {{"sent", sequence}, {"refused", refused}, {"overruns", loop.overruns()}};
  std::ofstream(o.out) << result.dump() << "\n";
  return 0;
}

/// The relay's forwarding in raw mode: takes `in_spec`'s JointState on the reception thread and
/// writes it on `out_spec` (a JointState, or the system's CartesianCommand with its stamps).
template <typename Out>
int relayRaw(const Options& o, teleop::transport::Participant& participant,
             const teleop::transport::TopicSpec<JointState>& in_spec,
             const teleop::transport::TopicSpec<Out>& out_spec,
             const teleop::transport::TopicSpec<JointState>& feedback_spec) {
  teleop::transport::Publisher<Out> out(participant, out_spec);
  Out forwarded;
  RawReader<JointState> in(participant, in_spec, [&](JointState& sample) {
    if constexpr (std::is_same_v<Out, JointState>) {
      forwarded = sample;
    } else {
      forwarded.sequence_number(sample.sequence_number());
      forwarded.source_time_ns(sample.source_time_ns());
    }
    forwarded.publish_time_ns(wallClockNs());
    out.write(forwarded);
  });
  std::optional<RawReader<JointState>>
      feedback;  // system shape: takes the sink's feedback, as the mapper the slave's state
  if (o.shape == "system") feedback.emplace(participant, feedback_spec, [](JointState&) {});
  while (!ShutdownSignal::requested()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return 0;
}

int runRelay(const Options& o) {
  teleop::transport::Participant participant(transportConfig(o));
  if (!o.deployment_file.empty()) {
    return relayRaw(o, participant, system_topics::kMasterJointState, system_topics::kSlaveCartesianCommand,
                    system_topics::kSlaveJointState);
  }
  const std::string in_suffix = hopSuffix(o.index - 1), out_suffix = hopSuffix(o.index);
  if (o.mode == "raw")
    return relayRaw(o, participant, hopSpec(in_suffix), hopSpec(out_suffix), hopSpec(kFeedbackSuffix));
  teleop::transport::Publisher<JointState> out(participant, hopSpec(out_suffix));
  teleop::transport::Subscriber<JointState> in(participant, hopSpec(in_suffix));
  JointState sample;
  while (!ShutdownSignal::requested()) {
    if (!in.waitUntil(std::chrono::steady_clock::now() + std::chrono::milliseconds(50))) continue;
    if (!in.take(sample)) continue;
    sample.publish_time_ns(wallClockNs());
    out.write(sample);
  }
  return 0;
}

/// The sink's latency record: samples after the warm-up, their one-way latency and gaps.
class SinkRecord {
 public:
  explicit SinkRecord(const Options& o)
      : warmup_(static_cast<std::uint64_t>(std::llround(o.warmup_s * o.rate_hz))),
        gaps_(static_cast<std::size_t>((o.warmup_s + o.duration_s) * o.rate_hz) + 64) {
    latencies_ns_.reserve(static_cast<std::size_t>((o.warmup_s + o.duration_s) * o.rate_hz) + 64);
  }
  void add(std::uint64_t sequence, std::int64_t source_time_ns, std::int64_t now_ns) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (sequence <= warmup_) return;
    if (latencies_ns_.size() < latencies_ns_.capacity()) latencies_ns_.push_back(now_ns - source_time_ns);
    gaps_.add(sequence);
    last_sequence_ = std::max(last_sequence_, sequence);
  }
  /// Once no reader calls add() any more (sorts the latencies).
  nlohmann::json result(std::uint64_t overwritten) {
    return {{"received", latencies_ns_.size()},
            {"first_counted_sequence", warmup_ + 1},
            {"last_sequence", last_sequence_},
            {"gaps", gaps_.missing()},
            {"mailbox_overwritten", overwritten},
            {"latency", teleop::bench::toJson(teleop::bench::summarize(latencies_ns_))}};
  }

 private:
  std::uint64_t warmup_;
  std::vector<std::int64_t> latencies_ns_;
  teleop::bench::SequenceGapCounter gaps_;
  std::uint64_t last_sequence_ = 0;
  std::mutex mutex_;
};

/// The sink in raw mode: records every sample of `in_spec` on the reception thread and, in the
/// system shape, answers each with a feedback JointState.
template <typename In>
void sinkRaw(const Options& o, teleop::transport::Participant& participant,
             const teleop::transport::TopicSpec<In>& in_spec,
             const teleop::transport::TopicSpec<JointState>& feedback_spec, SinkRecord& record) {
  std::optional<teleop::transport::Publisher<JointState>> feedback;
  if (o.shape == "system") feedback.emplace(participant, feedback_spec);
  JointState answer;
  RawReader<In> in(participant, in_spec, [&](In& sample) {
    record.add(sample.sequence_number(), sample.source_time_ns(), wallClockNs());
    if (feedback) {
      answer.sequence_number(sample.sequence_number());
      answer.source_time_ns(sample.source_time_ns());
      answer.publish_time_ns(wallClockNs());
      feedback->write(answer);
    }
  });
  while (!ShutdownSignal::requested()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

int runSink(const Options& o) {
  teleop::transport::Participant participant(transportConfig(o));
  SinkRecord record(o);
  std::uint64_t overwritten = 0;
  const std::string suffix = hopSuffix(o.hops - 1);
  if (!o.deployment_file.empty()) {
    sinkRaw(o, participant, system_topics::kSlaveCartesianCommand, system_topics::kSlaveJointState, record);
  } else if (o.mode == "raw") {
    sinkRaw(o, participant, hopSpec(suffix), hopSpec(kFeedbackSuffix), record);
  } else {
    teleop::transport::Subscriber<JointState> in(participant, hopSpec(suffix));
    JointState sample;
    while (!ShutdownSignal::requested()) {
      if (!in.waitUntil(std::chrono::steady_clock::now() + std::chrono::milliseconds(50))) continue;
      if (in.take(sample)) record.add(sample.sequence_number(), sample.source_time_ns(), wallClockNs());
    }
    overwritten = in.overwrittenCount();
  }
  // The readers are gone: nothing adds to the record any more.
  std::ofstream(o.out) << record.result(overwritten).dump() << "\n";
  return 0;
}

/// System shape: reads every topic of the chain (as the recorder does) and counts the samples.
int runObserver(const Options& o) {
  teleop::transport::Participant participant(transportConfig(o));
  std::atomic<std::uint64_t> received{0};
  std::vector<std::unique_ptr<dds::DataReaderListener>> readers;
  auto count_joint = [&](JointState&) { ++received; };
  if (!o.deployment_file.empty()) {
    readers.push_back(
        std::make_unique<RawReader<JointState>>(participant, system_topics::kMasterJointState, count_joint));
    readers.push_back(std::make_unique<RawReader<teleop::msg::CartesianCommand>>(
        participant, system_topics::kSlaveCartesianCommand,
        [&](teleop::msg::CartesianCommand&) { ++received; }));
    readers.push_back(
        std::make_unique<RawReader<JointState>>(participant, system_topics::kSlaveJointState, count_joint));
  } else {
    std::vector<std::string> suffixes;
    for (int hop = 0; hop < o.hops; ++hop) suffixes.push_back(hopSuffix(hop));
    suffixes.push_back(kFeedbackSuffix);
    for (const std::string& suffix : suffixes) {
      readers.push_back(std::make_unique<RawReader<JointState>>(participant, hopSpec(suffix), count_joint));
    }
  }
  while (!ShutdownSignal::requested()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  readers.clear();
  std::ofstream(o.out) << nlohmann::json{{"received", received.load()}}.dump() << "\n";
  return 0;
}

// ---- orchestrator ----

/// Starts `args` (args[0]: this program's path) as a child, inside network namespace `netns`
/// if not empty. `ip netns exec` execs the program in place, so the pid is the role's.
pid_t spawn(std::vector<std::string> args, const std::string& netns) {
  if (!netns.empty()) args.insert(args.begin(), {"ip", "netns", "exec", netns});
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (netns.empty()) {
      execv("/proc/self/exe", argv.data());
    } else {
      execvp("ip", argv.data());
    }
    _exit(127);
  }
  return pid;
}

/// Waits for `pid` up to `timeout_s`, then kills it. Returns its exit status (-1 if killed).
int reap(pid_t pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (done < 0) return -1;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int orchestrate(const Options& o, const std::string& self) {
  if (o.out.empty()) throw CLI::ValidationError("--out", "required");
  const std::string sink_out = o.out + ".sink.json", source_out = o.out + ".source.json";
  fs::remove(sink_out);
  fs::remove(source_out);
  auto child = [&](const std::string& role, int index, const std::string& out) {
    std::vector<std::string> args = {self,
                                     "--role",
                                     role,
                                     "--index",
                                     std::to_string(index),
                                     "--hops",
                                     std::to_string(o.hops),
                                     "--rate-hz",
                                     std::to_string(o.rate_hz),
                                     "--duration-s",
                                     std::to_string(o.duration_s),
                                     "--warmup-s",
                                     std::to_string(o.warmup_s),
                                     "--mode",
                                     o.mode,
                                     "--domain-id",
                                     std::to_string(o.domain_id),
                                     "--profiles",
                                     o.profiles_file,
                                     "--participant-profile",
                                     o.participant_profile,
                                     "--shape",
                                     o.shape};
    if (!out.empty()) args.insert(args.end(), {"--out", out});
    if (!o.deployment_file.empty()) args.insert(args.end(), {"--config", o.deployment_file});
    if (o.pki_dir) args.insert(args.end(), {"--pki-dir", *o.pki_dir});
    if (!o.netns.empty()) args.emplace_back("--open-network");
    const auto netns = o.netns.find(role);
    return spawn(args, netns == o.netns.end() ? std::string() : netns->second);
  };
  const std::string observer_out = o.out + ".observer.json";
  fs::remove(observer_out);
  const pid_t observer = o.shape == "system" ? child("observer", 0, observer_out) : -1;
  const pid_t sink = child("sink", o.hops, sink_out);
  std::vector<pid_t> relays;
  for (int i = o.hops - 1; i >= 1; --i) relays.push_back(child("relay", i, ""));
  const pid_t source = child("source", 0, source_out);
  for (const auto& [role, netns] : o.netns)
    std::printf("pingpong: %s in network namespace %s\n", role.c_str(), netns.c_str());
  std::printf("pingpong: %d hop(s), %s, %.0f Hz, %.1f s: sink %d, source %d, %zu relay(s)\n", o.hops,
              o.mode.c_str(), o.rate_hz, o.duration_s, static_cast<int>(sink), static_cast<int>(source),
              relays.size());
  std::fflush(stdout);
  const int source_code = reap(source, o.match_timeout_s + o.warmup_s + o.duration_s * 1.5 + 30.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the last samples drain
  kill(sink, SIGTERM);
  for (pid_t relay : relays) kill(relay, SIGTERM);
  if (observer > 0) kill(observer, SIGTERM);
  const int sink_code = reap(sink, 10.0);
  const int observer_code = observer > 0 ? reap(observer, 10.0) : 0;
  int relay_failures = 0;
  for (pid_t relay : relays) relay_failures += reap(relay, 10.0) != 0 ? 1 : 0;
  if (source_code != 0 || sink_code != 0 || relay_failures != 0 || observer_code != 0 ||
      !fs::exists(sink_out) || !fs::exists(source_out)) {
    std::fprintf(stderr, "pingpong: failed (source %d, sink %d, relay failures %d, observer %d)\n",
                 source_code, sink_code, relay_failures, observer_code);
    return 1;
  }
  nlohmann::json sink_json = nlohmann::json::parse(std::ifstream(sink_out));
  const nlohmann::json source_json = nlohmann::json::parse(std::ifstream(source_out));
  const std::uint64_t warmup = sink_json["first_counted_sequence"].get<std::uint64_t>() - 1;
  const std::uint64_t counted_sent = source_json["sent"].get<std::uint64_t>() - warmup;
  const std::uint64_t received = sink_json["received"].get<std::uint64_t>();
  const nlohmann::json result = {
      {"hops", o.hops},
      {"mode", o.mode},
      {"shape", o.shape},
      {"observer_received",
       observer > 0 ? nlohmann::json::parse(std::ifstream(observer_out))["received"] : nlohmann::json()},
      {"rate_hz", o.rate_hz},
      {"duration_s", o.duration_s},
      {"participant_profile", o.participant_profile},
      {"netns", o.netns},
      {"deployment", o.deployment_file},
      {"sent", counted_sent},
      {"received", received},
      {"lost", counted_sent > received ? counted_sent - received : 0},
      {"source_overruns", source_json["overruns"]},
      {"sink_mailbox_overwritten", sink_json["mailbox_overwritten"]},
      {"latency", sink_json["latency"]}};
  std::ofstream(o.out) << result.dump(2) << "\n";
  fs::remove(sink_out);
  fs::remove(source_out);
  fs::remove(observer_out);
  const nlohmann::json& l = result["latency"];
  std::printf("pingpong: %d hop(s) %s %.0f Hz: p50 %.1f us, p99 %.1f us, max %.1f us, lost %llu of %llu\n",
              o.hops, o.mode.c_str(), o.rate_hz, l["p50_us"].get<double>(), l["p99_us"].get<double>(),
              l["max_us"].get<double>(), static_cast<unsigned long long>(result["lost"].get<std::uint64_t>()),
              static_cast<unsigned long long>(counted_sent));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "teleop_dds_pingpong: one-way latency of a chain of Fast DDS processes with the system's stream QoS"};
  Options o;
  app.add_option("--role", o.role, "source | relay | sink (internal; without it: run the whole chain)")
      ->check(CLI::IsMember({"source", "relay", "sink", "observer"}));
  app.add_option("--index", o.index, "relay: hop number it writes (internal)");
  app.add_option("--hops", o.hops, "DDS hops from source to sink (2 = master -> mapper -> slave)")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  app.add_option("--rate-hz", o.rate_hz, "source publish rate")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100000.0));
  app.add_option("--duration-s", o.duration_s, "measured streaming time")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--warmup-s", o.warmup_s, "streaming time before the measurement starts")
      ->capture_default_str();
  app.add_option("--mode", o.mode,
                 "raw (Fast DDS listener) | station (teleop::transport mailbox + waitUntil)")
      ->capture_default_str()
      ->check(CLI::IsMember({"raw", "station"}));
  app.add_option(
         "--shape", o.shape,
         "chain (one reader per topic) | system (raw, 2 hops: plus the sink's feedback to the relay and "
         "an observer reading every topic, the system's data flow)")
      ->capture_default_str()
      ->check(CLI::IsMember({"chain", "system"}));
  app.add_option("--domain-id", o.domain_id, "DDS domain")->capture_default_str()->check(CLI::Range(0, teleop::transport::kMaxDomainId));
  app.add_option("--profiles", o.profiles_file, "Fast DDS XML profiles file")->capture_default_str();
  app.add_option("--participant-profile", o.participant_profile, "participant profile in that file")
      ->capture_default_str();
  app.add_option("--out", o.out, "JSON result file (orchestrator); role result file (internal)");
  teleop::process::addFileOption(
      app, "--config", o.deployment_file,
      "deployment file: every role joins as its process would, with its DDS Security (source = "
      "master, relay = mapper, sink = slave, observer = observer identity) on the system's topics "
      "(needs --hops 2); --profiles and --participant-profile are then the deployment's");
  app.add_option("--pki-dir", o.pki_dir,
                 "with --config: DDS Security PKI, overriding $TELEOP_PKI_DIR and the deployment's");
  app.add_flag("--open-network", o.open_network,
               "without --config: reach beyond this host (internal: --netns roles)");
  std::vector<std::string> netns_args;
  app.add_option(
         "--netns", netns_args,
         "ROLE=NAME: start that role (source, relay, sink; relay: every relay) in network namespace NAME "
         "(needs root; repeat per role)")
      ->check([](const std::string& text) -> std::string {
        const auto eq = text.find('=');
        const std::string role = text.substr(0, eq);
        if (eq == std::string::npos || eq + 1 == text.size()) return "expected ROLE=NAME, got '" + text + "'";
        if (role != "source" && role != "relay" && role != "sink") {
          return "ROLE must be source, relay or sink, got '" + role + "'";
        }
        return {};
      });
  if (const std::optional<int> exit_code = teleop::process::parseCommandLine(app, argc, argv))
    return *exit_code;
  for (const std::string& text : netns_args) {
    const auto eq = text.find('=');  // the option's check made sure there is one
    o.netns[text.substr(0, eq)] = text.substr(eq + 1);
  }
  if (!o.deployment_file.empty() && (o.hops != 2 || o.mode != "raw")) {
    std::fprintf(stderr,
                 "teleop_dds_pingpong: --config needs --hops 2 and --mode raw (the system's two topics)\n");
    return 2;
  }
  if (o.shape == "system" && (o.mode != "raw" || o.hops != 2)) {
    std::fprintf(stderr, "teleop_dds_pingpong: --shape system needs --mode raw and --hops 2\n");
    return 2;
  }
  ShutdownSignal::install();
  try {
    if (o.role == "source") return runSource(o);
    if (o.role == "relay") return runRelay(o);
    if (o.role == "sink") return runSink(o);
    if (o.role == "observer") return runObserver(o);
    std::error_code error;
    const std::string self = fs::read_symlink("/proc/self/exe", error).string();
    return orchestrate(o, error ? std::string(argv[0]) : self);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleop_dds_pingpong%s%s: %s\n", o.role.empty() ? "" : " ", o.role.c_str(),
                 e.what());
    return 1;
  }
}
