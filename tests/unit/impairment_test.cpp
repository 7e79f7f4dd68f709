// Network impairment: the decision model on its own (distributions, rates, determinism), the
// ImpairmentTransport over a fake lower transport that records what reaches it (rates, hold
// times, order, queue overflow), and two participants in one process over real UDP.
//
// Rates are checked against binomial bounds of 5 standard deviations; the measured hold times
// only against generous bounds (a 2-core machine may dispatch late, never early). The DDS tests
// use domains 206..215, one per test.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/rtps/transport/TransportDescriptorInterface.h>
#include <fastdds/rtps/transport/TransportInterface.h>
#include <fastrtps/utils/IPLocator.h>

#include "teleop/transport/impairment_params.hpp"
#include "teleop/transport/impairment_transport.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"
#include "teleop/transport/subscriber.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/transport_error.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace {

namespace rtps = eprosima::fastdds::rtps;
using namespace eprosima::fastrtps::rtps;  // the transport interface it plugs into
using namespace teleop::transport;  // the layer under test
using Clock = std::chrono::steady_clock;

/// Bound of 5 standard deviations of a binomial count of n trials with probability p.
double binomialBound(double n, double p) { return 5.0 * std::sqrt(n * p * (1.0 - p)); }

struct Moments {
  double mean = 0.0;
  double stddev = 0.0;
};

Moments moments(const std::vector<double>& values) {
  Moments m;
  m.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  double sum_sq = 0.0;
  for (const double v : values) {
    sum_sq += (v - m.mean) * (v - m.mean);
  }
  m.stddev = std::sqrt(sum_sq / static_cast<double>(values.size() - 1));
  return m;
}

std::vector<double> drawDelays(const ImpairmentParams& params, int count) {
  ImpairmentModel model(params);
  std::vector<double> delays;
  for (int i = 0; i < count; ++i) {
    const DatagramFate fate = model.next();
    for (int c = 0; c < fate.copies; ++c) {
      delays.push_back(fate.delay_ms[static_cast<std::size_t>(c)]);
    }
  }
  return delays;
}

ImpairmentParams enabled() {
  ImpairmentParams params;
  params.enabled = true;
  return params;
}

/// Enabled, every datagram held delay_ms, give or take jitter_ms.
ImpairmentParams delayed(double delay_ms, double jitter_ms = 0.0) {
  ImpairmentParams params = enabled();
  params.delay_ms = delay_ms;
  params.jitter_ms = jitter_ms;
  return params;
}

// ---------------------------------------------------------------- the model alone

TEST(ImpairmentModel, DefaultsChangeNothing) {
  ImpairmentModel model(ImpairmentParams{});
  for (int i = 0; i < 1000; ++i) {
    const DatagramFate fate = model.next();
    ASSERT_EQ(fate.copies, 1);
    ASSERT_EQ(fate.delay_ms[0], 0.0);
    ASSERT_FALSE(fate.reordered[0]);
  }
}

