#pragma once
// The force path back to the master (bilateral teleoperation, docs/bilateral.md): the transpose
// of eq 4.3's indexing. Real-time safe.

#include <Eigen/Core>

#include "teleop/mapping/mapping_params.hpp"

namespace teleop::mapping {

/// A force or torque measured at the slave (slave base frame) as the operator should feel it in
/// the master base frame: rotated back by the index rotation (R^T, R = slave_base_R_master_base)
/// and multiplied by `scale` [N/N]. The motion maps master -> slave by R and C; the force comes
/// back by R^T and its own scale, so a wall's normal at the slave is the same wall's normal at
/// the master's hand.
inline Eigen::Vector3d toMasterFrame(const Eigen::Vector3d& slave_base_vector, const MappingParams& params,
                                     double scale) {
  return scale * (params.slave_base_R_master_base.transpose() * slave_base_vector);
}

}  // namespace teleop::mapping
