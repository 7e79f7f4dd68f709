#include <algorithm>
// Transport layer: round trips through Fast DDS, QoS behaviour (late joiner, keyed status,
// deadline), isolation by prefix and domain, bounds, and set-up errors.
//
// Each test uses its own DDS domain (180..230) so parallel ctest runs do not see each other.
// Waits are for events (a sample arrived, a counter moved) with a generous timeout, never for
// a fixed time.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastrtps/rtps/common/SerializedPayload.h>

#include "allocation_counter.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"
#include "teleop/transport/sample_mailbox.hpp"
#include "teleop/transport/subscriber.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/transport_error.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace {

using namespace teleop::transport;  // the layer under test
namespace topics = teleop::transport::topics;
namespace msg = teleop::msg;

const std::string kProfiles = std::string(TELEOP_SOURCE_DIR) + "/config/dds/profiles.xml";
const std::string kBadProfilesDir = std::string(TELEOP_SOURCE_DIR) + "/tests/data/dds/";

TransportConfig makeConfig(std::uint32_t domain, const std::string& prefix = "teleop",
                           const std::string& participant_profile = "teleop_participant") {
  TransportConfig config;
  config.domain_id = domain;
  config.profiles_file = kProfiles;
  config.participant_profile = participant_profile;
  config.topic_prefix = prefix;
  return config;
}

