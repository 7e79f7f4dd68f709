// MasterCore: the master station's engage and e-stop rules, without DDS.
#include "master_core.hpp"

#include <gtest/gtest.h>

namespace teleop::master {
namespace {

using Outcome = MasterCore::EngageOutcome;
using State = MasterCore::State;

TEST(MasterCore, TheFirstEngageStartsTheDriverOnce) {
  MasterCore core;
  EXPECT_EQ(core.state(), State::kIdle);
  EXPECT_EQ(core.onEngage(), Outcome::kStartDriver);
  EXPECT_EQ(core.state(), State::kEngaged);
  EXPECT_EQ(core.onEngage(), Outcome::kAlreadyEngaged);
  EXPECT_EQ(core.onEngage(), Outcome::kAlreadyEngaged);
}

TEST(MasterCore, AnEngageWhileEstoppedIsRefusedUntilAReset) {
  MasterCore core;
  EXPECT_TRUE(core.onEstop());
  EXPECT_FALSE(core.onEstop());  // still latched: said once
  EXPECT_EQ(core.state(), State::kEstopped);
  EXPECT_EQ(core.onEngage(), Outcome::kRefusedEstopped);
  EXPECT_EQ(core.state(), State::kEstopped);
  core.onReset();
  EXPECT_EQ(core.state(), State::kIdle);
  EXPECT_EQ(core.onEngage(), Outcome::kStartDriver);
}

TEST(MasterCore, AnEstopWhileEngagedIsReportedFirstAndTheEngageSurvivesTheReset) {
  MasterCore core;
  EXPECT_EQ(core.onEngage(), Outcome::kStartDriver);
  EXPECT_TRUE(core.onEstop());
  EXPECT_EQ(core.state(), State::kEstopped);
  EXPECT_EQ(core.onEngage(), Outcome::kRefusedEstopped);
  core.onReset();
  // The master arm never stopped (the e-stop stops the slave): engaged again, no second start.
  EXPECT_EQ(core.state(), State::kEngaged);
  EXPECT_EQ(core.onEngage(), Outcome::kAlreadyEngaged);
}

}  // namespace
}  // namespace teleop::master
