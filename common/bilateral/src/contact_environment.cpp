#include "teleop/bilateral/contact_environment.hpp"

#include <cmath>
#include <stdexcept>

namespace teleop::bilateral {

void ContactEnvironment::addPlane(const ContactPlane& plane) {
  if (count_ >= kMaxPlanes) throw std::invalid_argument("contact: at most 8 planes");
  if (!plane.point_base.allFinite() || !plane.normal_base.allFinite() ||
      std::abs(plane.normal_base.norm() - 1.0) > 1e-6)
    throw std::invalid_argument("contact plane: point and a unit normal expected");
  if (!std::isfinite(plane.stiffness) || plane.stiffness < 0.0 || !std::isfinite(plane.damping) ||
      plane.damping < 0.0)
    throw std::invalid_argument("contact plane: stiffness and damping >= 0 expected");
  planes_[static_cast<std::size_t>(count_++)] = plane;
}

Eigen::Vector3d ContactEnvironment::forceOnEe(const Eigen::Vector3d& p_base, const Eigen::Vector3d& v_base) const {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  if (!p_base.allFinite() || !v_base.allFinite()) return force;
  for (int i = 0; i < count_; ++i) {
    const ContactPlane& c = planes_[static_cast<std::size_t>(i)];
    const double delta = -(p_base - c.point_base).dot(c.normal_base);
    if (delta <= 0.0) continue;
    // Kelvin-Voigt, unilateral: the wall pushes out, it never pulls the EE in.
    const double magnitude = c.stiffness * delta - c.damping * v_base.dot(c.normal_base);
    if (magnitude > 0.0) force += magnitude * c.normal_base;
  }
  return force;
}

double ContactEnvironment::penetration(const Eigen::Vector3d& p_base) const {
  double deepest = 0.0;
  if (!p_base.allFinite()) return deepest;
  for (int i = 0; i < count_; ++i) {
    const ContactPlane& c = planes_[static_cast<std::size_t>(i)];
    deepest = std::max(deepest, -(p_base - c.point_base).dot(c.normal_base));
  }
  return deepest;
}

}  // namespace teleop::bilateral
