#include "teleop/transport/participant.hpp"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "teleop/transport/credentials_check.hpp"
#include "teleop/transport/impairment_transport.hpp"
#include "teleop/transport/loopback_scope.hpp"
#include "teleop/transport/participant_defaults.hpp"
#include "teleop/transport/security_properties.hpp"
#include "teleop/transport/shm_ports.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/transport_error.hpp"

namespace teleop::transport {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Largest domain id the default RTPS port mapping (PB 7400, DG 250) keeps below port 65535.

bool validPrefix(const std::string& prefix) {
  if (prefix.empty() || prefix.front() == '/' || prefix.back() == '/') {
    return false;
  }
  char previous = '\0';
  for (const char c : prefix) {
    const bool allowed = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                         (c >= '0' && c <= '9') || c == '_' || c == '/';
    if (!allowed || (c == '/' && previous == '/')) {
      return false;
    }
    previous = c;
  }
  return true;
}

void validate(const TransportConfig& config) {
  if (config.domain_id > static_cast<std::uint32_t>(kMaxDomainId)) {
    throw TransportError("DDS domain id " + std::to_string(config.domain_id) +
                         " is out of range 0.." + std::to_string(kMaxDomainId));
  }
  if (config.profiles_file.empty()) {
    throw TransportError("no DDS profiles file given (TransportConfig::profiles_file is empty)");
  }
  if (config.participant_profile.empty()) {
    throw TransportError("no DDS participant profile given (TransportConfig::participant_profile "
                         "is empty)");
  }
  if (!validPrefix(config.topic_prefix)) {
    throw TransportError("invalid topic prefix '" + config.topic_prefix +
                         "': use letters, digits, '_' and single '/' separators, with no "
                         "leading or trailing '/'");
  }
  checkImpairment(config.impairment);
}

void loadProfileFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw TransportError("DDS profiles file '" + path + "' does not exist or is not a file");
  }
  // Loading the same file again is accepted by Fast DDS and changes nothing.
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) !=
      ReturnCode_t::RETCODE_OK) {
    throw TransportError("DDS profiles file '" + path +
                         "' is not a valid Fast DDS XML profiles file (see the Fast DDS error "
                         "logged above)");
  }
}

// Data-sharing is independent of the transports: left on, it moves bounded samples through
// /dev/shm between processes of one host even when the participant has only UDP.
bool hasSharedMemory(const dds::DomainParticipantQos& qos) {
  if (qos.transport().use_builtin_transports) {
    return true;  // the builtin set is UDPv4 plus shared memory
  }
  for (const auto& descriptor : qos.transport().user_transports) {
    if (dynamic_cast<const eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(
            descriptor.get()) != nullptr) {
      return true;
    }
  }
  return false;
}

// Network impairment (docs/impairment.md): the profile's transports are replaced by one
// ImpairmentTransport over UDPv4 -- the profile's own UDPv4 descriptor when it has one, so its
// interface and buffer settings still apply -- and the builtin transports (shared memory) go off.
// Intraprocess delivery is switched off for the whole process: with it, participants of one
// process exchange discovery and samples directly and no datagram is sent to impair.
std::shared_ptr<ImpairmentCounters> installImpairment(dds::DomainParticipantQos& qos,
                                                      const ImpairmentParams& params) {
  namespace rtps = eprosima::fastdds::rtps;
  std::shared_ptr<rtps::TransportDescriptorInterface> udp;
  for (const auto& descriptor : qos.transport().user_transports) {
    if (std::dynamic_pointer_cast<rtps::UDPv4TransportDescriptor>(descriptor)) {
      udp = descriptor;
      break;
    }
  }
  if (!udp) {
    udp = std::make_shared<rtps::UDPv4TransportDescriptor>();
  }
  auto impairment = std::make_shared<ImpairmentTransportDescriptor>(udp, params);
  qos.transport().user_transports.clear();
  qos.transport().user_transports.push_back(impairment);
  qos.transport().use_builtin_transports = false;
  using eprosima::fastrtps::xmlparser::XMLProfileManager;
  eprosima::fastrtps::LibrarySettingsAttributes library = XMLProfileManager::library_settings();
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  XMLProfileManager::library_settings(library);
  return impairment->counters;
}

