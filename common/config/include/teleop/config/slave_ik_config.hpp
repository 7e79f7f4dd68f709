#pragma once
#include <memory>
#include <string>
#include <vector>

#include "teleop/config/config_node.hpp"
#include "teleop/ik/slave_ik_params.hpp"

namespace teleop::config {

/// A slave IK section that overrides only the keys it names (a scenario's slave_ik), checked at
/// load time (keys, types, bounds) and applied over a deployment's settings later.
struct SlaveIkOverrides {
  std::shared_ptr<const ConfigNode> node;  ///< the section
};

/// Reads a deployment's slave_station.ik (keys named after the SlaveIkParams fields; `method` is
/// pinv, dls, transpose or adaptive_dls). Missing keys keep the values of `defaults`. Validates.
ik::SlaveIkParams readSlaveIkParams(const ConfigNode& node, const ik::SlaveIkParams& defaults = {});

/// Reads a scenario's slave_ik section (the same keys).
SlaveIkOverrides readSlaveIkOverrides(const ConfigNode& node);

/// `base` with the overridden keys replaced; throws ConfigError (at the overriding section) when
/// the result is not a valid set of IK parameters. Set-up only.
ik::SlaveIkParams applySlaveIkOverrides(const SlaveIkOverrides& overrides, ik::SlaveIkParams base);

}  // namespace teleop::config