TEST(ImpairmentModel, UniformJitterHasTheDelayAsMeanAndTheSpreadOfAUniform) {
  ImpairmentParams params = delayed(20.0, 6.0);
  params.seed = 11;
  const int n = 20000;
  const std::vector<double> delays = drawDelays(params, n);
  ASSERT_EQ(delays.size(), static_cast<std::size_t>(n));
  const double sigma = params.jitter_ms / std::sqrt(3.0);  // of a uniform of half-width jitter
  const Moments m = moments(delays);
  EXPECT_NEAR(m.mean, params.delay_ms, 5.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(m.stddev, sigma, 0.03 * sigma);
  EXPECT_GE(*std::min_element(delays.begin(), delays.end()), 14.0);
  EXPECT_LE(*std::max_element(delays.begin(), delays.end()), 26.0);
  // Flat: each sixth of the interval holds a sixth of the draws.
  std::vector<int> bins(6, 0);
  for (const double d : delays) {
    ++bins[std::min<std::size_t>(5, static_cast<std::size_t>((d - 14.0) / 2.0))];
  }
  for (const int count : bins) {
    EXPECT_NEAR(count, n / 6.0, binomialBound(n, 1.0 / 6.0));
  }
}

TEST(ImpairmentModel, NormalJitterHasTheDelayAsMeanAndJitterAsStandardDeviation) {
  ImpairmentParams params = delayed(30.0, 5.0);
  params.jitter_distribution = JitterDistribution::kNormal;
  params.seed = 12;
  const int n = 20000;
  const std::vector<double> delays = drawDelays(params, n);
  const Moments m = moments(delays);
  EXPECT_NEAR(m.mean, params.delay_ms, 5.0 * params.jitter_ms / std::sqrt(n));
  // Clipping at 3 sigma leaves 99.75 % of the standard deviation.
  EXPECT_NEAR(m.stddev, params.jitter_ms, 0.03 * params.jitter_ms);
  EXPECT_GE(*std::min_element(delays.begin(), delays.end()), 15.0);
  EXPECT_LE(*std::max_element(delays.begin(), delays.end()), 45.0);
  // Bell-shaped, not flat: 68.3 % within one standard deviation.
  const auto within = std::count_if(delays.begin(), delays.end(), [&](double d) {
    return std::abs(d - params.delay_ms) < params.jitter_ms;
  });
  EXPECT_NEAR(static_cast<double>(within), 0.6827 * n, binomialBound(n, 0.6827));
}

TEST(ImpairmentModel, JitterLargerThanTheDelayIsClippedAtZero) {
  ImpairmentParams params = delayed(2.0, 5.0);  // uniform on [-3, 7]: 30 % of the draws fall below zero
  const int n = 20000;
  const std::vector<double> delays = drawDelays(params, n);
  EXPECT_GE(*std::min_element(delays.begin(), delays.end()), 0.0);
  const auto zeros = std::count(delays.begin(), delays.end(), 0.0);
  EXPECT_NEAR(static_cast<double>(zeros), 0.3 * n, binomialBound(n, 0.3));
}

TEST(ImpairmentModel, LossDuplicationAndReorderRatesMatchTheirProbabilities) {
  struct Case {
    double loss, duplicate, reorder;
  };
  for (const Case c : {Case{5.0, 0.0, 0.0}, Case{0.0, 10.0, 0.0}, Case{0.0, 0.0, 20.0},
                       Case{30.0, 25.0, 50.0}, Case{100.0, 50.0, 50.0}}) {
    ImpairmentParams params = enabled();
    params.delay_ms = 10.0;
    params.loss_pct = c.loss;
    params.duplicate_pct = c.duplicate;
    params.reorder_pct = c.reorder;
    params.seed = 99;
    ImpairmentModel model(params);
    const int n = 20000;
    int lost = 0, duplicated = 0, copies = 0, reordered = 0;
    for (int i = 0; i < n; ++i) {
      const DatagramFate fate = model.next();
      lost += fate.copies == 0;
      duplicated += fate.copies == 2;
      for (int k = 0; k < fate.copies; ++k) {
        ++copies;
        const auto copy = static_cast<std::size_t>(k);
        reordered += fate.reordered[copy];
        // A reordered copy skips the delay; every other copy keeps it (no jitter here).
        ASSERT_EQ(fate.delay_ms[copy], fate.reordered[copy] ? 0.0 : params.delay_ms);
      }
    }
    const double p_loss = c.loss / 100.0, p_dup = c.duplicate / 100.0;
    const double kept = n - lost;
    SCOPED_TRACE("loss " + std::to_string(c.loss) + " dup " + std::to_string(c.duplicate));
    EXPECT_NEAR(lost, n * p_loss, binomialBound(n, p_loss));
    EXPECT_NEAR(duplicated, kept * p_dup, binomialBound(kept, p_dup) + 1e-9);
    EXPECT_NEAR(reordered, copies * c.reorder / 100.0,
                binomialBound(copies, c.reorder / 100.0) + 1e-9);
  }
}

TEST(ImpairmentModel, EqualSeedsGiveEqualFatesAndOtherSeedsOthers) {
  ImpairmentParams params = delayed(15.0, 4.0);
  params.loss_pct = 10.0;
  params.duplicate_pct = 10.0;
  params.reorder_pct = 10.0;
  params.seed = 5;
  ImpairmentModel a(params), b(params);
  params.seed = 6;
  ImpairmentModel other(params);
  int differing = 0;
  for (int i = 0; i < 2000; ++i) {
    const DatagramFate fa = a.next(), fb = b.next(), fo = other.next();
    ASSERT_EQ(fa.copies, fb.copies);
    ASSERT_EQ(fa.delay_ms, fb.delay_ms);
    ASSERT_EQ(fa.reordered, fb.reordered);
    differing += fa.copies != fo.copies || fa.delay_ms != fo.delay_ms;
  }
  EXPECT_GT(differing, 1000);
}

TEST(ImpairmentParams, ValidateRejectsEachOutOfRangeField) {
  EXPECT_NO_THROW(ImpairmentParams{}.validate());
  const std::vector<std::pair<std::string, std::function<void(ImpairmentParams&)>>> bad = {
      {"delay_ms", [](ImpairmentParams& p) { p.delay_ms = -1.0; }},
      {"delay_ms", [](ImpairmentParams& p) { p.delay_ms = std::nan(""); }},
      {"delay_ms", [](ImpairmentParams& p) { p.delay_ms = 1e9; }},
      {"jitter_ms", [](ImpairmentParams& p) { p.jitter_ms = -0.5; }},
      {"jitter_ms", [](ImpairmentParams& p) { p.delay_ms = 50000; p.jitter_ms = 5000; }},
      {"loss_pct", [](ImpairmentParams& p) { p.loss_pct = 100.5; }},
      {"duplicate_pct", [](ImpairmentParams& p) { p.duplicate_pct = -3.0; }},
      {"reorder_pct", [](ImpairmentParams& p) { p.reorder_pct = 200.0; }},
      {"reorder_pct", [](ImpairmentParams& p) { p.reorder_pct = 10.0; }},  // no delay
      {"queue_capacity", [](ImpairmentParams& p) { p.queue_capacity = 0; }},
  };
  for (const auto& [field, spoil] : bad) {
    ImpairmentParams params = enabled();
    spoil(params);
    try {
      params.validate();
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("impairment." + field), std::string::npos)
          << error.what();
    }
    // The transport's set-up error, as a participant or an impairment transport raises it.
    EXPECT_THROW(checkImpairment(params), TransportError) << field;
  }
}

