#include "wire_impairment.hpp"

#include <sstream>
#include <stdexcept>

namespace teleop::robot_sim {

ImpairmentSettings ImpairmentSettings::parse(const std::string& text) {
  ImpairmentSettings s;
  std::stringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : item.substr(eq + 1);
    std::size_t used = 0;
    double number = 0;
    try {
      number = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size())
      throw std::invalid_argument("--impair: '" + item + "': expected KEY=NUMBER");
    if (key == "seed") {
      s.seed = static_cast<std::uint32_t>(number);
      continue;
    }
    if (key == "late_ms") {
      if (!(number >= 0 && number <= 10000)) throw std::invalid_argument("--impair: '" + item + "': late_ms in [0, 10000]");
      s.late_ms = number;
      continue;
    }
    if (!(number >= 0 && number <= 1)) throw std::invalid_argument("--impair: '" + item + "': a probability in [0, 1]");
    if (key == "loss") s.loss = number;
    else if (key == "duplicate") s.duplicate = number;
    else if (key == "reorder") s.reorder = number;
    else if (key == "corrupt") s.corrupt = number;
    else if (key == "late") s.late = number;
    else throw std::invalid_argument("--impair: unknown '" + key + "' (loss, duplicate, reorder, corrupt, late, late_ms, seed)");
  }
  return s;
}

WireImpairment::WireImpairment(const ImpairmentSettings& settings) : settings_(settings), engine_(settings.seed) {
  out_.reserve(4);
}

const std::vector<std::vector<std::uint8_t>>& WireImpairment::apply(const std::uint8_t* datagram, std::size_t size,
                                                                    std::int64_t now_ns) {
  out_.clear();
  // The late ones now due go first (they were meant for earlier).
  std::size_t due = 0;
  while (due < late_.size() && late_[due].first <= now_ns) out_.push_back(std::move(late_[due++].second));
  late_.erase(late_.begin(), late_.begin() + static_cast<std::ptrdiff_t>(due));
  if (chance(settings_.loss)) {
    ++lost_;
    return out_;
  }
  std::vector<std::uint8_t> packet(datagram, datagram + size);
  if (chance(settings_.corrupt)) {
    packet[static_cast<std::size_t>(uniform_(engine_) * static_cast<double>(size)) % size] ^= 0x40;
    ++corrupted_;
  }
  if (chance(settings_.late)) {
    late_.emplace_back(now_ns + static_cast<std::int64_t>(settings_.late_ms * 1e6), packet);
    ++delayed_;
    return out_;
  }
  if (!holding_ && chance(settings_.reorder)) {
    held_ = packet;  // goes out after the next one
    holding_ = true;
    ++reordered_;
    return out_;
  }
  out_.push_back(packet);
  if (chance(settings_.duplicate)) {
    out_.push_back(packet);
    ++duplicated_;
  }
  if (holding_) {
    out_.push_back(held_);
    holding_ = false;
  }
  return out_;
}

}  // namespace teleop::robot_sim
