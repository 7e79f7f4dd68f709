// The IK params' bounds are declared once (kSlaveIkFields, kMasterIkFields, kJointLimitFields,
// kObstacleFields, kJointVolumeFields): the parameter table publishes exactly those bounds, and validate() accepts a value exactly where the table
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

/// The setters of a constraint's declared fields on the MasterIkParams that holds it, from the
/// file's unit (degrees for the joint limit's angles).
template <typename Constraint, typename FieldList>
std::map<std::string, Setter<ik::MasterIkParams>> constraintSetters(Constraint ik::MasterIkParams::*constraint,
                                                                    const FieldList& declared) {
  std::map<std::string, Setter<ik::MasterIkParams>> setters;
  for (const ik::NumericField<Constraint>& f : declared) {
    const double file_to_struct = f.degrees ? M_PI / 180.0 : 1.0;
    setters[f.key] = [=](ik::MasterIkParams& p, double v) {
      if (f.number) (p.*constraint).*f.number = v * file_to_struct;
      else (p.*constraint).*f.integer = static_cast<int>(v);
    };
  }
  return setters;
}

TEST(IkParamRanges, ConstraintValidateAcceptsExactlyWhatTheTableDeclares) {
  using P = ik::MasterIkParams;
  const auto joint_limit = constraintSetters(&P::joint_limit, ik::kJointLimitFields);
  const auto obstacle = constraintSetters(&P::obstacle, ik::kObstacleFields);
  const auto joint_volume = constraintSetters(&P::joint_volume, ik::kJointVolumeFields);
  EXPECT_EQ(joint_limit.size(), 8u);
  EXPECT_EQ(obstacle.size(), 8u);
  EXPECT_EQ(joint_volume.size(), 7u);
  EXPECT_EQ(joint_limit.count("limit_deg"), 1u);  // the joint limit's angles are degrees in the file
  expectValidateMatchesTable(config::parameterSection("constraints", "joint_limit"), joint_limit);
  expectValidateMatchesTable(config::parameterSection("constraints", "obstacle"), obstacle);
  expectValidateMatchesTable(config::parameterSection("constraints", "joint_volume"), joint_volume);
}

}  // namespace
}  // namespace teleop