// ---------------------------------------------------------------- over a fake lower transport

/// What reached the lower transport: the index the test wrote into the first bytes of each
/// datagram, its destination port and when it arrived.
struct Delivery {
  std::uint32_t index;
  std::uint32_t port;
  Clock::time_point at;
};

struct Recorder {
  std::mutex mutex;
  std::vector<Delivery> deliveries;
  std::vector<std::vector<octet>> payloads;
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex);
    return deliveries.size();
  }
};

class FakeSender : public SenderResource {
 public:
  explicit FakeSender(std::shared_ptr<Recorder> recorder)
      : SenderResource(LOCATOR_KIND_UDPv4) {
    send_lambda_ = [recorder](const octet* data, std::uint32_t size, LocatorsIterator* begin,
                              LocatorsIterator* end, const Clock::time_point&) {
      const Clock::time_point now = Clock::now();
      std::uint32_t index = 0;
      std::memcpy(&index, data, sizeof(index));
      std::lock_guard<std::mutex> lock(recorder->mutex);
      for (LocatorsIterator& it = *begin; it != *end; ++it) {
        recorder->deliveries.push_back({index, (*it).port, now});
        recorder->payloads.emplace_back(data, data + size);
      }
      return true;
    };
  }
};

/// A lower transport that only has output channels: one FakeSender, reused like UDPv4 does.
class FakeLowerTransport : public rtps::TransportInterface {
 public:
  FakeLowerTransport(rtps::TransportDescriptorInterface* descriptor,
                     std::shared_ptr<Recorder> recorder)
      : TransportInterface(LOCATOR_KIND_UDPv4),
        descriptor_(descriptor),
        recorder_(std::move(recorder)) {}
  bool init(const eprosima::fastrtps::rtps::PropertyPolicy*) override { return true; }
  bool IsInputChannelOpen(const Locator_t&) const override { return false; }
  bool IsLocatorSupported(const Locator_t& l) const override { return l.kind == kind(); }
  bool is_locator_allowed(const Locator_t&) const override { return true; }
  Locator_t RemoteToMainLocal(const Locator_t& remote) const override { return remote; }
  bool OpenOutputChannel(rtps::SendResourceList& list, const Locator_t& l) override {
    if (!IsLocatorSupported(l)) {
      return false;
    }
    for (const auto& resource : list) {
      if (dynamic_cast<FakeSender*>(resource.get()) != nullptr) {
        return true;
      }
    }
    list.emplace_back(new FakeSender(recorder_));
    ++opened;
    return true;
  }
  bool OpenInputChannel(const Locator_t&, rtps::TransportReceiverInterface*,
                        std::uint32_t) override {
    return false;
  }
  bool CloseInputChannel(const Locator_t&) override { return false; }
  bool DoInputLocatorsMatch(const Locator_t& a, const Locator_t& b) const override {
    return a == b;
  }
  LocatorList_t NormalizeLocator(const Locator_t& l) override {
    LocatorList_t list;
    list.push_back(l);
    return list;
  }
  void select_locators(eprosima::fastrtps::rtps::LocatorSelector&) const override {}
  bool is_local_locator(const Locator_t&) const override { return true; }
  rtps::TransportDescriptorInterface* get_configuration() override { return descriptor_; }
  void AddDefaultOutputLocator(LocatorList_t&) override {}
  bool getDefaultMetatrafficMulticastLocators(LocatorList_t&, std::uint32_t) const override {
    return false;
  }
  bool getDefaultMetatrafficUnicastLocators(LocatorList_t&, std::uint32_t) const override {
    return false;
  }
  bool getDefaultUnicastLocators(LocatorList_t&, std::uint32_t) const override { return false; }
  bool fillMetatrafficMulticastLocator(Locator_t&, std::uint32_t) const override { return false; }
  bool fillMetatrafficUnicastLocator(Locator_t&, std::uint32_t) const override { return false; }
  bool configureInitialPeerLocator(Locator_t&, const eprosima::fastrtps::rtps::PortParameters&,
                                   std::uint32_t, LocatorList_t&) const override {
    return false;
  }
  bool fillUnicastLocator(Locator_t&, std::uint32_t) const override { return false; }
  std::uint32_t max_recv_buffer_size() const override { return 65500; }

