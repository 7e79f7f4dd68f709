#pragma once
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "teleop/transport/message_bounds.hpp"
#include "teleop/transport/monotonic_clock.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/sample_mailbox.hpp"
#include "teleop/transport/sample_origin.hpp"
#include "teleop/transport/topic_spec.hpp"
#include "teleop/transport/transport_error.hpp"

namespace teleop::transport {

/// Names the one station whose Status a reader hears (Participant::statusSubscriberOf).
struct StatusOfStation {
  std::string name;
};

/// Typed DDS reader of one topic. Its listener runs on a Fast DDS reception thread: it takes each
/// sample out of DDS at once and hands it to a SampleMailbox of spec.mailbox_depth slots (fair
/// between writers: a full mailbox drops the oldest sample of the arriving sample's own writer),
/// from which the application's own loop calls take(). The loop never waits on DDS.
/// Each sample carries its SampleOrigin (writer GUID, monotonic arrival time).
/// Construction and destruction are set-up operations; take() and the counters are for the loop.
template <class T>
class Subscriber {
 public:
  /// Called on the reception thread for every sample that fits its bounds, before it enters the
  /// mailbox: what must not wait for the loop (an e-stop latch) happens here. Must be real-time
  /// safe and must not block.
  using ArrivalHook = void (*)(void* context, const T& sample, const SampleOrigin& origin);
  /// Called on the reception thread after the samples of one delivery entered the mailbox: the
  /// application may take and handle them right there (station::ReceptionCycle) instead of on
  /// its loop thread. Returns true when it did; false wakes the loop's waitUntil() as without
  /// it. Must not block.
  using ArrivalCycle = bool (*)(void* context);

  /// Creates the reader. Throws TransportError (unknown profile, entity creation failed).
  Subscriber(Participant& participant, const TopicSpec<T>& spec, ArrivalHook hook = nullptr,
             void* hook_context = nullptr)
      : Subscriber(participant, spec, participant.subscriberFor(spec.suffix), hook, hook_context) {}

  /// A Status reader that hears one station only (Participant::statusSubscriberOf).
  Subscriber(Participant& participant, const TopicSpec<T>& spec, const StatusOfStation& station)
      : Subscriber(participant, spec, participant.statusSubscriberOf(station.name), nullptr, nullptr) {}

  /// Deletes the reader first, which stops the listener, then the mailbox goes.
  ~Subscriber() {
    dds_subscriber_.delete_datareader(reader_);
    participant_.detachEndpoint();
  }

  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;

  /// Moves the oldest unread sample into `out` (the newest, for a depth-1 mailbox). Returns
  /// false, leaving `out` untouched, when nothing new arrived. Real-time safe.
  bool take(T& out) {
    if (!mailbox_.take(taken_)) return false;
    using std::swap;
    swap(out, taken_.sample);
    return true;
  }
  /// As take(out), and says who wrote the sample and when it arrived.
  bool take(T& out, SampleOrigin& origin) {
    if (!mailbox_.take(taken_)) return false;
    using std::swap;
    swap(out, taken_.sample);
    origin = taken_.origin;
    return true;
  }

  /// Sets (or, with nullptr, clears) the arrival cycle. Set-up only; samples that arrive before
  /// it is set wake the loop.
  void setArrivalCycle(ArrivalCycle cycle, void* context) {
    arrival_context_.store(context, std::memory_order_relaxed);
    arrival_cycle_.store(cycle, std::memory_order_release);
  }

  /// Blocks until a sample is waiting or `deadline` passes; true if one is waiting.
  template <class Clock, class Duration>
  bool waitUntil(const std::chrono::time_point<Clock, Duration>& deadline) {
    return mailbox_.waitUntil(deadline);
  }

  /// Valid samples handed to the mailbox since construction.
  std::uint64_t receivedCount() const { return received_.load(); }
  /// Samples discarded on arrival because they exceed their IDL bounds (a foreign writer).
  std::uint64_t rejectedCount() const { return rejected_.load(); }
  /// Samples dropped from a full mailbox before the application took them.
  std::uint64_t overwrittenCount() const { return mailbox_.overwrittenCount(); }
  /// Writers currently matched (discovered, compatible QoS).
  int matchedWriters() const { return matched_writers_.load(); }

  const std::string& topicName() const { return topic_name_; }

