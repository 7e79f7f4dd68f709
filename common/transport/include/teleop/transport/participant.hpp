#pragma once
#include <atomic>
#include <map>
#include <memory>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "teleop/transport/impairment_transport.hpp"
#include "teleop/transport/message_traits.hpp"
#include "teleop/transport/topic_spec.hpp"
#include "teleop/transport/transport_config.hpp"

namespace teleop::transport {

/// One DDS domain participant of a process, created from an XML profile, with one DDS publisher
/// and one DDS subscriber shared by all its writers and readers, and the system's topics.
///
/// Construction loads config.profiles_file, creates the participant from
/// config.participant_profile in config.domain_id, registers the message types and creates the
/// topics of topics.hpp named "<topic_prefix>/<suffix>". Any failure throws TransportError with
/// the file, profile or entity named; Fast DDS itself would only log and go on with defaults.
///
/// With config.security.enabled the participant joins with DDS Security (docs/security.md): its
/// files pass checkCredentials() first, so a bad certificate, key or permissions file stops the
/// process with the file and the reason named; it never falls back to joining open.
/// Status samples travel in the DDS partition named config.station_name, which the permissions
/// bind to the station's certificate; Status readers subscribe to every partition ('*').
///
/// Every Publisher<T> and Subscriber<T> made from a Participant must be destroyed before it
/// (declare the Participant first). Not copyable or movable: endpoints keep a reference to it.
/// Set-up only: nothing here is real-time safe.
class Participant {
 public:
  explicit Participant(TransportConfig config);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  Participant(Participant&&) = delete;
  Participant& operator=(Participant&&) = delete;

  const TransportConfig& config() const { return config_; }

  /// "<topic_prefix>/<suffix>".
  std::string topicName(const char* suffix) const;

  /// The topic of `spec`, created (and its type registered) on first use. Throws TransportError.
  template <class T>
  eprosima::fastdds::dds::Topic& topic(const TopicSpec<T>& spec) {
    return topic(spec.suffix, eprosima::fastdds::dds::TypeSupport(
                                  new typename MessageTraits<T>::PubSubType()));
  }

  /// Writer QoS of the named <data_writer> profile, with data-sharing switched off when the
  /// participant has no shared-memory transport. Throws TransportError if the profile is unknown.
  eprosima::fastdds::dds::DataWriterQos writerQos(const std::string& profile) const;
  /// Reader QoS of the named <data_reader> profile; same rules as writerQos().
  eprosima::fastdds::dds::DataReaderQos readerQos(const std::string& profile) const;

  /// False when the participant's transports include no shared memory (e.g. the UDP-only
  /// profile): then writers and readers get data-sharing OFF, so samples really take the
  /// configured transport even between processes on one host.
  bool dataSharingAllowed() const { return data_sharing_allowed_; }

  /// True when config.impairment.enabled: everything this participant sends goes through an
  /// ImpairmentTransport over UDPv4 (no shared memory, so dataSharingAllowed() is false).
  bool impaired() const { return impairment_counters_ != nullptr; }
  /// Counters of that impairment since construction; all zero when not impaired.
  ImpairmentStats impairmentStats() const {
    return impairment_counters_ ? impairment_counters_->snapshot() : ImpairmentStats{};
  }

  eprosima::fastdds::dds::Publisher& publisher() { return *publisher_; }
  eprosima::fastdds::dds::Subscriber& subscriber() { return *subscriber_; }
  /// The DDS publisher / subscriber for writers / readers of the topic `suffix`: the Status
  /// topic has its own (partition station_name / '*'), every other topic the shared ones.
  eprosima::fastdds::dds::Publisher& publisherFor(const char* suffix);
  eprosima::fastdds::dds::Subscriber& subscriberFor(const char* suffix);
  /// A DDS subscriber in the partition of one station's name only: a Status reader on it hears
  /// only that station (on a secured deployment the permissions let only that station's
  /// certificate write there). Created on first use. Set-up only.
  eprosima::fastdds::dds::Subscriber& statusSubscriberOf(const std::string& station_name);
  /// The RTPS participant id, which names its unicast ports (7410 + 250 d + 2 id and the next).
  /// With a shared-memory transport and no id in the profile it is one whose shared-memory ports
  /// no crashed process left (shm_ports.hpp), so that a restarted station is heard at once.
  /// -1 when Fast DDS chose it and DDS Security hides it (the secured GUID carries no id).
  int participantId() const { return participant_id_; }
  /// True when the participant was created with DDS Security.
  bool secured() const { return config_.security.enabled; }

  /// Bookkeeping by Publisher<T> and Subscriber<T>, so the destructor can detect endpoints that
  /// outlive their participant.
  void attachEndpoint() { ++endpoints_; }
  void detachEndpoint() { --endpoints_; }

 private:
  eprosima::fastdds::dds::Topic& topic(const char* suffix,
                                       eprosima::fastdds::dds::TypeSupport type);
  void destroy();

  TransportConfig config_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::Publisher* status_publisher_ = nullptr;    ///< partition station_name
  eprosima::fastdds::dds::Subscriber* status_subscriber_ = nullptr;  ///< partition '*'
  std::map<std::string, eprosima::fastdds::dds::Subscriber*> station_status_subscribers_;  ///< by partition
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;  ///< by full topic name
  bool data_sharing_allowed_ = true;
  int participant_id_ = -1;  ///< RTPS participant id (ports: shm_ports.hpp)
  std::shared_ptr<ImpairmentCounters> impairment_counters_;  ///< null when not impaired
  std::atomic<int> endpoints_{0};
};

}  // namespace teleop::transport