  int opened = 0;

 private:
  rtps::TransportDescriptorInterface* descriptor_;
  std::shared_ptr<Recorder> recorder_;
};

struct FakeLowerDescriptor : public rtps::TransportDescriptorInterface {
  explicit FakeLowerDescriptor(std::shared_ptr<Recorder> r)
      : TransportDescriptorInterface(65500, 4), recorder(std::move(r)) {}
  rtps::TransportInterface* create_transport() const override {
    return new FakeLowerTransport(const_cast<FakeLowerDescriptor*>(this), recorder);
  }
  std::uint32_t min_send_buffer_size() const override { return 0; }
  std::shared_ptr<Recorder> recorder;
};

Locator_t udpLocator(std::uint32_t port) {
  Locator_t locator(LOCATOR_KIND_UDPv4, port);
  IPLocator::setIPv4(locator, 127, 0, 0, 1);
  return locator;
}

/// An ImpairmentTransport over a FakeLowerTransport, with one output channel opened the way
/// Fast DDS opens it.
class ImpairedLink {
 public:
  explicit ImpairedLink(const ImpairmentParams& params)
      : recorder(std::make_shared<Recorder>()),
        descriptor(std::make_shared<FakeLowerDescriptor>(recorder), params),
        transport(static_cast<ImpairmentTransport*>(descriptor.create_transport())) {
    if (!transport->init()) {
      throw std::runtime_error("init failed");
    }
    if (!transport->OpenOutputChannel(resources, udpLocator(7400)) || resources.size() != 1) {
      throw std::runtime_error("no output channel");
    }
  }

  /// Sends one datagram of `size` bytes (>= 4) carrying `index` to the given ports.
  bool send(std::uint32_t index, const std::vector<std::uint32_t>& ports = {7411},
            std::uint32_t size = 64) {
    std::vector<octet> data(size, static_cast<octet>(index * 7));
    std::memcpy(data.data(), &index, sizeof(index));
    std::vector<Locator_t> locators;
    for (const std::uint32_t port : ports) {
      locators.push_back(udpLocator(port));
    }
    const std::vector<Locator_t>& list = locators;
    rtps::Locators begin(list.begin()), end(list.end());
    return resources.front()->send(data.data(), size, &begin, &end,
                                   Clock::now() + std::chrono::seconds(1));
  }