/// Polls `done` until it holds or 20 s pass. The bound only stops a broken test from hanging.
bool waitUntil(const std::function<bool()>& done) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!done()) {
    if (std::chrono::steady_clock::now() > give_up) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

/// Best-effort streams drop whatever is written before the reader matches: write `sample` again
/// and again until the subscriber hands out a sample accepted by `is_it`.
template <class T>
bool publishUntilReceived(Publisher<T>& publisher, Subscriber<T>& subscriber, const T& sample,
                          const std::function<bool(const T&)>& is_it, T& received) {
  return waitUntil([&] {
    EXPECT_TRUE(publisher.write(sample));
    T taken;
    while (subscriber.take(taken)) {
      if (is_it(taken)) {
        received = taken;
        return true;
      }
    }
    return false;
  });
}

std::vector<double> randomValues(std::mt19937& rng, std::size_t count) {
  std::uniform_real_distribution<double> value(-4.0, 4.0);
  std::vector<double> values(count);
  for (double& v : values) {
    v = value(rng);
  }
  return values;
}

msg::CartesianCommand randomCommand(std::mt19937& rng, std::uint64_t sequence) {
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  msg::CartesianCommand command;
  command.sequence_number(sequence);
  command.source_time_ns(teleop::transport::wallClockNs() - 1000);
  command.publish_time_ns(teleop::transport::wallClockNs());
  command.base_T_target().position().x(value(rng));
  command.base_T_target().position().y(value(rng));
  command.base_T_target().position().z(value(rng));
  double w = value(rng), x = value(rng), y = value(rng), z = value(rng);
  const double norm = std::sqrt(w * w + x * x + y * y + z * z);
  command.base_T_target().orientation().w(w / norm);
  command.base_T_target().orientation().x(x / norm);
  command.base_T_target().orientation().y(y / norm);
  command.base_T_target().orientation().z(z / norm);
  for (double& t : command.twist()) {
    t = value(rng);
  }
  command.engaged(sequence % 2 == 0);
  return command;
}

// ---------------------------------------------------------------- SampleMailbox (no DDS)

TEST(SampleMailbox, BehavesLikeABoundedFifoThatDropsItsOldestEntry) {
  // Property: against a std::deque model over a random sequence of pushes and takes.
  std::mt19937 rng(7);
  for (std::size_t capacity : {1u, 2u, 5u}) {
    SampleMailbox<std::vector<double>> mailbox(capacity);
    std::deque<std::vector<double>> model;
    std::uint64_t model_overwritten = 0;
    std::bernoulli_distribution push(0.6);
    for (int step = 0; step < 2000; ++step) {
      if (push(rng)) {
        std::vector<double> sample = randomValues(rng, static_cast<std::size_t>(step % 4));
        if (model.size() == capacity) {
          model.pop_front();
          ++model_overwritten;
        }
        model.push_back(sample);
        mailbox.push(sample);
      } else {
        std::vector<double> out{99.0};
        const bool got = mailbox.take(out);
        ASSERT_EQ(got, !model.empty());
        if (got) {
          EXPECT_EQ(out, model.front());
          model.pop_front();
        } else {
          EXPECT_EQ(out, std::vector<double>{99.0});  // untouched when empty
        }
      }
      ASSERT_EQ(mailbox.size(), model.size());
    }
    EXPECT_EQ(mailbox.overwrittenCount(), model_overwritten);
  }
}

TEST(SampleMailbox, AFloodingSourceDropsOnlyItsOwnSamples) {
  // Samples are (source, number); source 1 writes one sample between every 1000 of source 2.
  using Sample = std::pair<int, int>;
  const auto same = [](const Sample& stored, const Sample& in) { return stored.first == in.first; };
  for (std::size_t capacity : {2u, 4u}) {
    SampleMailbox<Sample> mailbox(capacity);
    int flood = 0;
    for (int pinned = 1; pinned <= 5; ++pinned) {
      Sample own{1, pinned};
      mailbox.push(own, false, same);
      for (int k = 0; k < 1000; ++k) {
        Sample other{2, ++flood};
        mailbox.push(other, false, same);
      }
    }
    // The newest of source 1 is still there, and so is the flood's newest; in arrival order.
    std::vector<Sample> left;
    Sample out;
    while (mailbox.take(out)) left.push_back(out);
    ASSERT_EQ(left.size(), capacity);
    EXPECT_TRUE(std::find(left.begin(), left.end(), Sample{1, 5}) != left.end());
    EXPECT_EQ(left.back(), (Sample{2, flood}));
    for (std::size_t i = 1; i < left.size(); ++i) {
      if (left[i].first == left[i - 1].first) {
        EXPECT_LT(left[i - 1].second, left[i].second);
      }
    }
  }
  // The plain push drops the oldest whatever its source (the flood's newest fill it): the fair
  // push is what keeps source 1 (the test can fail).
  SampleMailbox<Sample> plain(4);
  Sample own{1, 1};
  plain.push(own);
  for (int k = 0; k < 10; ++k) {
    Sample other{2, k};
    plain.push(other);
  }
  Sample out;
  while (plain.take(out)) EXPECT_EQ(out.first, 2);
}

TEST(SampleMailbox, FairPushIsAFifoForOneSource) {
  std::mt19937 rng(11);
  const auto same = [](const int&, const int&) { return true; };
  SampleMailbox<int> mailbox(3);
  std::deque<int> model;
  std::bernoulli_distribution push(0.6);
  for (int step = 0; step < 2000; ++step) {
    if (push(rng)) {
      int sample = step;
      if (model.size() == 3) model.pop_front();
      model.push_back(step);
      mailbox.push(sample, false, same);
    } else {
      int out = -1;
      ASSERT_EQ(mailbox.take(out), !model.empty());
      if (!model.empty()) {
        EXPECT_EQ(out, model.front());
        model.pop_front();
      }
    }
  }
}

TEST(SampleMailbox, RecyclesBuffersSoSteadyStatePushAndTakeDoNotAllocate) {
  constexpr std::size_t kDepth = 3;
  SampleMailbox<msg::JointState> mailbox(kDepth);
  msg::JointState produced;  // the listener's deserialization target
  msg::JointState consumed;  // the loop's sample
  const double values[msg::MAX_JOINTS] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::size_t> length(0, msg::MAX_JOINTS);
  auto cycle = [&](std::size_t n) {
    // Deserialization resizes within the buffer's capacity, as assign() does here.
    produced.position().assign(values, values + n);
    produced.velocity().assign(values, values + n);
    if (n % 3 == 0) {
      mailbox.push(produced);
    } else {  // the fair push (the subscribers'), its sources told apart by the joint count
      mailbox.push(produced, true, [](const msg::JointState& a, const msg::JointState& b) {
        return a.position().size() == b.position().size();
      });
    }
    if (n % 2 == 0) {
      mailbox.take(consumed);
    }
  };
  // Warm-up: every buffer in circulation (slots, producer, consumer) reaches full capacity once.
  for (std::size_t i = 0; i < 4 * (kDepth + 2); ++i) {
    cycle(msg::MAX_JOINTS);
  }
  teleop::test::AllocationScope scope;
  for (int i = 0; i < 1000; ++i) {
    cycle(length(rng));
  }
  EXPECT_EQ(scope.allocations(), 0);
}

// ---------------------------------------------------------------- round trips

// The control streams' FIFOs (topics.hpp) only help if DDS holds as many samples until the
// listener takes them: on the reader, and, with data-sharing, in the writer's history too.
TEST(Transport, StreamHistoriesHoldAsManySamplesAsTheControlStreamMailboxes) {
  Participant participant(makeConfig(191));
  const auto check = [&participant](const auto& spec) {
    const auto writer = participant.writerQos(spec.writer_profile).history();
    const auto reader = participant.readerQos(spec.reader_profile).history();
    EXPECT_EQ(writer.kind, eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS) << spec.suffix;
    EXPECT_EQ(reader.kind, eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS) << spec.suffix;
    EXPECT_GE(static_cast<std::size_t>(writer.depth), spec.mailbox_depth) << spec.suffix;
    EXPECT_GE(static_cast<std::size_t>(reader.depth), spec.mailbox_depth) << spec.suffix;
  };
  check(topics::kMasterJointState);
  check(topics::kSlaveCartesianCommand);
  check(topics::kSlaveJointState);
  check(topics::kSlaveWrench);
  check(topics::kMasterForce);
}

TEST(Transport, JointStateArrivesIntactForEveryLengthUpToTheBound) {
  Participant sender(makeConfig(181));
  Participant receiver(makeConfig(181));
  Publisher<msg::JointState> publisher(sender, topics::kMasterJointState);
  Subscriber<msg::JointState> subscriber(receiver, topics::kMasterJointState);
  EXPECT_EQ(publisher.topicName(), "teleop/master/joint_state");
  EXPECT_EQ(subscriber.topicName(), "teleop/master/joint_state");

  std::mt19937 rng(181);
  for (std::uint32_t n = 0; n <= msg::MAX_JOINTS; ++n) {
    msg::JointState sent;
    sent.station_id("master");
    sent.sequence_number(1000 + n);
    sent.source_time_ns(teleop::transport::wallClockNs() - 5000);
    sent.publish_time_ns(teleop::transport::wallClockNs());
    sent.position(randomValues(rng, n));
    // Velocities present on even lengths, absent on odd ones: both forms must survive.
    sent.velocity(randomValues(rng, n % 2 == 0 ? n : 0));
    msg::JointState received;
    ASSERT_TRUE(publishUntilReceived<msg::JointState>(
        publisher, subscriber, sent,
        [&](const msg::JointState& s) { return s.sequence_number() == sent.sequence_number(); },
        received))
        << "length " << n;
    EXPECT_EQ(received, sent) << "length " << n;  // every field, doubles bit for bit
  }
  EXPECT_EQ(publisher.refusedCount(), 0u);
  EXPECT_GT(subscriber.receivedCount(), msg::MAX_JOINTS);
  EXPECT_EQ(subscriber.rejectedCount(), 0u);
}

TEST(Transport, CartesianCommandRoundTripsThroughMapperAndSlaveTopics) {
  Participant mapper(makeConfig(182));
  Participant slave(makeConfig(182));
  // Command mapper -> slave, answered by the slave's joint state on its own topic: both hops
  // of the mapper-slave link.
  Publisher<msg::CartesianCommand> command_out(mapper, topics::kSlaveCartesianCommand);
  Subscriber<msg::CartesianCommand> command_in(slave, topics::kSlaveCartesianCommand);
  Publisher<msg::JointState> state_out(slave, topics::kSlaveJointState);
  Subscriber<msg::JointState> state_in(mapper, topics::kSlaveJointState);

  std::mt19937 rng(182);
  for (std::uint64_t sequence = 1; sequence <= 10; ++sequence) {
    const msg::CartesianCommand sent = randomCommand(rng, sequence);
    msg::CartesianCommand received;
    ASSERT_TRUE(publishUntilReceived<msg::CartesianCommand>(
        command_out, command_in, sent,
        [&](const msg::CartesianCommand& c) { return c.sequence_number() == sequence; },
        received));
    EXPECT_EQ(received, sent);

    // The slave echoes the source time of the command it acted on.
    msg::JointState reply;
    reply.station_id("slave");
    reply.sequence_number(sequence);
    reply.source_time_ns(received.source_time_ns());
    reply.publish_time_ns(teleop::transport::wallClockNs());
    reply.position(randomValues(rng, 6));
    msg::JointState echoed;
    ASSERT_TRUE(publishUntilReceived<msg::JointState>(
        state_out, state_in, reply,
        [&](const msg::JointState& s) { return s.sequence_number() == sequence; }, echoed));
    EXPECT_EQ(echoed, reply);
    EXPECT_EQ(echoed.source_time_ns(), sent.source_time_ns());
  }
}

TEST(Transport, UdpOnlyProfileSwitchesDataSharingOffAndStillDelivers) {
  Participant shm_capable(makeConfig(191, "teleop", "teleop_participant"));
  EXPECT_TRUE(shm_capable.dataSharingAllowed());

  Participant sender(makeConfig(191, "teleop", "teleop_participant_udp"));
  Participant receiver(makeConfig(191, "teleop", "teleop_participant_udp"));
  EXPECT_FALSE(sender.dataSharingAllowed());
  EXPECT_EQ(sender.writerQos("teleop_stream_writer").data_sharing().kind(),
            eprosima::fastdds::dds::OFF);
  EXPECT_EQ(sender.readerQos("teleop_command_reader").data_sharing().kind(),
            eprosima::fastdds::dds::OFF);

  Publisher<msg::JointState> publisher(sender, topics::kMasterJointState);
  Subscriber<msg::JointState> subscriber(receiver, topics::kMasterJointState);
  std::mt19937 rng(191);
  msg::JointState sent;
  sent.station_id("master");
  sent.sequence_number(5);
  sent.position(randomValues(rng, 7));
  sent.velocity(randomValues(rng, 7));
  msg::JointState received;
  ASSERT_TRUE(publishUntilReceived<msg::JointState>(
      publisher, subscriber, sent, [](const msg::JointState&) { return true; }, received));
  EXPECT_EQ(received, sent);
}

// ---------------------------------------------------------------- QoS behaviour

TEST(Transport, OperatorCommandsReachALateJoiningSubscriberInOrder) {
  Participant console(makeConfig(185));
  Publisher<msg::OperatorCommand> publisher(console, topics::kOperatorCommand);

  std::vector<msg::OperatorCommand> sent(3);
  sent[0].kind(msg::OPERATOR_ESTOP);
  sent[1].kind(msg::OPERATOR_SET_SCALE);
  sent[1].translation_scale(0.5);
  sent[1].rotation_scale(0.25);
  sent[2].kind(msg::OPERATOR_ENGAGE);
  sent[2].target_station("slave");
  for (std::size_t i = 0; i < sent.size(); ++i) {
    sent[i].sequence_number(i + 1);
    sent[i].publish_time_ns(teleop::transport::wallClockNs());
    ASSERT_TRUE(publisher.write(sent[i]));  // no reader exists yet
  }

  // The station starts only now: transient-local durability must replay the commands.
  Participant station(makeConfig(185));
  Subscriber<msg::OperatorCommand> subscriber(station, topics::kOperatorCommand);
  ASSERT_TRUE(waitUntil([&] { return subscriber.receivedCount() >= sent.size(); }));
  for (const msg::OperatorCommand& expected : sent) {
    msg::OperatorCommand received;
    ASSERT_TRUE(subscriber.take(received));
    EXPECT_EQ(received, expected);
  }
  msg::OperatorCommand extra;
  EXPECT_FALSE(subscriber.take(extra));
  EXPECT_EQ(subscriber.overwrittenCount(), 0u);
}

TEST(Transport, LateStatusReaderGetsTheLastReportOfEachStation) {
  Participant stations(makeConfig(186));
  Publisher<msg::StationStatus> publisher(stations, topics::kStatus);
  auto report = [](const char* name, std::uint64_t sequence, msg::StationState state) {
    msg::StationStatus status;
    status.station_name(name);
    status.sequence_number(sequence);
    status.state(state);
    status.solver_status(msg::SOLVER_DEGRADED);
    status.residual(1e-4 * static_cast<double>(sequence));
    status.min_singular_value(0.02);
    status.tracking_error_m(4e-4);
    status.received_count(100 * sequence);
    status.rejected_count(sequence);
    status.stale_count(2 * sequence);
    status.hop_latency_last_ns(30000);
    status.source_latency_max_ns(250000);
    status.message("near singularity");
    return status;
  };
  ASSERT_TRUE(publisher.write(report("slave", 1, msg::STATION_IDLE)));
  const msg::StationStatus slave_last = report("slave", 2, msg::STATION_ENGAGED);
  ASSERT_TRUE(publisher.write(slave_last));
  const msg::StationStatus master_last = report("master", 1, msg::STATION_ESTOPPED);
  ASSERT_TRUE(publisher.write(master_last));

  Participant console(makeConfig(186));
  Subscriber<msg::StationStatus> subscriber(console, topics::kStatus);
  // Keep last 1 per instance: the writer holds exactly one report per station name.
  ASSERT_TRUE(waitUntil([&] { return subscriber.receivedCount() >= 2; }));
  std::vector<msg::StationStatus> received(2);
  ASSERT_TRUE(subscriber.take(received[0]));
  ASSERT_TRUE(subscriber.take(received[1]));
  if (received[0].station_name() != "slave") {
    std::swap(received[0], received[1]);
  }
  EXPECT_EQ(received[0], slave_last);
  EXPECT_EQ(received[1], master_last);
  msg::StationStatus extra;
  EXPECT_FALSE(subscriber.take(extra));
}

// ---------------------------------------------------------------- isolation

/// Writes samples 1..20 (sample(i) makes sample i) until `control` has each, then expects
/// `isolated` to have matched and received nothing, and one writer and one reader matched.
template <class T, class MakeSample>
void expectOnlyTheControlHears(Publisher<T>& publisher, Subscriber<T>& control, Subscriber<T>& isolated,
                               MakeSample sample) {
  T received;
  for (std::uint64_t i = 1; i <= 20; ++i) {
    ASSERT_TRUE(publishUntilReceived<T>(
        publisher, control, sample(i), [&](const T& s) { return s.sequence_number() == i; }, received));
  }
  EXPECT_EQ(control.matchedWriters(), 1);
  EXPECT_EQ(isolated.matchedWriters(), 0);
  EXPECT_EQ(isolated.receivedCount(), 0u);
  EXPECT_EQ(publisher.matchedReaders(), 1);
}

TEST(Transport, DifferentTopicPrefixesDoNotSeeEachOther) {
  Participant alpha_sender(makeConfig(187, "alpha"));
  Participant alpha_receiver(makeConfig(187, "alpha"));
  Participant beta_receiver(makeConfig(187, "beta/rig2"));
  Publisher<msg::JointState> publisher(alpha_sender, topics::kMasterJointState);
  Subscriber<msg::JointState> same_prefix(alpha_receiver, topics::kMasterJointState);
  Subscriber<msg::JointState> other_prefix(beta_receiver, topics::kMasterJointState);
  EXPECT_EQ(other_prefix.topicName(), "beta/rig2/master/joint_state");

  msg::JointState sample;
  sample.position(std::vector<double>(6, 0.3));
  // Positive control: discovery works in this domain, so the silence is the prefix's.
  ASSERT_NO_FATAL_FAILURE(
      expectOnlyTheControlHears(publisher, same_prefix, other_prefix, [&](std::uint64_t i) {
        sample.sequence_number(i);
        return sample;
      }));
  msg::JointState received;
  EXPECT_FALSE(other_prefix.take(received));
}

TEST(Transport, DifferentDomainsDoNotSeeEachOther) {
  Participant sender(makeConfig(188));
  Participant same_domain(makeConfig(188));
  Participant other_domain(makeConfig(189));
  Publisher<msg::CartesianCommand> publisher(sender, topics::kSlaveCartesianCommand);
  Subscriber<msg::CartesianCommand> control(same_domain, topics::kSlaveCartesianCommand);
  Subscriber<msg::CartesianCommand> isolated(other_domain, topics::kSlaveCartesianCommand);

  std::mt19937 rng(188);
  expectOnlyTheControlHears(publisher, control, isolated,
                            [&](std::uint64_t i) { return randomCommand(rng, i); });
}

// ---------------------------------------------------------------- bounds

TEST(Transport, GeneratedSerializerDoesNotEnforceTheSequenceBound) {
  // Why Publisher::write checks bounds itself: fastddsgen 2.3 serializes a 13-element
  // sequence<double, 12> whenever the whole sample still fits the type's maximum size.
  msg::JointStatePubSubType type;
  msg::JointState oversized;
  oversized.position(std::vector<double>(msg::MAX_JOINTS + 1, 1.0));
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  ASSERT_TRUE(type.serialize(&oversized, &payload));
  msg::JointState decoded;
  ASSERT_TRUE(type.deserialize(&payload, &decoded));
  EXPECT_EQ(decoded.position().size(), msg::MAX_JOINTS + 1);
}

TEST(Transport, WritingMoreJointValuesThanTheBoundIsRefusedNotTruncated) {
  Participant sender(makeConfig(183));
  Participant receiver(makeConfig(183));
  Publisher<msg::JointState> publisher(sender, topics::kMasterJointState);
  Subscriber<msg::JointState> subscriber(receiver, topics::kMasterJointState);

  msg::JointState too_many_positions;
  too_many_positions.position(std::vector<double>(msg::MAX_JOINTS + 1, 0.5));
  EXPECT_FALSE(publisher.write(too_many_positions));
  msg::JointState too_many_velocities;
  too_many_velocities.position(std::vector<double>(msg::MAX_JOINTS, 0.5));
  too_many_velocities.velocity(std::vector<double>(msg::MAX_JOINTS + 1, 0.5));
  EXPECT_FALSE(publisher.write(too_many_velocities));
  EXPECT_EQ(publisher.refusedCount(), 2u);

  msg::JointState at_bound;
  at_bound.sequence_number(77);
  at_bound.position(std::vector<double>(msg::MAX_JOINTS, 0.5));
  at_bound.velocity(std::vector<double>(msg::MAX_JOINTS, -0.5));
  msg::JointState received;
  ASSERT_TRUE(publishUntilReceived<msg::JointState>(
      publisher, subscriber, at_bound,
      [](const msg::JointState& s) { return s.sequence_number() == 77; }, received));
  EXPECT_EQ(received, at_bound);
  EXPECT_EQ(publisher.refusedCount(), 2u);
  EXPECT_EQ(subscriber.rejectedCount(), 0u);
}

TEST(Transport, SubscriberRejectsOversizedSamplesFromAForeignWriter) {
  Participant foreign(makeConfig(184));
  Participant receiver(makeConfig(184));
  Subscriber<msg::JointState> subscriber(receiver, topics::kMasterJointState);
  // A writer that bypasses Publisher<T>, as another vendor's device might.
  eprosima::fastdds::dds::DataWriter* raw = foreign.publisher().create_datawriter(
      &foreign.topic(topics::kMasterJointState), foreign.writerQos("teleop_stream_writer"));
  ASSERT_NE(raw, nullptr);
  msg::JointState oversized;
  oversized.position(std::vector<double>(msg::MAX_JOINTS + 1, 2.0));
  EXPECT_TRUE(waitUntil([&] {
    raw->write(&oversized);
    return subscriber.rejectedCount() > 0;
  }));
  msg::JointState taken;
  EXPECT_FALSE(subscriber.take(taken));
  EXPECT_EQ(subscriber.receivedCount(), 0u);
  foreign.publisher().delete_datawriter(raw);
}

// ---------------------------------------------------------------- set-up errors

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const TransportError& error) {
    return error.what();
  }
  return "";
}

