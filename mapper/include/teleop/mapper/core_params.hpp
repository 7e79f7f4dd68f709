#pragma once
#include <chrono>

#include "teleop/mapping/mapping_params.hpp"

namespace teleop::mapper {

/// The mapper's rules, in its own units: what MapperCore takes. The deployment's mapper section
/// is these plus the shell's own keys (config::MapperConfig derives from this struct), so each
/// default is stated here once; keys, bounds and meanings are in
/// common/config/src/parameter_table.cpp (docs/parameters.md).
struct MapperCoreParams {
  mapping::MappingParams mapping;                        ///< scale C and indexing (eq 4.3)
  std::chrono::nanoseconds master_timeout{250'000'000};  ///< no master sample for this long: stop commanding
  std::chrono::nanoseconds slave_state_max_age{
      100'000'000};  ///< anchor only on a slave JointState this recent
  /// Master joint j may travel at most velocity_max_j * factor per second of arrival time
  /// (monotonic), plus one burst: samples that arrive bunched after a network stall.
  double master_jump_factor = 1.5;
  /// ASSUMPTION: five 10 ms master periods may arrive together after a stall (the jump budget's
  /// burst, with 1 mrad).
  std::chrono::nanoseconds master_jump_burst{50'000'000};
};

}  // namespace teleop::mapper
