#pragma once
#include <array>

#include "teleop/kinematics/types.hpp"

namespace teleop::kin {

class ChainModel;

/// Per-chain workspace filled by forwardKinematics(); create once, reuse every cycle.
struct ChainData {
  explicit ChainData(const ChainModel& model);

  /// base_T_frame[k]: pose of frame k in the base frame; [0] is identity.
  std::array<Transform, kMaxRows + 1> base_T_frame;
  int frame_count = 0;

  const Transform& base_T_ee() const { return base_T_frame[static_cast<size_t>(frame_count - 1)]; }
};

}  // namespace teleop::kin
