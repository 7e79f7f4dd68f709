// Files that start from a base file (`base: <path>`): maps merge key by key, scalars and lists
// replace, `~` removes; each value keeps the file that set it (messages, relative paths).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "teleop/config/config_error.hpp"
#include "teleop/config/config_node.hpp"
#include "teleop/config/deployment_config.hpp"

namespace teleop {
namespace {

using config::ConfigError;
using config::ConfigNode;

const std::string kSourceDir = TELEOP_SOURCE_DIR;

class ConfigBase : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("teleop_config_base_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "sub");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  /// The message of the ConfigError that `action` throws ("" if none).
  template <typename Action>
  static std::string errorOf(Action action) {
    try {
      action();
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir_;
};

TEST_F(ConfigBase, MapsMergeKeyByKeyAndScalarsAndListsReplace) {
  write("base.yaml",
        "a: {x: 1, y: 2, inner: {p: 10, q: 11}}\n"
        "list: [1, 2, 3]\n"
        "kept: base\n"
        "word: {m: 1}\n");
  const ConfigNode root = ConfigNode::loadFile(write("derived.yaml",
                                                     "base: base.yaml\n"
                                                     "a: {y: 20, inner: {q: 110}, z: 3}\n"
                                                     "list: [7]\n"
                                                     "word: open\n"));
  EXPECT_EQ(root["a"]["x"].asDouble(), 1.0);
  EXPECT_EQ(root["a"]["y"].asDouble(), 20.0);
  EXPECT_EQ(root["a"]["z"].asDouble(), 3.0);
  EXPECT_EQ(root["a"]["inner"]["p"].asDouble(), 10.0);
  EXPECT_EQ(root["a"]["inner"]["q"].asDouble(), 110.0);
  EXPECT_EQ(root["list"].asDoubles(1), std::vector<double>{7.0});
  EXPECT_EQ(root["kept"].asString(), "base");
  EXPECT_EQ(root["word"].asString(), "open");  // a scalar over a map replaces it
  EXPECT_EQ(root["a"].keys(), (std::vector<std::string>{"x", "y", "inner", "z"}));
  EXPECT_FALSE(root.has("base"));  // the chain is resolved at load: no reader sees the key
}

TEST_F(ConfigBase, TildeRemovesTheBaseValue) {
  write("base.yaml", "a: {x: 1, y: 2}\nb: 3\n");
  const ConfigNode root = ConfigNode::loadFile(write("derived.yaml", "base: base.yaml\na: {y: ~}\nb: ~\n"));
  EXPECT_TRUE(root["a"].has("x"));
  EXPECT_FALSE(root["a"].has("y"));
  EXPECT_FALSE(root.has("b"));
  EXPECT_EQ(root["a"].keys(), std::vector<std::string>{"x"});
  EXPECT_NE(errorOf([&] { (void)root["b"]; }).find("key 'b': missing"), std::string::npos);
}

TEST_F(ConfigBase, AChainOfBasesAppliesInOrder) {
  write("sub/first.yaml", "a: {x: 1, y: 1, z: 1}\n");
  write("second.yaml", "base: sub/first.yaml\na: {y: 2, z: 2}\n");
  const ConfigNode root = ConfigNode::loadFile(write("third.yaml", "base: second.yaml\na: {z: 3}\n"));
  EXPECT_EQ(root["a"]["x"].asDouble(), 1.0);
  EXPECT_EQ(root["a"]["y"].asDouble(), 2.0);
  EXPECT_EQ(root["a"]["z"].asDouble(), 3.0);
}

TEST_F(ConfigBase, EachValueNamesTheFileThatSetIt) {
  const std::string base = write("sub/base.yaml", "a: {x: 1, bad: nope}\n");
  const std::string derived = write("derived.yaml", "base: sub/base.yaml\na: {y: oops}\n");
  const ConfigNode root = ConfigNode::loadFile(derived);
  EXPECT_EQ(root["a"]["x"].file(), base);  // relative paths in it resolve against sub/
  EXPECT_EQ(root["a"]["y"].file(), derived);
  const std::string in_base = errorOf([&] { (void)root["a"]["bad"].asDouble(); });
  EXPECT_EQ(in_base.rfind(base + ":1:", 0), 0u) << in_base;
  const std::string in_derived = errorOf([&] { (void)root["a"]["y"].asDouble(); });
  EXPECT_EQ(in_derived.rfind(derived + ":2:", 0), 0u) << in_derived;
}

TEST_F(ConfigBase, AnUnknownKeyIsReportedInTheFileThatHasIt) {
  const std::string base = write("base.yaml", "a: {x: 1, typo: 2}\n");
  const ConfigNode root = ConfigNode::loadFile(write("derived.yaml", "base: base.yaml\na: {y: 1}\n"));
  const std::string message = errorOf([&] { root["a"].allowOnlyKeys({"x", "y"}); });
  EXPECT_EQ(message.rfind(base + ":1:", 0), 0u) << message;
  EXPECT_NE(message.find("key 'a.typo': unknown key"), std::string::npos) << message;
}

TEST_F(ConfigBase, BadChainsStopWithOneClearMessage) {
  write("loop_a.yaml", "base: loop_b.yaml\n");
  write("loop_b.yaml", "base: loop_a.yaml\n");
  const std::string loop = errorOf([&] { (void)ConfigNode::loadFile((dir_ / "loop_a.yaml").string()); });
  EXPECT_NE(loop.find("a loop"), std::string::npos) << loop;
  EXPECT_NE(loop.find("key 'base'"), std::string::npos) << loop;

  const std::string derived = write("missing_base.yaml", "base: nowhere.yaml\n");
  const std::string missing = errorOf([&] { (void)ConfigNode::loadFile(derived); });
  EXPECT_NE(missing.find((dir_ / "nowhere.yaml").string() + ": cannot open file"), std::string::npos) << missing;
  EXPECT_NE(missing.find("the base of " + derived), std::string::npos) << missing;

  std::string previous = write("chain0.yaml", "a: 1\n");
  for (int i = 1; i <= ConfigNode::kMaxBaseDepth; ++i) {
    previous = write("chain" + std::to_string(i) + ".yaml", "base: chain" + std::to_string(i - 1) + ".yaml\n");
  }
  const std::string deep = errorOf([&] { (void)ConfigNode::loadFile(previous); });
  EXPECT_NE(deep.find("at most " + std::to_string(ConfigNode::kMaxBaseDepth)), std::string::npos) << deep;
  for (const std::string& message : {loop, missing, deep}) {
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }

  // Text has no folder to resolve a base against.
  const std::string text = errorOf([] { (void)ConfigNode::loadString("base: x.yaml\n", "text.yaml"); });
  EXPECT_NE(text.find("text.yaml:1:7: key 'base'"), std::string::npos) << text;
}

// The shipped files built on others load to what they say they change.
TEST_F(ConfigBase, ShippedDerivedDeploymentsChangeOnlyWhatTheySay) {
  const std::string dir = kSourceDir + "/config/deployments/";
  const config::DeploymentConfig local = config::loadDeployment(dir + "local.yaml");
  const config::DeploymentConfig open = config::loadDeployment(dir + "local_open.yaml");
  const config::DeploymentConfig kinematic = config::loadDeployment(dir + "local_kinematic.yaml");
  EXPECT_FALSE(local.transport.security.open);
  EXPECT_TRUE(open.transport.security.open);
  EXPECT_EQ(open.transport.profiles_file, local.transport.profiles_file);
  EXPECT_EQ(local.slave.driver, "sim");
  EXPECT_EQ(kinematic.slave.driver, "kinematic");
  EXPECT_EQ(kinematic.slave.ik.damping, local.slave.ik.damping);
  EXPECT_EQ(kinematic.transport.security.identities, local.transport.security.identities);
  EXPECT_EQ(kinematic.slave_robot_file, local.slave_robot_file);
}

}  // namespace
}  // namespace teleop
