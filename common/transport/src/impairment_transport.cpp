#include "teleop/transport/impairment_transport.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "teleop/transport/transport_error.hpp"

namespace teleop::transport {

namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::LocatorList_t;
using eprosima::fastrtps::rtps::LocatorsIterator;
using eprosima::fastrtps::rtps::octet;
using eprosima::fastrtps::rtps::SenderResource;

namespace {

constexpr double kPi = 3.14159265358979323846;
// The normal jitter is clipped at +-3 standard deviations (ImpairmentParams::kNormal).
constexpr double kNormalClip = 3.0;

/// Iterates over one locator, so each destination of a message is impaired (and handed to the
/// lower transport) on its own.
class SingleLocatorIterator : public LocatorsIterator {
 public:
  explicit SingleLocatorIterator(const Locator_t* at) : at_(at) {}
  LocatorsIterator& operator++() override {
    ++at_;
    return *this;
  }
  bool operator==(const LocatorsIterator& other) const override {
    return at_ == static_cast<const SingleLocatorIterator&>(other).at_;
  }
  bool operator!=(const LocatorsIterator& other) const override { return !(*this == other); }
  const Locator_t& operator*() const override { return *at_; }

 private:
  const Locator_t* at_;
};

/// What Fast DDS holds for each output socket of the lower transport: sending through it goes
/// through ImpairmentTransport::send(). The lower resource itself is owned by the transport, so
/// datagrams still held after the participant has dropped this wrapper can still be sent.
class ImpairingSenderResource : public SenderResource {
 public:
  ImpairingSenderResource(ImpairmentTransport& transport, SenderResource* lower)
      : SenderResource(transport.kind()), lower_(lower) {
    clean_up = [] {};  // the transport closes the lower resource when it is destroyed
    send_lambda_ = [this, &transport](const octet* data, std::uint32_t size,
                                      LocatorsIterator* begin, LocatorsIterator* end,
                                      const std::chrono::steady_clock::time_point& timeout) {
      return transport.send(lower_, data, size, begin, end, timeout);
    };
  }

  void add_locators_to_list(LocatorList_t& locators) const override {
    lower_->add_locators_to_list(locators);
  }

  SenderResource* lower() const { return lower_; }

 private:
  SenderResource* lower_;
};

}  // namespace

// ------------------------------------------------------------------------------ counters

ImpairmentStats ImpairmentCounters::snapshot() const {
  ImpairmentStats stats;
  stats.offered = offered.load();
  stats.sent = sent.load();
  stats.lost = lost.load();
  stats.duplicated = duplicated.load();
  stats.delayed = delayed.load();
  stats.reordered = reordered.load();
  stats.overflowed = overflowed.load();
  stats.send_failed = send_failed.load();
  stats.discarded = discarded.load();
  return stats;
}

// ------------------------------------------------------------------------------ model

void checkImpairment(const ImpairmentParams& params) {
  try {
    params.validate();
  } catch (const std::invalid_argument& e) {
    throw TransportError(e.what());
  }
}

ImpairmentModel::ImpairmentModel(const ImpairmentParams& params)
    : params_(params), rng_(params.seed) {
  checkImpairment(params_);
}

double ImpairmentModel::uniform01() {
  // 53 random bits -> [0, 1), independent of the standard library's distributions.
  return static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0);
}

