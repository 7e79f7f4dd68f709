#include "teleop/mapping/mapping_params.hpp"

#include "teleop/kinematics/rigid_transform.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace teleop::mapping {
namespace {

void requireScaleInRange(const char* field, double value) {
  if (scaleInRange(value)) return;
  std::ostringstream message;
  message << "mapping parameter '" << field << "' must be in [" << kScaleMin << ", " << kScaleMax << "], got " << value;
  throw std::invalid_argument(message.str());
}

}  // namespace

Eigen::Matrix3d rotationFromRollPitchYaw(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void validateMappingParams(const MappingParams& params) {
  requireScaleInRange("scale_translation", params.scale_translation);
  requireScaleInRange("scale_rotation", params.scale_rotation);

  const Eigen::Matrix3d& r = params.slave_base_R_master_base;
  const char* field = "mapping parameter 'slave_base_R_master_base'";
  if (!r.allFinite()) throw std::invalid_argument(std::string(field) + " has a non-finite entry");
  if (!kin::isRotation(r)) {
    std::ostringstream message;
    message << field << " is not a rotation matrix (max |R^T R - I| = " << kin::orthonormalityError(r)
            << ", det = " << r.determinant() << ", tolerance " << kin::kRotationTolerance << ")";
    throw std::invalid_argument(message.str());
  }
}

}  // namespace teleop::mapping