  /// Waits until `count` deliveries arrived or 20 s passed (only stops a broken test).
  bool waitFor(std::size_t count) {
    const auto give_up = Clock::now() + std::chrono::seconds(20);
    while (recorder->size() < count) {
      if (Clock::now() > give_up) {
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
  }

  std::shared_ptr<Recorder> recorder;
  ImpairmentTransportDescriptor descriptor;
  std::unique_ptr<ImpairmentTransport> transport;
  rtps::SendResourceList resources;
};

/// Every copy made (offered - lost + duplicated) ends sent, refused, overflowed or discarded.
void expectEveryCopyAccountedFor(const ImpairmentStats& s) {
  EXPECT_EQ(s.offered - s.lost + s.duplicated, s.sent + s.send_failed + s.overflowed + s.discarded);
}

/// Number of pairs (i, j), i before j in arrival, with a larger index first.
int inversions(const std::vector<Delivery>& deliveries) {
  int count = 0;
  for (std::size_t j = 1; j < deliveries.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      count += deliveries[i].index > deliveries[j].index;
    }
  }
  return count;
}

TEST(ImpairmentTransport, LossReachesTheLowerTransportExactlyAsTheModelDecides) {
  ImpairmentParams params = enabled();
  params.loss_pct = 5.0;
  params.seed = 3;
  ImpairedLink link(params);
  ImpairmentModel replay(params);  // same seed, same datagram sequence: same decisions
  const std::uint32_t n = 20000;
  std::vector<std::uint32_t> expected;
  for (std::uint32_t i = 0; i < n; ++i) {
    ASSERT_TRUE(link.send(i));
    if (replay.next().copies == 1) {
      expected.push_back(i);
    }
  }
  std::vector<std::uint32_t> delivered;
  for (const Delivery& d : link.recorder->deliveries) {  // zero delay: sent on this thread
    delivered.push_back(d.index);
  }
  EXPECT_EQ(delivered, expected);
  const ImpairmentStats stats = link.transport->stats();
  EXPECT_EQ(stats.offered, n);
  EXPECT_EQ(stats.lost + stats.sent, n);
  EXPECT_EQ(stats.sent, delivered.size());
  EXPECT_EQ(stats.delayed, 0u);
  EXPECT_NEAR(static_cast<double>(stats.lost), 0.05 * n, binomialBound(n, 0.05));
}

TEST(ImpairmentTransport, DuplicatesAreExactCopiesAtTheConfiguredRate) {
  ImpairmentParams params = enabled();
  params.duplicate_pct = 10.0;
  params.seed = 4;
  ImpairedLink link(params);
  const std::uint32_t n = 20000;
  for (std::uint32_t i = 0; i < n; ++i) {
    ASSERT_TRUE(link.send(i, {7411}, 40 + i % 200));
  }
  const ImpairmentStats stats = link.transport->stats();
  const auto& deliveries = link.recorder->deliveries;
  ASSERT_EQ(deliveries.size(), n + stats.duplicated);
  EXPECT_EQ(stats.sent, deliveries.size());
  EXPECT_NEAR(static_cast<double>(stats.duplicated), 0.1 * n, binomialBound(n, 0.1));
  std::vector<int> seen(n, 0);
  for (std::size_t k = 0; k < deliveries.size(); ++k) {
    const std::uint32_t index = deliveries[k].index;
    ++seen[index];
    const auto& payload = link.recorder->payloads[k];
    ASSERT_EQ(payload.size(), 40 + index % 200);
    ASSERT_EQ(payload.back(), static_cast<octet>(index * 7));
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 2), static_cast<long>(stats.duplicated));
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 0), 0);
  expectEveryCopyAccountedFor(stats);
}

TEST(ImpairmentTransport, EveryDestinationOfAMessageIsImpairedOnItsOwn) {
  ImpairmentParams params = enabled();
  params.loss_pct = 50.0;
  ImpairedLink link(params);
  const std::uint32_t n = 2000;
  for (std::uint32_t i = 0; i < n; ++i) {
    ASSERT_TRUE(link.send(i, {7411, 7412}));
  }
  int both = 0, one = 0;
  std::vector<int> count(n, 0);
  for (const Delivery& d : link.recorder->deliveries) {
    ++count[d.index];
  }
  for (const int c : count) {
    both += c == 2;
    one += c == 1;
  }
  EXPECT_EQ(link.transport->stats().offered, 2 * n);
  // Independent halves: a quarter of the messages reach both, half reach exactly one.
  EXPECT_NEAR(both, 0.25 * n, binomialBound(n, 0.25));
  EXPECT_NEAR(one, 0.5 * n, binomialBound(n, 0.5));
}