double ImpairmentModel::standardNormal() {
  const double u1 = 1.0 - uniform01();  // (0, 1]: log() stays finite
  const double u2 = uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

bool ImpairmentModel::chance(double pct) {
  if (pct <= 0.0) {
    return false;
  }
  return uniform01() * 100.0 < pct;
}

double ImpairmentModel::drawDelayMs() {
  double delay = params_.delay_ms;
  if (params_.jitter_ms > 0.0) {
    if (params_.jitter_distribution == JitterDistribution::kNormal) {
      delay += params_.jitter_ms * std::clamp(standardNormal(), -kNormalClip, kNormalClip);
    } else {
      delay += params_.jitter_ms * (2.0 * uniform01() - 1.0);
    }
  }
  return std::max(delay, 0.0);  // jitter larger than the delay cannot send into the past
}

DatagramFate ImpairmentModel::next() {
  DatagramFate fate;
  if (chance(params_.loss_pct)) {
    fate.copies = 0;
    return fate;
  }
  fate.copies = chance(params_.duplicate_pct) ? 2 : 1;
  for (int i = 0; i < fate.copies; ++i) {
    const auto copy = static_cast<std::size_t>(i);
    fate.reordered[copy] = chance(params_.reorder_pct);
    fate.delay_ms[copy] = fate.reordered[copy] ? 0.0 : drawDelayMs();
  }
  return fate;
}

// ------------------------------------------------------------------------------ descriptor

ImpairmentTransportDescriptor::ImpairmentTransportDescriptor(
    std::shared_ptr<rtps::TransportDescriptorInterface> lower, const ImpairmentParams& impairment)
    : ChainingTransportDescriptor(std::move(lower)), params(impairment) {
  if (!low_level_descriptor) {
    throw TransportError("impairment transport needs a lower transport descriptor");
  }
  checkImpairment(params);
}

rtps::TransportInterface* ImpairmentTransportDescriptor::create_transport() const {
  return new ImpairmentTransport(*this);
}

// ------------------------------------------------------------------------------ transport

ImpairmentTransport::ImpairmentTransport(const ImpairmentTransportDescriptor& descriptor)
    : ChainingTransport(descriptor),
      descriptor_(descriptor),
      counters_(descriptor.counters ? descriptor.counters : std::make_shared<ImpairmentCounters>()),
      slot_bytes_(descriptor.low_level_descriptor->max_message_size()),
      model_(descriptor.params) {
  const std::uint32_t capacity = descriptor.params.queue_capacity;
  // new octet[] leaves the bytes uninitialised: pages are only touched when a slot is used.
  payload_.reset(new octet[static_cast<std::size_t>(capacity) * slot_bytes_]);
  slots_.resize(capacity);
  free_slots_.reserve(capacity);
  heap_.reserve(capacity);
  for (std::uint32_t i = 0; i < capacity; ++i) {
    slots_[i].data = payload_.get() + static_cast<std::size_t>(i) * slot_bytes_;
    free_slots_.push_back(capacity - 1 - i);
  }
}

ImpairmentTransport::~ImpairmentTransport() {
  stopDispatcher();
  // The lower sockets close here, while the lower transport (a base-class member) still lives.
  std::lock_guard<std::mutex> lock(output_mutex_);
  lower_resources_.clear();
}

bool ImpairmentTransport::init(const eprosima::fastrtps::rtps::PropertyPolicy* properties) {
  if (!low_level_transport_->init(properties)) {
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!dispatcher_.joinable() && !stopping_) {
    dispatcher_ = std::thread([this] { dispatchLoop(); });
  }
  return true;
}

bool ImpairmentTransport::OpenOutputChannel(rtps::SendResourceList& sender_resource_list,
                                            const Locator& locator) {
  std::lock_guard<std::mutex> lock(output_mutex_);
  // Into our own list, so the lower transport sees its own resources and reuses them.
  const bool opened = low_level_transport_->OpenOutputChannel(lower_resources_, locator);
  for (const auto& lower : lower_resources_) {
    const bool wrapped = std::any_of(
        sender_resource_list.begin(), sender_resource_list.end(), [&](const auto& resource) {
          const auto* ours = dynamic_cast<const ImpairingSenderResource*>(resource.get());
          return ours != nullptr && ours->lower() == lower.get();
        });
    if (!wrapped) {
      sender_resource_list.emplace_back(new ImpairingSenderResource(*this, lower.get()));
    }
  }
  return opened;
}

void ImpairmentTransport::shutdown() {
  stopDispatcher();
  low_level_transport_->shutdown();
}

bool ImpairmentTransport::send(SenderResource* low_sender_resource, const octet* send_buffer,
                               std::uint32_t send_buffer_size,
                               LocatorsIterator* destination_locators_begin,
                               LocatorsIterator* destination_locators_end,
                               const std::chrono::steady_clock::time_point& timeout) {
  const Clock::time_point now = Clock::now();
  const Clock::duration send_timeout = std::max(Clock::duration::zero(), timeout - now);
  bool all_ok = true;
  LocatorsIterator& it = *destination_locators_begin;
  while (it != *destination_locators_end) {
    const Locator destination = *it;
    ++it;
    if (!low_level_transport_->IsLocatorSupported(destination)) {
      continue;  // another transport's locator: not a datagram of ours
    }
    counters_->offered.fetch_add(1, std::memory_order_relaxed);
    std::array<bool, 2> send_inline{false, false};
    DatagramFate fate;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      fate = model_.next();
      if (fate.copies == 0) {
        counters_->lost.fetch_add(1, std::memory_order_relaxed);
        continue;  // a lost datagram is a successful send as far as the caller can tell
      }
      if (fate.copies == 2) {
        counters_->duplicated.fetch_add(1, std::memory_order_relaxed);
      }
      for (std::size_t copy = 0; copy < static_cast<std::size_t>(fate.copies); ++copy) {
        Clock::time_point due = now;
        if (fate.reordered[copy]) {
          counters_->reordered.fetch_add(1, std::memory_order_relaxed);
        } else {
          due += std::chrono::duration_cast<Clock::duration>(
              std::chrono::duration<double, std::milli>(fate.delay_ms[copy]));
          if (model_.params().preserve_order) {
            due = std::max(due, latest_due_);
          }
          latest_due_ = std::max(latest_due_, due);
        }
        if (due <= now) {
          send_inline[copy] = true;
        } else if (stopping_) {
          counters_->discarded.fetch_add(1, std::memory_order_relaxed);
        } else if (!hold(low_sender_resource, send_buffer, send_buffer_size, destination, due,
                         send_timeout)) {
          all_ok = false;
        }
      }
    }
    for (std::size_t copy = 0; copy < 2; ++copy) {
      if (send_inline[copy]) {
        all_ok &= sendNow(low_sender_resource, send_buffer, send_buffer_size, destination, timeout);
      }
    }
  }
  return all_ok;
}

