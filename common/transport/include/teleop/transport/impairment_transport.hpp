#pragma once
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>

#include "teleop/transport/impairment_params.hpp"

namespace teleop::transport {

/// Counts of an ImpairmentTransport since it was created. One "datagram" is one RTPS message
/// handed to one output socket for one destination locator (a message sent to three locators is
/// three datagrams, each impaired on its own).
struct ImpairmentStats {
  std::uint64_t offered = 0;     ///< datagrams handed to the impairment by Fast DDS
  std::uint64_t sent = 0;        ///< copies passed to the lower transport (includes duplicates)
  std::uint64_t lost = 0;        ///< dropped by loss_pct
  std::uint64_t duplicated = 0;  ///< extra copies made by duplicate_pct
  std::uint64_t delayed = 0;     ///< copies held in the queue (delay > 0)
  std::uint64_t reordered = 0;   ///< copies that skipped the delay by reorder_pct
  std::uint64_t overflowed = 0;  ///< copies dropped because every queue slot was taken
  std::uint64_t send_failed = 0; ///< copies the lower transport refused
  std::uint64_t discarded = 0;   ///< copies still held when the transport shut down
};

/// Thread-safe counters behind ImpairmentStats, shared by a descriptor and the transports made
/// from it so that the owner of the descriptor can read them.
class ImpairmentCounters {
 public:
  ImpairmentStats snapshot() const;

  std::atomic<std::uint64_t> offered{0}, sent{0}, lost{0}, duplicated{0}, delayed{0},
      reordered{0}, overflowed{0}, send_failed{0}, discarded{0};
};

/// What happens to one datagram: `copies` (0 = lost, 1, or 2 = duplicated) copies, copy i held
/// for delay_ms[i] [ms] (>= 0); reordered[i] means copy i skipped the delay.
struct DatagramFate {
  int copies = 1;
  std::array<double, 2> delay_ms{0.0, 0.0};
  std::array<bool, 2> reordered{false, false};
};

/// The random decisions of the impairment, apart from any transport: a seeded generator that
/// draws the fate of one datagram after the other (rules in ImpairmentParams). Deterministic:
/// two models with equal params give equal sequences of fates, on every platform (the uniform
/// and normal variates are computed here from std::mt19937_64, whose output the standard fixes).
/// Not thread-safe; next() does not allocate.
/// params.validate(), its complaint as a TransportError (the transport layer's set-up error).
void checkImpairment(const ImpairmentParams& params);

class ImpairmentModel {
 public:
  /// Validates `params` (throws TransportError); `enabled` is not looked at.
  explicit ImpairmentModel(const ImpairmentParams& params);

  DatagramFate next();

  const ImpairmentParams& params() const { return params_; }

 private:
  double uniform01();         // [0, 1)
  double standardNormal();    // Box-Muller, one variate per call
  bool chance(double pct);    // true with probability pct / 100; draws nothing when pct is 0
  double drawDelayMs();

  ImpairmentParams params_;
  std::mt19937_64 rng_;
};

/// Fast DDS descriptor of an ImpairmentTransport over `lower` (normally a
/// UDPv4TransportDescriptor). Put it alone in DomainParticipantQos::transport().user_transports
/// with use_builtin_transports = false.
struct ImpairmentTransportDescriptor : public eprosima::fastdds::rtps::ChainingTransportDescriptor {
  /// Validates `impairment` (throws TransportError).
  ImpairmentTransportDescriptor(
      std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> lower,
      const ImpairmentParams& impairment);

  eprosima::fastdds::rtps::TransportInterface* create_transport() const override;

