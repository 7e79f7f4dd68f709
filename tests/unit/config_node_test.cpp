// ConfigNode against hostile files: whatever the text, a loader returns or throws one ConfigError
// whose one-line message names file, line and column (and the key and shortened value where
// there is one). Inputs too large to commit are generated here; the committed ones are in
// tests/data/bad_robots and tests/data/bad_deployments.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "teleop/config/config_error.hpp"
#include "teleop/config/config_node.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"

namespace teleop {
namespace {

using config::ConfigError;
using config::ConfigNode;

const std::string kSourceDir = TELEOP_SOURCE_DIR;

/// A two-joint robot file whose second row's alpha is `alpha`.
std::string planarRobot(const std::string& alpha) {
  return "name: planar\n"
         "dh:\n"
         "  - {frame: \"1\", a: 0.5, alpha: 0, d: 0, joint: 1}\n"
         "  - {frame: \"2\", a: 0.5, alpha: " + alpha + ", d: 0, joint: 2}\n"
         "joints:\n"
         "  - {name: j1, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}\n"
         "  - {name: j2, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}\n"
         "initial_deg: [0, 0]\n";
}

/// The message of the ConfigError that loading `text` as a robot file throws ("" if none).
std::string robotError(const std::string& text, const std::string& file = "robot.yaml") {
  try {
    (void)config::readRobotConfig(ConfigNode::loadString(text, file));
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    EXPECT_EQ(message.rfind(file + ":", 0), 0u) << "names the file first: " << message;
    EXPECT_LT(message.size(), 400u) << "short: " << message.substr(0, 400);
    return message;
  }
  return "";
}

/// The message of the ConfigError `action` throws; a failure (and "") if it throws none.
template <class Action>
std::string configErrorOf(Action action) {
  try {
    action();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError";
  return "";
}

/// A file in the test's temporary directory.
std::string writeTempFile(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

double angle(const std::string& text) {
  return ConfigNode::loadString("a: " + text + "\n", "angle.yaml")["a"].asAngle();
}

std::string angleError(const std::string& text) {
  try {
    (void)angle(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigNode, AngleExpressionsOfTheGrammar) {
  EXPECT_DOUBLE_EQ(angle("pi"), M_PI);
  EXPECT_DOUBLE_EQ(angle("+pi"), M_PI);
  EXPECT_DOUBLE_EQ(angle("-pi/2"), -M_PI / 2);
  EXPECT_DOUBLE_EQ(angle("2*pi/3"), 2 * M_PI / 3);
  EXPECT_DOUBLE_EQ(angle("\"- 2 * pi / 3\""), -2 * M_PI / 3);
  EXPECT_DOUBLE_EQ(angle("1.5pi"), 1.5 * M_PI);
  EXPECT_DOUBLE_EQ(angle("3.pi/4."), 3 * M_PI / 4);
  EXPECT_DOUBLE_EQ(angle("-0.25"), -0.25);
  EXPECT_DOUBLE_EQ(angle("1e-3"), 1e-3);
}

TEST(ConfigNode, AngleErrorsNameTheValueAndWhatWasExpected) {
  EXPECT_EQ(angleError("pi/0"),
            "angle.yaml:1:4: key 'a': value 'pi/0' divides by zero (expected an angle such as pi/2)");
  EXPECT_EQ(angleError("pi/two"),
            "angle.yaml:1:4: key 'a': value 'pi/two' is not an angle (expected radians as a number or an "
            "expression like -pi/2)");
  for (const char* bad : {"pipi", "2**pi", "pi/", "--pi", "1e3*pi", ".5pi", "pi*2", "pi/-2", "0x10", "inf", "nan",
                          "2 pi pi", "pi/2/2", "\"pi \\0\""}) {
    EXPECT_NE(angleError(bad).find("is not an angle"), std::string::npos) << bad << ": " << angleError(bad);
  }
  EXPECT_NE(angleError(".inf").find("is not finite"), std::string::npos);
  EXPECT_NE(angleError("-.inf").find("is not finite"), std::string::npos);
  // A coefficient that fits a double but overflows with pi.
  EXPECT_NE(angleError("1" + std::string(308, '0') + "*pi").find("is not finite"), std::string::npos);
}

// Issue 9: the recursive std::regex of asAngle overflowed the stack on this.
TEST(ConfigNode, FiftyThousandDigitAlphaIsAnErrorNotACrash) {
  const std::string digits(50000, '7');
  for (const std::string& alpha : {digits, digits + "*pi", "pi/" + digits, "-" + digits + ".5pi", "0." + digits}) {
    const std::string message = robotError(planarRobot(alpha));
    if (alpha.rfind("0.", 0) == 0) {
      EXPECT_EQ(message, "") << "0.777... is a fine angle";
      continue;
    }
    EXPECT_NE(message.find("robot.yaml:4:33: key 'dh[1].alpha': value '"), std::string::npos) << message;
    EXPECT_NE(message.find("characters)' is out of range (expected a finite angle in radians)"), std::string::npos)
        << message;
  }
}

// Issue 9: std::stod threw out_of_range ("stod", no file, no line) on this.
TEST(ConfigNode, FourHundredDigitNumbersNameFileLineAndKey) {
  const std::string big = "1" + std::string(399, '0');
  EXPECT_EQ(robotError(planarRobot(big)),
            "robot.yaml:4:33: key 'dh[1].alpha': value '1000000000000000000000000000000000000000... (400 "
            "characters)' is out of range (expected a finite angle in radians)");
  const ConfigNode root = ConfigNode::loadString("x: " + big + "\ny: -" + big + "\nz: 1e400\nn: " + big + "\n", "n.yaml");
  EXPECT_THROW(root["x"].asDouble(), ConfigError);
  const std::string y_error = configErrorOf([&] { (void)root["y"].asDouble(0.0, 1.0); });
  EXPECT_NE(y_error.find("n.yaml:2:4: key 'y': value '-100000000"), std::string::npos) << y_error;
  EXPECT_THROW(root["z"].asDouble(), ConfigError);
  const std::string n_error = configErrorOf([&] { (void)root["n"].asInt(0, 10); });
  EXPECT_NE(n_error.find("n.yaml:4:4: key 'n': value '1000"), std::string::npos) << n_error;
  EXPECT_NE(n_error.find("is out of range (expected an integer in [0, 10])"), std::string::npos);
}

TEST(ConfigNode, NumbersAreDecimalAndWhole) {
  const ConfigNode root = ConfigNode::loadString(
      "a: 0x10\nb: 1_000\nc: 12abc\nd: +5\ne: 1.0\nf: .5\ng: -3.e2\nh: 2147483648\ni: nan\n", "n.yaml");
  EXPECT_THROW(root["a"].asDouble(), ConfigError);
  EXPECT_THROW(root["b"].asDouble(), ConfigError);
  EXPECT_THROW(root["c"].asDouble(), ConfigError);
  EXPECT_EQ(root["d"].asInt(0, 10), 5);
  EXPECT_THROW(root["e"].asInt(0, 10), ConfigError);
  EXPECT_DOUBLE_EQ(root["f"].asDouble(), 0.5);
  EXPECT_DOUBLE_EQ(root["g"].asDouble(), -300.0);
  EXPECT_THROW(root["h"].asInt(0, 2147483647), ConfigError);
  EXPECT_THROW(root["i"].asDouble(), ConfigError);
}

TEST(ConfigNode, NonScalarKeysNameFileAndLine) {
  EXPECT_EQ(robotError("? [a, b]\n: 1\n" + planarRobot("0")),
            "robot.yaml:1:3: has a key that is not a plain name (expected one of: name, dh, joints, initial_deg)");
  EXPECT_EQ(robotError(planarRobot("0") + "{a: 1}: 2\n"),
            "robot.yaml:9:1: has a key that is not a plain name (expected one of: name, dh, joints, initial_deg)");
  EXPECT_NE(robotError(planarRobot("0") + "? : 1\n").find("robot.yaml:9:"), std::string::npos);
  EXPECT_NE(robotError(planarRobot("0") + "? !!binary aGk=\n: 1\n").find("unknown key"), std::string::npos);
}

TEST(ConfigNode, DeepNestingIsAnError) {
  for (const std::string& open : {std::string("["), std::string("{a: "), std::string("- ")}) {
    std::string text = "name: ";
    for (int i = 0; i < 100000 && text.size() < 900000; ++i) text += open;
    const std::string message = robotError(text);
    EXPECT_NE(message.find("robot.yaml:"), std::string::npos) << open << ": " << message;
  }
}

TEST(ConfigNode, AliasesDoNotExpandOrLoop) {
  // A "billion laughs": each level names the previous ten times.
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 30; ++level) {
    const std::string previous = "*l" + std::to_string(level - 1);
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + previous;
    text += "]\n";
  }
  EXPECT_NE(robotError(text).find("unknown key"), std::string::npos);
  EXPECT_NE(robotError("name: &n [*n]\n").find("key 'name': is not a single value"), std::string::npos);
  EXPECT_NE(robotError("&m {*m : 1}\n").find("has a key that is not a plain name"), std::string::npos);
  EXPECT_NE(robotError("name: *undefined\n").find("robot.yaml:1:"), std::string::npos);
}

TEST(ConfigNode, NulBytesAndInvalidUtf8AreRefusedWithTheirPlace) {
  EXPECT_EQ(robotError(std::string("name: pla\0nar\n", 14)),
            "robot.yaml:1:10: contains a NUL byte (expected UTF-8 text)");
  EXPECT_EQ(robotError("name: x\ndh: \xff\n"), "robot.yaml:2:5: invalid UTF-8 byte \\xff (expected UTF-8 text)");
  EXPECT_EQ(robotError("name: \xc0\xaf\n"), "robot.yaml:1:7: invalid UTF-8 byte \\xc0 (expected UTF-8 text)");
  EXPECT_EQ(robotError("name: \xed\xa0\x80\n"), "robot.yaml:1:7: invalid UTF-8 byte \\xed (expected UTF-8 text)");
  EXPECT_EQ(robotError("name: \xe2\x82\n"), "robot.yaml:1:7: invalid UTF-8 byte \\xe2 (expected UTF-8 text)");
  // Valid multi-byte text counts one column per character.
  EXPECT_EQ(robotError("name: \xc3\xa9t\xc3\xa9\nx: \xff"), "robot.yaml:2:4: invalid UTF-8 byte \\xff (expected UTF-8 text)");
  // A UTF-16 byte order mark is not UTF-8.
  EXPECT_NE(robotError("\xff\xfen\0a\0", "robot.yaml").find("invalid UTF-8"), std::string::npos);
}

TEST(ConfigNode, HugeFilesAreRefusedBeforeParsing) {
  const std::string huge = writeTempFile("huge_robot.yaml", "name: " + std::string(2 << 20, 'x') + "\n");
  EXPECT_EQ(configErrorOf([&] { (void)config::loadRobotConfig(huge); }),
            huge + ":1:1: file is larger than 1048576 bytes (expected a config file of at most 1048576 "
                   "bytes)");
  EXPECT_THROW((void)config::loadRobotConfig(testing::TempDir()), ConfigError);  // a directory
}

TEST(ConfigNode, HugeKeysAndValuesAreShortenedInMessages) {
  const std::string key(100000, 'k');
  // An implicit key is at most 1024 characters in YAML: this one is explicit.
  const std::string message = robotError(planarRobot("0") + "? " + key + "\n: 1\n");
  EXPECT_NE(message.find("robot.yaml:9:3: key 'kkkkkkkk"), std::string::npos) << message.substr(0, 200);
  EXPECT_NE(message.find("... (100000 characters)': unknown key"), std::string::npos) << message.substr(0, 200);
  const std::string value(100000, 'v');
  EXPECT_NE(robotError(planarRobot(value)).find("(100000 characters)' is not an angle"), std::string::npos);
}

// Found by fuzz_deployment_config: loaders quote values into the problem text themselves.
TEST(ConfigNode, ValuesQuotedByLoadersStayOnOneLine) {
  const ConfigNode root = ConfigNode::loadString("placement: \"lave\\n  scale: 1\"\n", "d.yaml");
  EXPECT_EQ(configErrorOf([&] {
              root["placement"].fail("unknown placement '" + root["placement"].asString() + "'",
                                     "master or slave");
            }),
            "d.yaml:1:12: key 'placement': unknown placement 'lave\\n  scale: 1' (expected master or slave)");
}

TEST(ConfigNode, MessageFormatIsUnchanged) {
  EXPECT_EQ(robotError(planarRobot("1") + "extra: 1\n"),
            "robot.yaml:9:1: key 'extra': unknown key (expected one of: name, dh, joints, initial_deg)");
  const ConfigNode root = ConfigNode::loadString("a:\n  b: 20\n", "f.yaml");
  EXPECT_EQ(configErrorOf([&] { (void)root["a"]["b"].asDouble(0, 10); }),
            "f.yaml:2:6: key 'a.b': value 20 is out of range (expected a number in [0, 10])");
}

TEST(DeploymentConfigHostile, OverlongFileNamesAreConfigErrors) {
  const std::string dir = kSourceDir + "/tests/data";
  std::ifstream in(dir + "/minimal_deployment.yaml");  // a whole deployment in one file (no base)
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string wam = "../../config/robots/wam.yaml";
  text.replace(text.find(wam), wam.size(), std::string(70000, 'w'));
  const std::string message = configErrorOf(
      [&] { (void)config::readDeployment(ConfigNode::loadString(text, dir + "/long_name.yaml")); });
  EXPECT_NE(message.find("long_name.yaml:"), std::string::npos) << message.substr(0, 300);
  EXPECT_NE(message.find("key 'robots.master': file '"), std::string::npos) << message.substr(0, 300);
  EXPECT_LT(message.size(), 1000u);
}

}  // namespace
}  // namespace teleop
