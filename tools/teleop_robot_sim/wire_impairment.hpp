#pragma once
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace teleop::robot_sim {

/// What the robot process does to the datagrams it sends, to test the wire driver against a bad
/// link: each with its probability, seeded (repeatable). Pure but for the random engine.
struct ImpairmentSettings {
  double loss = 0.0;       ///< dropped
  double duplicate = 0.0;  ///< sent twice
  double reorder = 0.0;    ///< held back and sent after the next one
  double corrupt = 0.0;    ///< one byte flipped
  double late = 0.0;       ///< sent late_ms later (after the ones sent meanwhile)
  double late_ms = 20.0;
  std::uint32_t seed = 1;
  /// "loss=0.1,duplicate=0.05,reorder=0.05,corrupt=0.02,late=0.05,late_ms=30,seed=7"; "" none.
  /// Throws std::invalid_argument naming the item for anything else (a probability outside
  /// [0, 1], late_ms outside [0, 10000]).
  static ImpairmentSettings parse(const std::string& text);
  bool any() const { return loss > 0 || duplicate > 0 || reorder > 0 || corrupt > 0 || late > 0; }
};

class WireImpairment {
 public:
  explicit WireImpairment(const ImpairmentSettings& settings);
  /// The datagrams to send at `now_ns` for `datagram` (none, it, it twice, a held one and it, the
  /// late ones now due, ...). The returned list is reused: valid until the next call.
  const std::vector<std::vector<std::uint8_t>>& apply(const std::uint8_t* datagram, std::size_t size,
                                                      std::int64_t now_ns);

  std::uint64_t lost() const { return lost_; }
  std::uint64_t duplicated() const { return duplicated_; }
  std::uint64_t reordered() const { return reordered_; }
  std::uint64_t corrupted() const { return corrupted_; }
  std::uint64_t delayed() const { return delayed_; }

 private:
  bool chance(double p) { return p > 0 && uniform_(engine_) < p; }

  ImpairmentSettings settings_;
  std::mt19937 engine_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::vector<std::vector<std::uint8_t>> out_;
  std::vector<std::uint8_t> held_;
  bool holding_ = false;
  std::vector<std::pair<std::int64_t, std::vector<std::uint8_t>>> late_;  ///< (due, datagram), in due order
  std::uint64_t lost_ = 0, duplicated_ = 0, reordered_ = 0, corrupted_ = 0, delayed_ = 0;
};

}  // namespace teleop::robot_sim
