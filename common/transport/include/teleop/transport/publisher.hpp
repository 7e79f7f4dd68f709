#pragma once
#include <atomic>
#include <cstdint>
#include <string>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include "teleop/transport/message_bounds.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/topic_spec.hpp"
#include "teleop/transport/transport_error.hpp"

namespace teleop::transport {

/// Typed DDS writer of one topic, with the QoS of the topic's writer profile.
/// Construction and destruction are set-up operations; write() is for the loop.
template <class T>
class Publisher {
 public:
  /// Creates the writer. Throws TransportError (unknown profile, entity creation failed).
  Publisher(Participant& participant, const TopicSpec<T>& spec)
      : participant_(participant), suffix_(spec.suffix), topic_name_(participant.topicName(spec.suffix)) {
    eprosima::fastdds::dds::Topic& topic = participant_.topic(spec);
    writer_ = participant_.publisherFor(suffix_).create_datawriter(
        &topic, participant_.writerQos(spec.writer_profile), nullptr,
        eprosima::fastdds::dds::StatusMask::none());
    if (writer_ == nullptr) {
      throw TransportError("cannot create a DataWriter on topic '" + topic_name_ +
                           "' with profile '" + spec.writer_profile + "'");
    }
    participant_.attachEndpoint();
  }

  ~Publisher() {
    participant_.publisherFor(suffix_).delete_datawriter(writer_);
    participant_.detachEndpoint();
  }

  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  /// Publishes one sample. Returns false, sending nothing, when the sample exceeds its IDL
  /// bounds (e.g. more than msg::MAX_JOINTS joint values) or Fast DDS refuses it; a refused
  /// sample is counted, never truncated. Does not allocate in the transport layer; best-effort
  /// writers do not block.
  bool write(const T& sample) {
    if (!fitsBounds(sample)) {
      ++refused_;
      return false;
    }
    // DataWriter::write takes a non-const pointer but only reads the sample.
    if (!writer_->write(const_cast<T*>(&sample))) {
      ++refused_;
      return false;
    }
    return true;
  }

  /// Samples write() refused since construction.
  std::uint64_t refusedCount() const { return refused_.load(); }

  /// Readers currently matched (discovered, compatible QoS).
  int matchedReaders() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

  const std::string& topicName() const { return topic_name_; }

 private:
  Participant& participant_;
  const char* suffix_;  ///< the topic's suffix, which picks the DDS publisher/subscriber
  std::string topic_name_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::atomic<std::uint64_t> refused_{0};
};

}  // namespace teleop::transport