// Restart-safe shared-memory ports (shm_ports.hpp, docs/restart_recovery.md). The participant ids
// this process's participants hold: an explicit id Fast DDS already gave a participant of this
// process makes create_participant fail.
std::mutex& participantIdMutex() {
  static std::mutex mutex;
  return mutex;
}
std::set<int>& participantIdsInProcess() {
  static std::set<int> ids;
  return ids;
}

/// The participant id in a GUID prefix (Fast DDS 2.9 without DDS Security: octets 8..11, little
/// endian).
int participantIdOf(const dds::DomainParticipant& participant) {
  const auto& prefix = participant.guid().guidPrefix.value;
  return static_cast<int>(static_cast<std::uint32_t>(prefix[8]) | (static_cast<std::uint32_t>(prefix[9]) << 8) |
                          (static_cast<std::uint32_t>(prefix[10]) << 16) |
                          (static_cast<std::uint32_t>(prefix[11]) << 24));
}

/// The value of the profile's property `name` (one of `choices`, the first being the default),
/// removed from the QoS: these properties are this layer's, not Fast DDS's.
std::string takeProfileChoice(dds::DomainParticipantQos& qos, const std::string& name,
                              const std::vector<std::string>& choices, const std::string& profile) {
  auto& properties = qos.properties().properties();
  std::string value = choices.front();
  for (auto it = properties.begin(); it != properties.end();) {
    if (it->name() != name) {
      ++it;
      continue;
    }
    if (std::find(choices.begin(), choices.end(), it->value()) == choices.end()) {
      std::string expected;
      for (const std::string& choice : choices) expected += (expected.empty() ? "" : " or ") + choice;
      throw TransportError("participant profile '" + profile + "': property " + name + " = '" + it->value() +
                           "': expected " + expected);
    }
    value = it->value();
    it = properties.erase(it);
  }
  return value;
}

/// With shared memory and no participant id in the profile: a participant id whose ports no
/// crashed process left (removing first those abandoned ports no process maps any more), so that
/// every writer opens this participant's ports anew. nullopt: Fast DDS chooses, as it would alone.
std::optional<int> chooseRestartSafeId(std::uint32_t domain_id, const std::string& where) {
  auto ports = shm::scanDomainPorts(domain_id);
  shm::removeAbandonedPorts(ports);
  const std::optional<int> id = shm::restartSafeParticipantId(domain_id, ports, participantIdsInProcess());
  if (!id) {
    std::fprintf(stderr,
                 "[transport] warning: no participant id 0..%d of domain %u has shared-memory ports that no crashed "
                 "process left (%s); Fast DDS chooses, and a writer may not reach this participant for seconds\n",
                 shm::kMaxParticipantId, domain_id, where.c_str());
  }
  return id;
}

}  // namespace

std::string qosFile(const TransportConfig& config) {
  if (!config.qos_file.empty()) return config.qos_file;
  return (std::filesystem::path(config.profiles_file).parent_path() / "qos.xml").string();
}

void loadProfiles(const TransportConfig& config) {
  loadProfileFile(config.profiles_file);
  loadProfileFile(qosFile(config));
}

