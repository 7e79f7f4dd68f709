// The parameter table (common/config/src/parameter_table.cpp): every declared bound is enforced
// with the one message format, defaults are applied and lie within their bounds, unknown keys are
// refused with the list of declared keys, the table's bounds never admit what the IK solvers
// refuse, and the runtime scale check uses the declared range.
#include "teleop/config/parameter_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "teleop/config/config_error.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/config/parameter_reader.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/config/slave_ik_config.hpp"
#include "teleop/mapping/mapping_params.hpp"
#include "teleop/process/transport_config_reader.hpp"
#include "teleop/transport/impairment_params.hpp"

namespace teleop::config {
namespace {

const std::string kSourceDir = TELEOP_SOURCE_DIR;

std::string text(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

bool numeric(const Parameter& p) {
  return p.type == ParameterType::kNumber || p.type == ParameterType::kInteger;
}

/// Reads `key: value` from a one-line file as the section's reader does.
void readOne(const ParameterSection& section, const Parameter& p, const std::string& value) {
  const ConfigNode node = ConfigNode::loadString(p.key + ": " + value + "\n", "t.yaml");
  const ParameterReader r(node, section.file, section.path);
  if (p.type == ParameterType::kInteger) {
    int v = 0;
    r.read(p.key, v);
  } else {
    double v = 0.0;
    r.read(p.key, v);
  }
}

/// A value just outside a bound: the bound itself when exclusive, else one step past it.
double outside(const Bound& bound, double direction, bool integer) {
  if (!bound.inclusive) return bound.value;
  const double step = integer ? 1.0 : std::max(1e-9, std::abs(bound.value) * 1e-6);
  return bound.value + direction * step;
}

TEST(ParameterTable, EveryBoundIsEnforcedWithTheOneMessageFormat) {
  int checked = 0;
  for (const ParameterSection& section : parameterTable()) {
    for (const Parameter& p : section.parameters) {
      if (!numeric(p)) continue;
      const bool integer = p.type == ParameterType::kInteger;
      for (const auto& [bound, direction] : {std::pair{p.min, -1.0}, std::pair{p.max, 1.0}}) {
        if (!bound) continue;
        const double bad = outside(*bound, direction, integer);
        SCOPED_TRACE(section.file + ": " + section.path + " " + p.key + " = " + text(bad));
        try {
          readOne(section, p, integer ? std::to_string(static_cast<long long>(bad)) : text(bad));
          ADD_FAILURE() << "accepted";
        } catch (const ConfigError& e) {
          const std::string message = e.what();
          EXPECT_EQ(message.rfind("t.yaml:1:", 0), 0u) << message;
          EXPECT_NE(message.find("key '" + p.key + "': value "), std::string::npos) << message;
          EXPECT_NE(message.find(" is out of range (expected " + p.expected() + ")"), std::string::npos)
              << message;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

// Each numeric key, set just outside a bound in a real file on a real base, is refused by the
// file's own loader: the loader reads every key the table declares (a key declared but never read
// would be accepted whatever its value).
TEST(ParameterTable, EveryNumericKeyIsReadByItsFilesLoader) {
  const std::string dir = ::testing::TempDir();
  const std::map<std::string, std::pair<std::string, std::function<void(const std::string&)>>> files = {
      {"deployment",
       {kSourceDir + "/tests/data/minimal_deployment.yaml",
        [](const std::string& f) { (void)loadDeployment(f); }}},
      {"scenario",
       {kSourceDir + "/config/scenarios/demo.yaml", [](const std::string& f) { (void)loadScenario(f); }}},
      {"constraints",
       {kSourceDir + "/config/master/wam_constraints.yaml",
        [](const std::string& f) { (void)loadMasterIkParams(f); }}},
  };
  int checked = 0;
  for (const ParameterSection& section : parameterTable()) {
    const auto file = files.find(section.file);
    if (file == files.end() || section.path.find("[]") != std::string::npos) continue;
    for (const Parameter& p : section.parameters) {
      if (!numeric(p) || !p.min) continue;
      const bool integer = p.type == ParameterType::kInteger;
      const double bad = outside(*p.min, -1.0, integer);
      // base: the shipped file; then the section's maps down to the key.
      std::string yaml = "base: " + file->second.first + "\n", indent;
      std::stringstream path(section.path);
      for (std::string part; !section.path.empty() && std::getline(path, part, '.'); indent += "  ")
        yaml += indent + part + ":\n";
      yaml +=
          indent + p.key + ": " + (integer ? std::to_string(static_cast<long long>(bad)) : text(bad)) + "\n";
      const std::string name = dir + "/every_key_" + std::to_string(checked) + ".yaml";
      std::ofstream(name) << yaml;
      SCOPED_TRACE(section.file + ": " + section.path + " " + p.key + "\n" + yaml);
      try {
        file->second.second(name);
        ADD_FAILURE() << "accepted: the loader does not read this key";
      } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find(p.key + "': value "), std::string::npos) << e.what();
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 80);
}

TEST(ParameterTable, BoundsAreAcceptedWhereInclusive) {
  for (const ParameterSection& section : parameterTable()) {
    for (const Parameter& p : section.parameters) {
      if (!numeric(p)) continue;
      for (const auto& bound : {p.min, p.max}) {
        if (!bound || !bound->inclusive) continue;
        SCOPED_TRACE(section.path + " " + p.key);
        const std::string value = p.type == ParameterType::kInteger
                                      ? std::to_string(static_cast<long long>(bound->value))
                                      : text(bound->value);
        EXPECT_NO_THROW(readOne(section, p, value));
      }
    }
  }
}

TEST(ParameterTable, DefaultsLieWithinTheirBounds) {
  for (const ParameterSection& section : parameterTable()) {
    for (const Parameter& p : section.parameters) {
      if (!numeric(p) || p.required || p.default_text.empty() || p.default_text == "-") continue;
      EXPECT_TRUE(p.inRange(std::stod(p.default_text)))
          << section.path << " " << p.key << " = " << p.default_text;
    }
  }
}

TEST(ParameterTable, AbsentKeysTakeTheDeclaredDefaults) {
  // A deployment that gives only the required keys.
  const DeploymentConfig d = loadDeployment(kSourceDir + "/tests/data/minimal_deployment.yaml");
  auto declared = [](const std::string& path, const std::string& key) {
    return std::stod(parameter("deployment", path, key).default_text);
  };
  EXPECT_DOUBLE_EQ(toSeconds(d.mapper.master_timeout), declared("mapper", "master_timeout_s"));
  EXPECT_DOUBLE_EQ(toSeconds(d.mapper.max_sample_age), declared("mapper", "max_sample_age_s"));
  EXPECT_DOUBLE_EQ(toSeconds(d.mapper.slave_state_max_age), declared("mapper", "slave_state_max_age_s"));
  EXPECT_DOUBLE_EQ(toSeconds(d.slave.command_timeout), declared("slave_station", "command_timeout_s"));
  EXPECT_DOUBLE_EQ(toSeconds(d.slave.ee_burst), declared("slave_station", "ee_burst_s"));
  EXPECT_DOUBLE_EQ(d.slave.max_ee_speed_m_s, declared("slave_station", "max_ee_speed_m_s"));
  EXPECT_DOUBLE_EQ(d.slave.ik.damping, declared("slave_station.ik", "damping"));
  EXPECT_DOUBLE_EQ(d.master.rate_hz, declared("master_station", "rate_hz"));
  EXPECT_DOUBLE_EQ(d.mapper.mapping.scale_translation, declared("mapper", "scale_translation"));
  EXPECT_EQ(d.transport.topic_prefix, parameter("deployment", "transport", "topic_prefix").default_text);
  EXPECT_EQ(d.slave.driver, parameter("deployment", "slave_station", "driver").default_text);
  EXPECT_EQ(d.transport.impairment.seed,
            static_cast<std::uint32_t>(declared("transport.impairment", "seed")));
  EXPECT_TRUE(d.transport.security.open);
}

TEST(ParameterTable, SlaveSafetyBoundsHaveTheRangesOfARealCell) {
  // Each bound's declared range stops well short of switching it off (issue 20, item 7): no
  // workspace beyond 5 m, no resume angle near pi, no EE speed beyond what a hydraulic arm does.
  auto range = [](const std::string& key) { return parameter("deployment", "slave_station", key); };
  EXPECT_LE(range("workspace_min_m").min->value, -1.0);
  EXPECT_GE(range("workspace_min_m").min->value, -5.0);
  EXPECT_LE(range("workspace_max_m").max->value, 5.0);
  EXPECT_LE(range("max_resume_angle_rad").max->value, 0.5);
  EXPECT_LE(range("max_resume_jump_m").max->value, 0.05);
  EXPECT_LE(range("max_ee_speed_m_s").max->value, 1.0);
  EXPECT_LE(range("max_ee_angular_speed_rad_s").max->value, 3.2);
  EXPECT_LE(range("ee_burst_s").max->value, 0.5);
  EXPECT_LE(range("max_tracking_error_m").max->value, 0.25);
  EXPECT_LE(range("command_timeout_s").max->value, 2.0);
  EXPECT_LE(range("max_joint_divergence_rad").max->value, 0.5);
  EXPECT_LE(range("breach_fault_count").max->value, static_cast<double>(slave::kMaxBreachFaultCount));
  EXPECT_GE(range("breach_fault_window_s").min->value, 0.1);
  // The robot file's acceleration limit is bounded like its velocity limit.
  const Parameter& acceleration = parameter("robot", "joints[]", "acceleration_max_deg_s2");
  EXPECT_FALSE(acceleration.required);
  EXPECT_GT(acceleration.min->value, 0.0);
}

TEST(ParameterTable, UnknownKeyIsRefusedWithTheDeclaredKeys) {
  const ConfigNode node = ConfigNode::loadString("damping: 0.1\ndampng: 0.2\n", "ik.yaml");
  const ParameterSection& section = parameterSection("deployment", "slave_station.ik");
  try {
    const ParameterReader r(node, "deployment", "slave_station.ik");
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "ik.yaml:2:1: key 'dampng': unknown key (expected one of: " + section.keyList() + ")");
  }
  EXPECT_EQ(section.keyList().rfind("method, orientation_weight, tolerance", 0), 0u);
}

TEST(ParameterTable, ChoiceOutsideItsWordsNamesTheWords) {
  const ConfigNode node = ConfigNode::loadString("method: newton\n", "ik.yaml");
  try {
    (void)readSlaveIkParams(node);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "ik.yaml:1:9: key 'method': value 'newton' is unknown (expected pinv, dls, transpose or "
              "adaptive_dls)");
  }
}

/// The extreme values a parameter admits: each bound when inclusive, just inside it when not.
std::vector<std::string> extremesOf(const Parameter& p) {
  std::vector<std::string> values;
  const bool integer = p.type == ParameterType::kInteger;
  for (const auto& [bound, direction] : {std::pair{p.min, 1.0}, std::pair{p.max, -1.0}}) {
    if (!bound) continue;
    const double inside = bound->inclusive ? bound->value : bound->value + direction * (integer ? 1.0 : 1e-6);
    values.push_back(integer ? std::to_string(static_cast<long long>(inside)) : text(inside));
  }
  return values;
}

// The IK structs' validate() states what the solvers need; no value the table admits may fail it.
TEST(ParameterTable, SlaveIkBoundsLieWithinTheSolverPreconditions) {
  const ParameterSection& section = parameterSection("deployment", "slave_station.ik");
  for (const Parameter& p : section.parameters) {
    if (!numeric(p)) continue;
    for (const std::string& value : extremesOf(p)) {
      SCOPED_TRACE(p.key + " = " + value);
      EXPECT_NO_THROW(readSlaveIkParams(ConfigNode::loadString(p.key + ": " + value + "\n", "ik.yaml")));
    }
  }
}

TEST(ParameterTable, MasterIkBoundsLieWithinTheSolverPreconditions) {
  for (const ParameterSection& section : parameterTable()) {
    if (section.file != "constraints") continue;
    for (const Parameter& p : section.parameters) {
      if (!numeric(p)) continue;
      for (const std::string& value : extremesOf(p)) {
        const std::string yaml = section.path.empty() ? p.key + ": " + value + "\n"
                                                      : section.path + ":\n  " + p.key + ": " + value + "\n";
        SCOPED_TRACE(yaml);
        EXPECT_NO_THROW(readMasterIkParams(ConfigNode::loadString(yaml, "c.yaml")));
      }
    }
  }
}

TEST(ParameterTable, ScaleCommandsUseTheDeclaredRange) {
  const Parameter& translation = parameter("deployment", "mapper", "scale_translation");
  const Parameter& rotation = parameter("deployment", "mapper", "scale_rotation");
  for (const double scale : {0.0, 0.005, 0.01, 0.5, 1.0, 100.0, 100.5, -1.0, 1e300, std::nan("")}) {
    EXPECT_EQ(translation.inRange(scale), mapping::scaleInRange(scale)) << scale;
    EXPECT_EQ(rotation.inRange(scale), mapping::scaleInRange(scale)) << scale;
  }
}

// A deployment that names no profile, prefix or impairment gets the transport layer's defaults
// (both sides start from transport/participant_defaults.hpp and ImpairmentParams).
TEST(ParameterTable, TransportSettingsDefaultsAreTheTransportLayers) {
  const DeploymentConfig d = loadDeployment(kSourceDir + "/tests/data/minimal_deployment.yaml");
  const transport::TransportConfig t = process::readTransportConfig(d);
  // (transport.impairment is read into the transport's own ImpairmentParams: no second copy.)
  EXPECT_EQ(t.participant_profile, transport::TransportConfig().participant_profile);
  EXPECT_EQ(t.topic_prefix, transport::TransportConfig().topic_prefix);
  EXPECT_EQ(t.domain_id, 80u);
  EXPECT_FALSE(t.security.enabled);
}

TEST(ParameterTable, DurationsKeepTheFilesSeconds) {
  EXPECT_EQ(secondsToDuration(0.25).count(), 250'000'000);
  EXPECT_EQ(secondsToDuration(0.001).count(), 1'000'000);
  EXPECT_EQ(secondsToDuration(0.1).count(), 100'000'000);
  EXPECT_DOUBLE_EQ(toSeconds(std::chrono::milliseconds(50)), 0.05);
}

TEST(ParameterTable, MarkdownListsEverySection) {
  const std::string markdown = parameterTableMarkdown();
  for (const ParameterSection& section : parameterTable()) {
    if (section.path.empty()) continue;
    EXPECT_NE(markdown.find("### `" + section.path + "`"), std::string::npos) << section.path;
  }
}

}  // namespace
}  // namespace teleop::config