TEST(ImpairmentTransport, HeldDatagramsLeaveNoEarlierThanTheirDelayWithItsMeanAndSpread) {
  ImpairmentParams params = delayed(30.0, 10.0);
  params.seed = 8;
  params.queue_capacity = 512;
  ImpairedLink link(params);
  ImpairmentModel replay(params);
  const std::uint32_t n = 400;
  std::vector<Clock::time_point> handed(n);
  std::vector<double> planned(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    handed[i] = Clock::now();
    ASSERT_TRUE(link.send(i));
    planned[i] = replay.next().delay_ms[0];
  }
  ASSERT_TRUE(link.waitFor(n));
  std::vector<double> measured(n, -1.0);
  for (const Delivery& d : link.recorder->deliveries) {
    measured[d.index] = std::chrono::duration<double, std::milli>(d.at - handed[d.index]).count();
  }
  std::vector<double> lateness(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    ASSERT_GE(measured[i], planned[i]) << "datagram " << i << " left early";
    lateness[i] = measured[i] - planned[i];
  }
  const Moments m = moments(measured);
  const double sigma = params.jitter_ms / std::sqrt(3.0);
  std::sort(lateness.begin(), lateness.end());
  // Generous bounds: the dispatcher may be late on a loaded machine, never early.
  EXPECT_LT(lateness[n / 2], 5.0) << "median dispatch lateness [ms]";
  EXPECT_GT(m.mean, params.delay_ms - 5.0 * sigma / std::sqrt(n));
  EXPECT_LT(m.mean, params.delay_ms + 5.0 * sigma / std::sqrt(n) + 5.0);
  EXPECT_GT(m.stddev, 0.8 * sigma);
  EXPECT_LT(m.stddev, 1.5 * sigma);
  const ImpairmentStats stats = link.transport->stats();
  EXPECT_EQ(stats.delayed, n);
  EXPECT_EQ(stats.sent, n);
}

TEST(ImpairmentTransport, OrderIsKeptWithoutJitterOrReorderAndWithPreserveOrder) {
  for (const bool with_jitter : {false, true}) {
    ImpairmentParams params = delayed(20.0, with_jitter ? 10.0 : 0.0);
    params.preserve_order = with_jitter;
    ImpairedLink link(params);
    const std::uint32_t n = 200;
    for (std::uint32_t i = 0; i < n; ++i) {
      ASSERT_TRUE(link.send(i));
    }
    ASSERT_TRUE(link.waitFor(n));
    EXPECT_EQ(inversions(link.recorder->deliveries), 0) << "jitter " << with_jitter;
    EXPECT_EQ(link.transport->stats().delayed, n);
  }
}

TEST(ImpairmentTransport, JitterAndReorderLetDatagramsOvertake) {
  struct Case {
    double jitter, reorder;
  };
  for (const Case c : {Case{10.0, 0.0}, Case{0.0, 25.0}}) {
    ImpairmentParams params = delayed(20.0, c.jitter);
    params.reorder_pct = c.reorder;
    params.seed = 21;
    ImpairedLink link(params);
    ImpairmentModel replay(params);
    std::vector<bool> reordered;
    const std::uint32_t n = 200;
    for (std::uint32_t i = 0; i < n; ++i) {
      ASSERT_TRUE(link.send(i));
      reordered.push_back(replay.next().reordered[0]);
    }
    ASSERT_TRUE(link.waitFor(n));
    const ImpairmentStats stats = link.transport->stats();
    EXPECT_GT(inversions(link.recorder->deliveries), 0) << "jitter " << c.jitter;
    EXPECT_EQ(stats.reordered + stats.delayed, n);
    expectEveryCopyAccountedFor(stats);
    if (c.reorder > 0.0) {
      EXPECT_EQ(stats.reordered,
                static_cast<std::uint64_t>(std::count(reordered.begin(), reordered.end(), true)));
      EXPECT_NEAR(static_cast<double>(stats.reordered), n * 0.25, binomialBound(n, 0.25));
      // A reordered datagram is sent at once, so the first to arrive is one of them (the held
      // ones leave 20 ms after the burst began, long after it ended).
      EXPECT_TRUE(reordered[link.recorder->deliveries.front().index]);
    } else {
      EXPECT_EQ(stats.reordered, 0u);
    }
  }
}

