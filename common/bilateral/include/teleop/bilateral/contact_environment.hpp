#pragma once
#include <Eigen/Core>
#include <array>
#include <string>

namespace teleop::bilateral {

/// A rigid half-space the slave's EE can touch, in the slave base frame: free space is where
/// (p - point_base) . normal_base >= 0. The wall is a Kelvin-Voigt contact (a spring and a
/// damper in parallel), the standard model of a stiff environment in haptics.
struct ContactPlane {
  Eigen::Vector3d point_base{0.0, 0.0, 0.0};   ///< a point on the surface [m]
  Eigen::Vector3d normal_base{0.0, 0.0, 1.0};  ///< unit normal into free space
  double stiffness = 10000.0;                  ///< k_e [N/m]
  double damping = 50.0;                       ///< b_e [N s/m]
};

/// The contact wrench at the EE from a set of planes (at most kMaxPlanes). Per plane in contact
/// (penetration delta = -(p - point) . n > 0):
///   f = max(0, k_e delta - b_e (v . n)) n
/// so the wall pushes, never pulls (a damper that would pull the EE back into the wall while it
/// leaves is cut at zero), and the force is continuous at the surface. Real-time safe.
class ContactEnvironment {
 public:
  static constexpr int kMaxPlanes = 8;

  /// Adds a plane. Set-up only: throws std::invalid_argument for a non-unit or non-finite
  /// normal, a negative or non-finite stiffness or damping, or more than kMaxPlanes planes.
  void addPlane(const ContactPlane& plane);
  int planeCount() const { return count_; }
  const ContactPlane& plane(int i) const { return planes_[static_cast<std::size_t>(i)]; }

  /// Force [N] of the environment on the EE at position p_base [m] moving at v_base [m/s], slave
  /// base frame. Zero in free space; zero for a non-finite input (never NaN).
  Eigen::Vector3d forceOnEe(const Eigen::Vector3d& p_base, const Eigen::Vector3d& v_base) const;
  /// The deepest penetration over the planes [m] (0 in free space).
  double penetration(const Eigen::Vector3d& p_base) const;

 private:
  std::array<ContactPlane, kMaxPlanes> planes_{};
  int count_ = 0;
};

}  // namespace teleop::bilateral
