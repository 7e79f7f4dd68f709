#include "urdf_tree.hpp"

#include <cctype>
#include <cmath>

namespace teleop::urdf {
namespace {

/// A D-H frame name as a link name: "2'" -> "<robot>_frame_2p".
std::string linkName(const std::string& robot, const std::string& frame) {
  std::string name = robot + "_frame_";
  for (char c : frame) {
    if (c == '\'') {
      name += 'p';
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      name += c;
    } else {
      name += '_';
    }
  }
  return name;
}

UrdfJoint fixedJoint(std::string name, std::string parent, std::string child, double x, double y, double z,
                     double roll, double yaw) {
  UrdfJoint joint;
  joint.name = std::move(name);
  joint.parent = std::move(parent);
  joint.child = std::move(child);
  joint.xyz[0] = x;
  joint.xyz[1] = y;
  joint.xyz[2] = z;
  joint.rpy[0] = roll;
  joint.rpy[2] = yaw;
  return joint;
}

}  // namespace

UrdfTree describeUrdf(const config::RobotConfig& robot) {
  const kin::ChainModel& model = robot.model;
  UrdfTree tree;
  tree.robot_name = model.name();
  tree.base_link = tree.robot_name + "_base";
  tree.ee_link = tree.robot_name + "_ee";
  tree.links.push_back({tree.base_link, true});
  std::string parent = tree.base_link;
  for (int k = 0; k < model.rowCount(); ++k) {
    const kin::DhRow& row = model.row(k);
    const std::string child = linkName(tree.robot_name, row.frame);
    if (row.isFixed()) {
      // Rz(theta) Tz(d) Tx(a) Rx(alpha): translation Rz(theta)(a, 0, d), rotation rpy (alpha, 0, theta).
      tree.links.push_back({child, true});
      tree.joints.push_back(fixedJoint(child + "_fixed", parent, child, row.a * std::cos(row.theta_offset),
                                       row.a * std::sin(row.theta_offset), row.d, row.alpha,
                                       row.theta_offset));
    } else {
      const int j = row.joint;
      const kin::JointLimits& limits = model.limits(j);
      const std::string turned = child + "_turned";  // after Rz(q + theta_offset), before the row's constants
      UrdfJoint joint;
      joint.name = robot.joint_names[static_cast<std::size_t>(j)];
      joint.parent = parent;
      joint.child = turned;
      joint.revolute = true;
      joint.joint_index = j;
      joint.rpy[2] = row.theta_offset;
      joint.position_min = limits.position_min;
      joint.position_max = limits.position_max;
      joint.velocity_max = limits.velocity_max;
      tree.links.push_back({turned, false});
      tree.joints.push_back(joint);
      tree.links.push_back({child, true});
      tree.joints.push_back(fixedJoint(child + "_dh", turned, child, row.a, 0.0, row.d, row.alpha, 0.0));
    }
    parent = child;
  }
  tree.links.push_back({tree.ee_link, false});
  tree.joints.push_back(fixedJoint(tree.ee_link + "_fixed", parent, tree.ee_link, 0, 0, 0, 0, 0));
  return tree;
}

Eigen::Isometry3d parentTChild(const UrdfJoint& joint, double q_j) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(joint.xyz[0], joint.xyz[1], joint.xyz[2]);
  t.linear() = (Eigen::AngleAxisd(joint.rpy[2], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(joint.rpy[1], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(joint.rpy[0], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  if (joint.revolute) t.rotate(Eigen::AngleAxisd(q_j, Eigen::Vector3d::UnitZ()));
  return t;
}

}  // namespace teleop::urdf