Participant::Participant(TransportConfig config) : config_(std::move(config)) {
  validate(config_);
  loadProfiles(config_);

  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(config_.participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw TransportError("no <participant profile_name=\"" + config_.participant_profile +
                         "\"> in DDS profiles file '" + config_.profiles_file + "'");
  }
  if (!config_.security.enabled) {
    // Security off: nobody is authenticated, so by default nothing beyond this host may reach the
    // participant (docs/security.md, "Open deployments"); the deployment widens it explicitly.
    applyOpenScope(qos, config_);
    std::fprintf(stderr,
                 "[transport] warning: DDS Security is OFF (security: open): any process %s can read every "
                 "stream and command the arms; use a secured deployment outside a developer's own machine\n",
                 config_.open_network ? "on the network (open_scope: network)" : "on this host");
  }
  if (config_.impairment.enabled) {
    impairment_counters_ = installImpairment(qos, config_.impairment);
  }
  // Profile properties of this layer (docs/transport.md): teleop.participant_id_choice
  // restart_safe | fastdds (shm_ports.hpp; fastdds only to measure the difference, bench/restart),
  // teleop.data_sharing auto (on with a shared-memory transport) | off.
  const bool restart_safe_ids = takeProfileChoice(qos, "teleop.participant_id_choice", {"restart_safe", "fastdds"},
                                                  config_.participant_profile) == "restart_safe";
  const bool data_sharing_off =
      takeProfileChoice(qos, "teleop.data_sharing", {"auto", "off"}, config_.participant_profile) == "off";
  const bool shared_memory = hasSharedMemory(qos);
  data_sharing_allowed_ = shared_memory && !data_sharing_off;
  if (config_.security.enabled) {
    checkCredentials(config_.security, config_.domain_id,
                     {topicName(topics::kMasterJointState.suffix), topicName(topics::kSlaveCartesianCommand.suffix),
                      topicName(topics::kSlaveJointState.suffix), topicName(topics::kOperatorCommand.suffix),
                      topicName(topics::kStatus.suffix), topicName(topics::kSlaveWrench.suffix),
                      topicName(topics::kMasterForce.suffix)});
    addSecurityProperties(qos, config_.security);
  }

  {
    // One participant id choice at a time in this process, and (ParticipantIdLock) on this host,
    // from the scan of /dev/shm until the participant holds its ports.
    std::lock_guard<std::mutex> ids(participantIdMutex());
    std::optional<shm::ParticipantIdLock> host_lock;
    if (shared_memory && qos.wire_protocol().participant_id < 0 && restart_safe_ids) {
      host_lock.emplace(config_.domain_id);
      if (const std::optional<int> id = chooseRestartSafeId(config_.domain_id, config_.participant_profile)) {
        qos.wire_protocol().participant_id = *id;
      }
    }
    participant_ = factory->create_participant(static_cast<dds::DomainId_t>(config_.domain_id), qos, nullptr,
                                               dds::StatusMask::none());
    if (participant_ != nullptr) {
      // The id given, or Fast DDS's own as the GUID prefix carries it (not with DDS Security,
      // whose GUID prefix is derived from the certificate: then unknown, -1).
      participant_id_ = qos.wire_protocol().participant_id >= 0 ? qos.wire_protocol().participant_id
                        : config_.security.enabled             ? -1
                                                               : participantIdOf(*participant_);
      if (participant_id_ >= 0) participantIdsInProcess().insert(participant_id_);
    }
  }
  if (participant_ == nullptr) {
    throw TransportError(
        "cannot create a DDS participant in domain " + std::to_string(config_.domain_id) + " from profile '" +
        config_.participant_profile + "' of '" + config_.profiles_file + "'" +
        (config_.security.enabled ? " with the DDS Security credentials of '" + config_.security.identity +
                                        "' (they passed the checks; see docs/security.md, troubleshooting)"
                                  : std::string()));
  }
  try {
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT, nullptr,
                                                dds::StatusMask::none());
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT, nullptr,
                                                  dds::StatusMask::none());
    // Status in the partition of the station's name: the permissions bind that partition to the
    // station's certificate, so one station cannot publish another's Status (docs/security.md).
    dds::PublisherQos status_publisher_qos = dds::PUBLISHER_QOS_DEFAULT;
    status_publisher_qos.partition().push_back(
        config_.station_name.empty() ? "unnamed" : config_.station_name.c_str());
    status_publisher_ = participant_->create_publisher(status_publisher_qos, nullptr, dds::StatusMask::none());
    dds::SubscriberQos status_subscriber_qos = dds::SUBSCRIBER_QOS_DEFAULT;
    status_subscriber_qos.partition().push_back("*");
    status_subscriber_ = participant_->create_subscriber(status_subscriber_qos, nullptr, dds::StatusMask::none());
    if (publisher_ == nullptr || subscriber_ == nullptr || status_publisher_ == nullptr ||
        status_subscriber_ == nullptr) {
      throw TransportError("cannot create the DDS publisher/subscriber of participant '" +
                           config_.participant_profile + "' in domain " +
                           std::to_string(config_.domain_id));
    }
    // Every topic of the system exists from the start, so a deployment's topic names can be
    // checked with any DDS tool before the first writer appears.
    topic(topics::kMasterJointState);
    topic(topics::kSlaveCartesianCommand);
    topic(topics::kSlaveJointState);
    topic(topics::kOperatorCommand);
    topic(topics::kStatus);
    topic(topics::kSlaveWrench);
    topic(topics::kMasterForce);
  } catch (...) {
    destroy();
    throw;
  }
}