TEST(ImpairmentTransport, AFullQueueDropsAndCountsAndShutdownDiscardsWhatIsHeld) {
  ImpairmentParams params = enabled();
  params.delay_ms = 30000.0;  // nothing becomes due during the test
  params.queue_capacity = 8;
  auto link = std::make_unique<ImpairedLink>(params);
  for (std::uint32_t i = 0; i < 100; ++i) {
    ASSERT_TRUE(link->send(i));
  }
  ImpairmentStats stats = link->transport->stats();
  EXPECT_EQ(stats.delayed, 8u);
  EXPECT_EQ(stats.overflowed, 92u);
  EXPECT_EQ(stats.sent, 0u);
  auto counters = link->descriptor.counters;
  link->transport.reset();  // must not wait for the 30 s due times
  stats = counters->snapshot();
  EXPECT_EQ(stats.discarded, 8u);
  EXPECT_EQ(stats.sent, 0u);
  expectEveryCopyAccountedFor(stats);
  EXPECT_EQ(link->recorder->size(), 0u);
}

TEST(ImpairmentTransport, OutputChannelsOfTheLowerTransportAreOpenedOnceAndWrappedOncePerList) {
  ImpairmentParams params = enabled();
  ImpairedLink link(params);
  // Fast DDS opens a channel for every locator it learns: the lower socket must be reused.
  for (std::uint32_t port = 7500; port < 7510; ++port) {
    EXPECT_TRUE(link.transport->OpenOutputChannel(link.resources, udpLocator(port)));
  }
  EXPECT_EQ(link.resources.size(), 1u);
  rtps::SendResourceList other;
  EXPECT_TRUE(link.transport->OpenOutputChannel(other, udpLocator(7400)));
  EXPECT_EQ(other.size(), 1u);
  ASSERT_TRUE(link.send(1));
  EXPECT_EQ(link.recorder->size(), 1u);
}

// ---------------------------------------------------------------- two participants over UDP

const std::string kProfiles = std::string(TELEOP_SOURCE_DIR) + "/config/dds/profiles.xml";
namespace topics = teleop::transport::topics;
namespace msg = teleop::msg;

TransportConfig participantConfig(std::uint32_t domain, const std::string& profile,
                                  const ImpairmentParams& impairment = ImpairmentParams{}) {
  TransportConfig config;
  config.domain_id = domain;
  config.profiles_file = kProfiles;
  config.participant_profile = profile;
  config.topic_prefix = "impairment_test";
  config.impairment = impairment;
  return config;
}