void ImpairmentTransport::receive(rtps::TransportReceiverInterface* next_receiver,
                                  const octet* receive_buffer, std::uint32_t receive_buffer_size,
                                  const Locator& local_locator, const Locator& remote_locator) {
  // Impairment acts on the sending side only (see the class comment).
  next_receiver->OnDataReceived(receive_buffer, receive_buffer_size, local_locator,
                                remote_locator);
}

bool ImpairmentTransport::sendNow(SenderResource* lower, const octet* data, std::uint32_t size,
                                  const Locator& destination, const Clock::time_point& timeout) {
  SingleLocatorIterator begin(&destination);
  SingleLocatorIterator end(&destination + 1);
  const bool ok = lower->send(data, size, &begin, &end, timeout);
  (ok ? counters_->sent : counters_->send_failed).fetch_add(1, std::memory_order_relaxed);
  return ok;
}

bool ImpairmentTransport::slotLater(std::uint32_t a, std::uint32_t b) const {
  const Slot& slot_a = slots_[a];
  const Slot& slot_b = slots_[b];
  return slot_a.due != slot_b.due ? slot_a.due > slot_b.due : slot_a.order > slot_b.order;
}

bool ImpairmentTransport::hold(SenderResource* lower, const octet* data, std::uint32_t size,
                               const Locator& destination, Clock::time_point due,
                               Clock::duration send_timeout) {
  if (size > slot_bytes_) {  // Fast DDS never sends more than the lower maximum message size
    counters_->send_failed.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  if (free_slots_.empty()) {
    counters_->overflowed.fetch_add(1, std::memory_order_relaxed);
    return true;  // dropped like a full router queue would, not an error of the caller
  }
  const std::uint32_t index = free_slots_.back();
  free_slots_.pop_back();
  Slot& slot = slots_[index];
  std::memcpy(slot.data, data, size);
  slot.size = size;
  slot.lower = lower;
  slot.destination = destination;
  slot.due = due;
  slot.order = next_order_++;
  slot.send_timeout = send_timeout;
  heap_.push_back(index);
  const auto later = [this](std::uint32_t a, std::uint32_t b) { return slotLater(a, b); };
  std::push_heap(heap_.begin(), heap_.end(), later);
  counters_->delayed.fetch_add(1, std::memory_order_relaxed);
  if (heap_.front() == index) {
    wake_.notify_one();  // a new earliest due time
  }
  return true;
}

void ImpairmentTransport::dispatchLoop() {
  const auto later = [this](std::uint32_t a, std::uint32_t b) { return slotLater(a, b); };
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    if (heap_.empty()) {
      wake_.wait(lock);
      continue;
    }
    const Clock::time_point due = slots_[heap_.front()].due;
    if (Clock::now() < due) {
      wake_.wait_until(lock, due);
      continue;
    }
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const std::uint32_t index = heap_.back();
    heap_.pop_back();
    // The slot is in neither the heap nor the free list: nobody else touches it meanwhile.
    const Slot& slot = slots_[index];
    lock.unlock();
    sendNow(slot.lower, slot.data, slot.size, slot.destination, Clock::now() + slot.send_timeout);
    lock.lock();
    free_slots_.push_back(index);
  }
}

void ImpairmentTransport::stopDispatcher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!stopping_) {
      stopping_ = true;
      counters_->discarded.fetch_add(heap_.size(), std::memory_order_relaxed);
      for (const std::uint32_t index : heap_) {
        free_slots_.push_back(index);
      }
      heap_.clear();
    }
  }
  wake_.notify_all();
  if (dispatcher_.joinable()) {
    dispatcher_.join();
  }
}

// ------------------------------------------------------------------------------ netem probe

bool netemAvailable() {
  // A new network namespace has its own loopback, so adding a qdisc there changes nothing
  // outside; the namespace disappears with the shell.
  const int status = std::system(
      "unshare --net sh -c 'ip link set lo up && tc qdisc add dev lo root netem delay 1ms' "
      ">/dev/null 2>&1");
  return status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace teleop::transport