 private:
  Subscriber(Participant& participant, const TopicSpec<T>& spec, eprosima::fastdds::dds::Subscriber& dds_subscriber,
             ArrivalHook hook, void* hook_context)
      : participant_(participant),
        dds_subscriber_(dds_subscriber),
        suffix_(spec.suffix),
        topic_name_(participant.topicName(spec.suffix)),
        mailbox_(spec.mailbox_depth),
        hook_(hook),
        hook_context_(hook_context),
        listener_(*this) {
    eprosima::fastdds::dds::Topic& topic = participant_.topic(spec);
    const eprosima::fastdds::dds::StatusMask mask =
        eprosima::fastdds::dds::StatusMask::data_available() <<
        eprosima::fastdds::dds::StatusMask::subscription_matched();
    reader_ = dds_subscriber_.create_datareader(&topic, readerQos(participant_, spec), &listener_, mask);
    if (reader_ == nullptr) {
      throw TransportError("cannot create a DataReader on topic '" + topic_name_ +
                           "' with profile '" + spec.reader_profile + "'");
    }
    participant_.attachEndpoint();
  }

  /// A sample and where it came from, as one mailbox slot.
  struct Received {
    T sample;
    SampleOrigin origin;
  };

  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(Subscriber& owner) : owner_(owner) {}

    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      const ArrivalCycle cycle = owner_.arrival_cycle_.load(std::memory_order_acquire);
      bool pushed = false;
      {
        // Reception threads of different transports may call this concurrently.
        std::lock_guard<std::mutex> lock(mutex_);
        eprosima::fastdds::dds::SampleInfo info;
        while (reader->take_next_sample(&scratch_.sample, &info) ==
               eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
          if (!info.valid_data) {
            continue;  // instance disposed or unregistered: no payload
          }
          if (!fitsBounds(scratch_.sample)) {
            ++owner_.rejected_;
            continue;
          }
          const eprosima::fastrtps::rtps::GUID_t& guid = info.sample_identity.writer_guid();
          for (std::size_t i = 0; i < 12; ++i) scratch_.origin.writer_guid[i] = guid.guidPrefix.value[i];
          for (std::size_t i = 0; i < 4; ++i) scratch_.origin.writer_guid[12 + i] = guid.entityId.value[i];
          scratch_.origin.writer_sequence = info.sample_identity.sequence_number().to64long();
          scratch_.origin.arrival_mono_ns = monotonicNs();
          if (owner_.hook_ != nullptr) owner_.hook_(owner_.hook_context_, scratch_.sample, scratch_.origin);
          // Fair between writers: a second writer's flood cannot push the first's samples out
          // before its StreamGuard saw them (which would make the first look silent).
          owner_.mailbox_.push(scratch_, /*wake=*/cycle == nullptr, [](const Received& stored, const Received& in) {
            return stored.origin.writer_guid == in.origin.writer_guid;
          });
          ++owner_.received_;
          pushed = true;
        }
      }
      // Outside the lock: the cycle takes from the mailbox and may write on other topics.
      if (pushed && cycle != nullptr && !cycle(owner_.arrival_context_.load(std::memory_order_relaxed))) {
        owner_.mailbox_.wake();
      }
    }

    void on_subscription_matched(
        eprosima::fastdds::dds::DataReader* /*reader*/,
        const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
      owner_.matched_writers_ = status.current_count;
    }

   private:
    Subscriber& owner_;
    std::mutex mutex_;
    Received scratch_;  ///< deserialization target; swapped into the mailbox, so its buffers recycle
  };

  static eprosima::fastdds::dds::DataReaderQos readerQos(Participant& participant, const TopicSpec<T>& spec) {
    eprosima::fastdds::dds::DataReaderQos qos = participant.readerQos(spec.reader_profile);
    if (spec.keep_all_depth > 0) {
      qos.history().kind = eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = static_cast<std::int32_t>(spec.keep_all_depth);
      qos.data_sharing().off();
    }
    return qos;
  }

  Participant& participant_;
  eprosima::fastdds::dds::Subscriber& dds_subscriber_;  ///< the DDS subscriber the reader belongs to (its partition)
  const char* suffix_;  ///< the topic's suffix, which picks the DDS publisher/subscriber
  std::string topic_name_;
  SampleMailbox<Received> mailbox_;
  Received taken_;  ///< swapped with a mailbox slot by take(), so buffers recycle
  ArrivalHook hook_;
  void* hook_context_;
  std::atomic<ArrivalCycle> arrival_cycle_{nullptr};
  std::atomic<void*> arrival_context_{nullptr};
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> rejected_{0};
  std::atomic<int> matched_writers_{0};
  Listener listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace teleop::transport