/// Publishes JointState every 5 ms from `from` until `wanted` samples reached `to` (or 20 s
/// passed) and returns their one-way latencies [ms]: take time minus publish_time_ns.
std::vector<double> oneWayLatenciesMs(Participant& from, Participant& to, std::size_t wanted) {
  Publisher<msg::JointState> publisher(from, topics::kMasterJointState);
  Subscriber<msg::JointState> subscriber(to, topics::kMasterJointState);
  std::vector<double> latencies;
  msg::JointState sample;
  sample.station_id("impaired");
  sample.position({0.1, 0.2, 0.3});
  const auto give_up = Clock::now() + std::chrono::seconds(20);
  std::uint64_t sequence = 0;
  auto next_write = Clock::now();
  while (latencies.size() < wanted && Clock::now() < give_up) {
    if (Clock::now() >= next_write) {
      sample.sequence_number(++sequence);
      sample.publish_time_ns(teleop::transport::wallClockNs());
      EXPECT_TRUE(publisher.write(sample));
      next_write += std::chrono::milliseconds(5);
    }
    msg::JointState received;
    while (subscriber.take(received)) {
      const auto now_ns = teleop::transport::wallClockNs();
      latencies.push_back(static_cast<double>(now_ns - received.publish_time_ns()) * 1e-6);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return latencies;
}

/// A sender with `impairment` and an unimpaired receiver on one domain, with the same profile.
struct ParticipantPair {
  ParticipantPair(std::uint32_t domain, const std::string& profile, const ImpairmentParams& impairment)
      : sender(participantConfig(domain, profile, impairment)),
        receiver(participantConfig(domain, profile)) {}
  /// oneWayLatenciesMs from the sender to the receiver.
  std::vector<double> latenciesMs(std::size_t wanted) { return oneWayLatenciesMs(sender, receiver, wanted); }

  Participant sender;
  Participant receiver;
};

void expectLatencyWithin(const std::vector<double>& latencies, double low_ms, double high_ms) {
  ASSERT_GE(latencies.size(), 40u) << "samples did not arrive through the impaired link";
  std::vector<double> sorted = latencies;
  std::sort(sorted.begin(), sorted.end());
  std::printf("one-way latency [ms]: min %.2f median %.2f max %.2f over %zu samples\n",
              sorted.front(), sorted[sorted.size() / 2], sorted.back(), sorted.size());
  EXPECT_GE(sorted.front(), low_ms);
  EXPECT_LT(sorted[sorted.size() / 2], high_ms) << "median one-way latency [ms]";
  // Generous for the single worst sample: a 2-core machine can stall a thread for a while.
  EXPECT_LT(sorted.back(), high_ms + 200.0);
}

TEST(ImpairedParticipants, A50MsDelayShowsInTheOneWayLatency) {
  ParticipantPair participants(206, "teleop_participant_udp", delayed(50.0));
  EXPECT_TRUE(participants.sender.impaired());
  EXPECT_FALSE(participants.receiver.impaired());
  // Slack 20 ms (ASSUMPTION: the unimpaired path takes well under 1 ms here, see
  // toolchain-notes; the rest is polling and scheduling).
  expectLatencyWithin(participants.latenciesMs(50), 50.0, 50.0 + 20.0);
  const ImpairmentStats stats = participants.sender.impairmentStats();
  EXPECT_GT(stats.delayed, 0u);
  EXPECT_EQ(stats.lost, 0u);
}

TEST(ImpairedParticipants, JitteredDelayStaysWithinItsBounds) {
  ImpairmentParams impairment = delayed(60.0);
  impairment.jitter_ms = 10.0;
  impairment.seed = 77;
  ParticipantPair participants(207, "teleop_participant_udp", impairment);
  expectLatencyWithin(participants.latenciesMs(50), 60.0 - 10.0, 60.0 + 10.0 + 20.0);
}

TEST(ImpairedParticipants, ImpairmentTakesSharedMemoryAndDataSharingOutOfAnShmProfile) {
  // teleop_participant has the builtin transports (shared memory included).
  ParticipantPair participants(208, "teleop_participant", delayed(30.0));
  EXPECT_FALSE(participants.sender.dataSharingAllowed());
  EXPECT_TRUE(participants.receiver.dataSharingAllowed());
  // Had shared memory or data-sharing carried the samples, they would arrive in microseconds.
  expectLatencyWithin(participants.latenciesMs(40), 30.0, 30.0 + 20.0);
}

TEST(ImpairedParticipants, WithFullLossNothingArrives) {
  ImpairmentParams impairment = enabled();
  impairment.loss_pct = 100.0;
  ParticipantPair participants(209, "teleop_participant_udp", impairment);
  Publisher<msg::JointState> publisher(participants.sender, topics::kMasterJointState);
  Subscriber<msg::JointState> subscriber(participants.receiver, topics::kMasterJointState);
  msg::JointState sample;
  sample.position({0.5});
  // 300 writes over about 1.5 s: far longer than discovery and delivery take unimpaired
  // (the tests above see samples within a few hundred ms).
  for (int i = 0; i < 300; ++i) {
    EXPECT_TRUE(publisher.write(sample));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  msg::JointState received;
  EXPECT_FALSE(subscriber.take(received));
  EXPECT_EQ(subscriber.receivedCount(), 0u);
  const ImpairmentStats stats = participants.sender.impairmentStats();
  EXPECT_GT(stats.offered, 0u);  // discovery at least was sent, and every datagram lost
  EXPECT_EQ(stats.lost, stats.offered);
  EXPECT_EQ(stats.sent, 0u);
}

TEST(ImpairedParticipants, InvalidImpairmentIsASetUpError) {
  ImpairmentParams impairment = enabled();
  impairment.loss_pct = 150.0;
  try {
    Participant participant(participantConfig(210, "teleop_participant_udp", impairment));
    ADD_FAILURE() << "accepted loss_pct 150";
  } catch (const TransportError& error) {
    EXPECT_NE(std::string(error.what()).find("impairment.loss_pct"), std::string::npos);
  }
}

// ---------------------------------------------------------------- netem probe

TEST(NetemProbe, LeavesTheHostLoopbackUntouched) {
  const bool available = teleop::transport::netemAvailable();
  std::printf("netem available: %s\n", available ? "yes" : "no");
  // The probe works in a throw-away namespace: the host's loopback never gets a netem qdisc.
  FILE* pipe = popen("tc qdisc show dev lo 2>/dev/null", "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[256];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) {
    output += buffer;
  }
  pclose(pipe);
  EXPECT_EQ(output.find("netem"), std::string::npos) << output;
}

}  // namespace
