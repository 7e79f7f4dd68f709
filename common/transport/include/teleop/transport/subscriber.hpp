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
#include "teleop/transport/participant.hpp"
#include "teleop/transport/sample_mailbox.hpp"
#include "teleop/transport/topic_spec.hpp"
#include "teleop/transport/transport_error.hpp"

namespace teleop::transport {

/// Typed DDS reader of one topic. Its listener runs on a Fast DDS reception thread: it takes each
/// sample out of DDS at once and hands it to a SampleMailbox of spec.mailbox_depth slots, from
/// which the application's own loop calls take(). The loop never waits on DDS.
/// Construction and destruction are set-up operations; take() and the counters are for the loop.
template <class T>
class Subscriber {
 public:
  /// Creates the reader. Throws TransportError (unknown profile, entity creation failed).
  Subscriber(Participant& participant, const TopicSpec<T>& spec)
      : participant_(participant),
        topic_name_(participant.topicName(spec.suffix)),
        mailbox_(spec.mailbox_depth),
        listener_(*this) {
    eprosima::fastdds::dds::Topic& topic = participant_.topic(spec);
    const eprosima::fastdds::dds::StatusMask mask =
        eprosima::fastdds::dds::StatusMask::data_available() <<
        eprosima::fastdds::dds::StatusMask::subscription_matched();
    reader_ = participant_.subscriber().create_datareader(
        &topic, readerQos(participant_, spec), &listener_, mask);
    if (reader_ == nullptr) {
      throw TransportError("cannot create a DataReader on topic '" + topic_name_ +
                           "' with profile '" + spec.reader_profile + "'");
    }
    participant_.attachEndpoint();
  }

  /// Deletes the reader first, which stops the listener, then the mailbox goes.
  ~Subscriber() {
    participant_.subscriber().delete_datareader(reader_);
    participant_.detachEndpoint();
  }

  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;

  /// Moves the oldest unread sample into `out` (the newest, for a depth-1 mailbox). Returns
  /// false, leaving `out` untouched, when nothing new arrived. Real-time safe.
  bool take(T& out) { return mailbox_.take(out); }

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
  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(Subscriber& owner) : owner_(owner) {}

    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      // Reception threads of different transports may call this concurrently.
      std::lock_guard<std::mutex> lock(mutex_);
      eprosima::fastdds::dds::SampleInfo info;
      while (reader->take_next_sample(&scratch_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) {
          continue;  // instance disposed or unregistered: no payload
        }
        if (!fitsBounds(scratch_)) {
          ++owner_.rejected_;
          continue;
        }
        owner_.mailbox_.push(scratch_);
        ++owner_.received_;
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
    T scratch_;  ///< deserialization target; swapped into the mailbox, so its buffers recycle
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
  std::string topic_name_;
  SampleMailbox<T> mailbox_;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> rejected_{0};
  std::atomic<int> matched_writers_{0};
  Listener listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace teleop::transport
