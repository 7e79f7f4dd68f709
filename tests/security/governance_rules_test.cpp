// transport::checkGovernanceRules (common/transport/src/credentials_check.cpp): a governance that
// lets unauthenticated participants in, turns join access control off, or protects any topic or
// the discovery, liveliness or RTPS traffic less than the deployment's `protection` stops the
// station, naming the rule, the value found and the value expected. And permissionsTime reads a
// validity date as UTC in any time zone. Pure functions: no DDS, no files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "teleop/transport/credentials_check.hpp"
#include "teleop/transport/transport_error.hpp"

namespace {

using teleop::transport::checkGovernanceRules;
using teleop::transport::TransportError;

const std::vector<std::string> kTopics = {"teleop/master/joint_state", "teleop/slave/cartesian_command",
                                          "teleop/slave/joint_state", "teleop/operator/command", "teleop/status"};

struct Governance {
  std::string domains = "<id_range><min>0</min><max>232</max></id_range>";
  std::string unauthenticated = "false";
  std::string join = "true";
  std::string rtps = "NONE";
  std::string discovery = "ENCRYPT";
  std::string liveliness = "ENCRYPT";
  std::string expression = "*";
  std::string read = "true";
  std::string write = "true";
  std::string metadata = "ENCRYPT";
  std::string data = "ENCRYPT";
  std::string extra_rules;  // topic rules before the '*' one