  ImpairmentParams params;
  /// Shared with every transport created from this descriptor.
  std::shared_ptr<ImpairmentCounters> counters = std::make_shared<ImpairmentCounters>();
};

/// A Fast DDS ChainingTransport that impairs every datagram it sends (delay, jitter, loss,
/// duplication, reordering; see ImpairmentParams) and passes received datagrams on untouched.
///
/// Sending side only: a participant with impairment delays what it sends, so a link impaired in
/// both directions needs impairment on both ends (docs/impairment.md says why).
///
/// Datagrams with zero delay go to the lower transport on the caller's thread. Delayed copies are
/// copied into a preallocated slot (queue_capacity slots of the lower transport's maximum message
/// size) and sent by one dispatcher thread at their due time, earliest first (equal due times in
/// the order handed over). No heap allocation per datagram. Output sockets of the lower transport
/// are owned here, so a held datagram never outlives its socket; whatever is still held at
/// shutdown is discarded and counted.
class ImpairmentTransport : public eprosima::fastdds::rtps::ChainingTransport {
 public:
  using Locator = eprosima::fastrtps::rtps::Locator_t;
  using SenderResource = eprosima::fastrtps::rtps::SenderResource;
  using LocatorsIterator = eprosima::fastrtps::rtps::LocatorsIterator;
  using octet = eprosima::fastrtps::rtps::octet;

  explicit ImpairmentTransport(const ImpairmentTransportDescriptor& descriptor);
  ~ImpairmentTransport() override;

  /// Initialises the lower transport and starts the dispatcher thread.
  bool init(const eprosima::fastrtps::rtps::PropertyPolicy* properties = nullptr) override;
  /// Opens the lower transport's output channel into a list owned here and hands Fast DDS one
  /// impairing sender resource per lower one.
  bool OpenOutputChannel(eprosima::fastdds::rtps::SendResourceList& sender_resource_list,
                         const Locator& locator) override;
  eprosima::fastdds::rtps::TransportDescriptorInterface* get_configuration() override {
    return &descriptor_;
  }
  /// Stops the dispatcher (held datagrams are discarded) and shuts the lower transport down.
  void shutdown() override;

  bool send(SenderResource* low_sender_resource, const octet* send_buffer,
            std::uint32_t send_buffer_size, LocatorsIterator* destination_locators_begin,
            LocatorsIterator* destination_locators_end,
            const std::chrono::steady_clock::time_point& timeout) override;
  void receive(eprosima::fastdds::rtps::TransportReceiverInterface* next_receiver,
               const octet* receive_buffer, std::uint32_t receive_buffer_size,
               const Locator& local_locator, const Locator& remote_locator) override;

  ImpairmentStats stats() const { return counters_->snapshot(); }

 private:
  using Clock = std::chrono::steady_clock;

  struct Slot {
    Clock::time_point due;
    std::uint64_t order = 0;         // tie-break: equal due times leave in hand-over order
    Clock::duration send_timeout{};  // what was left of the caller's blocking budget
    SenderResource* lower = nullptr;
    Locator destination;
    std::uint32_t size = 0;
    octet* data = nullptr;           // into payload_, slot_bytes_ long
  };

  bool sendNow(SenderResource* lower, const octet* data, std::uint32_t size,
               const Locator& destination, const Clock::time_point& timeout);
  /// Copies the datagram into a free slot due at `due`; false (and counted) when none is free.
  bool hold(SenderResource* lower, const octet* data, std::uint32_t size,
            const Locator& destination, Clock::time_point due, Clock::duration send_timeout);
  void dispatchLoop();
  void stopDispatcher();
  bool slotLater(std::uint32_t a, std::uint32_t b) const;

  ImpairmentTransportDescriptor descriptor_;
  std::shared_ptr<ImpairmentCounters> counters_;
  const std::uint32_t slot_bytes_;

  std::mutex mutex_;  // guards model_, the slots and the heap, stopping_, latest_due_
  std::condition_variable wake_;
  ImpairmentModel model_;
  std::unique_ptr<octet[]> payload_;  // capacity x slot_bytes_, not initialised
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_slots_;  // stack of free slot indices
  std::vector<std::uint32_t> heap_;        // held slot indices, earliest due on top
  std::uint64_t next_order_ = 0;
  Clock::time_point latest_due_{};
  bool stopping_ = false;
  std::thread dispatcher_;

  std::mutex output_mutex_;  // guards lower_resources_
  eprosima::fastdds::rtps::SendResourceList lower_resources_;
};

/// True when `tc qdisc add ... netem` works on this machine, probed in a throw-away network
/// namespace (`unshare --net`, needs root) so no real interface is touched. False when netem,
/// tc, unshare or the privilege is missing. Runs processes: set-up only.
bool netemAvailable();

}  // namespace teleop::transport