Participant::~Participant() {
  // An endpoint still alive here would later delete its writer/reader through a dead publisher.
  assert(endpoints_.load() == 0 && "destroy every Publisher/Subscriber before its Participant");
  destroy();
}

void Participant::destroy() {
  if (participant_ == nullptr) {
    return;
  }
  // Children first: readers/writers (none if the endpoints were destroyed), publisher,
  // subscriber, topics; then the participant itself.
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  {
    std::lock_guard<std::mutex> ids(participantIdMutex());
    if (participant_id_ >= 0) participantIdsInProcess().erase(participant_id_);
  }
  participant_ = nullptr;
  publisher_ = nullptr;
  subscriber_ = nullptr;
  status_publisher_ = nullptr;
  status_subscriber_ = nullptr;
  station_status_subscribers_.clear();
  topics_.clear();
}

dds::Publisher& Participant::publisherFor(const char* suffix) {
  return std::string(suffix) == topics::kStatus.suffix ? *status_publisher_ : *publisher_;
}

dds::Subscriber& Participant::subscriberFor(const char* suffix) {
  return std::string(suffix) == topics::kStatus.suffix ? *status_subscriber_ : *subscriber_;
}

dds::Subscriber& Participant::statusSubscriberOf(const std::string& station_name) {
  if (const auto found = station_status_subscribers_.find(station_name); found != station_status_subscribers_.end()) {
    return *found->second;
  }
  dds::SubscriberQos qos = dds::SUBSCRIBER_QOS_DEFAULT;
  qos.partition().push_back(station_name.c_str());
  dds::Subscriber* subscriber = participant_->create_subscriber(qos, nullptr, dds::StatusMask::none());
  if (subscriber == nullptr) throw TransportError("cannot create a Status subscriber in partition '" + station_name + "'");
  station_status_subscribers_[station_name] = subscriber;
  return *subscriber;
}

std::string Participant::topicName(const char* suffix) const {
  return config_.topic_prefix + "/" + suffix;
}

dds::Topic& Participant::topic(const char* suffix, dds::TypeSupport type) {
  const std::string name = topicName(suffix);
  const auto found = topics_.find(name);
  if (found != topics_.end()) {
    if (found->second->get_type_name() != type.get_type_name()) {
      throw TransportError("topic '" + name + "' carries " + found->second->get_type_name() +
                           ", not " + type.get_type_name());
    }
    return *found->second;
  }
  const std::string type_name = type.get_type_name();
  // Several topics may carry one type (JointState): register it once.
  if (participant_->find_type(type_name).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw TransportError("cannot register DDS type " + type_name + " in domain " +
                         std::to_string(config_.domain_id));
  }
  dds::Topic* created =
      participant_->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT, nullptr,
                                 dds::StatusMask::none());
  if (created == nullptr) {
    throw TransportError("cannot create DDS topic '" + name + "' of type " + type_name);
  }
  topics_.emplace(name, created);
  return *created;
}

dds::DataWriterQos Participant::writerQos(const std::string& profile) const {
  dds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw TransportError("no <data_writer profile_name=\"" + profile + "\"> in DDS QoS file '" +
                         qosFile(config_) + "'");
  }
  if (!data_sharing_allowed_) {
    qos.data_sharing().off();
  }
  return qos;
}

dds::DataReaderQos Participant::readerQos(const std::string& profile) const {
  dds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw TransportError("no <data_reader profile_name=\"" + profile + "\"> in DDS QoS file '" +
                         qosFile(config_) + "'");
  }
  if (!data_sharing_allowed_) {
    qos.data_sharing().off();
  }
  return qos;
}

}  // namespace teleop::transport