/// The error that setting up a Participant with `config` throws ("" if none).
std::string participantError(const TransportConfig& config) {
  return errorOf([&] { Participant participant(config); });
}

/// Expects a Participant whose `file` (a member of its config) is kBadProfilesDir + `name`, a
/// file that does not exist, refused with a message naming it.
void expectMissingFileRefused(std::uint32_t domain, std::string TransportConfig::*file,
                              const std::string& name) {
  TransportConfig config = makeConfig(domain);
  config.*file = kBadProfilesDir + name;
  const std::string message = participantError(config);
  EXPECT_NE(message.find(name), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST(TransportErrors, MissingProfilesFileThrowsNamingIt) {
  expectMissingFileRefused(200, &TransportConfig::profiles_file, "no_such_profiles.xml");
}

TEST(TransportErrors, InvalidProfilesFilesThrowNamingThem) {
  for (const char* file : {"malformed.xml", "bad_qos_value.xml", "not_dds.xml"}) {
    TransportConfig config = makeConfig(201);
    config.profiles_file = kBadProfilesDir + file;
    const std::string message = participantError(config);
    EXPECT_NE(message.find(file), std::string::npos) << file << ": " << message;
    EXPECT_NE(message.find("not a valid"), std::string::npos) << file << ": " << message;
  }
}

TEST(TransportErrors, MissingQosFileThrowsNamingIt) {
  expectMissingFileRefused(204, &TransportConfig::qos_file, "no_such_qos.xml");
}

TEST(TransportErrors, TheQosFileDefaultsToQosXmlNextToTheProfilesFile) {
  TransportConfig config = makeConfig(205);
  config.profiles_file = "/etc/teleop/unicast_peers.xml";
  EXPECT_EQ(qosFile(config), "/etc/teleop/qos.xml");
  config.qos_file = "/opt/teleop/config/dds/qos.xml";
  EXPECT_EQ(qosFile(config), "/opt/teleop/config/dds/qos.xml");
}

TEST(TransportErrors, UnknownParticipantProfileThrowsNamingIt) {
  const std::string message = participantError(makeConfig(202, "teleop", "no_such_participant"));
  EXPECT_NE(message.find("no_such_participant"), std::string::npos) << message;
  EXPECT_NE(message.find("profiles.xml"), std::string::npos) << message;
}

TEST(TransportErrors, UnknownEndpointProfilesThrowNamingThem) {
  Participant participant(makeConfig(203));
  const TopicSpec<msg::JointState> bad_writer{"master/joint_state", "no_such_writer",
                                              "teleop_stream_reader", 1};
  const TopicSpec<msg::JointState> bad_reader{"master/joint_state", "teleop_stream_writer",
                                              "no_such_reader", 1};
  std::string message = errorOf([&] { Publisher<msg::JointState> p(participant, bad_writer); });
  EXPECT_NE(message.find("no_such_writer"), std::string::npos) << message;
  message = errorOf([&] { Subscriber<msg::JointState> s(participant, bad_reader); });
  EXPECT_NE(message.find("no_such_reader"), std::string::npos) << message;
  // A reader profile is not a writer profile.
  message = errorOf([&] { participant.writerQos("teleop_stream_reader"); });
  EXPECT_NE(message.find("teleop_stream_reader"), std::string::npos) << message;
}

TEST(TransportErrors, InvalidConfigValuesThrow) {
  EXPECT_NE(participantError(makeConfig(233)).find("233"), std::string::npos);
  for (const char* prefix : {"", "/teleop", "teleop/", "a//b", "tele op", "tele-op"}) {
    const std::string message = participantError(makeConfig(204, prefix));
    EXPECT_NE(message.find("invalid topic prefix"), std::string::npos) << "'" << prefix << "'";
  }
  TransportConfig no_file = makeConfig(204);
  no_file.profiles_file.clear();
  EXPECT_NE(participantError(no_file).find("profiles file"), std::string::npos);
}

TEST(TransportErrors, ATopicCarriesOnlyItsOwnType) {
  Participant participant(makeConfig(205));
  const TopicSpec<msg::CartesianCommand> wrong_type{"master/joint_state", "teleop_stream_writer",
                                                    "teleop_stream_reader", 1};
  const std::string message =
      errorOf([&] { Publisher<msg::CartesianCommand> p(participant, wrong_type); });
  EXPECT_NE(message.find("teleop::msg::JointState"), std::string::npos) << message;
}

}  // namespace
