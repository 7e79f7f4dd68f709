// The IK params' bounds are declared once (kSlaveIkFields, kMasterIkFields, the constraint params'
// k...Range): the parameter table publishes exactly those bounds, and validate() accepts a value exactly where the table
// does, at and just past every bound of every numeric key. A key added to the table without its
// field here, or a bound changed on one side only, fails.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "teleop/config/parameter_table.hpp"
#include "teleop/ik/master_ik_params.hpp"
#include "teleop/ik/slave_ik_params.hpp"

namespace teleop {
namespace {

template <typename Params>
using Setter = std::function<void(Params&, double)>;

template <typename Params, typename Field>
Setter<Params> field(Field Params::*member) {
  return [member](Params& p, double v) { p.*member = static_cast<Field>(v); };
}

/// Values just inside and just outside a bound (direction -1: a lower bound, +1: an upper one).
double inside(const config::Bound& b, double direction, bool integer) {
  if (b.inclusive) return b.value;
  return b.value - direction * (integer ? 1.0 : std::max(1e-12, std::abs(b.value) * 1e-9));
}
double outside(const config::Bound& b, double direction, bool integer) {
  if (!b.inclusive) return b.value;
  return b.value + direction * (integer ? 1.0 : std::max(1e-12, std::abs(b.value) * 1e-9));
}

template <typename Params>
void expectValidateMatchesTable(const config::ParameterSection& section,
                                const std::map<std::string, Setter<Params>>& fields) {
  int checked = 0;
  for (const config::Parameter& p : section.parameters) {
    if (p.type != config::ParameterType::kNumber && p.type != config::ParameterType::kInteger) continue;
    SCOPED_TRACE(section.path + "." + p.key);
    const auto it = fields.find(p.key);
    ASSERT_NE(it, fields.end()) << "a numeric key of the table with no field in this test";
    ASSERT_TRUE(p.min && p.max);
    const bool integer = p.type == config::ParameterType::kInteger;
    for (const auto& [bound, direction] : {std::pair{*p.min, -1.0}, std::pair{*p.max, +1.0}}) {
      Params accepted;
      it->second(accepted, inside(bound, direction, integer));
      EXPECT_NO_THROW(accepted.validate()) << "inside " << bound.value;
      Params refused;
      it->second(refused, outside(bound, direction, integer));
      EXPECT_THROW(refused.validate(), std::invalid_argument) << "outside " << bound.value;
    }
    Params not_a_number;
    if (!integer) {
      it->second(not_a_number, std::nan(""));
      EXPECT_THROW(not_a_number.validate(), std::invalid_argument);
    }
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(fields.size())) << "a field here that the table does not declare";
}

/// The setters of the fields a params struct declares with their keys (ik::NumericField).
template <typename Params, std::size_t N>
std::map<std::string, Setter<Params>> settersOf(const ik::NumericField<Params> (&declared)[N]) {
  std::map<std::string, Setter<Params>> setters;
  for (const auto& f : declared) setters[f.key] = f.number ? field(f.number) : field(f.integer);
  return setters;
}

TEST(IkParamRanges, SlaveIkValidateAcceptsExactlyWhatTheTableDeclares) {
  const auto fields = settersOf(ik::kSlaveIkFields);
  EXPECT_EQ(fields.size(), 10u);
  expectValidateMatchesTable(config::parameterSection("deployment", "slave_station.ik"), fields);
  expectValidateMatchesTable(config::parameterSection("scenario", "slave_ik"), fields);
}

TEST(IkParamRanges, MasterIkValidateAcceptsExactlyWhatTheTableDeclares) {
  const auto fields = settersOf(ik::kMasterIkFields);
  EXPECT_EQ(fields.size(), 10u);
  expectValidateMatchesTable(config::parameterSection("constraints", ""), fields);
}

/// A setter of a constraint's field, from the file's unit (degrees for the joint limit's angles).
template <typename Constraint, typename Field>
Setter<ik::MasterIkParams> constraintField(Constraint ik::MasterIkParams::*constraint, Field Constraint::*member,
                                           double file_to_struct = 1.0) {
  return [=](ik::MasterIkParams& p, double v) { (p.*constraint).*member = static_cast<Field>(v * file_to_struct); };
}

TEST(IkParamRanges, ConstraintValidateAcceptsExactlyWhatTheTableDeclares) {
  using P = ik::MasterIkParams;
  using JL = ik::JointLimitConstraintParams;
  using OB = ik::ObstacleConstraintParams;
  using JV = ik::JointVolumeConstraintParams;
  const double deg = M_PI / 180.0;
  expectValidateMatchesTable(config::parameterSection("constraints", "joint_limit"),
                             std::map<std::string, Setter<P>>{
                                 {"joint_index", constraintField(&P::joint_limit, &JL::joint_index)},
                                 {"limit_deg", constraintField(&P::joint_limit, &JL::limit, deg)},
                                 {"threshold_deg", constraintField(&P::joint_limit, &JL::threshold, deg)},
                                 {"activation_margin_deg", constraintField(&P::joint_limit, &JL::activation_margin, deg)},
                                 {"release_margin_deg", constraintField(&P::joint_limit, &JL::release_margin, deg)},
                                 {"gain", constraintField(&P::joint_limit, &JL::gain)},
                                 {"correction_limit_deg", constraintField(&P::joint_limit, &JL::correction_limit, deg)},
                                 {"blend_width_deg", constraintField(&P::joint_limit, &JL::blend_width, deg)},
                             });
  expectValidateMatchesTable(config::parameterSection("constraints", "obstacle"),
                             std::map<std::string, Setter<P>>{
                                 {"radius", constraintField(&P::obstacle, &OB::radius)},
                                 {"line_frame", constraintField(&P::obstacle, &OB::line_frame)},
                                 {"point_distance", constraintField(&P::obstacle, &OB::point_distance)},
                                 {"activation_margin", constraintField(&P::obstacle, &OB::activation_margin)},
                                 {"release_margin", constraintField(&P::obstacle, &OB::release_margin)},
                                 {"gain", constraintField(&P::obstacle, &OB::gain)},
                                 {"correction_limit", constraintField(&P::obstacle, &OB::correction_limit)},
                                 {"blend_width", constraintField(&P::obstacle, &OB::blend_width)},
                             });
  expectValidateMatchesTable(config::parameterSection("constraints", "joint_volume"),
                             std::map<std::string, Setter<P>>{
                                 {"frame", constraintField(&P::joint_volume, &JV::frame)},
                                 {"radius", constraintField(&P::joint_volume, &JV::radius)},
                                 {"activation_margin", constraintField(&P::joint_volume, &JV::activation_margin)},
                                 {"release_margin", constraintField(&P::joint_volume, &JV::release_margin)},
                                 {"gain", constraintField(&P::joint_volume, &JV::gain)},
                                 {"correction_limit", constraintField(&P::joint_volume, &JV::correction_limit)},
                                 {"blend_width", constraintField(&P::joint_volume, &JV::blend_width)},
                             });
}

}  // namespace
}  // namespace teleop