  std::string xml() const {
    return "<?xml version=\"1.0\"?><dds><domain_access_rules><domain_rule><domains>" + domains +
           "</domains><allow_unauthenticated_participants>" + unauthenticated +
           "</allow_unauthenticated_participants><enable_join_access_control>" + join +
           "</enable_join_access_control><discovery_protection_kind>" + discovery +
           "</discovery_protection_kind><liveliness_protection_kind>" + liveliness +
           "</liveliness_protection_kind><rtps_protection_kind>" + rtps +
           "</rtps_protection_kind><topic_access_rules>" + extra_rules + "<topic_rule><topic_expression>" +
           expression +
           "</topic_expression><enable_discovery_protection>true</enable_discovery_protection>"
           "<enable_liveliness_protection>true</enable_liveliness_protection><enable_read_access_control>" +
           read + "</enable_read_access_control><enable_write_access_control>" + write +
           "</enable_write_access_control><metadata_protection_kind>" + metadata +
           "</metadata_protection_kind><data_protection_kind>" + data +
           "</data_protection_kind></topic_rule></topic_access_rules></domain_rule></domain_access_rules></dds>";
  }
};

std::string refusal(const Governance& g, const std::string& protection = "encrypt", std::uint32_t domain = 42) {
  try {
    checkGovernanceRules("gov.p7s", g.xml(), domain, protection, kTopics);
  } catch (const TransportError& e) {
    return e.what();
  }
  return "";
}

/// Expects the default governance with one field set to `value` refused with `reason` in the message.
void expectRefused(std::string Governance::*field, const std::string& value, const std::string& reason,
                   const std::string& protection = "encrypt") {
  Governance g;
  g.*field = value;
  const std::string e = refusal(g, protection);
  EXPECT_NE(e.find(reason), std::string::npos) << "no '" << reason << "' in: " << e;
}

TEST(GovernanceRules, WhatMakePkiWritesIsAccepted) {
  EXPECT_EQ(refusal(Governance{}), "");
  Governance sign;
  sign.discovery = sign.liveliness = sign.metadata = "SIGN";
  sign.data = "NONE";
  EXPECT_EQ(refusal(sign, "sign"), "");
}

TEST(GovernanceRules, StrongerThanRequiredIsAccepted) {
  Governance g;
  g.rtps = "SIGN";
  g.metadata = "ENCRYPT_WITH_ORIGIN_AUTHENTICATION";
  EXPECT_EQ(refusal(g), "");
  EXPECT_EQ(refusal(Governance{}, "sign"), "");  // encrypt where sign is asked for
}

TEST(GovernanceRules, UnauthenticatedParticipantsAreRefused) {
  expectRefused(&Governance::unauthenticated, "true", "gov.p7s");
  expectRefused(&Governance::unauthenticated, "true",
                "allow_unauthenticated_participants is true, expected false");
}

TEST(GovernanceRules, JoinAccessControlOffIsRefused) {
  expectRefused(&Governance::join, "false", "enable_join_access_control is false, expected true");
}

TEST(GovernanceRules, WeakerParticipantProtectionIsRefused) {
  expectRefused(&Governance::discovery, "SIGN",
                "discovery_protection_kind is SIGN, expected ENCRYPT or stronger");
  expectRefused(&Governance::liveliness, "NONE", "liveliness_protection_kind is NONE, expected ENCRYPT");
  Governance g;
  g.liveliness = g.discovery = "NONE";
  EXPECT_NE(refusal(g, "sign").find("expected SIGN or stronger"), std::string::npos);
}

TEST(GovernanceRules, WeakerTopicProtectionIsRefused) {
  expectRefused(&Governance::data, "NONE", "topic_rule '*'");
  expectRefused(&Governance::data, "NONE", "data_protection_kind is NONE, expected ENCRYPT");
  expectRefused(&Governance::metadata, "SIGN", "metadata_protection_kind is SIGN");
  expectRefused(&Governance::metadata, "NONE", "metadata_protection_kind is NONE, expected SIGN", "sign");
}

TEST(GovernanceRules, AccessControlOffOnATopicIsRefused) {
  expectRefused(&Governance::read, "false", "enable_read_access_control is false, expected true");
  expectRefused(&Governance::write, "0", "enable_write_access_control is false, expected true");
}

TEST(GovernanceRules, TheFirstMatchingTopicRuleCounts) {
  // An open rule for the operator commands before the protected '*' one: Fast DDS applies it.
  Governance g;
  g.extra_rules =
      "<topic_rule><topic_expression>teleop/operator/*</topic_expression><enable_discovery_protection>true"
      "</enable_discovery_protection><enable_liveliness_protection>true</enable_liveliness_protection>"
      "<enable_read_access_control>false</enable_read_access_control><enable_write_access_control>false"
      "</enable_write_access_control><metadata_protection_kind>NONE</metadata_protection_kind>"
      "<data_protection_kind>NONE</data_protection_kind></topic_rule>";
  const std::string e = refusal(g);
  EXPECT_NE(e.find("topic 'teleop/operator/command'"), std::string::npos) << e;
  EXPECT_NE(e.find("enable_read_access_control is false"), std::string::npos) << e;
}

TEST(GovernanceRules, ATopicNoRuleMatchesIsRefused) {
  expectRefused(&Governance::expression, "teleop/slave/*",
                "no topic_rule for topic 'teleop/master/joint_state'");
}

TEST(GovernanceRules, OnlyTheRuleOfTheDomainCounts) {
  Governance g;
  g.domains = "<id>7</id>";
  EXPECT_NE(refusal(g).find("has no domain_rule for domain 42"), std::string::npos);
  EXPECT_EQ(refusal(g, "encrypt", 7), "");
}

TEST(PermissionsTime, ValidityDatesAreReadAsUtcWhateverTheHostZone) {
  // 2026-12-24T10:00:00 UTC. Fast DDS reads the date with mktime, in the local zone: the transport
  // makes the process UTC first, once (useUtcTimeZone). A host west of UTC:
  ::setenv("TZ", "America/New_York", 1);
  ::tzset();
  EXPECT_EQ(teleop::transport::permissionsTime("2026-12-24T10:00:00"), 1798106400);
  EXPECT_STREQ(std::getenv("TZ"), "UTC");
  std::tm tm{};
  tm.tm_year = 126;
  tm.tm_mon = 11;
  tm.tm_mday = 24;
  tm.tm_hour = 10;
  EXPECT_EQ(std::mktime(&tm), 1798106400) << "Fast DDS's own mktime reads UTC now";
  EXPECT_EQ(teleop::transport::permissionsTime("not a date"), -1);
}

}  // namespace
